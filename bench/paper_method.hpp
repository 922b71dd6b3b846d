// SPDX-License-Identifier: MIT
// THE PAPER'S METHOD, for side-by-side timing only (not the library):
// Farr (2013) as printed, for a single lognormal (or monodisperse) component:
//   - F(L) by Eq. 26 as printed, 1 + (L^2/2D0^2) e^(-2 sigma^2) erfc(..) - erfc(..)/2
//     (Eq. 30 for sigma = 0), with Boost.Math erfc (same policy as the library);
//   - each rod of Eq. 24 by bisection on L, from [0, 64 d43], until the
//     midpoint equals an end (full double precision);
//   - a binary heap of gaps (std::priority_queue), docs/algorithm.md section 2.
#pragma once

#include <cstdint>
#include <vector>

namespace paper {

double cdf_eq26(double L, double d43, double sigma);
std::vector<double> rods_bisection(double d43, double sigma, std::int64_t n);
double pack_heap(const std::vector<double>& rods, double f);
double phi(double d43, double sigma, std::int64_t n, double f);  // rods_bisection + pack_heap

}  // namespace paper
