#include "shape.hpp"

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <new>

#include "component.hpp"  // kDiameterRatioMax
#include "normal.hpp"
#include "special.hpp"

namespace rcpack {

using special::power_integral;
using LD = long double;

// ---- Bracket searches shared by the smooth shapes --------------------------

double Shape::lower_bound(double p) const {
    double L = ref_;
    for (int i = 0; i < 4000 && !(eval(L, false).value <= 0.5 * p); ++i) L *= 0.0625;
    return L;
}

double Shape::upper_bound(double q) const {
    double L = ref_;
    for (int i = 0; i < 4000 && !(eval(L, true).value <= 0.5 * q); ++i) L *= 4.0;
    return L;
}

namespace {

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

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

    Eval eval(double L, bool upper) const override {
        const std::size_t m = c_.size();
        if (!(L < e_[m])) return {upper ? 0.0 : 1.0, 0.0};
        if (L < e_[0]) {
            const LD e0 = e_[0], Ll = L;
            const LD v = upper ? G_[0] + (e0 - Ll) * (e0 + Ll) * Va_[0] : Ll * Ll * Va_[0];
            return {static_cast<double>(v / S_), static_cast<double>(2.0L * Ll * Va_[0] / S_)};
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
        return {static_cast<double>(v / S_), static_cast<double>(dens)};
    }

    double lower_bound(double p) const override {  // F(L) <= L^2 Va[0] / Sb[m]
        return 0.5 * std::sqrt(p * static_cast<double>(S_ / Va_[0]));
    }
    double upper_bound(double) const override { return e_.back(); }
    std::size_t kink_count() const override { return e_.size(); }
    void kinks(std::vector<double>& out) const override { out.insert(out.end(), e_.begin(), e_.end()); }

private:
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
    s.S_ = s.Sb_[m];
    s.d32_ = std::ldexp(static_cast<double>(1.0L / s.S_), s.exp2_);
    s.d43_ = std::ldexp(static_cast<double>(d43), s.exp2_);
    s.lo_ = e_lo;
    s.hi_ = e_hi;
    s.ref_ = static_cast<double>(1.0L / s.S_);
    out = std::move(sh);
    return Status::ok;
}

// ---- Sample: Eq. 30 with prefix sums ---------------------------------------
//
// Diameters D_0 < ... < D_{m-1} with number weights a_i, mu2 = sum a_i D_i^2:
//   P[k] = sum_{i<k} a_i D_i^2 / mu2,  N[k] = sum_{i>=k} a_i / mu2,
//   G[k] = sum_{i>=k} a_i (D_i^2 - D_k^2) / mu2 = G[k+1] + (D_{k+1}^2 - D_k^2) N[k+1];
// with k the first index with D_k > L:
//   F = P[k] + L^2 N[k],  Q = G[k] + (D_k - L)(D_k + L) N[k],  dF/dL = 2 L N[k].
class Sample final : public Shape {
public:
    static Status build(std::int64_t n, const double* d, const double* w, ShapePtr& out);

