// SPDX-License-Identifier: MIT
// rcp_optimize_shares and rcp_kd_viscosity through the C API:
// the optimizer's maximum against a brute-force scan of the simplex, bounds,
// consistency with rcp_phi, determinism across threads, every status, and
// GSL's error handler of the caller left alone.
#include <gsl/gsl_errno.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <thread>
#include <vector>

#include "test_util.hpp"

namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();
constexpr double sentinel = 42.0;

double phi_mono3(const double d[3], double x1, double x2, std::int64_t n) {
    const double x3 = std::max(0.0, 1.0 - x1 - x2);
    return phi_of({{d[0], 0.0, x1}, {d[1], 0.0, x2}, {d[2], 0.0, x3}}, n);
}

struct Scan {
    double phi, x1, x2;
};

// Every point of the simplex with shares that are multiples of step.
Scan scan_simplex(const double d[3], std::int64_t n, int steps) {
    Scan best{-1.0, 0.0, 0.0};
    for (int i = 0; i <= steps; ++i)
        for (int j = 0; i + j <= steps; ++j) {
            const double x1 = double(i) / steps, x2 = double(j) / steps;
            const double p = phi_mono3(d, x1, x2, n);
            if (p > best.phi) best = {p, x1, x2};
        }
    return best;
}

// Step 0.001 in (x1, x2) within +-0.01 of a point, inside the simplex.
Scan scan_around(const double d[3], std::int64_t n, const Scan& c) {
    Scan best = c;
    for (int a = -10; a <= 10; ++a)
        for (int b = -10; b <= 10; ++b) {
            const double x1 = c.x1 + a * 1e-3, x2 = c.x2 + b * 1e-3;
            if (x1 < 0.0 || x2 < 0.0 || x1 + x2 > 1.0) continue;
            const double p = phi_mono3(d, x1, x2, n);
            if (p > best.phi) best = {p, x1, x2};
        }
    return best;
}

struct Opt {
    int status;
    std::vector<double> x;
    double phi, size;
    std::int64_t evals;
};

Opt optimize(std::vector<double> d43, std::vector<double> sigma, const double* lower, const double* upper,
             std::int64_t n) {
    Opt o{0, std::vector<double>(d43.size(), sentinel), sentinel, sentinel, -1};
    o.status = rcp_optimize_shares(static_cast<int>(d43.size()), d43.data(), sigma.empty() ? nullptr : sigma.data(),
                                   lower, upper, n, o.x.data(), &o.phi, &o.evals, &o.size);
    return o;
}

double phi_at(const std::vector<double>& d43, const std::vector<double>& sigma, const std::vector<double>& x,
              std::int64_t n) {
    DistPtr d = make_dist({});
    for (std::size_t i = 0; i < d43.size(); ++i)
        EXPECT_EQ(rcp_dist_add_lognormal(d.get(), d43[i], sigma.empty() ? 0.0 : sigma[i], x[i]), RCP_SUCCESS);
    return phi_of(d.get(), n);
}

// The check: at grid points of Fig. 6 (tridisperse, monodisperse
// components), the optimizer's maximum against a brute-force scan of the
// simplex with step 0.01. The scan's own grid can miss a sharp maximum
// (phi_RP has kinks in the shares: up to 3.6e-4 at (3, 10)), so the scan is
// refined with step 0.001 around its best point; the optimizer must be no
// worse than the 0.01 scan and within 1e-4 of the refined scan.
TEST(Design, MatchesBruteForceScanOfTheSimplex) {
    const std::int64_t n = 4000;
    // (1, 10^0.2, 10) has a second local maximum (0.8275 against 0.8306 at N = 4000).
    const double points[][3] = {{1.0, 2.0, 5.0}, {1.0, 3.0, 10.0}, {1.0, 1.5, 8.0}, {1.0, 1.2, 1.5}, {1.0, 1.584893192, 10.0}};
    for (const auto& d : points) {
        const Opt o = optimize({d[0], d[1], d[2]}, {}, nullptr, nullptr, n);
        ASSERT_EQ(o.status, RCP_SUCCESS);
        const Scan coarse = scan_simplex(d, n, 100);
        const Scan fine = scan_around(d, n, coarse);
        std::printf("d = (%g, %g, %g): optimizer %.8f at (%.5f, %.5f, %.5f), %lld evaluations, size %.1e; "
                    "scan 0.01 %.8f at (%.2f, %.2f); refined 0.001 %.8f at (%.3f, %.3f)\n",
                    d[0], d[1], d[2], o.phi, o.x[0], o.x[1], o.x[2], static_cast<long long>(o.evals), o.size,
                    coarse.phi, coarse.x1, coarse.x2, fine.phi, fine.x1, fine.x2);
        EXPECT_GE(o.phi, coarse.phi - 1e-4) << d[1] << " " << d[2];
        EXPECT_NEAR(o.phi, fine.phi, 1e-4) << d[1] << " " << d[2];
    }
}

