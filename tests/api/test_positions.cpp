// SPDX-License-Identifier: MIT
// rcp_pack_positions: hand-worked positions (left-most tie-breaking), the
// geometry of the packed line, phi equal to rcp_pack's, a slow reference that
// shifts positions explicitly, and the statuses of rcp_pack.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "test_util.hpp"

namespace {

constexpr double sentinel = 42.0;

struct Packed {
    int status = 1;
    std::vector<double> left;
    double line = sentinel, phi = sentinel;
};

Packed positions(const std::vector<double>& rods, double f) {
    Packed p;
    p.left.assign(rods.size(), sentinel);
    p.status = rcp_pack_positions(static_cast<std::int64_t>(rods.size()), rods.data(), f, p.left.data(),
                                  &p.line, &p.phi);
    return p;
}

double pack_phi(const std::vector<double>& rods, double f) {
    double phi = -1.0;
    EXPECT_EQ(rcp_pack(static_cast<std::int64_t>(rods.size()), rods.data(), f, &phi), RCP_SUCCESS);
    return phi;
}

// The slow reference: the line as a vector of rods in left-to-right order,
// with explicit positions. Each rod goes into the first largest gap found
// scanning from the left (the gap after rod k ends at the next rod's left
// end, the last one at the line's end); widening shifts every rod to the
// right explicitly. Gap sizes use the formulas of docs/algorithm.md 2 (as any
// implementation must, for exact ties); positions are maintained by shifts.
struct Reference {
    std::vector<double> left;
    double line = 0.0;
};

Reference reference_positions(const std::vector<double>& rods, double f) {
    const std::size_t n = rods.size();
    Reference r;
    r.left.assign(n, 0.0);
    std::vector<std::size_t> order = {0};  // rod indices, left to right
    std::vector<double> gap = {f * rods[0]};  // gap[k]: right of order[k]
    r.line = rods[0] * (1.0 + f);
    for (std::size_t i = 1; i < n; ++i) {
        const double L = rods[i];
        std::size_t k = 0;
        for (std::size_t j = 1; j < gap.size(); ++j)
            if (gap[j] > gap[k]) k = j;  // strict: the left-most of equals
        const double g = gap[k], need = L * (1.0 + 2.0 * f), side = f * L;
        const double at = r.left[order[k]] + rods[order[k]] + side;
        double right_gap = g - L - side;
        if (!(g >= need)) {
            const double grow = need - g;
            for (std::size_t j = k + 1; j < order.size(); ++j) r.left[order[j]] += grow;
            r.line += grow;
            right_gap = side;
        }
        r.left[i] = at;
        gap[k] = side;
        order.insert(order.begin() + static_cast<std::ptrdiff_t>(k + 1), i);
        gap.insert(gap.begin() + static_cast<std::ptrdiff_t>(k + 1), right_gap);
    }
    return r;
}

// No overlap on the periodic line and every gap >= f * the shorter
// neighbour, up to rounding relative to the line length.
void expect_valid_line(const std::vector<double>& rods, double f, const Packed& p) {
    ASSERT_EQ(p.status, RCP_SUCCESS);
    const std::size_t n = rods.size();
    const double tol = 1e-12 * p.line;
    std::vector<std::size_t> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
        return p.left[a] != p.left[b] ? p.left[a] < p.left[b] : rods[a] < rods[b];
    });
    EXPECT_EQ(p.left[0], 0.0);
    double total = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t a = idx[k], b = idx[(k + 1) % n];
        total += rods[a];
        ASSERT_GE(p.left[a], 0.0) << a;
        ASSERT_LE(p.left[a], p.line) << a;
        const double next_left = k + 1 < n ? p.left[b] : p.left[b] + p.line;  // wraps to rod 0
        const double g = next_left - (p.left[a] + rods[a]);
        const double need = n == 1 ? f * rods[a] : f * std::min(rods[a], rods[b]);
        ASSERT_GE(g, -tol) << "rods " << a << " and " << b << " overlap";
        ASSERT_GE(g, need - tol) << "gap after rod " << a;
    }
    EXPECT_NEAR(p.phi, total / p.line, 1e-13);
}

