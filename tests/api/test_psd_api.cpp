// SPDX-License-Identifier: MIT
// The component kinds beyond the lognormal through the public API: statuses of
// bad tables, samples and parameters (and that a rejected call changes
// nothing), the tabulated lognormal, a narrow class, a sample of 1e6
// diameters, mixtures of every kind, a randomized sweep. The file reader is
// tests/api/test_psd_text.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "rcpack.h"

#ifndef RCPACK_TEST_DATA_DIR
#error "RCPACK_TEST_DATA_DIR must name tests/data"
#endif

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

struct Dist {
    rcp_dist* d = nullptr;
    Dist() { EXPECT_EQ(rcp_dist_create(&d), RCP_SUCCESS); }
    ~Dist() { rcp_dist_destroy(d); }
    Dist(const Dist&) = delete;
    Dist& operator=(const Dist&) = delete;
    double phi(std::int64_t n) const {
        double p = -1;
        EXPECT_EQ(rcp_phi(d, n, &p), RCP_SUCCESS);
        return p;
    }
    std::vector<double> rods(std::int64_t n) const {
        std::vector<double> r(static_cast<std::size_t>(n), -1.0);
        EXPECT_EQ(rcp_rods(d, n, r.data()), RCP_SUCCESS);
        return r;
    }
};

// The volume fractions of a lognormal (volume median Dv, width sigma) in
// geometric classes over [Dv e^-7sigma, Dv e^6sigma] (the surface-weighted
// distribution sits sigma^2 lower in ln D than the volume-weighted one).
void tabulate_lognormal(double d43, double sigma, int m, std::vector<double>& edges, std::vector<double>& shares) {
    const double lnDv = std::log(d43) - 0.5 * sigma * sigma, lo = lnDv - 7 * sigma, hi = lnDv + 6 * sigma;
    edges.resize(m + 1);
    shares.resize(m);
    for (int k = 0; k <= m; ++k) edges[k] = std::exp(lo + (hi - lo) * k / m);
    for (int k = 0; k < m; ++k) {
        const double a = (std::log(edges[k]) - lnDv) / sigma, b = (std::log(edges[k + 1]) - lnDv) / sigma;
        shares[k] = 0.5 * (std::erfc(-b / std::sqrt(2.0)) - std::erfc(-a / std::sqrt(2.0)));
    }
}

// ---- Statuses ----------------------------------------------------------------

TEST(PsdApi, NewStatusesHaveDistinctMessages) {
    std::set<std::string> seen;
    for (int c = 0; c >= -10; --c) seen.insert(rcp_strerror(c));
    seen.insert(rcp_strerror(-1000));  // "unknown"
    for (int c : {RCP_EEDGES, RCP_ESHARES, RCP_ESAMPLE, RCP_ECOUNT}) {
        ASSERT_NE(rcp_strerror(c), nullptr);
        EXPECT_TRUE(seen.insert(rcp_strerror(c)).second) << c;
    }
    EXPECT_EQ(std::set<int>({RCP_EEDGES, RCP_ESHARES, RCP_ESAMPLE, RCP_ECOUNT}).size(), 4u);
}

