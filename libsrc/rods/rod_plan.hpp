// SPDX-License-Identifier: MIT
// What a distribution keeps between calls: for each n asked (the last few),
// its rod CDF and a rod generator that has produced nothing yet, with its
// quantile tables, so that phi (or the rods) of the same distribution at the
// same n again costs the rods and the packing, not the tables. The same n
// gives the same plan, fresh or kept: results are bit for bit those of a
// fresh call. Thread-safe: plans are immutable once made and shared; the
// cache's list is guarded by a mutex, held only to look up or insert (a plan
// is built outside it; two threads may build the same one, and one is kept).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>

#include "distribution/distribution.hpp"
#include "rods/rod_cdf.hpp"
#include "rods/rod_generator.hpp"
#include "common/status.hpp"

namespace rcpack {

struct RodPlan {
    std::int64_t n = 0;
    RodCdf cdf;
    RodGenerator start;  // copy it to generate (refers to cdf: a plan does not move)

    // The plan of d at n (1 <= n <= kMaxRods), made now.
    static Status make(const Distribution& d, std::int64_t n, std::shared_ptr<const RodPlan>& out) noexcept;
};

class PlanCache {
public:
    static constexpr int kPlans = 16;  // a convergence ladder's rungs fit

    // The plan of d at n: kept (cache may be null: none is kept) or made.
    // d must be the distribution the cache belongs to, unchanged since the
    // last clear().
    static Status plan(PlanCache* cache, const Distribution& d, std::int64_t n,
                       std::shared_ptr<const RodPlan>& out) noexcept;

    void clear() noexcept;  // the distribution changed

    PlanCache() = default;
    PlanCache(const PlanCache&) = delete;
    PlanCache& operator=(const PlanCache&) = delete;

private:
    std::mutex mutex_;
    std::shared_ptr<const RodPlan> plans_[kPlans];  // most recently used first
};

}  // namespace rcpack
