// SPDX-License-Identifier: MIT
#include "pack3d/edmd.hpp"

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// The coefficients A, B, C of pair_time for a (at xa now) and each sphere of
// list, into coef_ (three equal parts: A, B, C), and into pass_ the places
// in list of those that pass pair_time_below's test against bound (in list
// order; their number returned). Each neighbour is moved to now and
// reduced to the nearest image (near_image); two neighbours at a time where SSE2 is
// there, each lane with the operations of the scalar code in the same order
// (so the same roundings: -ffp-contract=off keeps products and sums apart).
// A neighbour that fails the test against bound fails it against any
// smaller bound (the rounded product is monotone), so the caller need only
// look at those that pass (bound >= 0; -2B > 0 where B < 0).
std::size_t Edmd::coefficients(const Sphere& a, const double* xa, const std::int32_t* list, std::size_t len,
                               double bound) {
    if (len > coef_.size() / 3) {
        coef_.resize(3 * len + 64);
        pass_.resize(len + 64);
    }
    std::int32_t* pass = pass_.data();
    std::size_t passed = 0;
    const std::size_t part = coef_.size() / 3;
    double* ca = coef_.data();
    double* cb = ca + part;
    double* cc = cb + part;
    const double ax = xa[0], ay = xa[1], az = xa[2];
    const double avx = a.v[0], avy = a.v[1], avz = a.v[2], ar0 = a.r0;
    const double now = now_, L = box_, growth = growth_, gnow = gnow_;
    std::size_t k = 0;
#if defined(__SSE2__)
    {
        const __m128d vnow = _mm_set1_pd(now), vl = _mm_set1_pd(L), vh = _mm_set1_pd(0.5 * L),
                      vmh = _mm_set1_pd(-(0.5 * L));
        const __m128d vax = _mm_set1_pd(ax), vay = _mm_set1_pd(ay), vaz = _mm_set1_pd(az);
        const __m128d vavx = _mm_set1_pd(avx), vavy = _mm_set1_pd(avy), vavz = _mm_set1_pd(avz);
        const __m128d var0 = _mm_set1_pd(ar0), vg = _mm_set1_pd(growth), vgn = _mm_set1_pd(gnow);
        const __m128d zero = _mm_setzero_pd(), vm2 = _mm_set1_pd(-2.0), vbound = _mm_set1_pd(bound);
        for (; k + 2 <= len; k += 2) {
            const double* b0 = s_[list[k]].x;  // x[3], t, v[3], r0
            const double* b1 = s_[list[k + 1]].x;
            const __m128d p0 = _mm_loadu_pd(b0), p1 = _mm_loadu_pd(b1);
            const __m128d q0 = _mm_loadu_pd(b0 + 2), q1 = _mm_loadu_pd(b1 + 2);
            const __m128d w0 = _mm_loadu_pd(b0 + 4), w1 = _mm_loadu_pd(b1 + 4);
            const __m128d u0 = _mm_loadu_pd(b0 + 6), u1 = _mm_loadu_pd(b1 + 6);
            const __m128d X = _mm_unpacklo_pd(p0, p1), Y = _mm_unpackhi_pd(p0, p1);
            const __m128d Z = _mm_unpacklo_pd(q0, q1), T = _mm_unpackhi_pd(q0, q1);
            const __m128d VX = _mm_unpacklo_pd(w0, w1), VY = _mm_unpackhi_pd(w0, w1);
            const __m128d VZ = _mm_unpacklo_pd(u0, u1), R0 = _mm_unpackhi_pd(u0, u1);
            const __m128d dtb = _mm_sub_pd(vnow, T);
            const __m128d vx = _mm_sub_pd(VX, vavx), vy = _mm_sub_pd(VY, vavy), vz = _mm_sub_pd(VZ, vavz);
            auto image = [&](__m128d d) {  // near_image
                const __m128d up = _mm_and_pd(_mm_cmpgt_pd(d, vh), vl);
                const __m128d down = _mm_and_pd(_mm_cmplt_pd(d, vmh), vl);
                return _mm_add_pd(_mm_sub_pd(d, up), down);
            };
            const __m128d rx = image(_mm_sub_pd(_mm_add_pd(X, _mm_mul_pd(VX, dtb)), vax));
            const __m128d ry = image(_mm_sub_pd(_mm_add_pd(Y, _mm_mul_pd(VY, dtb)), vay));
            const __m128d rz = image(_mm_sub_pd(_mm_add_pd(Z, _mm_mul_pd(VZ, dtb)), vaz));
            const __m128d rsum = _mm_add_pd(var0, R0);
            const __m128d sd = _mm_mul_pd(rsum, vg), sig = _mm_mul_pd(rsum, vgn);
            const __m128d rv =
                _mm_add_pd(_mm_add_pd(_mm_mul_pd(rx, vx), _mm_mul_pd(ry, vy)), _mm_mul_pd(rz, vz));
            const __m128d vv =
                _mm_add_pd(_mm_add_pd(_mm_mul_pd(vx, vx), _mm_mul_pd(vy, vy)), _mm_mul_pd(vz, vz));
            const __m128d rr =
                _mm_add_pd(_mm_add_pd(_mm_mul_pd(rx, rx), _mm_mul_pd(ry, ry)), _mm_mul_pd(rz, rz));
            const __m128d B = _mm_sub_pd(rv, _mm_mul_pd(sig, sd));
            const __m128d A = _mm_sub_pd(vv, _mm_mul_pd(sd, sd));
            const __m128d C = _mm_sub_pd(rr, _mm_mul_pd(sig, sig));
            _mm_storeu_pd(cb + k, B);
            _mm_storeu_pd(ca + k, A);
            _mm_storeu_pd(cc + k, C);
            // pair_time_below_abc's test against bound
            const __m128d may = _mm_or_pd(
                _mm_cmplt_pd(A, zero),
                _mm_and_pd(_mm_cmplt_pd(B, zero), _mm_cmplt_pd(C, _mm_mul_pd(_mm_mul_pd(vm2, B), vbound))));
            const int bits = _mm_movemask_pd(may);
            pass[passed] = static_cast<std::int32_t>(k);
            passed += bits & 1;
            pass[passed] = static_cast<std::int32_t>(k + 1);
            passed += bits >> 1;
        }
    }
#endif
    for (; k < len; ++k) {
        const Sphere& b = s_[list[k]];
        const double dtb = now - b.t;
        const double vx = b.v[0] - avx, vy = b.v[1] - avy, vz = b.v[2] - avz;
        const double rx = near_image(b.x[0] + b.v[0] * dtb - ax, L);
        const double ry = near_image(b.x[1] + b.v[1] * dtb - ay, L);
        const double rz = near_image(b.x[2] + b.v[2] * dtb - az, L);
        const double rsum = ar0 + b.r0;
        const double sd = rsum * growth, sig = rsum * gnow;
        const double rv = rx * vx + ry * vy + rz * vz;
        const double vv = vx * vx + vy * vy + vz * vz;
        const double rr = rx * rx + ry * ry + rz * rz;
        const double B = rv - sig * sd, A = vv - sd * sd, C = rr - sig * sig;
        cb[k] = B;
        ca[k] = A;
        cc[k] = C;
        pass[passed] = static_cast<std::int32_t>(k);
        passed += (A < 0.0) | ((B < 0.0) & (C < -2.0 * B * bound));
    }
    return passed;
}

