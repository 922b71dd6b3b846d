// SPDX-License-Identifier: MIT
// Caller-owned workspace: rcp_workspace_size, rcp_pack_ws and
// rcp_phi_ws. Results bit-identical to rcp_pack and rcp_phi; every status;
// and the memory the calls take from the system, counted by replacing
// malloc, calloc, realloc, the aligned allocators and mmap in this program
// (librcpack's calls to them, operator new's included, bind here first).
// The counting is off in sanitizer builds, which replace malloc themselves.
#include <gtest/gtest.h>

#include <sys/mman.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "rcpack.h"
#include "test_util.hpp"

#if defined(RCPACK_NO_INTERPOSE) || defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define COUNTING 0
#else
#define COUNTING 1
#endif

namespace {
// Counted only on the thread that sets `counting` (gtest's own allocations
// outside the measured calls do not count).
thread_local bool counting = false;
std::atomic<long> calls{0}, maps{0};
std::atomic<std::size_t> bytes{0}, largest{0};
void note(std::size_t n) {
    if (!counting) return;
    ++calls;
    bytes += n;
    std::size_t l = largest.load();
    while (n > l && !largest.compare_exchange_weak(l, n)) {
    }
}
struct Counts {
    long calls, maps;
    std::size_t bytes, largest;
};
template <class F>
Counts count(F&& f) {
    calls = maps = 0;
    bytes = largest = 0;
    counting = true;
    f();
    counting = false;
    return {calls.load(), maps.load(), bytes.load(), largest.load()};
}
}  // namespace

#if COUNTING
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
    note(n);
    return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
    note(k * n);
    return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
    note(n);
    return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
void* memalign(std::size_t a, std::size_t n) {
    note(n);
    return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
    note(n);
    return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
    note(n);
    void* p = __libc_memalign(a, n);
    if (!p) return ENOMEM;
    *out = p;
    return 0;
}
void* mmap(void* addr, std::size_t len, int prot, int flags, int fd, off_t off) {
    if (counting) {
        ++maps;
        note(len);
    }
    return reinterpret_cast<void*>(syscall(SYS_mmap, addr, len, prot, flags, fd, off));
}
}
#endif

