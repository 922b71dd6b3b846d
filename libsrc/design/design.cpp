// SPDX-License-Identifier: MIT
#include "design/design.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <mutex>
#include <new>

#include "distribution/distribution.hpp"
#include "packing/packer.hpp"
#include "rods/rod_generator.hpp"  // kMaxRods
#include "packing/rod_packing.hpp"

namespace rcpack {

// ---- ShareMap -------------------------------------------------------------

Status ShareMap::create(int k, const double* lower, const double* upper, ShareMap& out) {
    if (k < 1) return Status::invalid_value;
    if (k > kDesignMaxComponents) return Status::out_of_range;
    ShareMap m;
    m.lo_.resize(k);
    m.up_.resize(k);
    m.cap_.resize(k);
    double sum_lo = 0.0, sum_up = 0.0;
    for (int i = 0; i < k; ++i) {
        const double l = lower ? lower[i] : 0.0, u = upper ? upper[i] : 1.0;
        if (!std::isfinite(l) || !std::isfinite(u)) return Status::invalid_value;
        if (!(l >= 0.0) || !(u <= 1.0) || !(l <= u)) return Status::invalid_value;
        m.lo_[i] = l;
        m.up_[i] = u;
        m.cap_[i] = u - l;
        sum_lo += l;
        sum_up += u;
        if (u > l) m.free_.push_back(i);
    }
    const double slack = k * DBL_EPSILON;  // rounding of the caller's sums
    if (sum_lo > 1.0 + slack || sum_up < 1.0 - slack) return Status::invalid_value;
    m.room_ = std::max(0.0, 1.0 - sum_lo);
    out = std::move(m);
    return Status::ok;
}

void ShareMap::weights(const double* z, double* y) const {
    const int nf = static_cast<int>(free_.size());
    // Hyperspherical: y_j = cos^2(z_j) prod_{i<j} sin^2(z_i), y_last = prod sin^2.
    double rest = 1.0;
    for (int j = 0; j + 1 < nf; ++j) {
        const double c = std::cos(z[j]), s = std::sin(z[j]);
        y[j] = rest * c * c;
        rest *= s * s;
    }
    y[nf - 1] = rest;
}

void ShareMap::shares(const double* z, double* x) const {
    const int k = this->k();
    for (int i = 0; i < k; ++i) x[i] = lo_[i];
    const int nf = static_cast<int>(free_.size());
    if (nf == 0 || room_ <= 0.0) return;
    double y[kDesignMaxComponents];
    weights(z, y);
    // Water filling: t with sum_j min(cap_j, t y_j) = room.
    double cap_sum = 0.0;
    for (int j = 0; j < nf; ++j) cap_sum += cap_[free_[j]];
    if (cap_sum <= room_) {  // sum u <= 1 (to rounding): the one point x = u
        for (int j = 0; j < nf; ++j) x[free_[j]] = up_[free_[j]];
        return;
    }
    // Positive weights by breakpoint (where t y_j reaches cap_j).
    int order[kDesignMaxComponents];
    double brk[kDesignMaxComponents], ysuf[kDesignMaxComponents + 1];
    int np = 0;
    for (int j = 0; j < nf; ++j)
        if (y[j] > 0.0) {
            order[np++] = j;
            brk[j] = cap_[free_[j]] / y[j];
        }
    std::sort(order, order + np, [&](int a, int b) { return brk[a] < brk[b] || (brk[a] == brk[b] && a < b); });
    ysuf[np] = 0.0;
    for (int r = np - 1; r >= 0; --r) ysuf[r] = ysuf[r + 1] + y[order[r]];
    double capped = 0.0;
    for (int r = 0; r < np; ++r) {
        const int j = order[r];
        if (capped + brk[j] * ysuf[r] >= room_) {
            const double t = (room_ - capped) / ysuf[r];
            for (int q = 0; q < np; ++q) {
                const int i = free_[order[q]];
                x[i] = lo_[i] + std::min(cap_[i], t * y[order[q]]);
            }
            return;  // zero weights: x_i = l_i
        }
        capped += cap_[free_[j]];
    }
    // Only where some y_j == 0 exactly (a corner of the parameter space):
    // every positive weight is at its cap, and the rest of the room goes to
    // the zero-weight components in proportion to their caps.
    double zero_caps = 0.0;
    for (int j = 0; j < nf; ++j) {
        const int i = free_[j];
        if (y[j] > 0.0)
            x[i] = up_[i];
        else
            zero_caps += cap_[i];
    }
    const double share = zero_caps > 0.0 ? std::min(1.0, std::max(0.0, room_ - capped) / zero_caps) : 0.0;
    for (int j = 0; j < nf; ++j)
        if (!(y[j] > 0.0)) x[free_[j]] = lo_[free_[j]] + cap_[free_[j]] * share;
}

void ShareMap::angles(const double* y, double* z) const {
    const int m = dims();
    double rest = 0.0;  // sum_{i>=j} y_i
    for (int i = 0; i <= m; ++i) rest += y[i];
    for (int i = 0; i < m; ++i) {
        const double c2 = rest > 0.0 ? std::min(1.0, std::max(0.0, y[i] / rest)) : 1.0;
        z[i] = std::acos(std::sqrt(c2));
        rest -= y[i];
    }
}

void ShareMap::start(int j, double w, double* z) const {
    const int nf = free_count();
    if (dims() == 0) return;
    const double other = nf > 1 ? (1.0 - w) / (nf - 1) : 1.0;
    double y[kDesignMaxComponents];
    for (int i = 0; i < nf; ++i) y[i] = j < 0 ? 1.0 / nf : (i == j ? w : other);
    angles(y, z);
}

// ---- The optimizer --------------------------------------------------------

namespace {

// Switches GSL's error handler off while any optimizer call is running.
class GslHandlerOff {
public:
    GslHandlerOff() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (depth_++ == 0) saved_ = gsl_set_error_handler_off();
    }
    ~GslHandlerOff() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (--depth_ == 0) gsl_set_error_handler(saved_);
    }
    GslHandlerOff(const GslHandlerOff&) = delete;
    GslHandlerOff& operator=(const GslHandlerOff&) = delete;

private:
    static std::mutex mutex_;
    static int depth_;
    static gsl_error_handler_t* saved_;
};
std::mutex GslHandlerOff::mutex_;
int GslHandlerOff::depth_ = 0;
gsl_error_handler_t* GslHandlerOff::saved_ = nullptr;