// Rods of many kinds: continuous, with many exact ties, with zero rods.
std::vector<double> random_rods(std::mt19937_64& rng, int kind) {
    std::uniform_int_distribution<int> size(1, 400);
    std::vector<double> r(static_cast<std::size_t>(size(rng)));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double levels[] = {1.0, 0.5, 0.37, 0.25, 0.1, 0.03};
    for (double& x : r) {
        switch (kind % 4) {
            case 0: x = std::exp(3.0 * (u(rng) - 0.5)); break;                    // continuous
            case 1: x = levels[static_cast<int>(u(rng) * 6) % 6]; break;          // ties
            case 2: x = u(rng) < 0.3 ? 0.0 : levels[static_cast<int>(u(rng) * 3)]; break;  // zeros
            default: x = std::floor(u(rng) * 4.0) * 0.25; break;                  // zeros and ties
        }
    }
    std::sort(r.begin(), r.end(), std::greater<double>());
    if (r[0] == 0.0) r[0] = 1.0;
    return r;
}

// docs/algorithm.md 2 by hand, f = 1/2 (every length below is exact in binary).
// Four equal rods of length 1: rod 0 on [0, 1], gap 1/2. Every rod widens
// the largest gap to 2; all gaps are then 1/2 and the left-most one is
// always the gap right of rod 0, so each rod lands at 1.5 and pushes the
// others right by 1.5. (Breaking ties to the right would give 1.5, 3, 4.5.)
TEST(Positions, HandWorkedEqualRodsGoLeftMost) {
    const Packed p = positions({1, 1, 1, 1}, 0.5);
    ASSERT_EQ(p.status, RCP_SUCCESS);
    EXPECT_EQ(p.left, (std::vector<double>{0.0, 4.5, 3.0, 1.5}));
    EXPECT_EQ(p.line, 6.0);
    EXPECT_EQ(p.phi, 4.0 / 6.0);
}

// Rods 2, 2, 0.5, 0.5, 0.5 with f = 1/2:
//   rod 0 on [0, 2]; gap [2, 3].
//   rod 1 (needs 4 > 1): widen by 3, line 6; rod 1 at 3; gaps [2,3], [5,6].
//   rod 2 (needs 1): tie of the two gaps of 1, left-most [2,3]: fits
//     exactly, at 2.25; gaps [2,2.25], [2.75,3] (both 0.25), [5,6].
//   rod 3: largest gap [5,6], fits, at 5.25; gaps [5,5.25], [5.75,6].
//   rod 4: four gaps of 0.25, left-most [2,2.25]: widen by 0.75 to 1, rod 4
//     at 2.25; rods 2, 1, 3 shift to 3.0, 3.75, 6.0; line 6.75.
TEST(Positions, HandWorkedTiesAmongFitsAndWidenings) {
    const Packed p = positions({2, 2, 0.5, 0.5, 0.5}, 0.5);
    ASSERT_EQ(p.status, RCP_SUCCESS);
    EXPECT_EQ(p.left, (std::vector<double>{0.0, 3.75, 3.0, 6.0, 2.25}));
    EXPECT_EQ(p.line, 6.75);
    EXPECT_EQ(p.phi, 5.5 / 6.75);
}

// A single rod: the line is L (1 + f), the rod at 0.
TEST(Positions, OneRod) {
    const Packed p = positions({3.0}, 0.5);
    ASSERT_EQ(p.status, RCP_SUCCESS);
    EXPECT_EQ(p.left, std::vector<double>{0.0});
    EXPECT_EQ(p.line, 4.5);
    EXPECT_EQ(p.phi, 3.0 / 4.5);
}

