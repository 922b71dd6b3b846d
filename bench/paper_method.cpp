// SPDX-License-Identifier: MIT
#include "paper_method.hpp"

#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <queue>

namespace paper {

namespace {
using namespace boost::math::policies;
using Pol = policy<promote_double<false>, underflow_error<ignore_error>>;
double erfc(double x) { return boost::math::erfc(x, Pol()); }
}  // namespace

double cdf_eq26(double L, double d43, double sigma) {
    if (sigma == 0.0) return L < d43 ? (L / d43) * (L / d43) : 1.0;  // Eq. 30
    const double D0 = d43 * std::exp(-3.5 * sigma * sigma);
    const double u = std::log(L / D0) / (sigma * std::sqrt(2.0));
    return 1.0 + L * L / (2.0 * D0 * D0) * std::exp(-2.0 * sigma * sigma) * erfc(u) -
           0.5 * erfc(u - 2.0 * sigma / std::sqrt(2.0));
}

std::vector<double> rods_bisection(double d43, double sigma, std::int64_t n) {
    std::vector<double> rods(static_cast<std::size_t>(n));
    for (std::int64_t i = 1; i <= n; ++i) {
        const double target = static_cast<double>(2 * n - 2 * i + 1) / static_cast<double>(2 * n);
        double lo = 0.0, hi = 64.0 * d43;
        for (;;) {
            const double mid = 0.5 * (lo + hi);
            if (mid == lo || mid == hi) break;
            if (cdf_eq26(mid, d43, sigma) < target) lo = mid; else hi = mid;
        }
        rods[static_cast<std::size_t>(i - 1)] = 0.5 * (lo + hi);
    }
    return rods;
}

double pack_heap(const std::vector<double>& rods, double f) {
    std::priority_queue<double> gaps;
    double line = rods[0] * (1.0 + f), total = rods[0];
    gaps.push(f * rods[0]);
    for (std::size_t i = 1; i < rods.size(); ++i) {
        const double L = rods[i], g = gaps.top();
        gaps.pop();
        total += L;
        if (g >= L * (1.0 + 2.0 * f)) {
            gaps.push(f * L);
            gaps.push(g - L - f * L);
        } else {
            line += L * (1.0 + 2.0 * f) - g;
            gaps.push(f * L);
            gaps.push(f * L);
        }
    }
    return total / line;
}

double phi(double d43, double sigma, std::int64_t n, double f) {
    return pack_heap(rods_bisection(d43, sigma, n), f);
}

}  // namespace paper