struct VectorFree {
    void operator()(gsl_vector* v) const { gsl_vector_free(v); }
};
struct MinimizerFree {
    void operator()(gsl_multimin_fminimizer* s) const { gsl_multimin_fminimizer_free(s); }
};

struct Objective {
    const std::vector<Component>* comps;
    const ShareMap* map;
    std::int64_t n;
    double f;
    double* work;               // packer workspace, reused
    std::vector<double> x;      // shares scratch
    std::int64_t evaluations = 0;
    Status status = Status::ok;  // first failure, if any
    // Best point seen in all runs.
    double best_phi = -1.0;
    std::vector<double> best_x, best_z;

    // phi at shares x (into phi); any status.
    Status phi_at(const double* xs, double& phi) {
        Distribution d;
        for (std::size_t i = 0; i < comps->size(); ++i) {
            const Status s = d.add(Component{(*comps)[i].d43, (*comps)[i].sigma, xs[i]});
            if (s != Status::ok) return s;
        }
        ++evaluations;
        return phi_of(d, n, f, phi, work);
    }

    double operator()(const double* z, int dims) {
        if (status != Status::ok) return 0.0;  // finishing after a failure
        map->shares(z, x.data());
        double phi = 0.0;
        const Status s = phi_at(x.data(), phi);
        if (s != Status::ok) {
            status = s;
            return 0.0;  // finite: GSL sees a plain value; the caller stops
        }
        if (phi > best_phi) {
            best_phi = phi;
            best_x = x;
            best_z.assign(z, z + dims);
        }
        return -phi;
    }
};

double gsl_objective(const gsl_vector* v, void* params) {
    Objective& o = *static_cast<Objective*>(params);
    double z[kDesignMaxComponents];
    const int m = static_cast<int>(v->size);
    for (int i = 0; i < m; ++i) z[i] = gsl_vector_get(v, i);
    return o(z, m);
}

