#include "quantile_table.hpp"

#include <algorithm>
#include <cmath>
#include <new>

#include "quantile.hpp"
#include "quantile_guess.hpp"

namespace rcpack {

namespace {

constexpr int kMaxD = QuantileTable::kMaxDegree;
constexpr double kPi = 3.14159265358979323846;

// cos(pi k j / D), k, j <= D, for the degrees D the tables use (computed
// once: constants, no state).
using Cosines = double[kMaxD + 1][kMaxD + 1];
const Cosines& cosines_of(int D) {
    struct Table {
        Cosines c[3] = {};
        Table() {
            for (int d = 0; d < 3; ++d) {
                const int D = 16 + 8 * d;
                for (int k = 0; k <= D; ++k)
                    for (int j = 0; j <= D; ++j) c[d][k][j] = std::cos(kPi * ((k * j) % (2 * D)) / D);
            }
        }
    };
    static const Table table;
    return table.c[(D - 16) / 8];
}

struct Builder {
    const RodCdf& cdf;
    bool upper;
    double n;
    double floor, ceil;  // F(floor) < 1/(2n), Q(ceil) < 1/(2n)
    std::vector<QuantileTable::Piece>& pieces;
    std::vector<double>& coefs;
    int D2;              // the doubled degree 2 d0: nodes of a piece
    int expected_nodes;  // per piece, for the exact-or-table choice
    const Cosines& cosines;  // of degree D2

    // L is decreasing in s for the upper half, increasing for the lower. The
    // end shared by two pieces is solved once.
    double last_s = 0.0, last_L = 0.0;  // (no node is at s = 0)
    // slope (if not null): dL/dv at the node.
    double last_slope = 0.0;
    Status node(double s, double v, double guess, double& L, double* slope = nullptr) {
        if (s == last_s) {
            L = last_L;
            if (slope) *slope = last_slope;
            return Status::ok;
        }
        double density = 0.0;
        const Status st = solve_quantile(cdf, upper, s, floor, ceil, guess, L, &density);
        // dL/dv = dL/ds ds/dv, ds/dv = 4 v^3, dL/ds = -+1 / density.
        const double dldv = density > 0.0 ? (upper ? -4.0 : 4.0) * v * v * v / density : 0.0;
        last_s = s, last_L = L, last_slope = dldv;
        if (slope) *slope = dldv;
        if (st == Status::ok) history.remember(v, L, dldv);
        return st;
    }

    QuantileGuess history;  // the last nodes solved
    // (ceil and floor are twice and half an estimate: RodCdf::upper_bound, lower_bound)
    double guess(double v) const { return history.at(v, upper ? 0.5 * ceil : 2.0 * floor); }

