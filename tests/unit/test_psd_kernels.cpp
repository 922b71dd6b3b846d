// SPDX-License-Identifier: MIT
// White-box: every component kind's F, Q = 1 - F and dF/dL against direct
// numerical quadrature of Eq. 25 (Boost tanh_sinh, exp_sinh, Gauss-Kronrod)
// or Eq. 30, the long double values, the brackets of RodCdf, and rods of
// mixtures of all kinds against exact per-rod solves; the reader's
// streamed reading of long lists against its general reading.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "distribution/distribution.hpp"
#include "kernel_util.hpp"
#include "psd/psd_text.hpp"
#include "rods/quantile.hpp"
#include "rods/rod_cdf.hpp"
#include "rods/rod_generator.hpp"
#include "distribution/shape.hpp"

namespace {

using rcpack::Status;
using LD = double;  // the reference quadratures (1e-15 relative) are far below the 1e-10 tested
using Fn = std::function<LD(LD)>;

// integral of f over [a, b] (b may be +inf), split at the given points.
LD integrate(const Fn& f, LD a, LD b, std::vector<LD> cuts = {}) {
    cuts.push_back(a);
    cuts.push_back(b);
    std::sort(cuts.begin(), cuts.end());
    LD sum = 0.0;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const LD lo = cuts[i], hi = cuts[i + 1];
        if (!(lo >= a && hi <= b && hi > lo)) continue;
        if (std::isinf(hi)) {
            boost::math::quadrature::exp_sinh<LD> es;
            sum += es.integrate([&](LD x) { return f(x); }, lo, hi, 1e-13);
        } else if (lo == 0.0) {  // endpoint singularities (Rosin-Rammler near D = 0)
            boost::math::quadrature::tanh_sinh<LD> ts;
            sum += ts.integrate([&](LD x) { return f(x); }, lo, hi, 1e-13);
        } else {  // in pieces of at most a factor 2 (integrands like 1/D^4 over decades)
            for (LD x = lo; x < hi;) {
                const LD y = std::min(hi, 2.0 * x);
                sum += boost::math::quadrature::gauss_kronrod<LD, 61>::integrate(f, x, y, 8, 1e-13);
                x = y;
            }
        }
    }
    return sum;
}

// integral over [a, b] (a >= L) of f(D, D - L), in the variable t = D - L so
// that D - L is exact however close D is to L.
LD integrate_from(LD L, const std::function<LD(LD, LD)>& f, LD a, LD b, std::vector<LD> cuts) {
    for (LD& c : cuts) c -= L;
    return integrate([&](LD t) { return f(L + t, t); }, a - L, b - L, cuts);
}

// Eq. 25 from a volume density g (integral 1) on (lo, hi), cut at `cuts`:
// F = d32 [int_0^L g/D + L^2 int_L^inf g/D^3], Q = d32 int_L^inf g (D^2 - L^2)/D^3,
// dF/dL = 2 L d32 int_L^inf g/D^3, 1/d32 = int g/D.
struct Ref {
    LD F, Q, dens;
};
Ref eq25_volume(const Fn& g, LD lo, LD hi, const std::vector<LD>& cuts, LD L) {
    const LD S = integrate([&](LD D) { return g(D) / D; }, lo, hi, cuts);
    const LD A = L > lo ? integrate([&](LD D) { return g(D) / D; }, lo, std::min(L, hi), cuts) : 0.0;
    const LD B = L < hi ? integrate([&](LD D) { return g(D) / (D * D * D); }, std::max(L, lo), hi, cuts) : 0.0;
    const LD C = L < hi ? integrate_from(L, [&](LD D, LD t) { return g(D) * (t * (D + L)) / (D * D * D); }, std::max(L, lo), hi, cuts)
                        : 0.0;
    return {(A + L * L * B) / S, C / S, 2.0 * L * B / S};
}
// The same from a number density p (Eq. 25 as printed).
Ref eq25_number(const Fn& p, LD lo, LD hi, const std::vector<LD>& cuts, LD L) {
    const LD mu2 = integrate([&](LD D) { return D * D * p(D); }, lo, hi, cuts);
    const LD A = integrate([&](LD D) { return D * D * p(D); }, lo, L, cuts);
    const LD U = integrate(p, L, hi, cuts);
    const LD C = integrate_from(L, [&](LD D, LD t) { return t * (D + L) * p(D); }, L, hi, cuts);
    return {(A + L * L * U) / mu2, C / mu2, 2.0 * L * U / mu2};
}

