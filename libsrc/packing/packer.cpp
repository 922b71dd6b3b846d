// SPDX-License-Identifier: MIT
#include "packing/packer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace rcpack {

// Where the radix heap starts, its chunks leave a quarter of the FIFO's
// slack n/8 (which grows faster with n than the chunks' links).
static_assert(Packer::workspace_doubles(Packer::kRadixMinRods) - (Packer::kRadixMinRods / 2 + 2) -
                      RadixGaps::overhead_doubles(Packer::kRadixMinRods / 2 + 2) >=
                  Packer::kRadixMinRods / 8 / 4,
              "the radix heap's chunks fit in the workspace with room for the FIFO");

Status Packer::init(double f, std::int64_t n, double* work) noexcept {
    f_ = f;
    n_ = n;
    placed_ = live_ = 0;
    cap_ = static_cast<std::size_t>(workspace_doubles(n));
    heap_ = 0;
    tail_ = head_ = cap_;
    if (const Status s = allocate(work); s != Status::ok) return s;
    // The radix heap orders gaps >= 0 only. A remainder g - L - f L of a rod
    // that fits (g >= L (1 + 2 f) as rounded) is >= 0 for f = 0, and for
    // f >= 2^-40, where f L exceeds the rounding of that test by far; a
    // smaller f leaves the remainders to the binary heap.
    radix_ = n >= kRadixMinRods && (f == 0.0 || f >= 0x1p-40);
    if (radix_) radix_gaps_.init(a_);
    return Status::ok;
}

Status Packer::allocate(double* work) noexcept {
    if (work) {
        a_ = work;
        return Status::ok;
    }
    // Untouched pages are not resident: memory grows with use. Large arrays
    // are mapped directly and asked for transparent huge pages: a page fault
    // per 4 KiB costs more than the packing itself in virtual machines.
    bytes_ = cap_ * sizeof(double);
#ifdef __linux__
    if (bytes_ >= kHugeBytes) {
        void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) return Status::out_of_memory;
        madvise(p, bytes_, MADV_HUGEPAGE);
        a_ = static_cast<double*>(p);
        owned_ = Owner::mapped;
        return Status::ok;
    }
#endif
    a_ = static_cast<double*>(std::malloc(bytes_));
    if (!a_) return Status::out_of_memory;
    owned_ = Owner::malloced;
    return Status::ok;
}

Packer::~Packer() {
    if (owned_ == Owner::malloced) std::free(a_);
#ifdef __linux__
    if (owned_ == Owner::mapped) munmap(a_, bytes_);
#endif
}

// Moves the FIFO's live entries [tail_, head_) to the top of the array.
void Packer::compact() {
    const std::size_t live = head_ - tail_;
    std::memmove(a_ + cap_ - live, a_ + tail_, live * sizeof(double));
    tail_ = cap_ - live;
    head_ = cap_;
}

// The heap's root becomes v <= the old root, sifted down (one pass instead of
// a pop and a push, whose sift-down always runs to the bottom).
void Packer::replace_top(double v) {
    double* const a = a_;
    const std::size_t n = heap_;
    std::size_t i = 0;
    for (;;) {
        std::size_t c = 2 * i + 1;
        if (c >= n) break;
        if (c + 1 < n && a[c + 1] > a[c]) ++c;
        if (!(a[c] > v)) break;
        a[i] = a[c];
        i = c;
    }
    a[i] = v;
}

void Packer::add(const double* rods, std::int64_t count) {
    // Rod lengths are summed per block of 256 (pairwise), blocks with
    // Neumaier compensation: accurate to a few ulps at any n.
    constexpr std::int64_t kBlock = 256;
    for (std::int64_t b = 0; b < count; b += kBlock) {
        const std::int64_t m = count - b < kBlock ? count - b : kBlock;
        if (radix_) place<true>(rods + b, m); else place<false>(rods + b, m);
        rods_.add_block(buf_, m);
    }
}

