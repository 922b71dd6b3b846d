// SPDX-License-Identifier: MIT
// The fast paths against the plain ones: the FIFO + heap packer against a
// plain binary heap of gaps, and table / closed-form rods against exact
// per-rod solves (white-box, on the kernels).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <queue>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "distribution/distribution.hpp"
#include "kernel_util.hpp"
#include "packing/packer.hpp"
#include "rods/quantile.hpp"
#include "rods/quantile_table.hpp"
#include "packing/radix_gaps.hpp"
#include "rods/rod_cdf.hpp"
#include "rods/rod_generator.hpp"
#include "packing/summation.hpp"

namespace {

using rcpack::Status;

// docs/algorithm.md section 2 with std::priority_queue, plain sums.
double plain_heap_phi(const std::vector<double>& rods, double f) {
    std::priority_queue<double> gaps;
    long double line = rods[0] * (1.0L + f), total = rods[0];
    gaps.push(f * rods[0]);
    for (std::size_t i = 1; i < rods.size(); ++i) {
        const double L = rods[i], g = gaps.top();
        gaps.pop();
        total += L;
        if (g >= L * (1.0 + 2.0 * f)) {
            gaps.push(f * L);
            gaps.push(g - L - f * L);
        } else {
            line += L * (1.0 + 2.0 * f) - g;
            gaps.push(f * L);
            gaps.push(f * L);
        }
    }
    return static_cast<double>(total / line);
}

// The same algorithm with the packer's own arithmetic (libsrc/packing/packer.cpp),
// on a plain binary heap that holds every gap: rods scaled by the same power
// of two, summed by BlockSum in blocks of 256 from rod 0, the line summed by
// NeumaierSum in rod order (first L (1 + f), then need - g for every rod that
// does not fit), the same expressions for need, side and remainder. Only the
// structure that finds the largest gap differs (no FIFO, no pruning), and the
// largest gap has one value however it is found: phi must agree to the last
// bit. The line depends on the gaps only through the rods that do not fit:
// a gap chosen wrongly, dropped or altered shows once it changes which rods
// fit or which gaps they widen.
// Returns phi (unclipped, as Packer::phi) after every `every` rods (a
// multiple of 256: the packer's blocks when it is fed that many at a time;
// 0: none) and after the last.
std::vector<double> plain_heap_running_phi(const double* rods, std::size_t n, double f, std::size_t every) {
    constexpr std::size_t kBlock = 256;
    const double scale = std::ldexp(1.0, -std::max(std::ilogb(rods[0]), -1022));
    const double f2 = 1.0 + 2.0 * f;
    std::priority_queue<double> gaps;
    rcpack::BlockSum total;
    rcpack::NeumaierSum line;
    std::vector<double> block, phi;
    block.reserve(kBlock);
    for (std::size_t i = 0; i < n; ++i) {
        const double L = rods[i] * scale;
        block.push_back(L);
        if (i == 0) {
            line.add(L * (1.0 + f));
            gaps.push(f * L);
        } else {
            const double g = gaps.top();
            gaps.pop();
            const double side = f * L;
            const double need = L * f2;
            if (g >= need) {
                gaps.push(side);
                gaps.push(g - L - side);
            } else {
                line.add(need - g);
                gaps.push(side);
                gaps.push(side);
            }
        }
        if (block.size() == kBlock || i + 1 == n) {
            total.add_block(block.data(), static_cast<std::int64_t>(block.size()));
            block.clear();
        }
        if ((every > 0 && (i + 1) % every == 0) || i + 1 == n) phi.push_back(total.value() / line.value());
    }
    return phi;
}

// phi as pack_rods gives it (at most 1).
double plain_heap_phi_exact(const double* rods, std::size_t n, double f) {
    return std::min(plain_heap_running_phi(rods, n, f, 0).back(), 1.0);
}
double plain_heap_phi_exact(const std::vector<double>& rods, double f) {
    return plain_heap_phi_exact(rods.data(), rods.size(), f);
}

// Both values to the last bit, for a failure message (gtest may print fewer
// digits than tell them apart).
std::string both(double got, double want) {
    std::ostringstream s;
    s << std::setprecision(17) << got << " vs plain heap " << want;
    return s.str();
}

// 1000 random rod sets: random lengths over many decades, runs of exact ties,
// zero-length rods at the end, random f; sorted non-increasing. Against the
// definition in long double (to 1e-13), and bit for bit against the plain
// heap with the packer's arithmetic.
TEST(FastPacker, MatchesPlainHeapOnRandomRodSets) {
    std::mt19937_64 rng(12345);
    for (int set = 0; set < 1000; ++set) {
        const int n = 1 + static_cast<int>(rng() % 3000);
        const double decades = static_cast<double>(rng() % 8);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<double> rods;
        while (static_cast<int>(rods.size()) < n) {
            const double L = std::pow(10.0, -decades * u(rng));
            const int ties = (rng() % 4 == 0) ? 1 + static_cast<int>(rng() % 20) : 1;
            for (int t = 0; t < ties && static_cast<int>(rods.size()) < n; ++t) rods.push_back(L);
        }
        std::sort(rods.rbegin(), rods.rend());
        if (set % 5 == 0)  // zero-length rods
            for (int z = 0; z < 1 + static_cast<int>(rng() % 10) && rods.size() > 1; ++z) rods[rods.size() - 1 - z] = 0.0;
        if (set % 7 == 0) std::fill(rods.begin(), rods.end(), rods[0]);  // all equal
        const double f = set % 3 == 0 ? 0.7654 : 2.0 * u(rng);
        double phi = -1;
        ASSERT_EQ(rcpack::pack_rods(static_cast<std::int64_t>(rods.size()), rods.data(), f, phi), Status::ok);
        ASSERT_NEAR(phi, plain_heap_phi(rods, f), 1e-13) << "set " << set << " n " << n << " f " << f;
        const double exact = plain_heap_phi_exact(rods, f);
        EXPECT_EQ(phi, exact) << "set " << set << " n " << n << " f " << f << ": " << both(phi, exact);
    }
}

// Caller-owned workspace gives the same phi as an internal allocation.
TEST(FastPacker, CallerWorkspaceGivesSamePhi) {
    std::vector<double> rods;
    for (int i = 0; i < 5000; ++i) rods.push_back(1.0 / (1.0 + 0.01 * i));
    std::vector<double> work(static_cast<std::size_t>(rcpack::Packer::workspace_doubles(5000)), -7.0);
    double a = -1, b = -1;
    ASSERT_EQ(rcpack::pack_rods(5000, rods.data(), 0.7654, a), Status::ok);
    ASSERT_EQ(rcpack::pack_rods(5000, rods.data(), 0.7654, b, work.data()), Status::ok);
    EXPECT_EQ(a, b);
}

// The radix heap alone against std::priority_queue: random pushes never
// above the last gap taken (as the packer's are), with runs of equal gaps,
// zeros and gaps just below the last, popped and compared one by one.
TEST(RadixGaps, MatchesPriorityQueue) {
    std::mt19937_64 rng(4242);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int round = 0; round < 20; ++round) {
        std::vector<double> a(1 << 20);
        std::size_t tail = a.size();  // what the array holds above the chunks: nothing here
        rcpack::RadixGaps h;
        h.init(a.data());
        auto room = [&](std::size_t need) { ASSERT_LE(need, tail); };
        std::priority_queue<double> ref;
        double last = 1e300;  // the last gap taken
        for (int op = 0; op < 200000; ++op) {
            const bool push = ref.empty() || rng() % 100 < 55 - round;
            if (push) {
                const int kind = static_cast<int>(rng() % 5);
                double v = kind == 0 ? 0.0
                           : kind == 1 ? last
                           : kind == 2 ? last * (1.0 - 1e-12 * u(rng))
                                       : last * std::pow(u(rng), 1 + round % 4);
                if (!(v <= last)) v = last;
                h.push(v, room);
                ref.push(v);
            } else {
                ASSERT_EQ(h.top(), ref.top()) << "round " << round << ", op " << op;
                last = ref.top();
                ref.pop();
                h.pop(room);
            }
        }
        while (!ref.empty()) {
            ASSERT_EQ(h.top(), ref.top()) << "round " << round;
            ref.pop();
            h.pop(room);
        }
        EXPECT_EQ(h.top(), -1.0);
    }
}

