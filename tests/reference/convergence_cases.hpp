// SPDX-License-Identifier: MIT
// The distributions on which rcp_phi_converged's error bar is checked,
// shared by tests/reference/limits.cpp (which computes their
// N -> infinity limits), tests/api/test_convergence.cpp and bench/error_vs_time.
// A case is a mixture of up to three components (d43, sigma, volume); sigma 0
// is monodisperse. Names are stable: limits.csv is keyed by them.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace rcconv {

struct Comp {
    double d43, sigma, volume;
};

struct Case {
    std::string name;
    std::vector<Comp> comps;
};

inline std::vector<Case> convergence_cases() {
    std::vector<Case> out;
    char buf[64];
    // Single lognormals, sigma = 0 (monodisperse) .. 3 in steps of 0.25.
    for (int k = 0; k <= 12; ++k) {
        const double s = 0.25 * k;
        std::snprintf(buf, sizeof buf, "lognormal_s%.2f", s);
        out.push_back({buf, {{1.0, s, 1.0}}});
    }
    // Table 2 of the paper (a: d43 = 1, b: d43 = R = 2, w = 0.5 of the volume);
    // rows 1 and 2 are the single lognormals sigma = 0 (above) and 0.3.
    out.push_back({"table2_row2_s0.3", {{1.0, 0.3, 1.0}}});
    out.push_back({"table2_row3_0_0", {{1.0, 0.0, 0.5}, {2.0, 0.0, 0.5}}});
    out.push_back({"table2_row4_0.3_0", {{1.0, 0.3, 0.5}, {2.0, 0.0, 0.5}}});
    out.push_back({"table2_row5_0_0.3", {{1.0, 0.0, 0.5}, {2.0, 0.3, 0.5}}});
    out.push_back({"table2_row6_0.3_0.3", {{1.0, 0.3, 0.5}, {2.0, 0.3, 0.5}}});
    // Bimodal monodisperse mixtures: size ratio R, volume share w of the large.
    for (double R : {2.0, 10.0, 100.0, 1000.0})
        for (double w : {0.1, 0.5, 0.9}) {
            std::snprintf(buf, sizeof buf, "bimono_R%g_w%g", R, w);
            out.push_back({buf, {{1.0, 0.0, 1.0 - w}, {R, 0.0, w}}});
        }
    // Wider mixtures.
    out.push_back({"mix_s1_s0.5_R10", {{1.0, 1.0, 0.5}, {10.0, 0.5, 0.5}}});
    out.push_back({"mix_s2_mono100_w0.3", {{1.0, 2.0, 0.7}, {100.0, 0.0, 0.3}}});
    out.push_back({"trimono_1_10_100", {{1.0, 0.0, 1.0}, {10.0, 0.0, 1.0}, {100.0, 0.0, 1.0}}});
    return out;
}

}  // namespace rcconv
