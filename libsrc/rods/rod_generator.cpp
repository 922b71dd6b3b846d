// SPDX-License-Identifier: MIT
#include "rods/rod_generator.hpp"

#include <algorithm>
#include <cmath>
#include <new>

#include "rods/quantile.hpp"

namespace rcpack {

Status RodGenerator::create(const RodCdf& cdf, std::int64_t n, RodGenerator& out, bool use_table) noexcept {
    RodGenerator g;
    g.cdf_ = &cdf;
    g.n_ = n;
    g.n_upper_ = (n + 1) / 2;  // 2i - 1 <= n
    const double s_min = 0.5 / static_cast<double>(n);
    g.floor_ = cdf.lower_bound(s_min);
    g.ceil_ = cdf.upper_bound(s_min);
    g.prev_ = g.ceil_;
    std::shared_ptr<Tables> t;
    try {
        t = std::make_shared<Tables>();
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    if (cdf.piecewise_quadratic()) {
        g.mode_ = Mode::mono;
        if (const Status s = MonoQuantile::build(cdf, t->mono); s != Status::ok) return s;
    } else if (use_table && n >= kTableMinRods && cdf.kink_count() <= kTableMaxKinks) {
        g.mode_ = Mode::table;
        for (int half = 0; half < 2; ++half)
            if (const Status s = QuantileTable::build(cdf, half == 1, n, g.floor_, g.ceil_, t->table[half]);
                s != Status::ok)
                return s;
    }
    g.tables_ = std::move(t);
    out = std::move(g);
    return Status::ok;
}

Status RodGenerator::exact_rod(bool upper, double s, double& L) {
    // The polynomial through the last exact solves in ln v -> ln L (the
    // tails are nearly straight there), kept inside the bracket
    // (floor_, prev_]: the new rod is at most the last. (In table mode the
    // tables hold the rods of their exact pieces; a rod they do not hold
    // would come here, from the previous rod.)
    const double lv = 0.25 * std::log(s);  // ln v
    const double guess = std::min(prev_, std::exp(guess_.at_with_slopes(lv, std::log(0.5 * prev_))));  // (ceil_: twice an estimate)
    double density = 0.0;
    const Status st = solve_quantile(*cdf_, upper, s, floor_, prev_, guess, L, &density);
    // d ln L / d ln v = 4 d ln L / d ln s = -+4 s / (L density).
    if (st == Status::ok) {
        if (density > 0.0) guess_.remember(lv, std::log(L), (upper ? -4.0 : 4.0) * s / (L * density));
        else guess_.remember(lv, std::log(L));
    }
    return st;
}

Status RodGenerator::next(double* out, std::int64_t count) noexcept {
    const double two_n = 2.0 * static_cast<double>(n_);
    std::int64_t k = 0;
    while (k < count) {
        const std::int64_t i = i_ + 1;  // next rod, 1-based
        const bool upper = i <= n_upper_;
        if (i == n_upper_ + 1) {  // the lower half walks down in s
            piece_ = tables_->table[0].pieces().size();
            guess_.forget();
        }
        // j: s_j = (2j + 1) / (2n), ascending in the upper half, descending in the lower.
        const std::int64_t j = upper ? i - 1 : n_ - i;
        // Rods of this half still to make, capped by the caller's count.
        std::int64_t m = std::min(count - k, upper ? n_upper_ - i + 1 : n_ - i + 1);
        const double s = static_cast<double>(2 * j + 1) / two_n;
        if (mode_ == Mode::table) {
            const auto& pieces = tables_->table[upper].pieces();
            if (upper) {
                while (piece_ + 1 < pieces.size() && s > pieces[piece_].b) ++piece_;
            } else {
                while (piece_ > 0 && (piece_ == pieces.size() || s < pieces[piece_].a)) --piece_;
            }
            const QuantileTable::Piece& p = pieces[piece_];
            // Rods of this piece: s_j <= b (upper) or s_j >= a (lower); a rod
            // just past the end is still well served by the polynomial.
            const double edge = (upper ? p.b : p.a) * two_n;
            const std::int64_t j_end = upper ? static_cast<std::int64_t>(std::floor((edge - 1.0) / 2.0))
                                             : static_cast<std::int64_t>(std::ceil((edge - 1.0) / 2.0));
            m = std::min(m, std::max<std::int64_t>(1, upper ? j_end - j + 1 : j - j_end + 1));
            if (p.coef >= 0) {
                tables_->table[upper].eval_many(p, static_cast<double>(2 * j + 1), upper ? 1.0 : -1.0, two_n, out + k, m);
                finish(out + k, m);
                k += m;
                continue;
            }
            m = 1;  // exact piece: one rod at a time
        } else {
            m = 1;
        }
        double L;
        if (mode_ == Mode::mono) {
            L = tables_->mono.quantile(upper, static_cast<double>(2 * j + 1), two_n);
        } else if (mode_ == Mode::table && tables_->table[upper].exact_rod(j, L)) {
            // solved with the table
        } else if (const Status st = exact_rod(upper, s, L); st != Status::ok) {
            return st;
        }
        out[k] = L;
        finish(out + k, 1);
        ++k;
    }
    return Status::ok;
}

void RodGenerator::finish(double* rods, std::int64_t m) {
    // Rods never increase: rounding at ties can break that by an ulp. One
    // branch-free check (vectorised), the serial clamp only where needed.
    bool rising = rods[0] > prev_;
    for (std::int64_t r = 1; r < m; ++r) rising |= rods[r] > rods[r - 1];
    if (rising) {
        double prev = prev_;
        for (std::int64_t r = 0; r < m; ++r) prev = rods[r] = std::min(rods[r], prev);
    }
    prev_ = rods[m - 1];
    i_ += m;
}

}  // namespace rcpack