    Eval eval(double L, bool upper) const override {
        const std::size_t m = D_.size();
        const std::size_t k = static_cast<std::size_t>(std::upper_bound(D_.begin(), D_.end(), L) - D_.begin());
        const double dens = 2.0 * L * N_[k];
        if (upper) return {k < m ? G_[k] + (D_[k] - L) * (D_[k] + L) * N_[k] : 0.0, dens};
        return {P_[k] + L * L * N_[k], dens};
    }
    double lower_bound(double p) const override { return 0.5 * std::sqrt(p / N_[0]); }
    double upper_bound(double) const override { return D_.back(); }
    std::size_t kink_count() const override { return D_.size(); }
    void kinks(std::vector<double>& out) const override { out.insert(out.end(), D_.begin(), D_.end()); }
    bool piecewise_quadratic() const override { return true; }
    void points(std::vector<std::pair<double, double>>& out) const override {
        out.reserve(out.size() + D_.size());
        for (std::size_t i = 0; i < D_.size(); ++i) out.emplace_back(D_[i], surf_[i]);
    }

private:
    std::vector<double> D_, P_, N_, G_, surf_;
};

Status Sample::build(std::int64_t n, const double* d, const double* w, ShapePtr& out) {
    std::vector<std::pair<double, double>> pts;
    double wmax = 0.0;
    for (std::int64_t i = 0; i < n; ++i) wmax = std::max(wmax, w ? w[i] : 1.0);
    if (!(wmax > 0.0)) return Status::bad_sample;
    pts.reserve(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i) {
        const double wi = w ? w[i] : 1.0;
        if (wi > 0.0) pts.emplace_back(d[i], wi / wmax);
    }
    std::sort(pts.begin(), pts.end());
    std::size_t m = 0;  // merge equal diameters
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (m > 0 && pts[m - 1].first == pts[i].first)
            pts[m - 1].second += pts[i].second;
        else
            pts[m++] = pts[i];
    }
    pts.resize(m);
    if (!(pts.back().first / pts.front().first <= kDiameterRatioMax)) return Status::out_of_range;
    auto sh = std::make_shared<Sample>();
    Sample& s = *sh;
    s.exp2_ = std::ilogb(pts.back().first);
    s.D_.resize(m);
    s.P_.assign(m + 1, 0.0);
    s.N_.assign(m + 1, 0.0);
    s.G_.assign(m, 0.0);
    s.surf_.resize(m);
    LD mu2 = 0.0L, mu3 = 0.0L, mu4 = 0.0L;
    for (std::size_t i = 0; i < m; ++i) {
        const LD D = s.D_[i] = std::ldexp(pts[i].first, -s.exp2_), a = pts[i].second;
        mu2 += a * D * D;
        mu3 += a * D * D * D;
        mu4 += a * D * D * D * D;
    }
    LD acc = 0.0L;
    for (std::size_t i = 0; i < m; ++i) {
        const LD D = s.D_[i];
        s.surf_[i] = static_cast<double>(pts[i].second * D * D / mu2);
        acc += pts[i].second * D * D / mu2;
        s.P_[i + 1] = static_cast<double>(acc);
    }
    acc = 0.0L;
    LD g = 0.0L;
    for (std::size_t i = m; i-- > 0;) {
        if (i + 1 < m) {
            const LD a = s.D_[i], b = s.D_[i + 1];
            g += (b - a) * (b + a) * static_cast<LD>(s.N_[i + 1]);
        }
        acc += pts[i].second / mu2;
        s.N_[i] = static_cast<double>(acc);
        s.G_[i] = static_cast<double>(g);
    }
    s.d32_ = std::ldexp(static_cast<double>(mu3 / mu2), s.exp2_);
    s.d43_ = std::ldexp(static_cast<double>(mu4 / mu3), s.exp2_);
    s.lo_ = pts.front().first;
    s.hi_ = pts.back().first;
    s.ref_ = static_cast<double>(mu3 / mu2);
    out = std::move(sh);
    return Status::ok;
}

// ---- Rosin-Rammler by volume ------------------------------------------------
//
// g(D) = (k/x) (D/x)^(k-1) exp(-(D/x)^k). With tau = (L/x)^k, a1 = 1 - 1/k,
// a3 = 1 - 3/k and beta = (L/x)^2 Gamma(a3, tau) / Gamma(a1) (= (L/2) dF/dL):
//   F = P(a1, tau) + beta,   Q = Q(a1, tau) - beta,   1/d32 = Gamma(a1) / x,
// P, Q the regularised incomplete gamma functions. Q subtracts: beta -> Q(a1)
// (1 - 2/(k tau)) far out, so at most log2(k tau / 2) bits cancel (13 at
// k = 30, tau = 745 where Q underflows); everything is in long double.
class RosinRammler final : public Shape {
public:
    RosinRammler(double x, double k) : k_(k), a1_(1.0L - 1.0L / k), gamma3_(1.0L - 3.0L / k) {
        exp2_ = std::ilogb(x);
        x_ = std::ldexp(x, -exp2_);
        g1_ = boost::math::tgamma(a1_, detail::NoThrow());
        d32_ = static_cast<double>(x / g1_);
        d43_ = static_cast<double>(x * boost::math::tgamma(1.0L + 1.0L / k_, detail::NoThrow()));
        lo_ = hi_ = d43_;
        ref_ = x_;
    }

    Eval eval(double L, bool upper) const override {
        if (!(L > 0.0)) return {upper ? 1.0 : 0.0, 0.0};
        const LD r = static_cast<LD>(L) / x_;
        const LD tau = std::exp(k_ * std::log(r));
        const LD beta = r * r * gamma3_(tau) / g1_;
        const double dens = static_cast<double>(2.0L * beta / L);
        if (!upper) return {static_cast<double>(boost::math::gamma_p(a1_, tau, detail::NoThrow()) + beta), dens};
        const LD q = boost::math::gamma_q(a1_, tau, detail::NoThrow()) - beta;
        return {q > 0.0L ? static_cast<double>(q) : 0.0, dens};
    }

private:
    LD k_, a1_;
    special::UpperGamma gamma3_;  // Gamma(1 - 3/k, .)
    LD x_ = 1.0L, g1_ = 1.0L;
};

// ---- Gaussian by number, truncated at 0 -------------------------------------
//
// z = (D - mean)/sd, A = mean/sd (the truncation at z = -A), zeta = (L - mean)/sd,
// W = L/sd = zeta + A, psi_n the normal partial moments (special.hpp):
//   F = [ I2 + W^2 psi0(zeta) ] / psi2(-A),   Q = [ 2 W psi1(zeta) + psi2(zeta) ] / psi2(-A),
//   dF/dL = 2 W psi0(zeta) / (sd psi2(-A)),   I2 = int_{-A}^{zeta} (z + A)^2 phi(z) dz,
// I2 by Gauss-Legendre on a narrow interval; for zeta <= 0 as
// psi0(y)[(W - m1)^2 + (m2 - m1^2)] - psi2(A), y = -zeta, m_n = psi_n(y)/psi0(y)
// (the first term is int_{-inf}^{zeta}); for zeta > 0 as I2 up to 0 plus
// int_0^zeta (z + A)^2 phi, whose pieces (erf, expm1, Gauss-Legendre or
// erf - zeta phi) are all non-negative.
class Gaussian final : public Shape {
public:
    Gaussian(double mean, double sd) {
        exp2_ = std::ilogb(mean + sd);
        mean_ = std::ldexp(mean, -exp2_);
        sd_ = std::ldexp(sd, -exp2_);
        A_ = static_cast<LD>(mean) / sd;
        n2_ = special::normal_psi(-A_).p2;
        psiA2_ = special::normal_psi(A_).p2;
        const LD p3 = special::normal_psi3_nonpos(-A_), p4 = special::normal_psi4_nonpos(-A_);
        d32_ = static_cast<double>(sd * p3 / n2_);
        d43_ = static_cast<double>(sd * p4 / p3);
        lo_ = hi_ = d43_;
        ref_ = static_cast<double>(mean_ + sd_);
    }

