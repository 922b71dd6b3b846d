// SPDX-License-Identifier: MIT
// Injected allocation failure: this program replaces the global
// operator new, which librcpack's C++ containers call, with one that fails
// after a countdown. For every countdown, each call returns RCP_SUCCESS or
// RCP_ENOMEM (no exception crosses the ABI, no crash), and a distribution
// that saw a failed call still gives its old phi.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "rcpack.h"

namespace {
std::atomic<long> countdown{-1};  // < 0: never fail
bool should_fail() {
    if (countdown.load() < 0) return false;
    return countdown.fetch_sub(1) == 0;
}
}  // namespace

void* operator new(std::size_t n) {
    if (should_fail()) throw std::bad_alloc();
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    if (should_fail()) return nullptr;
    return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return ::operator new(n, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

TEST(AllocFailure, EveryCallFailsCleanlyAtEveryAllocation) {
    // Reference values, no injection.
    rcp_dist* ref = nullptr;
    ASSERT_EQ(rcp_dist_create(&ref), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_lognormal(ref, 1.0, 0.7, 1.0), RCP_SUCCESS);
    ASSERT_EQ(rcp_dist_add_mono(ref, 3.0, 0.5), RCP_SUCCESS);
    double phi_ref = 0;
    ASSERT_EQ(rcp_phi(ref, 5000, &phi_ref), RCP_SUCCESS);

    int saw_enomem = 0;
    std::vector<double> rods(2000), left(2000);  // allocated before any injection
    for (long k = 0; k < 400; ++k) {
        rcp_dist* d = nullptr;
        countdown = k;
        int s = rcp_dist_create(&d);
        if (s == RCP_ENOMEM) {
            ++saw_enomem;
            countdown = -1;
            continue;
        }
        ASSERT_EQ(s, RCP_SUCCESS);
        int added = 0;
        for (int c = 0; c < 2; ++c) {
            s = c == 0 ? rcp_dist_add_lognormal(d, 1.0, 0.7, 1.0) : rcp_dist_add_mono(d, 3.0, 0.5);
            ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_ENOMEM) << s;
            if (s == RCP_ENOMEM) {
                ++saw_enomem;
                break;
            }
            ++added;
        }
        double phi = -1;
        s = rcp_phi(d, 5000, &phi);
        ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_ENOMEM || (added == 0 && s == RCP_EEMPTY)) << s;
        if (s == RCP_ENOMEM) {
            ++saw_enomem;
            ASSERT_EQ(phi, -1);
        }
        std::fill(rods.begin(), rods.end(), -2.0);
        s = rcp_rods(d, 2000, rods.data());
        ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_ENOMEM || (added == 0 && s == RCP_EEMPTY)) << s;
        double line = 0, p2 = -1;
        if (s == RCP_SUCCESS) {
            s = rcp_pack_positions(2000, rods.data(), RCPACK_GAP_FRACTION, left.data(), &line, &p2);
            ASSERT_TRUE(s == RCP_SUCCESS || s == RCP_ENOMEM) << s;
        }
        countdown = -1;
        // Nothing lost: the components that were added are all there.
        if (added == 2) {
            double again = -1;
            ASSERT_EQ(rcp_phi(d, 5000, &again), RCP_SUCCESS);
            EXPECT_EQ(again, phi_ref) << "countdown " << k;
        }
        rcp_dist_destroy(d);
    }
    EXPECT_GT(saw_enomem, 10);  // the injection did reach the library
    rcp_dist_destroy(ref);
}

}  // namespace
