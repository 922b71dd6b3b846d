// The Rosin-Rammler (RRSB, Weibull) component kind, by volume.
#include "distribution/shape.hpp"

#include <boost/math/special_functions/gamma.hpp>
#include <cmath>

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
