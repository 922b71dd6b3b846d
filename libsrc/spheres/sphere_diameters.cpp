// SPDX-License-Identifier: MIT
// The sphere diameters of a 3-D packing (sphere_diameters.hpp).
//
// Counts. The share of component i by number is s_i = w_i / sum w, w_i =
// v_i / mu3_i, formed in logs (Shape::log_number_per_volume) and normalised
// by the largest, so that no extreme volume or diameter under- or overflows.
// n s_i (long double: exact for n below 2^64) is rounded down, and the
// n - sum floor(n s_i) spheres left go one each to the components of
// positive volume with the largest remainders, ties to the earlier
// component.
//
// n_min, an n from which on every n gives every component of positive
// volume a sphere and keeps the largest diameter within the packer's box
// rule (pack3d::kLargestDiameter of the box side at phi = 1, 0.434 of it at
// kSpheresPhiLimit: below half the box at any phi a packing reaches, with
// room for its neighbour lists): the smallest such n for the counts; for
// the box, the smallest at which a lower bound of the volume keeps the rule,
// so it may be a little larger than the least n that would do:
// - Counts. A component with n s_i >= 1 has a sphere. One with r = n s_i < 1
//   has none only if at least R others (R = n - sum floor, the spheres left,
//   at most k - 1 with k the components of positive volume) have a
//   remainder >= r; those R remainders are at most the sum of all of them
//   but r, R - r, so R r <= R - r: r <= R / (R + 1) <= (k - 1) / k. Every n
//   with n s_i > (k - 1) / k for every i therefore works; from the smallest
//   such n (a closed form) the counting itself is checked downwards until
//   an n fails (at most kScanMax of them: if none fails, n_min is the
//   lowest n checked, an upper bound on the true threshold).
// - Box. dmax^3 <= kLargestDiameter^3 (pi/6) sum D^3. The condition is checked
//   on a lower bound of sum D^3 that costs a few hundred quantiles per
//   component whatever n is (box_bound): the sum over its top kTopExact
//   spheres exactly, and below them blocks of consecutive spheres each
//   counted at its smallest diameter (the quantiles increase), blocks of
//   at most 5% of the distance to the top and n_i / 256 spheres. A
//   component of at most kExactSpheres spheres is summed exactly. n_min's
//   box part is the smallest n at which the bound holds, by doubling and
//   bisection (which takes the largest diameter to grow slower than the
//   box, as it does for every kind: for a bounded one it stops growing,
//   for a lognormal it grows as exp(sigma sqrt(2 ln n)), the box as
//   n^(1/3)); a call whose n >= n_min fails the bound all the same is
//   refused with n_min searched afresh above its n. Beyond 2^62 the search
//   stops: n_min is then INT64_MAX (no n of int64 range).
// The call's own box_ratio is from the diameters it returns, whose sum is
// at least the bound: within the rule whenever the call succeeds.
#include "spheres/sphere_diameters.hpp"

#include "pack3d/packer3d.hpp"  // kLargestDiameter: the packer's box rule

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <new>

namespace rcpack {

namespace {

using LD = long double;

constexpr std::int64_t kNMax = (std::int64_t(1) << 31) - 1;  // n must be below this (pack3d::pack)
constexpr std::int64_t kSearchMax = std::int64_t(1) << 62;
constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kScanMax = std::int64_t(1) << 20;
constexpr std::int64_t kTopExact = 64;
constexpr std::int64_t kExactSpheres = 2048;
constexpr double kPi = 3.14159265358979323846;
// L^3 = kBoxFactor * sum D^3, the box side at kSpheresPhiLimit.
constexpr double kBoxFactor = kPi / (6.0 * kSpheresPhiLimit);

struct Part {
    const Shape* shape;
    LD share;   // by number, normalised; 0 for a component of zero volume
    int shift;  // its exp2() minus the common exponent E: D in units of 2^E is ldexp(q, shift)
};

class Plan {
public:
    // parts: one per component, in order.
    explicit Plan(std::vector<Part> parts) : parts_(std::move(parts)) {
        for (const Part& p : parts_) positive_ += p.share > 0.0L ? 1 : 0;
        order_.resize(parts_.size());
        rem_.resize(parts_.size());
    }

