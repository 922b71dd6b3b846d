// The fast paths against the plain ones: the FIFO + heap packer against a
// plain binary heap of gaps, and table / closed-form rods against exact
// per-rod solves (white-box, on the kernels).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <queue>
#include <random>
#include <vector>

#include "distribution.hpp"
#include "kernel_util.hpp"
#include "packer.hpp"
#include "rod_cdf.hpp"
#include "rod_generator.hpp"

namespace {

using rcpack::Status;

// docs/algorithm.md section 2 with std::priority_queue, plain sums.
double plain_heap_phi(const std::vector<double>& rods, double f) {
    std::priority_queue<double> gaps;
    long double line = rods[0] * (1.0L + f), total = rods[0];
    gaps.push(f * rods[0]);
    for (std::size_t i = 1; i < rods.size(); ++i) {
        const double L = rods[i], g = gaps.top();
        gaps.pop();
        total += L;
        if (g >= L * (1.0 + 2.0 * f)) {
            gaps.push(f * L);
            gaps.push(g - L - f * L);
        } else {
            line += L * (1.0 + 2.0 * f) - g;
            gaps.push(f * L);
            gaps.push(f * L);
        }
    }
    return static_cast<double>(total / line);
}

// 1000 random rod sets: random lengths over many decades, runs of exact ties,
// zero-length rods at the end, random f; sorted non-increasing.
TEST(FastPacker, MatchesPlainHeapOnRandomRodSets) {
    std::mt19937_64 rng(12345);
    for (int set = 0; set < 1000; ++set) {
        const int n = 1 + static_cast<int>(rng() % 3000);
        const double decades = static_cast<double>(rng() % 8);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<double> rods;
        while (static_cast<int>(rods.size()) < n) {
            const double L = std::pow(10.0, -decades * u(rng));
            const int ties = (rng() % 4 == 0) ? 1 + static_cast<int>(rng() % 20) : 1;
            for (int t = 0; t < ties && static_cast<int>(rods.size()) < n; ++t) rods.push_back(L);
        }
        std::sort(rods.rbegin(), rods.rend());
        if (set % 5 == 0)  // zero-length rods
            for (int z = 0; z < 1 + static_cast<int>(rng() % 10) && rods.size() > 1; ++z) rods[rods.size() - 1 - z] = 0.0;
        if (set % 7 == 0) std::fill(rods.begin(), rods.end(), rods[0]);  // all equal
        const double f = set % 3 == 0 ? 0.7654 : 2.0 * u(rng);
        double phi = -1;
        ASSERT_EQ(rcpack::pack_rods(static_cast<std::int64_t>(rods.size()), rods.data(), f, phi), Status::ok);
        ASSERT_NEAR(phi, plain_heap_phi(rods, f), 1e-13) << "set " << set << " n " << n << " f " << f;
    }
}

// Caller-owned workspace gives the same phi as an internal allocation.
TEST(FastPacker, CallerWorkspaceGivesSamePhi) {
    std::vector<double> rods;
    for (int i = 0; i < 5000; ++i) rods.push_back(1.0 / (1.0 + 0.01 * i));
    std::vector<double> work(static_cast<std::size_t>(rcpack::Packer::workspace_doubles(5000)), -7.0);
    double a = -1, b = -1;
    ASSERT_EQ(rcpack::pack_rods(5000, rods.data(), 0.7654, a), Status::ok);
    ASSERT_EQ(rcpack::pack_rods(5000, rods.data(), 0.7654, b, work.data()), Status::ok);
    EXPECT_EQ(a, b);
}

struct Case {
    std::vector<rcpack::Component> comps;
    std::int64_t n;
};


// Table rods equal exact per-rod solves to 1e-13 relative, over single
// lognormals, mixtures with monodisperse kinks and widely separated sizes.
TEST(FastRods, TableMatchesExactSolves) {
    const Case cases[] = {
        {{{1.0, 0.5, 1.0}}, 20000},
        {{{1.0, 1.0, 1.0}}, 5000},
        {{{1.0, 3.0, 1.0}}, 20000},
        {{{1.0, 5.0, 1.0}}, 8000},
        {{{1.0, 1e-4, 1.0}}, 8000},
        {{{1.0, 0.3, 0.5}, {2.0, 0.0, 0.5}}, 16000},
        {{{1.0, 0.0, 0.5}, {30.0, 0.2, 0.5}, {1000.0, 1.0, 1e-3}}, 30000},
        {{{1.0, 0.1, 1.0}, {1e6, 0.5, 1.0}}, 20000},
    };
    for (const Case& c : cases) {
        rcpack::Distribution d;
        for (const auto& comp : c.comps) ASSERT_EQ(d.add(comp), Status::ok);
        rcpack::RodCdf cdf;
        ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
        const std::vector<double> fast = generate(cdf, c.n, true), exact = generate(cdf, c.n, false);
        double worst = 0;
        std::int64_t at = 0;
        for (std::int64_t i = 0; i < c.n; ++i) {
            const double e = std::fabs(fast[i] - exact[i]) / exact[i];
            if (e > worst) worst = e, at = i;
        }
        EXPECT_LT(worst, 1e-13) << "rod " << at << " of " << c.n << ", first sigma " << c.comps[0].sigma;
        for (std::int64_t i = 1; i < c.n; ++i) ASSERT_LE(fast[i], fast[i - 1]);
    }
}

// Monodisperse mixtures: the closed form (taken with or without tables)
// against the defining equation F(L_i) = s_i (Eq. 30).
TEST(FastRods, MonoClosedFormInvertsEq30) {
    rcpack::Distribution d;
    ASSERT_EQ(d.add({1.0, 0.0, 0.3}), Status::ok);
    ASSERT_EQ(d.add({2.5, 0.0, 0.5}), Status::ok);
    ASSERT_EQ(d.add({7.0, 0.0, 0.2}), Status::ok);
    rcpack::RodCdf cdf;
    ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
    const std::int64_t n = 10001;
    const std::vector<double> r = generate(cdf, n, true);
    for (std::int64_t i = 1; i <= n; ++i) {
        const bool upper = 2 * i - 1 <= n;
        const double s = double(2 * (upper ? i - 1 : n - i) + 1) / double(2 * n);
        const double L = r[static_cast<std::size_t>(i - 1)];
        const double residual = upper ? cdf.tail(L) - s : cdf.cdf(L) - s;
        // A rod within k ulps leaves a residual of about k ulps times L dF/dL
        // (plus the rounding of F or Q itself, a few ulps of s).
        const double tol = 4 * 0x1p-52 * (L * cdf.density(L) + s);
        ASSERT_LT(std::fabs(residual), tol) << i;
    }
}

}  // namespace
