// The rod packer of Farr & Groot (2009), ALGORITHM.md section 2: rods,
// longest first, each into the largest gap of a periodic line, with a gap of
// f times the shorter neighbour. Knows rods and f, nothing of distributions;
// stores gap sizes only (phi does not depend on positions).
#pragma once

#include <cstdint>
#include <queue>
#include <vector>

#include "status.hpp"
#include "summation.hpp"

namespace rcpack {

class Packer {
public:
    explicit Packer(double f) : f_(f) {}

    // Reserves room for the gaps of n rods (out_of_memory on failure).
    Status reserve(std::int64_t n) noexcept;

    // Places the next rod. Rods must be finite, >= 0, non-increasing, and the
    // first > 0 (callers check; pack_rods below does).
    void add(double L);

    // Sum of rod lengths over final line length.
    double phi() const { return rods_.value() / line_.value(); }

private:
    double f_;
    double scale_ = 0.0;  // power of two: rods are packed as L * scale_ (exact)
    NeumaierSum rods_;    // sum of scaled rod lengths
    NeumaierSum line_;    // scaled line length
    std::priority_queue<double> gaps_;  // max-heap of gap sizes
};

// Validates caller rods (bad_rod, unsorted_rods, zero_rods, invalid f) and
// packs them.
Status pack_rods(std::int64_t n, const double* rods, double f, double& phi) noexcept;

}  // namespace rcpack
