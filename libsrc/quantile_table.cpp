#include "quantile_table.hpp"

#include <algorithm>
#include <cmath>
#include <new>

#include "quantile.hpp"

namespace rcpack {

namespace {

constexpr int kMaxD = QuantileTable::kMaxDegree;
constexpr double kPi = 3.14159265358979323846;

struct Builder {
    const RodCdf& cdf;
    bool upper;
    double n;
    double floor, ceil;  // F(floor) < 1/(2n), Q(ceil) < 1/(2n)
    std::vector<QuantileTable::Piece>& pieces;
    std::vector<double>& coefs;
    int D2;              // the doubled degree 2 d0: nodes of a piece
    int expected_nodes;  // per piece, for the exact-or-table choice
    double cosines[kMaxD + 1][kMaxD + 1];

    // L is decreasing in s for the upper half, increasing for the lower.
    Status node(double s, double guess, double& L) const {
        return solve_quantile(cdf, upper, s, floor, ceil, guess, L);
    }

    // The last kHeld nodes (v, L), newest first: the polynomial through them
    // (Neville) guesses the next node, usually within the solver's one-step
    // reach (a Halley step and no second evaluation).
    static constexpr int kHeld = 5;
    double hv[kHeld] = {}, hl[kHeld] = {};
    int held = 0;
    double guess(double v) const {
        if (held == 0) return upper ? ceil : floor;
        double p[kHeld];
        std::copy(hl, hl + held, p);
        for (int k = 1; k < held; ++k)
            for (int i = 0; i + k < held; ++i)
                p[i] = ((v - hv[i + k]) * p[i] - (v - hv[i]) * p[i + 1]) / (hv[i] - hv[i + k]);
        return p[0];
    }
    void remember(double v, double L) {
        if (held > 0 && v == hv[0]) return;  // the shared end of two pieces
        std::copy_backward(hv, hv + kHeld - 1, hv + kHeld);
        std::copy_backward(hl, hl + kHeld - 1, hl + kHeld);
        hv[0] = v, hl[0] = L;
        held = held < kHeld ? held + 1 : kHeld;
    }

    // Chebyshev coefficients c[0..d] of the degree-d interpolant through the
    // nodes f[j], j = 0, D2/d, ..., D2 (Lobatto points of degree D2 = 2 d0,
    // which hold those of degree d0); true if the last three are below kTol
    // of the smallest node (rods must be right relative to themselves: L
    // varies by orders of magnitude over a piece of a wide component).
    bool coefficients(const double* f, int d, double* c) const {
        const int st = D2 / d;
        double smallest = HUGE_VAL;
        for (int i = 0; i <= d; ++i) smallest = std::min(smallest, std::fabs(f[i * st]));
        for (int k = 0; k <= d; ++k) {
            double sum = 0.5 * (f[0] + (k % 2 ? -f[D2] : f[D2]));
            for (int i = 1; i < d; ++i) sum += f[i * st] * cosines[k][i * st];
            c[k] = sum * (2.0 / d);
        }
        c[0] *= 0.5;
        c[d] *= 0.5;
        const double tail = std::fabs(c[d]) + std::fabs(c[d - 1]) + std::fabs(c[d - 2]);
        return tail <= QuantileTable::kTol * smallest;
    }

