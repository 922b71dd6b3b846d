// SPDX-License-Identifier: MIT
// Random close packing of polydisperse spheres in 3-D by the Lubachevsky-
// Stillinger algorithm as generalised to polydisperse spheres by Kansal,
// Torquato & Stillinger (J. Chem. Phys. 117, 8212 (2002), KTS): event-driven
// molecular dynamics of hard spheres in a periodic box, all of equal mass,
// whose radii grow as r_i(t) = (1 + t delta) r_0,i, so that the size
// distribution stays the same up to a uniform magnification. The reference
// the paper (Farr 2013, section 3.1, Table 2) compares its rod-packing
// estimate with. The event-driven core is edmd.hpp.
//
// The protocol (defaults in Options below):
//  - Units: m = 1 for every sphere, kT = 1 (kinetic energy 3/2 N kT), lengths
//    those of the given diameters at the start.
//  - Start: the box side L makes the given diameters fill phi_start =
//    min(phi_init, 0.3); random sequential addition places them there,
//    largest first (uniform trial positions, rejected while overlapping).
//    For phi_init > 0.3 the spheres then grow by the dynamics below (same
//    growth rate) until phi_init. Then Maxwell velocities (Box-Muller
//    normals, total momentum removed, kinetic energy set to exactly 3/2 N),
//    and the protocol's clock, collision count and pressure window start.
//  - Growth rate: Gamma = delta D0 / sqrt(kT/m), D0 the number-mean diameter
//    at the start of the protocol; the mean diameter grows at the constant
//    speed Gamma sqrt(kT/m) (default Gamma = 0.008, kT/m = 1 kept by the
//    renormalisation below). The default is the rate, among those tried
//    (0.005 to 0.02), whose phi is closest to the paper's KTS values over
//    all six rows of its Table 2 in the worst row (docs/pack3d.md): a
//    slower growth packs denser, about 0.01 in phi per decade of Gamma.
//  - Collisions: in the pair's normal direction n, with u_n the rate at which
//    the pair separates and sigma' the rate at which its contact distance
//    grows, u_n' = 2 sigma' - u_n (each sphere gets +-(sigma' - u_n) n).
//  - Energy: collisions add energy; every renorm_interval N collisions
//    (default N) every sphere is moved to the present, the velocities are
//    scaled back to a kinetic energy of 3/2 N, the clock's origin is moved
//    to the present (radii and growth speeds unchanged) and the event
//    calendar is rebuilt.
//  - Pressure: the reduced pressure p = PV/(NkT) = 1 + W / (3 N <kT> dt)
//    over each window between two renormalisations (at least N collisions),
//    W the collisional virial sum of sigma (-u_n) (the elastic part of each
//    impulse; the growth term sigma' is excluded) and <kT> the time average
//    of 2 KE / 3N over the window (KE changes at every collision).
//  - Stop: after a window whose p exceeds pressure_max (1e12: jammed); or
//    at the collision cap (default 100000 N), the cap on protocol time or
//    on wall time (none by default) or when the progress callback asks to,
//    each reported as such (not jammed). All are checked at the end of a
//    window. "Jammed" is this pressure criterion: at Gamma = 0.01 the
//    non-rattlers of 1024 monodisperse spheres then have a mean contact
//    number of 5.74 (0.007: 5.80, 0.003: 5.91), near isostatic but below
//    it; at Gamma >= 0.02 the pressure can diverge on a hypostatic network
//    (Gamma 0.1: 4.4 contacts per sphere; 0.02: some bidisperse packings
//    of Table 2 with no rigid cluster at all), phi 0.639 (0.03) and 0.621
//    (0.1) against 0.644 at 0.01 and 0.648 at 0.003 (bench/pack3d).
//  - Neighbours: per-sphere lists by bounding spheres (neighbours.hpp), skin
//    s_i = kappa (r_i + mean radius), kappa = skin max(1, 0.55/phi) (default
//    skin 0.1), with the growth allowed for; a sphere reaching the edge of
//    its bounding sphere gets a new one and a new list, the others keep
//    theirs (Donev's transfer, edmd.hpp). The level grid (grid.hpp) keeps
//    the searches fast at any size ratio.
//  - Deterministic: a seed gives the same bytes on every run (splitmix64 and
//    xoshiro256**, rng.hpp; no global state, so packings on several threads
//    give the bytes of sequential ones). The wall-time cap and cancellation
//    are the only inputs that are not the arguments.
//
// Limits: 2 <= n < 2^31 - 1; the largest diameter at most kLargestDiameter
// (0.48) of the box side at phi = 1, (sum of sphere volumes)^(1/3) (else
// n_out_of_range: too few spheres for the distribution; the box must hold
// the largest spheres with room for nearest images at any phi the packing
// reaches). rcp_spheres refuses by the same rule (libsrc/spheres).
#pragma once

