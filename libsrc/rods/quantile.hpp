// SPDX-License-Identifier: MIT
// The exact quantile of the rod CDF: the L with Q(L) = s (upper half) or
// F(L) = s (lower half), by safeguarded Newton (Numerical Recipes' rtsafe;
// the step taken on ln F or ln Q against ln L) inside a bracket, with
// geometric bisection while the bracket spans more than a factor 4. Ends at
// a step below an ulp, or with a Halley step whose error (from the rod
// CDF's d2F/dx2 and d3F/dx3, x = ln L) is below a quarter ulp with no kink
// of F crossed: from a start within about 1e-5, one evaluation. Converges
// for any bracket [lo, hi] that contains the root; accurate to about one ulp
// of L beyond the conditioning of F. Where F is flat about the root
// (s / (L dF/dL) > 32), lognormal and monodisperse components get one more
// Newton step on F in long double, which takes F's rounding out of the
// root's error (the rounding of s itself remains).
//
// Why not boost::math::tools::newton_raphson_iterate: in Boost 1.74 its
// bisection fallback is arithmetic (slow over brackets of many decades) and
// it throws when rounding noise makes both bracket ends look alike.
#pragma once

#include "rods/rod_cdf.hpp"
#include "common/status.hpp"

namespace rcpack {

// lo < hi, lo > 0, with g(lo) <= 0 <= g(hi) for g = s - Q or F - s. guess is
// clamped into the bracket. internal_error if 200 iterations do not converge.
// density (if not null): dF/dL at L (from the last evaluation, carried to L
// by the last step's expansion where that step is a Halley finish).
Status solve_quantile(const RodCdf& cdf, bool upper, double s, double lo, double hi, double guess,
                      double& L, double* density = nullptr);

}  // namespace rcpack