// exit_ of i and j (both moved to now) at once: escape() for two spheres,
// in the two lanes of SSE2 where it is there, selecting where escape_time
// branches (the same operations in each lane, so the same values).
void Edmd::escape_pair(std::int32_t i, std::int32_t j) {
#if defined(__SSE2__)
    const Sphere& a = s_[i];
    const Sphere& b = s_[j];
    const double* ci = &centre_[3 * static_cast<std::size_t>(i)];
    const double* cj = &centre_[3 * static_cast<std::size_t>(j)];
    const __m128d vl = _mm_set1_pd(box_), vh = _mm_set1_pd(0.5 * box_), vmh = _mm_set1_pd(-(0.5 * box_));
    const __m128d zero = _mm_setzero_pd();
    auto image = [&](__m128d d) {  // near_image
        const __m128d up = _mm_and_pd(_mm_cmpgt_pd(d, vh), vl);
        const __m128d down = _mm_and_pd(_mm_cmplt_pd(d, vmh), vl);
        return _mm_add_pd(_mm_sub_pd(d, up), down);
    };
    // The positions now as predict() computes them (x + v (now - t)).
    const __m128d vnow = _mm_set1_pd(now_);
    const __m128d dta = _mm_sub_pd(vnow, _mm_set_pd(b.t, a.t));
    __m128d dd = zero, dv = zero, vv = zero;
    for (int d = 0; d < 3; ++d) {
        const __m128d v = _mm_set_pd(b.v[d], a.v[d]);
        const __m128d x = _mm_add_pd(_mm_set_pd(b.x[d], a.x[d]), _mm_mul_pd(v, dta));
        const __m128d r = image(_mm_sub_pd(x, _mm_set_pd(cj[d], ci[d])));
        if (d == 0) {
            dd = _mm_mul_pd(r, r);
            dv = _mm_mul_pd(r, v);
            vv = _mm_mul_pd(v, v);
        } else {
            dd = _mm_add_pd(dd, _mm_mul_pd(r, r));
            dv = _mm_add_pd(dv, _mm_mul_pd(r, v));
            vv = _mm_add_pd(vv, _mm_mul_pd(v, v));
        }
    }
    const __m128d r0 = _mm_set_pd(b.r0, a.r0);
    const __m128d room = _mm_sub_pd(_mm_set_pd(rho_[j], rho_[i]), _mm_mul_pd(r0, _mm_set1_pd(gnow_)));
    const __m128d rdot = _mm_mul_pd(r0, _mm_set1_pd(growth_));
    // escape_time, lane by lane
    const __m128d C = _mm_sub_pd(dd, _mm_mul_pd(room, room));
    const __m128d A = _mm_sub_pd(vv, _mm_mul_pd(rdot, rdot));
    const __m128d B = _mm_add_pd(dv, _mm_mul_pd(room, rdot));
    __m128d D = _mm_sub_pd(_mm_mul_pd(B, B), _mm_mul_pd(A, C));
    D = _mm_andnot_pd(_mm_cmplt_pd(D, zero), D);  // D < 0: 0
    const __m128d sq = _mm_sqrt_pd(D);
    const __m128d out = _mm_cmpgt_pd(B, zero);
    const __m128d negc = _mm_xor_pd(C, _mm_set1_pd(-0.0));
    auto select = [](__m128d m, __m128d x, __m128d y) { return _mm_or_pd(_mm_and_pd(m, x), _mm_andnot_pd(m, y)); };
    const __m128d num = select(out, negc, _mm_sub_pd(sq, B));
    const __m128d den = select(out, _mm_add_pd(B, sq), A);
    __m128d tau = _mm_div_pd(num, den);
    tau = select(_mm_or_pd(out, _mm_cmpgt_pd(A, zero)), tau, _mm_set1_pd(kNever));
    // room <= 0 or C >= 0: 0 (already at the edge)
    tau = _mm_andnot_pd(_mm_or_pd(_mm_cmple_pd(room, zero), _mm_cmpge_pd(C, zero)), tau);
    double t[2];
    _mm_storeu_pd(t, tau);
    exit_[i] = now_ + t[0];
    exit_[j] = now_ + t[1];
#else
    for (const std::int32_t k : {i, j}) {
        const Sphere& a = s_[k];
        const double dta = now_ - a.t;
        const double xk[3] = {a.x[0] + a.v[0] * dta, a.x[1] + a.v[1] * dta, a.x[2] + a.v[2] * dta};
        exit_[k] = now_ + escape(k, xk);
    }
#endif
}

