#include "rod_cdf.hpp"

#include <algorithm>
#include <cmath>
#include <new>

#include "normal.hpp"

namespace rcpack {

Status RodCdf::build(const Distribution& d, RodCdf& out) noexcept {
    // Reference scale: the power of two at the largest d43 carrying volume.
    double dmax = 0.0;
    for (const Component& c : d.components())
        if (c.volume > 0.0) dmax = std::max(dmax, c.d43);
    if (!(dmax > 0.0)) return Status::empty_distribution;
    const int e = std::ilogb(dmax);

    std::vector<Term> terms;
    try {
        terms.reserve(d.components().size());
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
        t.mono = c.mono();
        t.sigma = c.sigma;
        t.two_sigma2 = 2.0 * c.sigma * c.sigma;
        t.d = t.mono ? dn : dn * std::exp(-3.5 * c.sigma * c.sigma);
        t.weight = std::log(c.volume) - std::log(dn) + c.sigma * c.sigma;  // log(v/d32)
        log_wmax = std::max(log_wmax, t.weight);
        terms.push_back(t);
    }
    double wsum = 0.0;
    for (Term& t : terms) {
        t.weight = std::exp(t.weight - log_wmax);
        wsum += t.weight;
    }
    for (Term& t : terms) t.weight /= wsum;

    out.terms_ = std::move(terms);
    out.scale_ = std::ldexp(1.0, e);
    return Status::ok;
}

// Per lognormal component, with x = ln(L/D0), t = x/sigma (ALGORITHM.md 1):
//   F = Phi(t - 2 sigma) + B,  Q = Phic(t - 2 sigma) - B,  dF/dL = 2 B / L,
//   B = (L^2/mu2) Phic(t) = exp(2x - 2 sigma^2) Phic(t).
// B is set to 0 when Phic(t) underflows: exp(2x) may then overflow, and B is
// below 1e-300 for every distribution inside the supported range.
namespace {
inline double lognormal_b(double x, double t, double two_sigma2) {
    const double pc = normal_q(t);
    return pc > 0.0 ? std::exp(2.0 * x - two_sigma2) * pc : 0.0;
}
}  // namespace

double RodCdf::cdf(double L) const { return eval(L, false).value; }
double RodCdf::tail(double L) const { return eval(L, true).value; }
double RodCdf::density(double L) const { return eval(L, false).density; }

RodCdf::Eval RodCdf::eval(double L, bool upper_tail) const {
    double v = 0.0, p = 0.0;
    for (const Term& c : terms_) {
        if (c.mono) {
            const double r = L / c.d;
            if (r < 1.0) {
                v += c.weight * (upper_tail ? (1.0 - r) * (1.0 + r) : r * r);
                p += c.weight * 2.0 * r / c.d;
            } else if (!upper_tail) {
                v += c.weight;
            }
        } else {
            const double x = std::log(L / c.d);
            const double t = x / c.sigma;
            const double B = lognormal_b(x, t, c.two_sigma2);
            const double z = t - 2.0 * c.sigma;
            v += c.weight * (upper_tail ? std::max(0.0, normal_q(z) - B) : normal_p(z) + B);
            p += c.weight * 2.0 * B / L;
        }
    }
    return {v, p};
}

bool RodCdf::all_mono() const {
    for (const Term& c : terms_)
        if (!c.mono) return false;
    return true;
}

std::vector<std::pair<double, double>> RodCdf::mono_parts() const {
    std::vector<std::pair<double, double>> out;
    for (const Term& c : terms_)
        if (c.mono) out.emplace_back(c.d, c.weight);
    return out;
}

// F_i(L) <= L^2 / mu2_i for every component (Eq. 25: D^2 <= L^2 below L), so
// F(L) <= L^2 sum_i w_i / mu2_i.
double RodCdf::lower_bound(double p) const {
    double s = 0.0;
    for (const Term& c : terms_) s += c.weight / (c.d * c.d * (c.mono ? 1.0 : std::exp(c.two_sigma2)));
    return 0.5 * std::sqrt(p / s);
}

// Q_i(L) <= Phic(t - 2 sigma) for a lognormal, Q_i = 0 above D for a mono, so
// Q <= q where every lognormal has t - 2 sigma >= Phic^-1(q).
double RodCdf::upper_bound(double q) const {
    double L = 0.0;
    const double z = normal_q_inv(q);
    for (const Term& c : terms_) {
        const double Li = c.mono ? c.d : c.d * std::exp(c.sigma * (2.0 * c.sigma + z));
        L = std::max(L, Li);
    }
    return 2.0 * L;
}

}  // namespace rcpack
