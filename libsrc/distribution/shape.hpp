// The component kinds beyond the lognormal (rcpack.h section 2): a measured
// table of size classes, an empirical sample, and parametric laws (power law,
// Rosin-Rammler, Gaussian truncated at 0). Shape is the interface every such
// kind implements, one file each (shape_*.cpp); it is one component of a
// mixture and knows
// its rod CDF (Eq. 25 with its own P(D)), F and Q = 1 - F each evaluated
// directly, the density dF/dL, brackets, and the kinks of F.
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

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "common/status.hpp"

namespace rcpack {

class Shape {
public:
    virtual ~Shape() = default;

    struct Eval {
        double value;    // F (lower) or Q (upper)
        double density;  // dF/dL
    };
    // L >= 0 in units of 2^exp2().
    virtual Eval eval(double L, bool upper) const = 0;

    // L with F(L) <= p (lower_bound) and Q(L) <= q (upper_bound), 0 < p, q < 1.
    virtual double lower_bound(double p) const;
    virtual double upper_bound(double q) const;

    // Lengths where F is not analytic (class edges, dmin/dmax, sample
    // diameters), ascending, in units of 2^exp2().
    virtual std::size_t kink_count() const { return 0; }
    virtual void kinks(std::vector<double>&) const {}

    // True if F is A + B L^2 between consecutive kinks (a sample): then
    // points() lists (diameter, surface share) whose Eq. 30 is this F.
    virtual bool piecewise_quadratic() const { return false; }
    virtual void points(std::vector<std::pair<double, double>>&) const {}

    int exp2() const { return exp2_; }
    // In the caller's units: volume-weighted mean diameter (Eq. 3), d32, and
    // the smallest and largest size that matter (for the ratio checks).
    double d43() const { return d43_; }
    double d32() const { return d32_; }
    double size_lo() const { return lo_; }
    double size_hi() const { return hi_; }

protected:
    int exp2_ = 0;
    double d43_ = 0.0, d32_ = 0.0, lo_ = 0.0, hi_ = 0.0;
    double ref_ = 1.0;  // a typical size in units of 2^exp2(), where bracket searches start
};

using ShapePtr = std::shared_ptr<const Shape>;

// Largest sizes ratio inside one shape (as between components).
// Supported parameter ranges (out_of_range beyond):
constexpr double kRosinRammlerUniformityMin = 1.1;
constexpr double kRosinRammlerUniformityMax = 30.0;
constexpr double kPowerLawExponentMax = 10.0;  // |q|
constexpr double kGaussianMeanOverSdMax = 1e6;
constexpr double kShareSumTolerance = 0.005;
constexpr std::int64_t kMaxPoints = std::int64_t(1) << 40;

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
