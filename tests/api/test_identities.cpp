// SPDX-License-Identifier: MIT
// Identities of the definition: pack(rods) == phi, scale-freedom, splitting a
// component, mono == lognormal with sigma 0, non-increasing rods.
#include <cmath>

#include "test_util.hpp"

namespace {

TEST(Identities, PackOfRodsEqualsPhi) {
    for (double sigma : {0.0, 0.3, 1.0, 2.5}) {
        DistPtr d = make_dist({{1.0, sigma, 0.7}, {3.0, 0.2, 0.3}});
        for (std::int64_t n : {1, 2, 7, 1000}) {
            const std::vector<double> rods = rods_of(d.get(), n);
            double phi = -1.0;
            ASSERT_EQ(rcp_pack(n, rods.data(), RCPACK_GAP_FRACTION, &phi), RCP_SUCCESS);
            EXPECT_EQ(phi, phi_of(d.get(), n)) << sigma << " " << n;
        }
    }
}

TEST(Identities, RodsAreNonIncreasing) {
    DistPtr d = make_dist({{1.0, 0.0, 0.5}, {10.0, 1.0, 0.5}});
    const std::vector<double> rods = rods_of(d.get(), 5000);
    for (std::size_t i = 1; i < rods.size(); ++i) ASSERT_LE(rods[i], rods[i - 1]) << i;
    EXPECT_GT(rods.back(), 0.0);
}

TEST(Identities, ScaleFreeDiameters) {
    for (double sigma : {0.0, 0.5, 2.0}) {
        const double phi = phi_of({{1.0, sigma, 1.0}, {4.0, 0.3, 2.0}}, 2000);
        for (double s : {1e-6, 1e6}) {
            EXPECT_NEAR(phi_of({{s, sigma, 1.0}, {4.0 * s, 0.3, 2.0}}, 2000), phi, 1e-12) << s;
        }
    }
}

TEST(Identities, SplittingAComponentIntoHalves) {
    for (double sigma : {0.0, 0.4, 1.5}) {
        const double whole = phi_of({{1.0, sigma, 1.0}, {3.0, 0.0, 0.5}}, 3000);
        const double split = phi_of({{1.0, sigma, 0.5}, {1.0, sigma, 0.5}, {3.0, 0.0, 0.5}}, 3000);
        EXPECT_NEAR(split, whole, 1e-12) << sigma;
    }
}

TEST(Identities, MonoEqualsLognormalWithZeroSigma) {
    rcp_dist *a = nullptr, *b = nullptr;
    ASSERT_EQ(rcp_dist_create(&a), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_create(&b), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_mono(a, 2.0, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_mono(a, 5.0, 3.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(b, 2.0, 0.0, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(b, 5.0, 0.0, 3.0), RCP_SUCCESS);
    EXPECT_EQ(rods_of(a, 999), rods_of(b, 999));
    EXPECT_EQ(phi_of(a, 999), phi_of(b, 999));
    rcp_dist_destroy(a);
    rcp_dist_destroy(b);
}

// Monodisperse rods are D sqrt(target) (Eq. 30 inverted), to 3 ulps: the
// solver stops at a 2-ulp bracket, and sqrt(target) has a rounding of its own.
TEST(Identities, MonodisperseRodsAreSquareRoots) {
    DistPtr d = make_dist({{3.0, 0.0, 1.0}});
    const std::int64_t n = 100;
    const std::vector<double> rods = rods_of(d.get(), n);
    for (std::int64_t i = 1; i <= n; ++i) {
        const double target = double(2 * n - 2 * i + 1) / double(2 * n);
        EXPECT_NEAR(rods[i - 1], 3.0 * std::sqrt(target), 3.0 * std::sqrt(target) * 0x3p-52) << i;
    }
}

// A zero-volume component is present but carries no weight.
TEST(Identities, ZeroVolumeComponentIsIgnored) {
    EXPECT_EQ(phi_of({{1.0, 0.5, 1.0}, {100.0, 0.1, 0.0}}, 500), phi_of({{1.0, 0.5, 1.0}}, 500));
}

}  // namespace