    // Degree d0 first, then the d0 nodes in between for degree 2 d0 (guessed
    // by the degree-d0 interpolant), then halves.
    Status fit(double a, double b, int depth) {
        // Chebyshev in v = s^(1/4) (QuantileTable::v_of): x = k1 v + k0.
        const double va = QuantileTable::v_of(a), vb = QuantileTable::v_of(b);
        QuantileTable::Piece p{a, b, 2.0 / (vb - va), -(va + vb) / (vb - va), -1, 0};
        // Few rods for the nodes they would need, or no convergence at the
        // depth limit: exact piece.
        if ((b - a) * n < 1.5 * expected_nodes || depth > 40) {
            pieces.push_back(p);
            return Status::ok;
        }
        double f[kMaxD + 1], c[kMaxD + 1];
        const int held0 = held;
        double hv0[kHeld], hl0[kHeld];
        std::copy(hv, hv + kHeld, hv0);
        std::copy(hl, hl + kHeld, hl0);
        auto v_at = [&](int j) {
            return j == D2 ? va : (j == 0 ? vb : 0.5 * (va + vb) + 0.5 * (vb - va) * cosines[1][j]);
        };
        auto s_at = [&](int j, double v) { return j == D2 ? a : (j == 0 ? b : (v * v) * (v * v)); };
        for (int j = D2; j >= 0; j -= 2) {  // ascending s
            const double v = v_at(j);
            if (const Status st = node(s_at(j, v), guess(v), f[j]); st != Status::ok) return st;
            remember(v, f[j]);
        }
        int degree = D2 / 2;
        if (!coefficients(f, degree, c)) {
            for (int j = D2 - 1; j >= 1; j -= 2) {
                // The degree-d0 interpolant at node j: cos(k theta_j) by recurrence.
                const double x = cosines[1][j];
                double t0 = 1.0, t1 = x, sum = c[0] + c[1] * x;
                for (int k = 2; k <= degree; ++k) {
                    const double t2 = 2.0 * x * t1 - t0;
                    sum += c[k] * t2;
                    t0 = t1, t1 = t2;
                }
                const double v = v_at(j);
                if (const Status st = node(s_at(j, v), sum, f[j]); st != Status::ok) return st;
            }
            degree = D2;
            if (!coefficients(f, degree, c)) degree = 0;
        }
        if (degree > 0) {
            p.coef = static_cast<std::int32_t>(coefs.size());
            p.degree = degree;
            coefs.insert(coefs.end(), c, c + degree + 1);
            pieces.push_back(p);
            return Status::ok;
        }
        // Split: geometrically while the piece is wide in ratio, else in half
        // (the guesses restart from the nodes before this piece).
        const double mid = b > 1.5 * a ? std::sqrt(a) * std::sqrt(b) : 0.5 * (a + b);
        held = held0;
        std::copy(hv0, hv0 + kHeld, hv);
        std::copy(hl0, hl0 + kHeld, hl);
        if (const Status st = fit(a, mid, depth + 1); st != Status::ok) return st;
        return fit(mid, b, depth + 1);
    }
};

}  // namespace

Status QuantileTable::build(const RodCdf& cdf, bool upper, std::int64_t n, double floor, double ceil,
                           QuantileTable& out) noexcept {
    try {
        QuantileTable t;
        const double s_min = 0.5 / static_cast<double>(n);
        // The base degree d0 and the initial pieces by n (docs/performance.md):
        // few rods favour few nodes (wide pieces, high degree), many rods a
        // cheap polynomial per rod (narrow pieces, low degree). Degree d on a
        // piece of ratio r in v converges like rho^-d, rho = alpha +
        // sqrt(alpha^2 - 1), alpha = (r + 1) / (r - 1); the test on the last
        // three coefficients then asks rho^(d - 2) >= 2e14: s-ratio 4 for
        // d0 = 16, 1.8 for 12, 1.07 for 8 (a singularity at s = 0 only;
        // harder pieces go to 2 d0, then halves).
        const int d0 = n <= (std::int64_t(1) << 14) ? 16 : (n <= (std::int64_t(1) << 20) ? 12 : 8);
        const double ratio = d0 == 16 ? 0.25 : (d0 == 12 ? 0.55 : 0.93);  // in s
        Builder bld{cdf, upper, static_cast<double>(n), floor, ceil,
                    t.pieces_, t.coefs_, 2 * d0, d0 + 1, {}};
        const int D = 2 * d0;
        double cosine[2 * D];  // cos(pi k j / D) depends on k j mod 2D only
        for (int m = 0; m < 2 * D; ++m) cosine[m] = std::cos(kPi * m / D);
        for (int k = 0; k <= D; ++k)
            for (int j = 0; j <= D; ++j) bld.cosines[k][j] = cosine[(k * j) % (2 * D)];
        // Breakpoints: octaves of s and the s of each monodisperse kink.
        std::vector<double> cuts;
        for (double s = 0.5; s > s_min; s *= ratio) cuts.push_back(s);
        cuts.push_back(s_min);
        for (const double kink : cdf.kinks()) {  // mono diameters, class edges, ...
            const double s = upper ? cdf.tail(kink) : cdf.cdf(kink);
            if (s > s_min && s < 0.5) cuts.push_back(s);
        }
        std::sort(cuts.begin(), cuts.end());
        cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
            if (const Status st = bld.fit(cuts[i], cuts[i + 1], 0); st != Status::ok) return st;
        out = std::move(t);
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    return Status::ok;
}

// (Not in sanitizer builds: an IFUNC resolver runs before the sanitizer
// runtime is up.)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(RCPACK_NO_TARGET_CLONES)
__attribute__((target_clones("avx2", "default")))
#endif
void QuantileTable::eval_many(const Piece& p, double a0, double step, double two_n, double* out,
                              std::int64_t m) const {
    const double* c = coefs_.data() + p.coef;
    // x = k1 v + k0 with v = v_of(s), s = a / two_n. Clenshaw's chain through
    // b1 is latency-bound: 16 rods side by side in four vectors of four.
    typedef double V __attribute__((vector_size(32)));
    constexpr int W = 4, G = 4;
    const double k1 = p.k1, k0 = p.k0, inv = 1.0 / two_n;
    const V lane = {0.0, 2.0 * step, 4.0 * step, 6.0 * step};
    for (std::int64_t r0 = 0; r0 < m; r0 += W * G) {
        V x[G], x2[G], b1[G], b2[G];
        for (int q = 0; q < G; ++q) {
            // (Lanes past m may hold s < 0: a NaN that is never stored.)
            const V a = (a0 + 2.0 * step * static_cast<double>(r0 + W * q)) + lane;
            V v = a * inv;
            for (int r = 0; r < W; ++r) v[r] = v_of(v[r]);
            x[q] = k1 * v + k0;
            x2[q] = 2.0 * x[q];
            b1[q] = b2[q] = V{0.0, 0.0, 0.0, 0.0};
        }
        for (int k = p.degree; k >= 1; --k) {
            const double ck = c[k];
            for (int q = 0; q < G; ++q) {  // ck - b2 off the chain through b1
                const V b0 = x2[q] * b1[q] + (ck - b2[q]);
                b2[q] = b1[q];
                b1[q] = b0;
            }
        }
        const std::int64_t w = m - r0 < W * G ? m - r0 : W * G;
        for (std::int64_t r = 0; r < w; ++r) {
            const int q = static_cast<int>(r / W), l = static_cast<int>(r % W);
            out[r0 + r] = x[q][l] * b1[q][l] - b2[q][l] + c[0];
        }
    }
}

}  // namespace rcpack
