// SPDX-License-Identifier: MIT
// Error control: the N -> infinity limit of phi_RP with an error
// bar, by extrapolation from a ladder of rod numbers; the expected rods per
// component; the paper's fit Eq. 27. No I/O.
//
// Ladder. N_j for j = 0, 1, 2, ...: N_0 is the start (below), N_1 =
// round(N_0 sqrt 2), and N_{j+2} = 2 N_j exactly. So the rungs j, j-2, j-4,
// ... form a sub-ladder of ratio exactly 2, and the even and odd sub-ladders
// interleave at ratio about sqrt 2. Cost: the rods of all rungs sum to about
// 3.4 N_top.
//
// Start. N_0 = max(kLadderStartMin, N_res), N_res the smallest N at which
// every component holding at least kResolvedVolumeShare of the volume expects
// at least kResolvedRods rods (expected rods: N times the component's share
// of surface, v_i / d32_i normalised, d32 = d43 exp(-sigma^2); docs/algorithm.md
// section 1). Below N_res a large component that holds much volume but
// little surface has few rods or none, and phi_N can look converged at the
// wrong value (a 50/50 mixture with size ratio 1000: phi_N = 0.6435 for N <=
// 400, 0.7828 in the limit).
//
// Extrapolation, on the sub-ladder y_0..y_m that ends at rung j (differences
// d_i = y_i - y_{i-1}, ratios q_i = d_i / d_{i-1}):
//   - A (Aitken, m >= 2): y_m + d_m q_m / (1 - q_m), valid if 0 < q_m < kQMax:
//     the error as a geometric series in N, phi_inf - phi_N ~ c N^-p;
//   - D (drift, m >= 3): the ratio drifts linearly, q_{m+k} = q_m + k (q_m -
//     q_{m-1}) clamped into [0, kQMax], and the tail sum d_m sum_k prod q is
//     added; valid if q_m and q_{m-1} are in (0, kQMax). The effective
//     exponent p of a lognormal drifts slowly with N (about 1 - sigma / z_N,
//     z_N = Phic^-1(1/(2N))), which A ignores;
//   - estimate E_j = D if valid, else A if valid, else y_m itself.
// Error bar: err_j = kSafety * max(|E_j - E_{j-i}| for i = 1..kWindow,
// model), model = kModelWeight |A - D| if both are valid, else
// kQMax / (1 - kQMax) times the larger of |d_m|, |d_{m-1}| (an irregular
// sequence: no extrapolation is trusted); never below kErrFloor.
//   - The window spans two doublings over both sub-ladders: mixtures with
//     monodisperse components have a quasi-random part in phi_N (amplitude
//     ~ N^-1.5, decorrelated within 1% of N) that a window of 2 mistook for
//     smooth convergence (errors of 20 err).
//   - The model term covers the turn of the drift estimate's error through
//     zero (sigma ~ 2 near N = 1e5), where successive estimates agree by
//     chance; without it, errors of 4 err.
// Constants chosen on ladders to N = 1.3e8 and 2e7 (windows 2..5, safety
// 1..3, model weights 0 to 1 compared); the coverage they give is checked by
// tests/api/test_convergence.cpp against tests/reference/convergence_limits.csv.
#pragma once

#include <cstdint>
#include <vector>

#include "distribution/distribution.hpp"
#include "common/status.hpp"

namespace rcpack {

class PlanCache;

constexpr double kResolvedVolumeShare = 1e-6;
constexpr double kResolvedRods = 100.0;
constexpr std::int64_t kLadderStartMin = 1000;
constexpr double kQMax = 0.9;
constexpr int kWindow = 4;
constexpr double kSafety = 2.0;
constexpr double kModelWeight = 0.5;
constexpr double kErrFloor = 2e-14;
// First rung with an error bar: both sub-ladders have 4 rungs (D valid) and
// the window of kWindow earlier estimates exists.
constexpr int kFirstEstimateRung = 7;

// Share of surface (= expected share of rods) of each component, in the order
// added, summing to 1 over the components with positive volume (0 for the
// others). empty_distribution if none has positive volume.
Status surface_shares(const Distribution& d, std::vector<double>& shares) noexcept;

// counts[i] = n * share_i rounded to the nearest integer (halves away from
// zero). n in 1..kMaxRods. counts must hold one entry per component.
Status component_rods(const Distribution& d, std::int64_t n, std::int64_t* counts) noexcept;

// N_res above as a double (it may exceed kMaxRods; 1 if no component needs
// more than one rod for the rule). empty_distribution if no volume.
Status resolution_rods(const Distribution& d, double& n_res) noexcept;

// Rung j of the ladder that starts at n0 (a double: it may overflow int64).
double ladder_rung(std::int64_t n0, int j);

// N_0 of the ladder (the larger of kLadderStartMin and N_res), as a double:
// it may exceed kMaxRods. empty_distribution if no volume.
Status ladder_start(const Distribution& d, double& n0) noexcept;

// The cap on N that n_max = 0 (automatic) stands for: rung kAutoCapRung of
// the ladder (64 N_0: five doublings past the first error bar), at least
// kAutoCapMin, at most memory_rods (the rods whose gap structure fits into
// the memory the caller may use) and kMaxRods. So a mixture whose large
// component needs many rods before it is resolved (N_0 = 1e7 for equal
// volumes at size ratio 1e5) gets a ladder long enough to converge, and
// ordinary distributions keep the cap of 2^26.
constexpr std::int64_t kAutoCapMin = std::int64_t(1) << 26;
constexpr int kAutoCapRung = 12;
std::int64_t auto_cap(double n0, std::int64_t memory_rods) noexcept;

// The paper's fit, Eq. 27 (docs/algorithm.md section 3); NaN for sigma NaN or < 0.
double lognormal_fit(double sigma) noexcept;

// Extrapolation of one ratio-2 sub-ladder y[0..m] (m + 1 values).
struct SubLadderFit {
    double estimate = 0.0;  // D, else A, else y[m]
    bool aitken_ok = false, drift_ok = false;
    double aitken = 0.0, drift = 0.0;
    double model_err = 0.0;  // kModelWeight |A - D|, or the irregular-sequence bound
};
SubLadderFit fit_subladder(const double* y, int m);

// Estimate and error bar at the top rung of phi[0..j] (the whole ladder,
// both sub-ladders interleaved). false if j < kFirstEstimateRung.
bool ladder_estimate(const std::vector<double>& phi, double& estimate, double& err);

// One rung of a run, for tests and benchmarks.
struct Rung {
    std::int64_t n;
    double phi;
    bool has_estimate;
    double estimate, err;
};

struct ConvergedResult {
    double phi = 0.0, err = 0.0;
    std::int64_t n_used = 0;
    bool converged = false;
};

// The ladder run with gap fraction f: rungs N_0, N_1, ... while N_j <= n_max, stopping at the
// first rung whose err <= tol. If even N_0 > n_max: phi of n_max rods, err =
// +infinity. Before kFirstEstimateRung: phi of the top rung, err = +inf.
// tol > 0 finite, 1 <= n_max <= kMaxRods (the C layer checks). trace, if not
// null, receives every rung. Errors of phi_of (out_of_memory, ...) are
// returned as they are; out is then unchanged. cache: d's kept plans
// (rod_plan.hpp), or null.
Status phi_converged(const Distribution& d, double f, double tol, std::int64_t n_max,
                     ConvergedResult& out, std::vector<Rung>* trace = nullptr, PlanCache* cache = nullptr) noexcept;

}  // namespace rcpack
