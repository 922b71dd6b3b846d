// SPDX-License-Identifier: MIT
// bench/fig5: the paper's Fig. 5. Mixtures of two lognormal populations a and
// b, phi_RP against w (the volume share of b) for R = d43_b / d43_a = 1, 2,
// 4, 8, in nine panels sigma_a, sigma_b in {0, 0.3, 0.6}.
// Usage: fig5 [N (16000)] [out_prefix (fig5)]
// Writes PREFIX.csv (sigma_a,sigma_b,R,w,phi) and, with gnuplot, PREFIX.png
// (3 x 3 panels: columns sigma_a, rows sigma_b, so that the lower left panel
// is sigma_a = 0, sigma_b = 0.6 as in the paper). Prints the rows of Table 2
// that lie on the sweep (w = 0.5, R = 2) against the paper's three digits.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "rcpack.h"

namespace {
const double kSig[] = {0.0, 0.3, 0.6};
const double kR[] = {1.0, 2.0, 4.0, 8.0};
constexpr int kW = 101;  // w = 0, 0.01, ..., 1
}  // namespace

int main(int argc, char** argv) {
    const long long n = argc > 1 ? std::atoll(argv[1]) : 16000;
    const std::string prefix = argc > 2 ? argv[2] : "fig5";
    const int total = 3 * 3 * 4 * kW;
    std::vector<double> phi(total, 0.0);
    std::vector<int> status(total, 0);
    const double ms = time_ms([&] {
#pragma omp parallel for schedule(dynamic, 4)
        for (int t = 0; t < total; ++t) {
            const int iw = t % kW, ir = (t / kW) % 4, ib = (t / kW / 4) % 3, ia = t / kW / 12;
            const double w = iw / double(kW - 1);
            rcp_dist* d = nullptr;
            int s = rcp_dist_create(&d);
            if (!s) s = rcp_dist_add_lognormal(d, 1.0, kSig[ia], 1.0 - w);
            if (!s) s = rcp_dist_add_lognormal(d, kR[ir], kSig[ib], w);
            if (!s) s = rcp_phi(d, n, &phi[t]);
            status[t] = s;
            rcp_dist_destroy(d);
        }
    });
    FILE* csv = std::fopen((prefix + ".csv").c_str(), "w");
    if (!csv) return 1;
    std::fprintf(csv, "sigma_a,sigma_b,R,w,phi\n");
    int failures = 0;
    for (int t = 0; t < total; ++t) {
        const int iw = t % kW, ir = (t / kW) % 4, ib = (t / kW / 4) % 3, ia = t / kW / 12;
        if (status[t]) ++failures;
        std::fprintf(csv, "%.1f,%.1f,%g,%.2f,%.9f\n", kSig[ia], kSig[ib], kR[ir], iw / double(kW - 1), phi[t]);
    }
    std::fclose(csv);
    std::printf("fig5: %d phi_RP values at N = %lld in %.1f s, %d failures\n", total, n, ms / 1000.0, failures);
    // Table 2, rows on this sweep (R = 2, w = 0.5).
    const struct {
        int ia, ib;
        double paper;
    } rows[] = {{0, 0, 0.676}, {1, 0, 0.702}, {0, 1, 0.674}, {1, 1, 0.699}};
    std::printf("Table 2 (R = 2, w = 0.5): sigma_a sigma_b  paper  ours\n");
    for (const auto& r : rows) {
        const int t = ((r.ia * 3 + r.ib) * 4 + 1) * kW + 50;
        std::printf("                          %4.1f    %4.1f   %.3f  %.5f\n", kSig[r.ia], kSig[r.ib], r.paper, phi[t]);
    }
    const std::string gpf = prefix + ".gp";
    FILE* g = std::fopen(gpf.c_str(), "w");
    if (!g) return 1;
    std::fprintf(g, "set terminal pngcairo size 1050,900 font ',9'\nset output '%s.png'\n"
                    "set datafile separator ','\nset multiplot layout 3,3 title "
                    "'Fig. 5: phi_{RP} of two lognormals a, b against w (volume share of b), N = %lld'\n"
                    "set xrange [0:1]; set yrange [0.6:0.9]; set key top left font ',8'\n",
                 prefix.c_str(), n);
    for (int ib = 0; ib < 3; ++ib)
        for (int ia = 0; ia < 3; ++ia) {
            std::fprintf(g, "set title 'sigma_a = %.1f, sigma_b = %.1f'\nset xlabel 'w'; set ylabel 'phi_{RP}'\n",
                         kSig[ia], kSig[ib]);
            std::fprintf(g, "plot ");
            const char* styles[] = {"lw 3 dt 1", "lw 1.5 dt 2", "lw 1.5 dt 4", "lw 1 dt 1"};
            for (int ir = 0; ir < 4; ++ir)
                std::fprintf(g, "%s'%s.csv' using ($1==%.1f && $2==%.1f && $3==%g ? $4 : 1/0):5 with lines %s lc 'black' title 'R = %g'",
                             ir ? ", " : "", prefix.c_str(), kSig[ia], kSig[ib], kR[ir], styles[ir], kR[ir]);
            std::fprintf(g, "\n");
        }
    std::fprintf(g, "unset multiplot\n");
    std::fclose(g);
    if (std::system(("gnuplot " + gpf + " 2>&1").c_str()) != 0) std::printf("gnuplot failed or missing\n");
    return failures ? 1 : 0;
}
