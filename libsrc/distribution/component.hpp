// SPDX-License-Identifier: MIT
// A component of a size distribution: its kind (shape.hpp: lognormal,
// monodisperse, a measured table, a sample, a power law, Rosin-Rammler, a
// truncated Gaussian) with its occluded volume. d43 is the kind's
// volume-weighted mean diameter and sigma = sqrt(ln(d43/d32)) its log-width
// (a lognormal's own sigma; an equivalent one for the other kinds), so that
// v e^(sigma^2) / d43 = v / d32 is its surface weight (Eq. 15); the rod CDF
// is the kind's.
#pragma once

#include "distribution/shape.hpp"
#include "common/status.hpp"

namespace rcpack {

struct Component {
    double d43;     // volume-weighted mean diameter (Eq. 3), > 0
    double sigma;   // log-width, sqrt(ln(d43/d32)) (Eq. 13); 0 = monodisperse
    double volume;  // occluded volume, any positive scale (Eq. 15)
    // The kind. A component stated by d43 and sigma alone (lists of
    // lognormals: the composition design, tests) has none yet: it is the
    // lognormal of that d43 and sigma, made by validate (Distribution::add).
    ShapePtr shape = nullptr;
};

// Checks the volume (finite, >= 0: invalid_value) and gives a component
// stated by d43 and sigma its kind (make_lognormal: invalid_value,
// out_of_range, out_of_memory); a component with a kind is otherwise as
// its kind was checked when it was made.
Status validate(Component& c) noexcept;

// The component of a kind with occluded volume v.
Component shape_component(ShapePtr shape, double volume);

// Largest lognormal width the kernels are verified for.
constexpr double kSigmaMax = 6.0;
// Largest ratio of d43 between two components of one distribution (and,
// for tables, samples and power laws, between any two sizes that matter).
constexpr double kDiameterRatioMax = 1e12;

}  // namespace rcpack
