// Starting points for quantile solves along a sequence (rods, table nodes):
// the polynomial through the last few solved points (v, L), with v = s^(1/4)
// (QuantileTable::v_of), in which L is smooth down to the tail; Neville's
// scheme. Close enough, the solver ends after one evaluation (quantile.hpp).
#pragma once

#include <algorithm>

namespace rcpack {

class QuantileGuess {
public:
    static constexpr int kHeld = 6;

    // fallback: returned while nothing is held; with one point, the line
    // through it with the slope given with it.
    double at(double v, double fallback) const {
        if (held_ == 0) return fallback;
        if (held_ == 1) return l_[0] + slope_ * (v - v_[0]);
        double p[kHeld];
        std::copy(l_, l_ + held_, p);
        for (int k = 1; k < held_; ++k)
            for (int i = 0; i + k < held_; ++i)
                p[i] = ((v - v_[i + k]) * p[i] - (v - v_[i]) * p[i + 1]) / (v_[i] - v_[i + k]);
        return p[0];
    }
    // slope: dL/dv at the point (used while it is the only one).
    void remember(double v, double L, double slope = 0.0) {
        if (held_ > 0 && v == v_[0]) return;  // the same point again (a shared end)
        slope_ = slope;
        std::copy_backward(v_, v_ + kHeld - 1, v_ + kHeld);
        std::copy_backward(l_, l_ + kHeld - 1, l_ + kHeld);
        v_[0] = v, l_[0] = L;
        held_ = held_ < kHeld ? held_ + 1 : kHeld;
    }
    void forget() { held_ = 0; }

private:
    double v_[kHeld] = {}, l_[kHeld] = {};  // newest first
    double slope_ = 0.0;
    int held_ = 0;
};

}  // namespace rcpack
