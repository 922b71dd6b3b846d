// SPDX-License-Identifier: MIT
#include "rods/quantile_table.hpp"

#include <algorithm>
#include <cmath>
#include <new>

#include "rods/quantile.hpp"
#include "rods/quantile_guess.hpp"

namespace rcpack {

namespace {

constexpr int kMaxLevel = QuantileTable::kMaxLevel;
constexpr int kMaxDegree = QuantileTable::kMaxDegree;
constexpr double kPi = 3.14159265358979323846;

// cos(pi k j / D), k, j <= D, for the node grids D the tables use (8, 12,
// 16; computed once: constants, no state).
using Cosines = double[kMaxLevel + 1][kMaxLevel + 1];
const Cosines& cosines_of(int D) {
    struct Table {
        Cosines c[3] = {};
        Table() {
            for (int d = 0; d < 3; ++d) {
                const int D = 8 + 4 * d;
                for (int k = 0; k <= D; ++k)
                    for (int j = 0; j <= D; ++j) c[d][k][j] = std::cos(kPi * ((k * j) % (2 * D)) / D);
            }
        }
    };
    static const Table table;
    return table.c[(D - 8) / 4];
}

struct Kink {
    double s, L;  // where F is not analytic, in s and in L
};

struct Builder {
    const RodCdf& cdf;
    bool upper;
    double n;
    double floor, ceil;  // F(floor) < 1/(2n), Q(ceil) < 1/(2n)
    std::vector<QuantileTable::Piece>& pieces;
    std::vector<double>& coefs;
    int D2;              // the node grid 2 m0: nodes j = 0 .. D2 of a piece
    int expected_nodes;  // per piece, for the exact-or-table choice
    const Cosines& cosines;  // of grid D2
    const std::vector<Kink>& kinks;  // ascending s
    std::vector<QuantileTable::ExactRod>& exact;  // rods of exact pieces, as solved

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
        const double dldv = slope_of(v, density);
        last_s = s, last_L = L, last_slope = dldv;
        if (slope) *slope = dldv;
        if (st == Status::ok) {
            if (density > 0.0) history.remember(v, L, dldv);
            else history.remember(v, L);
        }
        return st;
    }
    // dL/dv = dL/ds ds/dv, ds/dv = 4 v^3, dL/ds = -+1 / density.
    double slope_of(double v, double density) const {
        return density > 0.0 ? (upper ? -4.0 : 4.0) * v * v * v / density : 0.0;
    }

    // At an end of the piece that is a kink of F, dL/dv from the piece's own
    // side (the density jumps there): at the kink's L nudged 2^-48 inward.
    // (The upper half's L decreases in s: its piece lies below the kink's L
    // at the lower end a; the lower half's above it.)
    bool kink_slope(double s, double v, bool at_a, double& slope) const {
        const auto k = std::lower_bound(kinks.begin(), kinks.end(), s, [](const Kink& q, double x) { return q.s < x; });
        if (k == kinks.end() || k->s != s) return false;
        const bool below = upper == at_a;  // the piece's L lies below the kink's
        const double L = k->L * (below ? 1.0 - 0x1p-48 : 1.0 + 0x1p-48);
        slope = slope_of(v, cdf.eval(L, upper).density);
        return true;
    }

    // Exact pieces [run, pieces.size()) wait for their rods: solved when a
    // table piece follows them, from its lowest nodes down (run_rods).
    static constexpr std::size_t kNoRun = ~std::size_t(0);
    std::size_t run = kNoRun;

