// The extern "C" layer: argument checks, status codes, and a catch-all so
// that no C++ exception crosses the ABI. All numerical work is in libsrc/.
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include <new>

#include "distribution.hpp"
#include "packer.hpp"
#include "rod_generator.hpp"
#include "rod_packing.hpp"
#include "status.hpp"

#include "dist_handle.hpp"  // struct rcp_dist

namespace {

using rcpack::Status;

using rcpack_capi::code;
using rcpack_capi::guarded;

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
// Tables and samples.
static_assert(code(Status::bad_edges) == RCP_EEDGES, "status map");
static_assert(code(Status::bad_shares) == RCP_ESHARES, "status map");
static_assert(code(Status::bad_sample) == RCP_ESAMPLE, "status map");
static_assert(code(Status::bad_count) == RCP_ECOUNT, "status map");
static_assert(rcpack::kMaxRods == RCPACK_MAX_RODS, "max rods");
static_assert(rcpack::kSigmaMax == RCPACK_SIGMA_MAX, "sigma max");
static_assert(rcpack::kDiameterRatioMax == RCPACK_DIAMETER_RATIO_MAX, "ratio max");

}  // namespace

extern "C" {

int rcp_dist_create(rcp_dist** out) {
    if (!out) return RCP_ENULL;
    rcp_dist* d = new (std::nothrow) rcp_dist;
    if (!d) return RCP_ENOMEM;
    *out = d;
    return RCP_SUCCESS;
}

void rcp_dist_destroy(rcp_dist* d) { delete d; }

int rcp_dist_add_lognormal(rcp_dist* d, double d43, double sigma, double volume) {
    if (!d) return RCP_ENULL;
    return guarded([&] { return d->dist.add(rcpack::Component{d43, sigma, volume}); });
}

int rcp_dist_add_mono(rcp_dist* d, double diameter, double volume) {
    return rcp_dist_add_lognormal(d, diameter, 0.0, volume);
}

int rcp_rods(const rcp_dist* d, int64_t n, double* rods) {
    if (!d || !rods) return RCP_ENULL;
    return guarded([&] { return rcpack::rods_of(d->dist, n, rods); });
}

int rcp_pack(int64_t n, const double* rods, double f, double* phi) {
    if (!rods || !phi) return RCP_ENULL;
    if (n < 1 || n > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    return guarded([&] { return rcpack::pack_rods(n, rods, f, *phi); });
}

int rcp_phi(const rcp_dist* d, int64_t n, double* phi) {
    if (!d || !phi) return RCP_ENULL;
    return guarded([&] { return rcpack::phi_of(d->dist, n, RCPACK_GAP_FRACTION, *phi); });
}

int rcp_workspace_size(int64_t n, int64_t* lwork) {
    if (!lwork) return RCP_ENULL;
    if (n < 1 || n > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    *lwork = rcpack::Packer::workspace_doubles(n);
    return RCP_SUCCESS;
}

// The workspace checks of rcp_pack_ws and rcp_phi_ws, in the order of the
// header: pointers, n, then lwork.
static int check_workspace(int64_t n, const double* work, int64_t lwork) {
    if (!work) return RCP_ENULL;
    if (n < 1 || n > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    if (lwork < rcpack::Packer::workspace_doubles(n)) return RCP_EWORKSPACE;
    return RCP_SUCCESS;
}

int rcp_pack_ws(int64_t n, const double* rods, double f, double* phi, double* work, int64_t lwork) {
    if (!rods || !phi) return RCP_ENULL;
    if (const int s = check_workspace(n, work, lwork); s != RCP_SUCCESS) return s;
    return guarded([&] { return rcpack::pack_rods(n, rods, f, *phi, work); });
}

int rcp_phi_ws(const rcp_dist* d, int64_t n, double* phi, double* work, int64_t lwork) {
    if (!d || !phi) return RCP_ENULL;
    if (const int s = check_workspace(n, work, lwork); s != RCP_SUCCESS) return s;
    return guarded([&] { return rcpack::phi_of(d->dist, n, RCPACK_GAP_FRACTION, *phi, work); });
}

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
        // Tables and samples.
        case RCP_EEDGES: return "size-class edges are not finite, positive and strictly increasing";
        case RCP_ESHARES: return "volume shares are not finite and non-negative, or do not sum to 1 within 0.5%";
        case RCP_ESAMPLE: return "a sample diameter is not finite and positive, or a weight is negative, not finite, or all are 0";
        case RCP_EWORKSPACE: return "workspace too small (lwork < rcp_workspace_size(n))";
        case RCP_ECOUNT: return "number of size classes or sample diameters out of range (1 .. RCPACK_MAX_POINTS)";
        case RCP_EFORMAT: return "the size-distribution text has a malformed row, column or value";
        case RCP_EAMBIGUOUS: return "what the size-distribution text holds is not decided by it: give its format or unit";
        case RCP_EIO: return "the file could not be opened or read";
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
