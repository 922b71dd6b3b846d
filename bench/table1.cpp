// bench/table1: the paper's Table 1 (Farr 2013) beside this library's values
// and timings. Usage: table1 [repeats >= 5, default 7]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_util.hpp"
#include "rcpack.h"

int main(int argc, char** argv) {
    int repeats = argc > 1 ? std::atoi(argv[1]) : 7;
    if (repeats < 5) repeats = 5;
    struct Row {
        double sigma;
        long n;
        double phi_paper, ms_paper;
    };
    const Row rows[] = {{0.0, 16000, 0.643485, 40},   {0.5, 16000, 0.707259, 479},
                        {1.0, 16000, 0.801339, 507},  {0.0, 64000, 0.643485, 331},
                        {0.5, 64000, 0.707262, 2151}, {1.0, 64000, 0.801368, 2644}};
    std::printf("Table 1 of Farr (2013): single lognormal, d43 = 1, f = %.4f\n", RCPACK_GAP_FRACTION);
    std::printf("paper times: 3.2 GHz Pentium; ours: rcp_phi, median of %d runs on this machine\n\n", repeats);
    std::printf("%5s %7s %10s %14s %10s %10s %10s %8s\n", "sigma", "N", "phi paper", "phi ours",
                "ours-paper", "ms paper", "ms ours", "speedup");
    int status = 0;
    for (const Row& r : rows) {
        rcp_dist* d = nullptr;
        if (rcp_dist_create(&d) || rcp_dist_add_lognormal(d, 1.0, r.sigma, 1.0)) return 1;
        double phi = 0;
        std::vector<double> ms;
        for (int k = 0; k < repeats; ++k) {
            ms.push_back(time_ms([&] { status |= rcp_phi(d, r.n, &phi); }));
        }
        rcp_dist_destroy(d);
        const double t = median(ms);
        std::printf("%5.1f %7ld %10.6f %14.12f %10.2e %10.0f %10.3f %8.0fx\n", r.sigma, r.n, r.phi_paper, phi,
                    phi - r.phi_paper, r.ms_paper, t, r.ms_paper / t);
    }
    if (status) std::printf("error: %s\n", rcp_strerror(status));
    return status ? 1 : 0;
}
