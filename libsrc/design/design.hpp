// SPDX-License-Identifier: MIT
// Inverse design: the volume shares of components with fixed sizes
// that maximise phi_RP at n rods.
//
// The feasible set is P = {x : l <= x <= u, sum x = 1}. The optimizer
// searches an unconstrained z in R^m (m = number of free components - 1;
// a component is free if u_i > l_i), mapped onto P by ShareMap:
//   1. weights on the free components from hyperspherical angles,
//        y_j = cos^2(z_j) prod_{i<j} sin^2(z_i)  (j < m),  y_m = prod_i sin^2(z_i),
//      so y >= 0, sum y = 1, and every point of the simplex (faces and
//      corners included: a weight of exactly zero) is reached at finite z;
//   2. x_i = l_i + min(u_i - l_i, t y_i) for free i, x_i = l_i otherwise, with
//      t >= 0 the unique solution of sum x = 1 ("water filling": the room
//      above the lower bounds is split in proportion to y, each share capped
//      at its upper bound and the excess spread over the others in
//      proportion to y). Should every positive weight be capped (possible
//      only where some y_j is exactly 0), the rest goes to the zero-weight
//      components in proportion to u_i - l_i.
// Without upper bounds (or with u_i >= l_i + 1 - sum l) no cap is active and
// x = l + (1 - sum l) y exactly: the lower-bounded simplex. The map is onto
// P, and continuous except at the corner case above (no continuous rule
// exists there: the limit depends on how the zero weights are approached).
//
// Why not softmax: optimal compositions often lie on a face (a share of 0:
// e.g. a tridisperse optimum that uses two sizes); softmax reaches a face
// only as z -> -inf, and Nelder-Mead then walks down an ever flatter valley
// until its budget ends (measured: 4059 evaluations and a final size of
// 2.6e-2 against 305 and 9.5e-4 with the angles, d = 1, 2, 5, N = 16000).
//
// phi_RP is only piecewise smooth in the shares (each rod is a continuous,
// piecewise smooth function of the shares; the packer's choices switch), so
// the search is derivative-free: GSL's Nelder-Mead (nmsimplex2) with
// deterministic restarts (see optimize_shares). No I/O, no global state
// except GSL's error handler, handled as documented at optimize_shares.
#pragma once

#include <cstdint>
#include <vector>

#include "distribution/component.hpp"
#include "common/status.hpp"

namespace rcpack {

// Largest number of components accepted by the optimizer (out_of_range above).
constexpr int kDesignMaxComponents = 64;

class ShareMap {
public:
    // lower/upper: k values each, or null (0 and 1). Checks 1 <= k <=
    // kDesignMaxComponents (out_of_range above, invalid_value below), every
    // bound finite with 0 <= l_i <= u_i <= 1, and sum l <= 1 <= sum u up to
    // k ulps (invalid_value: the set P is empty).
    static Status create(int k, const double* lower, const double* upper, ShareMap& out);

    int k() const { return static_cast<int>(lo_.size()); }
    double lower(int i) const { return lo_[i]; }
    double upper(int i) const { return up_[i]; }
    int free_index(int j) const { return free_[j]; }  // the j-th component with upper > lower
    int free_count() const { return static_cast<int>(free_.size()); }
    int dims() const { return free_.empty() ? 0 : free_count() - 1; }

    // x = M(z): z has dims() values, x receives k() shares, each exactly
    // within its bounds, summing to 1 up to rounding.
    void shares(const double* z, double* x) const;

    // The angles z (dims() values) whose weights are y (free_count() values,
    // >= 0, not all 0; normalised here): the inverse of step 1.
    void angles(const double* y, double* z) const;

    // The angles giving free component number j (0 <= j < free_count()) the
    // weight w and the others (1 - w) equally; j < 0: all equal.
    void start(int j, double w, double* z) const;

private:
    void weights(const double* z, double* y) const;  // step 1 above