double rel(double x, LD r) { return r == 0.0 ? std::fabs(x) : static_cast<double>(std::fabs(x - r) / std::fabs(r)); }

// Evaluates the shape at L (caller units) and compares with the reference.
void expect_matches(const rcpack::Shape& s, double L, const Ref& r, const std::string& what) {
    const double Ln = std::ldexp(L, -s.exp2());
    const rcpack::Shape::Eval f = s.eval(Ln, false, 1.0), q = s.eval(Ln, true, 1.0);
    const double dens = std::ldexp(f.density, -s.exp2());
    // Relative to the value, except where the reference itself is within
    // rounding of 0 (Q at or beyond the largest size).
    if (r.F > 1e-300L) EXPECT_LT(rel(f.value, r.F), 1e-10) << what << " F at L=" << L;
    if (r.Q > 1e-250L) EXPECT_LT(rel(q.value, r.Q), 1e-10) << what << " Q at L=" << L << " Q=" << (double)r.Q;
    else EXPECT_LE(q.value, 1e-250) << what;
    if (r.dens > 1e-300L) EXPECT_LT(rel(dens, r.dens), 1e-10) << what << " dF/dL at L=" << L;
    EXPECT_EQ(q.density, f.density);
    EXPECT_TRUE(std::isfinite(f.value) && std::isfinite(q.value) && std::isfinite(dens));
}

// Lengths from far below to far above the sizes of a component.
std::vector<double> lengths(double lo, double hi) {
    std::vector<double> L;
    for (double x : {1e-9, 1e-5, 1e-2, 0.1, 0.3, 0.5}) L.push_back(lo * x);
    for (int k = 0; k <= 16; ++k) L.push_back(lo * std::pow(hi / lo, k / 16.0));
    return L;
}

// The lognormal by number density (Eq. 11): p(D) ~ exp(-ln^2(D/D0) / (2 sigma^2)) / D,
// D0 = d43 e^(-3.5 sigma^2), integrated over 14 sigma either side of where
// p and D^2 p carry their mass.
TEST(PsdKernels, LognormalMatchesQuadrature) {
    for (double sigma : {0.05, 0.3, 1.0, 2.0}) {
        const double d43 = 3.0;
        rcpack::ShapePtr s;
        ASSERT_EQ(rcpack::make_lognormal(d43, sigma, s), Status::ok);
        EXPECT_EQ(s->log_width(), sigma);
        EXPECT_EQ(s->d43(), d43);
        const LD d0 = d43 * std::exp(-3.5 * sigma * sigma), sg = sigma;
        Fn p = [&](LD D) -> LD { const LD u = std::log(D / d0) / sg; return std::exp(-0.5 * u * u) / D; };
        const LD lo = d0 * std::exp(-14.0 * sg), hi = d0 * std::exp(14.0 * sg + 2.0 * sg * sg);
        std::vector<LD> cuts;
        for (int j = -14; j <= 18; ++j) cuts.push_back(d0 * std::exp(j * sg));
        std::vector<double> Ls;
        for (double t : {-20.0, -4.0, -2.0, -1.0, -0.1, 0.0, 0.3, 1.0, 2.0, 3.0, 5.0})
            Ls.push_back(static_cast<double>(d0 * std::exp((t + 2.0 * sg) * sg)));
        for (double L : Ls) {
            std::vector<LD> c = cuts;
            c.push_back(L);
            expect_matches(*s, L, eq25_number(p, lo, hi, c, L), "lognormal sigma=" + std::to_string(sigma));
        }
    }
}

