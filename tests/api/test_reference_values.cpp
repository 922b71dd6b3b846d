// SPDX-License-Identifier: MIT
// The values of docs/algorithm.md section 3-4, and small N derived by hand.
#include <cmath>

#include "test_util.hpp"

namespace {
constexpr double f = RCPACK_GAP_FRACTION;

struct Row {
    double sigma;
    std::int64_t n;
    double expected;
};

// docs/algorithm.md section 3, Table 1, "these rules" column (12 digits).
TEST(ReferenceValues, Table1) {
    const Row rows[] = {
        {0.0, 16000, 0.643485469177}, {0.5, 16000, 0.707259088814}, {1.0, 16000, 0.801351148960},
        {0.0, 64000, 0.643485444287}, {0.5, 64000, 0.707262653832}, {1.0, 64000, 0.801379854980},
    };
    for (const Row& r : rows) {
        const double phi = phi_of({{1.0, r.sigma, 1.0}}, r.n);
        EXPECT_NEAR(phi, r.expected, 1e-9) << "sigma=" << r.sigma << " N=" << r.n;
    }
}

// docs/algorithm.md section 4, N = 1000 column (9 digits).
TEST(ReferenceValues, ConvergenceRowsAtN1000) {
    const Row rows[] = {
        {0.5, 1000, 0.707199838}, {1.0, 1000, 0.800991596}, {2.0, 1000, 0.919504993}, {3.0, 1000, 0.964282304}};
    for (const Row& r : rows)
        EXPECT_NEAR(phi_of({{1.0, r.sigma, 1.0}}, r.n), r.expected, 1e-9) << "sigma=" << r.sigma;
}

// docs/algorithm.md section 3, Table 2 (R = d43_b / d43_a = 2, w = 0.5), N = 16000.
// docs/algorithm.md prints 5 digits; the full-precision values are from the
// independent reference tests/reference/rp_reference.py ("table" command),
// which reproduces every printed digit of docs/algorithm.md.
TEST(ReferenceValues, Table2) {
    struct Mix {
        double sa, sb, w;
        double printed, full;
    };
    const Mix rows[] = {
        {0.0, 0.0, 0.0, 0.64349, 0.643485469176955}, {0.3, 0.0, 0.0, 0.67131, 0.671311971283231},
        {0.0, 0.0, 0.5, 0.67576, 0.675762514657158}, {0.3, 0.0, 0.5, 0.70236, 0.702364958081758},
        {0.0, 0.3, 0.5, 0.67396, 0.673960844710874}, {0.3, 0.3, 0.5, 0.69898, 0.698980441422446},
    };
    for (const Mix& m : rows) {
        DistPtr d = make_dist({});
        ASSERT_EQ(rcp_dist_add_lognormal(d.get(), 1.0, m.sa, 1.0 - m.w), RCP_SUCCESS);
        if (m.w > 0) ASSERT_EQ(rcp_dist_add_lognormal(d.get(), 2.0, m.sb, m.w), RCP_SUCCESS);
        const double phi = phi_of(d.get(), 16000);
        EXPECT_NEAR(phi, m.full, 1e-9) << m.sa << " " << m.sb << " " << m.w;
        EXPECT_NEAR(phi, m.printed, 5e-6) << m.sa << " " << m.sb << " " << m.w;
    }
}

TEST(SmallN, OneRodIsExactlyOneOverOnePlusF) {
    for (double sigma : {0.0, 0.5, 3.0}) {
        const double phi = phi_of({{1.0, sigma, 1.0}}, 1);
        EXPECT_EQ(phi, 1.0 / (1.0 + f)) << sigma;
    }
    EXPECT_NEAR(phi_of({{1.0, 0.5, 1.0}}, 1), 0.566443865413, 1e-12);
}

// N = 2: rods L1 >= L2, gap f L1. If L2 (1 + 2f) > f L1 the gap widens to
// L2 (1 + 2f): line = L1 (1 + f) + L2 (1 + 2f) - f L1 = L1 + L2 (1 + 2f).
TEST(SmallN, TwoRodsByHand) {
    DistPtr d = make_dist({{1.0, 0.5, 1.0}});
    const std::vector<double> L = rods_of(d.get(), 2);
    // Eq. 24 targets 3/4 and 1/4; the rods are checked against the reference
    // quantiles of rp_reference.py ("rods 0.5 2").
    EXPECT_NEAR(L[0], 0.6724121183078939, 1e-14);
    EXPECT_NEAR(L[1], 0.2789594207363282, 1e-14);
    ASSERT_GT(L[1] * (1 + 2 * f), f * L[0]);  // the widening case
    const double hand = (L[0] + L[1]) / (L[0] + L[1] * (1 + 2 * f));
    EXPECT_NEAR(phi_of(d.get(), 2), hand, 1e-15);
    EXPECT_NEAR(hand, 0.690198585687584, 1e-12);
}

// N = 3: both later rods widen (checked): rod 2 widens the gap f L1, leaving
// gaps f L2, f L2; rod 3 widens one of them. Line = L1 + L2 (1+f) + L3 (1+2f).
TEST(SmallN, ThreeRodsByHand) {
    DistPtr d = make_dist({{1.0, 0.5, 1.0}});
    const std::vector<double> L = rods_of(d.get(), 3);
    EXPECT_NEAR(L[0], 0.7984948526722562, 1e-14);
    EXPECT_NEAR(L[1], 0.4435702139950032, 1e-14);
    EXPECT_NEAR(L[2], 0.22243134693694833, 1e-14);
    ASSERT_GT(L[1] * (1 + 2 * f), f * L[0]);
    ASSERT_GT(L[2] * (1 + 2 * f), f * L[1]);
    const double hand = (L[0] + L[1] + L[2]) / (L[0] + L[1] * (1 + f) + L[2] * (1 + 2 * f));
    EXPECT_NEAR(phi_of(d.get(), 3), hand, 1e-15);
    EXPECT_NEAR(hand, 0.682907153798129, 1e-12);
}

}  // namespace
