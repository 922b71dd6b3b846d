// SPDX-License-Identifier: MIT
// The rod-length distribution of a mixture (Eq. 25 summed over components):
// F(L), its upper tail Q(L) = 1 - F(L) and its density dF/dL, each evaluated
// directly (no 1 - F), on a length scale normalised by a power of two so that
// nothing overflows whatever the caller's units (docs/algorithm.md section 1).
// Every component is evaluated by its kind (distribution/shape.hpp), in the
// kind's own power-of-two units, shifted exactly; each property of the
// mixture is that of its kinds (every kind has it, or their sum).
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
    // (NaN unless every kind gives them: lognormal and monodisperse) and the
    // interval (smooth_lo, smooth_hi) around L where F is analytic: the sum
    // over the components of what their kinds add (Shape::Eval).
    using Eval = Shape::Eval;
    Eval eval(double L, bool upper_tail) const;

    // F or Q alone in long double, where every kind has it (has_long_double:
    // lognormal and monodisperse components only).
    bool has_long_double() const { return long_double_; }
    long double value_ld(double L, bool upper_tail) const;

    // True if F is piecewise A + B L^2 (every kind is: monodisperse
    // components and samples only): then points() lists (diameter, surface
    // weight) of every monodisperse component and every sample point, and F
    // is Eq. 30 of that list.
    bool piecewise_quadratic() const;
    std::vector<std::pair<double, double>> points() const;

    // Lengths where F is not analytic: monodisperse diameters, class edges,
    // power-law ends, sample diameters (unsorted, may repeat); their count.
    std::vector<double> kinks() const;
    std::size_t kink_count() const;

    // Bounds on the rods: F(lower_bound(p)) <= p and Q(upper_bound(q)) <= q.
    double lower_bound(double p) const;
    double upper_bound(double q) const;

private:
    struct Term {
        const Shape* kind;  // L in its units is L * up; its lengths times down are ours
        double weight;      // surface share, v / d32, normalised to sum 1
        double up, down;    // 2^shift and 2^-shift, shift = exponent of scale() - kind->exp2()
        long double weight_ld;  // the weight in long double (value_ld)
    };
    std::vector<ShapePtr> kinds_;  // keeps the kinds of terms_ alive
    std::vector<Term> terms_;
    double scale_ = 1.0;
    bool long_double_ = false;
};

}  // namespace rcpack
