// SPDX-License-Identifier: MIT
// Compensated (Neumaier) summation: the running sum of n terms is exact to a
// few ulps independently of n, so line lengths stay accurate at n = 1e9.
#pragma once

#include <cmath>
#include <cstdint>

namespace rcpack {

class NeumaierSum {
public:
    void add(double x) {
        const double t = sum_ + x;
        if (std::fabs(sum_) >= std::fabs(x))
            comp_ += (sum_ - t) + x;
        else
            comp_ += (x - t) + sum_;
        sum_ = t;
    }
    double value() const { return sum_ + comp_; }

private:
    double sum_ = 0.0;
    double comp_ = 0.0;
};

// Pairwise sum: the error grows like log2(n) ulps, not n.
inline double pairwise_sum(const double* x, std::int64_t n) {
    if (n <= 8) {
        double s = 0.0;
        for (std::int64_t i = 0; i < n; ++i) s += x[i];
        return s;
    }
    const std::int64_t h = n / 2;
    return pairwise_sum(x, h) + pairwise_sum(x + h, n - h);
}

// Sum of many terms fed in blocks: pairwise within a block, Neumaier across
// blocks. Relative error a few ulps (log2 of the block size) at any count.
class BlockSum {
public:
    void add_block(const double* x, std::int64_t n) { total_.add(pairwise_sum(x, n)); }
    double value() const { return total_.value(); }

private:
    NeumaierSum total_;
};

}  // namespace rcpack