// n equal rods: all ties go to the gap right of rod 0, so the final order is
// rod 0, rod n-1, ..., rod 1 and rod k (k >= 1) sits at (n - k) L (1 + f).
// Many insertions at one place: exercises the relabelling of the order list.
TEST(Positions, ManyEqualRodsClosedForm) {
    const double f = 0.5, L = 1.0;
    const std::size_t n = 200000;
    const Packed p = positions(std::vector<double>(n, L), f);
    ASSERT_EQ(p.status, RCP_SUCCESS);
    EXPECT_EQ(p.left[0], 0.0);
    for (std::size_t k = 1; k < n; ++k) ASSERT_EQ(p.left[k], static_cast<double>(n - k) * L * (1.0 + f)) << k;
    EXPECT_EQ(p.line, static_cast<double>(n) * L * (1.0 + f));
}

TEST(Positions, AgreeWithSlowReferenceAndRcpPack) {
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> uf(0.0, 1.5);
    for (int trial = 0; trial < 400; ++trial) {
        const std::vector<double> rods = random_rods(rng, trial);
        const double f = trial % 10 == 0 ? 0.0 : trial % 10 == 1 ? RCPACK_GAP_FRACTION : uf(rng);
        const Packed p = positions(rods, f);
        ASSERT_EQ(p.status, RCP_SUCCESS) << trial;
        EXPECT_NEAR(p.phi, pack_phi(rods, f), 1e-13) << trial;
        expect_valid_line(rods, f, p);
        const Reference ref = reference_positions(rods, f);
        EXPECT_NEAR(p.line, ref.line, 1e-12 * ref.line) << trial;
        for (std::size_t i = 0; i < rods.size(); ++i)
            ASSERT_NEAR(p.left[i], ref.left[i], 1e-12 * ref.line) << "trial " << trial << " rod " << i;
    }
}

// Fewer, longer tie-heavy rod sets: many insertions next to one rod, so the
// order labels are relabelled while ties are being broken.
TEST(Positions, AgreeWithSlowReferenceLongTieHeavy) {
    std::mt19937_64 rng(99);
    const double levels[] = {1.0, 0.5, 0.25, 0.125};
    for (int trial = 0; trial < 6; ++trial) {
        std::vector<double> rods(3000);
        for (double& x : rods) x = levels[rng() % (trial % 2 ? 4 : 2)];
        std::sort(rods.begin(), rods.end(), std::greater<double>());
        const double f = trial < 3 ? 0.5 : RCPACK_GAP_FRACTION;
        const Packed p = positions(rods, f);
        expect_valid_line(rods, f, p);
        const Reference ref = reference_positions(rods, f);
        for (std::size_t i = 0; i < rods.size(); ++i)
            ASSERT_NEAR(p.left[i], ref.left[i], 1e-12 * ref.line) << "trial " << trial << " rod " << i;
    }
}

// Rods from distributions (continuous, mono, mixtures), larger n.
TEST(Positions, PhiEqualsRcpPackOnDistributions) {
    const std::vector<std::vector<Comp>> dists = {
        {{1.0, 0.5, 1.0}}, {{1.0, 0.0, 1.0}}, {{1.0, 2.0, 1.0}},
        {{1.0, 0.3, 0.5}, {2.0, 0.0, 0.5}}, {{1.0, 0.0, 0.5}, {2.0, 0.0, 0.5}}};
    for (const auto& comps : dists) {
        for (std::int64_t n : {1, 2, 7, 1000, 64000}) {
            rcp_dist* raw = nullptr;
            ASSERT_EQ(rcp_dist_create(&raw), RCP_SUCCESS);
            DistPtr d(raw);
            for (const Comp& c : comps) ASSERT_EQ(rcp_dist_add_lognormal(d.get(), c.d43, c.sigma, c.volume), RCP_SUCCESS);
            const std::vector<double> rods = rods_of(d.get(), n);
            const Packed p = positions(rods, RCPACK_GAP_FRACTION);
            ASSERT_EQ(p.status, RCP_SUCCESS);
            EXPECT_NEAR(p.phi, pack_phi(rods, RCPACK_GAP_FRACTION), 1e-13) << n;
            EXPECT_NEAR(p.phi, phi_of(d.get(), n), 1e-13) << n;
            expect_valid_line(rods, RCPACK_GAP_FRACTION, p);
        }
    }
}

