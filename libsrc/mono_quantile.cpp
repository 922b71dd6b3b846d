#include "mono_quantile.hpp"

#include <algorithm>
#include <cmath>
#include <new>

namespace rcpack {

Status MonoQuantile::build(const RodCdf& cdf, MonoQuantile& out) noexcept {
    try {
        std::vector<std::pair<double, double>> parts = cdf.mono_parts();  // (D, w)
        std::sort(parts.begin(), parts.end());
        MonoQuantile q;
        for (const auto& [D, w] : parts) {  // merge equal diameters
            if (!q.d_.empty() && q.d_.back() == D) {
                q.A_.back() += w;
            } else {
                q.d_.push_back(D);
                q.A_.push_back(w);  // holds w_k for now
            }
        }
        const std::size_t m = q.d_.size();
        std::vector<double> w = q.A_;
        q.A_.assign(m, 0.0);
        q.B_.assign(m, 0.0);
        q.C_.assign(m, 0.0);
        // Piece k (below D_k): A_k = sum_{i<k} w_i, B_k = sum_{i>=k} w_i/D_i^2, C_k = sum_{i>=k} w_i.
        double A = 0.0;
        for (std::size_t k = 0; k < m; ++k) {
            q.A_[k] = A;
            A += w[k];
        }
        double B = 0.0, C = 0.0;
        for (std::size_t k = m; k-- > 0;) {
            B += w[k] / (q.d_[k] * q.d_[k]);
            C += w[k];
            q.B_[k] = B;
            q.C_[k] = C;
        }
        q.f_at_.resize(m);
        q.q_at_.resize(m);
        for (std::size_t k = 0; k < m; ++k) {  // F(D_k) and Q(D_k) as sums of non-negative terms
            double F = q.A_[k] + w[k], Q = 0.0;
            for (std::size_t i = k + 1; i < m; ++i) {
                const double r = q.d_[k] / q.d_[i];
                F += w[i] * r * r;
                Q += w[i] * (1.0 - r) * (1.0 + r);
            }
            q.f_at_[k] = F;
            q.q_at_[k] = Q;
        }
        out = std::move(q);
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    return Status::ok;
}

double MonoQuantile::quantile(bool upper, double a, double b) const {
    const double s = a / b;
    // The piece: the first k with F(D_k) >= s (lower), i.e. Q(D_k) <= s (upper).
    std::size_t k = 0;
    const std::size_t m = d_.size();
    if (upper) {
        while (k + 1 < m && q_at_[k] > s) ++k;
        const double r = std::fma(C_[k], b, -a) / b;  // C_k - s
        return std::min(d_[k], std::sqrt(std::max(0.0, r) / B_[k]));
    }
    while (k + 1 < m && f_at_[k] < s) ++k;
    const double r = std::fma(-A_[k], b, a) / b;  // s - A_k
    return std::min(d_[k], std::sqrt(std::max(0.0, r) / B_[k]));
}

}  // namespace rcpack
