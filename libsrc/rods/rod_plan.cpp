// SPDX-License-Identifier: MIT
#include "rods/rod_plan.hpp"

#include <new>
#include <utility>

namespace rcpack {

Status RodPlan::make(const Distribution& d, std::int64_t n, std::shared_ptr<const RodPlan>& out) noexcept {
    std::shared_ptr<RodPlan> p;
    try {
        p = std::make_shared<RodPlan>();
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    p->n = n;
    if (const Status s = RodCdf::build(d, p->cdf); s != Status::ok) return s;
    if (const Status s = RodGenerator::create(p->cdf, n, p->start); s != Status::ok) return s;
    out = std::move(p);
    return Status::ok;
}

Status PlanCache::plan(PlanCache* cache, const Distribution& d, std::int64_t n,
                       std::shared_ptr<const RodPlan>& out) noexcept {
    if (cache) {
        const std::lock_guard<std::mutex> lock(cache->mutex_);
        for (int k = 0; k < kPlans && cache->plans_[k]; ++k)
            if (cache->plans_[k]->n == n) {
                out = cache->plans_[k];
                for (; k > 0; --k) std::swap(cache->plans_[k], cache->plans_[k - 1]);  // to the front
                return Status::ok;
            }
    }
    std::shared_ptr<const RodPlan> made;
    if (const Status s = RodPlan::make(d, n, made); s != Status::ok) return s;
    if (cache) {
        const std::lock_guard<std::mutex> lock(cache->mutex_);
        bool held = false;
        for (int k = 0; k < kPlans && cache->plans_[k]; ++k) held |= cache->plans_[k]->n == n;
        if (!held) {  // (another thread may have made it meanwhile)
            for (int k = kPlans - 1; k > 0; --k) cache->plans_[k] = std::move(cache->plans_[k - 1]);
            cache->plans_[0] = made;
        }
    }
    out = std::move(made);
    return Status::ok;
}

void PlanCache::clear() noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (auto& p : plans_) p.reset();
}

}  // namespace rcpack
