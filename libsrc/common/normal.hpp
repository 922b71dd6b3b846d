// SPDX-License-Identifier: MIT
// The standard normal distribution. Phi and Phic in double from the C
// library's erfc (glibc: within 1.6 ulp of a 50-digit reference over the
// range the kernels use, tests/unit/test_normal.cpp; Boost.Math's double
// erfc, within 2.2 ulp, costs 1.6 times as much: it splits the argument to
// evaluate exp(-x^2) in two exps). The inverse from Boost.Math, with a policy
// that never throws (underflow returns 0) so that no exception can reach the
// C ABI, evaluated in double.
#pragma once

#include <cmath>

#include <boost/math/special_functions/erf.hpp>
#include <boost/math/policies/policy.hpp>

namespace rcpack {

namespace detail {
using namespace boost::math::policies;
using NoThrow = policy<domain_error<errno_on_error>, pole_error<errno_on_error>,
                       overflow_error<errno_on_error>, underflow_error<ignore_error>,
                       evaluation_error<errno_on_error>, promote_double<false>>;
constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kSqrt2 = 1.41421356237309504880;
}  // namespace detail

// Phi(z) = P(Z <= z)
inline double normal_p(double z) {
    return 0.5 * std::erfc(-z * detail::kInvSqrt2);
}
// Phic(z) = P(Z > z) = 1 - Phi(z), computed directly
inline double normal_q(double z) {
    return 0.5 * std::erfc(z * detail::kInvSqrt2);
}
// z with Phic(z) = q, 0 < q < 1
inline double normal_q_inv(double q) {
    return detail::kSqrt2 * boost::math::erfc_inv(2.0 * q, detail::NoThrow());
}

}  // namespace rcpack
