// SPDX-License-Identifier: MIT
// Rod generation by quantile inversion (Eq. 24): L_i = F^-1((2n-2i+1)/(2n)),
// produced in order, longest first, in batches, so that a consumer (the
// packer) needs no array of all rods. Rod i has tail probability
// s = (2j+1)/(2n): j = i-1 in the upper half (solved as Q(L) = s), j = n-i in
// the lower half (F(L) = s) (docs/algorithm.md section 1).
//
// Three ways to a quantile, chosen per distribution:
//   - mixtures of monodisperse components and samples (F piecewise
//     quadratic): closed form (MonoQuantile), no erfc;
//   - otherwise, for n >= kTableMinRods and at most kTableMaxKinks kinks of
//     F: a piecewise Chebyshev table of each half (QuantileTable), exact
//     solves only where the table is not worth it (made with the table,
//     kept with it);
//   - otherwise: an exact solve per rod (solve_quantile), started from the
//     polynomial through the previous rods in log-log form (QuantileGuess).
#pragma once

#include <cstdint>
#include <memory>

#include "rods/mono_quantile.hpp"
#include "rods/quantile_guess.hpp"
#include "rods/quantile_table.hpp"
#include "rods/rod_cdf.hpp"
#include "common/status.hpp"

namespace rcpack {

constexpr std::int64_t kMaxRods = std::int64_t(1) << 40;

class RodGenerator {
public:
    static constexpr std::int64_t kTableMinRods = 64;
    // More kinks than this (a sample mixed with a lognormal): exact solves.
    static constexpr std::size_t kTableMaxKinks = 4096;

    // cdf must outlive the generator; 1 <= n <= kMaxRods. use_table = false
    // forces exact solves (for tests and cross-checks). A copy of a
    // generator that has produced nothing yet starts again from the first
    // rod and shares its tables (read only: copies may run in threads).
    static Status create(const RodCdf& cdf, std::int64_t n, RodGenerator& out, bool use_table = true) noexcept;

    // Writes the next count rods (in units of cdf.scale()), non-increasing.
    Status next(double* out, std::int64_t count) noexcept;

    std::int64_t produced() const { return i_; }

private:
    enum class Mode { mono, table, exact };
    Status exact_rod(bool upper, double s, double& L);
    void finish(double* rods, std::int64_t m);  // clamps to non-increasing, advances

    const RodCdf* cdf_ = nullptr;
    std::int64_t n_ = 0;
    std::int64_t n_upper_ = 0;  // rods i <= n_upper_ are in the upper half
    std::int64_t i_ = 0;        // rods produced so far
    Mode mode_ = Mode::exact;
    struct Tables {
        MonoQuantile mono;
        QuantileTable table[2];  // [0] lower, [1] upper
    };
    std::shared_ptr<const Tables> tables_;
    std::size_t piece_ = 0;     // cursor into the current half's pieces
    double prev_ = 0.0;          // the last rod
    QuantileGuess guess_;        // the last exact solves (ln v, ln L), for the next one's guess
    double floor_ = 0.0, ceil_ = 0.0;  // F(floor_) < 1/(2n), Q(ceil_) < 1/(2n)
};

}  // namespace rcpack