template <bool kRadix>
void Packer::place(const double* rods, std::int64_t count) {
    const double f = f_, f2 = 1.0 + 2.0 * f;
    std::int64_t k = 0;
    if (scale_ == 0.0 && count > 0) {
        // First rod: the line is L (1 + f) with one gap f L to its own image.
        // Rescale by a power of two so that sums cannot overflow.
        // (Exponent clamped so that the scale stays finite for a subnormal
        // first rod, which it then makes normal: found by fuzzing.)
        scale_ = std::ldexp(1.0, -std::max(std::ilogb(rods[0]), -1022));
        const double L = rods[0] * scale_;
        buf_[0] = L;
        line_.add(L * (1.0 + f));
        a_[--tail_] = f * L;
        live_ = 1;
        placed_ = 1;
        k = 1;
    }
    double* const a = a_;
    // The bottom part of the array (heap or chunks) may grow to `need`
    // doubles: the FIFO moves up if it is in the way (the workspace bound
    // guarantees room then).
    auto room = [this](std::size_t need) {
        if (need > tail_) compact();
    };
    auto bottom = [this] { return kRadix ? radix_gaps_.end() : heap_; };
    for (; k < count; ++k) {
        const double L = rods[k] * scale_;
        buf_[k] = L;
        // The largest gap: FIFO front (an entry of -g means two gaps g) or heap top.
        double g;
        const double front = head_ > tail_ ? std::fabs(a[head_ - 1]) : -1.0;
        bool from_heap;
        if constexpr (kRadix) {
            from_heap = radix_gaps_.top() > front;  // (-1 when empty)
        } else {
            from_heap = heap_ > 0 && a[0] > front;
        }
        if (from_heap) {
            // Binary heap: left at the root, replaced by the remainder or
            // popped below. Radix heap: taken now.
            if constexpr (kRadix) {
                g = radix_gaps_.top();
                radix_gaps_.pop(room);
            } else {
                g = a[0];
            }
        } else {
            g = front;
            double& e = a[head_ - 1];  // a pair leaves one gap g; a single goes
            head_ -= !std::signbit(e);
            e = g;
        }
        --live_;
        // Side gaps f L are the smallest gaps there are. Once the gaps held
        // outnumber the rods still to come, such a gap can never be the
        // largest (or ties one that is held), so it is not stored: this
        // keeps at most n/2 + 2 gaps and phi unchanged to the last bit.
        const std::int64_t to_come = n_ - ++placed_;
        const double side = f * L;
        const double need = L * f2;
        int sides;
        if (g >= need) {
            const double rest = g - L - side;
            if constexpr (kRadix) {
                radix_gaps_.push(rest, room);
            } else if (from_heap) {
                replace_top(rest);  // usually sinks a level or two: L << g
            } else {
                if (tail_ == heap_) compact();
                a[heap_++] = rest;
                std::push_heap(a, a + heap_);
            }
            ++live_;
            sides = 1;
        } else {
            if constexpr (!kRadix) {
                if (from_heap) {
                    std::pop_heap(a, a + heap_);
                    --heap_;
                }
            }
            line_.add(need - g);
            sides = 2;
        }
        const std::int64_t room_left = to_come - live_;
        if (room_left <= 0) continue;
        if (sides > room_left) sides = 1;
        if (tail_ == bottom()) compact();
        a[--tail_] = sides == 2 ? -side : side;  // -g: two gaps g
        live_ += sides;
    }
}

Status validate_rods(std::int64_t n, const double* rods, double f) noexcept {
    if (n < 1) return Status::n_out_of_range;
    if (!std::isfinite(f) || !(f >= 0.0)) return Status::invalid_value;
    for (std::int64_t i = 0; i < n; ++i)
        if (!std::isfinite(rods[i]) || !(rods[i] >= 0.0)) return Status::bad_rod;
    for (std::int64_t i = 1; i < n; ++i)
        if (rods[i] > rods[i - 1]) return Status::unsorted_rods;
    if (!(rods[0] > 0.0)) return Status::zero_rods;
    return Status::ok;
}

Status pack_rods(std::int64_t n, const double* rods, double f, double& phi, double* work) noexcept {
    if (const Status s = validate_rods(n, rods, f); s != Status::ok) return s;
    Packer p;
    if (const Status s = p.init(f, n, work); s != Status::ok) return s;
    p.add(rods, n);
    // A huge f can overflow the line length (found by fuzzing): a range
    // status, never a NaN or 0 with status ok.
    // phi <= 1 exactly; with f = 0 the two sums may round 1 ulp apart.
    const double result = p.phi();
    if (!(std::isfinite(result) && result > 0.0)) return Status::out_of_range;
    phi = std::min(result, 1.0);
    return Status::ok;
}

}  // namespace rcpack
