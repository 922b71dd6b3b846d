// SPDX-License-Identifier: MIT
#include "pack3d/grid.hpp"

#include <algorithm>

namespace rcpack::pack3d {

void LevelGrid::setup(double box, const double* reach, std::int32_t n) {
    box_ = box;
    double rmax = 0.0;
    for (std::int32_t i = 0; i < n; ++i) rmax = std::max(rmax, reach[i]);
    next_.assign(static_cast<std::size_t>(n), -1);
    cell_.assign(static_cast<std::size_t>(n), 0);
    level_of_.resize(static_cast<std::size_t>(n));
    for (Level& lv : levels_) {
        lv.rmax = 0.0;
        lv.count = 0;
    }
    for (std::int32_t i = 0; i < n; ++i) {
        int k = 0;
        double edge = 0.5 * rmax;
        while (k < kMaxLevels - 1 && reach[i] <= edge) {
            ++k;
            edge *= 0.5;
        }
        level_of_[i] = static_cast<std::uint8_t>(k);
        levels_[k].rmax = std::max(levels_[k].rmax, reach[i]);
        ++levels_[k].count;
    }
    for (Level& lv : levels_) {
        if (lv.count == 0) {
            lv.head.clear();
            continue;
        }
        const double by_size = std::floor(box / (2.0 * lv.rmax));
        const double by_count = std::floor(std::cbrt(2.0 * lv.count));
        lv.m = static_cast<std::int32_t>(std::max(1.0, std::min(by_size, std::max(1.0, by_count))));
        lv.inv_h = lv.m / box;
        lv.head.assign(static_cast<std::size_t>(lv.m) * lv.m * lv.m, -1);
    }
}

void LevelGrid::insert(std::int32_t i, const double* c, double reach) {
    Level& lv = levels_[level_of_[i]];
    if (reach > lv.rmax) lv.rmax = reach;
    std::int32_t idx[3];
    for (int d = 0; d < 3; ++d) {
        std::int32_t k = static_cast<std::int32_t>(c[d] * lv.inv_h);
        idx[d] = k < 0 ? 0 : (k >= lv.m ? lv.m - 1 : k);
    }
    const std::int32_t cell = (idx[0] * lv.m + idx[1]) * lv.m + idx[2];
    cell_[i] = cell;
    next_[i] = lv.head[cell];
    lv.head[cell] = i;
}

void LevelGrid::remove(std::int32_t i) {
    Level& lv = levels_[level_of_[i]];
    std::int32_t* p = &lv.head[cell_[i]];
    while (*p != i) p = &next_[*p];
    *p = next_[i];
    next_[i] = -1;
}

std::size_t LevelGrid::bytes() const {
    std::size_t b = (next_.capacity() + cell_.capacity()) * 4 + level_of_.capacity();
    for (const Level& lv : levels_) b += lv.head.capacity() * 4;
    return b;
}

}  // namespace rcpack::pack3d
