#include "rods/lognormal_rod_cdf.hpp"

#include <boost/math/quadrature/gauss.hpp>
#include <cmath>

#include "common/normal.hpp"
#include "common/special.hpp"

namespace rcpack {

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

// The same in long double.
using special::normal_pdf_l;
using special::normal_q_l;
long double interval_probability_ld(long double z, long double t) {
    const long double w = t - z;
    if (w * (1.0L + std::fmax(std::fabs(z), std::fabs(t))) < 1.0L)
        return boost::math::quadrature::gauss<long double, 20>::integrate(normal_pdf_l, z, t);
    if (t <= 0.0L) return normal_q_l(-t) - normal_q_l(-z);
    return (0.5L - normal_q_l(-z)) + (0.5L - normal_q_l(t));
}

}  // namespace

long double lognormal_rod_value_ld(double L, long double d0, double sigma, bool upper) {
    const long double Ll = L, d = d0, sg = sigma;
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

LognormalCdf lognormal_rod_cdf(double L, double d0, double sigma, double two_sigma2, bool upper) {
    // ln(L/D0), accurate near D0 where L - D0 is exact.
    const double diff = L - d0;
    const double x = std::fabs(diff) <= 0.5 * d0 ? std::log1p(diff / d0) : std::log(L / d0);
    const double t = x / sigma;
    const double z = t - 2.0 * sigma;
    const double e = 2.0 * x - two_sigma2;  // ln(L^2 / mu2)
    const double pct = normal_q(t);
    const double B = pct > 0.0 ? std::exp(e) * pct : 0.0;
    const double density = 2.0 * B / L;
    const double pz = kInvSqrt2Pi * std::exp(-0.5 * z * z) / sigma;  // phi(z) / sigma
    const double d2x = 4.0 * B - 2.0 * pz, d3x = 8.0 * B - 4.0 * pz + 2.0 * z * pz / sigma;
    if (!upper) return {normal_p(z) + B, density, d2x, d3x};
    if (e <= 0.0) return {interval_probability(z, t) + pct * -std::expm1(e), density, d2x, d3x};
    const double a = normal_q(z);
    if (B <= 0.875 * a) return {a - B, density, d2x, d3x};  // loses at most 3 bits
    // Phic(z) and B within 1/8 of each other: 11 more bits from long double.
    using boost::math::erfc;
    const long double tl = t, zl = z;
    const long double al = 0.5L * erfc(zl * 0.70710678118654752440L, detail::NoThrow());
    const long double bl = std::exp(static_cast<long double>(e)) * 0.5L * erfc(tl * 0.70710678118654752440L, detail::NoThrow());
    const long double q = al - bl;
    return {q > 0.0L ? static_cast<double>(q) : 0.0, density, d2x, d3x};
}

}  // namespace rcpack
