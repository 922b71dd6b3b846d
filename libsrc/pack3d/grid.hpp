// SPDX-License-Identifier: MIT
// Spatial search among balls of very different sizes in a periodic cube:
// balls sorted into levels by radius (level k holds radii in
// (rmax / 2^(k+1), rmax / 2^k], the last level everything smaller), each
// level a cell grid of its own with cells at least one of its diameters
// wide (and no more cells than about twice its balls). A query with reach R
// visits, level by level, the cells within R + that level's largest radius,
// so small balls do not scan the large balls' cells at the small balls'
// resolution, nor the reverse. Used for random sequential addition, the
// neighbour lists and the contact analysis. Correct for any size ratio;
// the cost of a query grows with (R / cell)^3 for a large ball querying a
// level of small ones, which is the volume it covers.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace rcpack::pack3d {

class LevelGrid {
public:
    static constexpr int kMaxLevels = 10;

    // Levels for n balls of radii reach[i] > 0 in a box of side L, all cells
    // empty. May throw std::bad_alloc.
    void setup(double box, const double* reach, std::int32_t n);
    // Adds ball i with centre c in [0, L)^3 (its level that of the setup's
    // radius; reach, if given, its radius now, which raises the level's
    // largest radius if need be).
    void insert(std::int32_t i, const double* c, double reach = 0.0);
    // Takes ball i out (it must be in).
    void remove(std::int32_t i);
    // Calls f(j) for every inserted ball j whose centre may be within
    // reach + reach_j of c (a superset: the caller tests the distance).
    template <class F>
    void query(const double* c, double reach, F&& f) const;
    std::size_t bytes() const;

private:
    struct Level {
        double rmax = 0.0;
        std::int32_t m = 1;  // cells per side
        double inv_h = 0.0;  // m / L
        std::int32_t count = 0;
        std::vector<std::int32_t> head;
    };
    Level levels_[kMaxLevels];
    std::vector<std::int32_t> next_, cell_;
    std::vector<std::uint8_t> level_of_;
    double box_ = 0.0;
};

template <class F>
void LevelGrid::query(const double* c, double reach, F&& f) const {
    for (const Level& lv : levels_) {
        if (lv.count == 0) continue;
        const std::int32_t m = lv.m;
        const double R = reach + lv.rmax;
        std::int32_t lo[3], cnt[3];
        for (int d = 0; d < 3; ++d) {
            const std::int32_t a = static_cast<std::int32_t>(std::floor((c[d] - R) * lv.inv_h));
            const std::int32_t b = static_cast<std::int32_t>(std::floor((c[d] + R) * lv.inv_h));
            if (b - a + 1 >= m) {
                lo[d] = 0;
                cnt[d] = m;
            } else {
                lo[d] = ((a % m) + m) % m;
                cnt[d] = b - a + 1;
            }
        }
        for (std::int32_t x = 0, ix = lo[0]; x < cnt[0]; ++x, ix = ix + 1 == m ? 0 : ix + 1)
            for (std::int32_t y = 0, iy = lo[1]; y < cnt[1]; ++y, iy = iy + 1 == m ? 0 : iy + 1)
                for (std::int32_t z = 0, iz = lo[2]; z < cnt[2]; ++z, iz = iz + 1 == m ? 0 : iz + 1)
                    for (std::int32_t j = lv.head[(static_cast<std::size_t>(ix) * m + iy) * m + iz]; j >= 0;
                         j = next_[j])
                        f(j);
    }
}

}  // namespace rcpack::pack3d