// The optimum of a bidisperse mixture against a fine 1-D scan of w.
TEST(Design, BidisperseMatchesFineScan) {
    const std::int64_t n = 4000;
    for (double R : {2.0, 4.0, 8.0}) {
        const Opt o = optimize({1.0, R}, {}, nullptr, nullptr, n);
        ASSERT_EQ(o.status, RCP_SUCCESS);
        double best = -1.0;
        for (int i = 0; i <= 2000; ++i) {
            const double w = i / 2000.0;
            best = std::max(best, phi_of({{1.0, 0.0, 1.0 - w}, {R, 0.0, w}}, n));
        }
        EXPECT_GE(o.phi, best - 1e-5) << R;
        EXPECT_LE(o.phi, best + 1e-4) << R;
    }
}

TEST(Design, ResultIsConsistentWithRcpPhi) {
    const std::vector<double> d43 = {1.0, 2.5, 7.0}, sigma = {0.3, 0.0, 0.2};
    const Opt o = optimize(d43, sigma, nullptr, nullptr, 3000);
    ASSERT_EQ(o.status, RCP_SUCCESS);
    double sum = 0.0;
    for (double x : o.x) {
        EXPECT_GE(x, 0.0);
        EXPECT_LE(x, 1.0);
        sum += x;
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
    EXPECT_EQ(phi_at(d43, sigma, o.x, 3000), o.phi);  // exactly: the same computation
    EXPECT_GT(o.evals, 10);
    EXPECT_GE(o.size, 0.0);
    // Better than (or equal to) each pure component and the equal mixture.
    EXPECT_GE(o.phi, phi_at(d43, sigma, {1.0 / 3, 1.0 / 3, 1.0 / 3}, 3000));
    for (int i = 0; i < 3; ++i) {
        std::vector<double> pure(3, 0.0);
        pure[i] = 1.0;
        EXPECT_GE(o.phi, phi_at(d43, sigma, pure, 3000));
    }
}

// More than 3 components (the practical dmin..dmax problem): Nelder-Mead in
// the angles alone stalls where moving share between two components still
// gains; the result must admit no improving transfer of 1e-5 (the final
// transfer step) between any two components, within the bounds.
TEST(Design, ManySizesAdmitNoImprovingPairwiseTransfer) {
    std::vector<double> d43;
    for (int i = 0; i < 6; ++i) d43.push_back(std::pow(100.0, i / 5.0));
    const std::int64_t n = 4000;
    const Opt o = optimize(d43, {}, nullptr, nullptr, n);
    ASSERT_EQ(o.status, RCP_SUCCESS);
    EXPECT_EQ(phi_at(d43, {}, o.x, n), o.phi);
    int tried = 0;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
            if (i == j) continue;
            std::vector<double> x = o.x;
            const double t = std::min(1e-5, std::min(x[i], 1.0 - x[j]));
            if (!(t > 0.0)) continue;
            x[i] = t == x[i] ? 0.0 : x[i] - t;
            x[j] += t;
            EXPECT_LE(phi_at(d43, {}, x, n), o.phi + 1e-13) << "moving 1e-5 from " << i << " to " << j;
            ++tried;
        }
    EXPECT_GE(tried, 25);
}

