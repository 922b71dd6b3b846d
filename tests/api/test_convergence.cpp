// SPDX-License-Identifier: MIT
// Error control through the C API: rcp_phi_converged,
// rcp_component_rods, rcp_phi_lognormal_fit. The coverage test checks the
// error bar against the limits of tests/reference/convergence_limits.csv
// (made by tests/reference/limits.cpp, N up to 1.3e8).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "reference/convergence_cases.hpp"
#include "test_util.hpp"

namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();
constexpr double sentinel = 42.0;
constexpr int64_t isentinel = 4242;

struct Limit {
    double phi, u;
};

std::map<std::string, Limit> load_limits() {
    std::map<std::string, Limit> m;
    std::ifstream in(RCPACK_LIMITS_CSV);
    EXPECT_TRUE(in.good()) << RCPACK_LIMITS_CSV;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::stringstream ss(line);
        std::string name, phi, u;
        std::getline(ss, name, ',');
        std::getline(ss, phi, ',');
        std::getline(ss, u, ',');
        m[name] = {std::strtod(phi.c_str(), nullptr), std::strtod(u.c_str(), nullptr)};
    }
    return m;
}

DistPtr make_case(const rcconv::Case& c) {
    rcp_dist* d = nullptr;
    EXPECT_EQ(rcp_dist_create(&d), RCP_SUCCESS);
    for (const rcconv::Comp& p : c.comps) EXPECT_EQ(rcp_dist_add_lognormal(d, p.d43, p.sigma, p.volume), RCP_SUCCESS);
    return DistPtr(d);
}

// The ladder of rcp_phi_converged (include/rcpack.h): N_0, round(N_0 sqrt 2), 2 N_0, ...
int64_t rung(int64_t n0, int j) {
    const double base = j % 2 ? std::round(n0 * std::sqrt(2.0)) : double(n0);
    return static_cast<int64_t>(std::ldexp(base, j / 2));
}

#ifndef RCPACK_COVERAGE_LONG
TEST(Converged, ArgumentErrorsLeaveOutputsUntouched) {
    DistPtr d = make_dist({{1.0, 0.5, 1.0}});
    double phi = sentinel, err = sentinel;
    int64_t nu = isentinel;
    auto untouched = [&] { return phi == sentinel && err == sentinel && nu == isentinel; };
    EXPECT_EQ(rcp_phi_converged(nullptr, 1e-4, 1000000, &phi, &err, &nu), RCP_ENULL);
    EXPECT_EQ(rcp_phi_converged(d.get(), 1e-4, 1000000, nullptr, &err, &nu), RCP_ENULL);
    EXPECT_EQ(rcp_phi_converged(d.get(), 1e-4, 1000000, &phi, nullptr, &nu), RCP_ENULL);
    EXPECT_EQ(rcp_phi_converged(d.get(), 1e-4, 1000000, &phi, &err, nullptr), RCP_ENULL);
    for (double tol : {0.0, -0.0, -1e-6, nan, inf, -inf})
        EXPECT_EQ(rcp_phi_converged(d.get(), tol, 1000000, &phi, &err, &nu), RCP_EINVAL) << tol;
    for (int64_t n : {int64_t(-1), RCPACK_MAX_RODS + 1, std::numeric_limits<int64_t>::min()})
        EXPECT_EQ(rcp_phi_converged(d.get(), 1e-4, n, &phi, &err, &nu), RCP_EN_RANGE) << n;
    DistPtr empty = make_dist({});
    EXPECT_EQ(rcp_phi_converged(empty.get(), 1e-4, 1000000, &phi, &err, &nu), RCP_EEMPTY);
    DistPtr zero = make_dist({{1.0, 0.5, 0.0}, {2.0, 0.0, 0.0}});
    EXPECT_EQ(rcp_phi_converged(zero.get(), 1e-4, 1000000, &phi, &err, &nu), RCP_EEMPTY);
    EXPECT_TRUE(untouched());
}

