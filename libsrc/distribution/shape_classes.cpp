// SPDX-License-Identifier: MIT
// Component kinds with a power-law volume density per class: measured
// tables (q = 0 in each class: uniform in ln D) and power laws (one class).
#include "distribution/shape.hpp"

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>

#include "distribution/component.hpp"  // kDiameterRatioMax
#include "distribution/shape_detail.hpp"
#include "common/special.hpp"

using LD = long double;

namespace rcpack {

using shape_detail::finite_positive;
using shape_detail::guard;
using shape_detail::without_derivatives;

namespace {

using special::power_integral;

// ---- Classes with a power-law volume density: tables and power laws --------
//
// Class k = [a, b] holds volume share p with g(D) = c D^(q-1), c = p / I(q; a, b)
// (q = 0: uniform in ln D). Per class, all by power_integral (no cancellation):
//   S = int g/D = c I(q-1; a, b),   T = int g/D^3 = c I(q-3; a, b),
// and for a <= L <= b, the class's own parts of F and Q:
//   f(L) = c [ I(q-1; a, L) + L^2 I(q-3; L, b) ]                     (two terms >= 0)
//   r(L) = c int_L^b D^(q-4) (D^2 - L^2) dD = c L^(q-1) J(q, ln(b/L)),
//   J(q, l) = int_0^l e^((q-3) y) (e^(2y) - 1) dy  (Gauss-Legendre while l (|q-3| + 2) <= 2,
//            else I(q-1) - L^2 I(q-3): then at most a factor 11 cancels, in long double).
// Over the classes (prefix and suffix sums, all of non-negative terms):
//   Sb[k] = sum_{j<k} S_j,  Va[k] = sum_{j>=k} T_j,
//   G[k]  = Q-part of classes >= k at L = e_k = r_k(e_k) + G[k+1] + (e_{k+1}^2 - e_k^2) Va[k+1],
// so that for e_k <= L < e_{k+1}:
//   F = [ Sb[k] + f_k(L) + L^2 Va[k+1] ] / Sb[m]
//   Q = [ r_k(L) + G[k+1] + (e_{k+1} - L)(e_{k+1} + L) Va[k+1] ] / Sb[m]
//   dF/dL = 2 L [ c_k I(q_k-3; L, e_{k+1}) + Va[k+1] ] / Sb[m].
class PowerClasses final : public Shape {
public:
    static Status build(std::vector<double> edges, std::vector<double> shares, std::vector<double> q,
                        ShapePtr& out);

    Eval eval(double L, bool upper, double w) const override {
        const std::size_t m = c_.size();
        if (!(L < e_[m])) return without_derivatives(upper ? 0.0 : w, 0.0, e_[m]);
        if (L < e_[0]) {
            const LD e0 = e_[0], Ll = L;
            const LD v = upper ? G_[0] + (e0 - Ll) * (e0 + Ll) * Va_[0] : Ll * Ll * Va_[0];
            return without_derivatives(w * static_cast<double>(v / S_),
                                       w * static_cast<double>(2.0L * Ll * Va_[0] / S_), 0.0, e_[0]);
        }
        const std::size_t k = static_cast<std::size_t>(std::upper_bound(e_.begin(), e_.end(), L) - e_.begin()) - 1;
        const LD a = e_[k], b = e_[k + 1], Ll = L, c = c_[k], q = q_[k];
        const LD dens = 2.0L * Ll * (c * power_integral(q - 3.0L, Ll, b) + Va_[k + 1]) / S_;
        LD v;
        if (upper) {
            v = class_tail(k, Ll) + G_[k + 1] + (b - Ll) * (b + Ll) * Va_[k + 1];
        } else {
            v = Sb_[k] + c * (power_integral(q - 1.0L, a, Ll) + Ll * Ll * power_integral(q - 3.0L, Ll, b)) +
                Ll * Ll * Va_[k + 1];
        }
        return without_derivatives(w * static_cast<double>(v / S_), w * static_cast<double>(dens), e_[k], e_[k + 1]);
    }