// Each bad call gets the status naming its problem and leaves the
// distribution exactly as it was (same rods, bit for bit).
TEST(PsdApi, BadInputGetsItsStatusAndChangesNothing) {
    Dist d;
    ASSERT_EQ(rcp_dist_add_lognormal(d.d, 1.0, 0.4, 1.0), RCP_SUCCESS);
    const double de[] = {1.0, 2.0, 4.0};
    ASSERT_EQ(rcp_dist_add_sample(d.d, 3, de, nullptr, 0.5), RCP_SUCCESS);
    const std::vector<double> before = d.rods(3001);
    const double phi_before = d.phi(3001);

    const double e_ok[] = {1.0, 2.0, 3.0}, s_ok[] = {0.5, 0.5};
    struct TableCase {
        const char* what;
        std::vector<double> edges, shares;
        std::int64_t n;
        double volume;
        int status;
    };
    const std::vector<TableCase> tables = {
        {"edges decreasing", {1, 3, 2}, {0.5, 0.5}, 2, 1, RCP_EEDGES},
        {"edges equal", {1, 2, 2}, {0.5, 0.5}, 2, 1, RCP_EEDGES},
        {"edge zero", {0, 2, 3}, {0.5, 0.5}, 2, 1, RCP_EEDGES},
        {"edge negative", {-1, 2, 3}, {0.5, 0.5}, 2, 1, RCP_EEDGES},
        {"edge NaN", {1, kNaN, 3}, {0.5, 0.5}, 2, 1, RCP_EEDGES},
        {"edge inf", {1, 2, kInf}, {0.5, 0.5}, 2, 1, RCP_EEDGES},
        {"share negative", {1, 2, 3}, {1.1, -0.1}, 2, 1, RCP_ESHARES},
        {"share NaN", {1, 2, 3}, {kNaN, 0.5}, 2, 1, RCP_ESHARES},
        {"share inf", {1, 2, 3}, {kInf, 0.5}, 2, 1, RCP_ESHARES},
        {"shares sum 0.994", {1, 2, 3}, {0.5, 0.494}, 2, 1, RCP_ESHARES},
        {"shares sum 1.006", {1, 2, 3}, {0.5, 0.506}, 2, 1, RCP_ESHARES},
        {"shares in percent", {1, 2, 3}, {50, 50}, 2, 1, RCP_ESHARES},
        {"shares all zero", {1, 2, 3}, {0, 0}, 2, 1, RCP_ESHARES},
        {"no class", {1}, {}, 0, 1, RCP_ECOUNT},
        {"negative count", {1}, {}, -5, 1, RCP_ECOUNT},
        {"volume negative", {1, 2, 3}, {0.5, 0.5}, 2, -1, RCP_EINVAL},
        {"volume NaN", {1, 2, 3}, {0.5, 0.5}, 2, kNaN, RCP_EINVAL},
        {"span 1e13", {1e-13, 1, 2}, {0.5, 0.5}, 2, 1, RCP_ERANGE},
        {"far from the lognormal", {1e12, 2e12, 3e12}, {0.5, 0.5}, 2, 1, RCP_ERANGE},
    };
    for (const TableCase& c : tables) {
        std::vector<double> edges = c.edges, shares = c.shares;
        shares.push_back(0.0);  // never read beyond n
        EXPECT_EQ(rcp_dist_add_table(d.d, c.n, edges.data(), shares.data(), c.volume), c.status) << c.what;
    }
    EXPECT_EQ(rcp_dist_add_table(nullptr, 2, e_ok, s_ok, 1), RCP_ENULL);
    EXPECT_EQ(rcp_dist_add_table(d.d, 2, nullptr, s_ok, 1), RCP_ENULL);
    EXPECT_EQ(rcp_dist_add_table(d.d, 2, e_ok, nullptr, 1), RCP_ENULL);

    const double D[] = {1.0, 2.0, 3.0}, w[] = {1.0, 1.0, 1.0};
    const double D_zero[] = {1.0, 0.0, 3.0}, D_nan[] = {1.0, kNaN, 3.0}, D_inf[] = {1.0, kInf, 3.0};
    const double w_neg[] = {1.0, -1.0, 1.0}, w_nan[] = {1.0, kNaN, 1.0}, w_zero[] = {0.0, 0.0, 0.0};
    const double D_wide[] = {1e-13, 1.0, 2.0};
    EXPECT_EQ(rcp_dist_add_sample(d.d, 3, D_zero, nullptr, 1), RCP_ESAMPLE);
    EXPECT_EQ(rcp_dist_add_sample(d.d, 3, D_nan, nullptr, 1), RCP_ESAMPLE);
    EXPECT_EQ(rcp_dist_add_sample(d.d, 3, D_inf, w, 1), RCP_ESAMPLE);
    EXPECT_EQ(rcp_dist_add_sample(d.d, 3, D, w_neg, 1), RCP_ESAMPLE);
    EXPECT_EQ(rcp_dist_add_sample(d.d, 3, D, w_nan, 1), RCP_ESAMPLE);
    EXPECT_EQ(rcp_dist_add_sample(d.d, 3, D, w_zero, 1), RCP_ESAMPLE);
    EXPECT_EQ(rcp_dist_add_sample(d.d, 0, D, w, 1), RCP_ECOUNT);
    EXPECT_EQ(rcp_dist_add_sample(d.d, 3, D, w, kInf), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_sample(d.d, 3, D_wide, nullptr, 1), RCP_ERANGE);
    EXPECT_EQ(rcp_dist_add_sample(d.d, 3, nullptr, w, 1), RCP_ENULL);
    EXPECT_EQ(rcp_dist_add_sample(nullptr, 3, D, w, 1), RCP_ENULL);

    EXPECT_EQ(rcp_dist_add_power_law(d.d, 2.0, 1.0, 0.5, 1), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_power_law(d.d, 0.0, 1.0, 0.5, 1), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_power_law(d.d, 0.1, 1.0, kNaN, 1), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_power_law(d.d, 0.1, 1.0, 10.5, 1), RCP_ERANGE);
    EXPECT_EQ(rcp_dist_add_power_law(d.d, 1e-13, 1.0, 0.5, 1), RCP_ERANGE);
    EXPECT_EQ(rcp_dist_add_rosin_rammler(d.d, 1.0, 1.0, 1), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_rosin_rammler(d.d, 1.0, 0.7, 1), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_rosin_rammler(d.d, -1.0, 2.0, 1), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_rosin_rammler(d.d, 1.0, 1.05, 1), RCP_ERANGE);
    EXPECT_EQ(rcp_dist_add_rosin_rammler(d.d, 1.0, 31.0, 1), RCP_ERANGE);
    EXPECT_EQ(rcp_dist_add_rosin_rammler(d.d, 1e13, 2.0, 1), RCP_ERANGE);
    EXPECT_EQ(rcp_dist_add_gaussian(d.d, 1.0, 0.0, 1), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_gaussian(d.d, kInf, 1.0, 1), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_gaussian(d.d, -1.0, 1.0, 1), RCP_ERANGE);
    EXPECT_EQ(rcp_dist_add_gaussian(d.d, 2e6, 1.0, 1), RCP_ERANGE);
    EXPECT_EQ(rcp_dist_add_gaussian(d.d, 1.0, 1.0, -2), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_gaussian(nullptr, 1.0, 1.0, 1), RCP_ENULL);

    EXPECT_EQ(d.rods(3001), before);
    EXPECT_EQ(d.phi(3001), phi_before);
    // The limits are inclusive.
    EXPECT_EQ(rcp_dist_add_rosin_rammler(d.d, 1.0, RCPACK_RR_UNIFORMITY_MIN, 0.1), RCP_SUCCESS);
    EXPECT_EQ(rcp_dist_add_rosin_rammler(d.d, 1.0, RCPACK_RR_UNIFORMITY_MAX, 0.1), RCP_SUCCESS);
    const double e3[] = {1, 2, 3}, s3[] = {0.5, 0.5 * (1 + 0.0099)};
    EXPECT_EQ(rcp_dist_add_table(d.d, 2, e3, s3, 0.1), RCP_SUCCESS);  // sum 1.00495
    EXPECT_NE(d.rods(3001), before);
}