// sigma == 0 exactly is the monodisperse kind: Eq. 30 of one diameter.
TEST(PsdKernels, MonodisperseIsEq30) {
    const double D = 0.7;
    rcpack::ShapePtr s;
    ASSERT_EQ(rcpack::make_lognormal(D, 0.0, s), Status::ok);
    EXPECT_TRUE(s->piecewise_quadratic());
    EXPECT_EQ(s->kink_count(), 1u);
    EXPECT_EQ(s->log_width(), 0.0);
    for (double L : {1e-9, 0.1, 0.5, 0.699999, 0.7, 0.8, 5.0}) {
        const LD l = L, d = D;
        const Ref r = L < D ? Ref{l * l / (d * d), (d - l) * (d + l) / (d * d), 2 * l / (d * d)} : Ref{1.0, 0.0, 0.0};
        expect_matches(*s, L, r, "monodisperse");
    }
}

// value_ld agrees with eval within eval's accuracy (a few ulps, 1e-14 in
// the far upper tail where Q is a difference) for the kinds that have it; a
// mixture has it where every kind does.
TEST(PsdKernels, LongDoubleWhereEveryKindHasIt) {
    rcpack::ShapePtr ln, mono, table;
    ASSERT_EQ(rcpack::make_lognormal(2.0, 0.8, ln), Status::ok);
    ASSERT_EQ(rcpack::make_lognormal(5.0, 0.0, mono), Status::ok);
    const double e[] = {1.0, 2.0}, sh[] = {1.0};
    ASSERT_EQ(rcpack::make_table(1, e, sh, table), Status::ok);
    EXPECT_TRUE(ln->has_long_double());
    EXPECT_TRUE(mono->has_long_double());
    EXPECT_FALSE(table->has_long_double());
    rcpack::Distribution d;
    ASSERT_EQ(d.add(rcpack::shape_component(ln, 1.0)), Status::ok);
    ASSERT_EQ(d.add(rcpack::shape_component(mono, 0.5)), Status::ok);
    rcpack::RodCdf cdf;
    ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
    ASSERT_TRUE(cdf.has_long_double());
    for (double L : {0.01, 0.3, 1.0, 2.5, 4.9, 5.0, 20.0})
        for (bool upper : {false, true}) {
            const double v = upper ? cdf.tail(L / cdf.scale()) : cdf.cdf(L / cdf.scale());
            const long double w = cdf.value_ld(L / cdf.scale(), upper);
            EXPECT_LE(std::fabs(static_cast<double>(w) - v), 1e-13 * v + 1e-300) << L << " " << upper;
        }
    ASSERT_EQ(d.add(rcpack::shape_component(table, 0.5)), Status::ok);
    ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
    EXPECT_FALSE(cdf.has_long_double());
    EXPECT_TRUE(std::isnan(cdf.value_ld(1.0, false)));
}

TEST(PsdKernels, TableMatchesQuadrature) {
    const double edges[] = {0.5, 0.8, 1.0, 1.0000001, 2.0, 7.0, 40.0};
    const double shares[] = {0.1, 0.25, 1e-7, 0.3, 0.0, 0.35 - 1e-7};
    rcpack::ShapePtr s;
    ASSERT_EQ(rcpack::make_table(6, edges, shares, s), Status::ok);
    // Volume density uniform in ln D inside each class.
    Fn g = [&](LD D) -> LD {
        for (int k = 0; k < 6; ++k)
            if (D >= edges[k] && D <= edges[k + 1]) return shares[k] / (D * std::log(static_cast<LD>(edges[k + 1]) / edges[k]));
        return 0.0;
    };
    const std::vector<LD> cuts(edges, edges + 7);
    std::vector<double> Ls = lengths(0.5, 40.0);
    for (double e : edges) {
        Ls.push_back(e);
        Ls.push_back(e * (1 + 1e-9));
        Ls.push_back(e * (1 - 1e-9));
    }
    for (double L : Ls) expect_matches(*s, L, eq25_volume(g, 0.5, 40.0, cuts, L), "table");
}

