// extern "C" layer of error control (issue 5): rcp_phi_converged,
// rcp_component_rods, rcp_phi_lognormal_fit. Argument checks and status
// codes; the kernel is libsrc/convergence.cpp.
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include <cmath>

#include "convergence.hpp"
#include "distribution.hpp"

#include "dist_handle.hpp"  // struct rcp_dist

using rcpack_capi::guarded;

namespace {
bool has_volume(const rcp_dist* d) {
    for (const rcpack::Component& c : d->dist.components())
        if (c.volume > 0.0) return true;
    return false;
}
}  // namespace

extern "C" {

int rcp_phi_converged(const rcp_dist* d, double tol, int64_t n_max, double* phi, double* err,
                      int64_t* n_used) {
    if (!d || !phi || !err || !n_used) return RCP_ENULL;
    if (!std::isfinite(tol) || !(tol > 0.0)) return RCP_EINVAL;
    if (n_max < 1 || n_max > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    if (!has_volume(d)) return RCP_EEMPTY;
    return guarded([&] {
        rcpack::ConvergedResult r;
        const rcpack::Status s = rcpack::phi_converged(d->dist, RCPACK_GAP_FRACTION, tol, n_max, r);
        if (s != rcpack::Status::ok) return s;
        *phi = r.phi;
        *err = r.err;
        *n_used = r.n_used;
        return r.converged ? rcpack::Status::ok : rcpack::Status::not_converged;
    });
}

int rcp_component_rods(const rcp_dist* d, int64_t n, int64_t* counts) {
    if (!d || !counts) return RCP_ENULL;
    return guarded([&] { return rcpack::component_rods(d->dist, n, counts); });
}

double rcp_phi_lognormal_fit(double sigma) { return rcpack::lognormal_fit(sigma); }

}  // extern "C"