// One Nelder-Mead run from z0 with the given step; returns the final size.
Status run_nm(Objective& o, const std::vector<double>& z0, double step, const DesignOptions& opt,
              double& size) {
    const int m = static_cast<int>(z0.size());
    std::unique_ptr<gsl_vector, VectorFree> x(gsl_vector_alloc(m)), ss(gsl_vector_alloc(m));
    std::unique_ptr<gsl_multimin_fminimizer, MinimizerFree> s(
        gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, m));
    if (!x || !ss || !s) return Status::out_of_memory;
    for (int i = 0; i < m; ++i) gsl_vector_set(x.get(), i, z0[i]);
    gsl_vector_set_all(ss.get(), step);
    gsl_multimin_function fn{&gsl_objective, static_cast<std::size_t>(m), &o};
    if (gsl_multimin_fminimizer_set(s.get(), &fn, x.get(), ss.get()) != GSL_SUCCESS)
        return o.status != Status::ok ? o.status : Status::internal_error;
    size = gsl_multimin_fminimizer_size(s.get());
    const long max_iter = static_cast<long>(opt.max_iter_per_dim) * m;
    const long stall = static_cast<long>(opt.stall_iter_per_dim) * (m + 1);
    // Not gsl_multimin_fminimizer_minimum here: GSL sets it only in iterate
    // (reading it after set is an uninitialised read; valgrind found it).
    double best = HUGE_VAL;
    long improved = 0;
    for (long it = 1; it <= max_iter; ++it) {
        const int r = gsl_multimin_fminimizer_iterate(s.get());
        if (o.status != Status::ok) return o.status;
        if (r != GSL_SUCCESS) return Status::internal_error;
        size = gsl_multimin_fminimizer_size(s.get());
        if (gsl_multimin_test_size(size, opt.size_tol) == GSL_SUCCESS) break;
        const double v = gsl_multimin_fminimizer_minimum(s.get());
        if (v < best - opt.stall_ftol) {
            best = v;
            improved = it;
        } else if (it - improved >= stall) {
            break;  // phi flat along some direction (e.g. two equal sizes): size cannot shrink
        }
    }
    return Status::ok;
}

// Pairwise transfers of share from the best point (see DesignOptions).
Status transfer_polish(Objective& o, const ShareMap& map, const DesignOptions& opt) {
    const int nf = map.free_count();
    std::vector<double> x = o.best_x;
    double best = o.best_phi;
    // t0 = transfer_step, halving, and transfer_min exactly as the last step.
    for (double t0 = std::max(opt.transfer_step, opt.transfer_min);; t0 = std::max(0.5 * t0, opt.transfer_min)) {
        for (int sweep = 0; sweep < opt.transfer_sweeps; ++sweep) {
            bool improved = false;
            for (int a = 0; a < nf; ++a) {
                for (int b = 0; b < nf; ++b) {
                    const int i = map.free_index(a), j = map.free_index(b);
                    if (i == j) continue;
                    const double t = std::min(t0, std::min(x[i] - map.lower(i), map.upper(j) - x[j]));
                    if (!(t > 0.0)) continue;
                    const double xi = x[i], xj = x[j];
                    // Exactly at a bound when the transfer reaches it.
                    x[i] = t == xi - map.lower(i) ? map.lower(i) : xi - t;
                    x[j] = t == map.upper(j) - xj ? map.upper(j) : xj + t;
                    double phi = 0.0;
                    if (const Status s = o.phi_at(x.data(), phi); s != Status::ok) return s;
                    if (phi > best + opt.stall_ftol) {
                        best = phi;
                        improved = true;
                    } else {
                        x[i] = xi;
                        x[j] = xj;
                    }
                }
            }
            if (!improved) break;
        }
        if (t0 == opt.transfer_min) break;
    }
    if (best > o.best_phi) {
        o.best_phi = best;
        o.best_x = x;
    }
    return Status::ok;
}

}  // namespace

