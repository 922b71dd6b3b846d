// SPDX-License-Identifier: MIT
// extern "C" layer of section 6 of rcpack.h, design and viscosity: the
// composition optimizer (libsrc/design/design.cpp, built only where GSL was
// found: RCPACK_HAVE_GSL) and the Krieger-Dougherty viscosity
// (libsrc/design/viscosity.cpp). Argument checks here, numerical work in libsrc/.
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include <vector>

#include "common/status.hpp"
#include "design/viscosity.hpp"
#if RCPACK_HAVE_GSL
#include "distribution/component.hpp"
#include "design/design.hpp"
#endif

namespace {
using rcpack::Status;
using rcpack_capi::code;
using rcpack_capi::guarded;
}  // namespace

extern "C" {

int rcp_optimize_shares(int k, const double* d43, const double* sigma, const double* lower,
                        const double* upper, int64_t n, double* shares_out, double* phi_out,
                        int64_t* evaluations, double* simplex_size) {
#if RCPACK_HAVE_GSL
    if (!d43 || !shares_out || !phi_out) return RCP_ENULL;
    if (k < 1) return RCP_EINVAL;
    if (k > RCPACK_OPT_MAX_COMPONENTS) return RCP_ERANGE;
    if (n < 1 || n > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    return guarded([&] {
        std::vector<rcpack::Component> comps(static_cast<std::size_t>(k));
        for (int i = 0; i < k; ++i) comps[i] = rcpack::Component{d43[i], sigma ? sigma[i] : 0.0, 1.0};
        rcpack::ShareMap map;
        if (const Status s = rcpack::ShareMap::create(k, lower, upper, map); s != Status::ok) return s;
        rcpack::DesignResult r;
        const Status s = rcpack::optimize_shares(comps, map, n, RCPACK_GAP_FRACTION, rcpack::DesignOptions{}, r);
        if (s != Status::ok) return s;
        for (int i = 0; i < k; ++i) shares_out[i] = r.shares[i];
        *phi_out = r.phi;
        if (evaluations) *evaluations = r.evaluations;
        if (simplex_size) *simplex_size = r.simplex_size;
        return Status::ok;
    });
#else
    (void)k, (void)d43, (void)sigma, (void)lower, (void)upper, (void)n;
    (void)shares_out, (void)phi_out, (void)evaluations, (void)simplex_size;
    return RCP_EUNSUPPORTED;
#endif
}

int rcp_kd_viscosity(double phi, double phi_max, double intrinsic_viscosity, double* eta_r) {
    if (!eta_r) return RCP_ENULL;
    return code(rcpack::kd_viscosity(phi, phi_max, intrinsic_viscosity, *eta_r));
}

}  // extern "C"
