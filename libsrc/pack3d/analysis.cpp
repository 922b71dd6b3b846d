// SPDX-License-Identifier: MIT
#include "pack3d/analysis.hpp"

#include <cmath>
#include <new>
#include <vector>

#include "pack3d/grid.hpp"
#include "pack3d/kinematics.hpp"

namespace rcpack::pack3d {

namespace {

Status check(std::int64_t n, double box, const double* positions, const double* radii, double tol) {
    if (!positions || !radii) return Status::null_pointer;
    if (n < 2 || n >= (std::int64_t(1) << 31) - 1) return Status::n_out_of_range;
    if (!(box > 0.0) || !std::isfinite(box) || !(tol > 0.0) || !std::isfinite(tol)) return Status::invalid_value;
    for (std::int64_t i = 0; i < n; ++i)
        if (!(radii[i] > 0.0) || !(radii[i] <= 0.25 * box)) return Status::invalid_value;
    return Status::ok;
}

// Calls f(i, j, dx, dist / (r_i + r_j)) for every pair i < j closer than
// cutoff (r_i + r_j); dx the vector from i to j.
template <class F>
void pairs_within(std::int32_t n, double box, const double* pos, const double* r, double cutoff, F&& f) {
    std::vector<double> reach(static_cast<std::size_t>(n)), c(3 * static_cast<std::size_t>(n));
    const double inv = 1.0 / box;
    for (std::int32_t i = 0; i < n; ++i) {
        reach[i] = r[i] * cutoff;
        for (int d = 0; d < 3; ++d) c[3 * i + d] = wrap(pos[3 * i + d], box, inv);
    }
    LevelGrid grid;
    grid.setup(box, reach.data(), n);
    for (std::int32_t i = 0; i < n; ++i) grid.insert(i, &c[3 * i]);
    for (std::int32_t i = 0; i < n; ++i) {
        grid.query(&c[3 * i], reach[i], [&](std::int32_t j) {
            if (j <= i) return;
            double dx[3], r2 = 0.0;
            for (int d = 0; d < 3; ++d) {
                dx[d] = min_image(c[3 * j + d] - c[3 * i + d], box, inv);
                r2 += dx[d] * dx[d];
            }
            const double s = r[i] + r[j];
            if (r2 < s * s * cutoff * cutoff) f(i, j, dx, std::sqrt(r2) / s);
        });
    }
}

}  // namespace

Status contact_stats(std::int64_t n, double box, const double* positions, const double* radii, double gap_tolerance,
                     ContactStats* stats, std::uint8_t* rattler) noexcept {
    if (!stats) return Status::null_pointer;
    if (const Status s = check(n, box, positions, radii, gap_tolerance); s != Status::ok) return s;
    try {
        const std::int32_t m = static_cast<std::int32_t>(n);
        std::vector<std::int32_t> z(static_cast<std::size_t>(m), 0), a, b;
        double worst = -kNever;
        // Pairs out to gap 1e-3 at least, for the overlap measure; contacts below the tolerance.
        const double cutoff = 1.0 + std::max(gap_tolerance, 1e-3);
        pairs_within(m, box, positions, radii, cutoff, [&](std::int32_t i, std::int32_t j, const double*, double q) {
            worst = std::max(worst, 1.0 - q);
            if (q - 1.0 < gap_tolerance) {
                a.push_back(i);
                b.push_back(j);
                ++z[i];
                ++z[j];
            }
        });
        // Contacts of each sphere, compressed, for the removal of rattlers.
        std::vector<std::int64_t> start(static_cast<std::size_t>(m) + 1, 0);
        for (std::int32_t i = 0; i < m; ++i) start[i + 1] = start[i] + z[i];
        std::vector<std::int32_t> adj(static_cast<std::size_t>(start[m])), fill(start.begin(), start.end() - 1);
        for (std::size_t k = 0; k < a.size(); ++k) {
            adj[fill[a[k]]++] = b[k];
            adj[fill[b[k]]++] = a[k];
        }
        std::vector<std::uint8_t> out(static_cast<std::size_t>(m), 0);
        std::vector<std::int32_t> stack;
        for (std::int32_t i = 0; i < m; ++i)
            if (z[i] < 4) {
                out[i] = 1;
                stack.push_back(i);
            }
        while (!stack.empty()) {
            const std::int32_t i = stack.back();
            stack.pop_back();
            for (std::int64_t k = start[i]; k < start[i + 1]; ++k) {
                const std::int32_t j = adj[k];
                if (out[j]) continue;
                if (--z[j] < 4) {
                    out[j] = 1;
                    stack.push_back(j);
                }
            }
        }
        std::int64_t rattlers = 0, zsum = 0;
        for (std::int32_t i = 0; i < m; ++i) {
            rattlers += out[i];
            if (!out[i]) zsum += z[i];
            if (rattler) rattler[i] = out[i];
        }
        ContactStats st;
        st.contacts = static_cast<std::int64_t>(a.size());
        st.rattlers = rattlers;
        st.mean_contacts = rattlers < n ? static_cast<double>(zsum) / static_cast<double>(n - rattlers) : 0.0;
        st.mean_contacts_all = 2.0 * static_cast<double>(a.size()) / static_cast<double>(n);
        st.max_overlap = worst;
        *stats = st;
        return Status::ok;
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    } catch (...) {
        return Status::internal_error;
    }
}

Status q6_global(std::int64_t n, double box, const double* positions, const double* radii, double cutoff,
                 const std::uint8_t* exclude, double* q6, std::int64_t* bonds) noexcept {
    if (!q6 || !bonds) return Status::null_pointer;
    if (const Status s = check(n, box, positions, radii, cutoff); s != Status::ok) return s;
    try {
        constexpr int l = 6;
        constexpr double kPi = 3.14159265358979323846;
        // Normalisation sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!) of Y_lm.
        double norm[l + 1];
        for (int mm = 0; mm <= l; ++mm) {
            double ratio = 1.0;
            for (int k = l - mm + 1; k <= l + mm; ++k) ratio /= k;
            norm[mm] = std::sqrt((2 * l + 1) / (4 * kPi) * ratio);
        }
        double re[l + 1] = {}, im[l + 1] = {};
        std::int64_t nb = 0;
        pairs_within(static_cast<std::int32_t>(n), box, positions, radii, cutoff,
                     [&](std::int32_t i, std::int32_t j, const double* dx, double) {
                         if (exclude && (exclude[i] || exclude[j])) return;
                         const double len = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
                         const double x = dx[0] / len, y = dx[1] / len, zc = dx[2] / len;
                         // (x + i y)^m and P_l^m(z) / sin^m(theta) by the upward recurrence in l.
                         double cr = 1.0, ci = 0.0, pmm = 1.0;
                         for (int mm = 0; mm <= l; ++mm) {
                             if (mm > 0) {
                                 const double t = cr * x - ci * y;
                                 ci = cr * y + ci * x;
                                 cr = t;
                                 pmm *= -(2.0 * mm - 1.0);
                             }
                             double p0 = pmm, p1 = zc * (2.0 * mm + 1.0) * pmm, p = mm == l ? p0 : p1;
                             for (int ll = mm + 2; ll <= l; ++ll) {
                                 p = ((2.0 * ll - 1.0) * zc * p1 - (ll + mm - 1.0) * p0) / (ll - mm);
                                 p0 = p1;
                                 p1 = p;
                             }
                             re[mm] += norm[mm] * p * cr;
                             im[mm] += norm[mm] * p * ci;
                         }
                         ++nb;
                     });
        *bonds = nb;
        if (nb == 0) {
            *q6 = 0.0;
            return Status::ok;
        }
        double sum = 0.0;
        for (int mm = 0; mm <= l; ++mm) {
            const double a = re[mm] / nb, b = im[mm] / nb;
            sum += (mm == 0 ? 1.0 : 2.0) * (a * a + b * b);
        }
        *q6 = std::sqrt(4 * kPi / (2 * l + 1) * sum);
        return Status::ok;
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    } catch (...) {
        return Status::internal_error;
    }
}

}  // namespace rcpack::pack3d
