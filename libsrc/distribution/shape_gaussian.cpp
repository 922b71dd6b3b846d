// SPDX-License-Identifier: MIT
// The Gaussian-by-number component kind, truncated at D = 0.
#include "distribution/shape.hpp"

#include <boost/math/quadrature/gauss.hpp>
#include <cmath>

#include "common/normal.hpp"
#include "distribution/shape_detail.hpp"
#include "common/special.hpp"

using LD = long double;

namespace rcpack {

using shape_detail::finite_positive;
using shape_detail::guard;
using shape_detail::without_derivatives;

namespace {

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
        // mu3 = sd^3 psi3(-A) / psi0(-A): the truncated normal's moment.
        n0_ = special::normal_psi(-A_).p0;
        log_mu3_ = static_cast<double>(3.0L * std::log(sd_) + std::log(p3 / n0_));
    }

    // The truncated normal's quantile: a fraction p of its mass n0 =
    // Phi(A) above z = -A. Upper half (from q = 1 - p): Phic(zeta) = q n0,
    // zeta >= 0 there (the truncation moves the median up), D = mean + sd
    // zeta without cancellation. Lower half: W = zeta + A = D / sd from the
    // inverse normal where that does not cancel, else by Newton's method on
    // P(-A < Z <= W - A) = p n0 in long double (the interval probability is
    // accurate where it is narrow: W near 0 keeps its digits however small
    // p is).
    double number_quantile(double p) const override {
        if (p >= 0.5) {
            const double zeta = normal_q_inv(static_cast<double>(static_cast<LD>(1.0 - p) * n0_));
            return static_cast<double>(mean_ + sd_ * zeta);
        }
        const LD target = static_cast<LD>(p) * n0_;
        const LD lower = special::normal_q_l(A_) + target;  // Phi(zeta)
        const double zeta0 = lower < 0.5L ? -normal_q_inv(static_cast<double>(lower))
                                          : normal_q_inv(static_cast<double>(static_cast<LD>(1.0 - p) * n0_));
        LD W = static_cast<LD>(zeta0) + A_;
        // The guess's error relative to W, in ulps: the inverse's
        // (its argument's rounding, min(Phi, Phic) / phi) and the sum's
        // (max(|zeta|, A)). Within 4 W, it is the answer.
        const double w0 = static_cast<double>(W);
        const double u = static_cast<double>(lower);
        const double err = std::min(u, 1.0 - u) / static_cast<double>(special::normal_pdf_l(zeta0)) +
                           std::max(std::fabs(zeta0), static_cast<double>(A_));
        if (w0 > 0.0 && err <= 4.0 * w0) return static_cast<double>(sd_ * W);
        const LD linear = target / special::normal_pdf_l(A_);  // W where the density is flat
        if (!(W > 0.0L) || W * (1.0L + A_) < 0.25L) W = linear;
        // P(-A < Z <= W - A), by its width W where narrow (W - A would round W's digits away).
        auto prob = [&](LD w) {
            if (w * (1.0L + std::max(A_, std::fabs(w - A_))) < 1.0L) {
                auto f = [&](LD t) { return special::normal_pdf_l(w * t - A_); };
                return w * boost::math::quadrature::gauss<LD, 20>::integrate(f, 0.0L, 1.0L);
            }
            return shape_detail::interval_probability_ld(-A_, w - A_);
        };
        for (int i = 0; i < 8; ++i) {
            const LD f = prob(W) - target;
            const LD step = f / special::normal_pdf_l(W - A_);
            LD next = W - step;
            if (!(next > 0.0L)) next = 0.5L * W;
            const bool done = std::fabs(next - W) <= 1e-18L * W;
            W = next;
            if (done) break;
        }
        return static_cast<double>(sd_ * W);
    }

    Eval eval(double L, bool upper, double w) const override {
        if (!(L > 0.0)) return without_derivatives(upper ? w : 0.0, 0.0);
        const LD W = static_cast<LD>(L) / sd_;
        const LD zeta = (static_cast<LD>(L) - mean_) / sd_;
        const special::NormalPsi p = special::normal_psi(zeta);
        const double dens = static_cast<double>(2.0L * W * p.p0 / (sd_ * n2_));
        if (upper) return without_derivatives(w * static_cast<double>((2.0L * W * p.p1 + p.p2) / n2_), w * dens);
        return without_derivatives(w * static_cast<double>((I2(zeta, W) + W * W * p.p0) / n2_), w * dens);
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
    LD n0_ = 1.0L;  // Phi(A): the parent normal's mass above D = 0
};

}  // namespace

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