TEST(Design, BoundsAreRespectedAndActiveBoundsBind) {
    const std::int64_t n = 3000;
    const std::vector<double> d43 = {1.0, 3.0, 10.0};
    const Opt free = optimize(d43, {}, nullptr, nullptr, n);
    ASSERT_EQ(free.status, RCP_SUCCESS);
    ASSERT_GT(free.x[2], 0.6);  // the largest size takes most of the volume
    // Cap the largest at 0.5 and ask for at least 0.3 of the middle one.
    const double lower[] = {0.0, 0.3, 0.0}, upper[] = {1.0, 1.0, 0.5};
    const Opt o = optimize(d43, {}, lower, upper, n);
    ASSERT_EQ(o.status, RCP_SUCCESS);
    for (int i = 0; i < 3; ++i) {
        EXPECT_GE(o.x[i], lower[i]);
        EXPECT_LE(o.x[i], upper[i]);
    }
    EXPECT_LE(o.phi, free.phi);
    // Brute force over the bounded set: step 0.01 in (x2, x3).
    double best = -1.0;
    for (int j = 30; j <= 100; ++j)
        for (int l = 0; l <= 50 && j + l <= 100; ++l) {
            const double x2 = j / 100.0, x3 = l / 100.0;
            best = std::max(best, phi_mono3(d43.data(), std::max(0.0, 1.0 - x2 - x3), x2, n));
        }
    EXPECT_GE(o.phi, best - 1e-4);
    EXPECT_EQ(o.x[2], 0.5);  // the cap binds exactly

    // Fixed shares (lower == upper): one evaluation, nothing to search.
    const double fixed[] = {0.2, 0.3, 0.5};
    const Opt one = optimize(d43, {}, fixed, fixed, n);
    ASSERT_EQ(one.status, RCP_SUCCESS);
    EXPECT_EQ(one.evals, 1);
    EXPECT_EQ(one.size, 0.0);
    EXPECT_EQ(one.x, std::vector<double>(fixed, fixed + 3));
    EXPECT_EQ(one.phi, phi_at(d43, {}, one.x, n));
    // A lower bound that leaves no room to two components fixes the third.
    const double lo2[] = {0.0, 0.25, 0.75}, up2[] = {0.0, 1.0, 1.0};
    const Opt two = optimize(d43, {}, lo2, up2, n);
    ASSERT_EQ(two.status, RCP_SUCCESS);
    EXPECT_EQ(two.x[0], 0.0);
    EXPECT_EQ(two.x[1], 0.25);
    EXPECT_EQ(two.x[2], 0.75);
}

TEST(Design, SingleComponentIsPhiOfThatComponent) {
    const Opt o = optimize({2.0}, {0.5}, nullptr, nullptr, 16000);
    ASSERT_EQ(o.status, RCP_SUCCESS);
    EXPECT_EQ(o.x[0], 1.0);
    EXPECT_EQ(o.phi, phi_of({{1.0, 0.5, 1.0}}, 16000));
    EXPECT_NEAR(o.phi, 0.707259088814, 1e-12);  // docs/algorithm.md section 3
    EXPECT_EQ(o.evals, 1);
}

TEST(Design, DeterministicAcrossThreadsAndRepeats) {
    const std::vector<double> d43 = {1.0, 2.0, 6.0};
    const Opt ref = optimize(d43, {}, nullptr, nullptr, 2000);
    ASSERT_EQ(ref.status, RCP_SUCCESS);
    std::array<Opt, 4> got;
    std::vector<std::thread> threads;
    for (auto& g : got) threads.emplace_back([&] { g = optimize(d43, {}, nullptr, nullptr, 2000); });
    for (auto& t : threads) t.join();
    for (const Opt& g : got) {
        EXPECT_EQ(g.status, RCP_SUCCESS);
        EXPECT_EQ(g.x, ref.x);
        EXPECT_EQ(g.phi, ref.phi);
        EXPECT_EQ(g.evals, ref.evals);
        EXPECT_EQ(g.size, ref.size);
    }
}

