// SPDX-License-Identifier: MIT
// The standard normal's Phi and Phic (libsrc/common/normal.hpp) against a 50-digit
// reference, over the arguments the rod CDF passes them: from Phi near 1 to
// Phic at the edge of underflow.
#include <gtest/gtest.h>

#include <boost/math/special_functions/erf.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cfloat>
#include <cmath>

#include "common/normal.hpp"

namespace {

using Big = boost::multiprecision::cpp_bin_float_50;

// Largest relative error of f(z) = 0.5 erfc(sign z / sqrt 2) over 20,000
// points from z0 to z1, against the reference at the same (rounded) erfc
// argument: the erfc's own error, not the rounding of z / sqrt 2.
template <class F>
double worst_relative_error(F f, double sign, double z0, double z1) {
    double worst = 0.0;
    for (int k = 0; k <= 20000; ++k) {
        const double z = z0 + (z1 - z0) * k / 20000.0;
        const double x = (sign * z) * rcpack::detail::kInvSqrt2;
        const Big ref = 0.5 * boost::math::erfc(Big(x));
        if (ref < DBL_MIN) continue;
        const double got = f(z);
        worst = std::max(worst, static_cast<double>(abs((Big(got) - ref) / ref)));
    }
    return worst;
}

TEST(Normal, PhicWithin4HalfUlpsOf50Digits) {
    // glibc's erfc: 3.2 x 2^-53 at worst here (Boost.Math's double erfc: 4.4).
    // (Phic(38) ~ 3e-316: the last results above DBL_MIN.)
    EXPECT_LE(worst_relative_error([](double z) { return rcpack::normal_q(z); }, 1.0, -8.0, 38.0),
              4.0 * DBL_EPSILON / 2);
}

TEST(Normal, PhiWithin4HalfUlpsOf50Digits) {
    EXPECT_LE(worst_relative_error([](double z) { return rcpack::normal_p(z); }, -1.0, -38.0, 8.0),
              4.0 * DBL_EPSILON / 2);
}

}  // namespace