    // The rods j of the exact pieces [first, last), s_j = (2j + 1) / (2n)
    // as the rod generator computes it, walking down in s: their guesses
    // come from the polynomial through the rods just solved in ln v -> ln L
    // (with slopes), started by k seed points (v, L, dL/dv; the farthest
    // first) of the table piece above, or without them from the bracket.
    Status run_rods(std::size_t first, std::size_t last, const double* sv, const double* sL, const double* sd,
                    int k) {
        const double a = pieces[first].a, b = pieces[last - 1].b, two_n = 2.0 * n;
        auto s_of = [two_n](std::int64_t j) { return static_cast<double>(2 * j + 1) / two_n; };
        std::int64_t j = static_cast<std::int64_t>(std::floor(0.5 * (b * two_n - 1.0))) + 1;
        while (j >= 0 && s_of(j) > b) --j;
        QuantileGuess g;
        for (int i = 0; i < k; ++i) {
            const double lv = std::log(sv[i]), lL = std::log(sL[i]);
            if (sd[i] != 0.0) g.remember(lv, lL, sv[i] / sL[i] * sd[i]);
            else g.remember(lv, lL);
        }
        const double fallback = 0.5 * (std::log(floor) + std::log(ceil));
        for (; j >= 0 && s_of(j) >= a; --j) {
            const double s = s_of(j), lv = 0.25 * std::log(s);
            double L, density = 0.0;
            const Status st = solve_quantile(cdf, upper, s, floor, ceil, std::exp(g.at_with_slopes(lv, fallback)), L,
                                             &density);
            if (st != Status::ok) return st;
            exact.push_back({j, L});
            // d ln L / d ln v = 4 d ln L / d ln s = -+4 s / (L density)
            if (density > 0.0) g.remember(lv, std::log(L), (upper ? -4.0 : 4.0) * s / (L * density));
            else g.remember(lv, std::log(L));
        }
        return Status::ok;
    }

    QuantileGuess history;  // the last nodes solved
    // The first node of a half starts from the rod CDF's estimate at its own
    // s (upper_bound and lower_bound are twice and half an estimate).
    double guess(double v) const {
        if (history.empty()) {
            const double s = (v * v) * (v * v);
            return upper ? 0.5 * cdf.upper_bound(s) : 2.0 * cdf.lower_bound(s);
        }
        return history.at_with_slopes(v, 0.0);
    }

    // Chebyshev coefficients c[0..m] of the degree-m interpolant through
    // f[i st], i = 0..m, at the Lobatto points x_i = cos(pi i / m).
    // cos(pi k (m - i) / m) = (-1)^k cos(pi k i / m): the nodes fold into
    // sums and differences of mirror pairs (half the products).
    void lobatto(const double* f, int m, double* c) const {
        const int st = D2 / m;
        const int h = m / 2;  // m is even
        double e[kMaxLevel / 2 + 1] = {}, o[kMaxLevel / 2 + 1] = {};
        for (int i = 0; i < h; ++i) {
            e[i] = f[i * st] + f[(m - i) * st];
            o[i] = f[i * st] - f[(m - i) * st];
        }
        e[0] *= 0.5, o[0] *= 0.5;  // the end terms count half
        e[h] = f[h * st], o[h] = 0.0;
        for (int k = 0; k <= m; ++k) {
            const double* g = k % 2 ? o : e;
            double sum = g[0];
            for (int i = 1; i <= h; ++i) sum += g[i] * cosines[k][i * st];
            c[k] = sum * (2.0 / m);
        }
        c[0] *= 0.5;
        c[m] *= 0.5;
    }

    // Chebyshev coefficients c[0..2m+1] of the Hermite interpolant through
    // the values f and the slopes df (dL/dv, times dv/dx = hw) at the m + 1
    // Lobatto points of the grid (i st, st = D2 / m): the degree-m
    // interpolant p of the values, plus w q, where w = (1 - x^2) U_(m-1) =
    // (T_(m-1) - T_(m+1)) / 2 vanishes at every node and q is the degree-m
    // interpolant of (f' - p') / w' (w' = -(-1)^i m inside, -2 m at both
    // ends, m even). The correction is small where p is good, so node noise
    // stays near its size (a solve of the full Hermite system would multiply
    // it by the system's condition, 1e3 at m = 16). True if the last three
    // coefficients are below kTol of the smallest node (rods must be right
    // relative to themselves: L varies by orders of magnitude over a piece
    // of a wide component).
    // The smallest of the m + 1 node values of grid m (the test's scale).
    double smallest(const double* f, int m) const {
        const int st = D2 / m;
        double s = HUGE_VAL;
        for (int i = 0; i <= m; ++i) s = std::min(s, std::fabs(f[i * st]));
        return s;
    }