struct Case {
    std::vector<rcpack::Component> comps;
    std::int64_t n;
};

// Bit for bit against the plain heap with the packer's arithmetic, on the
// rods the library generates (tables) for single lognormals from
// monodisperse to sigma 6 and mixtures with sizes up to 1e12 apart, mono and
// lognormal parts together: many decades of rod lengths, long runs of rods
// that do not fit, remainders spread over the whole range. f = 0.7654, and
// two random f in [0, 2] for each case up to n = 20000. Rods that do not fit
// come mostly early, the pruning of gaps late, and only rods that do not fit
// make the line depend on the gaps; so besides phi of all n rods, checked:
//   - pack_rods of the first n/7, n/49, n/343 rods (rods of fair size at the
//     end, where gaps are pruned), and
//   - a Packer for all n fed 1024 rods at a time as the pipeline feeds it,
//     phi after every batch (a wrong gap shows before later rods hide it).
TEST(FastPacker, BitForBitPlainHeapOnWideAndMixedRods) {
    const Case cases[] = {
        {{{1.0, 0.0, 1.0}}, 20000},
        {{{1.0, 0.5, 1.0}}, 20000},
        {{{1.0, 1.0, 1.0}}, 20000},
        {{{1.0, 2.0, 1.0}}, 20000},
        {{{1.0, 3.0, 1.0}}, 20000},
        {{{1.0, 4.0, 1.0}}, 20000},
        {{{1.0, 5.0, 1.0}}, 20000},
        {{{1.0, 6.0, 1.0}}, 20000},
        {{{1.0, 3.0, 1.0}}, 300000},
        {{{1.0, 6.0, 1.0}}, 300000},
        {{{1.0, 0.5, 1.0}, {1e12, 0.5, 1.0}}, 20000},
        {{{1.0, 0.0, 0.5}, {1e6, 0.0, 0.5}}, 20000},
        {{{1.0, 0.0, 0.5}, {2.0, 0.0, 0.5}}, 20000},
        {{{1.0, 0.5, 1.0}, {1e6, 0.5, 1e-6}}, 20000},
        {{{1.0, 2.0, 1.0}, {1e3, 0.1, 1.0}, {1e-3, 1.0, 0.5}}, 20000},
        {{{1.0, 0.0, 0.3}, {10.0, 1.0, 0.4}, {1e4, 0.0, 0.3}}, 20000},
        {{{1e-6, 0.0, 1.0}, {1.0, 3.0, 1.0}, {1e5, 0.5, 1.0}}, 20000},
        {{{1.0, 0.0, 1.0}, {1e4, 0.0, 1e-3}, {1e8, 6.0, 1.0}}, 20000},
        // From Packer::kRadixMinRods rods on, remainders go to the radix heap.
        {{{1.0, 1.0, 1.0}}, 2200000},
        {{{1.0, 3.0, 1.0}}, 2200000},
        {{{1.0, 6.0, 1.0}}, 2200000},
        {{{1.0, 0.5, 1.0}, {1e12, 0.5, 1.0}}, 2200000},
        {{{1.0, 0.0, 0.3}, {10.0, 1.0, 0.4}, {1e4, 0.0, 0.3}}, 2200000},
    };
    static_assert(rcpack::Packer::kRadixMinRods <= 2200000, "the last cases use the radix heap");
    constexpr std::int64_t kBatch = 1024;
    std::mt19937_64 rng(271828);
    std::uniform_real_distribution<double> u(0.0, 2.0);
    int index = 0;
    for (const Case& c : cases) {
        rcpack::Distribution d;
        for (const auto& comp : c.comps) ASSERT_EQ(d.add(comp), Status::ok);
        rcpack::RodCdf cdf;
        ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
        const std::vector<double> rods = generate(cdf, c.n, true);
        std::vector<double> fs = {0.7654};
        if (c.n <= 20000) fs.insert(fs.end(), {u(rng), u(rng)});
        for (const double f : fs) {
            std::ostringstream what;
            what << "case " << index << " (" << c.comps.size() << " components, first sigma " << c.comps[0].sigma
                 << "), n " << c.n << ", f " << std::setprecision(17) << f;
            for (const std::int64_t m : {c.n, c.n / 7, c.n / 49, c.n / 343}) {
                double phi = -1;
                ASSERT_EQ(rcpack::pack_rods(m, rods.data(), f, phi), Status::ok);
                ASSERT_GT(phi, 0.0);
                const double want = plain_heap_phi_exact(rods.data(), static_cast<std::size_t>(m), f);
                EXPECT_EQ(phi, want) << what.str() << ", first " << m << " rods: " << both(phi, want);
            }
            rcpack::Packer packer;
            ASSERT_EQ(packer.init(f, c.n), Status::ok);
            const std::vector<double> running = plain_heap_running_phi(rods.data(), rods.size(), f, kBatch);
            for (std::int64_t done = 0, k = 0; done < c.n; done += kBatch, ++k) {
                packer.add(rods.data() + done, std::min(kBatch, c.n - done));
                const double want = running[static_cast<std::size_t>(k)];
                EXPECT_EQ(packer.phi(), want)
                    << what.str() << ", fed " << std::min(done + kBatch, c.n) << " rods: " << both(packer.phi(), want);
                if (packer.phi() != want) break;  // one report per packing
            }
        }
        ++index;
    }
}

