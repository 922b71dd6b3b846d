// SPDX-License-Identifier: MIT
#include "rods/quantile.hpp"

#include <cmath>

namespace rcpack {

namespace {

// A step that rounds to nothing from x (a bracket end) ends the solve where
// F(x) is within rounding of the target and F is analytic from x to the next
// double towards the root.
bool zero_step_is_root(const RodCdf::Eval& e, double g, double target, double x) {
    if (!(std::fabs(g) <= 0x1p-40 * target)) return false;
    return g < 0.0 ? std::nextafter(x, HUGE_VAL) < e.smooth_hi : std::nextafter(x, 0.0) > e.smooth_lo;
}

// The last step, in y = ln L where G(y) = F(e^y) has derivatives
// G1 = L dF/dL, G2, G3 (RodCdf::Eval): a Halley step h from y0 leaves an
// error of (G2^2 / (4 G1^2) - G3 / (6 G1)) h^3 + O(h^4), relative in L. Taken,
// ending the solve, when that is below a quarter ulp and F is analytic over
// the step (no kink crossed); the O(h^4) term is then smaller still, as each
// derivative of G / G1 grows by the same scale (1/sigma of a component).
//
// The density at the new point (the table's slopes, QuantileTable) from the
// same expansion: L dF/dL = G1 + G2 h + G3 h^2 / 2, off by O(G4 h^3), as
// small relative to G1 as the step's own error.
bool halley_finish(const RodCdf::Eval& e, double g, double target, double x, double lo, double hi, double& L,
                   double& density) {
    const double g1 = x * e.density;
    if (!(g1 > 0.0) || !(std::fabs(e.d2x) < HUGE_VAL)) return false;  // no derivatives (NaN)
    const double hn = -g / g1;
    if (!(std::fabs(hn) <= 1e-4)) return false;
    const double r2 = e.d2x / g1;
    const double h = hn / (1.0 + 0.5 * hn * r2);
    if (!(std::fabs(h) <= 1e-4)) return false;
    const double err = (0.25 * r2 * r2 + std::fabs(e.d3x / g1) / 6.0) * std::fabs(h * h * h);
    if (!(err <= 0x1p-54)) return false;
    // e^h - 1 for |h| <= 1e-4: the cubic is exact to h^4 / 24 < 5e-18.
    const double y = x + x * (h * (1.0 + h * (0.5 + h * (1.0 / 6.0))));
    // y == x where the step is below half an ulp: x is then the end of the
    // bracket it was just made, and the answer if F(x) is within rounding of
    // the target (not so where F is a near step, sigma -> 0: bisect on) and
    // F is analytic up to the next double towards the root (x just below a
    // kink whose other side holds the root: the step, from this side's
    // density, can round to zero, and bisection must decide).
    const bool inside = (y > lo && y < hi) || (y == x && zero_step_is_root(e, g, target, x));
    if (!(inside && y > e.smooth_lo && y < e.smooth_hi)) return false;
    L = y;
    density = (g1 + h * (e.d2x + 0.5 * h * e.d3x)) / y;
    return true;
}

// Where F is flat about the root (s / (L f) large: between components,
// just above a monodisperse diameter where a much larger component goes on),
// F's rounding in double, a few ulps of s, moves the root by as many ulps
// times s / (L f): 1e-13 at 321 in a mixture of sizes 1, 30 and 1000. There
// one Newton step on F in long double, within F's smooth interval, puts the
// root back within rounding (the step is about 1e-13 of L: its own error
// is far below an ulp).
constexpr double kFlat = 32.0;
double polished(const RodCdf& cdf, bool upper, double s, double L, double density, const RodCdf::Eval& e) {
    if (!(density > 0.0) || !(s > kFlat * L * density) || !cdf.has_long_double()) return L;
    const long double v = cdf.value_ld(L, upper);
    const long double g = upper ? s - v : v - s;  // increasing in L
    const double y = static_cast<double>(L - g / density);
    return y > e.smooth_lo && y < e.smooth_hi && std::isfinite(y) ? y : L;
}

}  // namespace

Status solve_quantile(const RodCdf& cdf, bool upper, double s, double lo, double hi, double guess,
                      double& L, double* density) {
    // g(x) increasing in x, vanishing at the quantile; g' = dF/dL.
    RodCdf::Eval e;
    double g;
    auto eval = [&](double x) {
        e = cdf.eval(x, upper);
        g = upper ? s - e.value : e.value - s;
    };
    constexpr double tol = 0x1p-52;
    double x = (guess > lo && guess < hi) ? guess : std::sqrt(lo) * std::sqrt(hi);
    eval(x);
    double dx_old = hi - lo, dx = dx_old;
    for (int iter = 0; iter < 200; ++iter) {
        const double dg = e.density;
        if (g == 0.0) {
            L = polished(cdf, upper, s, x, e.density, e);
            if (density) *density = e.density;
            return Status::ok;
        }
        if (g < 0.0) lo = x; else hi = x;
        if (double d; halley_finish(e, g, s, x, lo, hi, L, d)) {
            L = polished(cdf, upper, s, L, d, e);
            if (density) *density = d;
            return Status::ok;
        }
        // Newton on ln F (ln Q) against ln L, where tails are nearly linear
        // (F ~ L^2 below) or quadratic (ln Q ~ -ln^2 L / 2 sigma^2 above):
        // few steps from a distant start. Taken if it stays in the bracket
        // and at most halves the step before last (rtsafe).
        double newton = x - g / dg;
        if (e.value > 0.0 && dg > 0.0) {
            const double slope = (upper ? -x : x) * dg / e.value;  // d ln(value) / d ln L
            newton = x * std::exp(-std::log(e.value / s) / slope);
        }
        // (newton == x: a step below half an ulp from a bracket end; done, as
        // in halley_finish, if F(x) is within rounding of the target and F is
        // known analytic up to the next double: where the rod CDF reports its
        // smooth interval with its derivatives, where every kind gives them.)
        const bool zero_step = newton == x && std::fabs(e.d2x) < HUGE_VAL && zero_step_is_root(e, g, s, x);
        const bool newton_ok = dg > 0.0 && ((newton > lo && newton < hi) || zero_step) &&
                               2.0 * std::fabs(x - newton) <= std::fabs(dx_old);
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
            L = polished(cdf, upper, s, x, e.density, e);
            if (density) *density = e.density;
            return Status::ok;
        }
        eval(x);
    }
    return Status::internal_error;
}

}  // namespace rcpack
