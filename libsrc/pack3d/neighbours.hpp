// SPDX-License-Identifier: MIT
// Per-sphere neighbour lists by bounding spheres (after Donev, Torquato &
// Stillinger's event-driven codes). At a build every sphere i gets a
// bounding sphere: centre c_i (its position then) and radius
// rho_i = r_i + s_i, the skin s_i allowing for motion and growth. i and j
// are neighbours when their bounding spheres overlap, |c_i - c_j| < rho_i +
// rho_j; two spheres that are not neighbours cannot touch while each stays
// inside its bounding sphere, so a sphere need only be checked against its
// list until one sphere reaches the edge of its bounding sphere (an event
// of the calendar), when the lists are built again. Lists are symmetric
// and stored compressed (one array of indices, one of offsets), so a large
// sphere among many small ones holds as many entries as it has
// neighbours, and a small sphere few.
#pragma once

#include <cstdint>
#include <vector>

#include "pack3d/grid.hpp"

namespace rcpack::pack3d {

class NeighbourLists {
public:
    // centres: 3n coordinates in [0, L); rho: n bounding radii, each at most
    // L/4 (so that overlapping bounding spheres are nearest images of each
    // other). May throw std::bad_alloc.
    // Leaves room in each list for a third more entries and 4 (for the
    // updates below), and the grid holding every sphere.
    void build(std::int32_t n, double box, const double* centres, const double* rho, LevelGrid& grid);
    const std::int32_t* begin(std::int32_t i) const { return list_.data() + start_[i]; }
    const std::int32_t* end(std::int32_t i) const { return list_.data() + start_[i] + len_[i]; }
    // Each list holds its entries j > i first: [begin, upper_end) are those,
    // so that a pass over every pair once reads no entry it skips.
    const std::int32_t* upper_end(std::int32_t i) const { return list_.data() + start_[i] + up_[i]; }
    // One sphere's update (Donev's transfer: its bounding sphere renewed,
    // the others kept): i out of the lists of its neighbours and its own
    // list emptied; then add(i, j) for each new neighbour, which also puts i
    // in j's list. add returns false when a list is full (the caller then
    // builds every list again).
    void detach(std::int32_t i);
    bool add(std::int32_t i, std::int32_t j);
    std::int64_t entries() const {
        std::int64_t e = 0;
        for (const std::int32_t l : len_) e += l;
        return e;
    }
    std::size_t bytes() const {
        return start_.capacity() * 8 + (len_.capacity() + up_.capacity() + list_.capacity() + scratch_.capacity()) * 4;
    }

private:
    std::vector<std::int64_t> start_;  // n + 1 offsets: capacity of i = start_[i + 1] - start_[i]
    std::vector<std::int32_t> len_, up_;  // entries, and entries j > i (at the front)
    void insert(std::int32_t i, std::int32_t j);  // j into i's list (room checked)
    std::vector<std::int32_t> list_, scratch_;
};

}  // namespace rcpack::pack3d
