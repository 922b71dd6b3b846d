// SPDX-License-Identifier: MIT
// The rod packer of Farr & Groot (2009), docs/algorithm.md section 2: rods,
// longest first, each into the largest gap of a periodic line, with a gap of
// f times the shorter neighbour. Knows rods and f, nothing of distributions;
// stores gap sizes only (phi does not depend on positions).
//
// Gap structure (linear time in practice, one array of about 0.63 n doubles,
// and 2.1 MB more from kRadixMinRods rods on):
//   - every rod L makes one or two "side" gaps f L; rods arrive in
//     non-increasing order, so side gaps form a sorted FIFO. A pair of equal
//     side gaps (a widening) is one entry, marked by its sign bit.
//   - a rod that fits leaves a remainder g - L - f L, kept in a binary
//     max-heap (remainders are not monotone), or from kRadixMinRods rods on
//     in a radix heap (radix_gaps.hpp), which needs no more than that the
//     largest gap never grows.
//   - the largest gap is the larger of the FIFO front and the heap top, and
//     never grows, so the whole structure is a monotone priority queue.
//   - only gaps that can still be the largest are kept: at most n/2 + 2.
// Heap (or the radix heap's chunks) at the bottom of the array growing up,
// FIFO at the top growing down; when they meet, the FIFO's live part is
// moved back to the top.
#pragma once

#include <cstddef>
#include <cstdint>

#include "packing/radix_gaps.hpp"
#include "common/status.hpp"
#include "packing/summation.hpp"

namespace rcpack {

class Packer {
public:
    // From this many rods on, remainders go to the radix heap.
    // (Below, the binary heap is mostly in cache.)
    static constexpr std::int64_t kRadixMinRods = std::int64_t(1) << 20;

    // Doubles of workspace needed for n rods. At most n/2 + 2 gaps are held
    // (see place), in as many entries; n/8 more keeps the FIFO's compactions
    // rare, and from kRadixMinRods rods on also holds the radix heap's
    // links; its partly filled chunks come on top (RadixGaps::kFixedDoubles,
    // 2.1 MB).
    static constexpr std::int64_t workspace_doubles(std::int64_t n) {
        return n / 2 + n / 8 + 18 + (n >= kRadixMinRods ? RadixGaps::kFixedDoubles : 0);
    }

    // Uses caller memory (at least workspace_doubles(n) doubles, suitably
    // aligned), or allocates it if work is null (out_of_memory on failure).
    Status init(double f, std::int64_t n, double* work = nullptr) noexcept;
    ~Packer();
    Packer() = default;
    Packer(const Packer&) = delete;
    Packer& operator=(const Packer&) = delete;

    // Places the next rods. Rods must be finite, >= 0, non-increasing, the
    // first > 0, and no more than n in all (callers check; pack_rods does).
    void add(const double* rods, std::int64_t count);

    // Sum of rod lengths over final line length.
    double phi() const { return rods_.value() / line_.value(); }

private:
    Status allocate(double* work) noexcept;  // a_: work, or owned memory of cap_ doubles
    void compact();
    void replace_top(double v);
    template <bool kRadix>
    void place(const double* rods, std::int64_t count);  // count <= 256; scaled rods to buf_
    double buf_[256];

    double f_ = 0.0;
    double scale_ = 0.0;  // power of two: rods are packed as L * scale_ (exact)
    BlockSum rods_;       // sum of scaled rod lengths
    NeumaierSum line_;    // scaled line length
    double* a_ = nullptr;  // the array: heap [0, heap_), FIFO [tail_, head_)
    enum class Owner { caller, malloced, mapped } owned_ = Owner::caller;
    static constexpr std::size_t kHugeBytes = std::size_t(2) << 20;
    std::size_t bytes_ = 0;
    std::size_t cap_ = 0, heap_ = 0, tail_ = 0, head_ = 0;
    std::int64_t n_ = 0, placed_ = 0, live_ = 0;  // rods in all, rods placed, gaps held
    bool radix_ = false;
    RadixGaps radix_gaps_;  // remainders when radix_ (else the binary heap [0, heap_))
};

// Checks caller rods as every packing entry point does: n >= 1
// (n_out_of_range), f finite and >= 0 (invalid_value), rods finite and >= 0
// (bad_rod), non-increasing (unsorted_rods), not all zero (zero_rods).
Status validate_rods(std::int64_t n, const double* rods, double f) noexcept;

// validate_rods, then packs them; work as in Packer::init.
Status pack_rods(std::int64_t n, const double* rods, double f, double& phi, double* work = nullptr) noexcept;

}  // namespace rcpack
