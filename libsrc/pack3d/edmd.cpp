// SPDX-License-Identifier: MIT
#include "pack3d/edmd.hpp"

#include <algorithm>
#include <cmath>

namespace rcpack::pack3d {

void Edmd::init(std::int32_t n, double box, const double* pos, const double* r0, const double* vel, double growth,
                double skin) {
    n_ = n;
    box_ = box;
    inv_box_ = 1.0 / box;
    growth_ = growth;
    skin_ = skin;
    now_ = 0.0;
    gnow_ = 1.0;
    elapsed_ = 0.0;
    collisions_ = rebuilds_ = transfers_ = 0;
    s_.resize(static_cast<std::size_t>(n));
    ke_ = 0.0;
    sum_r0_ = sum_r03_ = 0.0;
    for (std::int32_t i = 0; i < n; ++i) {
        Sphere& s = s_[i];
        for (int d = 0; d < 3; ++d) {
            s.x[d] = wrap(pos[3 * i + d], box_, inv_box_);
            s.v[d] = vel[3 * i + d];
        }
        s.t = 0.0;
        s.r0 = r0[i];
        sum_r0_ += s.r0;
        sum_r03_ += s.r0 * s.r0 * s.r0;
        ke_ += 0.5 * (s.v[0] * s.v[0] + s.v[1] * s.v[1] + s.v[2] * s.v[2]);
    }
    ev_.assign(static_cast<std::size_t>(n), Event{-2, 0});
    count_.assign(static_cast<std::size_t>(n), 0);
    centre_.resize(3 * static_cast<std::size_t>(n));
    rho_.resize(static_cast<std::size_t>(n));
    times_.resize(static_cast<std::size_t>(n));
    exit_.resize(static_cast<std::size_t>(n));
    heap_.reset(n);
    reset_window();
    rebuild();
    rebuilds_ = 0;
}

void Edmd::move(Sphere& s) const {
    const double dt = now_ - s.t;
    if (dt != 0.0) {
        for (int d = 0; d < 3; ++d) s.x[d] = wrap(s.x[d] + s.v[d] * dt, box_, inv_box_);
        s.t = now_;
    }
}

void Edmd::tick(double t) {
    ke_integral_ += ke_ * (t - now_);
    now_ = t;
    gnow_ = 1.0 + growth_ * t;
}

void Edmd::sync() {
    for (Sphere& s : s_) move(s);
}

void Edmd::advance_clock_to(double t) {
    tick(t);
    sync();
}

inline double Edmd::pair(const Sphere& a, const double* xa, const Sphere& b, double bound) const {
    const double dtb = now_ - b.t;
    const double vx = b.v[0] - a.v[0], vy = b.v[1] - a.v[1], vz = b.v[2] - a.v[2];
    const double rx = near_image(b.x[0] + b.v[0] * dtb - xa[0], box_);
    const double ry = near_image(b.x[1] + b.v[1] * dtb - xa[1], box_);
    const double rz = near_image(b.x[2] + b.v[2] * dtb - xa[2], box_);
    const double rsum = a.r0 + b.r0;
    const double sd = rsum * growth_, sig = rsum * gnow_;
    const double rv = rx * vx + ry * vy + rz * vz;
    const double vv = vx * vx + vy * vy + vz * vz;
    return pair_time_below(rx * rx + ry * ry + rz * rz, rv, vv, sig, sd, bound);
}

double Edmd::escape(std::int32_t i, const double* xi) const {
    const Sphere& a = s_[i];
    // The sphere is within its bounding sphere (radius below L/4) of the
    // centre, both in or near [0, L): the difference is below 1.5 L.
    const double dx = near_image(xi[0] - centre_[3 * i], box_);
    const double dy = near_image(xi[1] - centre_[3 * i + 1], box_);
    const double dz = near_image(xi[2] - centre_[3 * i + 2], box_);
    return escape_time(dx * dx + dy * dy + dz * dz, dx * a.v[0] + dy * a.v[1] + dz * a.v[2],
                       a.v[0] * a.v[0] + a.v[1] * a.v[1] + a.v[2] * a.v[2], rho_[i] - a.r0 * gnow_,
                       a.r0 * growth_);
}

double Edmd::predict(std::int32_t i, bool moved) {
    const Sphere& a = s_[i];
    const double dta = now_ - a.t;
    const double xi[3] = {a.x[0] + a.v[0] * dta, a.x[1] + a.v[1] * dta, a.x[2] + a.v[2] * dta};
    if (moved) exit_[i] = now_ + escape(i, xi);
    double best = exit_[i] - now_;
    std::int32_t partner = best < kNever ? -1 : -2;
    for (const std::int32_t* p = nbl_.begin(i), *e = nbl_.end(i); p != e; ++p) {
        const double tau = pair(a, xi, s_[*p], best);
        if (tau < best) {
            best = tau;
            partner = *p;
        }
    }
    ev_[i] = Event{partner, partner >= 0 ? count_[partner] : 0u};
    return best;
}

// Every event, each pair once.
void Edmd::predict_all() {
    for (std::int32_t i = 0; i < n_; ++i) {
        const Sphere& a = s_[i];
        const double dta = now_ - a.t;
        const double xi[3] = {a.x[0] + a.v[0] * dta, a.x[1] + a.v[1] * dta, a.x[2] + a.v[2] * dta};
        times_[i] = escape(i, xi);
        exit_[i] = now_ + times_[i];
        ev_[i].partner = times_[i] < kNever ? -1 : -2;
    }
    for (std::int32_t i = 0; i < n_; ++i) {
        const Sphere& a = s_[i];
        const double dta = now_ - a.t;
        const double xi[3] = {a.x[0] + a.v[0] * dta, a.x[1] + a.v[1] * dta, a.x[2] + a.v[2] * dta};
        for (const std::int32_t* p = nbl_.begin(i), *e = nbl_.upper_end(i); p != e; ++p) {
            const std::int32_t k = *p;
            const double tau = pair(a, xi, s_[k], std::max(times_[i], times_[k]));
            if (tau < times_[i]) {
                times_[i] = tau;
                ev_[i].partner = k;
            }
            if (tau < times_[k]) {
                times_[k] = tau;
                ev_[k].partner = i;
            }
        }
    }
    for (std::int32_t i = 0; i < n_; ++i) {
        const std::int32_t p = ev_[i].partner;
        ev_[i].partner_count = p >= 0 ? count_[p] : 0u;
        times_[i] += now_;
    }
    heap_.assign(times_.data());
}

double Edmd::kappa() const {
    // Thinner skins as the packing fills: below phi = 0.55 the skin grows as
    // 1/phi (free paths are long and lists short there), above it stays.
    return skin_ * std::max(1.0, 0.55 / volume_fraction());
}

void Edmd::rebuild() {
    sync();
    const double rbar = sum_r0_ * gnow_ / n_, kappa = this->kappa();
    const double cap = 0.25 * box_ * (1.0 - 1e-9);
    for (std::int32_t i = 0; i < n_; ++i) {
        const Sphere& s = s_[i];
        const double r = s.r0 * gnow_;
        rho_[i] = std::min(r + kappa * (r + rbar), cap);
        for (int d = 0; d < 3; ++d) centre_[3 * i + d] = s.x[d];
    }
    nbl_.build(n_, box_, centre_.data(), rho_.data(), grid_);
    predict_all();
    ++rebuilds_;
}

void Edmd::transfer(std::int32_t i) {
    Sphere& a = s_[i];
    move(a);
    const double r = a.r0 * gnow_;
    const double rho = std::min(r + kappa() * (r + sum_r0_ * gnow_ / n_), 0.25 * box_ * (1.0 - 1e-9));
    nbl_.detach(i);
    grid_.remove(i);
    double* c = &centre_[3 * static_cast<std::size_t>(i)];
    for (int d = 0; d < 3; ++d) c[d] = a.x[d];
    rho_[i] = rho;
    grid_.insert(i, c, rho);
    bool full = false;
    grid_.query(c, rho, [&](std::int32_t j) {
        if (j == i || full) return;
        const double* cj = &centre_[3 * static_cast<std::size_t>(j)];
        const double dx = min_image(cj[0] - c[0], box_, inv_box_);
        const double dy = min_image(cj[1] - c[1], box_, inv_box_);
        const double dz = min_image(cj[2] - c[2], box_, inv_box_);
        const double reach = rho + rho_[j];
        if (dx * dx + dy * dy + dz * dz < reach * reach * (1.0 + 1e-9)) full = !nbl_.add(i, j);
    });
    if (full) {
        rebuild();
        return;
    }
    ++transfers_;
    heap_.update(i, now_ + predict(i, true));
}

void Edmd::collide(std::int32_t i, std::int32_t j) {
    Sphere& a = s_[i];
    Sphere& b = s_[j];
    move(a);
    move(b);
    double n[3];
    double r2 = 0.0;
    for (int d = 0; d < 3; ++d) {
        n[d] = min_image(b.x[d] - a.x[d], box_, inv_box_);
        r2 += n[d] * n[d];
    }
    const double inv_r = 1.0 / std::sqrt(r2);
    double un = 0.0;
    for (int d = 0; d < 3; ++d) {
        n[d] *= inv_r;
        un += (b.v[d] - a.v[d]) * n[d];
    }
    const double rsum = a.r0 + b.r0;
    const double sd = rsum * growth_;
    double delta = sd - un;
    if (sd > 0.0) delta = std::max(delta, 1e-9 * sd);
    else delta = std::max(delta, 0.0);
    for (int d = 0; d < 3; ++d) {
        a.v[d] -= delta * n[d];
        b.v[d] += delta * n[d];
    }
    ke_ += delta * (un + delta);
    virial_ -= rsum * gnow_ * un;
    ++count_[i];
    ++count_[j];
    ++collisions_;
    heap_.update(i, now_ + predict(i, true));
    heap_.update(j, now_ + predict(j, true));
}

Edmd::Step Edmd::step(double limit) {
    for (;;) {
        const std::int32_t i = heap_.top();
        const double t = heap_.top_time();
        if (!(t <= limit) || !(t < kNever)) return Step{Kind::none, -1, -1, now_};
        const Event e = ev_[i];
        if (e.partner >= 0 && count_[e.partner] != e.partner_count) {  // stale
            heap_.update(i, now_ + predict(i, false));
            continue;
        }
        tick(t);
        if (e.partner >= 0) {
            collide(i, e.partner);
            return Step{Kind::collision, i, e.partner, t};
        }
        const std::int64_t before = rebuilds_;
        transfer(i);
        return Step{rebuilds_ > before ? Kind::rebuild : Kind::transfer, i, -1, t};
    }
}

void Edmd::scale_velocities(double f) {
    sync();
    ke_ = 0.0;
    for (Sphere& s : s_) {
        for (double& v : s.v) v *= f;
        ke_ += 0.5 * (s.v[0] * s.v[0] + s.v[1] * s.v[1] + s.v[2] * s.v[2]);
    }
    predict_all();
}

void Edmd::set_velocities(const double* vel) {
    sync();
    ke_ = 0.0;
    for (std::int32_t i = 0; i < n_; ++i) {
        Sphere& s = s_[i];
        for (int d = 0; d < 3; ++d) s.v[d] = vel[3 * i + d];
        ke_ += 0.5 * (s.v[0] * s.v[0] + s.v[1] * s.v[1] + s.v[2] * s.v[2]);
    }
    predict_all();
}

void Edmd::shift_origin() {
    sum_r0_ = sum_r03_ = 0.0;
    for (Sphere& s : s_) {
        s.r0 *= gnow_;
        s.t = 0.0;
        sum_r0_ += s.r0;
        sum_r03_ += s.r0 * s.r0 * s.r0;
    }
    growth_ /= gnow_;
    window_start_ -= now_;
    elapsed_ += now_;
    now_ = 0.0;
    gnow_ = 1.0;
}

void Edmd::rebase() {
    sync();
    shift_origin();
    predict_all();
}

double Edmd::renormalise(double ke_target) {
    sync();
    shift_origin();
    const double ke = kinetic_energy_recomputed();
    const double f = std::sqrt(ke_target / ke);
    ke_ = 0.0;
    for (Sphere& s : s_) {
        for (double& v : s.v) v *= f;
        ke_ += 0.5 * (s.v[0] * s.v[0] + s.v[1] * s.v[1] + s.v[2] * s.v[2]);
    }
    predict_all();
    return ke;
}

double Edmd::window_pressure() const {
    return ke_integral_ > 0.0 ? 1.0 + virial_ / (2.0 * ke_integral_) : 1.0;
}

void Edmd::reset_window() {
    virial_ = 0.0;
    ke_integral_ = 0.0;
    window_start_ = now_;
}

double Edmd::kinetic_energy_recomputed() const {
    double k = 0.0;
    for (const Sphere& s : s_) k += 0.5 * (s.v[0] * s.v[0] + s.v[1] * s.v[1] + s.v[2] * s.v[2]);
    return k;
}

void Edmd::position(std::int32_t i, double* x) const {
    const Sphere& s = s_[i];
    const double dt = now_ - s.t;
    for (int d = 0; d < 3; ++d) x[d] = wrap(s.x[d] + s.v[d] * dt, box_, inv_box_);
}

double Edmd::volume_fraction() const {
    return 4.18879020478639098462 * sum_r03_ * gnow_ * gnow_ * gnow_ * inv_box_ * inv_box_ * inv_box_;
}

double Edmd::max_overlap_brute() const {
    double worst = -kNever;
    std::vector<double> x(3 * static_cast<std::size_t>(n_));
    for (std::int32_t i = 0; i < n_; ++i) position(i, &x[3 * i]);
    for (std::int32_t i = 0; i < n_; ++i)
        for (std::int32_t j = i + 1; j < n_; ++j) {
            double r2 = 0.0;
            for (int d = 0; d < 3; ++d) {
                const double dx = min_image(x[3 * j + d] - x[3 * i + d], box_, inv_box_);
                r2 += dx * dx;
            }
            const double sig = radius(i) + radius(j);
            worst = std::max(worst, (sig - std::sqrt(r2)) / sig);
        }
    return worst;
}

std::size_t Edmd::bytes() const {
    return s_.capacity() * sizeof(Sphere) + ev_.capacity() * sizeof(Event) + count_.capacity() * 4 +
           (centre_.capacity() + rho_.capacity() + times_.capacity() + exit_.capacity()) * 8 + heap_.bytes() + nbl_.bytes() +
           grid_.bytes();
}

}  // namespace rcpack::pack3d
