#include "packer.hpp"

#include <cmath>
#include <new>
#include <stdexcept>
#include <utility>

namespace rcpack {

Status Packer::reserve(std::int64_t n) noexcept {
    try {
        std::vector<double> v;
        v.reserve(static_cast<std::size_t>(n));
        gaps_ = std::priority_queue<double>(std::less<double>(), std::move(v));
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    } catch (const std::length_error&) {
        return Status::out_of_memory;
    }
    return Status::ok;
}

void Packer::add(double L) {
    if (scale_ == 0.0) {
        // First rod: the line is L (1 + f) with one gap f L to its own image.
        // Rescale by a power of two so that sums cannot overflow.
        scale_ = std::ldexp(1.0, -std::ilogb(L));
        L *= scale_;
        rods_.add(L);
        line_.add(L * (1.0 + f_));
        gaps_.push(f_ * L);
        return;
    }
    L *= scale_;
    rods_.add(L);
    const double g = gaps_.top();
    gaps_.pop();
    const double need = L * (1.0 + 2.0 * f_);
    const double side = f_ * L;
    if (g >= need) {
        gaps_.push(side);
        gaps_.push(g - L - side);
    } else {
        line_.add(need - g);
        gaps_.push(side);
        gaps_.push(side);
    }
}

Status pack_rods(std::int64_t n, const double* rods, double f, double& phi) noexcept {
    if (!std::isfinite(f) || !(f >= 0.0)) return Status::invalid_value;
    for (std::int64_t i = 0; i < n; ++i)
        if (!std::isfinite(rods[i]) || !(rods[i] >= 0.0)) return Status::bad_rod;
    for (std::int64_t i = 1; i < n; ++i)
        if (rods[i] > rods[i - 1]) return Status::unsorted_rods;
    if (!(rods[0] > 0.0)) return Status::zero_rods;
    Packer p(f);
    if (const Status s = p.reserve(n); s != Status::ok) return s;
    for (std::int64_t i = 0; i < n; ++i) p.add(rods[i]);
    phi = p.phi();
    return Status::ok;
}

}  // namespace rcpack