TEST(PsdKernels, PowerLawMatchesQuadrature) {
    for (double q : {-10.0, -1.0, 0.0, 0.37, 0.5, 1.0, 3.0, 10.0}) {
        for (auto [dmin, dmax] : {std::pair{0.01, 1.0}, std::pair{3.0, 3.001}, std::pair{1e-6, 5.0}}) {
            rcpack::ShapePtr s;
            ASSERT_EQ(rcpack::make_power_law(dmin, dmax, q, s), Status::ok);
            const LD a = dmin, b = dmax;
            const LD norm = q == 0.0 ? std::log(b / a) : (std::pow(b, (LD)q) - std::pow(a, (LD)q)) / q;
            Fn g = [&](LD D) -> LD { return D >= a && D <= b ? std::pow(D, (LD)q - 1.0) / norm : 0.0; };
            for (double L : lengths(dmin, dmax))
                expect_matches(*s, L, eq25_volume(g, a, b, {}, L), "power law q=" + std::to_string(q));
        }
    }
}

TEST(PsdKernels, RosinRammlerMatchesQuadrature) {
    for (double k : {1.1, 1.5, 2.0, 3.0, 4.5, 10.0, 30.0}) {
        const double x = 2.5;
        rcpack::ShapePtr s;
        ASSERT_EQ(rcpack::make_rosin_rammler(x, k, s), Status::ok);
        Fn g = [&](LD D) -> LD {
            const LD r = D / x, rk = std::pow(r, (LD)k);
            return rk > 1e4 ? 0.0 : (k / x) * (rk / r) * std::exp(-rk);
        };
        std::vector<double> Ls;
        for (double f : {1e-12, 1e-6, 1e-3, 0.05, 0.3, 0.7, 0.95, 1.0, 1.05, 1.3, 1.6, 2.0, 2.5, 3.0})
            if (std::pow(f, k) < 60.0) Ls.push_back(f * x);
        for (double L : Ls)
            expect_matches(*s, L, eq25_volume(g, 0.0, INFINITY, {(LD)x}, L), "Rosin-Rammler k=" + std::to_string(k));
    }
}

TEST(PsdKernels, TruncatedGaussianMatchesQuadrature) {
    for (auto [m, sd] : {std::pair{10.0, 1.0}, std::pair{1.0, 1.0}, std::pair{0.0, 1.0}, std::pair{1.0, 3.0},
                         std::pair{100.0, 1.0}, std::pair{3.0, 1.0}, std::pair{1e4, 1.0}}) {
        rcpack::ShapePtr s;
        ASSERT_EQ(rcpack::make_gaussian(m, sd, s), Status::ok);
        Fn p = [&](LD D) -> LD { const LD z = (D - m) / sd; return std::exp(-0.5 * z * z); };
        const LD hi = m + 40.0 * sd;
        std::vector<LD> cuts;
        for (int j = -8; j <= 8; ++j)
            if (m + j * sd > 0.0) cuts.push_back(m + j * sd);
        std::vector<double> Ls;
        for (double f : {1e-9, 1e-3, 0.1}) Ls.push_back(f * (m + sd));
        for (double z : {-5.0, -2.0, -0.3, 0.0, 0.5, 2.0, 4.5, 7.0, 10.0})
            if (m + z * sd > 0.0) Ls.push_back(m + z * sd);
        for (double L : Ls) {
            std::vector<LD> c = cuts;
            for (double f : {0.0, 0.01, 0.1, 0.5, 1.0, 2.0, 4.0}) c.push_back(L + f * sd);
            expect_matches(*s, L, eq25_number(p, 0.0, hi, c, L), "Gaussian mean=" + std::to_string(m));
        }
    }
}