    // By number class k holds T_k = c_k I(q_k - 3; a, b) (Va[0] = 1/mu3 in
    // all); the class holding p is found by the prefix sums Nb of T (p < 1/2)
    // or the suffix sums Va (p >= 1/2, from 1 - p), and inside it
    // c I(s; a, D) = y (s = q - 3) is solved in closed form from the class's
    // lower end, D^s = a^s + s y, or c I(s; D, b) = y from its upper end,
    // D^s = b^s - s y (D = a e^y, b e^-y at s = 0), each as a power times
    // log1p, so that no power is subtracted from another.
    double number_quantile(double p) const override {
        const std::size_t m = c_.size();
        const LD total = Va_[0];
        if (p < 0.5) {
            const LD t = static_cast<LD>(p) * total;
            std::size_t k = static_cast<std::size_t>(std::upper_bound(Nb_.begin(), Nb_.end(), t) - Nb_.begin());
            k = k == 0 ? 0 : std::min(k - 1, m - 1);
            while (k + 1 < m && c_[k] == 0.0L) ++k;  // an empty class holds no particle
            const LD a = e_[k], sk = q_[k] - 3.0L, y = (t - Nb_[k]) / c_[k];
            const LD D = sk == 0.0L ? a * std::exp(y) : a * std::exp(std::log1p(sk * y * std::pow(a, -sk)) / sk);
            return clamp_to_class(D, k);
        }
        const LD t = static_cast<LD>(1.0 - p) * total;  // number above the quantile
        // The first class k with Va[k + 1] < t (Va is non-increasing).
        std::size_t k = static_cast<std::size_t>(
            std::lower_bound(Va_.begin(), Va_.end(), t, [](LD v, LD x) { return v >= x; }) - Va_.begin());
        k = k == 0 ? 0 : std::min(k - 1, m - 1);
        while (k > 0 && c_[k] == 0.0L) --k;
        const LD b = e_[k + 1], sk = q_[k] - 3.0L, y = (t - Va_[k + 1]) / c_[k];
        const LD D = sk == 0.0L ? b * std::exp(-y) : b * std::exp(std::log1p(-sk * y * std::pow(b, -sk)) / sk);
        return clamp_to_class(D, k);
    }

    double lower_bound(double p) const override {  // F(L) <= L^2 Va[0] / Sb[m]
        return 0.5 * std::sqrt(p * static_cast<double>(S_ / Va_[0]));
    }
    double upper_bound(double) const override { return e_.back(); }
    std::size_t kink_count() const override { return e_.size(); }
    void kinks(std::vector<double>& out) const override { out.insert(out.end(), e_.begin(), e_.end()); }

private:
    // D inside class k (a rounding or log1p of -1 can put it past an end).
    double clamp_to_class(LD D, std::size_t k) const {
        const double d = static_cast<double>(D);
        return d >= e_[k] ? (d <= e_[k + 1] ? d : e_[k + 1]) : e_[k];
    }

    // r_k(L) for e_k <= L <= e_{k+1}.
    LD class_tail(std::size_t k, LD L) const {
        const LD b = e_[k + 1], c = c_[k], q = q_[k];
        if (c == 0.0L || !(L < b)) return 0.0L;
        const LD l = (b - L) <= L ? std::log1p((b - L) / L) : std::log(b / L);
        if (l * (std::fabs(q - 3.0L) + 2.0L) <= 2.0L) {
            auto f = [&](LD y) { return std::exp((q - 3.0L) * y) * std::expm1(2.0L * y); };
            const LD J = boost::math::quadrature::gauss<LD, 20>::integrate(f, 0.0L, l);
            return c * std::pow(L, q - 1.0L) * J;
        }
        const LD r = power_integral(q - 1.0L, L, b) - L * L * power_integral(q - 3.0L, L, b);
        return r > 0.0L ? c * r : 0.0L;
    }

