// A component of a size distribution: lognormal (sigma > 0) or monodisperse
// (sigma == 0, exactly; docs/algorithm.md section 1), with its occluded volume;
// or any other Shape (shape.hpp: a measured table, a sample, a
// power law, Rosin-Rammler, a truncated Gaussian). For a shape, d43 is its
// volume-weighted mean diameter and sigma = sqrt(ln(d43/d32)) its equivalent
// log-width, so that v e^(sigma^2) / d43 = v / d32 is its surface weight
// (Eq. 15) exactly as for a lognormal; the rod CDF is the shape's own.
#pragma once

#include "distribution/shape.hpp"
#include "common/status.hpp"

namespace rcpack {

struct Component {
    double d43;     // volume-weighted mean diameter (Eq. 3), > 0
    double sigma;   // log-width, sqrt(ln(d43/d32)) (Eq. 13); 0 = monodisperse
    double volume;  // occluded volume, any positive scale (Eq. 15)
    ShapePtr shape = nullptr;  // null: lognormal / monodisperse by d43 and sigma

    bool mono() const { return !shape && sigma == 0.0; }
    // Smallest and largest size of the component (d43 for a lognormal).
    double size_lo() const { return shape ? shape->size_lo() : d43; }
    double size_hi() const { return shape ? shape->size_hi() : d43; }
};

// Checks the values of one component: d43 > 0, sigma >= 0, volume >= 0, all
// finite (invalid_value), and sigma <= kSigmaMax (out_of_range). For a
// shape, only the volume (the shape was checked when it was made).
Status validate(const Component& c);

// The component of a shape with occluded volume v.
Component shape_component(ShapePtr shape, double volume);

// Largest lognormal width the kernels are verified for.
constexpr double kSigmaMax = 6.0;
// Largest ratio of d43 between two components of one distribution (and,
// for tables, samples and power laws, between any two sizes that matter).
constexpr double kDiameterRatioMax = 1e12;

}  // namespace rcpack
