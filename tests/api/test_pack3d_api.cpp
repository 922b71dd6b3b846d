// SPDX-License-Identifier: MIT
// Section 7 of rcpack.h, 3-D packing, through the C API: the options'
// defaults and versions, a quick packing checked as a packing (no overlap,
// pressure, isostatic contacts, phi from its own radii and box), the same
// bytes on one and two threads and for one packing alone, the caps and
// cancellation, and every refusal leaving the caller's memory as it was.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "rcpack.h"

namespace {

struct DistDeleter {
    void operator()(rcp_dist* d) const { rcp_dist_destroy(d); }
};
using Dist = std::unique_ptr<rcp_dist, DistDeleter>;

Dist make_mono() {
    rcp_dist* d = nullptr;
    EXPECT_EQ(rcp_dist_create(&d), RCP_SUCCESS);
    EXPECT_EQ(rcp_dist_add_mono(d, 1.0, 1.0), RCP_SUCCESS);
    return Dist(d);
}

// Table 2's binary mixture, row 3: monodisperse d43 1 and 2, equal volumes.
Dist make_binary() {
    rcp_dist* d = nullptr;
    EXPECT_EQ(rcp_dist_create(&d), RCP_SUCCESS);
    EXPECT_EQ(rcp_dist_add_mono(d, 1.0, 0.5), RCP_SUCCESS);
    EXPECT_EQ(rcp_dist_add_mono(d, 2.0, 0.5), RCP_SUCCESS);
    return Dist(d);
}

rcp_pack3d_options opts(int64_t n) {
    rcp_pack3d_options o;
    std::memset(&o, 0, sizeof(o));
    o.struct_size = sizeof(o);
    EXPECT_EQ(rcp_pack3d_defaults(&o), RCP_SUCCESS);
    o.spheres = n;
    return o;
}

rcp_pack3d_result blank_result() {
    rcp_pack3d_result r;
    std::memset(&r, 0x5a, sizeof(r));
    r.struct_size = sizeof(r);
    return r;
}

constexpr double kPi = 3.14159265358979323846;

// The minimum-image distance of spheres i and j over their contact distance, minus 1.
double gap(const std::vector<double>& x, const std::vector<double>& r, double box, size_t i, size_t j) {
    double s = 0.0;
    for (int k = 0; k < 3; ++k) {
        double d = x[3 * i + k] - x[3 * j + k];
        d -= box * std::nearbyint(d / box);
        s += d * d;
    }
    return std::sqrt(s) / (r[i] + r[j]) - 1.0;
}

TEST(Pack3dApi, Defaults) {
    rcp_pack3d_options o;
    std::memset(&o, 0, sizeof(o));
    EXPECT_EQ(rcp_pack3d_defaults(nullptr), RCP_ENULL);
    EXPECT_EQ(rcp_pack3d_defaults(&o), RCP_EINVAL);  // struct_size not set
    o.struct_size = RCPACK_PACK3D_OPTIONS_SIZE_V1;
    ASSERT_EQ(rcp_pack3d_defaults(&o), RCP_SUCCESS);
    EXPECT_EQ(o.struct_size, RCPACK_PACK3D_OPTIONS_SIZE_V1);
    EXPECT_EQ(o.spheres, RCPACK_PACK3D_SPHERES_DEFAULT);
    EXPECT_EQ(o.seed, 1u);
    EXPECT_GT(o.phi_init, 0.0);
    EXPECT_LE(o.phi_init, RCPACK_PACK3D_PHI_INIT_MAX);
    EXPECT_GT(o.growth_rate, 0.0);
    EXPECT_EQ(o.pressure_max, 1e12);
    EXPECT_EQ(o.progress, nullptr);
    // A caller compiled against a later, larger struct: its tail is left alone.
    struct Later {
        rcp_pack3d_options o;
        double tail;
    } later;
    std::memset(&later, 0, sizeof(later));
    later.o.struct_size = sizeof(later);
    later.tail = 42.0;
    ASSERT_EQ(rcp_pack3d_defaults(&later.o), RCP_SUCCESS);
    EXPECT_EQ(later.o.struct_size, static_cast<int64_t>(sizeof(later)));
    EXPECT_EQ(later.tail, 42.0);
    EXPECT_EQ(later.o.growth_rate, o.growth_rate);
}

// A quick packing, checked as a packing. rattler_share: the most rattlers
// expected (a few per cent for monodisperse spheres; in the binary mixture
// of 8 small spheres to 1 large the small ones rattle more: 22% seen).
// random: the mixture cannot crystallise, so q6 must be low; 300
// monodisperse spheres may begin to (q6 0.11 seen), which the warning says.
void check_quick_packing(const Dist& d, double rattler_share, bool random) {
    const int64_t n = 300;
    const rcp_pack3d_options o = opts(n);
    rcp_pack3d_result r = blank_result();
    std::vector<double> x(3 * n), rad(n);
    ASSERT_EQ(rcp_pack3d(d.get(), &o, &r, x.data(), rad.data()), RCP_SUCCESS);
    EXPECT_EQ(r.struct_size, static_cast<int64_t>(sizeof(r)));
    EXPECT_EQ(r.seed, 1u);
    EXPECT_EQ(r.stop, RCP_PACK3D_JAMMED);
    EXPECT_EQ(r.jammed, 1);
    EXPECT_GE(r.reduced_pressure, 1e12);
    EXPECT_EQ(r.warnings & RCPACK_PACK3D_WARN_NOT_JAMMED, 0);
    EXPECT_GT(r.collisions, 0);
    EXPECT_GT(r.bytes, 0);
    // phi from the packing's own radii and box.
    double v = 0.0;
    for (double ri : rad) v += 4.0 / 3.0 * kPi * ri * ri * ri;
    EXPECT_NEAR(v / (r.box * r.box * r.box), r.phi, 1e-13 * r.phi);
    // Positions in the box; radii in the ratio of the spheres (1 : 2).
    for (double c : x) {
        EXPECT_GE(c, 0.0);
        EXPECT_LT(c, r.box);
    }
    std::vector<double> diam(n);
    ASSERT_EQ(rcp_spheres(d.get(), n, diam.data(), nullptr, nullptr, nullptr), RCP_SUCCESS);
    for (int64_t i = 0; i < n; ++i) EXPECT_NEAR(2.0 * rad[i] / diam[i], 2.0 * rad[0] / diam[0], 1e-12);
    std::printf("phi %.6f Z %.3f rattlers %lld q6 %.4f p %.3g\n", r.phi, r.contacts, (long long)r.rattlers, r.q6,
                r.reduced_pressure);
    // No pair closer than its contact distance by more than 1e-12 of it.
    double worst = 0.0;
    for (int64_t i = 0; i < n; ++i)
        for (int64_t j = i + 1; j < n; ++j) worst = std::min(worst, gap(x, rad, r.box, i, j));
    EXPECT_GE(worst, -1e-12);
    EXPECT_NEAR(r.max_overlap, -worst, 1e-15);
    // Jammed: the non-rattlers near isostatic (6), few rattlers, no order.
    EXPECT_GT(r.contacts, 5.5);
    EXPECT_LT(r.contacts, 6.5);
    EXPECT_LT(r.rattlers, rattler_share * n);
    EXPECT_GT(r.phi, 0.60);
    EXPECT_LT(r.phi, 0.72);
    EXPECT_GT(r.q6, 0.0);
    if (random) EXPECT_LT(r.q6, 0.1);
    EXPECT_EQ((r.warnings & RCPACK_PACK3D_WARN_ORDERED) != 0, r.q6 > 0.1);
}

TEST(Pack3dApi, QuickMonodispersePackingIsJammedAndSound) { check_quick_packing(make_mono(), 0.1, false); }
TEST(Pack3dApi, QuickBinaryPackingIsJammedAndSound) { check_quick_packing(make_binary(), 0.3, true); }

bool same_except_wall(const rcp_pack3d_result& a, const rcp_pack3d_result& b) {
    rcp_pack3d_result x = a, y = b;
    x.seconds = y.seconds = 0.0;
    return std::memcmp(&x, &y, sizeof(x)) == 0;
}

// k packings: the bytes of each seed alone, on one thread and on two.
TEST(Pack3dApi, ManyIsDeterministicOnAnyThreadCount) {
    const Dist d = make_mono();
    const int64_t n = 120;
    const int k = 3;
    rcp_pack3d_options o = opts(n);
    o.seed = 7;
    std::vector<rcp_pack3d_result> r1(k), r2(k);
    for (int j = 0; j < k; ++j) r1[j] = r2[j] = blank_result();
    std::vector<double> x1(3 * n * k), x2(3 * n * k), a1(n * k), a2(n * k);
    ASSERT_EQ(rcp_pack3d_many(d.get(), &o, k, 1, r1.data(), x1.data(), a1.data()), RCP_SUCCESS);
    ASSERT_EQ(rcp_pack3d_many(d.get(), &o, k, 2, r2.data(), x2.data(), a2.data()), RCP_SUCCESS);
    EXPECT_EQ(x1, x2);
    EXPECT_EQ(a1, a2);
    for (int j = 0; j < k; ++j) {
        EXPECT_TRUE(same_except_wall(r1[j], r2[j])) << j;
        EXPECT_EQ(r1[j].seed, 7u + j);
    }
    EXPECT_NE(r1[0].phi, r1[1].phi);  // seeds differ
    // Packing 2 alone.
    rcp_pack3d_options o2 = o;
    o2.seed = 9;
    rcp_pack3d_result one = blank_result();
    std::vector<double> x(3 * n), a(n);
    ASSERT_EQ(rcp_pack3d(d.get(), &o2, &one, x.data(), a.data()), RCP_SUCCESS);
    EXPECT_TRUE(same_except_wall(one, r1[2]));
    EXPECT_TRUE(std::equal(x.begin(), x.end(), x1.begin() + 2 * 3 * n));
    EXPECT_TRUE(std::equal(a.begin(), a.end(), a1.begin() + 2 * n));
    // No arrays: the same results.
    rcp_pack3d_result bare = blank_result();
    ASSERT_EQ(rcp_pack3d(d.get(), &o2, &bare, nullptr, nullptr), RCP_SUCCESS);
    EXPECT_TRUE(same_except_wall(one, bare));
}

// Result structs of a caller compiled against a later, larger version: the
// stride is their struct_size, and their tails are left alone.
TEST(Pack3dApi, LargerResultStructsKeepTheirTail) {
    const Dist d = make_mono();
    const rcp_pack3d_options o = opts(60);
    struct Later {
        rcp_pack3d_result r;
        double tail;
    } later[2];
    for (Later& l : later) {
        std::memset(&l, 0, sizeof l);
        l.r.struct_size = sizeof(Later);
        l.tail = 42.0;
    }
    ASSERT_EQ(rcp_pack3d_many(d.get(), &o, 2, 2, &later[0].r, nullptr, nullptr), RCP_SUCCESS);
    for (int j = 0; j < 2; ++j) {
        EXPECT_EQ(later[j].r.struct_size, static_cast<int64_t>(sizeof(Later)));
        EXPECT_EQ(later[j].tail, 42.0);
        EXPECT_EQ(later[j].r.seed, 1u + j);
        rcp_pack3d_options one = o;
        one.seed = 1u + j;
        rcp_pack3d_result r = blank_result();
        ASSERT_EQ(rcp_pack3d(d.get(), &one, &r, nullptr, nullptr), RCP_SUCCESS);
        rcp_pack3d_result got = later[j].r;
        got.struct_size = r.struct_size;
        EXPECT_TRUE(same_except_wall(got, r)) << j;
    }
}

TEST(Pack3dApi, CapIsNotJammed) {
    const Dist d = make_mono();
    rcp_pack3d_options o = opts(100);
    o.max_collisions = 500;
    rcp_pack3d_result r = blank_result();
    ASSERT_EQ(rcp_pack3d(d.get(), &o, &r, nullptr, nullptr), RCP_SUCCESS);
    EXPECT_EQ(r.stop, RCP_PACK3D_COLLISION_CAP);
    EXPECT_EQ(r.jammed, 0);
    EXPECT_NE(r.warnings & RCPACK_PACK3D_WARN_NOT_JAMMED, 0);
    EXPECT_LT(r.reduced_pressure, 1e12);
    EXPECT_LT(r.phi, 0.6);
}

struct Seen {
    std::atomic<int> calls{0};
    std::atomic<int> bad{0};
    int stop_after = 0;  // 0: never
};

int watch(void* user, const rcp_pack3d_progress* p) {
    Seen& s = *static_cast<Seen*>(user);
    if (p->struct_size != static_cast<int64_t>(sizeof(rcp_pack3d_progress)) || p->packing < 0 || p->packing > 2 ||
        p->seed != 1u + static_cast<uint64_t>(p->packing) || (p->phase != 0 && p->phase != 1) || !(p->phi > 0.0))
        ++s.bad;
    const int c = ++s.calls;
    return s.stop_after > 0 && c >= s.stop_after ? 1 : 0;
}

TEST(Pack3dApi, ProgressAndCancel) {
    const Dist d = make_mono();
    rcp_pack3d_options o = opts(100);
    Seen seen;
    o.progress = watch;
    o.user = &seen;
    rcp_pack3d_result r = blank_result();
    ASSERT_EQ(rcp_pack3d(d.get(), &o, &r, nullptr, nullptr), RCP_SUCCESS);
    EXPECT_GT(seen.calls.load(), 0);
    EXPECT_EQ(seen.bad.load(), 0);
    // The progress callback does not change the packing.
    rcp_pack3d_options quiet = opts(100);
    rcp_pack3d_result q = blank_result();
    ASSERT_EQ(rcp_pack3d(d.get(), &quiet, &q, nullptr, nullptr), RCP_SUCCESS);
    EXPECT_TRUE(same_except_wall(r, q));

    // Cancelled: every packing stops, nothing is written.
    Seen stop;
    stop.stop_after = 2;
    o.user = &stop;
    std::vector<rcp_pack3d_result> rs(3);
    for (auto& x : rs) x = blank_result();
    const std::vector<rcp_pack3d_result> before = rs;
    std::vector<double> pos(3 * 100 * 3, -1.0);
    ASSERT_EQ(rcp_pack3d_many(d.get(), &o, 3, 2, rs.data(), pos.data(), nullptr), RCP_ECANCELLED);
    EXPECT_EQ(std::memcmp(rs.data(), before.data(), sizeof(rcp_pack3d_result) * 3), 0);
    for (double p : pos) EXPECT_EQ(p, -1.0);
    EXPECT_LT(stop.calls.load(), 40);  // stopped soon, not run to the end
}

// Every refusal: its status, and the caller's result and arrays as they were.
TEST(Pack3dApi, BadInputIsRefusedAndLosesNothing) {
    const Dist d = make_mono();
    struct Case {
        const char* what;
        int status;
        void (*edit)(rcp_pack3d_options&);
    };
    const Case cases[] = {
        {"one sphere", RCP_EN_RANGE, [](rcp_pack3d_options& o) { o.spheres = 1; }},
        {"2^31 - 1 spheres", RCP_EN_RANGE, [](rcp_pack3d_options& o) { o.spheres = (int64_t(1) << 31) - 1; }},
        {"phi_init 0", RCP_EINVAL, [](rcp_pack3d_options& o) { o.phi_init = 0.0; }},
        {"phi_init 0.55", RCP_EINVAL, [](rcp_pack3d_options& o) { o.phi_init = 0.55; }},
        {"phi_init NaN", RCP_EINVAL, [](rcp_pack3d_options& o) { o.phi_init = std::nan(""); }},
        {"growth 0", RCP_EINVAL, [](rcp_pack3d_options& o) { o.growth_rate = 0.0; }},
        {"growth NaN", RCP_EINVAL, [](rcp_pack3d_options& o) { o.growth_rate = std::nan(""); }},
        {"growth inf", RCP_EINVAL, [](rcp_pack3d_options& o) { o.growth_rate = INFINITY; }},
        {"pressure 1", RCP_EINVAL, [](rcp_pack3d_options& o) { o.pressure_max = 1.0; }},
        {"collision cap < 0", RCP_EINVAL, [](rcp_pack3d_options& o) { o.max_collisions = -1; }},
        {"time cap NaN", RCP_EINVAL, [](rcp_pack3d_options& o) { o.max_time = std::nan(""); }},
        {"wall cap < 0", RCP_EINVAL, [](rcp_pack3d_options& o) { o.max_wall_seconds = -1.0; }},
        {"renorm 0", RCP_EINVAL, [](rcp_pack3d_options& o) { o.renorm_interval = 0.0; }},
        {"skin 0", RCP_EINVAL, [](rcp_pack3d_options& o) { o.skin = 0.0; }},
        {"old struct", RCP_EINVAL, [](rcp_pack3d_options& o) { o.struct_size = 8; }},
    };
    for (const Case& c : cases) {
        rcp_pack3d_options o = opts(50);
        c.edit(o);
        rcp_pack3d_result r = blank_result();
        const rcp_pack3d_result before = r;
        std::vector<double> x(150, -3.0), a(50, -4.0);
        EXPECT_EQ(rcp_pack3d(d.get(), &o, &r, x.data(), a.data()), c.status) << c.what;
        EXPECT_EQ(std::memcmp(&r, &before, sizeof(r)), 0) << c.what;
        for (double v : x) EXPECT_EQ(v, -3.0) << c.what;
        for (double v : a) EXPECT_EQ(v, -4.0) << c.what;
    }
    rcp_pack3d_options o = opts(50);
    rcp_pack3d_result r = blank_result();
    EXPECT_EQ(rcp_pack3d(nullptr, &o, &r, nullptr, nullptr), RCP_ENULL);
    EXPECT_EQ(rcp_pack3d(d.get(), &o, nullptr, nullptr, nullptr), RCP_ENULL);
    r.struct_size = 16;
    EXPECT_EQ(rcp_pack3d(d.get(), &o, &r, nullptr, nullptr), RCP_EINVAL);
    r = blank_result();
    EXPECT_EQ(rcp_pack3d_many(d.get(), &o, 0, 1, &r, nullptr, nullptr), RCP_EINVAL);
    EXPECT_EQ(rcp_pack3d_many(d.get(), &o, 1, 0, &r, nullptr, nullptr), RCP_EINVAL);
    rcp_pack3d_result two[2] = {blank_result(), blank_result()};
    two[1].struct_size = 64;  // not alike
    EXPECT_EQ(rcp_pack3d_many(d.get(), &o, 2, 1, two, nullptr, nullptr), RCP_EINVAL);
    // An empty distribution; a distribution too wide for its spheres.
    rcp_dist* e = nullptr;
    ASSERT_EQ(rcp_dist_create(&e), RCP_SUCCESS);
    const Dist empty(e);
    r = blank_result();
    EXPECT_EQ(rcp_pack3d(empty.get(), &o, &r, nullptr, nullptr), RCP_EEMPTY);
    rcp_dist* w = nullptr;
    ASSERT_EQ(rcp_dist_create(&w), RCP_SUCCESS);
    const Dist wide(w);
    ASSERT_EQ(rcp_dist_add_mono(wide.get(), 1.0, 0.5), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_mono(wide.get(), 20.0, 0.5), RCP_SUCCESS);
    EXPECT_EQ(rcp_pack3d(wide.get(), &o, &r, nullptr, nullptr), RCP_EN_RANGE);
    int64_t n_min = 0;
    EXPECT_EQ(rcp_spheres(wide.get(), 50, nullptr, nullptr, nullptr, &n_min), RCP_EN_RANGE);
    EXPECT_GT(n_min, 50);
}

// The n_min rcp_spheres reports is packed: its box rule is the packer's.
TEST(Pack3dApi, NMinIsPacked) {
    struct Case {
        const char* what;
        void (*add)(rcp_dist*);
    };
    const Case cases[] = {
        {"mono", [](rcp_dist* d) { rcp_dist_add_mono(d, 1.0, 1.0); }},
        {"lognormal 0.6", [](rcp_dist* d) { rcp_dist_add_lognormal(d, 1.0, 0.6, 1.0); }},
        {"1 and 2", [](rcp_dist* d) { rcp_dist_add_mono(d, 1.0, 0.5), rcp_dist_add_mono(d, 2.0, 0.5); }},
    };
    for (const Case& c : cases) {
        rcp_dist* raw = nullptr;
        ASSERT_EQ(rcp_dist_create(&raw), RCP_SUCCESS);
        const Dist d(raw);
        c.add(d.get());
        int64_t n_min = 0;
        ASSERT_EQ(rcp_spheres(d.get(), 2, nullptr, nullptr, nullptr, &n_min), RCP_EN_RANGE) << c.what;
        rcp_pack3d_options o = opts(n_min);
        o.max_collisions = 200 * n_min;  // the box rule is what is tested, not jamming
        rcp_pack3d_result r = blank_result();
        EXPECT_EQ(rcp_pack3d(d.get(), &o, &r, nullptr, nullptr), RCP_SUCCESS) << c.what << " at n_min " << n_min;
        // Below it refused (exactly the least n where the sum is exact: the monodisperse box).
        o.spheres = n_min - 1;
        if (std::strcmp(c.what, "mono") == 0) EXPECT_EQ(rcp_pack3d(d.get(), &o, &r, nullptr, nullptr), RCP_EN_RANGE);
    }
}

}  // namespace
