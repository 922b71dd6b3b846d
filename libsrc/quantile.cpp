#include "quantile.hpp"

#include <cmath>

namespace rcpack {

Status solve_quantile(const RodCdf& cdf, bool upper, double s, double lo, double hi, double guess,
                      double& L) {
    // g(x) increasing in x, vanishing at the quantile; g' = dF/dL.
    auto eval = [&](double x, double& g, double& dg) {
        const RodCdf::Eval e = cdf.eval(x, upper);
        g = upper ? s - e.value : e.value - s;
        dg = e.density;
    };
    constexpr double tol = 0x1p-52;
    double x = (guess > lo && guess < hi) ? guess : std::sqrt(lo) * std::sqrt(hi);
    double g, dg;
    eval(x, g, dg);
    double dx_old = hi - lo, dx = dx_old;
    for (int iter = 0; iter < 200; ++iter) {
        if (g == 0.0) {
            L = x;
            return Status::ok;
        }
        if (g < 0.0) lo = x; else hi = x;
        const double newton = x - g / dg;
        const bool newton_ok = dg > 0.0 && newton > lo && newton < hi &&
                               std::fabs(2.0 * g) <= std::fabs(dx_old * dg);
        dx_old = dx;
        if (newton_ok) {
            dx = x - newton;
            x = newton;
        } else {
            const double mid = hi > 4.0 * lo ? std::sqrt(lo) * std::sqrt(hi) : lo + 0.5 * (hi - lo);
            dx = x - mid;
            x = mid;
        }
        if (std::fabs(dx) <= tol * x || hi - lo <= 2.0 * tol * lo) {
            L = x;
            return Status::ok;
        }
        eval(x, g, dg);
    }
    return Status::internal_error;
}

}  // namespace rcpack
