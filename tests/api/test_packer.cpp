// SPDX-License-Identifier: MIT
// rcp_pack on hand-made rod sets whose phi follows from docs/algorithm.md 2.
#include <cmath>

#include "test_util.hpp"

namespace {
constexpr double f = RCPACK_GAP_FRACTION;

double pack(const std::vector<double>& rods, double gap = f) {
    double phi = -1.0;
    EXPECT_EQ(rcp_pack(static_cast<std::int64_t>(rods.size()), rods.data(), gap, &phi), RCP_SUCCESS);
    return phi;
}

// n equal rods: every rod after the first widens a gap f L to L (1 + 2f), so
// the line grows by L (1 + f) per rod and phi = 1 / (1 + f) for any n.
TEST(Packer, AllRodsEqual) {
    for (std::size_t n : {1u, 2u, 3u, 10u, 1000u}) {
        EXPECT_NEAR(pack(std::vector<double>(n, 2.5)), 1.0 / (1.0 + f), 1e-15) << n;
    }
}

// Rod 0.1 into gap f = 0.7654 >= 0.1 (1 + 2f) = 0.25308: fits, no widening.
TEST(Packer, RodThatFitsWithoutWidening) {
    EXPECT_NEAR(pack({1.0, 0.1}), 1.1 / (1.0 + f), 1e-15);
    // A second small rod goes into the remainder 0.7654 - 0.1 - 0.07654 and fits too.
    EXPECT_NEAR(pack({1.0, 0.1, 0.1}), 1.2 / (1.0 + f), 1e-15);
}

// Rod 0.5 needs 0.5 (1 + 2f) = 1.2654 > 0.7654: the line grows by the difference.
TEST(Packer, RodThatForcesWidening) {
    const double line = (1.0 + f) + (0.5 * (1 + 2 * f) - f);
    EXPECT_NEAR(pack({1.0, 0.5}), 1.5 / line, 1e-15);
}

// The boundary case g == L (1 + 2f) counts as fitting: the line does not grow.
TEST(Packer, ExactFitIsNoWidening) {
    const double gap = 0.5;                      // f = 0.5: need L (1 + 2f) = 2 L
    EXPECT_EQ(pack({1.0, 0.25}, gap), 1.25 / 1.5);  // 0.5 >= 0.5: fits
}

TEST(Packer, ZeroLengthRodsAddNothing) {
    EXPECT_NEAR(pack({1.0, 0.5, 0.0, 0.0}), pack({1.0, 0.5}), 1e-15);
}

TEST(Packer, ZeroGapFractionPacksDensely) {
    EXPECT_EQ(pack({3.0, 2.0, 1.0}, 0.0), 1.0);
}

// Scaling all rods by any factor leaves phi unchanged (the packer rescales by
// a power of two, so huge and tiny rods neither overflow nor underflow).
TEST(Packer, ScaleFreeIncludingExtremes) {
    const std::vector<double> base = {1.0, 0.7, 0.5, 0.5, 0.2, 0.01};
    const double phi = pack(base);
    for (double s : {1e-300, 1e-6, 1e6, 1e300}) {
        std::vector<double> r = base;
        for (double& x : r) x *= s;
        EXPECT_NEAR(pack(r), phi, 1e-14) << s;
    }
}

// Regression (fuzzing): a subnormal first rod made the power-of-two
// scale overflow and phi NaN with status 0.
TEST(Packer, SubnormalRods) {
    EXPECT_NEAR(pack({5e-324}, 2.0), 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(pack({1e-310, 1e-310}), 1.0 / (1.0 + f), 1e-15);
    EXPECT_NEAR(pack({4e-320, 1e-321, 0.0}), pack({4.0, 0.1, 0.0}), 1e-3);  // subnormals carry few digits
}

}  // namespace
