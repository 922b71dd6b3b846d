// The rod-length distribution of a mixture (Eq. 25 summed over components):
// F(L), its upper tail Q(L) = 1 - F(L) and its density dF/dL, each evaluated
// directly (no 1 - F), on a length scale normalised by a power of two so that
// nothing overflows whatever the caller's units (ALGORITHM.md section 1).
#pragma once

#include <utility>
#include <vector>

#include "distribution.hpp"
#include "status.hpp"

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

    // F (or Q) and dF/dL in one pass (they share the erfc evaluations).
    struct Eval {
        double value, density;
    };
    Eval eval(double L, bool upper_tail) const;

    // Monodisperse parts: (diameter, surface weight) per mono component.
    bool all_mono() const;
    std::vector<std::pair<double, double>> mono_parts() const;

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
    };
    std::vector<Term> terms_;
    double scale_ = 1.0;
};

}  // namespace rcpack
