// A piecewise Chebyshev interpolant of one half of the quantile function
// L(s), s in [s_min, 1/2] (upper: Q(L) = s; lower: F(L) = s), so that rods
// cost a polynomial evaluation instead of a root solve.
//
// Pieces start as half octaves of s (the quantile is singular only at s = 0,
// so on [a, a sqrt 2] an interpolant converges like 11.7^-k and degree 16
// reaches the noise floor of its nodes), split at the kinks of F
// (RodCdf::kinks: monodisperse diameters, class edges, power-law ends), and are halved until the last three Chebyshev
// coefficients fall below kTol of the first. A piece that holds few rods, or
// that will not converge (a kink, a very narrow component), is marked exact:
// its rods are solved one by one. Nodes are exact quantiles (solve_quantile).
#pragma once

#include <cstdint>
#include <vector>

#include "rod_cdf.hpp"
#include "status.hpp"

namespace rcpack {

class QuantileTable {
public:
    static constexpr int kDegree = 16;
    static constexpr double kPieceRatio = 0.70710678118654752;  // initial pieces: half octaves
    // Relative size of the last three coefficients: node values carry a few
    // ulps of noise, which puts a floor near 1.5e-15 under them.
    static constexpr double kTol = 5e-15;

    // n rods in all (decides s_min = 1/(2n) and which pieces are worth a fit).
    static Status build(const RodCdf& cdf, bool upper, std::int64_t n, QuantileTable& out) noexcept;

    struct Piece {
        double a, b;          // s range
        double k1, k0;        // x = k1 s + k0 maps [a, b] to [-1, 1]
        std::int32_t coef;    // offset into coefs_, or -1: solve rods exactly
    };
    const std::vector<Piece>& pieces() const { return pieces_; }  // ascending s

    // out[r] = L(s_r), s_r = (a0 + 2 r step) / two_n for r < m, on piece p
    // (a0 odd, step = +1 or -1): independent Clenshaw chains, evaluated side
    // by side so that the compiler can vectorise them (AVX2 where the CPU
    // has it; no FMA contraction, so results are the same on every CPU).
    void eval_many(const Piece& p, double a0, double step, double two_n, double* out, std::int64_t m) const;

private:
    std::vector<Piece> pieces_;
    std::vector<double> coefs_;
};

}  // namespace rcpack
