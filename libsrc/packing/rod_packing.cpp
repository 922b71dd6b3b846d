// SPDX-License-Identifier: MIT
#include "packing/rod_packing.hpp"

#include <cfloat>
#include <cmath>
#include <memory>

#include "packing/packer.hpp"
#include "rods/quantile.hpp"
#include "rods/rod_cdf.hpp"
#include "rods/rod_generator.hpp"
#include "rods/rod_plan.hpp"

namespace rcpack {

namespace {
Status check_n(std::int64_t n) {
    return n >= 1 && n <= kMaxRods ? Status::ok : Status::n_out_of_range;
}
constexpr std::int64_t kBatch = 512;
}  // namespace

Status rods_of(const Distribution& d, std::int64_t n, double* rods, PlanCache* cache) noexcept {
    if (const Status s = check_n(n); s != Status::ok) return s;
    std::shared_ptr<const RodPlan> plan;
    if (const Status s = PlanCache::plan(cache, d, n, plan); s != Status::ok) return s;
    const RodCdf& cdf = plan->cdf;
    // The longest and shortest rods decide whether all fit in the caller's
    // units (rods are monotone); check before writing anything.
    const double q = 0.5 / static_cast<double>(n);
    const double lo = cdf.lower_bound(q), hi = cdf.upper_bound(q);
    double top, bottom;
    if (const Status s = solve_quantile(cdf, true, q, lo, hi, hi, top); s != Status::ok) return s;
    if (const Status s = solve_quantile(cdf, n == 1, n == 1 ? 0.5 : q, lo, hi, lo, bottom); s != Status::ok)
        return s;
    const double scale = cdf.scale();
    if (!(top * scale <= DBL_MAX) || !(bottom * scale >= DBL_MIN)) return Status::out_of_range;
    RodGenerator gen = plan->start;
    if (const Status s = gen.next(rods, n); s != Status::ok) return s;
    for (std::int64_t i = 0; i < n; ++i) rods[i] *= scale;  // exact: a power of two
    return Status::ok;
}

Status phi_of(const Distribution& d, std::int64_t n, double f, double& phi, double* work,
              PlanCache* cache) noexcept {
    if (const Status s = check_n(n); s != Status::ok) return s;
    if (!std::isfinite(f) || !(f >= 0.0)) return Status::invalid_value;
    std::shared_ptr<const RodPlan> plan;
    if (const Status s = PlanCache::plan(cache, d, n, plan); s != Status::ok) return s;
    Packer packer;
    if (const Status s = packer.init(f, n, work); s != Status::ok) return s;
    RodGenerator gen = plan->start;
    double batch[kBatch];
    for (std::int64_t done = 0; done < n; done += kBatch) {
        const std::int64_t m = n - done < kBatch ? n - done : kBatch;
        if (const Status s = gen.next(batch, m); s != Status::ok) return s;
        packer.add(batch, m);
    }
    const double p = packer.phi();
    if (!(p > 0.0 && p <= 1.0)) return Status::internal_error;
    phi = p;
    return Status::ok;
}

}  // namespace rcpack