// ---- Values --------------------------------------------------------------------

// A lognormal tabulated into 200 classes (volume uniform in ln D inside each)
// against the analytic lognormal at N = 64,000. The difference is the
// within-class convention (second order in the class width: 1000 classes
// must be more than 16 times closer than 200), not noise.
TEST(PsdApi, TabulatedLognormalIsCloseToAnalytic) {
    const std::int64_t n = 64000;
    for (double sigma : {0.5, 1.0}) {
        Dist ln;
        ASSERT_EQ(rcp_dist_add_lognormal(ln.d, 1.0, sigma, 1.0), RCP_SUCCESS);
        const double exact = ln.phi(n);
        double diff[2];
        int i = 0;
        for (int m : {200, 1000}) {
            std::vector<double> e, s;
            tabulate_lognormal(1.0, sigma, m, e, s);
            Dist t;
            ASSERT_EQ(rcp_dist_add_table(t.d, m, e.data(), s.data(), 1.0), RCP_SUCCESS);
            const double phi = t.phi(n);
            diff[i++] = phi - exact;
            std::printf("sigma %.1f, %4d classes, N = %lld: phi table %.12f, lognormal %.12f, diff %+.3e\n", sigma, m,
                        (long long)n, phi, exact, phi - exact);
        }
        EXPECT_LT(std::fabs(diff[0]), 2e-4) << sigma;
        EXPECT_LT(std::fabs(diff[1]) * 16.0, std::fabs(diff[0])) << sigma;
    }
}