    Eval eval(double L, bool upper) const override {
        if (!(L > 0.0)) return {upper ? 1.0 : 0.0, 0.0};
        const LD W = static_cast<LD>(L) / sd_;
        const LD zeta = (static_cast<LD>(L) - mean_) / sd_;
        const special::NormalPsi p = special::normal_psi(zeta);
        const double dens = static_cast<double>(2.0L * W * p.p0 / (sd_ * n2_));
        if (upper) return {static_cast<double>((2.0L * W * p.p1 + p.p2) / n2_), dens};
        return {static_cast<double>((I2(zeta, W) + W * W * p.p0) / n2_), dens};
    }

private:
    // int_{-A}^{zeta} (z + A)^2 phi(z) dz, W = zeta + A >= 0.
    LD I2(LD zeta, LD W) const {
        if (W * (1.0L + std::max(A_, std::fabs(zeta))) < 1.0L) {
            auto f = [&](LD t) { return W * t * W * t * special::normal_pdf_l(W * t - A_); };
            return W * boost::math::quadrature::gauss<LD, 20>::integrate(f, 0.0L, 1.0L);
        }
        if (zeta <= 0.0L) {
            const special::NormalPsi p = special::normal_psi(-zeta);
            const LD m1 = p.p1 / p.p0, var = p.p2 / p.p0 - m1 * m1;
            const LD r = p.p0 * ((W - m1) * (W - m1) + var) - psiA2_;
            return r > 0.0L ? r : 0.0L;
        }
        const LD left = A_ > 0.0L ? I2(0.0L, A_) : 0.0L;
        const LD m0 = 0.5L * boost::math::erf(zeta * 0.707106781186547524400844362104849039L, detail::NoThrow());
        const LD m1 = -special::normal_pdf_l(0.0L) * std::expm1(-0.5L * zeta * zeta);
        LD m2;
        if (zeta <= 1.5L) {
            auto f = [&](LD z) { return z * z * special::normal_pdf_l(z); };
            m2 = boost::math::quadrature::gauss<LD, 20>::integrate(f, 0.0L, zeta);
        } else {
            m2 = m0 - zeta * special::normal_pdf_l(zeta);
        }
        return left + m2 + 2.0L * A_ * m1 + A_ * A_ * m0;
    }

    LD mean_ = 0.0L, sd_ = 1.0L, A_ = 0.0L, n2_ = 1.0L, psiA2_ = 0.0L;
};

template <class F>
Status guard(F&& f) noexcept {
    try {
        return f();
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    } catch (...) {
        return Status::internal_error;
    }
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

Status make_sample(std::int64_t n, const double* diameters, const double* weights, ShapePtr& out) noexcept {
    if (n < 1 || n > kMaxPoints) return Status::bad_count;
    for (std::int64_t i = 0; i < n; ++i) {
        if (!finite_positive(diameters[i])) return Status::bad_sample;
        if (weights && (!std::isfinite(weights[i]) || !(weights[i] >= 0.0))) return Status::bad_sample;
    }
    return guard([&] { return Sample::build(n, diameters, weights, out); });
}

Status make_rosin_rammler(double x, double k, ShapePtr& out) noexcept {
    if (!finite_positive(x) || !std::isfinite(k) || !(k > 1.0)) return Status::invalid_value;
    if (!(k >= kRosinRammlerUniformityMin && k <= kRosinRammlerUniformityMax)) return Status::out_of_range;
    return guard([&] {
        out = std::make_shared<RosinRammler>(x, k);
        return Status::ok;
    });
}

Status make_gaussian(double mean, double sd, ShapePtr& out) noexcept {
    if (!std::isfinite(mean) || !finite_positive(sd)) return Status::invalid_value;
    if (!(mean >= 0.0) || !(mean <= kGaussianMeanOverSdMax * sd) || !std::isfinite(mean + sd))
        return Status::out_of_range;
    return guard([&] {
        out = std::make_shared<Gaussian>(mean, sd);
        return Status::ok;
    });
}

}  // namespace rcpack
