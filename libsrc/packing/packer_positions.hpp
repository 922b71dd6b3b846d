// SPDX-License-Identifier: MIT
// Rod positions of the RP packing (docs/algorithm.md section 2): where each rod
// sits on the final periodic line, ties between equal gaps broken towards the
// left-most gap.
//
// An implementation independent of packer.hpp. It keeps the identity of each
// gap (the rod on its left) and the left-to-right order of the rods on the
// line. Two structures, O(n) memory (about 40 bytes per rod):
//   - an order-maintenance list (Bender et al. 2002, "Two simplified
//     algorithms for maintaining order in a list"): every rod carries an
//     integer label increasing from left to right; inserting a rod right
//     after another relabels a small range when no label is free, so order
//     comparisons are O(1) and insertions amortised O(log n);
//   - a binary max-heap of gaps keyed by (size descending, label ascending):
//     its top is the largest gap and, among equal ones, the left-most.
// Relabelling keeps the relative order of labels, so the heap stays valid.
//
// Widening a gap shifts everything to its right. Positions are not stored
// during packing: at the end they follow from the final rod order and gap
// sizes, by one compensated left-to-right sum starting with rod 0 at 0.
#pragma once

#include <cstdint>
#include <vector>

#include "common/status.hpp"

namespace rcpack {

// Order-maintenance list over the indices 0..n-1 (Bender et al. 2002,
// algorithm 1). Index 0 is the head and stays first; labels live in
// [0, 2^62) and label(a) < label(b) iff a comes before b. Used by
// pack_positions; public for white-box tests.
class OrderList {
public:
    using Index = std::int64_t;
    static constexpr Index kNone = -1;

    // Room for n indices (may throw std::bad_alloc); the list holds only 0.
    explicit OrderList(Index n)
        : label_(static_cast<std::size_t>(n), 0), next_(static_cast<std::size_t>(n), kNone),
          prev_(static_cast<std::size_t>(n), kNone) {}

    std::uint64_t label(Index a) const { return label_[static_cast<std::size_t>(a)]; }
    Index next(Index a) const { return next_[static_cast<std::size_t>(a)]; }
    Index prev(Index a) const { return prev_[static_cast<std::size_t>(a)]; }

    // Links b (not yet in the list) immediately after a, and labels it.
    // Amortised O(log n); may relabel others, always keeping their order.
    void insert_after(Index a, Index b);

private:
    static constexpr int kBits = 62;
    static constexpr std::uint64_t kUniverse = std::uint64_t(1) << kBits;
    // Density threshold T of the algorithm (1 < T < 2): after relabelling, a
    // range of 2^i labels holds at most (2/T)^i indices.
    static constexpr double kT = 1.3;

    void set_next(Index a, Index v) { next_[static_cast<std::size_t>(a)] = v; }
    void set_prev(Index a, Index v) { prev_[static_cast<std::size_t>(a)] = v; }
    void relabel_around(Index a, Index b);

    std::vector<std::uint64_t> label_;
    std::vector<Index> next_, prev_;
};

// Validates like pack_rods (invalid_value for f, bad_rod, unsorted_rods,
// zero_rods; out_of_memory) and, on success only, writes left_ends[0..n-1]
// (the left end of rods[i] on [0, line_length), rods[0] at 0), line_length
// and phi = sum(rods) / line_length. out_of_range if the line length is not
// a finite double in the caller's units (phi alone would be: see pack_rods).
// n must be in 1..kMaxRods and the pointers non-null (the C layer checks).
Status pack_positions(std::int64_t n, const double* rods, double f, double* left_ends,
                      double& line_length, double& phi) noexcept;

}  // namespace rcpack
