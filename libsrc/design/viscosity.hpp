// SPDX-License-Identifier: MIT
// Krieger-Dougherty relative viscosity, Eq. 1 of Farr (2013):
// eta_r = (1 - phi/phi_max)^(-[eta] phi_max). No GSL, no I/O.
#pragma once

#include "common/status.hpp"

namespace rcpack {

// invalid_value: a value NaN or infinite, phi < 0, phi_max outside (0, 1],
// intrinsic < 0. out_of_range: phi >= phi_max (eta_r diverges) or eta_r
// overflows. eta_r is written only on ok.
Status kd_viscosity(double phi, double phi_max, double intrinsic, double& eta_r) noexcept;

}  // namespace rcpack
