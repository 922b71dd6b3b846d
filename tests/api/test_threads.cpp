// SPDX-License-Identifier: MIT
// No global mutable state: 8 threads making mixed calls (phi, rods, pack,
// positions) on shared const distributions and on private ones give results
// bit-identical to serial calls. Also built with -fsanitize=thread by .ci/run.
#include <thread>

#include "test_util.hpp"

namespace {

struct Serial {
    double phi_a, phi_b, phi_pack, phi_pos, line;
    std::vector<double> rods, left;
};

constexpr std::int64_t kRods = 3000;

Serial compute(const rcp_dist* a, const rcp_dist* b) {
    Serial s{};
    EXPECT_EQ(rcp_phi(a, 4000, &s.phi_a), RCP_SUCCESS);   // table path, lognormal + mono
    EXPECT_EQ(rcp_phi(b, 700, &s.phi_b), RCP_SUCCESS);    // exact path
    s.rods.assign(kRods, 0.0);
    EXPECT_EQ(rcp_rods(a, kRods, s.rods.data()), RCP_SUCCESS);
    EXPECT_EQ(rcp_pack(kRods, s.rods.data(), RCPACK_GAP_FRACTION, &s.phi_pack), RCP_SUCCESS);
    s.left.assign(kRods, 0.0);
    EXPECT_EQ(rcp_pack_positions(kRods, s.rods.data(), RCPACK_GAP_FRACTION, s.left.data(), &s.line, &s.phi_pos),
              RCP_SUCCESS);
    return s;
}

TEST(Threads, MixedConcurrentCallsMatchSerial) {
    DistPtr shared_a = make_dist({{1.0, 0.8, 1.0}, {5.0, 0.0, 0.5}});
    DistPtr shared_b = make_dist({{2.0, 2.5, 1.0}});
    const Serial serial = compute(shared_a.get(), shared_b.get());
    const double serial_private = phi_of({{2.0, 1.3, 1.0}, {0.1, 0.0, 0.2}}, 3000);
    const int nthreads = 8, rounds = 3;
    std::vector<Serial> got(nthreads * rounds);
    std::vector<double> priv(nthreads * rounds);
    std::vector<std::thread> pool;
    for (int t = 0; t < nthreads; ++t)
        pool.emplace_back([&, t] {
            for (int r = 0; r < rounds; ++r) {
                if ((t + r) % 2) {  // interleave private work differently per thread
                    rcp_dist* mine = nullptr;
                    rcp_dist_create(&mine);
                    rcp_dist_add_lognormal(mine, 2.0, 1.3, 1.0);
                    rcp_dist_add_mono(mine, 0.1, 0.2);
                    rcp_phi(mine, 3000, &priv[t * rounds + r]);
                    rcp_dist_destroy(mine);
                    got[t * rounds + r] = compute(shared_a.get(), shared_b.get());
                } else {
                    got[t * rounds + r] = compute(shared_a.get(), shared_b.get());
                    rcp_dist* mine = nullptr;
                    rcp_dist_create(&mine);
                    rcp_dist_add_lognormal(mine, 2.0, 1.3, 1.0);
                    rcp_dist_add_mono(mine, 0.1, 0.2);
                    rcp_phi(mine, 3000, &priv[t * rounds + r]);
                    rcp_dist_destroy(mine);
                }
            }
        });
    for (std::thread& th : pool) th.join();
    for (int k = 0; k < nthreads * rounds; ++k) {
        EXPECT_EQ(got[k].phi_a, serial.phi_a);
        EXPECT_EQ(got[k].phi_b, serial.phi_b);
        EXPECT_EQ(got[k].phi_pack, serial.phi_pack);
        EXPECT_EQ(got[k].phi_pos, serial.phi_pos);
        EXPECT_EQ(got[k].line, serial.line);
        EXPECT_EQ(got[k].rods, serial.rods);
        EXPECT_EQ(got[k].left, serial.left);
        EXPECT_EQ(priv[k], serial_private);
    }
}

}  // namespace
