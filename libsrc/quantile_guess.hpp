// Starting points for quantile solves along a sequence (rods, table nodes):
// the polynomial through the last few solved points (x, y), Neville's scheme,
// or with one point the line with its slope. Table nodes use x = v = s^(1/4)
// (QuantileTable::v_of) and y = L, in which L is smooth down to the tail;
// rods of exact pieces x = ln v, y = ln L. Close enough, the solver ends
// after one evaluation (quantile.hpp).
#pragma once

#include <algorithm>

namespace rcpack {

class QuantileGuess {
public:
    static constexpr int kHeld = 5;

    // fallback: returned while nothing is held; with one point, the line
    // through it with the slope given with it.
    double at(double v, double fallback) const {
        if (held_ == 0) return fallback;
        if (held_ == 1) return l_[0] + slope_ * (v - v_[0]);
        double p[kHeld];
        std::copy(l_, l_ + held_, p);
        for (int k = 1; k < held_; ++k)
            for (int i = 0; i + k < held_; ++i)
                p[i] = ((v - v_[i + k]) * p[i] - (v - v_[i]) * p[i + 1]) * inv_[i][k];
        return p[0];
    }
    // slope: dy/dx at the point (used while it is the only one).
    void remember(double v, double L, double slope = 0.0) {
        if (held_ > 0 && v == v_[0]) return;  // the same point again (a shared end)
        slope_ = slope;
        std::copy_backward(v_, v_ + kHeld - 1, v_ + kHeld);
        std::copy_backward(l_, l_ + kHeld - 1, l_ + kHeld);
        for (int i = kHeld - 1; i > 0; --i) std::copy(inv_[i - 1], inv_[i - 1] + kHeld, inv_[i]);
        v_[0] = v, l_[0] = L;
        held_ = held_ < kHeld ? held_ + 1 : kHeld;
        // 1 / (v_0 - v_k): the new point's Neville denominators, once.
        for (int k = 1; k < held_; ++k) inv_[0][k] = 1.0 / (v_[0] - v_[k]);
    }
    void forget() { held_ = 0; }

private:
    double v_[kHeld] = {}, l_[kHeld] = {};  // newest first
    double inv_[kHeld][kHeld] = {};          // inv_[i][k] = 1 / (v_i - v_(i+k))
    double slope_ = 0.0;
    int held_ = 0;
};

}  // namespace rcpack