// Scaling rods by a power of two scales every position exactly; the line
// length must be a finite double in the caller's units, else RCP_ERANGE.
TEST(Positions, ScaleAndRange) {
    const std::vector<double> base = {1.0, 0.7, 0.5, 0.5, 0.2, 0.01, 0.0};
    const Packed p = positions(base, RCPACK_GAP_FRACTION);
    ASSERT_EQ(p.status, RCP_SUCCESS);
    for (int e : {-1000, -20, 20, 1000}) {
        std::vector<double> r = base;
        for (double& x : r) x = std::ldexp(x, e);
        const Packed q = positions(r, RCPACK_GAP_FRACTION);
        ASSERT_EQ(q.status, RCP_SUCCESS) << e;
        EXPECT_EQ(q.phi, p.phi) << e;
        EXPECT_EQ(q.line, std::ldexp(p.line, e)) << e;
        for (std::size_t i = 0; i < r.size(); ++i) EXPECT_EQ(q.left[i], std::ldexp(p.left[i], e)) << e;
    }
    const std::vector<double> huge = {1e308, 1e308};
    const Packed h = positions(huge, RCPACK_GAP_FRACTION);
    EXPECT_EQ(h.status, RCP_ERANGE);
    EXPECT_EQ(h.line, sentinel);
    EXPECT_EQ(h.phi, sentinel);
    for (double x : h.left) EXPECT_EQ(x, sentinel);
    EXPECT_NEAR(pack_phi(huge, RCPACK_GAP_FRACTION), pack_phi({1.0, 1.0}, RCPACK_GAP_FRACTION), 1e-15);
}

// Extremes found by fuzzing rcp_pack: a subnormal longest rod, tiny and huge
// f. Same status as rcp_pack, and the same phi when both succeed.
TEST(Positions, ExtremesAsRcpPack) {
    const double tiny = std::numeric_limits<double>::denorm_min();
    const std::vector<std::vector<double>> sets = {
        {tiny}, {tiny, tiny, 0.0}, {1e-310, 5e-311, 3e-320, 0.0}, {1.0, 1e-300, tiny},
        {1e300, 1e300, 1.0}, {2.0, 2.0, 0.5, 0.5, 0.5}};
    for (const auto& rods : sets) {
        for (double f : {0.0, 1e-300, 1e-17, 0.5, 1e10, 1e300, std::numeric_limits<double>::max()}) {
            double phi = sentinel;
            const int s = rcp_pack(static_cast<std::int64_t>(rods.size()), rods.data(), f, &phi);
            const Packed p = positions(rods, f);
            if (s == RCP_SUCCESS && p.status == RCP_ERANGE) {
                // Documented: the line length itself overflows in the rods'
                // units (rcp_pack returns a ratio only). The line is at most
                // sum(L) (1 + 2f), so that bound must overflow.
                double sum = 0.0;
                for (double x : rods) sum += x;
                EXPECT_FALSE(std::isfinite(sum * (1.0 + 2.0 * f))) << rods[0] << " f " << f;
                continue;
            }
            ASSERT_EQ(p.status, s) << rods[0] << " f " << f;
            if (s != RCP_SUCCESS) continue;
            EXPECT_NEAR(p.phi, phi, 1e-13) << rods[0] << " f " << f;
            EXPECT_LE(p.phi, 1.0);
            EXPECT_EQ(p.left[0], 0.0);
            for (std::size_t i = 0; i < rods.size(); ++i) EXPECT_LE(p.left[i] + rods[i], p.line);
        }
    }
}

TEST(Positions, InPlace) {
    std::vector<double> rods = {2, 2, 0.5, 0.5, 0.5};
    double line = 0, phi = 0;
    ASSERT_EQ(rcp_pack_positions(5, rods.data(), 0.5, rods.data(), &line, &phi), RCP_SUCCESS);
    EXPECT_EQ(rods, (std::vector<double>{0.0, 3.75, 3.0, 6.0, 2.25}));
    EXPECT_EQ(line, 6.75);
}