    // Chebyshev coefficients c[0..d] of the degree-d interpolant through the
    // nodes f[j], j = 0, D2/d, ..., D2 (Lobatto points of degree D2 = 2 d0,
    // which hold those of degree d0); true if the last three are below kTol
    // of the smallest node (rods must be right relative to themselves: L
    // varies by orders of magnitude over a piece of a wide component).
    bool coefficients(const double* f, int d, double* c) const {
        const int st = D2 / d;
        double smallest = HUGE_VAL;
        for (int i = 0; i <= d; ++i) smallest = std::min(smallest, std::fabs(f[i * st]));
        // cos(pi k (d - i) / d) = (-1)^k cos(pi k i / d): fold the nodes into
        // sums and differences of mirror pairs (half the products).
        const int h = d / 2;  // d is even
        double e[kMaxD / 2 + 1], o[kMaxD / 2 + 1];
        for (int i = 0; i < h; ++i) {
            e[i] = f[i * st] + f[(d - i) * st];
            o[i] = f[i * st] - f[(d - i) * st];
        }
        e[0] *= 0.5, o[0] *= 0.5;  // the end terms count half
        e[h] = f[h * st], o[h] = 0.0;
        for (int k = 0; k <= d; ++k) {
            const double* g = k % 2 ? o : e;
            double sum = g[0];
            for (int i = 1; i <= h; ++i) sum += g[i] * cosines[k][i * st];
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
        const QuantileGuess history0 = history;
        auto v_at = [&](int j) {
            return j == D2 ? va : (j == 0 ? vb : 0.5 * (va + vb) + 0.5 * (vb - va) * cosines[1][j]);
        };
        auto s_at = [&](int j, double v) { return j == D2 ? a : (j == 0 ? b : (v * v) * (v * v)); };
        double df[kMaxD + 1];  // dL/dv at the nodes of degree d0
        for (int j = D2; j >= 0; j -= 2) {  // ascending s
            const double v = v_at(j);
            if (const Status st = node(s_at(j, v), v, guess(v), f[j], &df[j]); st != Status::ok) return st;
        }
        int degree = D2 / 2;
        if (!coefficients(f, degree, c)) {
            for (int j = D2 - 1; j >= 1; j -= 2) {
                // Guess: the cubic through the two neighbouring nodes with
                // their slopes (Hermite), which knows more than the
                // degree-d0 interpolant that just failed.
                const double v = v_at(j), va1 = v_at(j + 1), vb1 = v_at(j - 1);
                const double h = vb1 - va1, t = (v - va1) / h;
                const double h00 = (1.0 + 2.0 * t) * (1.0 - t) * (1.0 - t), h10 = t * (1.0 - t) * (1.0 - t);
                const double h01 = t * t * (3.0 - 2.0 * t), h11 = t * t * (t - 1.0);
                const double g = h00 * f[j + 1] + h10 * h * df[j + 1] + h01 * f[j - 1] + h11 * h * df[j - 1];
                if (const Status st = node(s_at(j, v), v, g, f[j]); st != Status::ok) return st;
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
        history = history0;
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
                    t.pieces_, t.coefs_, 2 * d0, d0 + 1, cosines_of(2 * d0), 0.0, 0.0, 0.0, {}};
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

namespace {

// Rods r0 .. r0 + 4W - 1 of a piece: x = k1 v + k0 with v = v_of(s),
// s = (a0 + 2 r step) / two_n, then Clenshaw. Its chain through b1 is
// latency-bound, so four chains of W lanes run side by side, written out so
// that they stay in registers. No FMA contraction (neither target has FMA):
// every CPU gives the same rods.
template <class V, int W>
__attribute__((always_inline)) inline void clenshaw_block(const double* c, int degree, double ar0, double step,
                                                          double inv, double k1, double k0, double* t) {
    // (Lanes past the piece's last rod may hold s < 0: a NaN, never stored.)
    for (int r = 0; r < 4 * W; ++r)
        t[r] = k1 * QuantileTable::v_of((ar0 + 2.0 * step * static_cast<double>(r)) * inv) + k0;
    V x0, x1, x2, x3;
    __builtin_memcpy(&x0, t, sizeof(V));
    __builtin_memcpy(&x1, t + W, sizeof(V));
    __builtin_memcpy(&x2, t + 2 * W, sizeof(V));
    __builtin_memcpy(&x3, t + 3 * W, sizeof(V));
    const V y0 = x0 + x0, y1 = x1 + x1, y2 = x2 + x2, y3 = x3 + x3;
    V p0 = {}, p1 = {}, p2 = {}, p3 = {}, q0 = {}, q1 = {}, q2 = {}, q3 = {};
    for (int k = degree; k >= 1; --k) {
        const double ck = c[k];  // ck - b2 is off the chain through b1
        const V n0 = y0 * p0 + (ck - q0), n1 = y1 * p1 + (ck - q1);
        const V n2 = y2 * p2 + (ck - q2), n3 = y3 * p3 + (ck - q3);
        q0 = p0, q1 = p1, q2 = p2, q3 = p3;
        p0 = n0, p1 = n1, p2 = n2, p3 = n3;
    }
    const V o0 = x0 * p0 - q0 + c[0], o1 = x1 * p1 - q1 + c[0];
    const V o2 = x2 * p2 - q2 + c[0], o3 = x3 * p3 - q3 + c[0];
    __builtin_memcpy(t, &o0, sizeof(V));
    __builtin_memcpy(t + W, &o1, sizeof(V));
    __builtin_memcpy(t + 2 * W, &o2, sizeof(V));
    __builtin_memcpy(t + 3 * W, &o3, sizeof(V));
}

template <class V, int W>
__attribute__((always_inline)) inline void clenshaw_rods(const double* c, int degree, double a0, double step,
                                                         double two_n, double k1, double k0, double* out,
                                                         std::int64_t m) {
    const double inv = 1.0 / two_n;
    double t[4 * W];
    for (std::int64_t r0 = 0; r0 < m; r0 += 4 * W) {
        clenshaw_block<V, W>(c, degree, a0 + 2.0 * step * static_cast<double>(r0), step, inv, k1, k0, t);
        const std::int64_t w = m - r0 < 4 * W ? m - r0 : 4 * W;
        for (std::int64_t r = 0; r < w; ++r) out[r0 + r] = t[r];
    }
}

typedef double V2 __attribute__((vector_size(16)));
void rods_generic(const double* c, int degree, double a0, double step, double two_n, double k1, double k0,
                  double* out, std::int64_t m) {
    clenshaw_rods<V2, 2>(c, degree, a0, step, two_n, k1, k0, out, m);
}

// AVX2 where the CPU has it, chosen once (not in sanitizer builds).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(RCPACK_NO_TARGET_CLONES)
#define RCPACK_AVX2_RODS 1
typedef double V4 __attribute__((vector_size(32)));
__attribute__((target("avx2"))) void rods_avx2(const double* c, int degree, double a0, double step,
                                               double two_n, double k1, double k0, double* out, std::int64_t m) {
    clenshaw_rods<V4, 4>(c, degree, a0, step, two_n, k1, k0, out, m);
}
#endif

}  // namespace

void QuantileTable::eval_many(const Piece& p, double a0, double step, double two_n, double* out,
                              std::int64_t m) const {
    const double* c = coefs_.data() + p.coef;
#ifdef RCPACK_AVX2_RODS
    static const bool avx2 = __builtin_cpu_supports("avx2");
    if (avx2) return rods_avx2(c, p.degree, a0, step, two_n, p.k1, p.k0, out, m);
#endif
    rods_generic(c, p.degree, a0, step, two_n, p.k1, p.k0, out, m);
}

}  // namespace rcpack
