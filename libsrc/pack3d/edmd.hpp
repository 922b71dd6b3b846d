// SPDX-License-Identifier: MIT
// The event-driven core: hard spheres of equal mass (m = 1) in a periodic
// cube of side L, radii growing as r_i(t) = r0_i (1 + growth t) (Lubachevsky
// & Stillinger; Kansal, Torquato & Stillinger 2002 for polydisperse sizes).
//
// Events: one predicted event per sphere in an indexed binary heap
// (event_heap.hpp): the earliest collision with a sphere of its neighbour
// list (neighbours.hpp), or the time it reaches the edge of its bounding
// sphere, whichever is first. A predicted collision stores the partner's
// collision counter; when it comes up and the partner has collided since,
// it is stale and the sphere's event is predicted again. Positions are
// advanced lazily: each sphere keeps its position at its own local time
// (that of its last collision or of the last synchronisation).
//
// Collisions: in the pair's normal direction n (from i to j), with u_n the
// rate at which the pair separates and sigma' the rate at which its contact
// distance grows, u_n' = 2 sigma' - u_n: each sphere gets -/+(sigma' - u_n) n.
// (sigma' - u_n is floored at 1e-9 sigma', so that a grazing pair, u_n =
// sigma' to rounding, still separates.) Each collision adds
// sigma' (sigma' - u_n) of kinetic energy, tracked exactly; the virial of
// the elastic part of the impulse, sigma (-u_n), and the time integral of
// the kinetic energy are accumulated for the reduced pressure.
//
// A sphere reaching the edge of its bounding sphere gets a new one, centred
// where it is, and a new list (Donev's transfer: it leaves its old
// neighbours' lists and joins its new ones'; the other spheres' bounding
// spheres and events stay as they are). Skins s_i = kappa (r_i + mean
// radius), kappa = skin max(1, 0.55 / phi) at the time of the transfer. When
// a list would outgrow its room, every list is built again (every sphere
// moved to the present, new bounding spheres, every event predicted again),
// as at the start.
#pragma once

#include <cstdint>
#include <vector>

#include "pack3d/event_heap.hpp"
#include "pack3d/grid.hpp"
#include "pack3d/kinematics.hpp"
#include "pack3d/neighbours.hpp"

namespace rcpack::pack3d {

// Eight doubles in this order (Edmd::coefficients loads them in pairs).
struct Sphere {
    double x[3];  // position at local time t (in [0, L)^3 after a move)
    double t;
    double v[3];
    double r0;    // radius at time 0 of this epoch
};
static_assert(sizeof(Sphere) == 8 * sizeof(double), "Sphere: eight doubles, no padding");

class Edmd {
public:
    enum class Kind { collision, transfer, rebuild, none };
    struct Step {
        Kind kind;
        std::int32_t i, j;  // the colliding pair, or the sphere that reached its bounding sphere's edge
        double time;
    };

    // n >= 2 spheres at time 0: positions (3n, in [0, L)^3, not overlapping),
    // radii, velocities (3n); radius_i(t) = r0_i (1 + growth t); bounding
    // skins s_i = skin (r_i + mean radius), capped so that rho_i <= L/4
    // (the caller makes sure every radius stays below L/5). May throw
    // std::bad_alloc.
    void init(std::int32_t n, double box, const double* pos, const double* r0, const double* vel, double growth,
              double skin);

    // Processes events up to and including the next collision or list
    // rebuild at a time <= limit; none if there is no such event (the clock
    // then stays where it was).
    Step step(double limit = kNever);
    // Every sphere to the current time (positions wrapped into the box).
    void sync();
    // Moves the clock to t >= now (no event may lie before t: after step(t)
    // returned none) and syncs.
    void advance_clock_to(double t);
    // Syncs, multiplies every velocity by f and predicts every event again.
    void scale_velocities(double f);
    // Syncs, sets every velocity (3n) and predicts every event again.
    void set_velocities(const double* vel);
    // Syncs and moves the time origin to now: r0_i <- r_i(now), growth <-
    // growth / (1 + growth now), so that radii and their rates are unchanged
    // (keeps the clock small, and its rounding with it, over a long run).
    void rebase();
    // The renormalisation of the protocol in one pass: rebase, then every
    // velocity scaled so that the kinetic energy is ke_target (the energy
    // recomputed from the velocities), then every event predicted again.
    // Returns the kinetic energy before the scaling.
    double renormalise(double ke_target);
    // Reduced pressure PV/(NkT) = 1 + virial / (2 integral of KE dt) since
    // the last reset_window, and the reset.
    double window_pressure() const;
    double window_duration() const { return now_ - window_start_; }
    void reset_window();

