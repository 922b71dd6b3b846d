// SPDX-License-Identifier: MIT
#include "pack3d/neighbours.hpp"

#include <algorithm>

#include "pack3d/kinematics.hpp"

namespace rcpack::pack3d {

void NeighbourLists::build(std::int32_t n, double box, const double* centres, const double* rho, LevelGrid& grid) {
    grid.setup(box, rho, n);
    for (std::int32_t i = 0; i < n; ++i) grid.insert(i, centres + 3 * i);
    start_.resize(static_cast<std::size_t>(n) + 1);
    len_.resize(static_cast<std::size_t>(n));
    up_.resize(static_cast<std::size_t>(n));
    scratch_.clear();
    const double inv = 1.0 / box;
    // The lists packed in scratch_ (start_ their offsets), then spread out with room.
    for (std::int32_t i = 0; i < n; ++i) {
        start_[i] = static_cast<std::int64_t>(scratch_.size());
        const double* ci = centres + 3 * i;
        grid.query(ci, rho[i], [&](std::int32_t j) {
            if (j == i) return;
            const double* cj = centres + 3 * j;
            const double dx = min_image(cj[0] - ci[0], box, inv);
            const double dy = min_image(cj[1] - ci[1], box, inv);
            const double dz = min_image(cj[2] - ci[2], box, inv);
            const double reach = rho[i] + rho[j];
            // A margin of 1e-9 against rounding: a listed pair too many is harmless.
            if (dx * dx + dy * dy + dz * dz < reach * reach * (1.0 + 1e-9)) scratch_.push_back(j);
        });
    }
    start_[n] = static_cast<std::int64_t>(scratch_.size());
    std::int64_t total = 0;
    for (std::int32_t i = 0; i < n; ++i) {
        const std::int64_t len = start_[i + 1] - start_[i];
        len_[i] = static_cast<std::int32_t>(len);
        total += len + len / 3 + 4;
    }
    list_.resize(static_cast<std::size_t>(total));
    std::int64_t at = total;
    for (std::int32_t i = n - 1; i >= 0; --i) {
        const std::int64_t len = len_[i];
        at -= len + len / 3 + 4;
        // The entries j > i first, then the others, each in the order found.
        std::int64_t k = at;
        for (std::int64_t m = start_[i]; m < start_[i] + len; ++m)
            if (scratch_[m] > i) list_[k++] = scratch_[m];
        up_[i] = static_cast<std::int32_t>(k - at);
        for (std::int64_t m = start_[i]; m < start_[i] + len; ++m)
            if (scratch_[m] < i) list_[k++] = scratch_[m];
        start_[i] = at;
    }
    start_[n] = total;
}

void NeighbourLists::detach(std::int32_t i) {
    for (std::int64_t k = start_[i], e = start_[i] + len_[i]; k < e; ++k) {
        const std::int32_t j = list_[k];
        std::int32_t* b = list_.data() + start_[j];
        std::int32_t& lj = len_[j];
        std::int32_t& uj = up_[j];
        if (i > j) {  // in j's front part: its last entry fills the hole, the list's last fills that
            for (std::int32_t m = 0; m < uj; ++m)
                if (b[m] == i) {
                    b[m] = b[uj - 1];
                    b[uj - 1] = b[lj - 1];
                    --uj;
                    --lj;
                    break;
                }
        } else {
            for (std::int32_t m = uj; m < lj; ++m)
                if (b[m] == i) {
                    b[m] = b[--lj];
                    break;
                }
        }
    }
    len_[i] = 0;
    up_[i] = 0;
}

void NeighbourLists::insert(std::int32_t i, std::int32_t j) {
    std::int32_t* b = list_.data() + start_[i];
    if (j > i) {  // into the front part: its first following entry moves to the end
        b[len_[i]] = b[up_[i]];
        b[up_[i]++] = j;
    } else {
        b[len_[i]] = j;
    }
    ++len_[i];
}

bool NeighbourLists::add(std::int32_t i, std::int32_t j) {
    if (start_[i] + len_[i] >= start_[i + 1] || start_[j] + len_[j] >= start_[j + 1]) return false;
    insert(i, j);
    insert(j, i);
    return true;
}

}  // namespace rcpack::pack3d