    bool coefficients(const double* f, const double* df, double hw, int m, double* c) const {
        const int st = D2 / m;
        double p[kMaxLevel + 2], dp[kMaxLevel + 2], r[kMaxLevel + 1], q[kMaxLevel + 1];
        lobatto(f, m, p);
        // p' = sum dp_k T_k: dp_(k-1) = dp_(k+1) + 2 k p_k.
        dp[m] = dp[m + 1] = 0.0;
        for (int k = m; k >= 1; --k) dp[k - 1] = dp[k + 1] + 2.0 * k * p[k];
        dp[0] *= 0.5;
        for (int i = 0; i <= m; ++i) {
            double d = dp[0];
            for (int k = 1; k < m; ++k) d += dp[k] * cosines[k][i * st];
            const double wp = (i == 0 || i == m ? -2.0 * m : (i % 2 ? m : -m));
            r[i * st] = (df[i * st] * hw - d) / wp;
        }
        lobatto(r, m, q);
        const int N = 2 * m + 1;
        for (int k = 0; k <= N; ++k) c[k] = k <= m ? p[k] : 0.0;
        // w T_k = (T_(m-1+k) + T_|m-1-k| - T_(m+1+k) - T_|m+1-k|) / 4
        for (int k = 0; k <= m; ++k) {
            const double qk = 0.25 * q[k];
            c[m - 1 + k] += qk;
            c[std::abs(m - 1 - k)] += qk;
            c[m + 1 + k] -= qk;
            c[std::abs(m + 1 - k)] -= qk;
        }
        const double tail = std::fabs(c[N]) + std::fabs(c[N - 1]) + std::fabs(c[N - 2]);
        return tail <= QuantileTable::kTol * smallest(f, m);
    }

    // Whether the degree-(2 m + 1) coefficients c, which failed the test,
    // decay fast enough that twice the nodes may pass it: their decay over
    // the last six (the sums of three, six apart), carried over the degree
    // doubling, must come within kMargin of the test. Else the piece is
    // split at once, and the nodes in between are not solved.
    static constexpr double kMargin = 10.0;
    bool doubling_may_converge(const double* f, const double* c, int m) const {
        const int N = 2 * m + 1;
        const double hi = std::fabs(c[N]) + std::fabs(c[N - 1]) + std::fabs(c[N - 2]);
        const double mid = std::fabs(c[N - 6]) + std::fabs(c[N - 7]) + std::fabs(c[N - 8]);
        if (!(hi < mid)) return false;  // no decay
        const double predicted = hi * std::pow(hi / mid, (N - 1) / 6.0);
        return predicted <= kMargin * QuantileTable::kTol * smallest(f, m);
    }

    // The degree a passed piece keeps: its trailing coefficients go while
    // their sum stays within kTrunc of the smallest node, so that each rod
    // costs fewer Clenshaw steps and moves by no more than that. (A piece
    // that needed twice the nodes converges a few coefficients past the
    // degree that failed; the rest is node rounding, about 1e-17 each.)
    static constexpr double kTrunc = 0.25 * QuantileTable::kTol;
    int truncated_degree(const double* f, const double* c, int m) const {
        const double budget = kTrunc * smallest(f, m);
        int d = 2 * m + 1;
        for (double dropped = std::fabs(c[d]); d > 1 && dropped <= budget; dropped += std::fabs(c[d])) --d;
        return d;
    }