// The result must not depend on what freed heap memory holds (an
// uninitialised read would make it depend on the allocation history): fill
// and free blocks of the sizes GSL and the optimizer allocate with two
// different patterns before otherwise identical calls.
void pollute_heap(double value) {
    std::vector<void*> blocks;
    for (int i = 0; i < 400; ++i) {
        const std::size_t bytes = 16 + 8 * (i % 48);
        double* p = static_cast<double*>(std::malloc(bytes));
        for (std::size_t j = 0; j < bytes / sizeof(double); ++j) p[j] = value;
        blocks.push_back(p);
    }
    for (void* p : blocks) std::free(p);
}

TEST(Design, IndependentOfHeapContents) {
    const std::vector<double> d43 = {1.0, 1.6, 3.2, 10.0};
    pollute_heap(0.0);
    const Opt a = optimize(d43, {}, nullptr, nullptr, 1000);
    pollute_heap(-1e300);
    const Opt b = optimize(d43, {}, nullptr, nullptr, 1000);
    pollute_heap(std::numeric_limits<double>::quiet_NaN());
    const Opt c = optimize(d43, {}, nullptr, nullptr, 1000);
    ASSERT_EQ(a.status, RCP_SUCCESS);
    for (const Opt* o : {&b, &c}) {
        EXPECT_EQ(o->status, RCP_SUCCESS);
        EXPECT_EQ(o->x, a.x);
        EXPECT_EQ(o->phi, a.phi);
        EXPECT_EQ(o->evals, a.evals);
    }
}

// Equal sizes: phi does not depend on the shares; the search must stop
// (no-improvement test) rather than run out its budget.
TEST(Design, FlatProblemStopsEarly) {
    const Opt o = optimize({1.0, 1.0, 1.0}, {}, nullptr, nullptr, 2000);
    ASSERT_EQ(o.status, RCP_SUCCESS);
    EXPECT_EQ(o.phi, phi_of({{1.0, 0.0, 1.0}}, 2000));
    EXPECT_LT(o.evals, 1000);
}

