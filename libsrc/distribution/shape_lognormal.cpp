// SPDX-License-Identifier: MIT
// The lognormal component kind and its sigma -> 0 limit, the monodisperse
// kind (sigma == 0 exactly; docs/algorithm.md section 1).
#include "distribution/shape.hpp"

#include <boost/math/quadrature/gauss.hpp>
#include <cmath>

#include "common/normal.hpp"
#include "common/special.hpp"
#include "distribution/component.hpp"  // kSigmaMax
#include "distribution/shape_detail.hpp"

namespace rcpack {

using shape_detail::finite_positive;
using shape_detail::guard;

namespace {

constexpr double kInvSqrt2Pi = 0.39894228040143267794;

// P(z < Z <= t) for z < t, z < 0 (all callers have z <= -sigma).
double interval_probability(double z, double t) {
    const double w = t - z;
    if (w * (1.0 + std::fmax(std::fabs(z), std::fabs(t))) < 1.0) {
        // Narrow: Phi(t) - Phi(z) would cancel. phi is entire and varies by
        // less than a factor e over the interval: 10-point Gauss-Legendre is
        // exact to rounding.
        auto phi = [](double u) { return kInvSqrt2Pi * std::exp(-0.5 * u * u); };
        return boost::math::quadrature::gauss<double, 10>::integrate(phi, z, t);
    }
    if (t <= 0.0) return normal_p(t) - normal_p(z);  // Phi(z) <= Phi(t)/e: no cancellation
    return (0.5 - normal_p(z)) + (0.5 - normal_q(t));  // the interval holds 0
}

// The same in long double: shape_detail.hpp.
using shape_detail::interval_probability_ld;
using special::normal_q_l;

// ---- Lognormal (sigma > 0) ---------------------------------------------------
//
// The rod CDF (Eq. 25-26) without cancellation. With D0 = d43 e^(-3.5 sigma^2)
// the number median (Eq. 12), x = ln(L/D0), t = x / sigma, z = t - 2 sigma and
// B = (L^2/mu2) Phic(t) = e^(2x - 2 sigma^2) Phic(t):
//
//   F  = Phi(z) + B                                  (two non-negative terms)
//   Q  = 1 - F:
//     x <= sigma^2:  P(z < Z <= t) + Phic(t) (1 - e^(2x - 2 sigma^2))   (non-negative terms;
//                    the interval probability by Gauss-Legendre when narrow)
//     x >  sigma^2:  Phic(z) - B, in long double where B > 7/8 Phic(z)
//                    (narrow components' far upper tails)
//   dF/dL = 2 B / L, and in x: d2F/dx2 = 4 B - 2 phi(z) / sigma,
//   d3F/dx3 = 8 B - 4 phi(z) / sigma + 2 z phi(z) / sigma^2   (phi(z) = e^e phi(t))
//
// B is set to 0 where Phic(t) underflows (there e^(2x) may overflow; B is
// below 1e-300 for every distribution in the supported range). value_ld: F
// or Q the same way in long double (Boost.Math's erfc; about 1e-19
// relative). The surface weight uses d32 = d43 e^(-sigma^2) exactly, not d32
// rounded.
class Lognormal final : public Shape {
public:
    Lognormal(double d43, double sigma) : sigma_(sigma), two_sigma2_(2.0 * sigma * sigma) {
        exp2_ = std::ilogb(d43);
        const double dn = std::ldexp(d43, -exp2_);  // exact
        d0_ = dn * std::exp(-3.5 * sigma * sigma);
        // D0 in long double, whose exponent range holds v/d32 of any doubles:
        // F's inputs rounded to double would move a root where F is flat as
        // much as F's own rounding.
        d0_ld_ = dn * std::exp(-3.5L * (static_cast<long double>(sigma) * sigma));
        mu2_ = d0_ * d0_ * std::exp(two_sigma2_);
        d43_ = lo_ = hi_ = d43;
        d32_ = d43 * std::exp(-sigma * sigma);
        ref_ = d0_;
        // By number the lognormal of median D0: mu3 = D0^3 e^(9 sigma^2 / 2),
        // ln mu3 = 3 ln d43 - 6 sigma^2.
        log_mu3_ = 3.0 * std::log(dn) - 6.0 * sigma * sigma;
    }

    // D0 e^(sigma z), Phi(z) = p (Eq. 12 by number).
    double number_quantile(double p) const override {
        const double z = p < 0.5 ? -normal_q_inv(p) : normal_q_inv(1.0 - p);
        return d0_ * std::exp(sigma_ * z);
    }

    Eval eval(double L, bool upper, double w) const override {
        // ln(L/D0), accurate near D0 where L - D0 is exact.
        const double diff = L - d0_;
        const double x = std::fabs(diff) <= 0.5 * d0_ ? std::log1p(diff / d0_) : std::log(L / d0_);
        const double t = x / sigma_;
        const double z = t - 2.0 * sigma_;
        const double e = 2.0 * x - two_sigma2_;  // ln(L^2 / mu2)
        const double pct = normal_q(t);
        const double B = pct > 0.0 ? std::exp(e) * pct : 0.0;
        const double density = 2.0 * B / L;
        const double pz = kInvSqrt2Pi * std::exp(-0.5 * z * z) / sigma_;  // phi(z) / sigma
        const double d2x = 4.0 * B - 2.0 * pz, d3x = 8.0 * B - 4.0 * pz + 2.0 * z * pz / sigma_;
        return {w * value(upper, z, t, e, pct, B), w * density, w * d2x, w * d3x, 0.0, HUGE_VAL};
    }