// RCPACK_N_AUTO: a cap long enough for a mixture whose large component needs
// 1e7 rods before it is represented, and 2^26 for ordinary distributions.
TEST(Converged, AutomaticCapCoversTheLadderThatTheComponentsNeed) {
    DistPtr wide = make_dist({{1.0, 0.0, 0.5}, {1e5, 0.0, 0.5}});
    int64_t n0 = 0, first = 0, cap = 0;
    ASSERT_EQ(rcp_phi_converged_plan(wide.get(), RCPACK_N_AUTO, &n0, &first, &cap), RCP_SUCCESS);
    EXPECT_EQ(n0, 10000101);  // 100 rods for the large spheres: N s = 100, s = 1e-5 / (1 + 1e-5)
    EXPECT_EQ(first, 113138224);
    EXPECT_GE(cap, first);
    // The fixed cap the command line had stops below the first error bar.
    ASSERT_EQ(rcp_phi_converged_plan(wide.get(), int64_t(1) << 26, nullptr, nullptr, &cap), RCP_SUCCESS);
    EXPECT_EQ(cap, int64_t(1) << 26);
    EXPECT_LT(cap, first);
    DistPtr one = make_dist({{1.0, 1.0, 1.0}});
    ASSERT_EQ(rcp_phi_converged_plan(one.get(), RCPACK_N_AUTO, &n0, &first, &cap), RCP_SUCCESS);
    EXPECT_EQ(n0, 1000);
    EXPECT_EQ(cap, int64_t(1) << 26);
    // rcp_phi_converged takes RCPACK_N_AUTO and uses that cap.
    double phi = sentinel, err = sentinel;
    int64_t nu = isentinel;
    ASSERT_EQ(rcp_phi_converged(one.get(), 1e-6, RCPACK_N_AUTO, &phi, &err, &nu), RCP_SUCCESS);
    double phi2 = sentinel, err2 = sentinel;
    int64_t nu2 = isentinel;
    ASSERT_EQ(rcp_phi_converged(one.get(), 1e-6, int64_t(1) << 26, &phi2, &err2, &nu2), RCP_SUCCESS);
    EXPECT_EQ(phi, phi2);
    EXPECT_EQ(nu, nu2);
}

TEST(Converged, StatusMessage) {
    EXPECT_NE(RCP_ENOTCONV, RCP_SUCCESS);
    const std::string msg = rcp_strerror(RCP_ENOTCONV);
    EXPECT_NE(msg, rcp_strerror(-1000));  // not the unknown-code message
    for (int c = RCP_SUCCESS; c > RCP_ENOTCONV; --c) EXPECT_NE(msg, rcp_strerror(c)) << c;
}

TEST(Converged, MeetsToleranceAndMatchesTheLadder) {
    DistPtr d = make_dist({{1.0, 1.0, 1.0}});
    double phi = 0, err = 0;
    int64_t nu = 0;
    ASSERT_EQ(rcp_phi_converged(d.get(), 1e-6, 100000000, &phi, &err, &nu), RCP_SUCCESS);
    EXPECT_LE(err, 1e-6);
    EXPECT_GT(err, 0.0);
    // n_used is a rung of the ladder from 1000, at least the 8th.
    bool on_ladder = false;
    for (int j = 7; j < 60 && !on_ladder; ++j) on_ladder = rung(1000, j) == nu;
    EXPECT_TRUE(on_ladder) << nu;
    // The estimate extrapolates: it is closer to the limit side than phi_N.
    EXPECT_GT(phi, phi_of(d.get(), nu));
    // Deterministic, and a looser tolerance stops no later.
    double phi2 = 0, err2 = 0;
    int64_t nu2 = 0;
    ASSERT_EQ(rcp_phi_converged(d.get(), 1e-6, 100000000, &phi2, &err2, &nu2), RCP_SUCCESS);
    EXPECT_EQ(phi, phi2);
    EXPECT_EQ(err, err2);
    EXPECT_EQ(nu, nu2);
    ASSERT_EQ(rcp_phi_converged(d.get(), 1e-4, 100000000, &phi2, &err2, &nu2), RCP_SUCCESS);
    EXPECT_LE(nu2, nu);
    // n_max exactly at the rung where it converged: same result.
    ASSERT_EQ(rcp_phi_converged(d.get(), 1e-6, nu, &phi2, &err2, &nu2), RCP_SUCCESS);
    EXPECT_EQ(phi, phi2);
    EXPECT_EQ(nu, nu2);
}

