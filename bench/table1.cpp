// SPDX-License-Identifier: MIT
// bench/table1: the paper's Table 1 (Farr 2013) beside this library's values
// and timings, and the paper's method (bench/paper_method.cpp) measured here,
// side by side in this process. Usage: table1 [repeats >= 7]
//
// Times are thread CPU times (robust to other load on the machine), medians
// over `repeats` alternating runs (ours, paper method, ours, ...). For N >= 1e6 the paper method takes seconds per run, so it is
// run once at N = 1e6 and not at all at N = 1e7.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_util.hpp"
#include "paper_method.hpp"
#include "rcpack.h"

int main(int argc, char** argv) {
    int repeats = argc > 1 ? std::atoi(argv[1]) : 7;
    if (repeats < 7) repeats = 7;
    struct Row {
        double sigma;
        long n;
        double phi_paper, ms_paper;  // <= 0: not in the paper
    };
    const Row rows[] = {{0.0, 16000, 0.643485, 40},   {0.5, 16000, 0.707259, 479},
                        {1.0, 16000, 0.801339, 507},  {0.0, 64000, 0.643485, 331},
                        {0.5, 64000, 0.707262, 2151}, {1.0, 64000, 0.801368, 2644},
                        {0.0, 1000000, 0, 0},         {0.5, 1000000, 0, 0},
                        {1.0, 1000000, 0, 0},         {0.0, 10000000, 0, 0},
                        {0.5, 10000000, 0, 0},        {1.0, 10000000, 0, 0},
                        {1.0, 16000000, 0, 0}};
    std::printf("Table 1 of Farr (2013): single lognormal, d43 = 1, f = %.4f\n", RCPACK_GAP_FRACTION);
    std::printf("paper: 3.2 GHz Pentium (as printed). ours: rcp_phi. method: the paper's method\n");
    std::printf("(Eq. 26, bisection, binary heap; bench/paper_method.cpp) run here, side by side.\n");
    std::printf("ms: thread CPU time, median of %d alternating runs (method: 1 run at N = 1e6, none at 1e7)\n\n",
                repeats);
    std::printf("%5s %8s %9s %14s %10s %9s %9s %10s %9s %9s\n", "sigma", "N", "phi paper", "phi ours",
                "ours-paper", "ms paper", "ms ours", "ms method", "paper/us", "method/us");
    int status = 0;
    for (const Row& r : rows) {
        rcp_dist* d = nullptr;
        if (rcp_dist_create(&d) || rcp_dist_add_lognormal(d, 1.0, r.sigma, 1.0)) return 1;
        double phi = 0, phi_method = 0;
        const int method_runs = r.n >= 10000000 ? 0 : r.n >= 1000000 ? 1 : repeats;
        std::vector<double> ours, method;
        for (int k = 0; k < repeats; ++k) {
            ours.push_back(cpu_ms([&] { status |= rcp_phi(d, r.n, &phi); }));
            if (k < method_runs)
                method.push_back(cpu_ms([&] { phi_method = paper::phi(1.0, r.sigma, r.n, RCPACK_GAP_FRACTION); }));
        }
        rcp_dist_destroy(d);
        const double t = median(ours);
        char paper_phi[32] = "-", diff[32] = "-", paper_ms[32] = "-", ratio_paper[32] = "-";
        char method_ms[32] = "-", ratio_method[32] = "-";
        if (r.ms_paper > 0) {
            std::snprintf(paper_phi, sizeof paper_phi, "%.6f", r.phi_paper);
            std::snprintf(diff, sizeof diff, "%.2e", phi - r.phi_paper);
            std::snprintf(paper_ms, sizeof paper_ms, "%.0f", r.ms_paper);
            std::snprintf(ratio_paper, sizeof ratio_paper, "%.0fx", r.ms_paper / t);
        }
        if (!method.empty()) {
            const double tm = median(method);
            std::snprintf(method_ms, sizeof method_ms, "%.1f", tm);
            std::snprintf(ratio_method, sizeof ratio_method, "%.0fx", tm / t);
            if (std::fabs(phi_method - phi) > 1e-9) {
                std::printf("warning: paper method phi %.12f differs from ours\n", phi_method);
            }
        }
        std::printf("%5.1f %8ld %9s %14.12f %10s %9s %9.3f %10s %9s %9s\n", r.sigma, r.n, paper_phi, phi, diff,
                    paper_ms, t, method_ms, ratio_paper, ratio_method);
    }
    if (status) std::printf("error: %s\n", rcp_strerror(status));
    return status ? 1 : 0;
}
