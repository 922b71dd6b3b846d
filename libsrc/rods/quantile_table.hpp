// SPDX-License-Identifier: MIT
// A piecewise Chebyshev interpolant of one half of the quantile function
// L(s), s in [s_min, 1/2] (upper: Q(L) = s; lower: F(L) = s), so that rods
// cost a polynomial evaluation instead of a root solve.
//
// The variable is v = s^(1/4) (v_of): the quantile is singular at s = 0 only
// (and beyond s = 1/2), and a piece [a, 4a] in s is [v, sqrt(2) v] in v,
// which converges like 11.7^-k. Each node is an exact quantile
// (solve_quantile) and brings its slope dL/dv from the density, so a piece
// interpolates values and slopes (Hermite): m + 1 Lobatto nodes give degree
// 2m + 1. Pieces start by n (build): few rods, two octaves of s and 9 nodes
// (degree up to 17); many rods, narrower pieces and 7 or 5 nodes (a
// cheaper polynomial per rod). They split at the kinks of F (RodCdf::kinks:
// monodisperse diameters, class edges, power-law ends), where a node's
// slope is taken from its own piece's side. A piece whose last three
// coefficients exceed kTol of its smallest rod gets the nodes in between
// (m doubled, the Lobatto nodes nest), unless its coefficients decay too
// slowly for that to pass; then it is halved. A piece that passes keeps
// the coefficients it needs (trailing ones go while their sum stays within
// a quarter of kTol). A piece that holds fewer rods than it would need
// nodes, or that will not converge (a kink, a very narrow component), is
// marked exact: its rods are solved one by one, once, with the table
// (exact_rod). Nodes start from the Hermite polynomial through the nodes
// before (QuantileGuess) or, for the nodes of a doubled m, the polynomial
// that just failed the test.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "rods/rod_cdf.hpp"
#include "common/status.hpp"

namespace rcpack {

class QuantileTable {
public:
    static constexpr int kMaxLevel = 16;                  // nodes per piece: at most kMaxLevel + 1
    static constexpr int kMaxDegree = 2 * kMaxLevel + 1;  // Hermite: values and slopes
    // Relative size of the last three coefficients: node values carry a few
    // ulps of noise, which puts a floor near 1.5e-15 under them.
    static constexpr double kTol = 5e-15;

    // n rods in all (decides s_min = 1/(2n) and which pieces are worth a fit);
    // floor and ceil bracket every rod: cdf.lower_bound and upper_bound at 1/(2n).
    static Status build(const RodCdf& cdf, bool upper, std::int64_t n, double floor, double ceil,
                        QuantileTable& out) noexcept;

    struct Piece {
        double a, b;          // s range
        double k1, k0;        // x = k1 v + k0 maps [v_of(a), v_of(b)] to [-1, 1]
        std::int32_t coef;    // offset into coefs_, or -1: solve rods exactly
        std::int32_t degree;  // of the polynomial, <= kMaxDegree
    };
    const std::vector<Piece>& pieces() const { return pieces_; }  // ascending s

    // The interpolation variable: L(s) is singular at s = 0, and a piece
    // [a, 4 a] in s is [v, sqrt(2) v] in v = s^(1/4), so that a piece
    // converges like a half octave of s while covering two octaves.
    static double v_of(double s) { return std::sqrt(std::sqrt(s)); }

    // out[r] = L(s_r), s_r = (a0 + 2 r step) / two_n for r < m, on piece p
    // (a0 odd, step = +1 or -1): independent Clenshaw chains, evaluated side
    // by side so that the compiler can vectorise them (AVX-512 or AVX2
    // where the CPU has it; no FMA contraction, so results are the same on
    // every CPU).
    void eval_many(const Piece& p, double a0, double step, double two_n, double* out, std::int64_t m) const;
    // The same on a given instruction set (tests: each gives the same rods);
    // false, writing nothing, where this build or CPU lacks it.
    enum class Isa { generic, avx2, avx512 };
    bool eval_many_on(Isa isa, const Piece& p, double a0, double step, double two_n, double* out,
                      std::int64_t m) const;

    // The rods of exact pieces are solved as the table is built, walking
    // down in s from the table piece above them (whose nodes start the
    // guesses; exact pieces at the top start from the bracket): rod j
    // (s_j = (2j + 1) / (2n)), if it lies in an exact piece.
    bool exact_rod(std::int64_t j, double& L) const;
    struct ExactRod {
        std::int64_t j;
        double L;
    };

private:
    std::vector<Piece> pieces_;
    std::vector<double> coefs_;
    std::vector<ExactRod> exact_;  // ascending j
};

}  // namespace rcpack
