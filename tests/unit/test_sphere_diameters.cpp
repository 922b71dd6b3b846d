// SPDX-License-Identifier: MIT
// The number distribution of every component kind (Shape::number_quantile,
// Shape::log_number_per_volume; libsrc/distribution/shape*.cpp) against an
// independent computation: the number density g(D) / D^3 of the kind's own
// definition by volume (or by number, the truncated Gaussian), integrated
// by adaptive Gauss-Kronrod in long double up to the quantile (from below
// for p < 1/2, from above for p >= 1/2, so that each tail is checked in its
// own digits); monotone in p; finite and ordered at p = 1e-12 and 1 - 1e-12.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <functional>
#include <vector>

#include "distribution/shape.hpp"

namespace {

using LD = long double;
using Density = std::function<LD(LD)>;  // number density (unnormalised) at D, caller units

// int_a^b n(D) dD over the pieces between the sorted break points, in
// x = ln D (linear in D where a = 0).
LD integrate(const Density& n, LD a, LD b, const std::vector<LD>& breaks) {
    std::vector<LD> pts{a};
    for (LD x : breaks)
        if (x > a && x < b) pts.push_back(x);
    pts.push_back(b);
    LD sum = 0.0L;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const LD lo = pts[i], hi = pts[i + 1];
        if (lo == 0.0L) {
            sum += boost::math::quadrature::gauss_kronrod<LD, 61>::integrate(n, lo, hi, 12, 1e-15L);
        } else {
            auto f = [&](LD x) { return n(std::exp(x)) * std::exp(x); };
            sum += boost::math::quadrature::gauss_kronrod<LD, 61>::integrate(f, std::log(lo), std::log(hi), 12, 1e-15L);
        }
    }
    return sum;
}

struct Case {
    rcpack::ShapePtr shape;
    Density n;            // number density by the kind's definition
    LD lo, hi;            // where it lives (beyond: a negligible number, below 1e-20 of the least checked)
    std::vector<LD> breaks;
    Density volume;       // g(D) for the mu3 check (null: from n)
};

double quantile(const rcpack::Shape& s, double p) { return std::ldexp(s.number_quantile(p), s.exp2()); }

void check_case(const Case& c) {
    const rcpack::Shape& s = *c.shape;
    ASSERT_TRUE(s.number_finite());
    const LD total = integrate(c.n, c.lo, c.hi, c.breaks);
    for (double p : {1e-12, 1e-6, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 1 - 1e-6, 1 - 1e-12}) {
        const double D = quantile(s, p);
        ASSERT_TRUE(std::isfinite(D) && D > 0.0) << p;
        // The quantile rounded to a double moves its CDF by up to the number
        // density times half an ulp of D: 2 such ulps allowed besides 1e-9.
        const double slack = static_cast<double>(c.n(D) / total) * 2.0 * D * 0x1p-53;
        if (p < 0.5) {
            const LD got = integrate(c.n, c.lo, D, c.breaks) / total;
            EXPECT_NEAR(static_cast<double>(got), p, 1e-9 * p + slack) << "p = " << p << ", D = " << D;
        } else {
            const LD got = integrate(c.n, D, c.hi, c.breaks) / total;
            EXPECT_NEAR(static_cast<double>(got), 1.0 - p, 1e-9 * (1.0 - p) + slack) << "p = " << p << ", D = " << D;
        }
    }
    double prev = 0.0;
    for (int j = 1; j < 2000; ++j) {
        const double D = quantile(s, j / 2000.0);
        EXPECT_GE(D, prev) << j;
        prev = D;
    }
    const double t0 = quantile(s, 1e-12), t1 = quantile(s, 0.5), t2 = quantile(s, 1 - 1e-12);
    EXPECT_TRUE(std::isfinite(t0) && std::isfinite(t2));
    EXPECT_LT(t0, t1);
    EXPECT_LT(t1, t2);
    // 1 / mu3 = int g / D^3 over int g (g the volume density: n D^3).
    const Density g = c.volume ? c.volume : Density([&](LD D) { return c.n(D) * D * D * D; });
    const LD inv_mu3 = total / integrate(g, c.lo, c.hi, c.breaks);
    EXPECT_NEAR(s.log_number_per_volume(1.0, 0), static_cast<double>(std::log(inv_mu3)), 1e-10);
}

TEST(NumberQuantile, Lognormal) {
    for (double sigma : {0.1, 0.3, 1.0, 2.5}) {
        const double d43 = 3e-6;
        Case c;
        ASSERT_EQ(rcpack::make_lognormal(d43, sigma, c.shape), rcpack::Status::ok);
        // By volume: lognormal of volume median d43 e^(-sigma^2/2); number = volume / D^3.
        const LD dv = d43 * std::exp(-0.5L * sigma * sigma), sg = sigma;
        c.volume = [=](LD D) {
            const LD z = std::log(D / dv) / sg;
            return std::exp(-0.5L * z * z) / D;
        };
        c.n = [=](LD D) { return c.volume(D) / (D * D * D); };
        c.lo = dv * std::exp(-3.0L * sg * sg - 12.0L * sg);
        c.hi = dv * std::exp(12.0L * sg);  // the volume's upper tail too (the mu3 check)
        SCOPED_TRACE(sigma);
        check_case(c);
    }
}