    // Largest remainders (file comment); true if every component of
    // positive volume has a sphere.
    bool count(std::int64_t n, std::int64_t* out) {
        const std::size_t k = parts_.size();
        std::int64_t left = n;
        std::size_t m = 0;
        for (std::size_t i = 0; i < k; ++i) {
            const LD x = static_cast<LD>(n) * parts_[i].share;
            const LD f = std::floor(x);
            out[i] = static_cast<std::int64_t>(f);
            left -= out[i];
            rem_[i] = x - f;
            if (parts_[i].share > 0.0L) order_[m++] = i;
        }
        // Largest remainder first, then component order (deterministic).
        std::stable_sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(m),
                         [&](std::size_t a, std::size_t b) { return rem_[a] > rem_[b]; });
        // left is in [0, m) unless the shares' rounding moved a floor: then
        // more than one round (left >= m) or spheres taken back from the
        // smallest remainders (left < 0), so that the counts sum to n.
        for (std::size_t j = 0; left > 0; j = (j + 1) % m, --left) ++out[order_[j]];
        for (std::size_t j = m - 1; left < 0; j = (j == 0 ? m : j) - 1) {
            if (out[order_[j]] > 0) {
                --out[order_[j]];
                ++left;
            }
        }
        for (std::size_t j = 0; j < m; ++j)
            if (out[order_[j]] < 1) return false;
        return true;
    }

    // The largest diameter and a lower bound of sum D^3 (file comment), in
    // units of 2^E, for the counts c.
    void box_bound(const std::int64_t* c, double& dmax, LD& sum) const {
        dmax = 0.0;
        sum = 0.0L;
        for (std::size_t i = 0; i < parts_.size(); ++i) {
            const std::int64_t ni = c[i];
            if (ni < 1) continue;
            const Part& p = parts_[i];
            const double nd = static_cast<double>(ni);
            auto h = [&](std::int64_t j) {  // D^3 of sphere j = 1..ni
                const LD d = std::ldexp(p.shape->number_quantile((static_cast<double>(j) - 0.5) / nd), p.shift);
                return d * d * d;
            };
            dmax = std::max(dmax, std::ldexp(p.shape->number_quantile((nd - 0.5) / nd), p.shift));
            if (ni <= kExactSpheres) {
                for (std::int64_t j = 1; j <= ni; ++j) sum += h(j);
                continue;
            }
            for (std::int64_t j = ni - kTopExact + 1; j <= ni; ++j) sum += h(j);
            std::int64_t hi = ni - kTopExact;  // the block [lo, hi]
            while (hi >= 1) {
                const std::int64_t len =
                    std::max<std::int64_t>(1, std::min<std::int64_t>((ni - hi) / 20, ni / 256));
                const std::int64_t lo = std::max<std::int64_t>(1, hi - len + 1);
                sum += static_cast<LD>(hi - lo + 1) * h(lo);
                hi = lo - 1;
            }
        }
    }

    // The box condition on the bound at n (counts c at n): the packer's
    // own, dmax <= kLargestDiameter (sum of the volumes pi/6 D^3)^(1/3).
    bool box_ok(const std::int64_t* c) const {
        double dmax = 0.0;
        LD sum = 0.0L;
        box_bound(c, dmax, sum);
        const LD d = dmax, k = pack3d::kLargestDiameter;
        return d * d * d <= k * k * k * static_cast<LD>(kPi / 6.0) * sum;
    }

    // The smallest n from which on the counts give every component a sphere.
    std::int64_t share_min(std::vector<std::int64_t>& c) {
        if (positive_ <= 1) return 1;
        // n s_i > (k - 1)/k for every i: the margin covers the shares' rounding.
        const LD t = static_cast<LD>(positive_ - 1) / positive_ + 1e-9L;
        LD bound = 1.0L;
        for (const Part& p : parts_)
            if (p.share > 0.0L) bound = std::max(bound, std::floor(t / p.share) + 1.0L);
        if (!(bound <= static_cast<LD>(kSearchMax))) return kNone;
        std::int64_t n = static_cast<std::int64_t>(bound);
        for (std::int64_t steps = 0; n > 1 && steps < kScanMax; ++steps) {
            if (!count(n - 1, c.data())) return n;
            --n;
        }
        return n;
    }

    // The smallest n >= from with the box condition, by doubling and
    // bisection; kNone beyond kSearchMax.
    std::int64_t box_min(std::int64_t from, std::vector<std::int64_t>& c) {
        count(from, c.data());
        if (box_ok(c.data())) return from;
        std::int64_t bad = from, good = from;
        for (;;) {
            if (good > kSearchMax / 2) return kNone;
            good *= 2;
            count(good, c.data());
            if (box_ok(c.data())) break;
            bad = good;
        }
        while (good - bad > 1) {
            const std::int64_t mid = bad + (good - bad) / 2;
            count(mid, c.data());
            (box_ok(c.data()) ? good : bad) = mid;
        }
        return good;
    }