TEST(PsdKernels, SampleIsEq30) {
    const double D[] = {3.0, 1.0, 2.0, 2.0, 0.5};
    const double w[] = {1.0, 4.0, 0.5, 0.5, 0.0};  // 0.5: ignored (weight 0); 2.0 twice: merged
    rcpack::ShapePtr s;
    ASSERT_EQ(rcpack::make_sample(5, D, w, s), Status::ok);
    auto ref = [&](LD L) {  // Eq. 30 with number weights
        LD num = 0, mu2 = 0, U = 0, C = 0;
        for (int i = 0; i < 5; ++i) {
            mu2 += w[i] * D[i] * D[i];
            if (D[i] <= L) num += w[i] * D[i] * D[i];
            else { U += w[i]; C += w[i] * (D[i] - L) * (D[i] + L); }
        }
        return Ref{(num + L * L * U) / mu2, C / mu2, 2 * L * U / mu2};
    };
    for (double L : {0.1, 0.5, 0.999, 1.0, 1.5, 2.0, 2.5, 2.9999999, 3.0, 4.0}) expect_matches(*s, L, ref(L), "sample");
    // d32 and d43 of the merged points.
    EXPECT_NEAR(s->d32(), (4.0 + 8.0 + 27.0) / (4.0 + 4.0 + 9.0), 1e-15);
    EXPECT_NEAR(s->d43(), (4.0 + 16.0 + 81.0) / (4.0 + 8.0 + 27.0), 1e-15);
}

// A distribution of one component of every kind (and lognormal, mono).
rcpack::Distribution all_kinds(bool with_sample) {
    rcpack::Distribution d;
    rcpack::ShapePtr s;
    const double e[] = {1.0, 2.0, 3.0, 5.0}, p[] = {0.2, 0.5, 0.3};
    EXPECT_EQ(d.add({1.0, 0.3, 1.0}), Status::ok);
    EXPECT_EQ(d.add({4.0, 0.0, 0.5}), Status::ok);
    EXPECT_EQ(rcpack::make_table(3, e, p, s), Status::ok);
    EXPECT_EQ(d.add(rcpack::shape_component(s, 1.0)), Status::ok);
    EXPECT_EQ(rcpack::make_power_law(0.1, 10.0, 0.37, s), Status::ok);
    EXPECT_EQ(d.add(rcpack::shape_component(s, 1.0)), Status::ok);
    EXPECT_EQ(rcpack::make_rosin_rammler(2.0, 1.5, s), Status::ok);
    EXPECT_EQ(d.add(rcpack::shape_component(s, 1.0)), Status::ok);
    EXPECT_EQ(rcpack::make_gaussian(3.0, 1.0, s), Status::ok);
    EXPECT_EQ(d.add(rcpack::shape_component(s, 1.0)), Status::ok);
    if (with_sample) {
        std::vector<double> D(3000);
        std::mt19937_64 rng(5);
        std::lognormal_distribution<double> ln(0.0, 0.4);
        for (double& x : D) x = ln(rng);
        EXPECT_EQ(rcpack::make_sample(3000, D.data(), nullptr, s), Status::ok);
        EXPECT_EQ(d.add(rcpack::shape_component(s, 0.7)), Status::ok);
    }
    return d;
}

// F(lower_bound(p)) <= p and Q(upper_bound(q)) <= q for each kind alone and mixed.
TEST(PsdKernels, BracketsAreBounds) {
    std::vector<rcpack::Distribution> ds;
    const rcpack::Distribution all = all_kinds(true);
    for (const rcpack::Component& c : all.components()) {
        rcpack::Distribution one;
        ASSERT_EQ(one.add(c), Status::ok);
        ds.push_back(one);
    }
    ds.push_back(all);
    rcpack::ShapePtr s;
    for (double k : {1.1, 30.0}) {
        ASSERT_EQ(rcpack::make_rosin_rammler(1.0, k, s), Status::ok);
        rcpack::Distribution d;
        ASSERT_EQ(d.add(rcpack::shape_component(s, 1.0)), Status::ok);
        ds.push_back(d);
    }
    for (const rcpack::Distribution& d : ds) {
        rcpack::RodCdf cdf;
        ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
        for (double p : {0.5, 0.1, 1e-3, 1e-6, 1e-9, 1e-12, 4.5e-13}) {
            const double lo = cdf.lower_bound(p), hi = cdf.upper_bound(p);
            ASSERT_TRUE(lo > 0.0 && std::isfinite(hi) && lo < hi) << p;
            EXPECT_LE(cdf.cdf(lo), p);
            EXPECT_LE(cdf.tail(hi), p);
        }
    }
}