// Table rods equal exact per-rod solves to 1e-13 relative, over single
// lognormals, mixtures with monodisperse kinks and widely separated sizes.
TEST(FastRods, TableMatchesExactSolves) {
    const Case cases[] = {
        {{{1.0, 0.5, 1.0}}, 20000},
        {{{1.0, 1.0, 1.0}}, 5000},
        {{{1.0, 3.0, 1.0}}, 20000},
        {{{1.0, 5.0, 1.0}}, 8000},
        {{{1.0, 1e-4, 1.0}}, 8000},
        {{{1.0, 0.3, 0.5}, {2.0, 0.0, 0.5}}, 16000},
        {{{1.0, 0.0, 0.5}, {30.0, 0.2, 0.5}, {1000.0, 1.0, 1e-3}}, 30000},
        {{{1.0, 0.1, 1.0}, {1e6, 0.5, 1.0}}, 20000},
        {{{1.0, 0.5, 1.0}, {3.0, 0.0, 0.5}}, 2000},  // few rods: wide pieces of high degree
        {{{1.0, 0.3, 1.0}, {3.0, 0.0, 0.5}}, 500},
    };
    for (const Case& c : cases) {
        rcpack::Distribution d;
        for (const auto& comp : c.comps) ASSERT_EQ(d.add(comp), Status::ok);
        rcpack::RodCdf cdf;
        ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
        const std::vector<double> fast = generate(cdf, c.n, true), exact = generate(cdf, c.n, false);
        double worst = 0;
        std::int64_t at = 0;
        for (std::int64_t i = 0; i < c.n; ++i) {
            const double e = std::fabs(fast[i] - exact[i]) / exact[i];
            if (e > worst) worst = e, at = i;
        }
        EXPECT_LT(worst, 1e-13) << "rod " << at << " of " << c.n << ", first sigma " << c.comps[0].sigma;
        for (std::int64_t i = 1; i < c.n; ++i) ASSERT_LE(fast[i], fast[i - 1]);
    }
}

