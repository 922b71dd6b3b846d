// A component of a size distribution: lognormal (sigma > 0) or monodisperse
// (sigma == 0, exactly; ALGORITHM.md section 1), with its occluded volume.
#pragma once

#include "status.hpp"

namespace rcpack {

struct Component {
    double d43;     // volume-weighted mean diameter (Eq. 3), > 0
    double sigma;   // log-width, sqrt(ln(d43/d32)) (Eq. 13); 0 = monodisperse
    double volume;  // occluded volume, any positive scale (Eq. 15)

    bool mono() const { return sigma == 0.0; }
};

// Checks the values of one component: d43 > 0, sigma >= 0, volume >= 0, all
// finite (invalid_value), and sigma <= kSigmaMax (out_of_range).
Status validate(const Component& c);

// Largest lognormal width the kernels are verified for.
constexpr double kSigmaMax = 6.0;
// Largest ratio of d43 between two components of one distribution.
constexpr double kDiameterRatioMax = 1e12;

}  // namespace rcpack