// Rod i solved on its own, from the brackets (no extrapolated guess).
double exact_rod(const rcpack::RodCdf& cdf, std::int64_t n, std::int64_t i) {
    const bool upper = 2 * i - 1 <= n;
    const double s = static_cast<double>(2 * (upper ? i - 1 : n - i) + 1) / static_cast<double>(2 * n);
    const double q = 0.5 / static_cast<double>(n);
    double L = -1;
    EXPECT_EQ(rcpack::solve_quantile(cdf, upper, s, cdf.lower_bound(q), cdf.upper_bound(q), -1.0, L), Status::ok);
    return L;
}

// Table rods (Chebyshev pieces cut at every kink) against exact solves, for
// each kind alone and all mixed: 1e-13 relative, non-increasing, finite.
TEST(PsdKernels, TableRodsMatchExactSolves) {
    std::vector<rcpack::Distribution> ds;
    const rcpack::Distribution all = all_kinds(false);
    for (std::size_t i = 2; i < all.components().size(); ++i) {
        rcpack::Distribution one;
        ASSERT_EQ(one.add(all.components()[i]), Status::ok);
        ds.push_back(one);
    }
    ds.push_back(all);
    for (const rcpack::Distribution& d : ds) {
        rcpack::RodCdf cdf;
        ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
        const std::int64_t n = 20000;
        const std::vector<double> fast = generate(cdf, n, true), exact = generate(cdf, n, false);
        double worst = 0;
        for (std::int64_t i = 0; i < n; ++i) {
            ASSERT_TRUE(std::isfinite(fast[i]) && fast[i] > 0.0);
            if (i) ASSERT_LE(fast[i], fast[i - 1]);
            worst = std::max(worst, std::fabs(fast[i] - exact[i]) / exact[i]);
        }
        EXPECT_LT(worst, 1e-13) << d.components().size() << " components";
    }
}

// Samples: closed-form rods (Eq. 30 pieces) alone, with monodisperse
// components, and exact per-rod solves once a smooth kind joins: each
// against independent exact solves at sampled indices, 1e-13 relative.
TEST(PsdKernels, SampleRodsMatchExactSolves) {
    std::mt19937_64 rng(11);
    std::lognormal_distribution<double> ln(0.0, 0.6);
    std::uniform_real_distribution<double> u(0.5, 2.0);
    std::vector<double> D(100000), w(100000);
    for (std::size_t i = 0; i < D.size(); ++i) {
        D[i] = ln(rng);
        w[i] = u(rng);
    }
    for (std::size_t i = 0; i < 200; ++i) D[i] = D[i + 200];  // ties
    rcpack::ShapePtr s, s2;
    ASSERT_EQ(rcpack::make_sample(static_cast<std::int64_t>(D.size()), D.data(), w.data(), s), Status::ok);
    ASSERT_EQ(rcpack::make_sample(50, D.data() + 1000, nullptr, s2), Status::ok);
    for (int variant = 0; variant < 3; ++variant) {
        rcpack::Distribution d;
        ASSERT_EQ(d.add(rcpack::shape_component(s, 1.0)), Status::ok);
        if (variant >= 1) {
            ASSERT_EQ(d.add({3.0, 0.0, 0.3}), Status::ok);
            ASSERT_EQ(d.add(rcpack::shape_component(s2, 0.2)), Status::ok);
        }
        if (variant == 2) ASSERT_EQ(d.add({0.5, 0.4, 0.5}), Status::ok);
        rcpack::RodCdf cdf;
        ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
        EXPECT_EQ(cdf.piecewise_quadratic(), variant < 2);
        for (std::int64_t n : {std::int64_t(1), std::int64_t(7), std::int64_t(30001)}) {
            const std::vector<double> r = generate(cdf, n, true);
            for (std::int64_t i = 1; i < n; ++i) ASSERT_LE(r[i], r[i - 1]);
            std::vector<std::int64_t> idx;
            for (std::int64_t i = 1; i <= std::min<std::int64_t>(n, 40); ++i) idx.push_back(i);
            for (int k = 1; k < 64; ++k) idx.push_back(1 + (n - 1) * k / 64);
            for (std::int64_t i = std::max<std::int64_t>(1, n - 20); i <= n; ++i) idx.push_back(i);
            for (std::int64_t i : idx) {
                const double e = exact_rod(cdf, n, i);
                ASSERT_LE(std::fabs(r[i - 1] - e), 1e-13 * e) << "variant " << variant << " n " << n << " rod " << i;
            }
        }
    }
}

}  // namespace

