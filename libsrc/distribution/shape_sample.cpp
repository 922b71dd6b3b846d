// SPDX-License-Identifier: MIT
// The sample component kind: a set of diameters with number weights, Eq. 30.
#include "distribution/shape.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "distribution/component.hpp"  // kDiameterRatioMax
#include "distribution/shape_detail.hpp"

namespace rcpack {

using LD = long double;

using shape_detail::finite_positive;
using shape_detail::guard;
using shape_detail::without_derivatives;

namespace {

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

    Eval eval(double L, bool upper, double w) const override {
        const std::size_t m = D_.size();
        const std::size_t k = static_cast<std::size_t>(std::upper_bound(D_.begin(), D_.end(), L) - D_.begin());
        const double dens = 2.0 * L * N_[k];
        const double lo = k > 0 ? D_[k - 1] : 0.0, hi = k < m ? D_[k] : HUGE_VAL;
        // d2F/dx2 and d3F/dx3 (4 and 8 L^2 N[k]) not given: mixed with the
        // smooth kinds, the solver's Halley steps would change these rods.
        const double v = upper ? (k < m ? G_[k] + (D_[k] - L) * (D_[k] + L) * N_[k] : 0.0) : P_[k] + L * L * N_[k];
        return without_derivatives(w * v, w * dens, lo, hi);
    }
    // The smallest D_k whose cumulative number weight C[k] = sum_{i<=k} a_i
    // reaches p of the total (from the suffix sums for p >= 1/2: the weight
    // above D_k at most 1 - p of the total).
    double number_quantile(double p) const override {
        const std::size_t m = D_.size();
        if (p < 0.5) {
            const LD t = static_cast<LD>(p) * C_.back();
            const std::size_t k = static_cast<std::size_t>(std::lower_bound(C_.begin(), C_.end(), t) - C_.begin());
            return D_[std::min(k, m - 1)];
        }
        // Above[k] = C[m-1] - C[k], non-increasing: the first k with Above[k] <= t.
        const LD t = static_cast<LD>(1.0 - p) * C_.back();
        const std::size_t k = static_cast<std::size_t>(
            std::lower_bound(A_.begin(), A_.end(), t, [](LD v, LD x) { return v > x; }) - A_.begin());
        return D_[std::min(k, m - 1)];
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
    std::vector<LD> C_, A_;  // number weight up to and including D_k, and above it
};

// The diameters d[0..n) (positive, finite) in ascending order, each
// distinct one with its number of particles: the same points, bit for bit,
// as sorting (d, 1) pairs and merging equal diameters by adding their
// weights of 1 (exact integers), sorting a copy of 8 bytes a diameter (not
// pairs of 16), and none where d is sorted already (as a file's sample
// without weights is: psd_text.hpp).
std::vector<std::pair<double, double>> counted(std::int64_t n, const double* d) {
    const std::size_t m = static_cast<std::size_t>(n);
    std::vector<double> copy;
    if (!std::is_sorted(d, d + m)) {
        copy.assign(d, d + m);
        std::sort(copy.begin(), copy.end());
        d = copy.data();
    }
    std::size_t runs = 0;
    for (std::size_t i = 0; i < m; ++i) runs += i == 0 || d[i] != d[i - 1];
    std::vector<std::pair<double, double>> pts;
    pts.reserve(runs);
    for (std::size_t i = 0; i < m; ++i) {
        if (i > 0 && d[i] == d[i - 1]) pts.back().second += 1.0;
        else pts.emplace_back(d[i], 1.0);
    }
    return pts;
}

Status Sample::build(std::int64_t n, const double* d, const double* w, ShapePtr& out) {
    std::vector<std::pair<double, double>> pts;
    double wmax = 0.0;
    for (std::int64_t i = 0; i < n; ++i) wmax = std::max(wmax, w ? w[i] : 1.0);
    if (!(wmax > 0.0)) return Status::bad_sample;
    if (!w) {
        pts = counted(n, d);
    } else {
        pts.reserve(static_cast<std::size_t>(n));
        for (std::int64_t i = 0; i < n; ++i) {
            const double wi = w[i];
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
        pts.shrink_to_fit();
    }
    const std::size_t m = pts.size();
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
    s.C_.resize(m);
    s.A_.resize(m);
    LD count = 0.0L, above = 0.0L;
    for (std::size_t i = 0; i < m; ++i) s.C_[i] = count += pts[i].second;
    for (std::size_t i = m; i-- > 0;) {
        s.A_[i] = above;
        above += pts[i].second;
    }
    s.log_mu3_ = static_cast<double>(std::log(mu3 / count));
    s.d32_ = std::ldexp(static_cast<double>(mu3 / mu2), s.exp2_);
    s.d43_ = std::ldexp(static_cast<double>(mu4 / mu3), s.exp2_);
    s.lo_ = pts.front().first;
    s.hi_ = pts.back().first;
    s.ref_ = static_cast<double>(mu3 / mu2);
    out = std::move(sh);
    return Status::ok;
}

}  // namespace

Status make_sample(std::int64_t n, const double* diameters, const double* weights, ShapePtr& out) noexcept {
    if (n < 1 || n > kMaxPoints) return Status::bad_count;
    for (std::int64_t i = 0; i < n; ++i) {
        if (!finite_positive(diameters[i])) return Status::bad_sample;
        if (weights && (!std::isfinite(weights[i]) || !(weights[i] >= 0.0))) return Status::bad_sample;
    }
    return guard([&] { return Sample::build(n, diameters, weights, out); });
}

}  // namespace rcpack
