// SPDX-License-Identifier: MIT
#include "pack3d/packer3d.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <numeric>
#include <vector>

#include "pack3d/edmd.hpp"
#include "pack3d/grid.hpp"
#include "pack3d/kinematics.hpp"
#include "pack3d/rng.hpp"

namespace rcpack::pack3d {

namespace {

constexpr double kPi = 3.14159265358979323846;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Random sequential addition, largest first. false if a sphere found no
// place in kMaxTries trials.
bool place_rsa(std::int32_t n, double box, const double* r, Rng& rng, std::vector<double>& pos, LevelGrid& grid) {
    constexpr std::int64_t kMaxTries = 10000000;
    std::vector<std::int32_t> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return r[a] > r[b]; });
    grid.setup(box, r, n);
    const double inv = 1.0 / box;
    for (const std::int32_t i : order) {
        double* c = &pos[3 * static_cast<std::size_t>(i)];
        bool placed = false;
        for (std::int64_t k = 0; k < kMaxTries && !placed; ++k) {
            for (int d = 0; d < 3; ++d) c[d] = box * rng.uniform();
            bool free = true;
            grid.query(c, r[i], [&](std::int32_t j) {
                if (!free) return;
                const double* q = &pos[3 * static_cast<std::size_t>(j)];
                double r2 = 0.0;
                for (int d = 0; d < 3; ++d) {
                    const double dx = min_image(q[d] - c[d], box, inv);
                    r2 += dx * dx;
                }
                const double s = r[i] + r[j];
                if (r2 < s * s) free = false;
            });
            placed = free;
        }
        if (!placed) return false;
        grid.insert(i, c);
    }
    return true;
}

// Maxwell velocities at kT/m = 1: normals, total momentum removed, kinetic
// energy set to exactly 3/2 n.
void maxwell(std::int32_t n, Rng& rng, std::vector<double>& v) {
    double mean[3] = {0.0, 0.0, 0.0};
    for (std::size_t k = 0; k < v.size(); ++k) {
        v[k] = rng.normal();
        mean[k % 3] += v[k];
    }
    for (double& m : mean) m /= n;
    double ke = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k) {
        v[k] -= mean[k % 3];
        ke += 0.5 * v[k] * v[k];
    }
    const double f = std::sqrt(1.5 * n / ke);
    for (double& x : v) x *= f;
}

struct Loop {
    Edmd& md;
    const Options& opt;
    Clock::time_point t0;
    std::int64_t per_window;
    std::int64_t renorms = 0;
    double time0 = 0.0;  // md.elapsed() at the start of the protocol
};

// Runs windows of per_window collisions until a stop. phase 0 (growth to a
// target scale of the radii, scale_target relative to the radii now): stops
// there, never on pressure. Returns the stop, and the last window's
// pressure in p.
Stop run(Loop& lp, int phase, double scale_target, std::int64_t max_collisions, std::int64_t& collisions,
         double& p, bool& reached) {
    Edmd& md = lp.md;
    const std::int32_t n = md.size();
    std::int64_t in_window = 0;
    double scale = 1.0;  // radii now over radii at the start of the phase
    reached = false;
    md.reset_window();
    for (;;) {
        double limit = kNever;
        if (phase == 0) limit = md.growth() > 0.0 ? (scale_target / scale - 1.0) / md.growth() : kNever;
        const Edmd::Step st = md.step(limit);
        if (st.kind == Edmd::Kind::none) {
            if (phase == 0 && limit < kNever) {
                md.advance_clock_to(limit);
                p = md.window_pressure();
                reached = true;
                return Stop::jammed;
            }
            // No event at all (growth 0 and nothing moving): nothing more will happen.
            p = md.window_pressure();
            return Stop::collision_cap;
        }
        if (st.kind != Edmd::Kind::collision) continue;
        ++collisions;
        if (++in_window < lp.per_window) continue;
        // End of a window: pressure, then kinetic energy back to 3/2 n.
        p = md.window_pressure();
        scale *= 1.0 + md.growth() * md.now();
        md.renormalise(1.5 * n);
        md.reset_window();
        ++lp.renorms;
        in_window = 0;
        const double wall = seconds_since(lp.t0);
        if (lp.opt.progress) {
            const Progress pr{phase, collisions, md.volume_fraction(), p, wall};
            if (lp.opt.progress(lp.opt.user, &pr) != 0) return Stop::cancelled;
        }
        if (phase == 1 && p > lp.opt.pressure_max) return Stop::jammed;
        if (collisions >= max_collisions) return Stop::collision_cap;
        if (lp.opt.max_wall_seconds > 0.0 && wall >= lp.opt.max_wall_seconds) return Stop::wall_cap;
        if (phase == 1 && lp.opt.max_time > 0.0 && md.elapsed() - lp.time0 >= lp.opt.max_time) return Stop::time_cap;
    }
}

}  // namespace

