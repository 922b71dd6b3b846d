// SPDX-License-Identifier: MIT
// Starting points for quantile solves along a sequence (rods, table nodes):
// the polynomial through the last few solved points (x, y), Neville's scheme,
// or, for points known with their slopes, the Hermite polynomial through the
// newest of them; with one point the line with its slope. Table nodes use
// x = v = s^(1/4) (QuantileTable::v_of) and y = L, in which L is smooth down
// to the tail, with slopes; rods of exact pieces x = ln v, y = ln L. Close
// enough, the solver ends after one evaluation (quantile.hpp).
#pragma once

namespace rcpack {

class QuantileGuess {
public:
    static constexpr int kHeld = 5;
    static constexpr int kSloped = 4;  // points of at_with_slopes (degree 7)

    // Through the values of the points held (degree held - 1). fallback:
    // returned while nothing is held; with one point, the line through it
    // with the slope given with it.
    double at(double v, double fallback) const {
        if (held_ == 0) return fallback;
        if (held_ == 1) return l_[0] + s_[0] * (v - v_[0]);
        double p[kHeld];
        for (int i = 0; i < held_; ++i) p[i] = l_[i];
        for (int k = 1; k < held_; ++k)
            for (int i = 0; i + k < held_; ++i)
                p[i] = ((v - v_[i + k]) * p[i] - (v - v_[i]) * p[i + 1]) / (v_[i] - v_[i + k]);
        return p[0];
    }

    // Through the values and the slopes of the newest k <= kSloped points
    // (Hermite, degree 2k - 1, by confluent divided differences): for points
    // remembered with their slopes.
    // With fewer than two such points newest: at().
    double at_with_slopes(double v, double fallback) const {
        int k = 0;
        while (k < held_ && k < kSloped && sloped_[k]) ++k;
        static_assert(kSloped == 4, "at_with_slopes: one case per k");
        switch (k) {  // (k fixed at compile time: the loops unroll)
            case 4: return hermite<4>(v);
            case 3: return hermite<3>(v);
            case 2: return hermite<2>(v);
            default: return at(v, fallback);
        }
    }

    // A point with its slope dy/dx.
    void remember(double v, double L, double slope) { add(v, L, slope, true); }
    // A point whose slope is not known.
    void remember(double v, double L) { add(v, L, 0.0, false); }
    void forget() { held_ = 0; }
    bool empty() const { return held_ == 0; }

private:
    // The Hermite polynomial through the newest k sloped points, at v.
    template <int k>
    double hermite(double v) const {
        double z[2 * k], q[2 * k], coef[2 * k];
        for (int i = 0; i < k; ++i) {
            z[2 * i] = z[2 * i + 1] = v_[i];
            q[2 * i] = q[2 * i + 1] = l_[i];
        }
        // The distinct differences of the points, inverted once.
        double inv[k][k] = {};
        for (int a = 0; a < k; ++a)
            for (int b = a + 1; b < k; ++b) inv[b][a] = -(inv[a][b] = 1.0 / (v_[a] - v_[b]));
        // After round j, q[i] is the divided difference over z[i - j .. i]
        // (over a repeated point: its slope).
        coef[0] = q[0];
        for (int j = 1; j < 2 * k; ++j) {
            for (int i = 2 * k - 1; i >= j; --i)
                q[i] = (j == 1 && i % 2 == 1) ? s_[i / 2] : (q[i] - q[i - 1]) * inv[i / 2][(i - j) / 2];
            coef[j] = q[j];
        }
        double p = coef[2 * k - 1];
        for (int j = 2 * k - 2; j >= 0; --j) p = p * (v - z[j]) + coef[j];
        return p;
    }

    void add(double v, double L, double slope, bool sloped) {
        if (held_ > 0 && v == v_[0]) return;  // the same point again (a shared end)
        for (int i = kHeld - 1; i > 0; --i)
            v_[i] = v_[i - 1], l_[i] = l_[i - 1], s_[i] = s_[i - 1], sloped_[i] = sloped_[i - 1];
        v_[0] = v, l_[0] = L, s_[0] = slope, sloped_[0] = sloped;
        held_ = held_ < kHeld ? held_ + 1 : kHeld;
    }

    double v_[kHeld] = {}, l_[kHeld] = {}, s_[kHeld] = {};  // newest first
    bool sloped_[kHeld] = {};
    int held_ = 0;
};

}  // namespace rcpack