namespace {

std::int64_t lwork_of(std::int64_t n) {
    std::int64_t l = -1;
    EXPECT_EQ(rcp_workspace_size(n, &l), RCP_SUCCESS);
    return l;
}

TEST(Workspace, SizeQuery) {
    std::int64_t l = 7;
    EXPECT_EQ(rcp_workspace_size(1, nullptr), RCP_ENULL);
    EXPECT_EQ(rcp_workspace_size(0, &l), RCP_EN_RANGE);
    EXPECT_EQ(rcp_workspace_size(-1, &l), RCP_EN_RANGE);
    EXPECT_EQ(rcp_workspace_size(RCPACK_MAX_RODS + 1, &l), RCP_EN_RANGE);
    EXPECT_EQ(l, 7);  // untouched on error
    // The documented formula: n/2 + n/8 + 18, and 262400 more (the radix
    // heap's partly filled chunks) from 2^20 rods on.
    for (std::int64_t n : {std::int64_t(1), std::int64_t(2), std::int64_t(16000), (std::int64_t(1) << 20) - 1,
                           std::int64_t(1) << 20, std::int64_t(100000000), RCPACK_MAX_RODS}) {
        ASSERT_EQ(rcp_workspace_size(n, &l), RCP_SUCCESS);
        const std::int64_t radix = n >= (std::int64_t(1) << 20) ? 262400 : 0;
        EXPECT_EQ(l, n / 2 + n / 8 + 18 + radix) << n;
        EXPECT_LE(double(l) * sizeof(double), 5.0 * double(n) + 144.0 + 8.0 * double(radix)) << "bytes per rod, n = " << n;
    }
    EXPECT_STRNE(rcp_strerror(RCP_EWORKSPACE), rcp_strerror(-12345));
}

TEST(Workspace, StatusesAndUntouchedOutputs) {
    DistPtr d = make_dist({});
    ASSERT_EQ(rcp_dist_add_lognormal(d.get(), 1.0, 0.5, 1.0), RCP_SUCCESS);
    const std::int64_t n = 1000, l = lwork_of(n);
    std::vector<double> work(l), rods(n);
    ASSERT_EQ(rcp_rods(d.get(), n, rods.data()), RCP_SUCCESS);
    double phi = -1.0;
    EXPECT_EQ(rcp_phi_ws(d.get(), n, &phi, nullptr, l), RCP_ENULL);
    EXPECT_EQ(rcp_phi_ws(nullptr, n, &phi, work.data(), l), RCP_ENULL);
    EXPECT_EQ(rcp_phi_ws(d.get(), n, nullptr, work.data(), l), RCP_ENULL);
    EXPECT_EQ(rcp_phi_ws(d.get(), 0, &phi, work.data(), l), RCP_EN_RANGE);
    EXPECT_EQ(rcp_phi_ws(d.get(), RCPACK_MAX_RODS + 1, &phi, work.data(), l), RCP_EN_RANGE);
    EXPECT_EQ(rcp_phi_ws(d.get(), n, &phi, work.data(), l - 1), RCP_EWORKSPACE);
    EXPECT_EQ(rcp_phi_ws(d.get(), n, &phi, work.data(), -1), RCP_EWORKSPACE);
    // A workspace big enough for n rods is not big enough for 2n.
    EXPECT_EQ(rcp_phi_ws(d.get(), 2 * n, &phi, work.data(), l), RCP_EWORKSPACE);
    EXPECT_EQ(rcp_pack_ws(n, rods.data(), RCPACK_GAP_FRACTION, &phi, nullptr, l), RCP_ENULL);
    EXPECT_EQ(rcp_pack_ws(n, nullptr, RCPACK_GAP_FRACTION, &phi, work.data(), l), RCP_ENULL);
    EXPECT_EQ(rcp_pack_ws(n, rods.data(), RCPACK_GAP_FRACTION, nullptr, work.data(), l), RCP_ENULL);
    EXPECT_EQ(rcp_pack_ws(0, rods.data(), RCPACK_GAP_FRACTION, &phi, work.data(), l), RCP_EN_RANGE);
    EXPECT_EQ(rcp_pack_ws(n, rods.data(), RCPACK_GAP_FRACTION, &phi, work.data(), l - 1), RCP_EWORKSPACE);
    EXPECT_EQ(rcp_pack_ws(n, rods.data(), NAN, &phi, work.data(), l), RCP_EINVAL);
    EXPECT_EQ(rcp_pack_ws(n, rods.data(), -0.5, &phi, work.data(), l), RCP_EINVAL);
    std::vector<double> bad = rods;
    std::swap(bad[3], bad[4]);
    EXPECT_EQ(rcp_pack_ws(n, bad.data(), RCPACK_GAP_FRACTION, &phi, work.data(), l), RCP_EUNSORTED);
    bad = rods;
    bad[9] = -1.0;
    EXPECT_EQ(rcp_pack_ws(n, bad.data(), RCPACK_GAP_FRACTION, &phi, work.data(), l), RCP_EBADROD);
    std::vector<double> zeros(n, 0.0);
    EXPECT_EQ(rcp_pack_ws(n, zeros.data(), RCPACK_GAP_FRACTION, &phi, work.data(), l), RCP_EZERORODS);
    DistPtr empty = make_dist({});
    EXPECT_EQ(rcp_phi_ws(empty.get(), n, &phi, work.data(), l), RCP_EEMPTY);
    EXPECT_EQ(phi, -1.0);  // never written by a failed call
    // The same checks as rcp_pack where both apply.
    EXPECT_EQ(rcp_pack(n, bad.data(), RCPACK_GAP_FRACTION, &phi), RCP_EBADROD);
    // f so large that the line overflows.
    EXPECT_EQ(rcp_pack_ws(n, rods.data(), std::numeric_limits<double>::max(), &phi, work.data(), l),
              rcp_pack(n, rods.data(), std::numeric_limits<double>::max(), &phi));
    EXPECT_EQ(phi, -1.0);
}

// Bit-identical to the allocating calls, with a workspace reused across
// calls and sizes and filled with garbage (NaN, huge values) beforehand.
TEST(Workspace, BitIdenticalToAllocatingCalls) {
    std::vector<DistPtr> dists;
    for (int i = 0; i < 5; ++i) dists.push_back(make_dist({}));
    ASSERT_EQ(rcp_dist_add_lognormal(dists[0].get(), 1.0, 1.0, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_mono(dists[1].get(), 1.0, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_mono(dists[1].get(), 7.0, 2.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(dists[2].get(), 3.0, 3.0, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(dists[3].get(), 1.0, 0.3, 0.5), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(dists[3].get(), 1000.0, 0.6, 0.5), RCP_SUCCESS);
    const double D[] = {0.5, 1.0, 1.0, 2.5, 3.0};
    ASSERT_EQ(rcp_dist_add_sample(dists[4].get(), 5, D, nullptr, 1.0), RCP_SUCCESS);
    std::vector<double> work(lwork_of(3000000));
    int round = 0;
    for (std::int64_t n : {std::int64_t(1), std::int64_t(2), std::int64_t(3), std::int64_t(17),
                           std::int64_t(1023), std::int64_t(1024), std::int64_t(64000), std::int64_t(3000000)}) {
        for (const DistPtr& d : dists) {
            for (double& w : work) w = (++round % 2) ? NAN : 1e308;
            double a = -1, b = -2, c = -3, e = -4;
            ASSERT_EQ(rcp_phi(d.get(), n, &a), RCP_SUCCESS);
            ASSERT_EQ(rcp_phi_ws(d.get(), n, &b, work.data(), lwork_of(n)), RCP_SUCCESS);
            EXPECT_EQ(a, b) << "n = " << n;
            std::vector<double> rods(n);
            ASSERT_EQ(rcp_rods(d.get(), n, rods.data()), RCP_SUCCESS);
            ASSERT_EQ(rcp_pack(n, rods.data(), 0.3, &c), RCP_SUCCESS);
            ASSERT_EQ(rcp_pack_ws(n, rods.data(), 0.3, &e, work.data(), std::int64_t(work.size())), RCP_SUCCESS);
            EXPECT_EQ(c, e) << "n = " << n;
        }
    }
}

#if COUNTING
// The counter works: the allocating calls are seen taking their memory.
TEST(Workspace, CounterSeesTheAllocatingCalls) {
    const std::int64_t n = 2000000;  // a 10 MB gap structure: mapped
    std::vector<double> rods(n);
    DistPtr d = make_dist({});
    ASSERT_EQ(rcp_dist_add_lognormal(d.get(), 1.0, 1.0, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_rods(d.get(), n, rods.data()), RCP_SUCCESS);
    double phi = 0;
    const Counts big = count([&] { ASSERT_EQ(rcp_pack(n, rods.data(), RCPACK_GAP_FRACTION, &phi), RCP_SUCCESS); });
    EXPECT_GE(big.largest, std::size_t(lwork_of(n)) * sizeof(double));
    EXPECT_GE(big.maps, 1);
    const Counts small = count([&] { ASSERT_EQ(rcp_pack(1000, rods.data(), RCPACK_GAP_FRACTION, &phi), RCP_SUCCESS); });
    EXPECT_GE(small.calls, 1);  // malloc'd below 2 MiB
    const Counts full = count([&] { ASSERT_EQ(rcp_phi(d.get(), n, &phi), RCP_SUCCESS); });
    EXPECT_GE(full.largest, std::size_t(lwork_of(n)) * sizeof(double));
}

TEST(Workspace, PackWsAllocatesNothing) {
    for (std::int64_t n : {std::int64_t(1), std::int64_t(1000), std::int64_t(2000000)}) {
        DistPtr d = make_dist({});
        ASSERT_EQ(rcp_dist_add_lognormal(d.get(), 1.0, 2.0, 1.0), RCP_SUCCESS);
        std::vector<double> rods(n), work(lwork_of(n));
        ASSERT_EQ(rcp_rods(d.get(), n, rods.data()), RCP_SUCCESS);
        double phi = 0;
        const Counts c = count([&] {
            ASSERT_EQ(rcp_pack_ws(n, rods.data(), RCPACK_GAP_FRACTION, &phi, work.data(), lwork_of(n)),
                      RCP_SUCCESS);
        });
        EXPECT_EQ(c.calls, 0) << "n = " << n;
        EXPECT_EQ(c.maps, 0) << "n = " << n;
        EXPECT_GT(phi, 0.5);
    }
}

// rcp_phi_ws: what is still allocated (rod CDF, quantile tables) does not
// grow with n, and no single block is anywhere near the gap structure.
TEST(Workspace, PhiWsAllocatesOnlyPerDistribution) {
    struct Case {
        const char* name;
        void (*add)(rcp_dist*);
    };
    const Case cases[] = {
        {"lognormal 1", [](rcp_dist* d) { rcp_dist_add_lognormal(d, 1.0, 1.0, 1.0); }},
        {"lognormal 3", [](rcp_dist* d) { rcp_dist_add_lognormal(d, 1.0, 3.0, 1.0); }},
        {"bimodal mono", [](rcp_dist* d) { rcp_dist_add_mono(d, 1.0, 1.0), rcp_dist_add_mono(d, 1000.0, 1.0); }},
        {"two lognormals", [](rcp_dist* d) { rcp_dist_add_lognormal(d, 1.0, 0.5, 1.0), rcp_dist_add_lognormal(d, 8.0, 0.5, 1.0); }},
    };
    for (const Case& k : cases) {
        DistPtr d = make_dist({});
        k.add(d.get());
        Counts at[3];
        const std::int64_t ns[3] = {10000, 2000000, 8000000};
        std::vector<double> work(lwork_of(ns[2]));
        for (int i = 0; i < 3; ++i) {
            double phi = 0;
            at[i] = count([&] {
                ASSERT_EQ(rcp_phi_ws(d.get(), ns[i], &phi, work.data(), lwork_of(ns[i])), RCP_SUCCESS);
            });
            EXPECT_EQ(at[i].maps, 0) << k.name << ", n = " << ns[i];
            EXPECT_LT(at[i].largest, std::size_t(64) << 10) << k.name << ", n = " << ns[i];
            std::printf("%-16s n = %8lld: %ld allocations, %zu bytes (largest %zu)\n", k.name,
                        static_cast<long long>(ns[i]), at[i].calls, at[i].bytes, at[i].largest);
        }
        // 4 times more rods: the same allocations, up to the quantile
        // tables' pieces, whose count grows like log n (2e6 and 8e6 rods get
        // tables built alike; above 2^20 rods their pieces are narrower than
        // at 1e4, for a cheaper polynomial per rod).
        EXPECT_LE(at[2].bytes, 4 * at[1].bytes) << k.name;
        EXPECT_LT(at[2].bytes, std::size_t(lwork_of(ns[2])) * sizeof(double) / 100) << k.name;
    }
}

// A distribution asked again at the same n keeps its rod CDF and tables
// (libsrc/rods/rod_plan.hpp): the call allocates nothing, with the same phi; a
// component added drops them.
TEST(Workspace, SameDistributionAgainAllocatesNothing) {
    DistPtr d = make_dist({{1.0, 0.8, 1.0}});
    ASSERT_EQ(rcp_dist_add_mono(d.get(), 3.0, 0.5), RCP_SUCCESS);
    const std::int64_t n = 2000;
    std::vector<double> work(lwork_of(n));
    double first = -1, again = -1, changed = -1;
    const Counts a = count([&] { ASSERT_EQ(rcp_phi_ws(d.get(), n, &first, work.data(), lwork_of(n)), RCP_SUCCESS); });
    const Counts b = count([&] { ASSERT_EQ(rcp_phi_ws(d.get(), n, &again, work.data(), lwork_of(n)), RCP_SUCCESS); });
    EXPECT_GT(a.calls, 0);
    EXPECT_EQ(b.calls, 0);
    EXPECT_EQ(b.bytes, 0u);
    EXPECT_EQ(again, first);
    ASSERT_EQ(rcp_dist_add_lognormal(d.get(), 10.0, 0.2, 0.2), RCP_SUCCESS);
    const Counts c = count([&] { ASSERT_EQ(rcp_phi_ws(d.get(), n, &changed, work.data(), lwork_of(n)), RCP_SUCCESS); });
    EXPECT_GT(c.calls, 0);
    EXPECT_NE(changed, first);
}
#endif

}  // namespace
