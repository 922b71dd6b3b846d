// SPDX-License-Identifier: MIT
// Helpers shared by the white-box tests of the kernels (tests/unit).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "rods/rod_cdf.hpp"
#include "rods/rod_generator.hpp"
#include "common/status.hpp"

// The n rods of cdf from the rod generator (table = false forces an exact
// solve for every rod).
inline std::vector<double> generate(const rcpack::RodCdf& cdf, std::int64_t n, bool table) {
    rcpack::RodGenerator g;
    EXPECT_EQ(rcpack::RodGenerator::create(cdf, n, g, table), rcpack::Status::ok);
    std::vector<double> r(static_cast<std::size_t>(n));
    EXPECT_EQ(g.next(r.data(), n), rcpack::Status::ok);
    return r;
}
