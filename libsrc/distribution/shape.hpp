// SPDX-License-Identifier: MIT
// The kinds of component (rcpack.h section 2): lognormal and monodisperse
// (its sigma = 0 limit), a measured table of size classes, an empirical
// sample, and parametric laws (power law, Rosin-Rammler, Gaussian truncated
// at 0). Shape is the interface every kind implements, one file each
// (shape_*.cpp); it is one component of a mixture and knows its rod CDF
// (Eq. 25 with its own P(D)), F and Q = 1 - F each evaluated directly, the
// density dF/dL, brackets, the kinks of F, and its surface weight. The rods
// (rods/rod_cdf.hpp) see every kind through it alone; the spheres of a 3-D
// packing through its number distribution (number_quantile).
//
// Lengths: a shape keeps its sizes in units of 2^exp2() (a power of two near
// its largest size), so that nothing it computes over- or underflows; the
// mixture (rod_cdf.cpp) shifts L into these units exactly.
//
// Notation: g(D) is the volume density (integral 1), P(D) = g / D^3 up to a
// constant the number density. Then (Eq. 25, divided through by mu3)
//   F(L) = d32 [ int_0^L g/D dD + L^2 int_L^inf g/D^3 dD ],
//   Q(L) = d32 int_L^inf g (D^2 - L^2) / D^3 dD,   dF/dL = 2 L d32 int_L^inf g/D^3 dD,
// with 1/d32 = int g/D dD, and the component's surface share is v / d32 (Eq. 15).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "common/status.hpp"

namespace rcpack {

class Shape {
public:
    virtual ~Shape() = default;

    // What the kind adds to its mixture's rod CDF at L >= 0 (in units of
    // 2^exp2()), each part times w (its surface weight in the mixture,
    // normalised; 1 for the kind alone), formed by the kind: F (lower) or Q
    // (upper), dF/dL, and d2F/dx2, d3F/dx3 in x = ln L, NaN where the kind
    // does not give them (then the quantile solver takes no Halley step);
    // and an interval (smooth_lo, smooth_hi) about L where F is analytic
    // (L itself is its lower end at a kink). The mixture sums the same
    // struct over its components (RodCdf::Eval).
    struct Eval {
        double value, density;
        double d2x, d3x;
        double smooth_lo, smooth_hi;
    };
    virtual Eval eval(double L, bool upper, double w) const = 0;

    // F (lower) or Q (upper) alone in long double, for the quantile
    // solver's last step where F is flat (rods/quantile.hpp): given by the
    // kinds with has_long_double() (lognormal, monodisperse); NaN otherwise.
    virtual bool has_long_double() const { return false; }
    virtual long double value_ld(double L, bool upper) const;

    // L with F(L) <= p (lower_bound) and Q(L) <= q (upper_bound), 0 < p, q < 1.
    virtual double lower_bound(double p) const;
    virtual double upper_bound(double q) const;
    // mu2, the mean D^2 by number (in units of 2^exp2(), squared), for the
    // kinds whose bound F(L) <= L^2 / mu2 (Eq. 25) the mixture sums into its
    // lower bound (lognormal, monodisperse); 0 for the others, whose own
    // lower_bound the mixture takes instead.
    virtual double mu2() const { return 0.0; }

    // Lengths where F is not analytic (monodisperse diameters, class edges,
    // dmin/dmax, sample diameters), ascending, in units of 2^exp2().
    virtual std::size_t kink_count() const { return 0; }
    virtual void kinks(std::vector<double>&) const {}

    // True if F is A + B L^2 between consecutive kinks (monodisperse,
    // samples): then points() lists (diameter, surface share) whose Eq. 30
    // is this F, so that the rods have closed forms (rods/mono_quantile.hpp).
    virtual bool piecewise_quadratic() const { return false; }
    virtual void points(std::vector<std::pair<double, double>>&) const {}

    // The surface weight of volume v, v / d32 with d32 in units of 2^e
    // (Eq. 15): its logarithm (the mixture normalises the weights in logs,
    // so that neither tiny volumes nor extreme diameters under- or
    // overflow), and the weight itself in long double (value_ld's weights).
    virtual double log_surface_weight(double v, int e) const;
    virtual long double surface_weight_ld(double v, int e) const;

