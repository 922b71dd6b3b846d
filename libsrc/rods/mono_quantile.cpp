// SPDX-License-Identifier: MIT
#include "rods/mono_quantile.hpp"

#include <algorithm>
#include <cmath>
#include <new>

namespace rcpack {

Status MonoQuantile::build(const RodCdf& cdf, MonoQuantile& out) noexcept {
    try {
        std::vector<std::pair<double, double>> parts = cdf.points();  // (D, w)
        std::sort(parts.begin(), parts.end());
        MonoQuantile q;
        std::vector<double> w;
        for (const auto& [D, wi] : parts) {  // merge equal diameters
            if (!q.d_.empty() && q.d_.back() == D) {
                w.back() += wi;
            } else {
                q.d_.push_back(D);
                w.push_back(wi);
            }
        }
        parts.clear();
        parts.shrink_to_fit();
        const std::size_t m = q.d_.size();
        q.A_.assign(m, 0.0);
        q.B_.assign(m, 0.0);
        q.C_.assign(m, 0.0);
        q.f_at_.assign(m, 0.0);
        q.q_at_.assign(m, 0.0);
        // Piece k (below D_k): A_k = sum_{i<k} w_i, B_k = sum_{i>=k} w_i/D_i^2,
        // C_k = sum_{i>=k} w_i; sums in long double (many points: a sample).
        long double A = 0.0L;
        for (std::size_t k = 0; k < m; ++k) {
            q.A_[k] = static_cast<double>(A);
            A += w[k];
        }
        long double B = 0.0L, C = 0.0L, H = 0.0L;
        for (std::size_t k = m; k-- > 0;) {
            // Q(D_k) = sum_{i>k} w_i (1 - D_k^2/D_i^2) = Q(D_{k+1}) + (D_{k+1}^2 - D_k^2) B_{k+1}:
            // non-negative terms, D_{k+1} - D_k exact where it is small.
            if (k + 1 < m) {
                const long double a = q.d_[k], b = q.d_[k + 1];
                H += (b - a) * (b + a) * B;
            }
            B += w[k] / (static_cast<long double>(q.d_[k]) * q.d_[k]);
            C += w[k];
            q.B_[k] = static_cast<double>(B);
            q.C_[k] = static_cast<double>(C);
            q.q_at_[k] = static_cast<double>(H);
        }
        for (std::size_t k = 0; k < m; ++k) {  // F(D_k) = A_k + w_k + D_k^2 B_{k+1}
            const long double D = q.d_[k];
            q.f_at_[k] = static_cast<double>(q.A_[k] + static_cast<long double>(w[k]) +
                                             (k + 1 < m ? D * D * q.B_[k + 1] : 0.0L));
        }
        // Monotone despite rounding, so that the binary searches are exact.
        for (std::size_t k = 1; k < m; ++k) {
            q.f_at_[k] = std::max(q.f_at_[k], q.f_at_[k - 1]);
            q.q_at_[k] = std::min(q.q_at_[k], q.q_at_[k - 1]);
        }
        out = std::move(q);
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    return Status::ok;
}

double MonoQuantile::quantile(bool upper, double a, double b) const {
    const double s = a / b;
    // The piece: the first k with F(D_k) >= s (lower), i.e. Q(D_k) <= s (upper);
    // the last piece if none.
    const std::size_t m = d_.size();
    if (upper) {
        const std::size_t k = static_cast<std::size_t>(
            std::partition_point(q_at_.begin(), q_at_.begin() + static_cast<std::ptrdiff_t>(m - 1),
                                 [s](double x) { return x > s; }) - q_at_.begin());
        const double r = std::fma(C_[k], b, -a) / b;  // C_k - s
        return std::min(d_[k], std::sqrt(std::max(0.0, r) / B_[k]));
    }
    const std::size_t k = static_cast<std::size_t>(
        std::partition_point(f_at_.begin(), f_at_.begin() + static_cast<std::ptrdiff_t>(m - 1),
                             [s](double x) { return x < s; }) - f_at_.begin());
    const double r = std::fma(-A_[k], b, a) / b;  // s - A_k
    return std::min(d_[k], std::sqrt(std::max(0.0, r) / B_[k]));
}

}  // namespace rcpack