double Edmd::predict(std::int32_t i, bool moved) {
    const Sphere& a = s_[i];
    const double dta = now_ - a.t;
    const double xi[3] = {a.x[0] + a.v[0] * dta, a.x[1] + a.v[1] * dta, a.x[2] + a.v[2] * dta};
    if (moved) exit_[i] = now_ + escape(i, xi);
    double best = exit_[i] - now_;
    std::int32_t partner = best < kNever ? -1 : -2;
    // Two passes: the coefficients of every neighbour, and whether it may come
    // before the bounding sphere's edge, first (no branches, no dependence
    // between neighbours); then, for those that may, the test against the
    // earliest event so far and the root: pair_time_below of each neighbour
    // in list order, as one pass would have it.
    const std::int32_t* list = nbl_.begin(i);
    const std::size_t len = static_cast<std::size_t>(nbl_.end(i) - list);
    const std::size_t passed = coefficients(a, xi, list, len, best);
    const double* ca = coef_.data();
    const double* cb = ca + coef_.size() / 3;
    const double* cc = cb + coef_.size() / 3;
    for (std::size_t m = 0; m < passed; ++m) {
        const std::size_t k = static_cast<std::size_t>(pass_[m]);
        const double tau = pair_time_below_abc(ca[k], cb[k], cc[k], best);
        if (tau < best) {
            best = tau;
            partner = list[k];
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
        const std::int32_t* list = nbl_.begin(i);
        const std::size_t len = static_cast<std::size_t>(nbl_.upper_end(i) - list);
        const std::size_t passed = coefficients(a, xi, list, len, kNever);
        const double* ca = coef_.data();
        const double* cb = ca + coef_.size() / 3;
        const double* cc = cb + coef_.size() / 3;
        for (std::size_t q = 0; q < passed; ++q) {
            const std::size_t m = static_cast<std::size_t>(pass_[q]);
            const std::int32_t k = list[m];
            const double tau = pair_time_below_abc(ca[m], cb[m], cc[m], std::max(times_[i], times_[k]));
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
    escape_pair(i, j);
    heap_.update(i, now_ + predict(i, false));
    heap_.update(j, now_ + predict(j, false));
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
           (centre_.capacity() + rho_.capacity() + times_.capacity() + exit_.capacity() + coef_.capacity()) * 8 +
           pass_.capacity() * 4 + heap_.bytes() + nbl_.bytes() +
           grid_.bytes();
}

}  // namespace rcpack::pack3d