    std::vector<double> e_, q_;
    std::vector<LD> c_, Sb_, Va_, G_;
    std::vector<LD> Nb_;  // Nb[k] = sum_{j<k} T_j: the number below e_k, in units of 1/mu3 = Va[0] in all
    LD S_ = 1.0L;
};

Status PowerClasses::build(std::vector<double> edges, std::vector<double> shares, std::vector<double> q,
                           ShapePtr& out) {
    // Drop empty classes at both ends: they change no F.
    std::size_t lo = 0, hi = shares.size();
    while (lo < hi && shares[lo] == 0.0) ++lo;
    while (hi > lo && shares[hi - 1] == 0.0) --hi;
    if (lo == hi) return Status::bad_shares;
    auto sh = std::make_shared<PowerClasses>();
    PowerClasses& s = *sh;
    const double e_lo = edges[lo], e_hi = edges[hi];
    if (!(e_hi / e_lo <= kDiameterRatioMax)) return Status::out_of_range;
    s.exp2_ = std::ilogb(e_hi);
    const std::size_t m = hi - lo;
    s.e_.resize(m + 1);
    for (std::size_t k = 0; k <= m; ++k) s.e_[k] = std::ldexp(edges[lo + k], -s.exp2_);
    s.q_.assign(q.begin() + static_cast<std::ptrdiff_t>(lo), q.begin() + static_cast<std::ptrdiff_t>(hi));
    s.c_.resize(m);
    s.Sb_.assign(m + 1, 0.0L);
    s.Va_.assign(m + 1, 0.0L);
    s.G_.assign(m + 1, 0.0L);
    LD psum = 0.0L;
    for (std::size_t k = lo; k < hi; ++k) psum += shares[k];
    LD d43 = 0.0L;
    for (std::size_t k = 0; k < m; ++k) {
        const LD a = s.e_[k], b = s.e_[k + 1], qk = s.q_[k];
        s.c_[k] = (shares[lo + k] / psum) / power_integral(qk, a, b);
        s.Sb_[k + 1] = s.Sb_[k] + s.c_[k] * power_integral(qk - 1.0L, a, b);
        d43 += s.c_[k] * power_integral(qk + 1.0L, a, b);
    }
    for (std::size_t k = m; k-- > 0;) {
        const LD a = s.e_[k], b = s.e_[k + 1], qk = s.q_[k];
        s.Va_[k] = s.Va_[k + 1] + s.c_[k] * power_integral(qk - 3.0L, a, b);
        s.G_[k] = s.class_tail(k, a) + s.G_[k + 1] + (b - a) * (b + a) * s.Va_[k + 1];
    }
    s.Nb_.assign(m + 1, 0.0L);
    for (std::size_t k = 0; k < m; ++k)
        s.Nb_[k + 1] = s.Nb_[k] + s.c_[k] * power_integral(s.q_[k] - 3.0L, s.e_[k], s.e_[k + 1]);
    s.log_mu3_ = static_cast<double>(-std::log(s.Va_[0]));
    s.S_ = s.Sb_[m];
    s.d32_ = std::ldexp(static_cast<double>(1.0L / s.S_), s.exp2_);
    s.d43_ = std::ldexp(static_cast<double>(d43), s.exp2_);
    s.lo_ = e_lo;
    s.hi_ = e_hi;
    s.ref_ = static_cast<double>(1.0L / s.S_);
    out = std::move(sh);
    return Status::ok;
}

}  // namespace

Status make_table(std::int64_t m, const double* edges, const double* shares, ShapePtr& out) noexcept {
    if (m < 1 || m > kMaxPoints) return Status::bad_count;
    for (std::int64_t k = 0; k <= m; ++k)
        if (!finite_positive(edges[k]) || (k > 0 && !(edges[k] > edges[k - 1]))) return Status::bad_edges;
    double sum = 0.0;
    for (std::int64_t k = 0; k < m; ++k) {
        if (!std::isfinite(shares[k]) || !(shares[k] >= 0.0)) return Status::bad_shares;
        sum += shares[k];
    }
    if (!(std::fabs(sum - 1.0) <= kShareSumTolerance)) return Status::bad_shares;
    return guard([&] {
        const std::size_t n = static_cast<std::size_t>(m);
        return PowerClasses::build(std::vector<double>(edges, edges + n + 1), std::vector<double>(shares, shares + n),
                                   std::vector<double>(n, 0.0), out);
    });
}

Status make_power_law(double dmin, double dmax, double q, ShapePtr& out) noexcept {
    if (!finite_positive(dmin) || !finite_positive(dmax) || !(dmax > dmin) || !std::isfinite(q))
        return Status::invalid_value;
    if (!(std::fabs(q) <= kPowerLawExponentMax) || !(dmax / dmin <= kDiameterRatioMax)) return Status::out_of_range;
    return guard([&] { return PowerClasses::build({dmin, dmax}, {1.0}, {q}, out); });
}

}  // namespace rcpack