// ---- The reader's streamed reading of long lists ---------------------------------

namespace {

// Bit for bit: the same status, refusal and reading.
void expect_same_reading(const std::string& text, rcpack::PsdOptions opt, const std::string& what) {
    using rcpack::PsdData;
    using rcpack::PsdDiagnostic;
    auto bits = [](const std::vector<double>& v) {
        return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
    };
    opt.stream_after = 0;
    opt.stream_min_bytes = 0;
    PsdData a;
    PsdDiagnostic da;
    const Status sa = rcpack::parse_psd_text(text.data(), text.size(), opt, a, da);
    for (const std::size_t after : {1, 2, 3, 7, 64}) {
        opt.stream_after = after;
        PsdData b;
        PsdDiagnostic db;
        const Status sb = rcpack::parse_psd_text(text.data(), text.size(), opt, b, db);
        const std::string at = what + ", streamed after " + std::to_string(after) + " lines";
        ASSERT_EQ(sa, sb) << at << ": " << da.message << " | " << db.message;
        EXPECT_EQ(da.message, db.message) << at;
        EXPECT_EQ(da.line, db.line) << at;
        EXPECT_EQ(da.column, db.column) << at;
        EXPECT_EQ(da.candidates, db.candidates) << at;
        EXPECT_EQ(da.decide_by, db.decide_by) << at;
        EXPECT_EQ(da.decide_values, db.decide_values) << at;
        if (sa != Status::ok) continue;
        EXPECT_EQ(a.kind, b.kind) << at;
        EXPECT_EQ(a.unit, b.unit) << at;
        EXPECT_EQ(a.rows, b.rows) << at;
        EXPECT_EQ(bits(a.edges), bits(b.edges)) << at;
        EXPECT_EQ(bits(a.shares), bits(b.shares)) << at;
        EXPECT_EQ(bits(a.diameters), bits(b.diameters)) << at;
        EXPECT_EQ(bits(a.weights), bits(b.weights)) << at;
        EXPECT_EQ(bits({a.size_min, a.size_max, a.value_sum, a.full_scale}),
                  bits({b.size_min, b.size_max, b.value_sum, b.full_scale})) << at;
        EXPECT_EQ(a.lines_after, b.lines_after) << at;
        EXPECT_EQ(a.value_column, b.value_column) << at;
        EXPECT_EQ(a.value_columns, b.value_columns) << at;
        EXPECT_EQ(a.encoding, b.encoding) << at;
        EXPECT_EQ(a.decimal_mark, b.decimal_mark) << at;
        EXPECT_EQ(a.thousands_mark, b.thousands_mark) << at;
        EXPECT_EQ(a.value_name, b.value_name) << at;
    }
}

}  // namespace

