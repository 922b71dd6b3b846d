// extern "C" layer of the component kinds beyond the lognormal: tables, samples and parametric
// components. Argument checks and status codes; the kernels are
// libsrc/shape.cpp (the shapes) and libsrc/distribution.cpp (the mixture).
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include <cmath>

#include "component.hpp"
#include "distribution.hpp"
#include "shape.hpp"

#include "dist_handle.hpp"  // struct rcp_dist

namespace {

using rcpack::Status;
using rcpack_capi::guarded;

static_assert(rcpack::kMaxPoints == RCPACK_MAX_POINTS, "max points");
static_assert(rcpack::kShareSumTolerance == RCPACK_SHARE_SUM_TOLERANCE, "share tolerance");
static_assert(rcpack::kRosinRammlerUniformityMin == RCPACK_RR_UNIFORMITY_MIN, "RR range");
static_assert(rcpack::kRosinRammlerUniformityMax == RCPACK_RR_UNIFORMITY_MAX, "RR range");
static_assert(rcpack::kPowerLawExponentMax == RCPACK_POWER_EXPONENT_MAX, "power-law range");
static_assert(rcpack::kGaussianMeanOverSdMax == RCPACK_GAUSSIAN_MEAN_OVER_SD_MAX, "Gaussian range");

// Validates the volume before the (possibly costly) shape is made; adds it.
template <class Make>
int add_shape(rcp_dist* d, double volume, Make&& make) {
    if (!std::isfinite(volume) || !(volume >= 0.0)) return RCP_EINVAL;
    return guarded([&] {
        rcpack::ShapePtr shape;
        if (const Status s = make(shape); s != Status::ok) return s;
        return d->dist.add(rcpack::shape_component(std::move(shape), volume));
    });
}

}  // namespace

extern "C" {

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

}  // extern "C"