    std::vector<double> lo_, up_, cap_;  // cap = u - l
    std::vector<int> free_;              // indices with cap > 0
    double room_ = 0.0;                  // 1 - sum l
};

struct DesignResult {
    std::vector<double> shares;    // k values
    double phi = 0.0;              // phi_RP at shares (recomputed by phi_of)
    std::int64_t evaluations = 0;  // phi_RP evaluations in all
    double simplex_size = 0.0;     // gsl_multimin_fminimizer_size of the last run, in z
    int runs = 0;                  // Nelder-Mead runs made
};

// Tuning of the search; the defaults are what the C API uses.
struct DesignOptions {
    double size_tol = 1e-4;       // a run stops when the simplex size (in z) is below this
    double step = 0.3;            // initial simplex step in z (radians), per coordinate
    int lattice_points = 60;      // global phase: at most this many lattice points (or the corners)
    int nm_starts = 3;            // local phase: Nelder-Mead runs from the best distinct lattice points,
                                  // at least one per component with a free share (k > 3: rugged)
    int max_iter_per_dim = 300;   // a run stops after this many iterations per dimension
    int stall_iter_per_dim = 25;  // ... or after (m + 1) times this many iterations without
    double stall_ftol = 1e-13;    //     an improvement of the best phi by more than stall_ftol
    int polish_runs = 2;          // restarts from the best point, step halved each time
    // Then, with more than 3 free components: pairwise transfers of share,
    // t from component i to j, kept while phi improves, for t from
    // transfer_step halving down to transfer_min (at each t sweeps over
    // all ordered pairs until none improves, at most transfer_sweeps; the
    // last t is transfer_min exactly).
    double transfer_step = 0.05;
    double transfer_min = 1e-5;
    int transfer_sweeps = 20;
};

// Maximises phi_RP(n rods, gap fraction f) of the mixture of components
// (d43[i], sigma[i]) with volume shares in the ShareMap's set. components'
// volume fields are ignored. Deterministic: the same input gives the same
// output bit for bit, on any thread.
//
// Search (deterministic):
//   - global phase: phi at every point of the lattice y = c / r on the
//     weights (c_j >= 0 integers summing to r), r the largest with at most
//     lattice_points points (k = 3: r = 9, 55 points; k = 8: r = 2, 36;
//     never below r = 1, the corners);
//   - local phase: Nelder-Mead (to size_tol, the iteration budget or the
//     stall test) from the max(nm_starts, free components) best lattice
//     points (more components, more separate maxima), skipping any
//     lattice neighbour of a point already used (phi_RP has separate local
//     maxima: e.g. d = 1, 1.58, 10 has one at 0.8275 beside the global
//     0.8306);
//   - then polish_runs restarts from the best point found, with a fresh
//     simplex of half the previous step each;
//   - with more than 3 free components, pairwise transfers (DesignOptions):
//     Nelder-Mead in the angles stalls on the ridges of a rugged landscape
//     where moving share between two components still gains (8 sizes
//     log-spaced in [1, 100], N = 16000: 0.93626 -> 0.93659 together with
//     the extra starts). The result then admits no improving transfer
//     of transfer_min between any two components (unless a sweep cap ends
//     the last step).
// With dims() == 0 the set is one point: one evaluation, simplex_size 0.
//
// Statuses: those of Distribution::add and phi_of (invalid_value,
// out_of_range, n_out_of_range, out_of_memory), and out_of_memory if GSL
// cannot allocate. Nothing is written to out on error.
//
// GSL's error handler (by default: abort) is switched off while any call is
// inside this function and restored when the last concurrent call leaves
// (a reference count under a mutex); no GSL error is expected in any case,
// as the objective is always finite and all sizes are checked first.
Status optimize_shares(const std::vector<Component>& components, const ShareMap& map, std::int64_t n,
                       double f, const DesignOptions& options, DesignResult& out) noexcept;

}  // namespace rcpack