// A long list is streamed once its layout is decided on its first lines;
// the general reader of the whole text must give the same reading and the
// same refusal, word for word, wherever the stream starts: lists of one
// and two columns in every separator and line end, with headers, metadata,
// comments, weights, units, decimal commas and thousands, and a row that
// does not fit at every place.
TEST(PsdReader, StreamedListsReadAsTheGeneralReaderReadsThem) {
    std::mt19937_64 rng(20260101);
    std::lognormal_distribution<double> size(std::log(60.0), 0.6);
    std::uniform_int_distribution<int> count(0, 12);
    auto num = [&](double x, int style) {
        char buf[64];
        switch (style) {
            case 0: std::snprintf(buf, sizeof buf, "%.3f", x); break;
            case 1: std::snprintf(buf, sizeof buf, "%.2f", x); break;
            case 2: std::snprintf(buf, sizeof buf, "%.0f", x); break;
            case 3: std::snprintf(buf, sizeof buf, "%.9g", x); break;
            default: std::snprintf(buf, sizeof buf, "%.1f", 1000.0 * x); break;
        }
        return std::string(buf);
    };
    const char* headers[] = {"diameter_um", "Diameter (um)", "size", "diameter (mm)", "Diameter (phi)", "x", ""};
    const char* seps[] = {"\t", ";", ",", " ", "   "};
    const char* ends[] = {"\n", "\r\n", "\r"};
    const char* odd[] = {"n/a", "0.000", "12.5 um", "5.1e1", "-3", "51,464", "7.25%", "D50 (um)\t45.1", "# note", "",
                         "1.5\t2\t3", "0051.5", "1,234.5", "\"12.5\"", "1.000"};
    int cases = 0;
    for (int h = 0; h < 7; ++h)
        for (int cols = 1; cols <= 2; ++cols)
            for (int sp = 0; sp < 5; ++sp) {
                if (cols == 1 && sp > 0) continue;
                for (int style = 0; style < 5; ++style) {
                    const int rows = 40 + static_cast<int>(rng() % 60);
                    const char* end = ends[rng() % 3];
                    std::vector<std::string> lines;
                    if (rng() % 3 == 0) lines.push_back("Instrument: camera");
                    if (headers[h][0]) lines.push_back(cols == 1 ? headers[h] : std::string(headers[h]) + seps[sp] + "count");
                    for (int r = 0; r < rows; ++r) {
                        std::string v = num(size(rng), style);
                        if (sp == 1 && rng() % 2) std::replace(v.begin(), v.end(), '.', ',');
                        lines.push_back(cols == 1 ? v : v + seps[sp] + std::to_string(count(rng)));
                    }
                    auto join = [&](const std::vector<std::string>& ls) {
                        std::string t;
                        for (const std::string& l : ls) t += l + end;
                        return t;
                    };
                    rcpack::PsdOptions opt;
                    const std::string what = "header '" + std::string(headers[h]) + "', " + std::to_string(cols) +
                                             " columns, separator " + std::to_string(sp) + ", style " +
                                             std::to_string(style);
                    expect_same_reading(join(lines), opt, what);
                    opt.format = rcpack::PsdKind::sample;
                    opt.decimal_mark = rng() % 2 ? '.' : ',';
                    opt.assumed = rng() % 2 ? rcpack::SizeUnit::mm : rcpack::SizeUnit::phi;
                    if (cols == 2 && rng() % 2) opt.column = 2;
                    expect_same_reading(join(lines), opt, what + ", with options");
                    // A row that does not fit, early, in the middle and last.
                    for (const std::size_t at : {std::size_t{3}, lines.size() / 2, lines.size() - 1}) {
                        std::vector<std::string> bad = lines;
                        bad[at] = odd[rng() % (sizeof odd / sizeof *odd)];
                        expect_same_reading(join(bad), rcpack::PsdOptions{}, what + ", line " + std::to_string(at + 1) +
                                                                                 " '" + bad[at] + "'");
                    }
                    ++cases;
                }
            }
    EXPECT_GT(cases, 100);
}
