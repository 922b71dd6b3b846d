// SPDX-License-Identifier: MIT
// rcp_spheres (rcpack.h section 7): the diameters of every component kind
// and of mixtures reproduce the distribution (d43 and sigma, against the
// kinds' own closed forms), the counts are n times the number shares
// (v_i / mu3_i, mu3 from the closed forms) within 1 and sum to n, the
// refusals and warnings, determinism.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "rcpack.h"

namespace {

struct Dist {
    rcp_dist* d = nullptr;
    Dist() { EXPECT_EQ(rcp_dist_create(&d), RCP_SUCCESS); }
    ~Dist() { rcp_dist_destroy(d); }
    Dist(const Dist&) = delete;
    Dist& operator=(const Dist&) = delete;
};

// What the test knows of a component independently of the library: its
// volume, d43, d32 and mu3 (mean D^3 by number), from the kind's formulas.
struct Expect {
    double volume, d43, d32, mu3;
};

Expect lognormal(double d43, double sigma, double v) {
    return {v, d43, d43 * std::exp(-sigma * sigma), d43 * d43 * d43 * std::exp(-6.0 * sigma * sigma)};
}

// Moments of a volume density g over [a, b] in x = ln D: int g D^m dD.
template <class G>
double moment(G g, double a, double b, int m) {
    auto f = [&](double x) { const double D = std::exp(x); return g(D) * std::pow(D, m) * D; };
    return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, std::log(a), std::log(b), 15, 1e-13);
}
template <class G>
Expect from_volume_density(G g, double a, double b, double v) {
    const double m0 = moment(g, a, b, 0);
    return {v, moment(g, a, b, 1) / m0, m0 / moment(g, a, b, -1), m0 / moment(g, a, b, -3)};
}

struct Result {
    int status;
    std::vector<double> D;
    std::vector<std::int64_t> counts;
    std::int64_t warnings = -1, n_min = -1;
};

Result spheres(const rcp_dist* d, std::int64_t n, std::size_t k) {
    Result r;
    r.D.assign(static_cast<std::size_t>(n), -1.0);
    r.counts.assign(k, -1);
    r.status = rcp_spheres(d, n, r.D.data(), r.counts.data(), &r.warnings, &r.n_min);
    return r;
}

// d43 and sigma of the spheres and of the expectation, and the counts.
//
// Tolerance. The spheres sit at the quantiles (j - 1/2)/n_i: a stratified
// sample whose sums of D^3 and D^4 are midpoint sums of D(p)^m over p. In the
// bulk the midpoint rule is exact to O(1/n_i^2); the error that remains is
// the mass beyond the outermost quantiles, p < 1/(2 n_i) and p > 1 - 1/(2
// n_i), which the sample sees only through its end spheres: of the order
// of one end sphere's term. So each sum is trusted to 3 x (its largest
// term / the sum), d43 to the sum of those of D^4 and D^3, d32 likewise,
// and sigma^2 = ln(d43/d32) to the sum of the two relative tolerances.
void check(const rcp_dist* d, const std::vector<Expect>& ex, std::int64_t n) {
    const Result r = spheres(d, n, ex.size());
    ASSERT_EQ(r.status, RCP_SUCCESS);
    long double s2 = 0, s3 = 0, s4 = 0;
    double big2 = 0, big3 = 0, big4 = 0;
    // Component by component (counts[i] of component i), each largest first.
    std::vector<bool> block_start(r.D.size() + 1, false);
    for (std::size_t i = 0, at = 0; i < r.counts.size(); at += static_cast<std::size_t>(r.counts[i]), ++i)
        block_start[at] = true;
    for (std::size_t j = 0; j < r.D.size(); ++j) {
        const long double x = r.D[j];
        ASSERT_TRUE(std::isfinite(r.D[j]) && r.D[j] > 0.0);
        if (j > 0 && !block_start[j]) ASSERT_LE(r.D[j], r.D[j - 1]) << j;
        s2 += x * x, s3 += x * x * x, s4 += x * x * x * x;
        big2 = std::max(big2, static_cast<double>(x * x)), big3 = std::max(big3, static_cast<double>(x * x * x));
        big4 = std::max(big4, static_cast<double>(x * x * x * x));
    }
    // The whole sample's extremes bound each component's end terms.
    const double tol3 = 3.0 * big3 / static_cast<double>(s3), tol4 = 3.0 * big4 / static_cast<double>(s4),
                 tol2 = 3.0 * big2 / static_cast<double>(s2);
    double v = 0, v43 = 0, v32 = 0, w = 0;
    for (const Expect& e : ex) v += e.volume, v43 += e.volume * e.d43, v32 += e.volume / e.d32, w += e.volume / e.mu3;
    const double d43 = v43 / v, d32 = v / v32;
    const double got43 = static_cast<double>(s4 / s3), got32 = static_cast<double>(s3 / s2);
    EXPECT_NEAR(got43 / d43, 1.0, tol4 + tol3);
    EXPECT_NEAR(got32 / d32, 1.0, tol3 + tol2);
    const double sig2 = std::log(d43 / d32), got2 = std::log(got43 / got32);
    EXPECT_NEAR(got2, sig2, tol4 + 2 * tol3 + tol2);
    std::int64_t sum = 0;
    for (std::size_t i = 0; i < ex.size(); ++i) {
        EXPECT_NEAR(static_cast<double>(r.counts[i]), static_cast<double>(n) * (ex[i].volume / ex[i].mu3) / w, 1.0) << i;
        sum += r.counts[i];
    }
    EXPECT_EQ(sum, n);
}