TEST(Design, Statuses) {
    const double d[] = {1.0, 2.0, 4.0}, s[] = {0.0, 0.1, 0.2};
    double x[3] = {sentinel, sentinel, sentinel}, phi = sentinel, size = sentinel;
    std::int64_t ev = -7;
    auto unchanged = [&] {
        for (double v : x) EXPECT_EQ(v, sentinel);
        EXPECT_EQ(phi, sentinel);
        EXPECT_EQ(size, sentinel);
        EXPECT_EQ(ev, -7);
    };
    EXPECT_EQ(rcp_optimize_shares(3, nullptr, s, nullptr, nullptr, 100, x, &phi, &ev, &size), RCP_ENULL);
    // The probe of rcpack --version: with GSL an all-NULL call is RCP_ENULL.
    EXPECT_EQ(rcp_optimize_shares(0, nullptr, nullptr, nullptr, nullptr, 0, nullptr, nullptr, nullptr, nullptr),
              RCP_ENULL);
    EXPECT_EQ(rcp_optimize_shares(3, d, s, nullptr, nullptr, 100, nullptr, &phi, &ev, &size), RCP_ENULL);
    EXPECT_EQ(rcp_optimize_shares(3, d, s, nullptr, nullptr, 100, x, nullptr, &ev, &size), RCP_ENULL);
    EXPECT_EQ(rcp_optimize_shares(0, d, s, nullptr, nullptr, 100, x, &phi, &ev, &size), RCP_EINVAL);
    EXPECT_EQ(rcp_optimize_shares(-3, d, s, nullptr, nullptr, 100, x, &phi, &ev, &size), RCP_EINVAL);
    std::vector<double> many(RCPACK_OPT_MAX_COMPONENTS + 1, 1.0), many_x(many.size(), sentinel);
    EXPECT_EQ(rcp_optimize_shares(static_cast<int>(many.size()), many.data(), nullptr, nullptr, nullptr, 100,
                                  many_x.data(), &phi, &ev, &size),
              RCP_ERANGE);
    EXPECT_EQ(rcp_optimize_shares(3, d, s, nullptr, nullptr, 0, x, &phi, &ev, &size), RCP_EN_RANGE);
    EXPECT_EQ(rcp_optimize_shares(3, d, s, nullptr, nullptr, RCPACK_MAX_RODS + 1, x, &phi, &ev, &size),
              RCP_EN_RANGE);
    for (double bad : {0.0, -1.0, nan, inf}) {
        const double dd[] = {1.0, bad, 4.0};
        EXPECT_EQ(rcp_optimize_shares(3, dd, s, nullptr, nullptr, 100, x, &phi, &ev, &size), RCP_EINVAL) << bad;
    }
    for (double bad : {-0.1, nan, inf}) {
        const double ss[] = {0.0, bad, 0.2};
        EXPECT_EQ(rcp_optimize_shares(3, d, ss, nullptr, nullptr, 100, x, &phi, &ev, &size), RCP_EINVAL) << bad;
    }
    const double big_sigma[] = {0.0, RCPACK_SIGMA_MAX * 1.01, 0.0};
    EXPECT_EQ(rcp_optimize_shares(3, d, big_sigma, nullptr, nullptr, 100, x, &phi, &ev, &size), RCP_ERANGE);
    const double far[] = {1.0, 2.0, RCPACK_DIAMETER_RATIO_MAX * 1.01};
    EXPECT_EQ(rcp_optimize_shares(3, far, s, nullptr, nullptr, 100, x, &phi, &ev, &size), RCP_ERANGE);
    const double bad_bounds[][3] = {{-0.1, 0.0, 0.0}, {nan, 0.0, 0.0}, {0.0, inf, 0.0}, {0.0, 1.1, 0.0}};
    for (const auto& b : bad_bounds) {
        EXPECT_EQ(rcp_optimize_shares(3, d, s, b, nullptr, 100, x, &phi, &ev, &size), RCP_EINVAL);
        EXPECT_EQ(rcp_optimize_shares(3, d, s, nullptr, b, 100, x, &phi, &ev, &size), RCP_EINVAL);
    }
    const double lo[] = {0.5, 0.0, 0.0}, up[] = {0.4, 1.0, 1.0};  // lower > upper
    EXPECT_EQ(rcp_optimize_shares(3, d, s, lo, up, 100, x, &phi, &ev, &size), RCP_EINVAL);
    const double lo_sum[] = {0.5, 0.4, 0.2};  // sum lower > 1
    EXPECT_EQ(rcp_optimize_shares(3, d, s, lo_sum, nullptr, 100, x, &phi, &ev, &size), RCP_EINVAL);
    const double up_sum[] = {0.3, 0.3, 0.3};  // sum upper < 1
    EXPECT_EQ(rcp_optimize_shares(3, d, s, nullptr, up_sum, 100, x, &phi, &ev, &size), RCP_EINVAL);
    unchanged();
    EXPECT_EQ(many_x, std::vector<double>(many.size(), sentinel));
    // Optional outputs may be NULL; outputs may alias inputs.
    double inout[] = {1.0, 2.0, 4.0};
    EXPECT_EQ(rcp_optimize_shares(3, inout, nullptr, nullptr, nullptr, 500, inout, &phi, nullptr, nullptr),
              RCP_SUCCESS);
    EXPECT_NEAR(inout[0] + inout[1] + inout[2], 1.0, 1e-14);
    EXPECT_EQ(phi, phi_at({1.0, 2.0, 4.0}, {}, {inout[0], inout[1], inout[2]}, 500));
}

// A caller with its own GSL (the shared libgsl) and its own error handler:
// after rcp_optimize_shares, the handler is still the caller's, and GSL
// errors in the caller still reach it.
int handler_calls = 0;
void my_handler(const char*, const char*, int, int) { ++handler_calls; }