// The rods of exact pieces are solved with the table: every rod the
// generator assigns to an exact piece (upper half: the first piece with
// b >= s; lower half: the last with a <= s) is held, each the root a solve
// of its own from the bracket finds, to rounding; no other rod is held but
// one on the end a table piece shares with an exact one.
TEST(FastRods, ExactPiecesSolvedWithTheTable) {
    const Case cases[] = {
        {{{1.0, 0.5, 1.0}}, 2000},
        {{{1.0, 0.5, 1.0}, {3.0, 0.0, 0.5}}, 2000},
        {{{1.0, 3.0, 1.0}}, 20000},
        {{{1.0, 0.1, 1.0}, {1e6, 0.5, 1.0}}, 300},
        {{{1.0, 0.8, 1.0}, {2.0, 0.0, 0.3}, {2.2, 0.0, 0.3}}, 100},
    };
    for (const Case& c : cases) {
        rcpack::Distribution d;
        for (const auto& comp : c.comps) ASSERT_EQ(d.add(comp), Status::ok);
        rcpack::RodCdf cdf;
        ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
        const double s_min = 0.5 / static_cast<double>(c.n);
        const double lo = cdf.lower_bound(s_min), hi = cdf.upper_bound(s_min);
        const std::int64_t n_upper = (c.n + 1) / 2;
        std::int64_t held = 0;
        for (const bool upper : {true, false}) {
            rcpack::QuantileTable t;
            ASSERT_EQ(rcpack::QuantileTable::build(cdf, upper, c.n, lo, hi, t), Status::ok);
            const auto& pieces = t.pieces();
            const std::int64_t rods = upper ? n_upper : c.n - n_upper;
            for (std::int64_t j = 0; j < rods; ++j) {
                const double s = static_cast<double>(2 * j + 1) / (2.0 * static_cast<double>(c.n));
                std::size_t p = 0;
                if (upper) {
                    while (p + 1 < pieces.size() && s > pieces[p].b) ++p;
                } else {
                    p = pieces.size() - 1;
                    while (p > 0 && s < pieces[p].a) --p;
                }
                double L = 0.0;
                const bool has = t.exact_rod(j, L);
                const char* half = upper ? " upper" : " lower";
                if (pieces[p].coef < 0) ASSERT_TRUE(has) << "rod j = " << j << half << ", n " << c.n;
                else if (has) ASSERT_TRUE(s == pieces[p].a || s == pieces[p].b) << "rod j = " << j << half;
                if (!has) continue;
                ++held;
                // Two solves of one root differ by the rounding of F over its
                // slope: up to 12 ulps of L seen in the far upper tail at
                // sigma 3 (Q = Phic(z) - B there loses bits); a neighbour's
                // rod would be 1e-5 or more away.
                double ref = 0.0;
                ASSERT_EQ(rcpack::solve_quantile(cdf, upper, s, lo, hi, 0.0, ref), Status::ok);
                const double tol = 64 * 0x1p-52 * (ref + s / cdf.density(ref));
                EXPECT_LE(std::fabs(L - ref), tol) << "rod j = " << j << half << ", n " << c.n;
            }
        }
        EXPECT_GT(held, 0) << "n " << c.n;  // every case has exact tail pieces
    }
}