// The statuses of rcp_pack, for the same inputs, and nothing written.
TEST(Positions, StatusesAsRcpPack) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    struct Case {
        std::vector<double> rods;
        double f;
        int expected;
    };
    const std::vector<Case> cases = {
        {{1.0, 0.5, 0.6}, 0.7, RCP_EUNSORTED}, {{1.0, nan, 0.0}, 0.7, RCP_EBADROD},
        {{1.0, inf}, 0.7, RCP_EBADROD},        {{-inf}, 0.7, RCP_EBADROD},
        {{1.0, -1e-300}, 0.7, RCP_EBADROD},    {{0.0, 0.0}, 0.7, RCP_EZERORODS},
        {{0.0}, 0.7, RCP_EZERORODS},           {{1.0, 0.5}, nan, RCP_EINVAL},
        {{1.0, 0.5}, inf, RCP_EINVAL},         {{1.0, 0.5}, -0.1, RCP_EINVAL},
        {{1.0, 0.5, 0.6}, -1.0, RCP_EINVAL},   {{0.5, nan, 0.6}, 0.7, RCP_EBADROD},
    };
    for (const Case& c : cases) {
        const Packed p = positions(c.rods, c.f);
        double phi = sentinel;
        EXPECT_EQ(p.status, c.expected);
        EXPECT_EQ(p.status, rcp_pack(static_cast<std::int64_t>(c.rods.size()), c.rods.data(), c.f, &phi));
        EXPECT_EQ(p.line, sentinel);
        EXPECT_EQ(p.phi, sentinel);
        for (double x : p.left) EXPECT_EQ(x, sentinel);
    }
    double rods[2] = {1.0, 0.5}, left[2] = {sentinel, sentinel}, line = sentinel, phi = sentinel;
    EXPECT_EQ(rcp_pack_positions(2, nullptr, 0.7, left, &line, &phi), RCP_ENULL);
    EXPECT_EQ(rcp_pack_positions(2, rods, 0.7, nullptr, &line, &phi), RCP_ENULL);
    EXPECT_EQ(rcp_pack_positions(2, rods, 0.7, left, nullptr, &phi), RCP_ENULL);
    EXPECT_EQ(rcp_pack_positions(2, rods, 0.7, left, &line, nullptr), RCP_ENULL);
    for (std::int64_t n : {std::int64_t(0), std::int64_t(-1), std::numeric_limits<std::int64_t>::min(),
                           RCPACK_MAX_RODS + 1, std::numeric_limits<std::int64_t>::max()}) {
        EXPECT_EQ(rcp_pack_positions(n, rods, 0.7, left, &line, &phi), RCP_EN_RANGE) << n;
        EXPECT_EQ(rcp_pack(n, rods, 0.7, &phi), RCP_EN_RANGE) << n;
    }
    EXPECT_EQ(left[0], sentinel);
    EXPECT_EQ(left[1], sentinel);
    EXPECT_EQ(line, sentinel);
    EXPECT_EQ(phi, sentinel);
}

// Out of memory is a status: in a child process whose address space is
// capped just above what it uses, the scratch memory cannot be had.
void out_of_memory_child() {
    const std::size_t n = 4000000;  // rods 32 MB, scratch about 160 MB
    std::vector<double> rods(n, 1.0), left(n, sentinel);
    double line = sentinel, phi = sentinel;
    long pages = 0;
    if (FILE* fp = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(fp, "%ld", &pages) != 1) pages = 0;
        std::fclose(fp);
    }
    struct rlimit lim;
    getrlimit(RLIMIT_AS, &lim);
    lim.rlim_cur = static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + (64u << 20);
    if (pages == 0 || setrlimit(RLIMIT_AS, &lim) != 0) std::_Exit(2);
    const int s = rcp_pack_positions(static_cast<std::int64_t>(n), rods.data(), 0.5, left.data(), &line, &phi);
    const bool untouched = line == sentinel && phi == sentinel && left[0] == sentinel && left[n - 1] == sentinel;
    std::_Exit(s == RCP_ENOMEM && untouched ? 0 : 1);
}

TEST(PositionsDeathTest, OutOfMemoryIsAStatus) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(out_of_memory_child(), ::testing::ExitedWithCode(0), "");
}

}  // namespace
