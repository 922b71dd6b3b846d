// SPDX-License-Identifier: MIT
// Special functions for the parametric size distributions (shape_*.cpp), each
// evaluated as a sum or product of non-negative terms wherever a textbook
// form would cancel. Long double where a difference of positive numbers
// remains (at most ~11 bits are lost there, long double carries 11 more).
#pragma once

namespace rcpack {
namespace special {

// E(x) = expm1(x) / x, E(0) = 1: positive for every x.
long double expm1_over_x(long double x);

// I(p; a, b) = integral_a^b D^(p-1) dD = (b^p - a^p) / p (ln(b/a) at p = 0),
// for 0 < a <= b, as a power times ln(b/a) E(.): no cancellation at any p.
long double power_integral(long double p, long double a, long double b);

// Upper incomplete gamma Gamma(a, x) = integral_x^inf t^(a-1) e^-t dt for
// -3 < a < 1 (a <= 0 included, which Boost.Math 1.74 rejects) and x > 0:
// Legendre continued fraction (modified Lentz) for x >= 2; below,
// Gamma(a, 2) plus the term-wise integral of the exponential series over
// [x, 2] (terms I(a + n; x, 2) (-1)^n / n!, so no pole at a = 0, -1, -2).
long double upper_gamma(long double a, long double x);

// The same for one a, with Gamma(a, 2) computed once (Rosin-Rammler calls
// it for every F): the series costs one expm1 per term.
class UpperGamma {
public:
    explicit UpperGamma(long double a);
    long double operator()(long double x) const;

private:
    long double a_, g2_, pow2a_;
};

// Partial moments of the standard normal: psi_n(x) = integral_x^inf (z - x)^n phi(z) dz.
struct NormalPsi {
    long double p0, p1, p2;
};
// psi_0..2 at any x: x <= 0 by the positive-term forms (psi_{n+1} = n psi_{n-1}
// + |x| psi_n), 0 < x <= 4 directly in long double, x > 4 from the Laplace
// continued fraction of the ratios psi_n / psi_{n-1} (backward recurrence).
NormalPsi normal_psi(long double x);
// psi_3 and psi_4 for x <= 0 (positive terms).
long double normal_psi3_nonpos(long double x);
long double normal_psi4_nonpos(long double x);

// The standard normal density and upper tail in long double.
long double normal_pdf_l(long double x);
long double normal_q_l(long double x);

}  // namespace special
}  // namespace rcpack