TEST(Design, CallersGslErrorHandlerIsUntouched) {
    gsl_error_handler_t* before = gsl_set_error_handler(&my_handler);
    const Opt o = optimize({1.0, 3.0}, {}, nullptr, nullptr, 500);
    EXPECT_EQ(o.status, RCP_SUCCESS);
    gsl_error("a test error", __FILE__, __LINE__, GSL_EDOM);
    EXPECT_EQ(handler_calls, 1);
    EXPECT_EQ(gsl_set_error_handler(before), &my_handler);
}

TEST(Viscosity, KriegerDougherty) {
    double eta = sentinel;
    ASSERT_EQ(rcp_kd_viscosity(0.0, 0.64, 2.5, &eta), RCP_SUCCESS);
    EXPECT_EQ(eta, 1.0);
    // Half of phi_max: (1/2)^(-2.5 * 0.64) = 2^1.6.
    ASSERT_EQ(rcp_kd_viscosity(0.32, 0.64, 2.5, &eta), RCP_SUCCESS);
    EXPECT_NEAR(eta, std::pow(2.0, 1.6), 1e-14 * eta);
    // Dilute limit: eta_r = 1 + [eta] phi + O(phi^2) (Einstein).
    ASSERT_EQ(rcp_kd_viscosity(1e-9, 0.64, 2.5, &eta), RCP_SUCCESS);
    EXPECT_NEAR((eta - 1.0) / 1e-9, 2.5, 1e-6);
    // Monotone and diverging towards phi_max.
    double prev = 1.0;
    for (double phi = 0.05; phi < 0.64; phi += 0.05) {
        ASSERT_EQ(rcp_kd_viscosity(phi, 0.64, 2.5, &eta), RCP_SUCCESS);
        EXPECT_GT(eta, prev);
        prev = eta;
    }
    ASSERT_EQ(rcp_kd_viscosity(0.64 * (1 - 1e-12), 0.64, 2.5, &eta), RCP_SUCCESS);
    EXPECT_GT(eta, 1e18);
    ASSERT_EQ(rcp_kd_viscosity(0.3, 0.64, 0.0, &eta), RCP_SUCCESS);
    EXPECT_EQ(eta, 1.0);

    eta = sentinel;
    EXPECT_EQ(rcp_kd_viscosity(0.3, 0.64, 2.5, nullptr), RCP_ENULL);
    EXPECT_EQ(rcp_kd_viscosity(0.64, 0.64, 2.5, &eta), RCP_ERANGE);
    EXPECT_EQ(rcp_kd_viscosity(0.7, 0.64, 2.5, &eta), RCP_ERANGE);
    EXPECT_EQ(rcp_kd_viscosity(1.0 - 1e-16, 1.0, 1e6, &eta), RCP_ERANGE);  // overflows
    for (double bad : {nan, inf, -inf}) {
        EXPECT_EQ(rcp_kd_viscosity(bad, 0.64, 2.5, &eta), RCP_EINVAL);
        EXPECT_EQ(rcp_kd_viscosity(0.3, bad, 2.5, &eta), RCP_EINVAL);
        EXPECT_EQ(rcp_kd_viscosity(0.3, 0.64, bad, &eta), RCP_EINVAL);
    }
    EXPECT_EQ(rcp_kd_viscosity(-0.1, 0.64, 2.5, &eta), RCP_EINVAL);
    EXPECT_EQ(rcp_kd_viscosity(0.3, 0.0, 2.5, &eta), RCP_EINVAL);
    EXPECT_EQ(rcp_kd_viscosity(0.3, -0.5, 2.5, &eta), RCP_EINVAL);
    EXPECT_EQ(rcp_kd_viscosity(0.3, 1.5, 2.5, &eta), RCP_EINVAL);
    EXPECT_EQ(rcp_kd_viscosity(0.3, 0.64, -2.5, &eta), RCP_EINVAL);
    EXPECT_EQ(eta, sentinel);
}

}  // namespace