Status pack(const double* diameters, std::int64_t n, const Options& opt, double* positions, double* radii,
            Result* result) noexcept {
    if (!diameters || !result) return Status::null_pointer;
    if (n < 2 || n >= (std::int64_t(1) << 31) - 1) return Status::n_out_of_range;
    double vol = 0.0, dmax = 0.0, dsum = 0.0;
    for (std::int64_t i = 0; i < n; ++i) {
        const double d = diameters[i];
        if (!(d > 0.0) || !std::isfinite(d)) return Status::invalid_value;
        vol += kPi / 6.0 * d * d * d;
        dmax = std::max(dmax, d);
        dsum += d;
    }
    if (!std::isfinite(vol) || !(vol > 0.0)) return Status::invalid_value;
    if (!(opt.phi_init > 0.0 && opt.phi_init <= 0.6) || !(opt.growth_rate >= 0.0) ||
        !std::isfinite(opt.growth_rate) || !(opt.pressure_max > 1.0) || !(opt.skin > 0.0 && opt.skin <= 10.0) ||
        !(opt.renorm_interval > 0.0 && opt.renorm_interval <= 1000.0) || opt.max_collisions < 0 ||
        !(opt.max_wall_seconds >= 0.0) || !(opt.max_time >= 0.0))
        return Status::invalid_value;
    if (dmax > kLargestDiameter * std::cbrt(vol)) return Status::n_out_of_range;
    const auto t0 = Clock::now();
    try {
        const std::int32_t m = static_cast<std::int32_t>(n);
        const double phi_start = std::min(opt.phi_init, 0.3);
        const double box = std::cbrt(vol / phi_start);
        std::vector<double> r(static_cast<std::size_t>(m)), pos(3 * static_cast<std::size_t>(m)),
            vel(3 * static_cast<std::size_t>(m));
        for (std::int32_t i = 0; i < m; ++i) r[i] = 0.5 * diameters[i];
        Rng rng(opt.seed);
        std::size_t rsa_bytes = 0;
        {
            LevelGrid grid;
            if (!place_rsa(m, box, r.data(), rng, pos, grid)) return Status::not_converged;
            rsa_bytes = grid.bytes();
        }
        maxwell(m, rng, vel);
        // delta = Gamma sqrt(kT/m) / D0: the mean diameter grows at Gamma.
        const double scale_init = std::cbrt(opt.phi_init / phi_start);
        const double d0 = dsum / n * scale_init;
        Edmd md;
        md.init(m, box, pos.data(), r.data(), vel.data(), opt.growth_rate / d0 * scale_init, opt.skin);
        const std::int64_t per_window = std::max<std::int64_t>(1, std::llround(opt.renorm_interval * n));
        const std::int64_t cap = opt.max_collisions > 0 ? opt.max_collisions : 100000 * n;
        Loop lp{md, opt, t0, per_window};
        Result res;
        double p = 1.0;
        Stop stop = Stop::jammed;
        if (opt.phi_init > phi_start) {
            bool reached = false;
            stop = run(lp, 0, scale_init, cap, res.collisions_init, p, reached);
            if (reached) {
                md.rebase();
                maxwell(m, rng, vel);
                md.set_velocities(vel.data());
            }
        }
        const double time_init = md.elapsed();
        lp.time0 = time_init;
        if (stop == Stop::jammed) {
            bool reached = false;
            stop = run(lp, 1, 0.0, cap, res.collisions, p, reached);
        }
        md.sync();
        res.time = md.elapsed() - time_init;
        res.stop = stop;
        res.jammed = stop == Stop::jammed;
        res.pressure = p;
        res.phi = md.volume_fraction();
        res.box = box;
        res.rebuilds = md.rebuilds();
        res.transfers = md.transfers();
        res.renormalisations = lp.renorms;
        res.mean_neighbours = static_cast<double>(md.neighbour_entries()) / n;
        res.bytes = static_cast<std::int64_t>(md.bytes() + std::max(rsa_bytes, (r.capacity() + pos.capacity() +
                                                                              vel.capacity()) * 8));
        for (std::int32_t i = 0; i < m; ++i) {
            if (positions) md.position(i, positions + 3 * static_cast<std::size_t>(i));
            if (radii) radii[i] = md.radius(i);
        }
        res.wall_seconds = seconds_since(t0);
        *result = res;
        return Status::ok;
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    } catch (...) {
        return Status::internal_error;
    }
}

}  // namespace rcpack::pack3d
