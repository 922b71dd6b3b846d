// No global mutable state: concurrent calls on a shared const distribution
// and on private ones give results bit-identical to serial calls.
#include <thread>

#include "test_util.hpp"

namespace {

TEST(Threads, ConcurrentCallsMatchSerial) {
    DistPtr shared = make_dist({{1.0, 0.8, 1.0}, {5.0, 0.0, 0.5}});
    const double serial_shared = phi_of(shared.get(), 4000);
    const double serial_private = phi_of({{2.0, 1.3, 1.0}}, 3000);
    const int nthreads = 8;
    std::vector<double> a(nthreads), b(nthreads);
    std::vector<std::thread> pool;
    for (int t = 0; t < nthreads; ++t)
        pool.emplace_back([&, t] {
            double p = 0;
            rcp_phi(shared.get(), 4000, &p);
            a[t] = p;
            rcp_dist* mine = nullptr;
            rcp_dist_create(&mine);
            rcp_dist_add_lognormal(mine, 2.0, 1.3, 1.0);
            rcp_phi(mine, 3000, &p);
            b[t] = p;
            rcp_dist_destroy(mine);
        });
    for (std::thread& th : pool) th.join();
    for (int t = 0; t < nthreads; ++t) {
        EXPECT_EQ(a[t], serial_shared);
        EXPECT_EQ(b[t], serial_private);
    }
}

}  // namespace
