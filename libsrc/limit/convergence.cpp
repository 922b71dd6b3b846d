// SPDX-License-Identifier: MIT
#include "limit/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>

#include "rods/rod_generator.hpp"  // kMaxRods
#include "packing/rod_packing.hpp"

namespace rcpack {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

Status surface_shares(const Distribution& d, std::vector<double>& shares) noexcept {
    const std::vector<Component>& cs = d.components();
    std::vector<double> w;
    try {
        w.assign(cs.size(), 0.0);
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    // log(v / d32) = log v - log d43 + sigma^2, normalised by its maximum, so
    // that neither extreme volumes nor extreme diameters under- or overflow.
    double lmax = -kInf;
    for (std::size_t i = 0; i < cs.size(); ++i)
        if (cs[i].volume > 0.0) {
            w[i] = std::log(cs[i].volume) - std::log(cs[i].d43) + cs[i].sigma * cs[i].sigma;
            lmax = std::max(lmax, w[i]);
        }
    if (lmax == -kInf) return Status::empty_distribution;
    double sum = 0.0;
    for (std::size_t i = 0; i < cs.size(); ++i) {
        w[i] = cs[i].volume > 0.0 ? std::exp(w[i] - lmax) : 0.0;
        sum += w[i];
    }
    for (double& x : w) x /= sum;
    shares.swap(w);
    return Status::ok;
}

Status component_rods(const Distribution& d, std::int64_t n, std::int64_t* counts) noexcept {
    if (n < 1 || n > kMaxRods) return Status::n_out_of_range;
    std::vector<double> s;
    if (const Status st = surface_shares(d, s); st != Status::ok) return st;
    for (std::size_t i = 0; i < s.size(); ++i)
        counts[i] = std::llround(static_cast<double>(n) * s[i]);  // <= n: no overflow
    return Status::ok;
}

Status resolution_rods(const Distribution& d, double& n_res) noexcept {
    std::vector<double> s;
    if (const Status st = surface_shares(d, s); st != Status::ok) return st;
    const std::vector<Component>& cs = d.components();
    double vmax = 0.0, vsum = 0.0;  // volume shares relative to the largest: no overflow
    for (const Component& c : cs) vmax = std::max(vmax, c.volume);
    for (const Component& c : cs) vsum += c.volume / vmax;
    double n = 1.0;
    for (std::size_t i = 0; i < cs.size(); ++i) {
        if (!(cs[i].volume > 0.0) || cs[i].volume / vmax < kResolvedVolumeShare * vsum) continue;
        // Smallest integer N with N s_i >= kResolvedRods, in floating point
        // (exact integers up to 2^53; beyond, far out of any ladder's reach).
        double ni = s[i] > 0.0 ? std::ceil(kResolvedRods / s[i]) : kInf;
        if (ni < 0x1p53) {
            while (ni > 1.0 && (ni - 1.0) * s[i] >= kResolvedRods) ni -= 1.0;
            while (ni * s[i] < kResolvedRods) ni += 1.0;
        }
        n = std::max(n, ni);
    }
    n_res = n;
    return Status::ok;
}

double ladder_rung(std::int64_t n0, int j) {
    const double base = j % 2 == 0 ? static_cast<double>(n0) : std::round(static_cast<double>(n0) * std::sqrt(2.0));
    return std::ldexp(base, j / 2);
}

Status ladder_start(const Distribution& d, double& n0) noexcept {
    double n_res = 0.0;
    if (const Status s = resolution_rods(d, n_res); s != Status::ok) return s;
    n0 = std::max(static_cast<double>(kLadderStartMin), n_res);
    return Status::ok;
}

std::int64_t auto_cap(double n0, std::int64_t memory_rods) noexcept {
    double cap = n0 < 0x1p62 ? ladder_rung(static_cast<std::int64_t>(n0), kAutoCapRung) : 0x1p62;
    cap = std::max(cap, static_cast<double>(kAutoCapMin));
    cap = std::min({cap, static_cast<double>(std::max<std::int64_t>(memory_rods, 1)), static_cast<double>(kMaxRods)});
    return static_cast<std::int64_t>(cap);
}

double lognormal_fit(double s) noexcept {
    if (!(s >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
    if (std::isinf(s)) return 1.0;
    const double pi = 3.14159265358979323846;
    return 1.0 - 0.57 * std::exp(-s) + 0.2135 * std::exp(-0.57 * s / 0.2135) +
           0.0019 * (std::cos(2.0 * pi * (1.0 - std::exp(-0.75 * std::pow(s, 0.7) - 0.025 * std::pow(s, 4.0)))) - 1.0);
}

namespace {

bool ratio_ok(double num, double den, double& q) {
    if (den == 0.0 || num == 0.0) return false;
    q = num / den;
    return q > 0.0 && q < kQMax;
}

// d * sum_{k>=1} prod_{i=1..k} clamp(q + i dq, 0, kQMax): at most a few
// hundred terms, as every factor is <= kQMax = 0.9 (0.9^400 < 1e-18).
double drift_tail(double d, double q, double dq) {
    double term = d, tail = 0.0;
    for (int i = 1; i <= 1000; ++i) {
        const double qi = std::min(std::max(q + i * dq, 0.0), kQMax);
        if (qi == 0.0) break;
        term *= qi;
        tail += term;
        if (std::fabs(term) <= 1e-19 * std::fabs(d)) break;
    }
    return tail;
}

}  // namespace

SubLadderFit fit_subladder(const double* y, int m) {
    SubLadderFit f;
    f.estimate = y[m];
    double qm = 0.0, qm1 = 0.0;
    const double dm = m >= 1 ? y[m] - y[m - 1] : 0.0;
    const double dm1 = m >= 2 ? y[m - 1] - y[m - 2] : 0.0;
    const double dm2 = m >= 3 ? y[m - 2] - y[m - 3] : 0.0;
    if (m >= 2 && ratio_ok(dm, dm1, qm)) {
        f.aitken_ok = true;
        f.aitken = y[m] + dm * qm / (1.0 - qm);
        if (m >= 3 && ratio_ok(dm1, dm2, qm1)) {
            f.drift_ok = true;
            f.drift = y[m] + drift_tail(dm, qm, qm - qm1);
        }
    }
    if (f.drift_ok)
        f.estimate = f.drift;
    else if (f.aitken_ok)
        f.estimate = f.aitken;
    if (f.aitken_ok && f.drift_ok)
        f.model_err = kModelWeight * std::fabs(f.aitken - f.drift);
    else
        f.model_err = kQMax / (1.0 - kQMax) * std::max(std::fabs(dm), std::fabs(dm1));
    return f;
}

namespace {

// Estimate at rung j from its sub-ladder (rungs j, j-2, ..., j % 2).
SubLadderFit fit_at(const std::vector<double>& phi, int j, std::vector<double>& buf) {
    buf.clear();
    for (int i = j % 2; i <= j; i += 2) buf.push_back(phi[static_cast<std::size_t>(i)]);
    return fit_subladder(buf.data(), static_cast<int>(buf.size()) - 1);
}

}  // namespace

bool ladder_estimate(const std::vector<double>& phi, double& estimate, double& err) {
    const int j = static_cast<int>(phi.size()) - 1;
    if (j < kFirstEstimateRung) return false;
    std::vector<double> buf;
    buf.reserve(phi.size());
    const SubLadderFit top = fit_at(phi, j, buf);
    double e = top.model_err;
    for (int i = 1; i <= kWindow; ++i) e = std::max(e, std::fabs(top.estimate - fit_at(phi, j - i, buf).estimate));
    estimate = top.estimate;
    err = std::max(kSafety * e, kErrFloor);
    return true;
}

Status phi_converged(const Distribution& d, double f, double tol, std::int64_t n_max, ConvergedResult& out,
                     std::vector<Rung>* trace, PlanCache* cache) noexcept {
    try {
        double n0d = 0.0;
        if (const Status s = ladder_start(d, n0d); s != Status::ok) return s;
        if (trace) trace->clear();
        if (n0d > static_cast<double>(n_max)) {
            // Not even the first rung fits: phi of n_max rods, no error bar.
            double p = 0.0;
            if (const Status s = phi_of(d, n_max, f, p, nullptr, cache); s != Status::ok) return s;
            if (trace) trace->push_back({n_max, p, false, p, kInf});
            out = {p, kInf, n_max, false};
            return Status::ok;
        }
        const std::int64_t n0 = static_cast<std::int64_t>(n0d);
        std::vector<double> phis;
        ConvergedResult r;
        for (int j = 0;; ++j) {
            const double nd = ladder_rung(n0, j);
            if (nd > static_cast<double>(n_max)) break;
            const std::int64_t n = static_cast<std::int64_t>(nd);
            double p = 0.0;
            if (const Status s = phi_of(d, n, f, p, nullptr, cache); s != Status::ok) return s;
            phis.push_back(p);
            double est = p, err = kInf;
            const bool has = ladder_estimate(phis, est, err);
            if (trace) trace->push_back({n, p, has, est, err});
            r = {est, err, n, has && err <= tol};
            if (r.converged) break;
        }
        out = r;
        return Status::ok;
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
}

}  // namespace rcpack
