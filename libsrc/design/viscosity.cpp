// SPDX-License-Identifier: MIT
#include "design/viscosity.hpp"

#include <cmath>

namespace rcpack {

Status kd_viscosity(double phi, double phi_max, double intrinsic, double& eta_r) noexcept {
    if (!std::isfinite(phi) || !std::isfinite(phi_max) || !std::isfinite(intrinsic)) return Status::invalid_value;
    if (!(phi >= 0.0) || !(phi_max > 0.0) || !(phi_max <= 1.0) || !(intrinsic >= 0.0))
        return Status::invalid_value;
    if (!(phi < phi_max)) return Status::out_of_range;
    // log1p keeps full accuracy for dilute suspensions (phi << phi_max).
    const double e = std::exp(-intrinsic * phi_max * std::log1p(-phi / phi_max));
    if (!std::isfinite(e)) return Status::out_of_range;
    eta_r = e;
    return Status::ok;
}

}  // namespace rcpack
