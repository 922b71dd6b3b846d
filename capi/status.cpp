// SPDX-License-Identifier: MIT
// extern "C" layer of section 1 of rcpack.h, conventions and status:
// rcp_strerror, rcp_version, and the one check that every kernel status
// and limit equals the public one.
#include "capi_util.hpp"  // rcpack.h (exported), code()

#include "design/design.hpp"
#include "psd/psd_text.hpp"
#include "rods/rod_generator.hpp"
#include "distribution/shape.hpp"
#include "common/status.hpp"

namespace {

using rcpack::Status;
using rcpack_capi::code;

// Every status, in the header's order: a kernel status the header lacks, or
// one numbered differently, does not compile.
static_assert(code(Status::ok) == RCP_SUCCESS, "status map");
static_assert(code(Status::null_pointer) == RCP_ENULL, "status map");
static_assert(code(Status::invalid_value) == RCP_EINVAL, "status map");
static_assert(code(Status::n_out_of_range) == RCP_EN_RANGE, "status map");
static_assert(code(Status::out_of_memory) == RCP_ENOMEM, "status map");
static_assert(code(Status::empty_distribution) == RCP_EEMPTY, "status map");
static_assert(code(Status::unsorted_rods) == RCP_EUNSORTED, "status map");
static_assert(code(Status::bad_rod) == RCP_EBADROD, "status map");
static_assert(code(Status::zero_rods) == RCP_EZERORODS, "status map");
static_assert(code(Status::out_of_range) == RCP_ERANGE, "status map");
static_assert(code(Status::internal_error) == RCP_EINTERNAL, "status map");
static_assert(code(Status::unsupported) == RCP_EUNSUPPORTED, "status map");
static_assert(code(Status::not_converged) == RCP_ENOTCONV, "status map");
static_assert(code(Status::bad_edges) == RCP_EEDGES, "status map");
static_assert(code(Status::bad_shares) == RCP_ESHARES, "status map");
static_assert(code(Status::bad_sample) == RCP_ESAMPLE, "status map");
static_assert(code(Status::bad_count) == RCP_ECOUNT, "status map");
static_assert(code(Status::bad_workspace) == RCP_EWORKSPACE, "status map");
static_assert(code(Status::bad_format) == RCP_EFORMAT, "status map");
static_assert(code(Status::ambiguous) == RCP_EAMBIGUOUS, "status map");
static_assert(code(Status::io_error) == RCP_EIO, "status map");
static_assert(code(Status::cancelled) == RCP_ECANCELLED, "status map");
static_assert(code(Status::cancelled) == rcpack::kLastStatus, "a status added to the kernel needs a line here");

// Constants and limits.
static_assert(rcpack::kMaxRods == RCPACK_MAX_RODS, "max rods");
static_assert(rcpack::kSigmaMax == RCPACK_SIGMA_MAX, "sigma max");
static_assert(rcpack::kDiameterRatioMax == RCPACK_DIAMETER_RATIO_MAX, "ratio max");
static_assert(rcpack::kMaxPoints == RCPACK_MAX_POINTS, "max points");
static_assert(rcpack::kShareSumTolerance == RCPACK_SHARE_SUM_TOLERANCE, "share tolerance");
static_assert(rcpack::kPsdScaleTolerance == RCPACK_SHARE_SUM_TOLERANCE, "file share tolerance");
static_assert(rcpack::kRosinRammlerUniformityMin == RCPACK_RR_UNIFORMITY_MIN, "RR range");
static_assert(rcpack::kRosinRammlerUniformityMax == RCPACK_RR_UNIFORMITY_MAX, "RR range");
static_assert(rcpack::kPowerLawExponentMax == RCPACK_POWER_EXPONENT_MAX, "power-law range");
static_assert(rcpack::kGaussianMeanOverSdMax == RCPACK_GAUSSIAN_MEAN_OVER_SD_MAX, "Gaussian range");
static_assert(rcpack::kDesignMaxComponents == RCPACK_OPT_MAX_COMPONENTS, "optimizer components");

}  // namespace

extern "C" {

const char* rcp_strerror(int status) {
    switch (status) {
        case RCP_SUCCESS: return "success";
        case RCP_ENULL: return "a required pointer argument is NULL";
        case RCP_EINVAL: return "invalid value (NaN, infinite, negative or out of domain)";
        case RCP_EN_RANGE: return "number of rods n out of range (1 <= n <= RCPACK_MAX_RODS)";
        case RCP_ENOMEM: return "out of memory";
        case RCP_EEMPTY: return "distribution has no component with positive volume";
        case RCP_EUNSORTED: return "rods are not in non-increasing order";
        case RCP_EBADROD: return "a rod length is NaN, infinite or negative";
        case RCP_EZERORODS: return "every rod has length zero";
        case RCP_ERANGE: return "outside the supported range";
        case RCP_EINTERNAL: return "internal error (please report)";
        case RCP_EUNSUPPORTED: return "not supported by this build (the optimizer needs GSL)";
        case RCP_ENOTCONV: return "tolerance not reached within n_max (best estimate returned)";
        case RCP_EEDGES: return "size-class edges are not finite, positive and strictly increasing";
        case RCP_ESHARES: return "volume shares are not finite and non-negative, or do not sum to 1 within 0.5%";
        case RCP_ESAMPLE: return "a sample diameter is not finite and positive, or a weight is negative, not finite, or all are 0";
        case RCP_EWORKSPACE: return "workspace too small (lwork < rcp_workspace_size(n))";
        case RCP_ECOUNT: return "number of size classes or sample diameters out of range (1 .. RCPACK_MAX_POINTS)";
        case RCP_EFORMAT: return "the size-distribution text has a malformed row, column or value";
        case RCP_EAMBIGUOUS: return "what the size-distribution text holds is not decided by it: give its format or unit";
        case RCP_EIO: return "the file could not be opened or read";
        case RCP_ECANCELLED: return "cancelled by the progress callback";
        default: return "unknown status code";
    }
}

int rcp_version(int* major, int* minor, int* patch) {
    if (major) *major = RCPACK_VERSION_MAJOR;
    if (minor) *minor = RCPACK_VERSION_MINOR;
    if (patch) *patch = RCPACK_VERSION_PATCH;
    return RCP_SUCCESS;
}

}  // extern "C"