TEST(Spheres, Lognormal) {
    Dist a;
    ASSERT_EQ(rcp_dist_add_lognormal(a.d, 2.0, 0.3, 1.0), RCP_SUCCESS);
    check(a.d, {lognormal(2.0, 0.3, 1.0)}, 100000);
    Dist b;
    ASSERT_EQ(rcp_dist_add_lognormal(b.d, 1e-5, 1.0, 1.0), RCP_SUCCESS);
    check(b.d, {lognormal(1e-5, 1.0, 1.0)}, 200000);
}

TEST(Spheres, Monodisperse) {
    Dist a;
    ASSERT_EQ(rcp_dist_add_mono(a.d, 3.0, 1.0), RCP_SUCCESS);
    const Result r = spheres(a.d, 100, 1);
    ASSERT_EQ(r.status, RCP_SUCCESS);
    for (double x : r.D) EXPECT_EQ(x, 3.0);
    EXPECT_EQ(r.counts[0], 100);
}

TEST(Spheres, TablePowerLawRosinRammlerGaussianSample) {
    const std::vector<double> e{1.0, 2.0, 4.0, 8.0, 16.0}, sh{0.1, 0.4, 0.3, 0.2};
    auto table = [&](double D) {
        for (std::size_t k = 0; k < sh.size(); ++k)
            if (D >= e[k] && D < e[k + 1]) return sh[k] / (D * std::log(e[k + 1] / e[k]));
        return 0.0;
    };
    {
        Dist a;
        ASSERT_EQ(rcp_dist_add_table(a.d, 4, e.data(), sh.data(), 1.0), RCP_SUCCESS);
        Expect x{1.0, 0, 0, 0};
        double m0 = 0, m1 = 0, mm1 = 0, mm3 = 0;  // classes one by one (the density has kinks)
        for (std::size_t k = 0; k < sh.size(); ++k) {
            m0 += moment(table, e[k], e[k + 1], 0), m1 += moment(table, e[k], e[k + 1], 1);
            mm1 += moment(table, e[k], e[k + 1], -1), mm3 += moment(table, e[k], e[k + 1], -3);
        }
        x.d43 = m1 / m0, x.d32 = m0 / mm1, x.mu3 = m0 / mm3;
        check(a.d, {x}, 100000);
    }
    {
        Dist a;
        ASSERT_EQ(rcp_dist_add_power_law(a.d, 2.0, 50.0, 1.5, 1.0), RCP_SUCCESS);
        check(a.d, {from_volume_density([](double D) { return std::pow(D, 0.5); }, 2.0, 50.0, 1.0)}, 400000);
    }
    {
        Dist a;
        const double x = 20.0, k = 5.0;
        ASSERT_EQ(rcp_dist_add_rosin_rammler(a.d, x, k, 1.0), RCP_SUCCESS);
        Expect ex{1.0, x * std::tgamma(1 + 1 / k), x / std::tgamma(1 - 1 / k), x * x * x / std::tgamma(1 - 3 / k)};
        check(a.d, {ex}, 100000);
    }
    {
        Dist a;
        const double mean = 5.0, sd = 2.0;
        ASSERT_EQ(rcp_dist_add_gaussian(a.d, mean, sd, 1.0), RCP_SUCCESS);
        // by number n(D); the volume density is n D^3.
        auto g = [&](double D) { const double z = (D - mean) / sd; return std::exp(-0.5 * z * z) * D * D * D; };
        check(a.d, {from_volume_density(g, 1e-6, mean + 15 * sd, 1.0)}, 100000);
    }
    {
        Dist a;
        const std::vector<double> d{1.0, 2.0, 3.0}, w{5.0, 3.0, 2.0};
        ASSERT_EQ(rcp_dist_add_sample(a.d, 3, d.data(), w.data(), 1.0), RCP_SUCCESS);
        const Result r = spheres(a.d, 1000, 1);
        ASSERT_EQ(r.status, RCP_SUCCESS);
        std::int64_t c[3] = {0, 0, 0};
        for (double x : r.D) ++c[static_cast<int>(x) - 1];
        EXPECT_EQ(c[0], 500);  // the quantiles (j - 1/2)/1000 reproduce the weights 5:3:2
        EXPECT_EQ(c[1], 300);
        EXPECT_EQ(c[2], 200);
    }
}