TEST(NumberQuantile, MonodisperseIsItsDiameter) {
    rcpack::ShapePtr s;
    ASSERT_EQ(rcpack::make_lognormal(7.25, 0.0, s), rcpack::Status::ok);
    for (double p : {1e-12, 0.3, 0.5, 1 - 1e-12}) EXPECT_EQ(quantile(*s, p), 7.25);
    EXPECT_NEAR(s->log_number_per_volume(2.0, 0), std::log(2.0 / (7.25 * 7.25 * 7.25)), 1e-14);
}

TEST(NumberQuantile, Table) {
    const std::vector<double> e{1e-6, 2e-6, 5e-6, 1e-5, 3e-5, 1e-4}, sh{0.1, 0.25, 0.0, 0.4, 0.25};
    Case c;
    ASSERT_EQ(rcpack::make_table(5, e.data(), sh.data(), c.shape), rcpack::Status::ok);
    c.volume = [=](LD D) {  // uniform in ln D inside each class
        for (std::size_t k = 0; k < sh.size(); ++k)
            if (D >= e[k] && D < e[k + 1]) return static_cast<LD>(sh[k]) / (D * std::log(static_cast<LD>(e[k + 1]) / e[k]));
        return 0.0L;
    };
    c.n = [=](LD D) { return c.volume(D) / (D * D * D); };
    c.lo = e.front();
    c.hi = e.back();
    c.breaks.assign(e.begin(), e.end());
    check_case(c);
}

TEST(NumberQuantile, PowerLaw) {
    for (double q : {-2.0, 0.0, 0.5, 3.0, 4.5, 9.0}) {
        const double dmin = 0.5, dmax = 800.0;
        Case c;
        ASSERT_EQ(rcpack::make_power_law(dmin, dmax, q, c.shape), rcpack::Status::ok);
        c.volume = [=](LD D) { return std::pow(D, static_cast<LD>(q) - 1.0L); };  // d/dD of D^q (ln D at q = 0)
        c.n = [=](LD D) { return c.volume(D) / (D * D * D); };
        c.lo = dmin;
        c.hi = dmax;
        SCOPED_TRACE(q);
        check_case(c);
    }
}

TEST(NumberQuantile, RosinRammler) {
    for (double k : {3.3, 4.0, 7.0, 30.0}) {
        const double x = 40.0;
        Case c;
        ASSERT_EQ(rcpack::make_rosin_rammler(x, k, c.shape), rcpack::Status::ok);
        c.volume = [=](LD D) {
            const LD r = D / x;
            return std::pow(r, static_cast<LD>(k) - 1.0L) * std::exp(-std::pow(r, static_cast<LD>(k)));
        };
        c.n = [=](LD D) { return c.volume(D) / (D * D * D); };
        // Below D the number is ~ (D/x)^(k-3): 1e-20 of the least checked (1e-12) below lo.
        c.lo = x * std::pow(1e-32L, 1.0L / (k - 3.0));
        c.hi = x * std::pow(80.0L, 1.0L / k);  // e^-80 of the volume above
        SCOPED_TRACE(k);
        check_case(c);
    }
}

TEST(NumberQuantile, RosinRammlerWithoutFiniteNumber) {
    for (double k : {1.1, 2.0, 3.0}) {
        rcpack::ShapePtr s;
        ASSERT_EQ(rcpack::make_rosin_rammler(1.0, k, s), rcpack::Status::ok);
        EXPECT_FALSE(s->number_finite()) << k;
    }
}

TEST(NumberQuantile, TruncatedGaussian) {
    for (auto ms : std::vector<std::pair<double, double>>{{0.0, 2.0}, {1.0, 2.0}, {10.0, 3.0}, {50.0, 1.0}}) {
        const double mean = ms.first, sd = ms.second;
        Case c;
        ASSERT_EQ(rcpack::make_gaussian(mean, sd, c.shape), rcpack::Status::ok);
        c.n = [=](LD D) {
            const LD z = (D - mean) / sd;
            return std::exp(-0.5L * z * z);
        };
        c.lo = 0.0L;
        c.hi = mean + 14.0L * sd;
        c.breaks = {static_cast<LD>(std::max(mean - 8.0 * sd, 0.0)), static_cast<LD>(mean),
                    static_cast<LD>(mean + 2.0 * sd), static_cast<LD>(mean + 6.0 * sd)};
        SCOPED_TRACE(mean);
        check_case(c);
    }
}

TEST(NumberQuantile, SampleIsDiscrete) {
    const std::vector<double> d{3.0, 1.0, 2.0, 5.0}, w{1.0, 2.0, 0.0, 1.0};  // cumulative 2, 3, 4 of 4 (2.0 has none)
    rcpack::ShapePtr s;
    ASSERT_EQ(rcpack::make_sample(4, d.data(), w.data(), s), rcpack::Status::ok);
    EXPECT_EQ(quantile(*s, 1e-12), 1.0);
    EXPECT_EQ(quantile(*s, 0.5), 1.0);  // reaches 2/4 exactly at 1.0
    EXPECT_EQ(quantile(*s, 0.5000001), 3.0);
    EXPECT_EQ(quantile(*s, 0.75), 3.0);
    EXPECT_EQ(quantile(*s, 0.7500001), 5.0);
    EXPECT_EQ(quantile(*s, 1 - 1e-12), 5.0);
    // mu3 = (2 + 27 + 125) / 4.
    EXPECT_NEAR(s->log_number_per_volume(1.0, 0), std::log(4.0 / 154.0), 1e-14);
}

}  // namespace