#include <cstdint>

#include "common/status.hpp"

namespace rcpack::pack3d {

// The largest diameter over the cube root of the spheres' volume (the box
// side at phi = 1): at most this (minimum image with room for the lists).
constexpr double kLargestDiameter = 0.48;

struct Progress {
    int phase;             // 0: growth to phi_init, 1: the protocol
    std::int64_t collisions;  // of this phase
    double phi;
    double pressure;       // of the last window
    double wall_seconds;
};

struct Options {
    double phi_init = 0.2;         // Table 2: 0.15-0.2
    double growth_rate = 0.008;    // Gamma (docs/pack3d.md: fitted on Table 2)
    std::uint64_t seed = 1;
    double pressure_max = 1e12;
    std::int64_t max_collisions = 0;  // 0: 100000 n
    double max_time = 0.0;            // protocol time, units sqrt(m/kT) x diameter units; 0: no cap
    double max_wall_seconds = 0.0;    // 0: no cap
    double renorm_interval = 1.0;     // in units of n collisions
    double skin = 0.1;
    // Called after every window; a non-zero return stops the run (cancelled).
    int (*progress)(void* user, const Progress* p) = nullptr;
    void* user = nullptr;
};

enum class Stop : int { jammed = 0, collision_cap = 1, wall_cap = 2, cancelled = 3, time_cap = 4 };

struct Result {
    double phi = 0.0;        // final volume fraction
    double box = 0.0;        // side L of the periodic cube
    double pressure = 0.0;   // reduced pressure of the last window
    Stop stop = Stop::jammed;
    bool jammed = false;     // stop == jammed
    std::int64_t collisions = 0;      // of the protocol (after phi_init)
    std::int64_t collisions_init = 0; // of the growth to phi_init
    std::int64_t transfers = 0;       // one sphere's bounding sphere and list renewed, both phases
    std::int64_t rebuilds = 0;        // every list built again (a list outgrew its room), both phases
    std::int64_t renormalisations = 0;
    double time = 0.0;            // protocol time, in units sqrt(m/kT) x diameter units
    double wall_seconds = 0.0;
    double mean_neighbours = 0.0; // list entries per sphere at the end
    std::int64_t bytes = 0;       // memory the kernel held
};

// Packs n spheres of the given diameters. positions: 3n (x, y, z of each
// sphere, in [0, L)^3), radii: n final radii, both in the units of the
// diameters; either may be null. Status: null_pointer (diameters or result
// null), n_out_of_range (n < 2, n >= 2^31, or too few spheres for the box,
// see above), invalid_value (a diameter not finite and > 0, phi_init not in
// (0, 0.6], growth_rate not finite or < 0, pressure_max not > 1, skin not in
// (0, 10], renorm_interval not in (0, 1000], a cap < 0), out_of_memory, not_converged
// (random sequential addition could not place a sphere), ok (with result
// set, whatever the stop).
Status pack(const double* diameters, std::int64_t n, const Options& options, double* positions, double* radii,
            Result* result) noexcept;

}  // namespace rcpack::pack3d
