// SPDX-License-Identifier: MIT
// What a distribution keeps between calls (libsrc/rods/rod_plan.hpp): phi, rods
// and the limit of a distribution asked again equal those of a fresh one bit
// for bit; adding a component drops what was kept; threads sharing a const
// distribution, asking more N than it keeps, get the serial results (also
// run under -fsanitize=thread by .ci/run: Threads.*).
#include <thread>

#include "test_util.hpp"

namespace {

constexpr std::int64_t kNs[] = {1, 3, 64, 500, 2000, 16000, 64000};

TEST(Plans, AskedAgainEqualsFreshBitForBit) {
    DistPtr kept = make_dist({{1.0, 0.5, 1.0}, {30.0, 1.5, 0.5}});
    ASSERT_EQ(rcp_dist_add_mono(kept.get(), 3.0, 0.4), RCP_SUCCESS);
    for (int round = 0; round < 3; ++round)
        for (std::int64_t n : kNs) {
            DistPtr fresh = make_dist({{1.0, 0.5, 1.0}, {30.0, 1.5, 0.5}});
            ASSERT_EQ(rcp_dist_add_mono(fresh.get(), 3.0, 0.4), RCP_SUCCESS);
            EXPECT_EQ(phi_of(kept.get(), n), phi_of(fresh.get(), n)) << "n " << n << ", round " << round;
            fresh = make_dist({{1.0, 0.5, 1.0}, {30.0, 1.5, 0.5}});
            ASSERT_EQ(rcp_dist_add_mono(fresh.get(), 3.0, 0.4), RCP_SUCCESS);
            EXPECT_EQ(rods_of(kept.get(), n), rods_of(fresh.get(), n)) << "n " << n << ", round " << round;
        }
    double a = 0, ea = 0, b = 0, eb = 0;
    std::int64_t na = 0, nb = 0;
    DistPtr fresh = make_dist({{1.0, 0.5, 1.0}, {30.0, 1.5, 0.5}});
    ASSERT_EQ(rcp_dist_add_mono(fresh.get(), 3.0, 0.4), RCP_SUCCESS);
    for (int round = 0; round < 2; ++round) {
        ASSERT_EQ(rcp_phi_converged(kept.get(), 1e-4, RCPACK_N_AUTO, &a, &ea, &na), RCP_SUCCESS);
        ASSERT_EQ(rcp_phi_converged(fresh.get(), 1e-4, RCPACK_N_AUTO, &b, &eb, &nb), RCP_SUCCESS);
        EXPECT_EQ(a, b);
        EXPECT_EQ(ea, eb);
        EXPECT_EQ(na, nb);
    }
}

TEST(Plans, AddingAComponentDropsWhatWasKept) {
    DistPtr d = make_dist({{1.0, 0.5, 1.0}});
    const double before = phi_of(d.get(), 2000);
    ASSERT_EQ(rcp_dist_add_lognormal(d.get(), 10.0, 0.3, 1.0), RCP_SUCCESS);
    const double after = phi_of(d.get(), 2000);
    EXPECT_NE(after, before);
    EXPECT_EQ(after, phi_of({{1.0, 0.5, 1.0}, {10.0, 0.3, 1.0}}, 2000));
    ASSERT_EQ(rcp_dist_add_mono(d.get(), 100.0, 1.0), RCP_SUCCESS);
    DistPtr fresh = make_dist({{1.0, 0.5, 1.0}, {10.0, 0.3, 1.0}});
    ASSERT_EQ(rcp_dist_add_mono(fresh.get(), 100.0, 1.0), RCP_SUCCESS);
    EXPECT_EQ(rods_of(d.get(), 2000), rods_of(fresh.get(), 2000));
    // A refused component changes nothing, and nothing kept is lost.
    EXPECT_NE(rcp_dist_add_lognormal(d.get(), -1.0, 0.3, 1.0), RCP_SUCCESS);
    EXPECT_EQ(phi_of(d.get(), 2000), phi_of(fresh.get(), 2000));
}

TEST(Threads, SharedDistributionAskedForMoreNThanItKeeps) {
    DistPtr d = make_dist({{1.0, 1.0, 1.0}, {5.0, 0.2, 0.3}});
    std::vector<std::int64_t> ns;
    for (std::int64_t n = 100; ns.size() < 24; n += 137) ns.push_back(n);  // more than PlanCache::kPlans
    std::vector<double> serial;
    for (std::int64_t n : ns) serial.push_back(phi_of({{1.0, 1.0, 1.0}, {5.0, 0.2, 0.3}}, n));
    const rcp_dist* shared = d.get();
    std::vector<std::thread> threads;
    std::vector<int> wrong(6, 0);
    for (int t = 0; t < 6; ++t)
        threads.emplace_back([&, t] {
            for (int round = 0; round < 4; ++round)
                for (std::size_t k = 0; k < ns.size(); ++k) {
                    const std::size_t i = (k * (t + 1) + round) % ns.size();
                    double phi = -1;
                    if (rcp_phi(shared, ns[i], &phi) != RCP_SUCCESS || phi != serial[i]) ++wrong[t];
                }
        });
    for (std::thread& th : threads) th.join();
    for (int t = 0; t < 6; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t;
}

}  // namespace
