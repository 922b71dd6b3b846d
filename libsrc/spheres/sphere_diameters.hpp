// SPDX-License-Identifier: MIT
// The spheres of a 3-D packing drawn from a size distribution: n diameters
// by deterministic quantiles of its number distribution, stratified as the
// rods are quantiles of the rod distribution (rcp_spheres in rcpack.h,
// docs/pack3d.md). Component i gets its share of n by number, proportional
// to v_i / mu3_i (Eq. 15: v_i its volume, mu3_i its mean D^3 by number),
// rounded by largest remainders so that the counts sum to n; its n_i
// spheres sit at the quantiles (j - 1/2) / n_i, j = 1..n_i, of its number
// CDF (Shape::number_quantile).
#pragma once

#include <cstdint>
#include <vector>

#include "distribution/distribution.hpp"
#include "common/status.hpp"

namespace rcpack {

// Spheres in a component below this draw a warning (RCPACK_PACK3D_FEW_SPHERES).
constexpr std::int64_t kFewSpheres = 10;
// The box side the finite-size warning is given at (RCPACK_PACK3D_PHI_LIMIT):
// a largest sphere above a quarter of it draws the warning. The packer's
// own rule refuses a largest sphere above pack3d::kLargestDiameter (0.48) of
// the box side at phi = 1 (0.434 of it at this phi): below half the box at
// any phi a packing reaches (minimum image), with room for its lists.
constexpr double kSpheresPhiLimit = 0.74;

struct SphereReport {
    bool few_spheres = false;   // a component of positive volume has 1 .. kFewSpheres - 1 spheres
    bool finite_size = false;   // the largest diameter exceeds box/4 at kSpheresPhiLimit
    std::int64_t n_min = 0;     // an n from which on every n gives a sphere to every component
                                // of positive volume and keeps the packer's box rule
                                // (the least such n, or a little above it: the .cpp)
    double box_ratio = 0.0;     // largest diameter / box side at kSpheresPhiLimit
};

// diameters: n values, component by component in the order added (counts
// of each), each component's spheres largest first (or null: counts and
// report only); counts: one per component, in order (or null); report:
// required. Statuses: null_pointer (report), n_out_of_range (n < 2, n >=
// 2^31 - 1, or n < report->n_min; report->n_min is then set),
// empty_distribution, out_of_range (a component whose number distribution
// has no finite total, or diameters that are not normal doubles or span
// more than kDiameterRatioMax), out_of_memory.
Status sphere_diameters(const Distribution& dist, std::int64_t n, double* diameters, std::int64_t* counts,
                        SphereReport* report) noexcept;

}  // namespace rcpack