TEST(Spheres, PsdFileLikeTableAndMixtures) {
    // A laser-diffraction-like table: 20 geometric classes of a lognormal's volume.
    std::vector<double> e(21), sh(20);
    const double d43 = 10.0, sigma = 0.5, dv = d43 * std::exp(-0.5 * sigma * sigma);
    for (int k = 0; k <= 20; ++k) e[k] = dv * std::exp(sigma * (-4.0 + 0.4 * k));
    double tot = 0;
    for (int k = 0; k < 20; ++k) tot += sh[k] = std::erfc((-4.0 + 0.4 * k) / std::sqrt(2.0)) - std::erfc((-3.6 + 0.4 * k) / std::sqrt(2.0));
    for (double& s : sh) s /= tot;
    auto table = [&](double D) {
        for (int k = 0; k < 20; ++k)
            if (D >= e[k] && D < e[k + 1]) return sh[k] / (D * std::log(e[k + 1] / e[k]));
        return 0.0;
    };
    Expect tx{2.0, 0, 0, 0};
    double m0 = 0, m1 = 0, mm1 = 0, mm3 = 0;
    for (int k = 0; k < 20; ++k)
        m0 += moment(table, e[k], e[k + 1], 0), m1 += moment(table, e[k], e[k + 1], 1),
        mm1 += moment(table, e[k], e[k + 1], -1), mm3 += moment(table, e[k], e[k + 1], -3);
    tx.d43 = m1 / m0, tx.d32 = m0 / mm1, tx.mu3 = m0 / mm3;
    Dist a;
    ASSERT_EQ(rcp_dist_add_table(a.d, 20, e.data(), sh.data(), 2.0), RCP_SUCCESS);
    check(a.d, {tx}, 100000);
    // Mixtures of kinds.
    ASSERT_EQ(rcp_dist_add_lognormal(a.d, 3.0, 0.2, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_mono(a.d, 6.0, 0.5), RCP_SUCCESS);
    const double x = 8.0, k = 6.0;
    ASSERT_EQ(rcp_dist_add_rosin_rammler(a.d, x, k, 1.5), RCP_SUCCESS);
    const Expect rr{1.5, x * std::tgamma(1 + 1 / k), x / std::tgamma(1 - 1 / k), x * x * x / std::tgamma(1 - 3 / k)};
    check(a.d, {tx, lognormal(3.0, 0.2, 1.0), lognormal(6.0, 0.0, 0.5), rr}, 300000);
}

TEST(Spheres, Table2PairsByNumber) {
    // d43 1 and 2, equal volumes: by number 8 : 1.
    Dist a;
    ASSERT_EQ(rcp_dist_add_mono(a.d, 1.0, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_mono(a.d, 2.0, 1.0), RCP_SUCCESS);
    const Result r = spheres(a.d, 9000, 2);
    ASSERT_EQ(r.status, RCP_SUCCESS);
    EXPECT_EQ(r.counts[0], 8000);
    EXPECT_EQ(r.counts[1], 1000);
    // Component by component: the 8000 of D = 1, then the 1000 of D = 2.
    for (std::size_t j = 0; j < 8000; ++j) EXPECT_EQ(r.D[j], 1.0);
    for (std::size_t j = 8000; j < 9000; ++j) EXPECT_EQ(r.D[j], 2.0);
    Dist b;
    ASSERT_EQ(rcp_dist_add_lognormal(b.d, 1.0, 0.3, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(b.d, 2.0, 0.3, 1.0), RCP_SUCCESS);
    check(b.d, {lognormal(1.0, 0.3, 1.0), lognormal(2.0, 0.3, 1.0)}, 100000);
}

TEST(Spheres, Refusals) {
    Dist a;
    double D[4] = {-1, -1, -1, -1};
    std::int64_t c = -1, w = -1, nm = -1;
    EXPECT_EQ(rcp_spheres(nullptr, 100, D, &c, &w, &nm), RCP_ENULL);
    EXPECT_EQ(rcp_spheres(a.d, 100, D, &c, &w, &nm), RCP_EEMPTY);
    ASSERT_EQ(rcp_dist_add_lognormal(a.d, 1.0, 0.2, 0.0), RCP_SUCCESS);
    EXPECT_EQ(rcp_spheres(a.d, 100, D, &c, &w, &nm), RCP_EEMPTY);  // no volume
    Dist m;
    ASSERT_EQ(rcp_dist_add_mono(m.d, 1.0, 1.0), RCP_SUCCESS);
    EXPECT_EQ(rcp_spheres(m.d, 1, D, &c, &w, &nm), RCP_EN_RANGE);
    // The packer's rule, D <= 0.48 (n pi/6)^(1/3): 18 unit spheres hold it
    // (0.48 x 2.112 = 1.014), 17 do not (0.48 x 2.072 = 0.995).
    EXPECT_EQ(nm, 18);
    EXPECT_EQ(rcp_spheres(m.d, 17, nullptr, nullptr, nullptr, &nm), RCP_EN_RANGE);
    EXPECT_EQ(rcp_spheres(m.d, (std::int64_t(1) << 31) - 1, nullptr, nullptr, nullptr, nullptr), RCP_EN_RANGE);
    EXPECT_EQ(D[0], -1.0);
    EXPECT_EQ(c, -1);
    EXPECT_EQ(w, -1);
    // 1 um and 1000 um, equal volume: 1e9 small spheres per large one.
    Dist b;
    ASSERT_EQ(rcp_dist_add_mono(b.d, 1e-6, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_mono(b.d, 1e-3, 1.0), RCP_SUCCESS);
    std::vector<double> big(2000, -1.0);
    std::int64_t cc[2] = {-1, -1};
    w = -1;
    EXPECT_EQ(rcp_spheres(b.d, 2000, big.data(), cc, &w, &nm), RCP_EN_RANGE);
    EXPECT_GT(nm, std::int64_t(1000000000));
    EXPECT_EQ(big[0], -1.0);
    EXPECT_EQ(cc[0], -1);
    EXPECT_EQ(w, -1);
    // No finite number: Rosin-Rammler with uniformity 2.
    Dist r;
    ASSERT_EQ(rcp_dist_add_rosin_rammler(r.d, 1.0, 2.0, 1.0), RCP_SUCCESS);
    nm = -7;
    EXPECT_EQ(rcp_spheres(r.d, 1000, nullptr, nullptr, nullptr, &nm), RCP_ERANGE);
    EXPECT_EQ(nm, -7);
    // Uniformity just above 3: the lowest number quantiles underflow
    // (tau ~ p^(1 - 3/3.01)), diameters 0 or subnormal: refused, nothing written.
    Dist u;
    ASSERT_EQ(rcp_dist_add_rosin_rammler(u.d, 1.0, 3.01, 1.0), RCP_SUCCESS);
    std::int64_t un = 0;
    ASSERT_EQ(rcp_spheres(u.d, 2, nullptr, nullptr, nullptr, &un), RCP_EN_RANGE);
    std::vector<double> ud(static_cast<std::size_t>(un), -1.0);
    std::int64_t uc = -1;
    w = -1;
    EXPECT_EQ(rcp_spheres(u.d, un, ud.data(), &uc, &w, nullptr), RCP_ERANGE);
    for (double x : ud) ASSERT_EQ(x, -1.0);
    EXPECT_EQ(uc, -1);
    EXPECT_EQ(w, -1);
}

// The mixture's spheres are each component's own, in the order added: the
// block of component i is rcp_spheres of component i alone with its count.
TEST(Spheres, ComponentByComponent) {
    Dist mix, a, b;
    ASSERT_EQ(rcp_dist_add_lognormal(mix.d, 1.0, 0.4, 0.5), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(mix.d, 1.5, 0.2, 0.5), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(a.d, 1.0, 0.4, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(b.d, 1.5, 0.2, 1.0), RCP_SUCCESS);
    const Result r = spheres(mix.d, 3000, 2);
    ASSERT_EQ(r.status, RCP_SUCCESS);
    const Result ra = spheres(a.d, r.counts[0], 1), rb = spheres(b.d, r.counts[1], 1);
    ASSERT_EQ(ra.status, RCP_SUCCESS);
    ASSERT_EQ(rb.status, RCP_SUCCESS);
    std::vector<double> joined = ra.D;
    joined.insert(joined.end(), rb.D.begin(), rb.D.end());
    EXPECT_EQ(r.D, joined);
    // The sizes of the two overlap: a list sorted over the mixture would interleave them.
    EXPECT_GT(rb.D.front(), ra.D.back());
    EXPECT_LT(rb.D.back(), ra.D.front());
}

TEST(Spheres, ComponentOfZeroVolumeGetsNone) {
    Dist a;
    ASSERT_EQ(rcp_dist_add_mono(a.d, 1.0, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_mono(a.d, 5.0, 0.0), RCP_SUCCESS);
    const Result r = spheres(a.d, 50, 2);
    ASSERT_EQ(r.status, RCP_SUCCESS);
    EXPECT_EQ(r.counts[0], 50);
    EXPECT_EQ(r.counts[1], 0);
}

TEST(Spheres, Warnings) {
    Dist a;  // mono at n = 20: box 2.44 D, the sphere above a quarter of it
    ASSERT_EQ(rcp_dist_add_mono(a.d, 1.0, 1.0), RCP_SUCCESS);
    Result r = spheres(a.d, 20, 1);
    ASSERT_EQ(r.status, RCP_SUCCESS);
    EXPECT_EQ(r.warnings, RCPACK_PACK3D_WARN_FINITE_SIZE);
    r = spheres(a.d, 2000, 1);
    EXPECT_EQ(r.warnings, 0);
    ASSERT_EQ(rcp_dist_add_mono(a.d, 2.0, 1.0), RCP_SUCCESS);  // 8 : 1 by number
    // 72 and 9: the box of 81 holds the large sphere (0.48 x 4.22 = 2.03 >= 2).
    r = spheres(a.d, 81, 2);
    ASSERT_EQ(r.status, RCP_SUCCESS);
    EXPECT_EQ(r.counts[1], 9);
    EXPECT_TRUE(r.warnings & RCPACK_PACK3D_WARN_FEW_SPHERES);
    r = spheres(a.d, 900, 2);
    EXPECT_EQ(r.warnings, 0);
}

TEST(Spheres, SameCallSameBytes) {
    Dist a;
    ASSERT_EQ(rcp_dist_add_lognormal(a.d, 1.0, 0.5, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_gaussian(a.d, 2.0, 0.5, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_rosin_rammler(a.d, 3.0, 4.0, 1.0), RCP_SUCCESS);
    const Result r1 = spheres(a.d, 50000, 3), r2 = spheres(a.d, 50000, 3);
    ASSERT_EQ(r1.status, RCP_SUCCESS);
    EXPECT_EQ(std::memcmp(r1.D.data(), r2.D.data(), r1.D.size() * sizeof(double)), 0);
    EXPECT_EQ(r1.counts, r2.counts);
    EXPECT_EQ(r1.n_min, r2.n_min);
}

}  // namespace
