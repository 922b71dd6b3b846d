// SPDX-License-Identifier: MIT
// extern "C" layer of section 7 of rcpack.h, 3-D packing: the options'
// defaults, one packing of a distribution's spheres (libsrc/spheres) by the
// event-driven packer (libsrc/pack3d) with its contact analysis, and k
// packings of consecutive seeds on threads.
//
// Each packing runs in memory of its own (the kernel's, and its positions
// and radii, kept for the analysis whether or not the caller wants them),
// so packings on threads share nothing but the const distribution, and a
// packing's bytes do not depend on the thread that ran it. The caller's
// results and arrays are written only once every packing has succeeded.
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <exception>
#include <thread>
#include <vector>

#include "dist_handle.hpp"
#include "pack3d/analysis.hpp"
#include "pack3d/packer3d.hpp"
#include "spheres/sphere_diameters.hpp"

namespace {

using rcpack::Status;
using rcpack_capi::code;
namespace p3 = rcpack::pack3d;

static_assert(RCPACK_PACK3D_OPTIONS_SIZE_V1 == sizeof(rcp_pack3d_options), "options version 1");
static_assert(RCPACK_PACK3D_RESULT_SIZE_V1 == sizeof(rcp_pack3d_result), "result version 1");
static_assert(rcpack::kFewSpheres == RCPACK_PACK3D_FEW_SPHERES, "few spheres");
static_assert(rcpack::kSpheresPhiLimit == RCPACK_PACK3D_PHI_LIMIT, "finite-size warning");
static_assert(p3::kLargestDiameter == RCPACK_PACK3D_LARGEST_DIAMETER, "box rule");
static_assert(RCP_PACK3D_JAMMED == static_cast<int>(p3::Stop::jammed) &&
                  RCP_PACK3D_COLLISION_CAP == static_cast<int>(p3::Stop::collision_cap) &&
                  RCP_PACK3D_WALL_CAP == static_cast<int>(p3::Stop::wall_cap) &&
                  RCP_PACK3D_TIME_CAP == static_cast<int>(p3::Stop::time_cap),
              "stop reasons");

// A contact: a pair whose gap is below this fraction of its contact
// distance (libsrc/pack3d/analysis.hpp); at the default pressure stop
// (1e12) contacts are closer than 1e-11 and other pairs far further.
constexpr double kContactGap = 1e-9;
// q6 above this: a packing that has begun to crystallise.
constexpr double kOrderedQ6 = 0.1;

rcp_pack3d_options defaults() {
    const p3::Options k;
    rcp_pack3d_options o{};
    o.struct_size = sizeof(rcp_pack3d_options);
    o.spheres = RCPACK_PACK3D_SPHERES_DEFAULT;
    o.seed = k.seed;
    o.phi_init = k.phi_init;
    o.growth_rate = k.growth_rate;
    o.pressure_max = k.pressure_max;
    o.max_collisions = k.max_collisions;
    o.max_time = k.max_time;
    o.max_wall_seconds = k.max_wall_seconds;
    o.renorm_interval = k.renorm_interval;
    o.skin = k.skin;
    o.progress = nullptr;
    o.user = nullptr;
    return o;
}

bool finite_at_least(double x, double lo) { return std::isfinite(x) && x >= lo; }

// The caller's options (NULL: the defaults), checked. EINVAL for a version
// too old or a value out of its range (the sphere count is rcp_spheres').
int read_options(const rcp_pack3d_options* in, rcp_pack3d_options* o) {
    *o = defaults();
    if (!in) return RCP_SUCCESS;
    if (in->struct_size < RCPACK_PACK3D_OPTIONS_SIZE_V1) return RCP_EINVAL;
    std::memcpy(o, in, std::min<std::size_t>(static_cast<std::size_t>(in->struct_size), sizeof(*o)));
    o->struct_size = sizeof(*o);
    const bool ok = o->phi_init > 0.0 && o->phi_init <= RCPACK_PACK3D_PHI_INIT_MAX && o->growth_rate > 0.0 &&
                    std::isfinite(o->growth_rate) && o->pressure_max > 1.0 && std::isfinite(o->pressure_max) &&
                    o->max_collisions >= 0 && finite_at_least(o->max_time, 0.0) &&
                    finite_at_least(o->max_wall_seconds, 0.0) && o->renorm_interval > 0.0 &&
                    o->renorm_interval <= 1000.0 && o->skin > 0.0 && o->skin <= 10.0;
    return ok ? RCP_SUCCESS : RCP_EINVAL;
}

p3::Options kernel_options(const rcp_pack3d_options& o, std::uint64_t seed) {
    p3::Options k;
    k.phi_init = o.phi_init;
    k.growth_rate = o.growth_rate;
    k.seed = seed;
    k.pressure_max = o.pressure_max;
    k.max_collisions = o.max_collisions;
    k.max_time = o.max_time;
    k.max_wall_seconds = o.max_wall_seconds;
    k.renorm_interval = o.renorm_interval;
    k.skin = o.skin;
    return k;
}

// The spheres of one call: drawn once, shared (const) by its packings.
struct Spheres {
    std::vector<double> diameters;
    rcpack::SphereReport report;
};

// What runs one packing: the caller's callback in the public struct, and
// the call's cancel flag, raised by any packing's callback and seen by all.
struct Job {
    const rcp_pack3d_options* opt;
    const Spheres* spheres;
    std::atomic<bool>* cancel;
    int index;
    std::uint64_t seed;
    // out
    int status = RCP_SUCCESS;
    rcp_pack3d_result result{};
    std::vector<double> positions, radii;
};

int on_progress(void* user, const p3::Progress* k) {
    Job& job = *static_cast<Job*>(user);
    if (job.opt->progress && !job.cancel->load(std::memory_order_relaxed)) {
        rcp_pack3d_progress pr{};
        pr.struct_size = sizeof(pr);
        pr.packing = job.index;
        pr.phase = k->phase;
        pr.seed = job.seed;
        pr.collisions = k->collisions;
        pr.phi = k->phi;
        pr.reduced_pressure = k->pressure;
        pr.seconds = k->wall_seconds;
        if (job.opt->progress(job.opt->user, &pr) != 0) job.cancel->store(true, std::memory_order_relaxed);
    }
    return job.cancel->load(std::memory_order_relaxed) ? 1 : 0;
}

// One packing and its analysis, into job (never throws: statuses).
void run(Job& job) {
    job.status = rcpack_capi::guarded([&]() -> Status {
        const std::int64_t n = static_cast<std::int64_t>(job.spheres->diameters.size());
        p3::Options k = kernel_options(*job.opt, job.seed);
        k.progress = on_progress;
        k.user = &job;
        job.positions.assign(3 * static_cast<std::size_t>(n), 0.0);
        job.radii.assign(static_cast<std::size_t>(n), 0.0);
        p3::Result res;
        Status s = p3::pack(job.spheres->diameters.data(), n, k, job.positions.data(), job.radii.data(), &res);
        if (s != Status::ok) return s;
        if (res.stop == p3::Stop::cancelled) return Status::cancelled;
        std::vector<std::uint8_t> rattler(static_cast<std::size_t>(n));
        p3::ContactStats st;
        s = p3::contact_stats(n, res.box, job.positions.data(), job.radii.data(), kContactGap, &st, rattler.data());
        if (s != Status::ok) return s;
        double q6 = 0.0;
        std::int64_t bonds = 0;
        s = p3::q6_global(n, res.box, job.positions.data(), job.radii.data(), 1.0 + kContactGap, rattler.data(), &q6,
                          &bonds);
        if (s != Status::ok) return s;
        rcp_pack3d_result& r = job.result;
        r.struct_size = sizeof(r);
        r.seed = job.seed;
        r.phi = res.phi;
        r.box = res.box;
        r.reduced_pressure = res.pressure;
        r.stop = static_cast<int>(res.stop);
        r.jammed = res.jammed ? 1 : 0;
        r.collisions = res.collisions;
        r.collisions_init = res.collisions_init;
        r.time = res.time;
        r.seconds = res.wall_seconds;
        r.contacts = st.mean_contacts;
        r.rattlers = st.rattlers;
        r.q6 = q6;
        r.max_overlap = st.max_overlap;
        r.bytes = res.bytes + static_cast<std::int64_t>((job.positions.capacity() + job.radii.capacity()) * 8 +
                                                        rattler.capacity());
        std::int64_t w = 0;
        if (job.spheres->report.few_spheres) w |= RCPACK_PACK3D_WARN_FEW_SPHERES;
        if (job.spheres->report.finite_size) w |= RCPACK_PACK3D_WARN_FINITE_SIZE;
        if (q6 > kOrderedQ6) w |= RCPACK_PACK3D_WARN_ORDERED;
        if (!res.jammed) w |= RCPACK_PACK3D_WARN_NOT_JAMMED;
        r.warnings = w;
        return Status::ok;
    });
}

// The result structs of the caller: k of struct_size bytes each, all alike
// and holding version 1.
bool results_valid(const rcp_pack3d_result* results, int k) {
    const std::int64_t size = results[0].struct_size;
    if (size < RCPACK_PACK3D_RESULT_SIZE_V1) return false;
    const char* base = reinterpret_cast<const char*>(results);
    for (int j = 1; j < k; ++j) {
        std::int64_t s = 0;
        std::memcpy(&s, base + static_cast<std::size_t>(j) * static_cast<std::size_t>(size), sizeof(s));
        if (s != size) return false;
    }
    return true;
}

int pack_many(const rcp_dist* d, const rcp_pack3d_options* in, int k, int threads, rcp_pack3d_result* results,
              double* positions, double* radii) {
    if (!d || !results) return RCP_ENULL;
    if (k < 1 || threads < 1) return RCP_EINVAL;
    if (!results_valid(results, k)) return RCP_EINVAL;
    rcp_pack3d_options o;
    if (const int s = read_options(in, &o); s != RCP_SUCCESS) return s;
    const std::int64_t n = o.spheres;
    if (n < 2 || n >= (std::int64_t(1) << 31) - 1) return RCP_EN_RANGE;
    if (positions && static_cast<std::uint64_t>(n) * 3 * static_cast<std::uint64_t>(k) > (std::uint64_t(1) << 60))
        return RCP_EN_RANGE;

    Spheres sp;
    sp.diameters.resize(static_cast<std::size_t>(n));
    if (const Status s = rcpack::sphere_diameters(d->dist, n, sp.diameters.data(), nullptr, &sp.report);
        s != Status::ok)
        return code(s);

    std::atomic<bool> cancel{false};
    std::vector<Job> jobs;
    jobs.reserve(static_cast<std::size_t>(k));
    for (int j = 0; j < k; ++j) {
        Job job;
        job.opt = &o;
        job.spheres = &sp;
        job.cancel = &cancel;
        job.index = j;
        job.seed = o.seed + static_cast<std::uint64_t>(j);
        jobs.push_back(std::move(job));
    }
    // Packings taken in seed order by the threads as they come free.
    std::atomic<int> next{0};
    auto worker = [&]() {
        for (int j; (j = next.fetch_add(1)) < k;) {
            if (cancel.load()) {
                jobs[j].status = RCP_ECANCELLED;
                continue;
            }
            run(jobs[j]);
            // A packing that fails fails the call: the others stop too.
            if (jobs[j].status != RCP_SUCCESS) cancel.store(true);
        }
    };
    const int nt = std::min(threads, k);
    std::vector<std::thread> pool;
    try {
        for (int t = 1; t < nt; ++t) pool.emplace_back(worker);
    } catch (const std::exception&) {
        // Fewer threads than asked: the ones started and this one do the work.
    }
    worker();
    for (std::thread& t : pool) t.join();

    // The first failure in seed order that is not the stop it caused in
    // the others; else the callback's cancel.
    int cancelled = RCP_SUCCESS;
    for (const Job& job : jobs) {
        if (job.status == RCP_ECANCELLED) cancelled = RCP_ECANCELLED;
        else if (job.status != RCP_SUCCESS) return job.status;
    }
    if (cancelled != RCP_SUCCESS) return cancelled;
    const std::size_t stride = static_cast<std::size_t>(results[0].struct_size);
    const std::size_t n3 = 3 * static_cast<std::size_t>(n);
    for (int j = 0; j < k; ++j) {
        char* out = reinterpret_cast<char*>(results) + static_cast<std::size_t>(j) * stride;
        rcp_pack3d_result r = jobs[j].result;
        r.struct_size = static_cast<std::int64_t>(stride);
        std::memcpy(out, &r, sizeof(r));  // the fields of version 1; a larger struct keeps its tail
        if (positions) std::copy(jobs[j].positions.begin(), jobs[j].positions.end(), positions + j * n3);
        if (radii) std::copy(jobs[j].radii.begin(), jobs[j].radii.end(), radii + j * static_cast<std::size_t>(n));
    }
    return RCP_SUCCESS;
}

}  // namespace

extern "C" {

int rcp_pack3d_defaults(rcp_pack3d_options* o) {
    if (!o) return RCP_ENULL;
    if (o->struct_size < RCPACK_PACK3D_OPTIONS_SIZE_V1) return RCP_EINVAL;
    const rcp_pack3d_options def = defaults();
    const std::int64_t size = o->struct_size;
    std::memcpy(o, &def, sizeof(def));
    o->struct_size = size;
    return RCP_SUCCESS;
}

int rcp_pack3d(const rcp_dist* d, const rcp_pack3d_options* o, rcp_pack3d_result* r, double* positions,
               double* radii) {
    return rcpack_capi::guarded([&] { return pack_many(d, o, 1, 1, r, positions, radii); });
}

int rcp_pack3d_many(const rcp_dist* d, const rcp_pack3d_options* o, int k, int threads, rcp_pack3d_result* results,
                    double* positions, double* radii) {
    return rcpack_capi::guarded([&] { return pack_many(d, o, k, threads, results, positions, radii); });
}

}  // extern "C"