// One narrow class (width 1e-6 relative) is monodisperse to O(1e-6); a sample
// of one repeated diameter, and a power law over a narrow range, too.
TEST(PsdApi, NarrowClassIsCloseToMonodisperse) {
    for (std::int64_t n : {1, 2, 1000, 16000}) {
        Dist mono;
        ASSERT_EQ(rcp_dist_add_mono(mono.d, 3.0, 1.0), RCP_SUCCESS);
        const double ref = mono.phi(n);
        const double e[] = {3.0, 3.0 * (1 + 1e-6)}, s[] = {1.0};
        Dist t;
        ASSERT_EQ(rcp_dist_add_table(t.d, 1, e, s, 1.0), RCP_SUCCESS);
        EXPECT_NEAR(t.phi(n), ref, 3e-6) << n;
        Dist p;
        ASSERT_EQ(rcp_dist_add_power_law(p.d, 3.0, 3.0 * (1 + 1e-6), 0.5, 1.0), RCP_SUCCESS);
        EXPECT_NEAR(p.phi(n), ref, 3e-6) << n;
        const double D[] = {3.0, 3.0, 3.0};
        Dist smp;
        ASSERT_EQ(rcp_dist_add_sample(smp.d, 3, D, nullptr, 1.0), RCP_SUCCESS);
        EXPECT_NEAR(smp.phi(n), ref, 1e-15) << n;
    }
}