    // The NUMBER distribution, for the spheres of a 3-D packing
    // (spheres/sphere_diameters.hpp). number_quantile(p), 0 < p < 1: the
    // diameter (in units of 2^exp2()) below which a fraction p of the
    // particles by number lie; a sample's is the smallest diameter whose
    // cumulative number weight reaches p. Each kind evaluates p >= 1/2 from
    // 1 - p (exact there), so that the upper tail keeps its digits.
    // number_finite(): the number density has a finite total
    // (Rosin-Rammler with uniformity <= 3 has not: density ~ D^(k-4) near
    // 0); number_quantile is then NaN. log_number_per_volume(v, e): the
    // logarithm of v / mu3, mu3 the mean D^3 by number in units of 2^e
    // (Eq. 15 by number; in logs like log_surface_weight); -inf for v = 0,
    // +inf where the total is not finite.
    virtual double number_quantile(double p) const = 0;
    bool number_finite() const { return std::isfinite(log_mu3_); }
    double log_number_per_volume(double v, int e) const;

    int exp2() const { return exp2_; }
    // In the caller's units: volume-weighted mean diameter (Eq. 3), d32, and
    // the smallest and largest size that matter (for the ratio checks; d43
    // for the lognormal). log_width: sigma = sqrt(ln(d43/d32)) (Eq. 13; the
    // lognormal's own sigma).
    double d43() const { return d43_; }
    double d32() const { return d32_; }
    double size_lo() const { return lo_; }
    double size_hi() const { return hi_; }
    virtual double log_width() const;

protected:
    int exp2_ = 0;
    double d43_ = 0.0, d32_ = 0.0, lo_ = 0.0, hi_ = 0.0;
    double ref_ = 1.0;  // a typical size in units of 2^exp2(), where bracket searches start
    // ln mu3 in units of 2^exp2(), cubed; -inf where the number total is not finite.
    double log_mu3_ = -HUGE_VAL;
};

using ShapePtr = std::shared_ptr<const Shape>;

// Supported parameter ranges (out_of_range beyond):
constexpr double kRosinRammlerUniformityMin = 1.1;
constexpr double kRosinRammlerUniformityMax = 30.0;
constexpr double kPowerLawExponentMax = 10.0;  // |q|
constexpr double kGaussianMeanOverSdMax = 1e6;
constexpr double kShareSumTolerance = 0.005;
constexpr std::int64_t kMaxPoints = std::int64_t(1) << 40;

// Lognormal by volume-weighted mean diameter d43 (> 0, finite) and
// log-width sigma (>= 0, finite: invalid_value; <= kSigmaMax, component.hpp:
// out_of_range); sigma == 0 exactly is the monodisperse kind of diameter d43
// (docs/algorithm.md section 1). Statuses also out_of_memory.
Status make_lognormal(double d43, double sigma, ShapePtr& out) noexcept;

// Measured classes: edges[0..m] (> 0, finite, strictly increasing), shares
// per class (>= 0, finite, summing to 1 within kShareSumTolerance; scaled
// to sum 1). Volume density uniform in ln D inside each class.
// Statuses: bad_count, bad_edges, bad_shares, out_of_range, out_of_memory.
Status make_table(std::int64_t m, const double* edges, const double* shares, ShapePtr& out) noexcept;

// Power law: cumulative volume passing (D^q - dmin^q) / (dmax^q - dmin^q) on
// [dmin, dmax] (ln(D/dmin)/ln(dmax/dmin) at q = 0); 0 < dmin < dmax.
Status make_power_law(double dmin, double dmax, double q, ShapePtr& out) noexcept;

// Sample: n diameters (> 0, finite) with number weights (>= 0, finite, not
// all 0; null: all 1). Statuses: bad_count, bad_sample, out_of_range, out_of_memory.
Status make_sample(std::int64_t n, const double* diameters, const double* weights, ShapePtr& out) noexcept;

// Rosin-Rammler (RRSB, Weibull) by volume: cumulative volume passing
// 1 - exp(-(D/x)^k), x > 0, k > 1 (k <= 1: infinite surface).
Status make_rosin_rammler(double x, double k, ShapePtr& out) noexcept;

// Gaussian by number, truncated at 0: number density proportional to
// exp(-(D - mean)^2 / (2 sd^2)) for D > 0; mean, sd of the parent normal.
Status make_gaussian(double mean, double sd, ShapePtr& out) noexcept;

}  // namespace rcpack
