#include "rods/rod_cdf.hpp"

#include <algorithm>
#include <cmath>
#include <new>

#include "rods/lognormal_rod_cdf.hpp"
#include "common/normal.hpp"

namespace rcpack {

Status RodCdf::build(const Distribution& d, RodCdf& out) noexcept {
    // Reference scale: the power of two at the largest d43 carrying volume.
    double dmax = 0.0;
    for (const Component& c : d.components())
        if (c.volume > 0.0) dmax = std::max(dmax, c.d43);
    if (!(dmax > 0.0)) return Status::empty_distribution;
    const int e = std::ilogb(dmax);

    std::vector<Term> terms;
    std::vector<ShapePtr> shapes;
    try {
        terms.reserve(d.components().size());
        for (const Component& c : d.components())
            if (c.shape && c.volume > 0.0) shapes.push_back(c.shape);
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    // Surface weights v/d32 (Eq. 15 with d32 = d43 exp(-sigma^2)) in logs, so
    // that neither tiny volumes nor extreme diameters under- or overflow.
    double log_wmax = -HUGE_VAL;
    for (const Component& c : d.components()) {
        if (!(c.volume > 0.0)) continue;
        const double dn = std::ldexp(c.d43, -e);  // exact
        Term t;
        t.shape = nullptr;
        t.shift = 0;
        if (c.shape) {
            t.mono = false;
            t.sigma = t.two_sigma2 = t.d = 0.0;
            t.weight_ld = t.d_ld = 0.0L;  // (no long double for shapes: has_long_double)
            t.shape = c.shape.get();
            t.shift = e - c.shape->exp2();
            t.weight = std::log(c.volume) - std::log(std::ldexp(c.shape->d32(), -e));  // log(v/d32)
            log_wmax = std::max(log_wmax, t.weight);
            terms.push_back(t);
            continue;
        }
        t.mono = c.mono();
        t.sigma = c.sigma;
        t.two_sigma2 = 2.0 * c.sigma * c.sigma;
        t.d = t.mono ? dn : dn * std::exp(-3.5 * c.sigma * c.sigma);
        t.weight = std::log(c.volume) - std::log(dn) + c.sigma * c.sigma;  // log(v/d32)
        // The same in long double, whose exponent range holds v/d32 of any
        // doubles: F's inputs rounded to double would move a root where F
        // is flat as much as F's own rounding.
        const long double s2 = static_cast<long double>(c.sigma) * c.sigma;
        t.d_ld = t.mono ? static_cast<long double>(dn) : dn * std::exp(-3.5L * s2);
        t.weight_ld = c.volume / static_cast<long double>(dn) * std::exp(s2);
        log_wmax = std::max(log_wmax, t.weight);
        terms.push_back(t);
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
    out.shapes_ = std::move(shapes);
    out.scale_ = std::ldexp(1.0, e);
    return Status::ok;
}

double RodCdf::cdf(double L) const { return eval(L, false).value; }
double RodCdf::tail(double L) const { return eval(L, true).value; }
double RodCdf::density(double L) const { return eval(L, false).density; }

RodCdf::Eval RodCdf::eval(double L, bool upper_tail) const {
    double v = 0.0, p = 0.0, d2 = 0.0, d3 = 0.0, lo = 0.0, hi = HUGE_VAL;
    for (const Term& c : terms_) {
        if (c.shape) {
            const Shape::Eval e = c.shape->eval(std::ldexp(L, c.shift), upper_tail);
            v += c.weight * e.value;
            p += c.weight * std::ldexp(e.density, c.shift);
            d2 = std::nan("");  // not provided by shapes
        } else if (c.mono) {  // Eq. 30: F = (L/D)^2 below D; Q = (D - L)(D + L)/D^2, D - L exact near D
            if (L < c.d) {
                const double r = L / c.d;
                v += c.weight * (upper_tail ? ((c.d - L) / c.d) * ((c.d + L) / c.d) : r * r);
                p += c.weight * 2.0 * r / c.d;
                d2 += c.weight * 4.0 * r * r;  // F = w e^(2 (x - ln D))
                d3 += c.weight * 8.0 * r * r;
                hi = std::min(hi, c.d);
            } else {
                if (!upper_tail) v += c.weight;
                lo = std::max(lo, c.d);
            }
        } else {
            const LognormalCdf e = lognormal_rod_cdf(L, c.d, c.sigma, c.two_sigma2, upper_tail);
            v += c.weight * e.value;
            p += c.weight * e.density;
            d2 += c.weight * e.d2x;
            d3 += c.weight * e.d3x;
        }
    }
    return {v, p, d2, d3, lo, hi};
}

long double RodCdf::value_ld(double L, bool upper_tail) const {
    long double v = 0.0L;
    for (const Term& c : terms_) {
        const long double w = c.weight_ld;
        if (c.shape) return std::nanl("");  // (has_long_double() is false)
        if (c.mono) {
            const long double d = c.d_ld, l = L;
            if (l < d) v += w * (upper_tail ? ((d - l) / d) * ((d + l) / d) : (l / d) * (l / d));
            else if (!upper_tail) v += w;
        } else {
            v += w * lognormal_rod_value_ld(L, c.d_ld, c.sigma, upper_tail);
        }
    }
    return v;
}

bool RodCdf::all_mono() const {
    for (const Term& c : terms_)
        if (!c.mono && !(c.shape && c.shape->piecewise_quadratic())) return false;
    return true;
}

std::vector<std::pair<double, double>> RodCdf::mono_parts() const {
    std::vector<std::pair<double, double>> out;
    for (const Term& c : terms_) {
        if (c.mono) {
            out.emplace_back(c.d, c.weight);
        } else if (c.shape && c.shape->piecewise_quadratic()) {
            const std::size_t first = out.size();
            c.shape->points(out);
            for (std::size_t i = first; i < out.size(); ++i)
                out[i] = {std::ldexp(out[i].first, -c.shift), c.weight * out[i].second};
        }
    }
    return out;
}

std::vector<double> RodCdf::kinks() const {
    std::vector<double> out;
    for (const Term& c : terms_) {
        if (c.mono) {
            out.push_back(c.d);
        } else if (c.shape) {
            const std::size_t first = out.size();
            c.shape->kinks(out);
            for (std::size_t i = first; i < out.size(); ++i) out[i] = std::ldexp(out[i], -c.shift);
        }
    }
    return out;
}

std::size_t RodCdf::kink_count() const {
    std::size_t n = 0;
    for (const Term& c : terms_) n += c.mono ? 1 : (c.shape ? c.shape->kink_count() : 0);
    return n;
}

// F_i(L) <= L^2 / mu2_i for every component (Eq. 25: D^2 <= L^2 below L), so
// F(L) <= L^2 sum_i w_i / mu2_i over the lognormal and mono terms (p/4 at
// the bound). Other shapes: below each one's own bound for p/4, F_j <= p/4.
double RodCdf::lower_bound(double p) const {
    double s = 0.0, L = HUGE_VAL;
    bool classic = false;
    for (const Term& c : terms_) {
        if (c.shape) {
            L = std::min(L, std::ldexp(c.shape->lower_bound(0.25 * p), -c.shift));
        } else {
            s += c.weight / (c.d * c.d * (c.mono ? 1.0 : std::exp(c.two_sigma2)));
            classic = true;
        }
    }
    return classic ? std::min(L, 0.5 * std::sqrt(p / s)) : L;
}

// Q_i(L) <= Phic(t - 2 sigma) for a lognormal, Q_i = 0 above D for a mono, so
// Q <= q where every lognormal has t - 2 sigma >= Phic^-1(q).
double RodCdf::upper_bound(double q) const {
    double L = 0.0;
    const double z = normal_q_inv(q);
    double Ls = 0.0;
    for (const Term& c : terms_) {
        if (c.shape) {
            Ls = std::max(Ls, std::ldexp(c.shape->upper_bound(q), -c.shift));
            continue;
        }
        const double Li = c.mono ? c.d : c.d * std::exp(c.sigma * (2.0 * c.sigma + z));
        L = std::max(L, Li);
    }
    return 2.0 * std::max(L, Ls);
}

}  // namespace rcpack