TEST(Converged, NotConvergedReturnsTheBestEstimate) {
    DistPtr d = make_dist({{1.0, 3.0, 1.0}});
    double phi = sentinel, err = sentinel;
    int64_t nu = isentinel;
    // Fewer than the 8 rungs an error bar needs: phi of the top rung, err = inf.
    ASSERT_EQ(rcp_phi_converged(d.get(), 1e-3, 10000, &phi, &err, &nu), RCP_ENOTCONV);
    EXPECT_EQ(nu, 8000);
    EXPECT_EQ(phi, phi_of(d.get(), 8000));
    EXPECT_EQ(err, inf);
    // Enough rungs, tolerance out of reach: a finite error bar above tol.
    ASSERT_EQ(rcp_phi_converged(d.get(), 1e-9, 300000, &phi, &err, &nu), RCP_ENOTCONV);
    EXPECT_LE(nu, 300000);
    EXPECT_GT(nu, 300000 / 2);
    EXPECT_TRUE(std::isfinite(err));
    EXPECT_GT(err, 1e-9);
    const std::map<std::string, Limit> lim = load_limits();
    ASSERT_TRUE(lim.count("lognormal_s3.00"));
    EXPECT_LE(std::fabs(phi - lim.at("lognormal_s3.00").phi), err);
}

TEST(ComponentRods, ExpectedCountsBySurfaceShare) {
    // Surface shares v / d32, d32 = d43 exp(-sigma^2).
    DistPtr d = make_dist({{1.0, 0.0, 0.5}, {1000.0, 0.0, 0.5}, {3.0, 0.7, 0.0}, {2.0, 1.2, 0.25}});
    const double w[] = {0.5 / 1.0, 0.5 / 1000.0, 0.0, 0.25 / (2.0 * std::exp(-1.44))};
    const double wsum = w[0] + w[1] + w[2] + w[3];
    for (int64_t n : {int64_t(1), int64_t(7), int64_t(1000), int64_t(123457), int64_t(1) << 40}) {
        int64_t counts[4] = {-1, -1, -1, -1};
        ASSERT_EQ(rcp_component_rods(d.get(), n, counts), RCP_SUCCESS);
        for (int i = 0; i < 4; ++i) {
            const double expect = double(n) * w[i] / wsum;
            EXPECT_LE(std::fabs(double(counts[i]) - expect), 0.5 + 1e-9 * expect) << n << " " << i;
        }
        EXPECT_EQ(counts[2], 0);
    }
    // Rounding to nearest: 50/50 at ratio 1000, n = 100100: 100000 and 100.
    DistPtr b = make_dist({{1.0, 0.0, 0.5}, {1000.0, 0.0, 0.5}});
    int64_t c2[2];
    ASSERT_EQ(rcp_component_rods(b.get(), 100100, c2), RCP_SUCCESS);
    EXPECT_EQ(c2[0], 100000);
    EXPECT_EQ(c2[1], 100);
    ASSERT_EQ(rcp_component_rods(b.get(), 1501, c2), RCP_SUCCESS);  // 1499.5 and 1.4995
    EXPECT_EQ(c2[0], 1500);
    EXPECT_EQ(c2[1], 1);
}

TEST(ComponentRods, Errors) {
    DistPtr d = make_dist({{1.0, 0.5, 1.0}});
    int64_t counts[1] = {isentinel};
    EXPECT_EQ(rcp_component_rods(nullptr, 10, counts), RCP_ENULL);
    EXPECT_EQ(rcp_component_rods(d.get(), 10, nullptr), RCP_ENULL);
    EXPECT_EQ(rcp_component_rods(d.get(), 0, counts), RCP_EN_RANGE);
    EXPECT_EQ(rcp_component_rods(d.get(), RCPACK_MAX_RODS + 1, counts), RCP_EN_RANGE);
    DistPtr zero = make_dist({{1.0, 0.5, 0.0}});
    EXPECT_EQ(rcp_component_rods(zero.get(), 10, counts), RCP_EEMPTY);
    EXPECT_EQ(counts[0], isentinel);
}

