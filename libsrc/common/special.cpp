// SPDX-License-Identifier: MIT
#include "common/special.hpp"

#include <boost/math/special_functions/gamma.hpp>
#include <cfloat>
#include <cmath>

#include "common/normal.hpp"

namespace rcpack {
namespace special {

namespace {
constexpr long double kInvSqrt2L = 0.707106781186547524400844362104849039L;
constexpr long double kInvSqrt2PiL = 0.398942280401432677939946059934381868L;
constexpr long double kEpsL = LDBL_EPSILON;
}  // namespace

long double expm1_over_x(long double x) {
    if (std::fabs(x) < 1e-10L) return 1.0L + 0.5L * x;  // error below x^2/6
    return std::expm1(x) / x;
}

long double power_integral(long double p, long double a, long double b) {
    // ln(b/a) accurate also for b close to a (b - a exact there).
    const long double l = (b - a) <= a ? std::log1p((b - a) / a) : std::log(b / a);
    // (b^p - a^p)/p = b^p l E(-p l) for p >= 0, a^p l E(p l) for p < 0: the
    // power taken at the end where it is largest keeps E in (0, 1].
    if (p >= 0.0L) return std::pow(b, p) * l * expm1_over_x(-p * l);
    return std::pow(a, p) * l * expm1_over_x(p * l);
}

namespace {

long double upper_gamma_cf(long double a, long double x) {
    // Gamma(a, x) = e^-x x^a / (x + 1 - a - 1 (1 - a) / (x + 3 - a - 2 (2 - a) / ...)).
    const long double tiny = LDBL_MIN * 1e10L;
    long double b = x + 1.0L - a, c = 1.0L / tiny, d = 1.0L / b, h = d;
    for (int i = 1; i < 2000; ++i) {
        const long double an = -static_cast<long double>(i) * (static_cast<long double>(i) - a);
        b += 2.0L;
        d = an * d + b;
        if (std::fabs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::fabs(c) < tiny) c = tiny;
        d = 1.0L / d;
        const long double del = d * c;
        h *= del;
        if (std::fabs(del - 1.0L) <= kEpsL) break;
    }
    return std::exp(a * std::log(x) - x) * h;
}

}  // namespace

long double upper_gamma(long double a, long double x) { return UpperGamma(a)(x); }

UpperGamma::UpperGamma(long double a) : a_(a), g2_(upper_gamma_cf(a, 2.0L)), pow2a_(std::pow(2.0L, a)) {}

long double UpperGamma::operator()(long double x) const {
    if (x >= 2.0L) return upper_gamma_cf(a_, x);
    // integral_x^2 t^(a-1) e^-t dt = sum_n (-1)^n / n! I(a + n; x, 2), with
    // I(p; x, 2) = l 2^p E(-p l) (p >= 0) or l x^p E(p l) (p < 0), l = ln(2/x):
    // powers by recurrence, one expm1 per term, no pole at a + n = 0. The
    // terms fall like 2^n / n!; the sum of their moduli is at most e^4 times
    // the result (6 bits, long double has 11 to spare).
    const long double l = std::log(2.0L / x), xa = std::pow(x, a_);
    long double sum = 0.0L, p2 = pow2a_, px = xa, fact = 1.0L;
    for (int n = 0; n < 80; ++n) {
        if (n > 0) {
            fact *= static_cast<long double>(n);
            p2 *= 2.0L;
            px *= x;
        }
        const long double p = a_ + n;
        const long double I = p >= 0.0L ? l * p2 * expm1_over_x(-p * l) : l * px * expm1_over_x(p * l);
        const long double term = I / fact;
        sum += (n % 2 ? -term : term);
        if (n > 2 && term <= kEpsL * 0.01L * (g2_ + sum)) break;
    }
    return g2_ + sum;
}

long double normal_pdf_l(long double x) { return kInvSqrt2PiL * std::exp(-0.5L * x * x); }

long double normal_q_l(long double x) {
    return 0.5L * boost::math::erfc(x * kInvSqrt2L, detail::NoThrow());
}

NormalPsi normal_psi(long double x) {
    const long double q = normal_q_l(x);
    if (x <= 0.0L) {
        const long double p1 = normal_pdf_l(x) - x * q;  // both terms >= 0
        return {q, p1, q - x * p1};
    }
    if (x <= 4.0L) {  // loses at most ~8.5 bits (psi_2 at x = 4) of long double's 64
        const long double p1 = normal_pdf_l(x) - x * q;
        return {q, p1, q - x * p1};
    }
    // rho_n = psi_n / psi_(n-1) = n / (x + rho_(n+1)), from n = 60 down,
    // started at the fixed point of rho = n / (x + rho); the error shrinks by
    // about exp(-2 x sqrt(60)) < 1e-26 over the recurrence.
    const int N = 60;
    long double rho = 0.5L * (std::sqrt(x * x + 4.0L * N) - x);
    long double rho2 = 0.0L;
    for (int n = N; n >= 1; --n) {
        rho = static_cast<long double>(n) / (x + rho);
        if (n == 2) rho2 = rho;
    }
    const long double p1 = q * rho;
    return {q, p1, p1 * rho2};
}

long double normal_psi3_nonpos(long double x) {
    const NormalPsi p = normal_psi(x);
    return 2.0L * p.p1 - x * p.p2;
}

long double normal_psi4_nonpos(long double x) {
    const NormalPsi p = normal_psi(x);
    const long double p3 = 2.0L * p.p1 - x * p.p2;
    return 3.0L * p.p2 - x * p3;
}

}  // namespace special
}  // namespace rcpack
