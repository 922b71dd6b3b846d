// SPDX-License-Identifier: MIT
// bench/practical: the practical problem the paper names. Particles may
// have any diameter between dmin and dmax; with K log-spaced monodisperse
// sizes d_j = dmin (dmax/dmin)^(j/(K-1)), the shares that maximise phi_RP
// (rcp_optimize_shares). How the optimum grows with K and with dmax/dmin.
// Usage: practical [N (16000)] [out_prefix (practical)]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "rcpack.h"

int main(int argc, char** argv) {
    const long long n = argc > 1 ? std::atoll(argv[1]) : 16000;
    const std::string prefix = argc > 2 ? argv[2] : "practical";
    const double ratios[] = {2, 4, 10, 30, 100};
    const int ks[] = {1, 2, 3, 4, 5, 6, 8};
    const int nr = 5, nk = 7;
    struct Res {
        double phi, size, ms;
        long long evals;
        int status;
        std::vector<double> x;
    };
    std::vector<Res> res(nr * nk);
    const double ms = time_ms([&] {
#pragma omp parallel for schedule(dynamic, 1)
        for (int t = nr * nk - 1; t >= 0; --t) {  // largest K first: better balance
            const int ir = t / nk, ik = t % nk, k = ks[ik];
            std::vector<double> d(k);
            for (int j = 0; j < k; ++j) d[j] = k == 1 ? ratios[ir] : std::pow(ratios[ir], double(j) / (k - 1));
            Res& r = res[t];
            r.x.assign(k, 0.0);
            std::int64_t ev = 0;
            r.ms = time_ms([&] {
                r.status = rcp_optimize_shares(k, d.data(), nullptr, nullptr, nullptr, n, r.x.data(), &r.phi, &ev, &r.size);
            });
            r.evals = ev;
        }
    });
    FILE* csv = std::fopen((prefix + ".csv").c_str(), "w");
    if (!csv) return 1;
    std::fprintf(csv, "dmax_over_dmin,K,phi_max,evaluations,ms,shares_small_to_large\n");
    int failures = 0;
    std::printf("max phi_RP (N = %lld) with K log-spaced sizes in [dmin, dmax]\n%10s", n, "dmax/dmin");
    for (int k : ks) std::printf("     K = %d", k);
    std::printf("\n");
    for (int ir = 0; ir < nr; ++ir) {
        std::printf("%10g", ratios[ir]);
        for (int ik = 0; ik < nk; ++ik) {
            const Res& r = res[ir * nk + ik];
            if (r.status) {
                ++failures;
                std::printf(" %9s", rcp_strerror(r.status));
                continue;
            }
            std::printf(" %9.5f", r.phi);
            std::fprintf(csv, "%g,%d,%.10f,%lld,%.1f,", ratios[ir], ks[ik], r.phi, r.evals, r.ms);
            for (std::size_t j = 0; j < r.x.size(); ++j) std::fprintf(csv, "%s%.5f", j ? " " : "", r.x[j]);
            std::fprintf(csv, "\n");
        }
        std::printf("\n");
    }
    std::printf("evaluations (ms) per optimization:\n");
    for (int ir = 0; ir < nr; ++ir) {
        std::printf("%10g", ratios[ir]);
        for (int ik = 0; ik < nk; ++ik)
            std::printf(" %5lld (%4.0f)", res[ir * nk + ik].evals, res[ir * nk + ik].ms);
        std::printf("\n");
    }
    std::printf("shares at dmax/dmin = 100 (small to large):\n");
    for (int ik = 0; ik < nk; ++ik) {
        std::printf("  K = %d:", ks[ik]);
        for (double v : res[4 * nk + ik].x) std::printf(" %.4f", v);
        std::printf("\n");
    }
    std::fclose(csv);
    std::printf("practical: %d optimizations in %.1f s\n", nr * nk, ms / 1000.0);
    const std::string gpf = prefix + ".gp";
    FILE* g = std::fopen(gpf.c_str(), "w");
    if (!g) return 1;
    std::fprintf(g,
                 "set terminal pngcairo size 700,480 font ',10'\nset output '%s.png'\nset datafile separator ','\n"
                 "set title 'Largest phi_{RP} with K log-spaced sizes in [d_{min}, d_{max}] (N = %lld)'\n"
                 "set xlabel 'K (number of sizes)'; set ylabel 'max phi_{RP}'; set key bottom right\n"
                 "plot for [r in '2 4 10 30 100'] '%s.csv' every ::1 using ($1 == r ? $2 : 1/0):3 "
                 "with linespoints pt 7 title 'd_{max}/d_{min} = '.r\n",
                 prefix.c_str(), n, prefix.c_str());
    std::fclose(g);
    if (std::system(("gnuplot " + gpf + " 2>&1").c_str()) != 0) std::printf("gnuplot failed or missing\n");
    return failures ? 1 : 0;
}