// Table rods are the same bits on every instruction set the CPU offers
// (no FMA contraction: AVX-512 has FMA, which would round differently), for
// whole pieces and for counts that leave blocks partly filled.
TEST(FastRods, EveryInstructionSetGivesTheSameRods) {
    using Isa = rcpack::QuantileTable::Isa;
    const Case cases[] = {
        {{{1.0, 0.5, 1.0}, {3.0, 0.0, 0.5}}, 2000},
        {{{1.0, 3.0, 1.0}}, 100000},
        {{{1.0, 1.0, 1.0}}, 2000000},
    };
    int compared = 0;
    for (const Case& c : cases) {
        rcpack::Distribution d;
        for (const auto& comp : c.comps) ASSERT_EQ(d.add(comp), Status::ok);
        rcpack::RodCdf cdf;
        ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
        const double s_min = 0.5 / static_cast<double>(c.n), two_n = 2.0 * static_cast<double>(c.n);
        for (const bool upper : {true, false}) {
            rcpack::QuantileTable t;
            ASSERT_EQ(rcpack::QuantileTable::build(cdf, upper, c.n, cdf.lower_bound(s_min), cdf.upper_bound(s_min), t),
                      Status::ok);
            for (const auto& p : t.pieces()) {
                if (p.coef < 0) continue;
                const std::int64_t whole = std::min<std::int64_t>(4096, static_cast<std::int64_t>((p.b - p.a) * c.n));
                // Walking up in s from the piece's first rod, as the upper
                // half does, and down from its last, as the lower half does
                // (lanes past the end then hold s < 0).
                for (const double step : {1.0, -1.0})
                for (const std::int64_t m : {whole, std::int64_t(1), std::int64_t(37)}) {
                    if (m < 1) continue;
                    const double a0 = step > 0 ? std::ceil(p.a * c.n - 0.5) * 2 + 1 : std::floor(p.b * c.n - 0.5) * 2 + 1;
                    std::vector<double> ref(static_cast<std::size_t>(m)), got(ref.size());
                    ASSERT_TRUE(t.eval_many_on(Isa::generic, p, a0, step, two_n, ref.data(), m));
                    for (const Isa isa : {Isa::avx2, Isa::avx512}) {
                        std::fill(got.begin(), got.end(), -1.0);
                        if (!t.eval_many_on(isa, p, a0, step, two_n, got.data(), m)) continue;
                        ++compared;
                        for (std::int64_t r = 0; r < m; ++r)
                            ASSERT_EQ(std::memcmp(&ref[r], &got[r], sizeof(double)), 0)
                                << "rod " << r << " of " << m << ", isa " << static_cast<int>(isa) << ", n " << c.n
                                << ": " << ref[r] << " against " << got[r];
                    }
                }
            }
        }
    }
    if (compared == 0) GTEST_SKIP() << "this build or CPU has no vector path";
}

