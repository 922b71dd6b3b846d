#include "rod_generator.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <algorithm>
#include <cmath>

#include "normal.hpp"

namespace rcpack {

RodGenerator::RodGenerator(const RodCdf& cdf, std::int64_t n) : cdf_(cdf), n_(n) {
    const double qmin = 0.5 / static_cast<double>(n);
    prev_ = cdf.upper_bound(qmin);
    floor_ = cdf.lower_bound(qmin);
}

Status RodGenerator::next(double& L) {
    const std::int64_t i = ++i_;  // 1-based rod index
    const double two_n = 2.0 * static_cast<double>(n_);
    // Both targets are exact integers over 2n, rounded once.
    const bool upper = 2 * i - 1 <= n_;
    const double target = upper ? static_cast<double>(2 * i - 1) / two_n
                                : static_cast<double>(2 * (n_ - i) + 1) / two_n;
    const Status s = quantile(cdf_, upper, target, prev_, floor_, L);
    if (s == Status::ok) prev_ = L;
    return s;
}

Status RodGenerator::quantile(const RodCdf& cdf, bool upper, double target, double hi, double floor,
                              double& L) {
    // g is increasing in L and vanishes at the quantile.
    auto g = [&](double x) { return upper ? target - cdf.tail(x) : cdf.cdf(x) - target; };
    double ghi = g(hi);
    if (!(ghi > 0.0)) {  // the root is at hi to within rounding (ties)
        L = hi;
        return Status::ok;
    }
    // Bracket downwards by halving; hi follows.
    double lo = hi, glo = ghi;
    while (glo > 0.0) {
        if (lo == floor) return Status::internal_error;  // F(floor) < target: unreachable
        hi = lo;
        ghi = glo;
        lo = std::max(0.5 * lo, floor);
        glo = g(lo);
    }
    if (glo == 0.0) {
        L = lo;
        return Status::ok;
    }
    // Stop when the bracket is at most 2 ulps wide; return the end with the
    // smaller residual.
    auto narrow = [](double a, double b) { return std::fabs(b - a) <= 0x1p-52 * std::fmin(a, b); };
    std::uintmax_t iters = 200;
    const auto r = boost::math::tools::toms748_solve(g, lo, hi, glo, ghi, narrow, iters, detail::NoThrow());
    if (iters >= 200) return Status::internal_error;
    L = std::fabs(g(r.first)) <= std::fabs(g(r.second)) ? r.first : r.second;
    return Status::ok;
}

}  // namespace rcpack
