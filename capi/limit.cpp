// SPDX-License-Identifier: MIT
// extern "C" layer of section 5 of rcpack.h, the limit N -> infinity:
// rcp_phi_converged (and its automatic cap), rcp_phi_converged_plan,
// rcp_phi_lognormal_fit. Argument checks and status codes; the kernel is
// libsrc/limit/convergence.cpp.
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "limit/convergence.hpp"
#include "dist_handle.hpp"  // struct rcp_dist
#include "distribution/distribution.hpp"
#include "packing/packer.hpp"

using rcpack_capi::guarded;

namespace {

constexpr double kNoLimit = 0x1p70;  // bytes: no limit known

bool has_volume(const rcp_dist* d) {
    for (const rcpack::Component& c : d->dist.components())
        if (c.volume > 0.0) return true;
    return false;
}

// A byte count from a cgroup limit file ("max" or unreadable: none).
double cgroup_limit(const char* path) {
    std::FILE* f = std::fopen(path, "r");
    if (!f) return kNoLimit;
    char buf[64] = "";
    const bool got = std::fgets(buf, sizeof buf, f) != nullptr;
    std::fclose(f);
    char* end = nullptr;
    const double v = got ? std::strtod(buf, &end) : 0.0;
    return got && end != buf && v > 0.0 ? v : kNoLimit;
}

// Half the memory this process may use (physical memory, or a smaller
// cgroup limit), in rods of a rung's gap structure (rcp_workspace_size:
// 5 bytes per rod).
std::int64_t memory_rods() {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    double bytes = pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
    bytes = std::min({bytes > 0.0 ? bytes : kNoLimit, cgroup_limit("/sys/fs/cgroup/memory.max"),
                      cgroup_limit("/sys/fs/cgroup/memory/memory.limit_in_bytes")});
    if (bytes == kNoLimit) return rcpack::kAutoCapMin;  // nothing known: the old fixed cap
    const double per_rod = 8.0 * static_cast<double>(rcpack::Packer::workspace_doubles(1 << 30)) / (1 << 30);
    return static_cast<std::int64_t>(std::min(0.5 * bytes / per_rod, 0x1p62));
}

std::int64_t clamp_rods(double n) { return static_cast<std::int64_t>(std::min(n, 0x1p62)); }

// The ladder's start N_0 of d, and the cap that n_max stands for
// (RCPACK_N_AUTO: the automatic one; else n_max itself).
rcpack::Status ladder_and_cap(const rcp_dist* d, std::int64_t n_max, double& n0, std::int64_t& cap) {
    if (const rcpack::Status s = rcpack::ladder_start(d->dist, n0); s != rcpack::Status::ok) return s;
    cap = n_max == RCPACK_N_AUTO ? rcpack::auto_cap(n0, memory_rods()) : n_max;
    return rcpack::Status::ok;
}

}  // namespace

extern "C" {

int rcp_phi_converged(const rcp_dist* d, double tol, int64_t n_max, double* phi, double* err,
                      int64_t* n_used) {
    if (!d || !phi || !err || !n_used) return RCP_ENULL;
    if (!std::isfinite(tol) || !(tol > 0.0)) return RCP_EINVAL;
    if (n_max < 0 || n_max > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    if (!has_volume(d)) return RCP_EEMPTY;
    return guarded([&] {
        double n0 = 0.0;
        std::int64_t cap = 0;
        if (const rcpack::Status s = ladder_and_cap(d, n_max, n0, cap); s != rcpack::Status::ok) return s;
        rcpack::ConvergedResult r;
        const rcpack::Status s = rcpack::phi_converged(d->dist, RCPACK_GAP_FRACTION, tol, cap, r, nullptr, &d->plans);
        if (s != rcpack::Status::ok) return s;
        *phi = r.phi;
        *err = r.err;
        *n_used = r.n_used;
        return r.converged ? rcpack::Status::ok : rcpack::Status::not_converged;
    });
}

int rcp_phi_converged_plan(const rcp_dist* d, int64_t n_max, int64_t* n_start, int64_t* n_first_error,
                           int64_t* n_cap) {
    if (!d) return RCP_ENULL;
    if (n_max < 0 || n_max > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    if (!has_volume(d)) return RCP_EEMPTY;
    return guarded([&] {
        double n0 = 0.0;
        std::int64_t cap = 0;
        if (const rcpack::Status s = ladder_and_cap(d, n_max, n0, cap); s != rcpack::Status::ok) return s;
        const std::int64_t start = clamp_rods(n0);
        const std::int64_t first = clamp_rods(rcpack::ladder_rung(start, rcpack::kFirstEstimateRung));
        if (n_start) *n_start = start;
        if (n_first_error) *n_first_error = first;
        if (n_cap) *n_cap = cap;
        return rcpack::Status::ok;
    });
}

double rcp_phi_lognormal_fit(double sigma) { return rcpack::lognormal_fit(sigma); }

}  // extern "C"
