// SPDX-License-Identifier: MIT
// Rods and phi against the extended-precision reference:
// tests/reference/extended_reference.hpp (quad precision, bisection) and its
// long double packer. Cases: tests/reference/stiff_cases.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rcpack.h"
#include "reference/extended_reference.hpp"
#include "reference/stiff_cases.hpp"

namespace {

rcp_dist* make(const std::vector<rcref::Comp>& comps) {
    rcp_dist* d = nullptr;
    EXPECT_EQ(rcp_dist_create(&d), RCP_SUCCESS);
    for (const auto& c : comps) EXPECT_EQ(rcp_dist_add_lognormal(d, c.d43, c.sigma, c.volume), RCP_SUCCESS);
    return d;
}

// Every sampled rod within 1e-13 relative of the reference quantile.
TEST(ExtendedReference, RodsWithin1e13OfExtendedQuantiles) {
    for (const stiff::Case& c : stiff::cases()) {
        rcp_dist* d = make(c.comps);
        std::vector<double> rods(static_cast<std::size_t>(c.n));
        ASSERT_EQ(rcp_rods(d, c.n, rods.data()), RCP_SUCCESS) << c.name;
        for (std::int64_t i : stiff::sample_indices(c.n)) {
            const double ref = rcref::ref_rod(c.comps, c.n, i);
            const double ours = rods[static_cast<std::size_t>(i - 1)];
            ASSERT_LE(std::fabs(ours - ref), 1e-13 * ref) << c.name << " n=" << c.n << " rod " << i;
        }
        rcp_dist_destroy(d);
    }
}

// Where F is flat about a rod (just above a monodisperse diameter, with a
// component 30 times larger going on), its condition s / (L f) reaches
// 300 and more: the rounding of F in double, a few ulps of s, would move the
// rod by that many ulps times the condition (1.06e-13 at n = 20000, found by
// review; 3.0e-14 at most with the solver's long double step). Every rod with a
// condition above 8 (from the neighbouring rods: f ~ (1/n) / dL) within
// 1e-13 of the reference.
TEST(ExtendedReference, RodsWhereFIsFlat) {
    const std::vector<rcref::Comp> comps = {{1.0, 0.0, 0.5}, {30.0, 0.2, 0.5}, {1000.0, 1.0, 1e-3}};
    for (const std::int64_t n : {std::int64_t(9999), std::int64_t(20000), std::int64_t(30000), std::int64_t(40001),
                                 std::int64_t(60000)}) {
        rcp_dist* d = make(comps);
        std::vector<double> rods(static_cast<std::size_t>(n));
        ASSERT_EQ(rcp_rods(d, n, rods.data()), RCP_SUCCESS);
        rcp_dist_destroy(d);
        int flat = 0;
        for (std::int64_t i = 2; i < n; ++i) {
            const std::size_t k = static_cast<std::size_t>(i - 1);
            const std::int64_t j = 2 * i - 1 <= n ? i - 1 : n - i;
            const double s = (2.0 * static_cast<double>(j) + 1.0) / (2.0 * static_cast<double>(n));
            const double cond = s * static_cast<double>(n) * (rods[k - 1] - rods[k + 1]) / (2.0 * rods[k]);
            if (!(cond > 8.0)) continue;
            ++flat;
            const double ref = rcref::ref_rod(comps, n, i);
            const double err = std::fabs(rods[k] - ref) / ref;
            EXPECT_LE(err, 1e-13) << "n=" << n << " rod " << i << ", condition " << cond;
        }
        EXPECT_GT(flat, 10) << "n=" << n;  // the case has its flat stretch
    }
}

// phi within 1e-12 of the long double reference packer: on our own rods at
// every case size, and end to end (reference rods) at small n.
TEST(ExtendedReference, PhiWithin1e12OfLongDoublePacker) {
    for (const stiff::Case& c : stiff::cases()) {
        if (c.n > 1000000) continue;
        rcp_dist* d = make(c.comps);
        std::vector<double> rods(static_cast<std::size_t>(c.n));
        ASSERT_EQ(rcp_rods(d, c.n, rods.data()), RCP_SUCCESS);
        double phi = -1, packed = -1;
        ASSERT_EQ(rcp_phi(d, c.n, &phi), RCP_SUCCESS);
        ASSERT_EQ(rcp_pack(c.n, rods.data(), RCPACK_GAP_FRACTION, &packed), RCP_SUCCESS);
        EXPECT_EQ(phi, packed) << c.name;
        EXPECT_NEAR(phi, static_cast<double>(rcref::ref_pack(rods, RCPACK_GAP_FRACTION)), 1e-12) << c.name;
        rcp_dist_destroy(d);
    }
    for (double s : {0.0, 1e-8, 0.5, 3.0, 5.0}) {
        const std::vector<rcref::Comp> comps = {{1.0, s, 1.0}};
        rcp_dist* d = make(comps);
        double phi = -1;
        ASSERT_EQ(rcp_phi(d, 150, &phi), RCP_SUCCESS);
        EXPECT_NEAR(phi, static_cast<double>(rcref::ref_phi(comps, 150, 2)), 1e-12) << s;
        rcp_dist_destroy(d);
    }
}

// Scale-free: d43 from 1e-9 to 1e9 gives the d43 = 1 value to 1e-13.
TEST(ExtendedReference, ScaleFreeFrom1eMinus9To1e9) {
    for (double sigma : {0.0, 0.5, 2.0, 5.0}) {
        rcp_dist* unit = make({{1.0, sigma, 1.0}});
        double ref = -1;
        ASSERT_EQ(rcp_phi(unit, 64000, &ref), RCP_SUCCESS);
        for (double d43 : {1e-9, 3.7e-5, 1e-1, 7.0, 1e4, 1e9}) {
            rcp_dist* d = make({{d43, sigma, 1.0}});
            double phi = -1;
            ASSERT_EQ(rcp_phi(d, 64000, &phi), RCP_SUCCESS);
            EXPECT_NEAR(phi, ref, 1e-13) << sigma << " " << d43;
            rcp_dist_destroy(d);
        }
        rcp_dist_destroy(unit);
    }
}

}  // namespace