    const std::vector<Part>& parts() const { return parts_; }

private:
    std::vector<Part> parts_;
    std::size_t positive_ = 0;
    std::vector<std::size_t> order_;
    std::vector<LD> rem_;
};

Status run(const Distribution& dist, std::int64_t n, double* diameters, std::int64_t* counts,
           SphereReport* report) {
    const std::vector<Component>& cs = dist.components();
    *report = SphereReport{};
    // Shares by number in logs, normalised by the largest.
    int E = std::numeric_limits<int>::min();
    bool any = false;
    for (const Component& c : cs)
        if (c.volume > 0.0) {
            any = true;
            if (!c.shape->number_finite()) return Status::out_of_range;
            E = std::max(E, c.shape->exp2());
        }
    if (!any) return Status::empty_distribution;
    std::vector<Part> parts(cs.size());
    std::vector<double> lw(cs.size(), 0.0);
    double lmax = -HUGE_VAL;
    for (std::size_t i = 0; i < cs.size(); ++i) {
        parts[i] = Part{cs[i].shape.get(), 0.0L, cs[i].shape->exp2() - E};
        if (cs[i].volume > 0.0) {
            lw[i] = cs[i].shape->log_number_per_volume(cs[i].volume, E);
            lmax = std::max(lmax, lw[i]);
        }
    }
    LD total = 0.0L;
    for (std::size_t i = 0; i < cs.size(); ++i)
        if (cs[i].volume > 0.0) total += parts[i].share = std::exp(static_cast<LD>(lw[i] - lmax));
    for (Part& p : parts) p.share /= total;
    Plan plan(std::move(parts));

    std::vector<std::int64_t> c(cs.size(), 0);
    const std::int64_t smin = std::max<std::int64_t>(2, plan.share_min(c));
    std::int64_t n_min = smin == kNone ? kNone : plan.box_min(smin, c);
    if (n >= n_min && n >= 2 && n < kNMax) {
        plan.count(n, c.data());
        if (!plan.box_ok(c.data())) n_min = plan.box_min(n + 1, c);  // the bound is not monotone here
    }
    report->n_min = n_min;
    if (n < 2 || n >= kNMax || n < n_min) return Status::n_out_of_range;

    plan.count(n, c.data());
    // A number distribution whose lowest quantiles underflow (Rosin-Rammler
    // with uniformity just above 3: tau ~ p^(1 - 3/n)) would give diameters
    // that are 0, subnormal or beyond the span a distribution may have:
    // refused before anything is written (the quantiles increase, so each
    // component's first and last tell).
    {
        double lo = HUGE_VAL, hi = 0.0;
        for (std::size_t i = 0; i < cs.size(); ++i) {
            if (c[i] < 1) continue;
            const Part& p = plan.parts()[i];
            const double nd = static_cast<double>(c[i]);
            for (const double q : {p.shape->number_quantile(0.5 / nd), p.shape->number_quantile((nd - 0.5) / nd)}) {
                if (!std::isnormal(std::ldexp(q, p.shape->exp2()))) return Status::out_of_range;
                lo = std::min(lo, std::ldexp(q, p.shift));
                hi = std::max(hi, std::ldexp(q, p.shift));
            }
        }
        if (!(hi <= kDiameterRatioMax * lo)) return Status::out_of_range;
    }

    // Every check passed: the diameters, component by component in the
    // order added, each component's block largest first.
    std::vector<std::int64_t> start(cs.size() + 1, 0);
    for (std::size_t i = 0; i < cs.size(); ++i) start[i + 1] = start[i] + c[i];
    double dmax = 0.0;
    LD sum = 0.0L;
    bool few = false;
    for (std::size_t i = 0; i < cs.size(); ++i) {
        const std::int64_t ni = c[i];
        if (ni < 1) continue;
        if (ni < kFewSpheres) few = true;
        const Part& p = plan.parts()[i];
        const int e = p.shape->exp2();
        const double nd = static_cast<double>(ni);
        double* block = diameters ? diameters + start[i] : nullptr;
        for (std::int64_t j = ni; j >= 1; --j) {
            const double q = p.shape->number_quantile((static_cast<double>(j) - 0.5) / nd);
            const LD d = std::ldexp(q, p.shift);
            sum += d * d * d;
            if (j == ni) dmax = std::max(dmax, static_cast<double>(d));
            if (block) block[ni - j] = std::ldexp(q, e);
        }
        if (block && !std::is_sorted(block, block + ni, std::greater<double>()))
            std::stable_sort(block, block + ni, std::greater<double>());
    }
    report->box_ratio = static_cast<double>(static_cast<LD>(dmax) / std::cbrt(static_cast<LD>(kBoxFactor) * sum));
    report->finite_size = report->box_ratio > 0.25;
    report->few_spheres = few;
    if (counts) std::copy(c.begin(), c.end(), counts);
    return Status::ok;
}

}  // namespace

Status sphere_diameters(const Distribution& dist, std::int64_t n, double* diameters, std::int64_t* counts,
                        SphereReport* report) noexcept {
    if (!report) return Status::null_pointer;
    try {
        return run(dist, n, diameters, counts, report);
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    } catch (...) {
        return Status::internal_error;
    }
}

}  // namespace rcpack
