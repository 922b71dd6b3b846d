// SPDX-License-Identifier: MIT
// White-box tests of libsrc/convergence: the extrapolation formulas on
// synthetic sequences, the ladder, the resolution rule, the trace of a run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "limit/convergence.hpp"
#include "rods/rod_generator.hpp"  // kMaxRods
#include "packing/rod_packing.hpp"

namespace {

using namespace rcpack;

Distribution dist(std::initializer_list<Component> cs) {
    Distribution d;
    for (const Component& c : cs) EXPECT_EQ(d.add(c), Status::ok);
    return d;
}

TEST(ConvergenceKernel, GeometricSequenceIsExtrapolatedExactly) {
    // y_k = L - c q^k: Aitken is exact, the drift is zero, D = A.
    const double L = 0.8, c = 1e-3, q = 0.6;
    std::vector<double> y;
    for (int k = 0; k < 6; ++k) y.push_back(L - c * std::pow(q, k));
    const SubLadderFit f = fit_subladder(y.data(), 5);
    ASSERT_TRUE(f.aitken_ok);
    ASSERT_TRUE(f.drift_ok);
    // Rounding only: the y_k carry 1e-16, their differences 1e-12 relative,
    // and the drift tail sums some hundred rounded terms.
    EXPECT_NEAR(f.aitken, L, 1e-14);
    EXPECT_NEAR(f.drift, L, 1e-14);
    EXPECT_NEAR(f.estimate, L, 1e-14);
    EXPECT_LT(f.model_err, 1e-15);
}

TEST(ConvergenceKernel, DriftingRatioIsFollowed) {
    // d_k with ratios q_k = 0.7 - 0.01 k: the drift variant sums the tail
    // exactly (until the ratio is clamped at 0), Aitken overshoots.
    std::vector<double> y{0.9};
    double d = 1e-3;
    for (int k = 1; k < 200; ++k) {
        if (k > 1) d *= std::max(0.0, 0.7 - 0.01 * k);
        y.push_back(y.back() + d);
    }
    const double limit = y.back();
    const int m = 6;
    const SubLadderFit f = fit_subladder(y.data(), m);
    ASSERT_TRUE(f.drift_ok);
    ASSERT_TRUE(f.aitken_ok);
    EXPECT_NEAR(f.drift, limit, 1e-12);
    EXPECT_GT(f.aitken, limit + 1e-5);  // constant ratio: too large a tail
    EXPECT_NEAR(f.model_err, kModelWeight * std::fabs(f.aitken - f.drift), 1e-18);
}

TEST(ConvergenceKernel, IrregularSequenceIsNotExtrapolated) {
    const double y[] = {0.70, 0.71, 0.705, 0.7052};  // differences change sign
    const SubLadderFit f = fit_subladder(y, 3);
    EXPECT_FALSE(f.aitken_ok);
    EXPECT_FALSE(f.drift_ok);
    EXPECT_EQ(f.estimate, 0.7052);
    EXPECT_NEAR(f.model_err, kQMax / (1 - kQMax) * 0.005, 1e-15);
    const double slow[] = {0.5, 0.6, 0.695, 0.79};  // ratio ~ 1: beyond kQMax
    EXPECT_FALSE(fit_subladder(slow, 3).aitken_ok);
}

TEST(ConvergenceKernel, LadderRungs) {
    for (std::int64_t n0 : {std::int64_t(1000), std::int64_t(100100), std::int64_t(7)}) {
        EXPECT_EQ(ladder_rung(n0, 0), double(n0));
        EXPECT_EQ(ladder_rung(n0, 1), std::round(n0 * std::sqrt(2.0)));
        for (int j = 0; j < 40; ++j) {
            EXPECT_EQ(ladder_rung(n0, j + 2), 2 * ladder_rung(n0, j));
            EXPECT_LT(ladder_rung(n0, j), ladder_rung(n0, j + 1));
        }
    }
    std::vector<double> phi(kFirstEstimateRung, 0.7);
    double e, err;
    EXPECT_FALSE(ladder_estimate(phi, e, err));
    phi.push_back(0.7);
    EXPECT_TRUE(ladder_estimate(phi, e, err));
    EXPECT_EQ(e, 0.7);
    EXPECT_EQ(err, kErrFloor);  // a constant sequence: only the floor
}

TEST(ConvergenceKernel, ResolutionRule) {
    double n = 0;
    ASSERT_EQ(resolution_rods(dist({{1.0, 0.5, 1.0}}), n), Status::ok);
    EXPECT_EQ(n, kResolvedRods);
    const Distribution b = dist({{1.0, 0.0, 0.5}, {1000.0, 0.0, 0.5}});
    ASSERT_EQ(resolution_rods(b, n), Status::ok);
    EXPECT_EQ(n, 100100);
    std::vector<double> s;
    ASSERT_EQ(surface_shares(b, s), Status::ok);
    EXPECT_GE(n * s[1], kResolvedRods);
    EXPECT_LT((n - 1) * s[1], kResolvedRods);
    // Extreme volumes and diameters: no overflow, shares sum to 1.
    const Distribution x = dist({{1e-6, 0.0, 1e-300}, {1e5, 6.0, 1e300}, {1.0, 1.0, 0.0}});
    ASSERT_EQ(surface_shares(x, s), Status::ok);
    EXPECT_NEAR(s[0] + s[1] + s[2], 1.0, 1e-15);
    EXPECT_EQ(s[2], 0.0);
    EXPECT_TRUE(std::isfinite(s[0]) && std::isfinite(s[1]));
    // Huge volumes: shares relative to the largest, no overflow of their sum.
    ASSERT_EQ(resolution_rods(dist({{1.0, 0.0, 1e308}, {1000.0, 0.0, 1e308}}), n), Status::ok);
    EXPECT_EQ(n, 100100);
    // Components below 1e-6 of the volume are ignored, however few rods they get.
    ASSERT_EQ(resolution_rods(dist({{1.0, 0.0, 1.0}, {1e12, 0.0, 1e-300}, {1e12, 0.0, 9e-7}}), n), Status::ok);
    EXPECT_EQ(n, kResolvedRods);
    // The widest supported ratio: a start beyond any ladder (1e14 rods).
    ASSERT_EQ(resolution_rods(dist({{1.0, 0.0, 1.0}, {1e12, 0.0, 1.0}}), n), Status::ok);
    EXPECT_GT(n, 1e14);
    EXPECT_LT(n, 1.01e14);
    EXPECT_EQ(resolution_rods(dist({{1.0, 0.5, 0.0}}), n), Status::empty_distribution);
    std::int64_t counts[1];
    EXPECT_EQ(component_rods(dist({{1.0, 0.5, 0.0}}), 10, counts), Status::empty_distribution);
}

// The automatic cap: rung 12 of the ladder, at least 2^26, at most the
// memory's rods and kMaxRods.
TEST(ConvergenceKernel, AutomaticCap) {
    const std::int64_t lots = std::int64_t(1) << 40;
    EXPECT_EQ(auto_cap(1000, lots), kAutoCapMin);                   // 64000 < 2^26
    EXPECT_EQ(auto_cap(10000101, lots), 640006464);                  // 64 N_0: the ratio-1e5 mixture
    EXPECT_EQ(auto_cap(10000101, lots), static_cast<std::int64_t>(ladder_rung(10000101, kAutoCapRung)));
    EXPECT_EQ(auto_cap(10000101, 300000000), 300000000);             // memory bounds it
    EXPECT_EQ(auto_cap(1e11, lots), kMaxRods);                       // and kMaxRods
    EXPECT_EQ(auto_cap(1e30, lots), kMaxRods);
    EXPECT_EQ(auto_cap(1000, 0), 1);                                 // never below 1
    // Beyond the first error bar for every N_0 that memory allows.
    for (double n0 : {1e3, 1e5, 1e6, 1e7, 1e8})
        EXPECT_GE(static_cast<double>(auto_cap(n0, lots)), ladder_rung(static_cast<std::int64_t>(n0), kFirstEstimateRung));
}

TEST(ConvergenceKernel, TraceOfARun) {
    const Distribution b = dist({{1.0, 0.0, 0.5}, {1000.0, 0.0, 0.5}});
    ConvergedResult r;
    std::vector<Rung> trace;
    ASSERT_EQ(phi_converged(b, 0.7654, 1e-4, 100000000, r, &trace), Status::ok);
    ASSERT_GE(trace.size(), std::size_t(kFirstEstimateRung + 1));
    EXPECT_EQ(trace[0].n, 100100);
    std::vector<double> phis;
    for (std::size_t j = 0; j < trace.size(); ++j) {
        EXPECT_EQ(double(trace[j].n), ladder_rung(100100, int(j)));
        double p = 0;
        ASSERT_EQ(phi_of(b, trace[j].n, 0.7654, p), Status::ok);
        EXPECT_EQ(trace[j].phi, p);
        phis.push_back(p);
        EXPECT_EQ(trace[j].has_estimate, int(j) >= kFirstEstimateRung);
        if (trace[j].has_estimate) {
            double e, err;
            ASSERT_TRUE(ladder_estimate(phis, e, err));
            EXPECT_EQ(trace[j].estimate, e);
            EXPECT_EQ(trace[j].err, err);
            // It stops at the first rung that meets the tolerance.
            EXPECT_EQ(err <= 1e-4, j + 1 == trace.size());
        }
    }
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.n_used, trace.back().n);
    EXPECT_EQ(r.phi, trace.back().estimate);
    EXPECT_EQ(r.err, trace.back().err);
}

}  // namespace
