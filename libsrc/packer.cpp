#include "packer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>

namespace rcpack {

std::int64_t Packer::workspace_doubles(std::int64_t n) { return n + n / 4 + 16; }

Status Packer::init(double f, std::int64_t n, double* work) noexcept {
    f_ = f;
    cap_ = static_cast<std::size_t>(workspace_doubles(n));
    if (work) {
        a_ = work;
    } else {
        // Untouched pages are not resident: memory grows with use.
        a_ = static_cast<double*>(std::malloc(cap_ * sizeof(double)));
        if (!a_) return Status::out_of_memory;
        owned_ = true;
    }
    heap_ = 0;
    tail_ = head_ = cap_;
    return Status::ok;
}

Packer::~Packer() {
    if (owned_) std::free(a_);
}

// Moves the FIFO's live entries [tail_, head_) to the top of the array.
void Packer::compact() {
    const std::size_t live = head_ - tail_;
    std::memmove(a_ + cap_ - live, a_ + tail_, live * sizeof(double));
    tail_ = cap_ - live;
    head_ = cap_;
}

void Packer::add(const double* rods, std::int64_t count) {
    const double f = f_, f2 = 1.0 + 2.0 * f;
    std::int64_t k = 0;
    if (scale_ == 0.0 && count > 0) {
        // First rod: the line is L (1 + f) with one gap f L to its own image.
        // Rescale by a power of two so that sums cannot overflow.
        scale_ = std::ldexp(1.0, -std::ilogb(rods[0]));
        const double L = rods[0] * scale_;
        rods_.add(L);
        line_.add(L * (1.0 + f));
        a_[--tail_] = f * L;
        k = 1;
    }
    double* const a = a_;
    for (; k < count; ++k) {
        const double L = rods[k] * scale_;
        rods_.add(L);
        // The largest gap: FIFO front (an entry of -g means two gaps g) or heap top.
        double g;
        const double front = head_ > tail_ ? std::fabs(a[head_ - 1]) : -1.0;
        if (heap_ > 0 && a[0] > front) {
            g = a[0];
            std::pop_heap(a, a + heap_);
            --heap_;
        } else {
            g = front;
            double& e = a[head_ - 1];
            if (std::signbit(e)) e = g; else --head_;
        }
        const double side = f * L;
        const double need = L * f2;
        if (g >= need) {
            if (tail_ == heap_) compact();
            a[--tail_] = side;
            if (tail_ == heap_) compact();
            a[heap_++] = g - L - side;
            std::push_heap(a, a + heap_);
        } else {
            line_.add(need - g);
            if (tail_ == heap_) compact();
            a[--tail_] = -side;  // two gaps f L
        }
    }
}

Status pack_rods(std::int64_t n, const double* rods, double f, double& phi, double* work) noexcept {
    if (!std::isfinite(f) || !(f >= 0.0)) return Status::invalid_value;
    for (std::int64_t i = 0; i < n; ++i)
        if (!std::isfinite(rods[i]) || !(rods[i] >= 0.0)) return Status::bad_rod;
    for (std::int64_t i = 1; i < n; ++i)
        if (rods[i] > rods[i - 1]) return Status::unsorted_rods;
    if (!(rods[0] > 0.0)) return Status::zero_rods;
    Packer p;
    if (const Status s = p.init(f, n, work); s != Status::ok) return s;
    p.add(rods, n);
    phi = p.phi();
    return Status::ok;
}

}  // namespace rcpack
