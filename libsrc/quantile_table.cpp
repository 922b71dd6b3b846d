#include "quantile_table.hpp"

#include <algorithm>
#include <cmath>
#include <new>

#include "quantile.hpp"

namespace rcpack {

namespace {

constexpr int D = QuantileTable::kDegree;
constexpr double kRatio = QuantileTable::kPieceRatio;
constexpr double kPi = 3.14159265358979323846;

struct Builder {
    const RodCdf& cdf;
    bool upper;
    double n;
    double floor, ceil;  // F(floor) < 1/(2n), Q(ceil) < 1/(2n)
    std::vector<QuantileTable::Piece>& pieces;
    std::vector<double>& coefs;
    double cosines[D + 1][D + 1];

    // L is decreasing in s for the upper half, increasing for the lower.
    Status node(double s, double guess, double& L) const {
        return solve_quantile(cdf, upper, s, floor, ceil, guess, L);
    }

    Status fit(double a, double b, int depth, double& guess) {
        QuantileTable::Piece p{a, b, 2.0 / (b - a), -(a + b) / (b - a), -1};
        // Few rods, or no convergence at the depth limit: exact piece.
        if ((b - a) * n < 4.0 * (D + 1) || depth > 40) {
            pieces.push_back(p);
            return Status::ok;
        }
        double f[D + 1];
        for (int j = D; j >= 0; --j) {  // ascending s
            const double s = 0.5 * (a + b) + 0.5 * (b - a) * cosines[1][j];
            if (const Status st = node(j == D ? a : (j == 0 ? b : s), guess, f[j]); st != Status::ok)
                return st;
            guess = f[j];
        }
        double c[D + 1];
        for (int k = 0; k <= D; ++k) {
            double sum = 0.5 * (f[0] + (k % 2 ? -f[D] : f[D]));
            for (int j = 1; j < D; ++j) sum += f[j] * cosines[k][j];
            c[k] = sum * (2.0 / D);
        }
        c[0] *= 0.5;
        c[D] *= 0.5;
        const double tail = std::fabs(c[D]) + std::fabs(c[D - 1]) + std::fabs(c[D - 2]);
        if (tail <= QuantileTable::kTol * std::fabs(c[0])) {
            p.coef = static_cast<std::int32_t>(coefs.size());
            coefs.insert(coefs.end(), c, c + D + 1);
            pieces.push_back(p);
            return Status::ok;
        }
        // Split: geometrically while the piece is wide in ratio, else in half.
        const double mid = b > 1.5 * a ? std::sqrt(a) * std::sqrt(b) : 0.5 * (a + b);
        double g2 = guess;
        if (const Status st = fit(a, mid, depth + 1, g2); st != Status::ok) return st;
        return fit(mid, b, depth + 1, g2);
    }
};

}  // namespace

Status QuantileTable::build(const RodCdf& cdf, bool upper, std::int64_t n, QuantileTable& out) noexcept {
    try {
        QuantileTable t;
        const double s_min = 0.5 / static_cast<double>(n);
        Builder bld{cdf, upper, static_cast<double>(n), cdf.lower_bound(s_min), cdf.upper_bound(s_min),
                    t.pieces_, t.coefs_, {}};
        for (int k = 0; k <= D; ++k)
            for (int j = 0; j <= D; ++j) bld.cosines[k][j] = std::cos(kPi * k * j / D);
        // Breakpoints: octaves of s and the s of each monodisperse kink.
        std::vector<double> cuts;
        for (double s = 0.5; s > s_min; s *= kRatio) cuts.push_back(s);
        cuts.push_back(s_min);
        for (const double kink : cdf.kinks()) {  // mono diameters, class edges, ...
            const double s = upper ? cdf.tail(kink) : cdf.cdf(kink);
            if (s > s_min && s < 0.5) cuts.push_back(s);
        }
        std::sort(cuts.begin(), cuts.end());
        cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
        double guess = upper ? bld.ceil : bld.floor;
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
            if (const Status st = bld.fit(cuts[i], cuts[i + 1], 0, guess); st != Status::ok) return st;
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
    // x = k1 s + k0 with s = a / two_n: one multiply by k1 / two_n.
    const double alpha = p.k1 / two_n, k0 = p.k0;
    constexpr int W = 8;
    for (std::int64_t r0 = 0; r0 < m; r0 += W) {
        const std::int64_t w = m - r0 < W ? m - r0 : W;
        double x[W], x2[W], b1[W], b2[W];
        for (int r = 0; r < W; ++r) {
            const double a = a0 + 2.0 * step * static_cast<double>(r0 + (r < w ? r : 0));
            x[r] = alpha * a + k0;
            x2[r] = 2.0 * x[r];
            b1[r] = b2[r] = 0.0;
        }
        for (int k = D; k >= 1; --k) {
            const double ck = c[k];
            for (int r = 0; r < W; ++r) {
                const double b0 = x2[r] * b1[r] - b2[r] + ck;
                b2[r] = b1[r];
                b1[r] = b0;
            }
        }
        for (std::int64_t r = 0; r < w; ++r) out[r0 + r] = x[r] * b1[r] - b2[r] + c[0];
    }
}

}  // namespace rcpack
