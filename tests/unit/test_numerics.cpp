// SPDX-License-Identifier: MIT
// Numerics at the extremes that need no extended reference:
// sigma -> 0, continuity in sigma, a randomized sweep of valid and edge
// inputs, length sums at n = 1e9, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "rcpack.h"
#include "packing/summation.hpp"

namespace {

double phi_single(double d43, double sigma, std::int64_t n) {
    rcp_dist* d = nullptr;
    EXPECT_EQ(rcp_dist_create(&d), RCP_SUCCESS);
    EXPECT_EQ(rcp_dist_add_lognormal(d, d43, sigma, 1.0), RCP_SUCCESS);
    double phi = -1;
    EXPECT_EQ(rcp_phi(d, n, &phi), RCP_SUCCESS) << sigma << " " << n;
    rcp_dist_destroy(d);
    return phi;
}

TEST(Numerics, SigmaToZeroIsMonodisperse) {
    for (std::int64_t n : {1, 2, 1000, 64000, 1000000}) {
        const double mono = phi_single(1.0, 0.0, n);
        EXPECT_NEAR(phi_single(1.0, 1e-12, n), mono, 1e-12) << n;
        EXPECT_NEAR(phi_single(1.0, 1e-300, n), mono, 1e-12) << n;
    }
}

// A fine geometric sweep of sigma from 1e-13 to 3, on the exact path
// (n < 1024) and the table path: no jump anywhere. phi(sigma) is smooth with
// |dphi/dsigma| well below 1 (docs/algorithm.md section 4), so a step larger than
// |dsigma| + 1e-12 would be a discontinuity of the code, not of phi.
TEST(Numerics, PhiIsContinuousInSigma) {
    for (std::int64_t n : {999, 20000}) {
        double prev_s = 0.0, prev_phi = phi_single(1.0, 0.0, n);
        for (int k = 0; k <= 300; ++k) {
            const double s = 1e-13 * std::pow(3e13, k / 300.0);
            const double phi = phi_single(1.0, s, n);
            ASSERT_LE(std::fabs(phi - prev_phi), (s - prev_s) + 1e-12)
                << "n " << n << " sigma " << prev_s << " -> " << s;
            prev_s = s;
            prev_phi = phi;
        }
    }
}

// 10,000 random calls mixing valid inputs, edges of the supported range and
// invalid values: every status is a documented one, and status 0 always
// comes with a finite phi in (0, 1) and finite, non-increasing rods.
TEST(Numerics, RandomizedSweepNeverReturnsGarbage) {
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    auto pick = [&](std::initializer_list<double> edges, double lo_exp, double hi_exp) {
        if (rng() % 8 == 0) return *(edges.begin() + rng() % edges.size());
        return std::pow(10.0, lo_exp + (hi_exp - lo_exp) * u(rng));
    };
    int ok_calls = 0;
    for (int trial = 0; trial < 10000; ++trial) {
        rcp_dist* d = nullptr;
        ASSERT_EQ(rcp_dist_create(&d), RCP_SUCCESS);
        const int k = 1 + static_cast<int>(rng() % 3);
        for (int c = 0; c < k; ++c) {
            const double d43 = pick({0.0, -1.0, nan, inf, 1e-300, 1e300, 5e-324, 1.7e308}, -12, 12);
            double sigma = rng() % 3 == 0 ? 0.0 : pick({-0.0, 1e-300, 1e-12, 6.0, 6.0000001, 7.0, nan, inf}, -13, 0.8);
            const double vol = pick({0.0, 1e-300, 1e-15, -1.0, nan, inf, 1e300}, -12, 2);
            const int s = rcp_dist_add_lognormal(d, d43, sigma, vol);
            ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_EINVAL || s == RCP_ERANGE) << s;
        }
        const std::int64_t n = static_cast<std::int64_t>(std::pow(10.0, 3.5 * u(rng)));
        double phi = -1;
        const int s = rcp_phi(d, n, &phi);
        ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_EEMPTY || s == RCP_ERANGE) << rcp_strerror(s);
        if (s == RCP_SUCCESS) {
            ++ok_calls;
            ASSERT_TRUE(std::isfinite(phi) && phi > 0.0 && phi < 1.0) << phi << " trial " << trial;
        } else {
            ASSERT_EQ(phi, -1.0);
        }
        if (n <= 64) {
            std::vector<double> rods(static_cast<std::size_t>(n), -2.0);
            const int r = rcp_rods(d, n, rods.data());
            ASSERT_TRUE(r == RCP_SUCCESS || r == RCP_EEMPTY || r == RCP_ERANGE) << rcp_strerror(r);
            if (r == RCP_SUCCESS) {
                for (std::int64_t i = 0; i < n; ++i) {
                    ASSERT_TRUE(std::isfinite(rods[i]) && rods[i] > 0.0) << rods[i];
                    if (i) ASSERT_LE(rods[i], rods[i - 1]);
                }
            } else {
                for (double x : rods) ASSERT_EQ(x, -2.0);
            }
        }
        rcp_dist_destroy(d);
    }
    EXPECT_GT(ok_calls, 3000);  // the sweep exercises the valid range too
}

// Rod-length sums as the packer forms them (blocks of 256: pairwise inside,
// Neumaier across) stay exact to 1e-13 relative over 1e9 terms. The terms
// 1 + (i mod 1000) 2^-40 are exact doubles with an exactly known sum; a plain
// running sum loses their low bits entirely (relative error ~1e-4).
TEST(Numerics, LengthSumsAtOneBillionTerms) {
    const std::int64_t n = 1000000000;
    rcpack::BlockSum sum;
    double block[256];
    std::int64_t i = 0;
    while (i < n) {
        const int m = static_cast<int>(std::min<std::int64_t>(256, n - i));
        for (int k = 0; k < m; ++k) block[k] = 1.0 + std::ldexp(static_cast<double>((i + k) % 1000), -40);
        sum.add_block(block, m);
        i += m;
    }
    // exact: n + 2^-40 * sum_i (i mod 1000) = n + 2^-40 * (n/1000) * 499500
    const long double exact = static_cast<long double>(n) + std::ldexp(static_cast<long double>(n / 1000) * 499500.0L, -40);
    EXPECT_LT(std::fabs(static_cast<long double>(sum.value()) - exact) / exact, 1e-13L);
}

TEST(Numerics, DeterministicAcrossCalls) {
    rcp_dist* d = nullptr;
    ASSERT_EQ(rcp_dist_create(&d), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(d, 1.0, 1.7, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_mono(d, 40.0, 0.2), RCP_SUCCESS);
    double a = 0, b = 0;
    ASSERT_EQ(rcp_phi(d, 100000, &a), RCP_SUCCESS);
    ASSERT_EQ(rcp_phi(d, 100000, &b), RCP_SUCCESS);
    EXPECT_EQ(a, b);
    std::vector<double> r1(5000), r2(5000);
    ASSERT_EQ(rcp_rods(d, 5000, r1.data()), RCP_SUCCESS);
    ASSERT_EQ(rcp_rods(d, 5000, r2.data()), RCP_SUCCESS);
    EXPECT_EQ(r1, r2);
    rcp_dist_destroy(d);
}

}  // namespace
