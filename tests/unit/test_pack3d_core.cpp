// SPDX-License-Identifier: MIT
// White-box tests of the 3-D packer's event-driven core (libsrc/pack3d):
// the collision and bounding-sphere times against independent root finding,
// the event engine's next collision against a brute-force O(n^2)
// prediction over all pairs after every event (with overlaps checked after
// every event), the energy bookkeeping, the level grid at size ratio 100,
// the event calendar and the neighbour lists' invariants, and the contact
// analysis and Q6 on lattices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "pack3d/analysis.hpp"
#include "pack3d/edmd.hpp"
#include "pack3d/event_heap.hpp"
#include "pack3d/grid.hpp"
#include "pack3d/kinematics.hpp"
#include "pack3d/neighbours.hpp"
#include "pack3d/rng.hpp"

namespace {

using namespace rcpack::pack3d;
using LD = long double;

// The first tau >= 0 at which f(tau) = |r + v tau|^2 - (s + s' tau)^2 crosses
// zero downwards (the pair starts to overlap), by the textbook quadratic
// formula in long double; a root where the pair is opening is not a
// collision. Infinity if none. f(0) < 0 and closing: 0.
LD brute_pair(LD rr, LD rv, LD vv, LD s, LD sd) {
    const LD A = vv - sd * sd, B = rv - s * sd, C = rr - s * s;
    if (C < 0 && B < 0) return 0;
    LD best = INFINITY;
    auto consider = [&](LD t) {
        if (t >= 0 && A * t + B < 0) best = std::min(best, t);  // f'(t) = 2 (A t + B) < 0
    };
    if (A == 0) {
        if (B != 0) consider(-C / (2 * B));
        return best;
    }
    const LD D = B * B - A * C;
    if (D < 0) return best;
    consider((-B - std::sqrt(D)) / A);
    consider((-B + std::sqrt(D)) / A);
    return best;
}

TEST(Pack3dKinematics, PairTimeMatchesTextbookRoots) {
    Rng rng(7);
    int collisions = 0, reentries = 0;
    for (int k = 0; k < 200000; ++k) {
        const double s = 0.5 + rng.uniform();
        const double gap = (k % 3 == 0) ? 1e-9 * rng.uniform() : 2.0 * rng.uniform();
        // r at distance s + gap, random direction; v random, sometimes slow (A < 0).
        double r[3], v[3], n2 = 0;
        for (double& x : r) {
            x = rng.normal();
            n2 += x * x;
        }
        for (double& x : r) x *= (s + gap) / std::sqrt(n2);
        const double vs = (k % 4 == 0) ? 0.01 : 1.0;
        for (double& x : v) x = vs * rng.normal();
        const double sd = (k % 5 == 0) ? 0.0 : 0.05 * rng.uniform();
        const double rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        const double rv = r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
        const double vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        const double got = pair_time(rr, rv, vv, s, sd);
        EXPECT_EQ(got, pair_time_select(rr, rv, vv, s, sd)) << k;
        const LD want = brute_pair(rr, rv, vv, s, sd);
        if (std::isinf(static_cast<double>(want))) {
            EXPECT_TRUE(std::isinf(got)) << k << " got " << got;
            continue;
        }
        ++collisions;
        if (rv - s * sd >= 0) ++reentries;
        ASSERT_FALSE(std::isinf(got)) << k << " want " << static_cast<double>(want);
        EXPECT_NEAR(got, static_cast<double>(want), 1e-9 * (1.0 + static_cast<double>(want))) << k;
    }
    EXPECT_GT(collisions, 50000);
    EXPECT_GT(reentries, 1000);  // the growth-driven case (opening, A < 0) is exercised
}

TEST(Pack3dEngine, HeadOnCollisionFollowsTheGrowthRule) {
    // Two spheres of radius 0.5 (growing at 0.1 per unit radius) closing head
    // on at 2: they touch when 2 - 2t = 1 + 0.1t; u_n = -2, sigma' = 0.1, so
    // each gets (sigma' - u_n) = 2.1 apart: u_n' = 2 sigma' - u_n = 2.2, and
    // the energy grows by sigma' (sigma' - u_n) = 0.21.
    const double pos[6] = {4, 5, 5, 6, 5, 5}, r[2] = {0.5, 0.5}, v[6] = {1, 0, 0, -1, 0, 0};
    Edmd md;
    md.init(2, 10.0, pos, r, v, 0.1, 0.2);
    Edmd::Step st = md.step();
    while (st.kind != Edmd::Kind::collision) st = md.step();
    ASSERT_EQ(st.kind, Edmd::Kind::collision);
    EXPECT_NEAR(st.time, 1.0 / 2.1, 1e-15);
    EXPECT_NEAR(md.velocity(0)[0], -1.1, 1e-14);
    EXPECT_NEAR(md.velocity(1)[0], 1.1, 1e-14);
    EXPECT_EQ(md.velocity(0)[1], 0.0);
    EXPECT_NEAR(md.kinetic_energy(), 1.21, 1e-14);
    EXPECT_NEAR(md.kinetic_energy_recomputed(), 1.21, 1e-14);
    double x0[3], x1[3];
    md.position(0, x0);
    md.position(1, x1);
    EXPECT_NEAR(x1[0] - x0[0], md.radius(0) + md.radius(1), 1e-14);
}

LD brute_exit(const double* d, const double* v, LD room, LD rd) {
    // first t > 0 with |d + v t| >= room - rd t, by bisection on a fine scan.
    auto g = [&](LD t) {
        LD s = 0;
        for (int k = 0; k < 3; ++k) s += (d[k] + v[k] * t) * (d[k] + v[k] * t);
        return std::sqrt(s) - (room - rd * t);
    };
    if (g(0) >= 0) return 0;
    LD hi = 1e-6;
    while (g(hi) < 0) {
        hi *= 1.5;
        if (hi > 1e9) return INFINITY;
    }
    LD lo = hi / 1.5 < 1e-6 ? 0 : hi / 1.5;
    for (int it = 0; it < 200; ++it) {
        const LD mid = 0.5 * (lo + hi);
        (g(mid) < 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

TEST(Pack3dKinematics, ExitTimeMatchesBisection) {
    Rng rng(11);
    for (int k = 0; k < 20000; ++k) {
        const double room = 0.1 + rng.uniform();
        double d[3], v[3], n2 = 0;
        for (double& x : d) {
            x = rng.normal();
            n2 += x * x;
        }
        const double at = room * rng.uniform();
        for (double& x : d) x *= at / std::sqrt(n2);
        const double vs = (k % 3 == 0) ? 0.001 : 1.0;
        for (double& x : v) x = vs * rng.normal();
        const double rd = (k % 4 == 0) ? 0.0 : 0.02 * rng.uniform();
        const double got = escape_time(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], d[0] * v[0] + d[1] * v[1] + d[2] * v[2],
                                       v[0] * v[0] + v[1] * v[1] + v[2] * v[2], room, rd);
        const double want = static_cast<double>(brute_exit(d, v, room, rd));
        EXPECT_NEAR(got, want, 1e-9 * (1.0 + want)) << k;
    }
}

// n spheres on a jittered simple cubic lattice (no overlaps), radii spread
// by ratio, Maxwell-like velocities.
struct Small {
    double box;
    std::vector<double> pos, r, vel;
};
Small small_system(int m, double ratio, std::uint64_t seed) {
    Small s;
    const double a = 1.0;
    s.box = m * a;
    Rng rng(seed);
    for (int x = 0; x < m; ++x)
        for (int y = 0; y < m; ++y)
            for (int z = 0; z < m; ++z) {
                const double rad = 0.3 * a / ratio * std::pow(ratio, rng.uniform());
                const double room = 0.5 * a - rad;
                s.pos.push_back((x + 0.5) * a + room * (2 * rng.uniform() - 1) * 0.9);
                s.pos.push_back((y + 0.5) * a + room * (2 * rng.uniform() - 1) * 0.9);
                s.pos.push_back((z + 0.5) * a + room * (2 * rng.uniform() - 1) * 0.9);
                s.r.push_back(rad);
                for (int d = 0; d < 3; ++d) s.vel.push_back(rng.normal());
            }
    return s;
}

// The earliest collision over all pairs, from the engine's state now.
struct Next {
    LD t;
    int i, j;
    LD second;  // the next-earliest pair's time (to skip near ties)
};
Next brute_next(const Edmd& md) {
    const int n = md.size();
    std::vector<double> x(3 * n);
    for (int i = 0; i < n; ++i) md.position(i, &x[3 * i]);
    Next best{INFINITY, -1, -1, INFINITY};
    const double L = md.box();
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            LD rr = 0, rv = 0, vv = 0;
            for (int d = 0; d < 3; ++d) {
                const double dx = min_image(x[3 * j + d] - x[3 * i + d], L, 1.0 / L);
                const LD dv = static_cast<LD>(md.velocity(j)[d]) - md.velocity(i)[d];
                rr += static_cast<LD>(dx) * dx;
                rv += dx * dv;
                vv += dv * dv;
            }
            const LD t = brute_pair(rr, rv, vv, static_cast<LD>(md.radius(i)) + md.radius(j),
                                    static_cast<LD>(md.radius_rate(i)) + md.radius_rate(j));
            if (t < best.t) {
                best.second = best.t;
                best = Next{t, i, j, best.second};
            } else if (t < best.second) {
                best.second = t;
            }
        }
    best.t += md.now();
    best.second += md.now();
    return best;
}

void check_against_brute_force(double ratio, double growth, int events) {
    const Small s = small_system(4, ratio, 3);  // 64 spheres
    Edmd md;
    md.init(64, s.box, s.pos.data(), s.r.data(), s.vel.data(), growth, 0.2);
    int collisions = 0, transfers = 0, ties = 0;
    for (int e = 0; e < events; ++e) {
        const Next want = brute_next(md);
        Edmd::Step st = md.step();
        while (st.kind == Edmd::Kind::transfer || st.kind == Edmd::Kind::rebuild) {
            ++transfers;
            ASSERT_LE(md.max_overlap_brute(), 1e-12) << "after a list update, event " << e;
            st = md.step();
        }
        ASSERT_EQ(st.kind, Edmd::Kind::collision);
        ++collisions;
        const double tol = 1e-9 * (1.0 + std::fabs(static_cast<double>(want.t)));
        ASSERT_NEAR(st.time, static_cast<double>(want.t), tol) << "event " << e;
        if (want.second - want.t > 1e-6) {
            EXPECT_EQ(std::min(st.i, st.j), want.i) << "event " << e;
            EXPECT_EQ(std::max(st.i, st.j), want.j) << "event " << e;
        } else {
            ++ties;
        }
        // Every event: no pair closer than its contact distance by 1e-12 of it.
        ASSERT_LE(md.max_overlap_brute(), 1e-12) << "event " << e;
    }
    EXPECT_EQ(collisions, events);
    EXPECT_GT(transfers, 0) << "no sphere ever reached its bounding sphere: the test does not reach that code";
    EXPECT_EQ(md.transfers() + md.rebuilds(), transfers);
    if (ratio > 1.0) EXPECT_GT(md.rebuilds(), 0) << "no list outgrew its room: the full rebuild is not reached";
    EXPECT_LT(ties, events / 20);
}

TEST(Pack3dEngine, NextCollisionIsTheBruteForceOneMonodisperse) { check_against_brute_force(1.0, 0.02, 3000); }
TEST(Pack3dEngine, NextCollisionIsTheBruteForceOnePolydisperse) { check_against_brute_force(6.0, 0.02, 3000); }
TEST(Pack3dEngine, NextCollisionIsTheBruteForceOneWithoutGrowth) { check_against_brute_force(3.0, 0.0, 2000); }

TEST(Pack3dEngine, EnergyConservedWithoutGrowthAndTrackedWithIt) {
    {
        const Small s = small_system(5, 2.0, 5);
        Edmd md;
        md.init(125, s.box, s.pos.data(), s.r.data(), s.vel.data(), 0.0, 0.2);
        const double ke0 = md.kinetic_energy_recomputed();
        while (md.collisions() < 20000) md.step();
        EXPECT_NEAR(md.kinetic_energy_recomputed(), ke0, 1e-12 * ke0);
        EXPECT_NEAR(md.kinetic_energy(), ke0, 1e-12 * ke0);
    }
    {
        // With growth every collision adds sigma' (sigma' - u_n): the tracked
        // energy follows the velocities; renormalise brings it back exactly,
        // and keeps the radii and their rates (rebase).
        const Small s = small_system(5, 2.0, 6);
        Edmd md;
        md.init(125, s.box, s.pos.data(), s.r.data(), s.vel.data(), 0.05, 0.2);
        const double target = md.kinetic_energy_recomputed();
        for (int w = 0; w < 20; ++w) {
            for (const std::int64_t c = md.collisions() + 2000; md.collisions() < c;) md.step();
            const double ke = md.kinetic_energy_recomputed();
            EXPECT_GT(ke, target);
            EXPECT_NEAR(md.kinetic_energy(), ke, 1e-11 * ke);
            const double r0 = md.radius(7), rate = md.radius_rate(7), phi = md.volume_fraction();
            md.renormalise(target);
            EXPECT_NEAR(md.kinetic_energy_recomputed(), target, 1e-13 * target);
            EXPECT_NEAR(md.kinetic_energy(), target, 1e-13 * target);
            EXPECT_EQ(md.now(), 0.0);
            EXPECT_NEAR(md.radius(7), r0, 1e-15 * r0);
            EXPECT_NEAR(md.radius_rate(7), rate, 1e-15 * rate);
            EXPECT_NEAR(md.volume_fraction(), phi, 1e-14);
            ASSERT_LE(md.max_overlap_brute(), 1e-12);
        }
    }
}

TEST(Pack3dGrid, QueryFindsEveryOverlapAtSizeRatio100) {
    Rng rng(13);
    const int n = 2000;
    const double box = 50.0;
    std::vector<double> c(3 * n), r(n);
    for (int i = 0; i < n; ++i) {
        r[i] = 0.05 * std::pow(100.0, rng.uniform() * rng.uniform());  // many small, a few large
        if (i < 3) r[i] = 5.0;
        for (int d = 0; d < 3; ++d) c[3 * i + d] = box * rng.uniform();
    }
    LevelGrid grid;
    grid.setup(box, r.data(), n);
    for (int i = 0; i < n; ++i) grid.insert(i, &c[3 * i]);
    long pairs = 0;
    for (int i = 0; i < n; ++i) {
        std::vector<int> seen(n, 0);
        grid.query(&c[3 * i], r[i], [&](std::int32_t j) { ++seen[j]; });
        for (int j = 0; j < n; ++j) {
            ASSERT_LE(seen[j], 1) << "a ball reported twice";
            double d2 = 0;
            for (int d = 0; d < 3; ++d) {
                const double dx = min_image(c[3 * j + d] - c[3 * i + d], box, 1.0 / box);
                d2 += dx * dx;
            }
            if (j != i && d2 < (r[i] + r[j]) * (r[i] + r[j])) {
                ++pairs;
                ASSERT_EQ(seen[j], 1) << i << " " << j;
            }
        }
    }
    EXPECT_GT(pairs, 100);
}

TEST(Pack3dHeap, TopIsTheEarliestAfterUpdatesAndAssign) {
    // Against a linear scan for the earliest (time, then lower index), after
    // a heapify of random times with ties and after random updates either way.
    Rng rng(17);
    const int n = 257;
    EventHeap h;
    h.reset(n);
    std::vector<double> t(n);
    for (int i = 0; i < n; ++i) t[i] = std::floor(50.0 * rng.uniform());  // many ties
    h.assign(t.data());
    auto earliest = [&] {
        int best = 0;
        for (int i = 1; i < n; ++i)
            if (t[i] < t[best]) best = i;
        return best;
    };
    for (int k = 0; k < 20000; ++k) {
        ASSERT_EQ(h.top(), earliest()) << k;
        ASSERT_EQ(h.top_time(), t[h.top()]) << k;
        const int i = k % 3 == 0 ? h.top() : static_cast<int>(n * rng.uniform());
        t[i] = k % 7 == 0 ? kNever : std::floor(50.0 * rng.uniform()) + 0.5 * (k % 2);
        h.update(i, t[i]);
        ASSERT_EQ(h.time(i), t[i]);
    }
}

TEST(Pack3dLists, SymmetricWithTheHigherIndicesFirstAfterTransfers) {
    // The lists of overlapping bounding spheres, and after each of many
    // transfers (one sphere's list dropped and found again, as Edmd does)
    // still: j in i's list exactly when i is in j's and the bounding spheres
    // overlap, the entries j > i before the others.
    Rng rng(19);
    const int n = 400;
    const double box = 12.0, inv = 1.0 / box;
    std::vector<double> c(3 * n), rho(n);
    for (int i = 0; i < n; ++i) {
        rho[i] = 0.4 + 0.6 * rng.uniform();
        for (int d = 0; d < 3; ++d) c[3 * i + d] = box * rng.uniform();
    }
    auto overlap = [&](int i, int j) {
        double d2 = 0;
        for (int d = 0; d < 3; ++d) {
            const double dx = min_image(c[3 * j + d] - c[3 * i + d], box, inv);
            d2 += dx * dx;
        }
        return d2 < (rho[i] + rho[j]) * (rho[i] + rho[j]);
    };
    LevelGrid grid;
    NeighbourLists nbl;
    nbl.build(n, box, c.data(), rho.data(), grid);
    auto check = [&](int k) {
        std::vector<std::vector<char>> in(n, std::vector<char>(n, 0));
        for (int i = 0; i < n; ++i) {
            for (const std::int32_t* p = nbl.begin(i); p != nbl.upper_end(i); ++p) ASSERT_GT(*p, i) << k;
            for (const std::int32_t* p = nbl.upper_end(i); p != nbl.end(i); ++p) ASSERT_LT(*p, i) << k;
            for (const std::int32_t* p = nbl.begin(i); p != nbl.end(i); ++p) {
                ASSERT_EQ(in[i][*p], 0) << "listed twice " << k;
                in[i][*p] = 1;
            }
        }
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                if (i != j) {
                    ASSERT_EQ(in[i][j], in[j][i]) << k << " " << i << " " << j;
                    ASSERT_EQ(in[i][j] != 0, overlap(i, j)) << k << " " << i << " " << j;
                }
    };
    check(-1);
    int rebuilt = 0, moved = 0;
    for (int k = 0; k < 400; ++k) {
        const int i = static_cast<int>(n * rng.uniform());
        nbl.detach(i);
        grid.remove(i);
        for (int d = 0; d < 3; ++d) c[3 * i + d] = wrap(c[3 * i + d] + 0.8 * (rng.uniform() - 0.5), box, inv);
        grid.insert(i, &c[3 * i], rho[i]);
        bool full = false;
        grid.query(&c[3 * i], rho[i], [&](std::int32_t j) {
            if (j != i && !full && overlap(i, j)) full = !nbl.add(i, j);
        });
        if (full) {
            nbl.build(n, box, c.data(), rho.data(), grid);
            ++rebuilt;
        } else {
            ++moved;
        }
        if (k % 40 == 0 || full) check(k);
    }
    check(400);
    EXPECT_GT(moved, 300);
}

// An FCC crystal of m^3 cells at contact (a = sqrt(2) D).
void fcc(int m, std::vector<double>& pos, std::vector<double>& r, double& box) {
    const double D = 1.0, a = std::sqrt(2.0) * D;
    box = m * a;
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    for (int x = 0; x < m; ++x)
        for (int y = 0; y < m; ++y)
            for (int z = 0; z < m; ++z)
                for (const auto& b : basis) {
                    pos.push_back((x + b[0]) * a);
                    pos.push_back((y + b[1]) * a);
                    pos.push_back((z + b[2]) * a);
                    r.push_back(0.5 * D);
                }
}

TEST(Pack3dAnalysis, FccAndSimpleCubic) {
    std::vector<double> pos, r;
    double box;
    fcc(4, pos, r, box);
    const std::int64_t n = static_cast<std::int64_t>(r.size());
    ContactStats st;
    ASSERT_EQ(contact_stats(n, box, pos.data(), r.data(), 1e-9, &st), rcpack::Status::ok);
    EXPECT_EQ(st.contacts, 6 * n);
    EXPECT_EQ(st.rattlers, 0);
    EXPECT_DOUBLE_EQ(st.mean_contacts, 12.0);
    EXPECT_LE(st.max_overlap, 1e-15);
    double q6;
    std::int64_t bonds;
    ASSERT_EQ(q6_global(n, box, pos.data(), r.data(), 1.0 + 1e-9, nullptr, &q6, &bonds), rcpack::Status::ok);
    EXPECT_EQ(bonds, 6 * n);
    EXPECT_NEAR(q6, 0.57452, 1e-4);
    // Simple cubic: 6 contacts each, Q6 = 0.35355.
    std::vector<double> p2, r2;
    const int m = 6;
    for (int x = 0; x < m; ++x)
        for (int y = 0; y < m; ++y)
            for (int z = 0; z < m; ++z) {
                p2.insert(p2.end(), {double(x), double(y), double(z)});
                r2.push_back(0.5);
            }
    ASSERT_EQ(contact_stats(m * m * m, m, p2.data(), r2.data(), 1e-9, &st), rcpack::Status::ok);
    EXPECT_DOUBLE_EQ(st.mean_contacts, 6.0);
    ASSERT_EQ(q6_global(m * m * m, m, p2.data(), r2.data(), 1.0 + 1e-9, nullptr, &q6, &bonds), rcpack::Status::ok);
    EXPECT_NEAR(q6, 0.35355, 1e-4);
    // Spread apart by 1%: no contacts, all rattlers.
    for (double& x : r2) x *= 0.99;
    ASSERT_EQ(contact_stats(m * m * m, m, p2.data(), r2.data(), 1e-9, &st), rcpack::Status::ok);
    EXPECT_EQ(st.contacts, 0);
    EXPECT_EQ(st.rattlers, m * m * m);
    EXPECT_EQ(st.mean_contacts, 0.0);
}

TEST(Pack3dRng, DeterministicAndNormal) {
    Rng a(42), b(42), c(43);
    for (int k = 0; k < 100; ++k) {
        const std::uint64_t x = a.next();
        EXPECT_EQ(x, b.next());
        EXPECT_NE(x, c.next());
    }
    Rng g(1);
    double s1 = 0, s2 = 0, s4 = 0;
    const int n = 400000;
    for (int k = 0; k < n; ++k) {
        const double z = g.normal();
        s1 += z;
        s2 += z * z;
        s4 += z * z * z * z;
    }
    EXPECT_NEAR(s1 / n, 0.0, 0.01);
    EXPECT_NEAR(s2 / n, 1.0, 0.01);
    EXPECT_NEAR(s4 / n, 3.0, 0.05);
}

}  // namespace
