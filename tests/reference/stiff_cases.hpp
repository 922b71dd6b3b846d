// SPDX-License-Identifier: MIT
// The stiff and extreme cases of the numerics tests, shared by the CTest test
// (tests/reference/test_extended_reference.cpp) and the report (bench/stiff.cpp).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "extended_reference.hpp"

namespace stiff {

struct Case {
    std::string name;
    std::vector<rcref::Comp> comps;
    std::int64_t n;
};

inline std::string g(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

inline std::vector<Case> cases() {
    std::vector<Case> out;
    for (double s : {0.0, 1e-12, 1e-8, 1e-4, 0.01, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0})
        for (std::int64_t n : {std::int64_t(1), std::int64_t(2), std::int64_t(100), std::int64_t(500),
                               std::int64_t(1000), std::int64_t(2000), std::int64_t(64000)})
            out.push_back({"lognormal sigma=" + g(s), {{1.0, s, 1.0}}, n});
    for (double d : {1e-9, 1e-3, 1e3, 1e9}) out.push_back({"d43=" + g(d) + " sigma=1", {{d, 1.0, 1.0}}, 64000});
    for (std::int64_t n : {std::int64_t(1000000), std::int64_t(10000000)}) {
        out.push_back({"large N sigma=1", {{1.0, 1.0, 1.0}}, n});
        out.push_back({"large N sigma=3", {{1.0, 3.0, 1.0}}, n});
        out.push_back({"large N mono", {{1.0, 0.0, 1.0}}, n});
    }
    out.push_back({"mix ratio 1e6, sigma 0/3", {{1.0, 0.0, 0.5}, {1e6, 3.0, 0.5}}, 64000});
    out.push_back({"mix ratio 1e6, sigma 1/0.5", {{1e6, 1.0, 0.5}, {1.0, 0.5, 0.5}}, 64000});
    out.push_back({"mix ratio 1e3, volume 1e-12", {{1.0, 0.3, 1.0}, {1e3, 0.0, 1e-12}}, 64000});
    out.push_back({"mix ratio 1e-3, volume 1e-12", {{1.0, 0.3, 1.0}, {1e-3, 2.0, 1e-12}}, 64000});
    out.push_back({"mix 3 comps sigma 0..3", {{1.0, 0.0, 0.3}, {30.0, 3.0, 0.3}, {1e4, 1.0, 0.4}}, 64000});
    out.push_back({"mix narrow 1e-4 and mono", {{1.0, 1e-4, 0.5}, {1.0001, 0.0, 0.5}}, 64000});
    out.push_back({"mix Table 2 (d)", {{1.0, 0.3, 0.5}, {2.0, 0.0, 0.5}}, 16000});
    out.push_back({"mix mono ratio 1e6 volume 1e-6", {{1.0, 0.0, 1.0}, {1e6, 0.0, 1e-6}}, 1000000});
    for (std::int64_t n : {std::int64_t(500), std::int64_t(2000), std::int64_t(64000), std::int64_t(3000000)}) {
        out.push_back({"mix ratio 1e12, sigma 0.5/0.5", {{1.0, 0.5, 1.0}, {1e12, 0.5, 1.0}}, n});
        out.push_back({"mix ratio 1e12, sigma 6/0", {{1.0, 6.0, 1.0}, {1e12, 0.0, 0.5}}, n});
        out.push_back({"mix lognormal 0.5 + mono 3", {{1.0, 0.5, 1.0}, {3.0, 0.0, 0.5}}, n});
    }
    return out;
}

// Rods to compare for a case: all for n <= 40, else the first 12, the
// median neighbourhood, the last 12 and a spread of interior indices.
inline std::vector<std::int64_t> sample_indices(std::int64_t n) {
    std::vector<std::int64_t> idx;
    if (n <= 40) {
        for (std::int64_t i = 1; i <= n; ++i) idx.push_back(i);
        return idx;
    }
    for (std::int64_t i = 1; i <= 12; ++i) idx.push_back(i);
    for (std::int64_t i = n / 2 - 2; i <= n / 2 + 2; ++i) idx.push_back(i);
    for (int k = 1; k < 8; ++k) idx.push_back(n * k / 8);
    for (std::int64_t i = n - 11; i <= n; ++i) idx.push_back(i);
    return idx;
}

}  // namespace stiff