    // The m0 + 1 nodes of grid m0 first (values and slopes: degree 2 m0 + 1),
    // then the m0 nodes in between for degree 4 m0 + 1 (guessed by the
    // Hermite cubic of their neighbours), then halves.
    Status fit(double a, double b, int depth) {
        // Chebyshev in v = s^(1/4) (QuantileTable::v_of): x = k1 v + k0.
        const double va = QuantileTable::v_of(a), vb = QuantileTable::v_of(b);
        QuantileTable::Piece p{a, b, 2.0 / (vb - va), -(va + vb) / (vb - va), -1, 0};
        // Few rods for the nodes they would need, or no convergence at the
        // depth limit: exact piece.
        if ((b - a) * n < 1.5 * expected_nodes || depth > 40) {
            if (run == kNoRun) run = pieces.size();
            pieces.push_back(p);
            return Status::ok;
        }
        double f[kMaxLevel + 1], df[kMaxLevel + 1], c[kMaxDegree + 1];
        const QuantileGuess history0 = history;
        auto v_at = [&](int j) {
            return j == D2 ? va : (j == 0 ? vb : 0.5 * (va + vb) + 0.5 * (vb - va) * cosines[1][j]);
        };
        auto s_at = [&](int j, double v) { return j == D2 ? a : (j == 0 ? b : (v * v) * (v * v)); };
        for (int j = D2; j >= 0; j -= 2) {  // ascending s
            const double v = v_at(j);
            if (const Status st = node(s_at(j, v), v, guess(v), f[j], &df[j]); st != Status::ok) return st;
        }
        kink_slope(a, va, true, df[D2]);
        kink_slope(b, vb, false, df[0]);
        const double hw = 0.5 * (vb - va);  // dv/dx
        int m = D2 / 2;
        if (coefficients(f, df, hw, m, c)) {
            // degree 2 m0 + 1 passes
        } else if (!doubling_may_converge(f, c, m)) {
            m = 0;
        } else {
            for (int j = D2 - 1; j >= 1; j -= 2) {
                // Guess: the degree-(2 m0 + 1) polynomial that just failed
                // the test (Clenshaw at x_j), far closer than the tolerance
                // of the solver's last step.
                const double v = v_at(j), x = cosines[1][j], x2 = 2.0 * x;
                double b1 = 0.0, b2 = 0.0;
                for (int k = 2 * m + 1; k >= 1; --k) {
                    const double b0 = x2 * b1 - b2 + c[k];
                    b2 = b1, b1 = b0;
                }
                const double g = x * b1 - b2 + c[0];
                if (const Status st = node(s_at(j, v), v, g, f[j], &df[j]); st != Status::ok) return st;
            }
            m = D2;
            if (!coefficients(f, df, hw, m, c)) m = 0;
        }
        if (m > 0) {
            p.coef = static_cast<std::int32_t>(coefs.size());
            p.degree = truncated_degree(f, c, m);
            coefs.insert(coefs.end(), c, c + p.degree + 1);
            pieces.push_back(p);
            if (run == kNoRun) return Status::ok;
            // The exact pieces below: seeded by this piece's lowest nodes
            // (at a kink, with the slope of their side of it).
            double sv[4], sL[4], sd[4];
            const int st = D2 / m, k = std::min(4, m + 1);
            for (int i = 0; i < k; ++i) {
                const int jn = D2 - (k - 1 - i) * st;  // the farthest first
                sv[i] = v_at(jn), sL[i] = f[jn], sd[i] = df[jn];
            }
            kink_slope(a, va, false, sd[k - 1]);
            const std::size_t first = run;
            run = kNoRun;
            return run_rods(first, pieces.size() - 1, sv, sL, sd, k);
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
        // harder pieces go to 2 d0, then halves). A piece's d0/2 + 1 nodes
        // give degree d0 + 1 with their slopes (Hermite).
        const int d0 = n <= (std::int64_t(1) << 14) ? 16 : (n <= (std::int64_t(1) << 20) ? 12 : 8);
        const double ratio = d0 == 16 ? 0.25 : (d0 == 12 ? 0.55 : 0.93);  // in s
        // Breakpoints: octaves of s and the s of each kink of F.
        std::vector<double> cuts;
        std::vector<Kink> kinks;
        for (double s = 0.5; s > s_min; s *= ratio) cuts.push_back(s);
        cuts.push_back(s_min);
        for (const double kink : cdf.kinks()) {  // mono diameters, class edges, ...
            const double s = upper ? cdf.tail(kink) : cdf.cdf(kink);
            if (s > s_min && s < 0.5) {
                cuts.push_back(s);
                kinks.push_back({s, kink});
            }
        }
        std::sort(cuts.begin(), cuts.end());
        cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
        std::sort(kinks.begin(), kinks.end(), [](const Kink& x, const Kink& y) { return x.s < y.s; });
        Builder bld{cdf, upper, static_cast<double>(n), floor, ceil, t.pieces_, t.coefs_, d0, d0 / 2 + 1,
                    cosines_of(d0), kinks, t.exact_, 0.0, 0.0, 0.0, Builder::kNoRun, {}};
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
            if (const Status st = bld.fit(cuts[i], cuts[i + 1], 0); st != Status::ok) return st;
        if (bld.run != Builder::kNoRun)  // exact pieces at the top: no table piece above
            if (const Status st = bld.run_rods(bld.run, t.pieces_.size(), nullptr, nullptr, nullptr, 0);
                st != Status::ok)
                return st;
        std::sort(t.exact_.begin(), t.exact_.end(),
                  [](const ExactRod& x, const ExactRod& y) { return x.j < y.j; });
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
// that they stay in registers. No FMA contraction (the build passes
// -ffp-contract=off; AVX-512 has FMA): every CPU gives the same rods.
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

// AVX-512 or AVX2 where the CPU has it, chosen once (not in sanitizer
// builds). The library is built with -ffp-contract=off: AVX-512 has FMA,
// which would round differently.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(RCPACK_NO_TARGET_CLONES)
#define RCPACK_SIMD_RODS 1
typedef double V4 __attribute__((vector_size(32)));
__attribute__((target("avx2"))) void rods_avx2(const double* c, int degree, double a0, double step,
                                               double two_n, double k1, double k0, double* out, std::int64_t m) {
    clenshaw_rods<V4, 4>(c, degree, a0, step, two_n, k1, k0, out, m);
}
typedef double V8 __attribute__((vector_size(64)));
__attribute__((target("avx512f"))) void rods_avx512(const double* c, int degree, double a0, double step,
                                                   double two_n, double k1, double k0, double* out, std::int64_t m) {
    clenshaw_rods<V8, 8>(c, degree, a0, step, two_n, k1, k0, out, m);
}
#endif

}  // namespace

bool QuantileTable::exact_rod(std::int64_t j, double& L) const {
    const auto r = std::lower_bound(exact_.begin(), exact_.end(), j,
                                    [](const ExactRod& x, std::int64_t y) { return x.j < y; });
    if (r == exact_.end() || r->j != j) return false;
    L = r->L;
    return true;
}

namespace {

bool isa_available(QuantileTable::Isa isa) {
    switch (isa) {
        case QuantileTable::Isa::generic: return true;
#ifdef RCPACK_SIMD_RODS
        case QuantileTable::Isa::avx2: return __builtin_cpu_supports("avx2");
        case QuantileTable::Isa::avx512: return __builtin_cpu_supports("avx512f");
#endif
        default: return false;
    }
}

// The rods of piece p on an instruction set this CPU has.
void rods_on(QuantileTable::Isa isa, const double* c, const QuantileTable::Piece& p, double a0, double step,
             double two_n, double* out, std::int64_t m) {
#ifdef RCPACK_SIMD_RODS
    if (isa == QuantileTable::Isa::avx512) return rods_avx512(c, p.degree, a0, step, two_n, p.k1, p.k0, out, m);
    if (isa == QuantileTable::Isa::avx2) return rods_avx2(c, p.degree, a0, step, two_n, p.k1, p.k0, out, m);
#else
    (void)isa;
#endif
    rods_generic(c, p.degree, a0, step, two_n, p.k1, p.k0, out, m);
}

}  // namespace

bool QuantileTable::eval_many_on(Isa isa, const Piece& p, double a0, double step, double two_n, double* out,
                                 std::int64_t m) const {
    if (!isa_available(isa)) return false;
    rods_on(isa, coefs_.data() + p.coef, p, a0, step, two_n, out, m);
    return true;
}

void QuantileTable::eval_many(const Piece& p, double a0, double step, double two_n, double* out,
                              std::int64_t m) const {
    static const Isa best = isa_available(Isa::avx512) ? Isa::avx512
                            : isa_available(Isa::avx2) ? Isa::avx2
                                                       : Isa::generic;
    // (Fewer than 16 rods: AVX-512's 32 lanes would cost twice AVX2's 16.
    // Every path gives the same bits.)
    const Isa isa = best == Isa::avx512 && m < 16 ? Isa::avx2 : best;
    rods_on(isa, coefs_.data() + p.coef, p, a0, step, two_n, out, m);
}

}  // namespace rcpack
