// SPDX-License-Identifier: MIT
// What the component kinds of shape.hpp share inside libsrc: argument
// checks, the exception guard of their make_* functions, the Eval of a
// kind that gives no derivatives in ln L, and the normal interval
// probability of the lognormal and the truncated Gaussian.
#pragma once

#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <limits>
#include <new>

#include "common/special.hpp"
#include "common/status.hpp"
#include "distribution/shape.hpp"

namespace rcpack::shape_detail {

inline bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

// Value and density (each already times the weight) with the interval
// (lo, hi) where F is analytic; d2x and d3x NaN: not given.
inline Shape::Eval without_derivatives(double value, double density, double lo = 0.0, double hi = HUGE_VAL) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    return {value, density, nan, nan, lo, hi};
}

// P(z < Z <= t) for z < t, z <= 0, in long double: 20-point Gauss-Legendre
// where the interval is narrow (phi varies by less than a factor e over it,
// so the rule is exact to rounding), else a difference of tails that does
// not cancel (Phi(z) <= Phi(t) / e), or two halves about 0.
inline long double interval_probability_ld(long double z, long double t) {
    const long double w = t - z;
    if (w * (1.0L + std::fmax(std::fabs(z), std::fabs(t))) < 1.0L)
        return boost::math::quadrature::gauss<long double, 20>::integrate(special::normal_pdf_l, z, t);
    if (t <= 0.0L) return special::normal_q_l(-t) - special::normal_q_l(-z);
    return (0.5L - special::normal_q_l(-z)) + (0.5L - special::normal_q_l(t));
}

// Runs f, turning an escaping exception into a status (the make_* functions
// are noexcept).
template <class F>
Status guard(F&& f) noexcept {
    try {
        return f();
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    } catch (...) {
        return Status::internal_error;
    }
}

}  // namespace rcpack::shape_detail