Status optimize_shares(const std::vector<Component>& components, const ShareMap& map, std::int64_t n,
                       double f, const DesignOptions& opt, DesignResult& out) noexcept {
    try {
        const int k = map.k();
        if (static_cast<int>(components.size()) != k) return Status::invalid_value;
        if (n < 1 || n > kMaxRods) return Status::n_out_of_range;
        if (!std::isfinite(f) || !(f >= 0.0)) return Status::invalid_value;
        {  // The components themselves, at equal volume: values and range.
            Distribution d;
            for (const Component& c : components)
                if (const Status s = d.add(Component{c.d43, c.sigma, 1.0}); s != Status::ok) return s;
        }
        std::vector<double> work(static_cast<std::size_t>(Packer::workspace_doubles(n)));
        Objective o{&components, &map, n, f, work.data(), std::vector<double>(k), 0, Status::ok, -1.0, {}, {}};
        const int m = map.dims();
        DesignResult res;
        if (m == 0) {
            map.shares(nullptr, o.x.data());
            double phi = 0.0;
            if (const Status s = o.phi_at(o.x.data(), phi); s != Status::ok) return s;
            res.shares = o.x;
            res.phi = phi;
            res.evaluations = o.evaluations;
            out = std::move(res);
            return Status::ok;
        }
        GslHandlerOff handler_off;
        // Global phase: the lattice of weights y = c / r (c_j >= 0 integers
        // summing to r) with the finest r that keeps it within
        // opt.lattice_points (r >= 1: at least the corners).
        const int nf = map.free_count();
        int r = 1;
        for (;;) {
            double count = 1.0;  // C(r + 1 + nf - 1, nf - 1)
            for (int i = 1; i < nf; ++i) count = count * (r + 1 + i) / i;
            if (count > opt.lattice_points) break;
            ++r;
        }
        struct Site {
            double phi;
            std::vector<int> c;
            std::vector<double> z;
        };
        std::vector<Site> sites;
        std::vector<int> c(nf, 0);
        std::vector<double> y(nf), z(m);
        // Compositions of r into nf parts, in lexicographic order.
        std::function<Status(int, int)> visit = [&](int i, int left) -> Status {
            if (i == nf - 1) {
                c[i] = left;
                for (int j = 0; j < nf; ++j) y[j] = double(c[j]) / r;
                map.angles(y.data(), z.data());
                const double v = -o(z.data(), m);
                if (o.status != Status::ok) return o.status;
                sites.push_back(Site{v, c, z});
                return Status::ok;
            }
            for (int v = left; v >= 0; --v) {
                c[i] = v;
                if (const Status s = visit(i + 1, left - v); s != Status::ok) return s;
            }
            return Status::ok;
        };
        if (const Status s = visit(0, r); s != Status::ok) return s;
        std::stable_sort(sites.begin(), sites.end(), [](const Site& a, const Site& b) { return a.phi > b.phi; });
        // Local phase: Nelder-Mead from the best sites, skipping lattice
        // neighbours (all |c_j - c'_j| <= 1) of a site already used.
        std::vector<const Site*> used;
        double size = 0.0;
        const int starts = std::max(opt.nm_starts, nf);
        for (const Site& st : sites) {
            if (static_cast<int>(used.size()) >= starts) break;
            bool near = false;
            for (const Site* u : used) {
                int dmax = 0;
                for (int j = 0; j < nf; ++j) dmax = std::max(dmax, std::abs(st.c[j] - u->c[j]));
                near = near || dmax <= 1;
            }
            if (near) continue;
            used.push_back(&st);
            if (const Status s = run_nm(o, st.z, opt.step, opt, size); s != Status::ok) return s;
            ++res.runs;
        }
        double step = opt.step;
        for (int p = 0; p < opt.polish_runs; ++p) {
            step *= 0.5;
            const std::vector<double> zb = o.best_z;
            if (const Status s = run_nm(o, zb, step, opt, size); s != Status::ok) return s;
            ++res.runs;
        }
        if (nf > 3)
            if (const Status s = transfer_polish(o, map, opt); s != Status::ok) return s;
        res.shares = o.best_x;
        res.phi = o.best_phi;
        res.evaluations = o.evaluations;
        res.simplex_size = size;
        out = std::move(res);
        return Status::ok;
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    } catch (...) {
        return Status::internal_error;
    }
}

}  // namespace rcpack