    std::int32_t size() const { return n_; }
    double box() const { return box_; }
    double now() const { return now_; }
    double elapsed() const { return elapsed_ + now_; }  // time since init, across rebases
    double growth() const { return growth_; }
    double kinetic_energy() const { return ke_; }   // tracked through collisions
    double kinetic_energy_recomputed() const;       // 1/2 sum v^2
    double radius(std::int32_t i) const { return s_[i].r0 * gnow_; }
    double radius_rate(std::int32_t i) const { return s_[i].r0 * growth_; }
    void position(std::int32_t i, double* x) const;  // at now, in [0, L)^3
    const double* velocity(std::int32_t i) const { return s_[i].v; }
    double volume_fraction() const;
    std::int64_t collisions() const { return collisions_; }
    std::int64_t rebuilds() const { return rebuilds_; }    // every list built again (after the first)
    std::int64_t transfers() const { return transfers_; }  // one sphere's list renewed
    std::int64_t neighbour_entries() const { return nbl_.entries(); }
    // Largest overlap of any pair now, relative to its contact distance
    // (O(n^2): tests and checks; <= 0 when no pair overlaps).
    double max_overlap_brute() const;
    std::size_t bytes() const;

private:
    struct Event {
        std::int32_t partner;  // >= 0 a sphere, -1 the bounding sphere's edge, -2 nothing
        std::uint32_t partner_count;
    };
    double predict(std::int32_t i, bool moved);  // time from now; sets ev_[i] (moved: new velocity, exit_[i] again)
    double escape(std::int32_t i, const double* xi) const;
    void escape_pair(std::int32_t i, std::int32_t j);  // exit_ of both (moved to now)
    // pair_time's coefficients of a (at xa now) and each sphere of list (see edmd.cpp)
    std::size_t coefficients(const Sphere& a, const double* xa, const std::int32_t* list, std::size_t len,
                             double bound);
    void predict_all();
    void rebuild();
    void transfer(std::int32_t i);
    double kappa() const;  // the skin factor now
    void collide(std::int32_t i, std::int32_t j);
    void move(Sphere& s) const;
    void tick(double t);  // clock to t (no moves)
    void shift_origin();  // after a sync

    std::int32_t n_ = 0;
    double box_ = 0.0, inv_box_ = 0.0;
    double growth_ = 0.0, skin_ = 0.0;
    double now_ = 0.0, gnow_ = 1.0, elapsed_ = 0.0;  // gnow_ = 1 + growth now
    double ke_ = 0.0;
    double virial_ = 0.0, ke_integral_ = 0.0, window_start_ = 0.0;
    std::int64_t collisions_ = 0, rebuilds_ = 0, transfers_ = 0;
    double sum_r0_ = 0.0, sum_r03_ = 0.0;  // of r0 and r0^3 (phi and the mean radius in O(1))
    std::vector<Sphere> s_;
    std::vector<Event> ev_;
    std::vector<std::uint32_t> count_;
    std::vector<double> centre_, rho_, times_;
    std::vector<double> coef_;  // scratch of predict: A, B, C of each neighbour (three equal parts)
    std::vector<std::int32_t> pass_;  // scratch of predict: the neighbours (places in the list) that may come first
    std::vector<double> exit_;  // absolute time each sphere reaches its bounding sphere's edge
    EventHeap heap_;
    NeighbourLists nbl_;
    LevelGrid grid_;
};

}  // namespace rcpack::pack3d