TEST(LognormalFit, Eq27) {
    const double pi = std::acos(-1.0);
    for (double s : {0.0, 0.1, 0.5, 1.0, 1.7, 2.5, 3.0, 4.0}) {
        const double expect = 1.0 - 0.57 * std::exp(-s) + 0.2135 * std::exp(-0.57 * s / 0.2135) +
                              0.0019 * (std::cos(2 * pi * (1.0 - std::exp(-0.75 * std::pow(s, 0.7) - 0.025 * std::pow(s, 4)))) - 1.0);
        EXPECT_NEAR(rcp_phi_lognormal_fit(s), expect, 1e-15) << s;
    }
    EXPECT_NEAR(rcp_phi_lognormal_fit(0.0), 0.6435, 1e-15);  // 1 - 0.57 + 0.2135
    EXPECT_TRUE(std::isnan(rcp_phi_lognormal_fit(-0.1)));
    EXPECT_TRUE(std::isnan(rcp_phi_lognormal_fit(nan)));
    // The header's account of its error: within 2.7e-4 of phi at N = 64,000
    // (what the paper fitted), within 2.3e-4 of the limit up to sigma = 2,
    // and 1.7e-3 below it at sigma = 3.
    const std::map<std::string, Limit> lim = load_limits();
    for (int k = 0; k <= 12; ++k) {
        const double s = 0.25 * k;
        char name[32];
        std::snprintf(name, sizeof name, "lognormal_s%.2f", s);
        ASSERT_TRUE(lim.count(name)) << name;
        const double fit = rcp_phi_lognormal_fit(s);
        EXPECT_LT(std::fabs(fit - phi_of({{1.0, s, 1.0}}, 64000)), 2.7e-4) << name;
        EXPECT_LT(std::fabs(fit - lim.at(name).phi), s <= 2.0 ? 2.3e-4 : 1.7e-3) << name;
    }
    EXPECT_NEAR(rcp_phi_lognormal_fit(3.0) - lim.at("lognormal_s3.00").phi, -1.675e-3, 1e-5);
}

// 50/50 bimodal monodisperse, size ratio 1000: the large component holds half
// the volume but 1/1001 of the surface. Below N ~ 1000 it has no rods, and
// phi_N sits flat at the small component's value.
TEST(Converged, ResolvesTheLargeComponentFirst) {
    DistPtr d = make_dist({{1.0, 0.0, 0.5}, {1000.0, 0.0, 0.5}});
    const std::map<std::string, Limit> lim = load_limits();
    ASSERT_TRUE(lim.count("bimono_R1000_w0.5"));
    const double limit = lim.at("bimono_R1000_w0.5").phi;
    // The trap: a ladder from 100 looks converged at the wrong value.
    const double p100 = phi_of(d.get(), 100), p200 = phi_of(d.get(), 200), p400 = phi_of(d.get(), 400);
    EXPECT_LT(std::fabs(p400 - p200), 3e-5);
    EXPECT_LT(std::fabs(p200 - p100), 3e-5);
    EXPECT_GT(std::fabs(p400 - limit), 0.1);
    // The ladder starts at N_0 = 100100, where the large component expects 100 rods.
    int64_t c[2];
    ASSERT_EQ(rcp_component_rods(d.get(), 100100, c), RCP_SUCCESS);
    EXPECT_EQ(c[1], 100);
    for (double tol : {1e-2, 1e-3, 1e-5}) {
        double phi = 0, err = 0;
        int64_t nu = 0;
        ASSERT_EQ(rcp_phi_converged(d.get(), tol, 100000000, &phi, &err, &nu), RCP_SUCCESS) << tol;
        EXPECT_GE(nu, rung(100100, 7)) << tol;
        bool on_ladder = false;
        for (int j = 7; j < 40 && !on_ladder; ++j) on_ladder = rung(100100, j) == nu;
        EXPECT_TRUE(on_ladder) << nu;
        EXPECT_LE(std::fabs(phi - limit), err) << tol;
    }
    // And n_max below N_0: no ladder, phi of n_max rods with err = inf.
    double phi = 0, err = 0;
    int64_t nu = 0;
    ASSERT_EQ(rcp_phi_converged(d.get(), 1e-3, 50000, &phi, &err, &nu), RCP_ENOTCONV);
    EXPECT_EQ(nu, 50000);
    EXPECT_EQ(err, inf);
    EXPECT_EQ(phi, phi_of(d.get(), 50000));
}

// A component below 1e-6 of the volume does not hold the ladder back; one
// above it does, even when that puts the start out of reach.
TEST(Converged, TinyComponentsDoNotSetTheStart) {
    DistPtr tiny = make_dist({{1.0, 0.5, 1.0}, {1e4, 0.0, 5e-7}});   // volume share 5e-7: ignored
    DistPtr small = make_dist({{1.0, 0.5, 1.0}, {1e4, 0.0, 2e-6}});  // 2e-6: counted
    double phi = 0, err = 0;
    int64_t nu = 0;
    ASSERT_EQ(rcp_phi_converged(tiny.get(), 1e-2, 100000000, &phi, &err, &nu), RCP_SUCCESS);
    EXPECT_EQ(nu, rung(1000, 7));
    // small: the large component's surface share is 2e-6 / 1e4 * exp(-0.25) / (1 + ...)
    // ~ 1.6e-10, so the ladder would start near 6e11 rods: beyond n_max.
    int64_t c[2];
    ASSERT_EQ(rcp_component_rods(small.get(), int64_t(1) << 39, c), RCP_SUCCESS);
    EXPECT_LT(c[1], 100);
    ASSERT_EQ(rcp_phi_converged(small.get(), 1e-2, 100000, &phi, &err, &nu), RCP_ENOTCONV);
    EXPECT_EQ(nu, 100000);
    EXPECT_EQ(err, inf);
}

