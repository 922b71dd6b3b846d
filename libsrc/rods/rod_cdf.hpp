// The rod-length distribution of a mixture (Eq. 25 summed over components):
// F(L), its upper tail Q(L) = 1 - F(L) and its density dF/dL, each evaluated
// directly (no 1 - F), on a length scale normalised by a power of two so that
// nothing overflows whatever the caller's units (docs/algorithm.md section 1).
// Components of other shapes (shape.hpp) are evaluated by their
// Shape, in its own power-of-two units, shifted exactly.
#pragma once

#include <utility>
#include <vector>

#include "distribution/distribution.hpp"
#include "common/status.hpp"

namespace rcpack {

class RodCdf {
public:
    // Builds the normalised mixture. empty_distribution if no component has
    // positive volume; out_of_memory if allocation fails.
    static Status build(const Distribution& d, RodCdf& out) noexcept;

    // Lengths in units of scale(): L_true = L * scale(), scale() a power of 2.
    double scale() const { return scale_; }

    double cdf(double L) const;      // F(L)
    double tail(double L) const;     // Q(L) = 1 - F(L), without cancellation against 1
    double density(double L) const;  // dF/dL

    // F (or Q) and dF/dL in one pass (they share the erfc evaluations), with,
    // for the quantile solver's last step, d2F/dx2 and d3F/dx3 in x = ln L
    // and the interval (smooth_lo, smooth_hi) around L where F is analytic.
    // Other shapes do not provide the derivatives: d2x is NaN.
    struct Eval {
        double value, density;
        double d2x, d3x;
        double smooth_lo, smooth_hi;
    };
    Eval eval(double L, bool upper_tail) const;

    // F or Q alone in long double, where every component is a lognormal or
    // monodisperse (has_long_double; other shapes are evaluated in double
    // only).
    bool has_long_double() const { return shapes_.empty(); }
    long double value_ld(double L, bool upper_tail) const;

    // True if F is piecewise A + B L^2 (monodisperse components and
    // samples only): then mono_parts() lists (diameter, surface weight) of
    // every monodisperse component and every sample point, and F is Eq. 30
    // of that list.
    bool all_mono() const;
    std::vector<std::pair<double, double>> mono_parts() const;

    // Lengths where F is not analytic: monodisperse diameters, class edges,
    // power-law ends, sample diameters (unsorted, may repeat); their count.
    std::vector<double> kinks() const;
    std::size_t kink_count() const;

    // Bounds on the rods: F(lower_bound(p)) <= p and Q(upper_bound(q)) <= q.
    double lower_bound(double p) const;
    double upper_bound(double q) const;

private:
    struct Term {
        bool mono;
        double weight;  // surface share, v / d32, normalised to sum 1
        double d;       // mono: diameter; lognormal: number median D0 (Eq. 12)
        double sigma;
        double two_sigma2;  // 2 sigma^2: mu2 = D0^2 exp(2 sigma^2)
        const Shape* shape;  // other shapes: L in its units is ldexp(L, shift)
        int shift;
        long double weight_ld, d_ld;  // weight and d in long double (value_ld)
    };
    std::vector<ShapePtr> shapes_;  // keeps the shapes of terms_ alive
    std::vector<Term> terms_;
    double scale_ = 1.0;
};

}  // namespace rcpack