// A generator's rods do not depend on how its caller splits them into
// calls: all at once, 1024 at a time, or in random counts of 1 to 50, the
// same bits. (Before the tables kept their exact rods, the guesses of those
// solves came from the last rods of the caller's previous call.)
TEST(FastRods, SameRodsHoweverTheCallsAreSplit) {
    const Case cases[] = {
        {{{1.0, 0.5, 1.0}, {3.0, 0.0, 0.5}}, 2000},
        {{{1.0, 0.0, 0.5}, {30.0, 0.2, 0.5}, {1000.0, 1.0, 1e-3}}, 30000},
        {{{1.0, 3.0, 1.0}}, 100001},
        {{{1.0, 0.5, 1.0}, {3.0, 0.0, 0.5}}, 500},
        {{{1.0, 0.8, 1.0}, {2.0, 0.0, 0.3}, {2.2, 0.0, 0.3}}, 100},
        {{{1.0, 2.0, 1.0}}, 2001},
        {{{1.0, 0.8, 1.0}}, 40},  // below the tables: exact solves
    };
    std::mt19937_64 rng(7);
    for (const Case& c : cases) {
        rcpack::Distribution d;
        for (const auto& comp : c.comps) ASSERT_EQ(d.add(comp), Status::ok);
        rcpack::RodCdf cdf;
        ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
        const std::vector<double> whole = generate(cdf, c.n, true);
        for (int split = 0; split < 2; ++split) {
            rcpack::RodGenerator g;
            ASSERT_EQ(rcpack::RodGenerator::create(cdf, c.n, g), Status::ok);
            std::vector<double> got(static_cast<std::size_t>(c.n));
            for (std::int64_t done = 0; done < c.n;) {
                std::int64_t m = split == 0 ? 1024 : 1 + static_cast<std::int64_t>(rng() % 50);
                m = std::min(m, c.n - done);
                ASSERT_EQ(g.next(got.data() + done, m), Status::ok);
                done += m;
            }
            ASSERT_EQ(std::memcmp(got.data(), whole.data(), got.size() * sizeof(double)), 0)
                << "n " << c.n << (split == 0 ? ", batches of 1024" : ", random batches");
        }
    }
}

// A piece that passes with coefficients to spare keeps a lower degree: the
// widest pieces at few rods converge short of degree 33.
TEST(FastRods, PassedPiecesDropNegligibleCoefficients) {
    rcpack::Distribution d;
    ASSERT_EQ(d.add({1.0, 0.5, 1.0}), Status::ok);
    rcpack::RodCdf cdf;
    ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
    const std::int64_t n = 2000;
    const double s_min = 0.5 / static_cast<double>(n);
    for (const bool upper : {true, false}) {
        rcpack::QuantileTable t;
        ASSERT_EQ(rcpack::QuantileTable::build(cdf, upper, n, cdf.lower_bound(s_min), cdf.upper_bound(s_min), t),
                  Status::ok);
        int below = 0, fitted = 0;
        for (const auto& p : t.pieces())
            if (p.coef >= 0) ++fitted, below += p.degree < 17 || (p.degree > 17 && p.degree < 33);
        EXPECT_GT(fitted, 0);
        EXPECT_GT(below, 0) << (upper ? "upper" : "lower");
    }
}

// Monodisperse mixtures: the closed form (taken with or without tables)
// against the defining equation F(L_i) = s_i (Eq. 30).
TEST(FastRods, MonoClosedFormInvertsEq30) {
    rcpack::Distribution d;
    ASSERT_EQ(d.add({1.0, 0.0, 0.3}), Status::ok);
    ASSERT_EQ(d.add({2.5, 0.0, 0.5}), Status::ok);
    ASSERT_EQ(d.add({7.0, 0.0, 0.2}), Status::ok);
    rcpack::RodCdf cdf;
    ASSERT_EQ(rcpack::RodCdf::build(d, cdf), Status::ok);
    const std::int64_t n = 10001;
    const std::vector<double> r = generate(cdf, n, true);
    for (std::int64_t i = 1; i <= n; ++i) {
        const bool upper = 2 * i - 1 <= n;
        const double s = double(2 * (upper ? i - 1 : n - i) + 1) / double(2 * n);
        const double L = r[static_cast<std::size_t>(i - 1)];
        const double residual = upper ? cdf.tail(L) - s : cdf.cdf(L) - s;
        // A rod within k ulps leaves a residual of about k ulps times L dF/dL
        // (plus the rounding of F or Q itself, a few ulps of s).
        const double tol = 4 * 0x1p-52 * (L * cdf.density(L) + s);
        ASSERT_LT(std::fabs(residual), tol) << i;
    }
}

}  // namespace