#endif  // RCPACK_COVERAGE_LONG

// The error bar's coverage over many distributions and tolerances. Each
// distinct result (phi, err, n_used) of a case counts once; a result is
// judged only where the reference limit's uncertainty is at most err / 10.
struct Coverage {
    int judged = 0, within = 0, within3 = 0, converged = 0;
    double worst = 0.0;
    std::vector<double> ratios;
    std::string worst_what;
};

Coverage run_coverage(int64_t n_max, const std::vector<double>& tols) {
    const std::map<std::string, Limit> lim = load_limits();
    Coverage cov;
    for (const rcconv::Case& c : rcconv::convergence_cases()) {
        EXPECT_TRUE(lim.count(c.name)) << c.name;
        if (!lim.count(c.name)) continue;
        const Limit L = lim.at(c.name);
        DistPtr d = make_case(c);
        std::set<std::tuple<double, double, int64_t>> seen;
        for (double tol : tols) {
            double phi = 0, err = 0;
            int64_t nu = 0;
            const int rc = rcp_phi_converged(d.get(), tol, n_max, &phi, &err, &nu);
            EXPECT_TRUE(rc == RCP_SUCCESS || rc == RCP_ENOTCONV) << c.name << " " << tol;
            if (rc == RCP_SUCCESS) {
                EXPECT_LE(err, tol) << c.name;
                ++cov.converged;
            } else {
                EXPECT_GT(err, tol) << c.name;
            }
            EXPECT_LE(nu, n_max);
            const bool judge = seen.insert({phi, err, nu}).second && L.u <= err / 10;
            // Tighter tolerances would walk the same ladder to n_max again.
            const bool last = rc != RCP_SUCCESS;
            if (!judge) {
                if (last) break;
                continue;
            }
            const double ratio = std::fabs(phi - L.phi) / err;
            ++cov.judged;
            cov.ratios.push_back(ratio);
            cov.within += ratio <= 1.0;
            cov.within3 += ratio <= 3.0;
            if (ratio > cov.worst) {
                cov.worst = ratio;
                char buf[160];
                std::snprintf(buf, sizeof buf, "%s tol %.0e: |phi - limit| = %.2e, err = %.2e, N = %lld",
                              c.name.c_str(), tol, std::fabs(phi - L.phi), err, static_cast<long long>(nu));
                cov.worst_what = buf;
            }
            if (last) break;
        }
    }
    std::sort(cov.ratios.begin(), cov.ratios.end());
    const double med = cov.ratios.empty() ? 0.0 : cov.ratios[cov.ratios.size() / 2];
    std::printf("coverage: %d results judged, %d converged; |phi - limit| <= err in %d (%.1f%%), <= 3 err in %d; "
                "median |phi - limit| / err = %.3f; worst = %.3f (%s)\n",
                cov.judged, cov.converged, cov.within, 100.0 * cov.within / std::max(cov.judged, 1), cov.within3,
                med, cov.worst, cov.worst_what.c_str());
    return cov;
}

#ifndef RCPACK_COVERAGE_LONG
// n_max = 2^20 rods (the ladder from 1000 tops out at 724,000 or 1,024,000).
TEST(Converged, ErrorBarCoverage) {
    const Coverage cov = run_coverage(int64_t(1) << 20, {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10});
    EXPECT_GE(cov.judged, 100);
    EXPECT_GE(cov.within, 0.95 * cov.judged);
    EXPECT_EQ(cov.within3, cov.judged);
}
#else
// The long variant (CTest label "long", cmake -DRCPACK_LONG_TESTS=ON): n_max
// = 2^24 rods and tolerances down to 1e-12: 7 minutes here (140 s of CPU).
TEST(ConvergedLong, ErrorBarCoverage) {
    const Coverage cov = run_coverage(int64_t(1) << 24,
                                      {1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9,
                                       3e-10, 1e-10, 1e-11, 1e-12});
    EXPECT_GE(cov.judged, 200);
    EXPECT_GE(cov.within, 0.95 * cov.judged);
    EXPECT_EQ(cov.within3, cov.judged);
}
#endif

}  // namespace
