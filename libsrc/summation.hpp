// Compensated (Neumaier) summation: the running sum of n terms is exact to a
// few ulps independently of n, so line lengths stay accurate at n = 1e9.
#pragma once

#include <cmath>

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

}  // namespace rcpack
