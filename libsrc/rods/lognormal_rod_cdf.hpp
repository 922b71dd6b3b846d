// The rod CDF of one lognormal component (Eq. 25-26, docs/algorithm.md section 1),
// evaluated without cancellation. With D0 the number median, x = ln(L/D0),
// t = x / sigma, z = t - 2 sigma and B = (L^2/mu2) Phic(t) = e^(2x - 2 sigma^2) Phic(t):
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
// below 1e-300 for every distribution in the supported range).
#pragma once

namespace rcpack {

struct LognormalCdf {
    double value;    // F (lower) or Q (upper)
    double density;  // dF/dL
    double d2x, d3x;   // d2F/dx2, d3F/dx3 with x = ln L
};

// L > 0, d0 > 0, sigma > 0, two_sigma2 = 2 sigma^2.
LognormalCdf lognormal_rod_cdf(double L, double d0, double sigma, double two_sigma2, bool upper);

// F (lower) or Q (upper) alone, the same way in long double (Boost.Math's
// erfc; about 1e-19 relative): for the quantile solver's last step where F
// is flat (quantile.hpp).
long double lognormal_rod_value_ld(double L, long double d0, double sigma, bool upper);

}  // namespace rcpack
