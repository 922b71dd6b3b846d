// SPDX-License-Identifier: MIT
#include "rods/rod_cdf.hpp"

#include <algorithm>
#include <cmath>
#include <new>

namespace rcpack {

Status RodCdf::build(const Distribution& d, RodCdf& out) noexcept {
    // Reference scale: the power of two at the largest d43 carrying volume.
    double dmax = 0.0;
    for (const Component& c : d.components())
        if (c.volume > 0.0) dmax = std::max(dmax, c.d43);
    if (!(dmax > 0.0)) return Status::empty_distribution;
    const int e = std::ilogb(dmax);

    std::vector<Term> terms;
    std::vector<ShapePtr> kinds;
    try {
        terms.reserve(d.components().size());
        kinds.reserve(d.components().size());
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    // Surface weights v/d32 (Eq. 15) in logs, so that neither tiny volumes
    // nor extreme diameters under- or overflow; in long double too, whose
    // exponent range holds v/d32 of any doubles (value_ld: F's inputs
    // rounded to double would move a root where F is flat as much as F's
    // own rounding).
    double log_wmax = -HUGE_VAL;
    bool long_double = true;
    for (const Component& c : d.components()) {
        if (!(c.volume > 0.0)) continue;
        const Shape& k = *c.shape;
        const int shift = e - k.exp2();
        Term t;
        t.kind = &k;
        t.up = std::ldexp(1.0, shift);
        t.down = std::ldexp(1.0, -shift);
        t.weight = k.log_surface_weight(c.volume, e);  // log(v/d32)
        t.weight_ld = k.surface_weight_ld(c.volume, e);
        log_wmax = std::max(log_wmax, t.weight);
        long_double = long_double && k.has_long_double();
        terms.push_back(t);        // (reserved: no allocation)
        kinds.push_back(c.shape);
    }
    double wsum = 0.0;
    long double wsum_ld = 0.0L;
    for (Term& t : terms) {
        t.weight = std::exp(t.weight - log_wmax);
        wsum += t.weight;
        wsum_ld += t.weight_ld;
    }
    for (Term& t : terms) t.weight /= wsum, t.weight_ld /= wsum_ld;

    out.terms_ = std::move(terms);
    out.kinds_ = std::move(kinds);
    out.scale_ = std::ldexp(1.0, e);
    out.long_double_ = long_double;
    return Status::ok;
}

double RodCdf::cdf(double L) const { return eval(L, false).value; }
double RodCdf::tail(double L) const { return eval(L, true).value; }
double RodCdf::density(double L) const { return eval(L, false).density; }

RodCdf::Eval RodCdf::eval(double L, bool upper_tail) const {
    Eval sum{0.0, 0.0, 0.0, 0.0, 0.0, HUGE_VAL};
    for (const Term& t : terms_) {
        const Eval e = t.kind->eval(L * t.up, upper_tail, t.weight);
        sum.value += e.value;
        sum.density += e.density * t.up;
        sum.d2x += e.d2x;
        sum.d3x += e.d3x;
        sum.smooth_lo = std::max(sum.smooth_lo, e.smooth_lo * t.down);
        sum.smooth_hi = std::min(sum.smooth_hi, e.smooth_hi * t.down);
    }
    return sum;
}

long double RodCdf::value_ld(double L, bool upper_tail) const {
    if (!long_double_) return std::nanl("");
    long double v = 0.0L;
    for (const Term& t : terms_) v += t.weight_ld * t.kind->value_ld(L * t.up, upper_tail);
    return v;
}

bool RodCdf::piecewise_quadratic() const {
    for (const Term& t : terms_)
        if (!t.kind->piecewise_quadratic()) return false;
    return true;
}

std::vector<std::pair<double, double>> RodCdf::points() const {
    std::vector<std::pair<double, double>> out;
    for (const Term& t : terms_) {
        const std::size_t first = out.size();
        t.kind->points(out);
        for (std::size_t i = first; i < out.size(); ++i) out[i] = {out[i].first * t.down, t.weight * out[i].second};
    }
    return out;
}

std::vector<double> RodCdf::kinks() const {
    std::vector<double> out;
    for (const Term& t : terms_) {
        const std::size_t first = out.size();
        t.kind->kinks(out);
        for (std::size_t i = first; i < out.size(); ++i) out[i] *= t.down;
    }
    return out;
}

std::size_t RodCdf::kink_count() const {
    std::size_t n = 0;
    for (const Term& t : terms_) n += t.kind->kink_count();
    return n;
}

// F_i(L) <= L^2 / mu2_i for every component (Eq. 25: D^2 <= L^2 below L), so
// F(L) <= L^2 sum_i w_i / mu2_i over the kinds that give mu2 (p/4 at the
// bound). The others: below each one's own bound for p/4, F_j <= p/4.
double RodCdf::lower_bound(double p) const {
    double s = 0.0, L = HUGE_VAL;
    bool summed = false;
    for (const Term& t : terms_) {
        if (const double mu2 = t.kind->mu2(); mu2 > 0.0) {
            s += t.weight / (mu2 * (t.down * t.down));
            summed = true;
        } else {
            L = std::min(L, t.kind->lower_bound(0.25 * p) * t.down);
        }
    }
    return summed ? std::min(L, 0.5 * std::sqrt(p / s)) : L;
}

// Q <= q where every component has Q_i <= q.
double RodCdf::upper_bound(double q) const {
    double L = 0.0;
    for (const Term& t : terms_) L = std::max(L, t.kind->upper_bound(q) * t.down);
    return 2.0 * L;
}

}  // namespace rcpack
