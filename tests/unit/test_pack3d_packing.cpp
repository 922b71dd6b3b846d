// SPDX-License-Identifier: MIT
// White-box tests of the 3-D packer's protocol (libsrc/pack3d/packer3d.hpp):
// quick packings that jam (monodisperse, lognormal, size ratio 100), their
// contact numbers, no overlaps; the same seed gives the same bytes, also
// on two threads at once; the caps and cancellation; the pressure against
// Carnahan-Starling without growth; bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include "common/normal.hpp"
#include "pack3d/analysis.hpp"
#include "pack3d/packer3d.hpp"

namespace {

using namespace rcpack::pack3d;
using rcpack::Status;

struct Packing {
    Status status;
    Result res;
    std::vector<double> pos, r;
};

Packing run(const std::vector<double>& d, const Options& o) {
    Packing p;
    const std::int64_t n = static_cast<std::int64_t>(d.size());
    p.pos.assign(3 * d.size(), -1.0);
    p.r.assign(d.size(), -1.0);
    p.status = pack(d.data(), n, o, p.pos.data(), p.r.data(), &p.res);
    return p;
}

// Diameters at the deterministic quantiles of a lognormal number distribution.
std::vector<double> lognormal(int n, double sigma) {
    std::vector<double> d(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) d[i] = std::exp(-sigma * rcpack::normal_q_inv((i + 0.5) / n));
    return d;
}

ContactStats contacts(const Packing& p) {
    ContactStats st;
    EXPECT_EQ(contact_stats(static_cast<std::int64_t>(p.r.size()), p.res.box, p.pos.data(), p.r.data(), 1e-9, &st),
              Status::ok);
    return st;
}

void expect_in_box(const Packing& p) {
    for (double x : p.pos) {
        ASSERT_GE(x, 0.0);
        ASSERT_LT(x, p.res.box);
    }
}

TEST(Pack3d, MonodisperseJamsNearRandomClosePacking) {
    const Packing p = run(std::vector<double>(300, 1.0), Options{});
    ASSERT_EQ(p.status, Status::ok);
    EXPECT_EQ(p.res.stop, Stop::jammed);
    EXPECT_TRUE(p.res.jammed);
    EXPECT_GE(p.res.pressure, 1e12);
    EXPECT_GE(p.res.phi, 0.63);
    EXPECT_LE(p.res.phi, 0.66);
    expect_in_box(p);
    // radii: a uniform magnification of the diameters
    for (double r : p.r) EXPECT_NEAR(r, p.r[0], 1e-14);
    EXPECT_NEAR(p.res.phi, 300 * 4.0 / 3.0 * M_PI * std::pow(p.r[0], 3) / std::pow(p.res.box, 3), 1e-12);
    const ContactStats st = contacts(p);
    EXPECT_LE(st.max_overlap, 1e-12);
    EXPECT_LT(st.rattlers, 30);
    EXPECT_GT(st.mean_contacts, 5.5);  // isostatic: 6 (1 - 1/N) for the non-rattlers
    EXPECT_LT(st.mean_contacts, 6.05);
    double q6;
    std::int64_t bonds;
    ASSERT_EQ(q6_global(300, p.res.box, p.pos.data(), p.r.data(), 1.2, nullptr, &q6, &bonds), Status::ok);
    EXPECT_LT(q6, 0.2);  // disordered (FCC: 0.575)
    EXPECT_GT(bonds, 300 * 5);
    EXPECT_LT(p.res.bytes, 1024 * 300);
}

TEST(Pack3d, LognormalJamsWithoutOverlap) {
    const Packing p = run(lognormal(300, 0.2), Options{});
    ASSERT_EQ(p.status, Status::ok);
    EXPECT_TRUE(p.res.jammed);
    EXPECT_GE(p.res.phi, 0.635);
    EXPECT_LE(p.res.phi, 0.68);
    expect_in_box(p);
    const ContactStats st = contacts(p);
    EXPECT_LE(st.max_overlap, 1e-12);
    EXPECT_GT(st.mean_contacts, 5.5);
    EXPECT_LT(st.mean_contacts, 6.05);
}

TEST(Pack3d, SizeRatio100) {
    // 150 large (D = 100) and 150 small (D = 1): the small ones rattle in
    // the large ones' holes; the grid and the lists must handle both sizes.
    std::vector<double> d(300, 100.0);
    for (int i = 0; i < 150; ++i) d[2 * i + 1] = 1.0;
    Options o;
    o.growth_rate = 0.03;
    const Packing p = run(d, o);
    ASSERT_EQ(p.status, Status::ok);
    EXPECT_TRUE(p.res.jammed);
    EXPECT_GE(p.res.phi, 0.62);
    EXPECT_LE(p.res.phi, 0.67);
    EXPECT_NEAR(p.r[1] / p.r[0], 0.01, 1e-14);
    expect_in_box(p);
    EXPECT_LE(contacts(p).max_overlap, 1e-12);
}

Options quick(std::uint64_t seed) {
    Options o;
    o.seed = seed;
    o.growth_rate = 0.03;
    o.pressure_max = 1e7;
    return o;
}

void expect_same_bytes(const Packing& a, const Packing& b) {
    ASSERT_EQ(a.status, Status::ok);
    ASSERT_EQ(b.status, Status::ok);
    EXPECT_EQ(std::memcmp(a.pos.data(), b.pos.data(), a.pos.size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(a.r.data(), b.r.data(), a.r.size() * sizeof(double)), 0);
    EXPECT_EQ(a.res.collisions, b.res.collisions);
    EXPECT_EQ(a.res.rebuilds, b.res.rebuilds);
    EXPECT_EQ(std::memcmp(&a.res.phi, &b.res.phi, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&a.res.pressure, &b.res.pressure, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&a.res.time, &b.res.time, sizeof(double)), 0);
}

TEST(Pack3d, SameSeedSameBytes) {
    const std::vector<double> d = lognormal(200, 0.3);
    const Packing a = run(d, quick(5)), b = run(d, quick(5)), c = run(d, quick(6));
    expect_same_bytes(a, b);
    EXPECT_TRUE(a.res.jammed);
    EXPECT_NE(std::memcmp(a.pos.data(), c.pos.data(), a.pos.size() * sizeof(double)), 0);
}

TEST(Pack3d, TwoThreadsGiveTheBytesOfSequentialRuns) {
    const std::vector<double> d = lognormal(200, 0.3);
    const Packing s1 = run(d, quick(9)), s2 = run(d, quick(10));
    Packing t1, t2;
    std::thread a([&] { t1 = run(d, quick(9)); });
    std::thread b([&] { t2 = run(d, quick(10)); });
    a.join();
    b.join();
    expect_same_bytes(s1, t1);
    expect_same_bytes(s2, t2);
}

TEST(Pack3d, StartAbovePhi03GrowsThere) {
    Options o = quick(3);
    o.phi_init = 0.45;
    struct Seen {
        int first_phase1 = 1;
        double phi_first = 0;
        int windows0 = 0;
    } seen;
    o.user = &seen;
    o.progress = [](void* u, const Progress* p) {
        Seen& s = *static_cast<Seen*>(u);
        if (p->phase == 0) ++s.windows0;
        else if (s.first_phase1) {
            s.first_phase1 = 0;
            s.phi_first = p->phi;
        }
        return 0;
    };
    const Packing p = run(std::vector<double>(200, 1.0), o);
    ASSERT_EQ(p.status, Status::ok);
    EXPECT_TRUE(p.res.jammed);
    EXPECT_GT(p.res.collisions_init, 0);
    EXPECT_GT(seen.windows0, 0);
    EXPECT_GE(seen.phi_first, 0.45);
    EXPECT_LT(seen.phi_first, 0.47);
}

TEST(Pack3d, CapsAndCancellationSaySo) {
    const std::vector<double> d(200, 1.0);
    Options o;
    o.max_collisions = 5000;
    Packing p = run(d, o);
    ASSERT_EQ(p.status, Status::ok);
    EXPECT_EQ(p.res.stop, Stop::collision_cap);
    EXPECT_FALSE(p.res.jammed);
    EXPECT_GE(p.res.collisions, 5000);
    EXPECT_LT(p.res.collisions, 5000 + 200);
    EXPECT_LE(contacts(p).max_overlap, 1e-12);
    o = Options{};
    o.max_wall_seconds = 1e-9;
    p = run(d, o);
    EXPECT_EQ(p.res.stop, Stop::wall_cap);
    EXPECT_FALSE(p.res.jammed);
    o = Options{};
    o.max_time = 5.0;
    p = run(d, o);
    EXPECT_EQ(p.res.stop, Stop::time_cap);
    EXPECT_FALSE(p.res.jammed);
    EXPECT_GE(p.res.time, 5.0);
    EXPECT_LT(p.res.time, 6.0);
    o = Options{};
    int calls = 0;
    o.user = &calls;
    o.progress = [](void* u, const Progress*) { return ++*static_cast<int*>(u) >= 3 ? 1 : 0; };
    p = run(d, o);
    EXPECT_EQ(p.res.stop, Stop::cancelled);
    EXPECT_FALSE(p.res.jammed);
    EXPECT_EQ(calls, 3);
    EXPECT_EQ(p.res.collisions, 3 * 200);
}

TEST(Pack3d, PressureWithoutGrowthIsCarnahanStarling) {
    // Hard spheres at phi = 0.3 in equilibrium: Z = (1 + phi + phi^2 - phi^3) / (1 - phi)^3 = 3.974.
    Options o;
    o.phi_init = 0.3;
    o.growth_rate = 0.0;
    o.renorm_interval = 100.0;  // one window of 100 n collisions after the first
    o.max_collisions = 200 * 500;
    const Packing p = run(std::vector<double>(500, 1.0), o);
    ASSERT_EQ(p.status, Status::ok);
    EXPECT_EQ(p.res.stop, Stop::collision_cap);
    EXPECT_NEAR(p.res.phi, 0.3, 1e-12);
    const double phi = 0.3, cs = (1 + phi + phi * phi - phi * phi * phi) / std::pow(1 - phi, 3);
    EXPECT_NEAR(p.res.pressure, cs, 0.03 * cs);
}

TEST(Pack3d, BadInput) {
    const std::vector<double> d(100, 1.0);
    Result res;
    Options o;
    EXPECT_EQ(pack(nullptr, 100, o, nullptr, nullptr, &res), Status::null_pointer);
    EXPECT_EQ(pack(d.data(), 100, o, nullptr, nullptr, nullptr), Status::null_pointer);
    EXPECT_EQ(pack(d.data(), 1, o, nullptr, nullptr, &res), Status::n_out_of_range);
    // too few spheres for the largest: one of D = 10 among 100 of D = 1
    std::vector<double> big(d);
    big[0] = 10.0;
    EXPECT_EQ(pack(big.data(), 100, o, nullptr, nullptr, &res), Status::n_out_of_range);
    std::vector<double> bad(d);
    bad[3] = 0.0;
    EXPECT_EQ(pack(bad.data(), 100, o, nullptr, nullptr, &res), Status::invalid_value);
    bad[3] = NAN;
    EXPECT_EQ(pack(bad.data(), 100, o, nullptr, nullptr, &res), Status::invalid_value);
    for (auto set : {+[](Options& x) { x.phi_init = 0.0; }, +[](Options& x) { x.phi_init = 0.7; },
                     +[](Options& x) { x.growth_rate = -1.0; }, +[](Options& x) { x.growth_rate = INFINITY; },
                     +[](Options& x) { x.pressure_max = 1.0; }, +[](Options& x) { x.skin = 0.0; },
                     +[](Options& x) { x.renorm_interval = 0.0; }, +[](Options& x) { x.max_collisions = -1; },
                     +[](Options& x) { x.max_time = -1.0; }, +[](Options& x) { x.max_wall_seconds = NAN; }}) {
        Options b;
        set(b);
        EXPECT_EQ(pack(d.data(), 100, b, nullptr, nullptr, &res), Status::invalid_value);
    }
}

}  // namespace