// 1e6 diameters drawn from a lognormal (by number: median d43 e^(-7 sigma^2/2))
// give phi within 1e-3 of the analytic lognormal at N = 64,000; adding them is
// fast (one sort), and so are the closed-form rods.
TEST(PsdApi, MillionDiameterSampleIsCloseToAnalytic) {
    const double sigma = 0.5, d43 = 2.0;
    std::mt19937_64 rng(2026);
    std::normal_distribution<double> z(0.0, 1.0);
    std::vector<double> D(1000000);
    for (double& x : D) x = d43 * std::exp(-3.5 * sigma * sigma + sigma * z(rng));
    Dist s, ln;
    ASSERT_EQ(rcp_dist_add_sample(s.d, static_cast<std::int64_t>(D.size()), D.data(), nullptr, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(ln.d, d43, sigma, 1.0), RCP_SUCCESS);
    const double a = s.phi(64000), b = ln.phi(64000);
    std::printf("1e6-diameter sample: phi %.12f, lognormal %.12f, diff %+.3e\n", a, b, a - b);
    EXPECT_NEAR(a, b, 1e-3);
}

// Number weights: a weight k is k copies of the diameter.
TEST(PsdApi, SampleWeightsAreNumberWeights) {
    const double D[] = {1.0, 2.5, 4.0}, w[] = {3.0, 1.0, 2.0};
    const double Dr[] = {1.0, 1.0, 1.0, 2.5, 4.0, 4.0};
    Dist a, b;
    ASSERT_EQ(rcp_dist_add_sample(a.d, 3, D, w, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_sample(b.d, 6, Dr, nullptr, 1.0), RCP_SUCCESS);
    for (std::int64_t n : {1, 5, 5000}) {
        const std::vector<double> ra = a.rods(n), rb = b.rods(n);
        for (std::size_t i = 0; i < ra.size(); ++i) EXPECT_NEAR(ra[i], rb[i], 1e-15 * rb[i]);
    }
}

// Each kind is scale-free: sizes times 1e-6 or 1e6 give the same phi.
TEST(PsdApi, ScaleFree) {
    for (double f : {1e-6, 1.0, 1e6}) {
        std::vector<double> e, s;
        tabulate_lognormal(1.0 * f, 0.7, 50, e, s);
        const double D[] = {1.0 * f, 1.7 * f, 2.2 * f};
        Dist d;
        ASSERT_EQ(rcp_dist_add_table(d.d, 50, e.data(), s.data(), 1.0), RCP_SUCCESS);
        ASSERT_EQ(rcp_dist_add_sample(d.d, 3, D, nullptr, 0.3), RCP_SUCCESS);
        ASSERT_EQ(rcp_dist_add_power_law(d.d, 0.1 * f, 3.0 * f, 0.37, 0.5), RCP_SUCCESS);
        ASSERT_EQ(rcp_dist_add_rosin_rammler(d.d, 2.0 * f, 2.0, 0.5), RCP_SUCCESS);
        ASSERT_EQ(rcp_dist_add_gaussian(d.d, 1.5 * f, 0.5 * f, 0.5), RCP_SUCCESS);
        static double ref = 0.0;
        const double phi = d.phi(20000);
        if (f == 1e-6) ref = phi;
        EXPECT_NEAR(phi, ref, 1e-13) << f;
    }
}

// Mixtures of every kind: rods finite, positive, non-increasing, rcp_phi ==
// rcp_pack of rcp_rods, at small and large N, with and without a sample.
TEST(PsdApi, MixturesOfAllKindsGiveMonotoneFiniteRods) {
    for (int with_sample = 0; with_sample < 2; ++with_sample) {
        Dist d;
        const double e[] = {1.0, 2.0, 3.0, 5.0}, s[] = {0.2, 0.5, 0.3};
        ASSERT_EQ(rcp_dist_add_lognormal(d.d, 1.0, 0.3, 1.0), RCP_SUCCESS);
        ASSERT_EQ(rcp_dist_add_mono(d.d, 4.0, 0.5), RCP_SUCCESS);
        ASSERT_EQ(rcp_dist_add_table(d.d, 3, e, s, 1.0), RCP_SUCCESS);
        ASSERT_EQ(rcp_dist_add_power_law(d.d, 0.1, 10.0, 0.37, 1.0), RCP_SUCCESS);
        ASSERT_EQ(rcp_dist_add_rosin_rammler(d.d, 2.0, 1.5, 1.0), RCP_SUCCESS);
        ASSERT_EQ(rcp_dist_add_gaussian(d.d, 3.0, 1.0, 1.0), RCP_SUCCESS);
        if (with_sample) {
            std::vector<double> D(2000);
            for (std::size_t i = 0; i < D.size(); ++i) D[i] = 0.5 + 0.001 * static_cast<double>(i * 7 % 2000);
            ASSERT_EQ(rcp_dist_add_sample(d.d, 2000, D.data(), nullptr, 1.0), RCP_SUCCESS);
        }
        for (std::int64_t n : {1, 2, 3, 1000, with_sample ? 5000 : 20000}) {
            const std::vector<double> r = d.rods(n);
            for (std::int64_t i = 0; i < n; ++i) {
                ASSERT_TRUE(std::isfinite(r[i]) && r[i] > 0.0) << n << " " << i;
                if (i) ASSERT_LE(r[i], r[i - 1]);
            }
            double packed = -1;
            ASSERT_EQ(rcp_pack(n, r.data(), RCPACK_GAP_FRACTION, &packed), RCP_SUCCESS);
            EXPECT_EQ(d.phi(n), packed) << n;
        }
    }
}

// 1500 random mixtures of the new kinds with parameters at and beyond the
// edges of the supported range: every status documented; success always with
// phi in (0, 1) and finite non-increasing rods.
TEST(PsdApi, RandomizedSweepNeverReturnsGarbage) {
    std::mt19937_64 rng(88);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto logu = [&](double lo, double hi) { return std::pow(10.0, lo + (hi - lo) * u(rng)); };
    int ok = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        Dist d;
        const int k = 1 + static_cast<int>(rng() % 3);
        for (int c = 0; c < k; ++c) {
            const double size = logu(-6, 6), vol = rng() % 10 == 0 ? 0.0 : logu(-8, 2);
            int s = RCP_SUCCESS;
            switch (rng() % 6) {
                case 0: {
                    const int m = 1 + static_cast<int>(rng() % 30);
                    std::vector<double> e(m + 1), sh(m);
                    double x = size, sum = 0;
                    for (int j = 0; j <= m; ++j) e[j] = (x *= 1.0 + logu(-9, 1));
                    for (double& v : sh) sum += (v = rng() % 4 == 0 ? 0.0 : u(rng));
                    for (double& v : sh) v /= sum > 0 ? sum : 1.0;
                    s = rcp_dist_add_table(d.d, m, e.data(), sh.data(), vol);
                    ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_ESHARES || s == RCP_ERANGE) << s;
                    break;
                }
                case 1: {
                    const int m = 1 + static_cast<int>(rng() % 50);
                    std::vector<double> D(m), w(m);
                    for (int j = 0; j < m; ++j) D[j] = size * logu(0, 3 * u(rng)), w[j] = rng() % 5 == 0 ? 0.0 : u(rng);
                    s = rcp_dist_add_sample(d.d, m, D.data(), rng() % 2 ? w.data() : nullptr, vol);
                    ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_ESAMPLE || s == RCP_ERANGE) << s;
                    break;
                }
                case 2:
                    s = rcp_dist_add_power_law(d.d, size, size * logu(-10, 13), 24 * u(rng) - 12, vol);
                    ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_EINVAL || s == RCP_ERANGE) << s;
                    break;
                case 3:
                    s = rcp_dist_add_rosin_rammler(d.d, size, rng() % 4 == 0 ? RCPACK_RR_UNIFORMITY_MIN : 1.0 + logu(-2, 1.6), vol);
                    ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_ERANGE) << s;
                    break;
                case 4:
                    s = rcp_dist_add_gaussian(d.d, rng() % 4 == 0 ? 0.0 : size, size * logu(-7, 1), vol);
                    ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_ERANGE) << s;
                    break;
                default:
                    s = rcp_dist_add_lognormal(d.d, size, 2.0 * u(rng), vol);
                    ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_ERANGE) << s;
            }
        }
        const std::int64_t n = static_cast<std::int64_t>(logu(0, 3.0));
        double phi = -1;
        const int s = rcp_phi(d.d, n, &phi);
        ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_EEMPTY) << rcp_strerror(s) << " trial " << trial;
        if (s == RCP_SUCCESS) {
            ++ok;
            ASSERT_TRUE(std::isfinite(phi) && phi > 0.0 && phi < 1.0) << phi << " trial " << trial;
            if (n <= 200) {
                std::vector<double> r(static_cast<std::size_t>(n), -2.0);
                const int rs = rcp_rods(d.d, n, r.data());
                ASSERT_TRUE(rs == RCP_SUCCESS || rs == RCP_ERANGE) << rs;
                if (rs == RCP_SUCCESS)
                    for (std::int64_t i = 0; i < n; ++i) {
                        ASSERT_TRUE(std::isfinite(r[i]) && r[i] > 0.0) << trial;
                        if (i) ASSERT_LE(r[i], r[i - 1]);
                    }
            }
        } else {
            ASSERT_EQ(phi, -1.0);
        }
    }
    EXPECT_GT(ok, 750);
}

}  // namespace
