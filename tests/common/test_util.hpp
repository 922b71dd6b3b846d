// SPDX-License-Identifier: MIT
// Small helpers shared by the tests: distributions built through the C API.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <vector>

#include "rcpack.h"

struct Comp {
    double d43, sigma, volume;
};

struct DistDeleter {
    void operator()(rcp_dist* d) const { rcp_dist_destroy(d); }
};
using DistPtr = std::unique_ptr<rcp_dist, DistDeleter>;

inline DistPtr make_dist(std::initializer_list<Comp> comps) {
    rcp_dist* d = nullptr;
    EXPECT_EQ(rcp_dist_create(&d), RCP_SUCCESS);
    for (const Comp& c : comps) EXPECT_EQ(rcp_dist_add_lognormal(d, c.d43, c.sigma, c.volume), RCP_SUCCESS);
    return DistPtr(d);
}

inline double phi_of(const rcp_dist* d, std::int64_t n) {
    double phi = -1.0;
    EXPECT_EQ(rcp_phi(d, n, &phi), RCP_SUCCESS);
    return phi;
}

inline double phi_of(std::initializer_list<Comp> comps, std::int64_t n) {
    DistPtr d = make_dist(comps);
    return phi_of(d.get(), n);
}

inline std::vector<double> rods_of(const rcp_dist* d, std::int64_t n) {
    std::vector<double> rods(static_cast<std::size_t>(n), -1.0);
    EXPECT_EQ(rcp_rods(d, n, rods.data()), RCP_SUCCESS);
    return rods;
}
