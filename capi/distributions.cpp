// SPDX-License-Identifier: MIT
// extern "C" layer of section 2 of rcpack.h, distributions: the handle,
// every component kind, and the rods each component expects. Argument
// checks and status codes; the kernels are libsrc/distribution/distribution.cpp
// (the mixture), libsrc/distribution/shape*.cpp (the component kinds) and
// libsrc/limit/convergence.cpp (surface shares).
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include <cmath>
#include <new>

#include "distribution/component.hpp"
#include "limit/convergence.hpp"
#include "dist_handle.hpp"  // struct rcp_dist
#include "distribution/shape.hpp"

namespace {

using rcpack::Status;
using rcpack_capi::guarded;

// Validates the volume before the (possibly costly) kind is made; adds it.
template <class Make>
int add_shape(rcp_dist* d, double volume, Make&& make) {
    if (!std::isfinite(volume) || !(volume >= 0.0)) return RCP_EINVAL;
    return guarded([&] {
        rcpack::ShapePtr shape;
        if (const Status s = make(shape); s != Status::ok) return s;
        return d->add(rcpack::shape_component(std::move(shape), volume));
    });
}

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
    return add_shape(d, volume, [&](rcpack::ShapePtr& s) { return rcpack::make_lognormal(d43, sigma, s); });
}

int rcp_dist_add_mono(rcp_dist* d, double diameter, double volume) {
    return rcp_dist_add_lognormal(d, diameter, 0.0, volume);
}


int rcp_dist_add_table(rcp_dist* d, int64_t nclasses, const double* edges, const double* volume_share,
                       double volume) {
    if (!d || !edges || !volume_share) return RCP_ENULL;
    return add_shape(d, volume, [&](rcpack::ShapePtr& s) { return rcpack::make_table(nclasses, edges, volume_share, s); });
}

int rcp_dist_add_sample(rcp_dist* d, int64_t n, const double* diameters, const double* weights, double volume) {
    if (!d || !diameters) return RCP_ENULL;
    return add_shape(d, volume, [&](rcpack::ShapePtr& s) { return rcpack::make_sample(n, diameters, weights, s); });
}

int rcp_dist_add_power_law(rcp_dist* d, double dmin, double dmax, double q, double volume) {
    if (!d) return RCP_ENULL;
    return add_shape(d, volume, [&](rcpack::ShapePtr& s) { return rcpack::make_power_law(dmin, dmax, q, s); });
}

int rcp_dist_add_rosin_rammler(rcp_dist* d, double d63, double uniformity, double volume) {
    if (!d) return RCP_ENULL;
    return add_shape(d, volume, [&](rcpack::ShapePtr& s) { return rcpack::make_rosin_rammler(d63, uniformity, s); });
}

int rcp_dist_add_gaussian(rcp_dist* d, double mean, double sd, double volume) {
    if (!d) return RCP_ENULL;
    return add_shape(d, volume, [&](rcpack::ShapePtr& s) { return rcpack::make_gaussian(mean, sd, s); });
}


int rcp_component_rods(const rcp_dist* d, int64_t n, int64_t* counts) {
    if (!d || !counts) return RCP_ENULL;
    return guarded([&] { return rcpack::component_rods(d->dist, n, counts); });
}

}  // extern "C"