    bool has_long_double() const override { return true; }
    long double value_ld(double L, bool upper) const override {
        const long double Ll = L, d = d0_ld_, sg = sigma_;
        const long double diff = Ll - d;
        const long double x = std::fabs(diff) <= 0.5L * d ? std::log1p(diff / d) : std::log(Ll / d);
        const long double t = x / sg, z = t - 2.0L * sg, e = 2.0L * x - 2.0L * sg * sg;
        const long double pct = normal_q_l(t);
        const long double B = pct > 0.0L ? std::exp(e) * pct : 0.0L;
        if (!upper) return normal_q_l(-z) + B;
        if (e <= 0.0L) return interval_probability_ld(z, t) + pct * -std::expm1(e);
        const long double q = normal_q_l(z) - B;
        return q > 0.0L ? q : 0.0L;
    }

    // F <= L^2 / mu2 (Eq. 25); Q <= Phic(t - 2 sigma).
    double lower_bound(double p) const override { return 0.5 * std::sqrt(p * mu2_); }
    double upper_bound(double q) const override { return d0_ * std::exp(sigma_ * (2.0 * sigma_ + normal_q_inv(q))); }
    double mu2() const override { return mu2_; }

    double log_surface_weight(double v, int e) const override {
        return std::log(v) - std::log(std::ldexp(d43_, -e)) + sigma_ * sigma_;
    }
    long double surface_weight_ld(double v, int e) const override {
        return v / static_cast<long double>(std::ldexp(d43_, -e)) * std::exp(static_cast<long double>(sigma_) * sigma_);
    }
    double log_width() const override { return sigma_; }

private:
    // F (lower) or Q (upper) from the parts eval shares with the density.
    static double value(bool upper, double z, double t, double e, double pct, double B) {
        if (!upper) return normal_p(z) + B;
        if (e <= 0.0) return interval_probability(z, t) + pct * -std::expm1(e);
        const double a = normal_q(z);
        if (B <= 0.875 * a) return a - B;  // loses at most 3 bits
        // Phic(z) and B within 1/8 of each other: 11 more bits from long double.
        using boost::math::erfc;
        const long double tl = t, zl = z;
        const long double al = 0.5L * erfc(zl * 0.70710678118654752440L, detail::NoThrow());
        const long double bl =
            std::exp(static_cast<long double>(e)) * 0.5L * erfc(tl * 0.70710678118654752440L, detail::NoThrow());
        const long double q = al - bl;
        return q > 0.0L ? static_cast<double>(q) : 0.0;
    }

    double sigma_, two_sigma2_;  // two_sigma2_ = 2 sigma^2: mu2 = D0^2 e^(2 sigma^2)
    double d0_ = 1.0, mu2_ = 1.0;  // in units of 2^exp2()
    long double d0_ld_ = 1.0L;
};

// ---- Monodisperse ------------------------------------------------------------
//
// Eq. 30 of one diameter D: F = (L/D)^2 below D, 1 above; Q = (D - L)(D + L)/D^2
// (D - L exact near D); in x = ln L below D, F = e^(2 (x - ln D)). The
// surface weight is Shape's, from d32 = D.
class Monodisperse final : public Shape {
public:
    explicit Monodisperse(double d) {
        exp2_ = std::ilogb(d);
        d_ = std::ldexp(d, -exp2_);
        d43_ = d32_ = lo_ = hi_ = d;
        ref_ = d_;
        log_mu3_ = 3.0 * std::log(d_);
    }

    // Every quantile is the diameter (nothing evaluated).
    double number_quantile(double) const override { return d_; }

    Eval eval(double L, bool upper, double w) const override {
        if (L < d_) {
            const double r = L / d_;
            return {w * (upper ? ((d_ - L) / d_) * ((d_ + L) / d_) : r * r), w * 2.0 * r / d_, w * 4.0 * r * r,
                    w * 8.0 * r * r, 0.0, d_};
        }
        return {upper ? 0.0 : w, 0.0, 0.0, 0.0, d_, HUGE_VAL};
    }

    bool has_long_double() const override { return true; }
    long double value_ld(double L, bool upper) const override {
        const long double d = d_, l = L;
        if (l < d) return upper ? ((d - l) / d) * ((d + l) / d) : (l / d) * (l / d);
        return upper ? 0.0L : 1.0L;
    }

    double lower_bound(double p) const override { return 0.5 * std::sqrt(p * mu2()); }
    double upper_bound(double) const override { return d_; }
    double mu2() const override { return d_ * d_; }
    std::size_t kink_count() const override { return 1; }
    void kinks(std::vector<double>& out) const override { out.push_back(d_); }
    bool piecewise_quadratic() const override { return true; }
    void points(std::vector<std::pair<double, double>>& out) const override { out.emplace_back(d_, 1.0); }

private:
    double d_ = 1.0;  // in units of 2^exp2()
};

}  // namespace

Status make_lognormal(double d43, double sigma, ShapePtr& out) noexcept {
    if (!finite_positive(d43) || !std::isfinite(sigma) || !(sigma >= 0.0)) return Status::invalid_value;
    if (sigma > kSigmaMax) return Status::out_of_range;
    return guard([&] {
        if (sigma == 0.0)
            out = std::make_shared<Monodisperse>(d43);
        else
            out = std::make_shared<Lognormal>(d43, sigma);
        return Status::ok;
    });
}

}  // namespace rcpack
