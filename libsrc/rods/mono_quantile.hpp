// SPDX-License-Identifier: MIT
// Closed-form rods for a mixture of monodisperse components and samples
// (Eq. 30; a sample is a list of monodisperse points, RodCdf::points):
// on each interval between diameters F is A + B L^2 (and Q is C - B L^2), so
// every quantile is one square root. No erfc, no iteration. Building is
// O(m log m) for m distinct diameters (a sort, then prefix and suffix sums),
// a quantile O(log m) (a binary search for its interval).
#pragma once

#include <cstdint>
#include <vector>

#include "rods/rod_cdf.hpp"
#include "common/status.hpp"

namespace rcpack {

class MonoQuantile {
public:
    // cdf.piecewise_quadratic() must hold.
    static Status build(const RodCdf& cdf, MonoQuantile& out) noexcept;

    // The quantile for s = (2j + 1) / (2n), exact integers a = 2j + 1 and
    // b = 2n: the residual s - A is formed as fma(-A, b, a) / b, so that no
    // digit of the target is lost. Upper: Q(L) = s; lower: F(L) = s.
    double quantile(bool upper, double a, double b) const;

private:
    // Pieces k = 0..m-1: L in [D_{k-1}, D_k) (D_{-1} = 0), where
    // F = A_k + B_k L^2 and Q = C_k - B_k L^2.
    std::vector<double> d_, A_, B_, C_;
    std::vector<double> f_at_, q_at_;  // F(D_k) and Q(D_k)
};

}  // namespace rcpack
