// SPDX-License-Identifier: MIT
// The Rosin-Rammler (RRSB, Weibull) component kind, by volume.
#include "distribution/shape.hpp"

#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <limits>

#include "common/normal.hpp"  // detail::NoThrow
#include "distribution/shape_detail.hpp"
#include "common/special.hpp"

using LD = long double;

namespace rcpack {

using shape_detail::finite_positive;
using shape_detail::guard;
using shape_detail::without_derivatives;

namespace {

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
        // By number (density g / D^3): with tau = (D/x)^k the number CDF is
        // P(a3, tau), a3 = 1 - 3/k, and 1/mu3 = Gamma(a3) / x^3; no finite
        // total for k <= 3 (log_mu3_ stays -inf).
        if (k > 3.0) {
            a3_ = 1.0L - 3.0L / k;
            log_mu3_ = static_cast<double>(3.0L * std::log(x_) - boost::math::lgamma(a3_, detail::NoThrow()));
        }
    }

    // x tau^(1/k), tau = P^-1(a3, p) (Q^-1(a3, 1 - p) for p >= 1/2); tau in
    // double (within a few ulps), or in long double where it falls below
    // the normal doubles (small p with k near 3: tau ~ p^(1/a3)).
    double number_quantile(double p) const override {
        if (!number_finite()) return std::numeric_limits<double>::quiet_NaN();
        const double a3 = static_cast<double>(a3_);
        if (p >= 0.5) {
            const double tau = boost::math::gamma_q_inv(a3, 1.0 - p, detail::NoThrow());
            return static_cast<double>(x_ * std::exp(std::log(static_cast<LD>(tau)) / k_));
        }
        LD tau = boost::math::gamma_p_inv(a3, p, detail::NoThrow());
        if (!(tau >= 0x1p-1000L)) tau = boost::math::gamma_p_inv(static_cast<LD>(a3), static_cast<LD>(p), detail::NoThrow());
        return static_cast<double>(x_ * std::exp(std::log(tau) / k_));
    }

    Eval eval(double L, bool upper, double w) const override {
        if (!(L > 0.0)) return without_derivatives(upper ? w : 0.0, 0.0);
        const LD r = static_cast<LD>(L) / x_;
        const LD tau = std::exp(k_ * std::log(r));
        const LD beta = r * r * gamma3_(tau) / g1_;
        const double dens = static_cast<double>(2.0L * beta / L);
        if (!upper) {
            const LD p = boost::math::gamma_p(a1_, tau, detail::NoThrow()) + beta;
            return without_derivatives(w * static_cast<double>(p), w * dens);
        }
        const LD q = boost::math::gamma_q(a1_, tau, detail::NoThrow()) - beta;
        return without_derivatives(w * (q > 0.0L ? static_cast<double>(q) : 0.0), w * dens);
    }

private:
    LD k_, a1_;
    special::UpperGamma gamma3_;  // Gamma(1 - 3/k, .)
    LD x_ = 1.0L, g1_ = 1.0L;
    LD a3_ = 0.0L;  // 1 - 3/k where k > 3
};

}  // namespace

Status make_rosin_rammler(double x, double k, ShapePtr& out) noexcept {
    if (!finite_positive(x) || !std::isfinite(k) || !(k > 1.0)) return Status::invalid_value;
    if (!(k >= kRosinRammlerUniformityMin && k <= kRosinRammlerUniformityMax)) return Status::out_of_range;
    return guard([&] {
        out = std::make_shared<RosinRammler>(x, k);
        return Status::ok;
    });
}

}  // namespace rcpack
