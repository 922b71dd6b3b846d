// SPDX-License-Identifier: MIT
// White-box tests of the optimizer's parametrization (libsrc/design/design.hpp):
// every parameter vector maps into the bounded simplex, the starts give the
// weights asked for, and faces and corners are reached exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "design/design.hpp"

namespace {

using rcpack::ShareMap;
using rcpack::Status;

// Deterministic pseudo-random numbers in [-a, a].
struct Lcg {
    std::uint64_t s = 12345;
    double operator()(double a) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        return a * (2.0 * static_cast<double>(s >> 11) / 9007199254740992.0 - 1.0);
    }
};

void expect_in_set(const std::vector<double>& x, const double* lo, const double* up) {
    double sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        EXPECT_GE(x[i], lo ? lo[i] : 0.0) << i;
        EXPECT_LE(x[i], up ? up[i] : 1.0) << i;
        sum += x[i];
    }
    EXPECT_NEAR(sum, 1.0, 4e-16 * x.size());
}

TEST(ShareMap, MapsIntoTheBoundedSimplex) {
    const double lo[] = {0.1, 0.0, 0.05, 0.0, 0.2};
    const double up[] = {0.3, 1.0, 0.15, 0.25, 1.0};
    struct Case {
        const double *lo, *up;
    } cases[] = {{nullptr, nullptr}, {lo, nullptr}, {nullptr, up}, {lo, up}};
    Lcg rnd;
    for (const Case& c : cases) {
        ShareMap m;
        ASSERT_EQ(ShareMap::create(5, c.lo, c.up, m), Status::ok);
        ASSERT_EQ(m.dims(), 4);
        std::vector<double> z(4), x(5);
        for (int t = 0; t < 2000; ++t) {
            for (double& v : z) v = rnd(t < 1000 ? 2.0 : 40.0);
            m.shares(z.data(), x.data());
            expect_in_set(x, c.lo, c.up);
        }
    }
}

TEST(ShareMap, WithoutUpperBoundsSharesAreTheScaledWeights) {
    const double lo[] = {0.1, 0.2, 0.0};
    ShareMap m;
    ASSERT_EQ(ShareMap::create(3, lo, nullptr, m), Status::ok);
    // Angles (a, b): y = (cos^2 a, sin^2 a cos^2 b, sin^2 a sin^2 b).
    const double z[] = {0.7, 1.1};
    std::vector<double> x(3);
    m.shares(z, x.data());
    const double ca = std::cos(0.7), sa = std::sin(0.7), cb = std::cos(1.1), sb = std::sin(1.1);
    const double y[] = {ca * ca, sa * sa * cb * cb, sa * sa * sb * sb};
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(x[i], lo[i] + 0.7 * y[i], 1e-15) << i;
}

TEST(ShareMap, StartsGiveTheWeightsAskedFor) {
    ShareMap m;
    ASSERT_EQ(ShareMap::create(4, nullptr, nullptr, m), Status::ok);
    std::vector<double> z(3), x(4);
    m.start(-1, 0.0, z.data());
    m.shares(z.data(), x.data());
    for (double v : x) EXPECT_NEAR(v, 0.25, 1e-15);
    for (int j = 0; j < 4; ++j) {
        m.start(j, 0.7, z.data());
        m.shares(z.data(), x.data());
        for (int i = 0; i < 4; ++i) EXPECT_NEAR(x[i], i == j ? 0.7 : 0.1, 1e-15) << j << " " << i;
    }
}

TEST(ShareMap, FacesAndCornersAreReachedExactly) {
    ShareMap m;
    ASSERT_EQ(ShareMap::create(3, nullptr, nullptr, m), Status::ok);
    std::vector<double> x(3);
    const double corner1[] = {0.0, 0.3};  // y = (1, 0, 0)
    m.shares(corner1, x.data());
    EXPECT_EQ(x, (std::vector<double>{1.0, 0.0, 0.0}));
    const double face[] = {1.0, 0.0};  // y_3 = 0 exactly
    m.shares(face, x.data());
    EXPECT_EQ(x[2], 0.0);
    EXPECT_GT(x[0], 0.0);
    EXPECT_GT(x[1], 0.0);
}

TEST(ShareMap, CappedWeightsSpillOver) {
    const double up[] = {0.5, 0.5, 1.0};
    ShareMap m;
    ASSERT_EQ(ShareMap::create(3, nullptr, up, m), Status::ok);
    std::vector<double> x(3);
    // y = (1, 0, 0): component 1 capped at 0.5; the rest to the zero-weight
    // components in proportion to their caps (0.5 : 1).
    const double z0[] = {0.0, 0.4};
    m.shares(z0, x.data());
    EXPECT_EQ(x[0], 0.5);
    EXPECT_NEAR(x[1], 0.5 / 3, 1e-16);
    EXPECT_NEAR(x[2], 1.0 / 3, 1e-16);
    // Positive weights: excess of a capped component spread in proportion to y.
    const double z1[] = {0.3, std::atan(1.0)};  // y = (cos^2 0.3, s/2, s/2)
    m.shares(z1, x.data());
    EXPECT_EQ(x[0], 0.5);
    EXPECT_NEAR(x[1], 0.25, 1e-15);
    EXPECT_NEAR(x[2], 0.25, 1e-15);
    // Components whose bounds coincide are not searched.
    const double lo2[] = {0.2, 0.0, 0.0}, up2[] = {0.2, 1.0, 1.0};
    ASSERT_EQ(ShareMap::create(3, lo2, up2, m), Status::ok);
    EXPECT_EQ(m.dims(), 1);
}

TEST(ShareMap, RejectsBadBounds) {
    ShareMap m;
    const double nan = std::nan("");
    EXPECT_EQ(ShareMap::create(0, nullptr, nullptr, m), Status::invalid_value);
    EXPECT_EQ(ShareMap::create(rcpack::kDesignMaxComponents + 1, nullptr, nullptr, m), Status::out_of_range);
    const double bad[][2] = {{-0.1, 0.0}, {nan, 0.0}, {1.5, 0.0}};
    for (const auto& b : bad) {
        EXPECT_EQ(ShareMap::create(2, b, nullptr, m), Status::invalid_value);
        EXPECT_EQ(ShareMap::create(2, nullptr, b, m), Status::invalid_value);
    }
    const double lo[] = {0.6, 0.5}, up[] = {0.4, 0.5};
    EXPECT_EQ(ShareMap::create(2, lo, nullptr, m), Status::invalid_value);  // sum lower > 1
    EXPECT_EQ(ShareMap::create(2, nullptr, up, m), Status::invalid_value);  // sum upper < 1
    const double lo3[] = {0.1, 0.2, 0.7};  // sums to 1 only up to rounding: accepted
    EXPECT_EQ(ShareMap::create(3, lo3, nullptr, m), Status::ok);
    EXPECT_EQ(m.dims(), 2);
}

}  // namespace
