// SPDX-License-Identifier: MIT
// bench/fig1_2: the paper's Fig. 1 and Fig. 2, and Table 2 against 3-D.
//   Fig. 1: phi_RP(sigma) of a single lognormal, sigma in [0, 3], N = 64,000,
//           with the paper's fit Eq. 27 and the residual phi_RP - Eq. 27;
//   Fig. 2: phi_RP(sigma) at N = 16,000 with the hard-sphere (KTS) values
//           of Table 2 that are single lognormals (sigma = 0, 0.3);
//   Table 2: all six rows, KTS (3-D simulation, as published) beside the
//           paper's RP and ours: the model's error against 3-D simulation.
// Usage: fig1_2 [out_prefix (fig1_2)]  -> PREFIX.csv, PREFIX_table2.csv, PREFIX.png
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "rcpack.h"

namespace {

// Eq. 27 of the paper, as printed.
double eq27(double s) {
    const double pi = 3.14159265358979323846;
    return 1.0 - 0.57 * std::exp(-s) + 0.2135 * std::exp(-0.57 * s / 0.2135) +
           0.0019 * (std::cos(2.0 * pi * (1.0 - std::exp(-0.75 * std::pow(s, 0.7) - 0.025 * std::pow(s, 4)))) - 1.0);
}

int phi_mix(double sa, double sb, double R, double w, long long n, double& phi) {
    rcp_dist* d = nullptr;
    int s = rcp_dist_create(&d);
    if (!s) s = rcp_dist_add_lognormal(d, 1.0, sa, 1.0 - w);
    if (!s && w > 0.0) s = rcp_dist_add_lognormal(d, R, sb, w);
    if (!s) s = rcp_phi(d, n, &phi);
    rcp_dist_destroy(d);
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string prefix = argc > 1 ? argv[1] : "fig1_2";
    const int m = 61;  // sigma = 0, 0.05, ..., 3
    std::vector<double> p64(m), p16(m);
    std::vector<int> st(2 * m, 0);
    const double ms = time_ms([&] {
#pragma omp parallel for schedule(dynamic, 1)
        for (int t = 0; t < 2 * m; ++t) {
            const double s = 0.05 * (t % m);
            st[t] = t < m ? phi_mix(s, 0, 1, 0, 64000, p64[t % m]) : phi_mix(s, 0, 1, 0, 16000, p16[t % m]);
        }
    });
    int failures = 0;
    for (int v : st) failures += v != 0;
    FILE* csv = std::fopen((prefix + ".csv").c_str(), "w");
    if (!csv) return 1;
    std::fprintf(csv, "sigma,phi_N64000,phi_N16000,eq27,residual_N64000\n");
    double max_res = 0.0, at = 0.0;
    for (int i = 0; i < m; ++i) {
        const double s = 0.05 * i, r = p64[i] - eq27(s);
        if (std::fabs(r) > std::fabs(max_res)) max_res = r, at = s;
        std::fprintf(csv, "%.2f,%.12f,%.12f,%.12f,%.3e\n", s, p64[i], p16[i], eq27(s), r);
    }
    std::fclose(csv);
    std::printf("fig1_2: %d phi_RP values in %.1f s; largest |phi_RP(N = 64000) - Eq. 27| = %.2e at sigma = %.2f\n",
                2 * m, ms / 1000.0, std::fabs(max_res), at);

    // Table 2 as published (KTS mean +- sd of three repeats; RP three digits).
    const struct {
        int ns;
        double R, sa, sb, w, kts, kts_err, rp_paper;
    } rows[] = {{1024, 1, 0.0, 0.0, 0.0, 0.6426, 0.0005, 0.643}, {2048, 1, 0.3, 0.0, 0.0, 0.6671, 0.0006, 0.671},
                {2048, 2, 0.0, 0.0, 0.5, 0.6736, 0.0007, 0.676}, {2048, 2, 0.3, 0.0, 0.5, 0.6939, 0.0011, 0.702},
                {2048, 2, 0.0, 0.3, 0.5, 0.6724, 0.0005, 0.674}, {2048, 2, 0.3, 0.3, 0.5, 0.6931, 0.0002, 0.699}};
    FILE* t2 = std::fopen((prefix + "_table2.csv").c_str(), "w");
    if (!t2) return 1;
    std::fprintf(t2, "Ns,R,sigma_a,sigma_b,w,phi_KTS,phi_KTS_sd,phi_RP_paper,phi_RP_ours,ours_minus_KTS\n");
    std::printf("Table 2: Ns    R  s_a  s_b    w   phi_KTS (3-D)    RP paper  RP ours   ours-KTS  (in KTS sd)\n");
    for (const auto& r : rows) {
        double phi = 0.0;
        failures += phi_mix(r.sa, r.sb, r.R, r.w, 16000, phi) != 0;
        std::printf("       %4d %4.0f %4.1f %4.1f %4.1f  %.4f +- %.4f   %.3f    %.5f  %+.4f   (%+.1f)\n", r.ns, r.R, r.sa,
                    r.sb, r.w, r.kts, r.kts_err, r.rp_paper, phi, phi - r.kts, (phi - r.kts) / r.kts_err);
        std::fprintf(t2, "%d,%g,%.1f,%.1f,%.1f,%.4f,%.4f,%.3f,%.6f,%.6f\n", r.ns, r.R, r.sa, r.sb, r.w, r.kts,
                     r.kts_err, r.rp_paper, phi, phi - r.kts);
    }
    std::fclose(t2);

    const std::string gpf = prefix + ".gp";
    FILE* g = std::fopen(gpf.c_str(), "w");
    if (!g) return 1;
    std::fprintf(g,
                 "set terminal pngcairo size 1100,480 font ',10'\nset output '%s.png'\nset datafile separator ','\n"
                 "set multiplot\n"
                 "set origin 0,0; set size 0.5,1\n"
                 "set title 'Fig. 1: phi_{RP}(sigma), N = 64000, and Eq. 27'\n"
                 "set xlabel 'sigma'; set ylabel 'phi'; set key top left; set xrange [0:3]; set yrange [0.6:1]\n"
                 "plot '%s.csv' every ::1 using 1:2 with points pt 7 ps 0.6 lc 'black' title 'RP (ours)', "
                 "'' every ::1 using 1:4 with lines lc 'red' title 'Eq. 27'\n"
                 "set origin 0.23,0.12; set size 0.26,0.4; set title 'phi_{RP} - Eq. 27 (units of 10^{-4})' font ',8'; "
                 "unset xlabel; unset ylabel; set yrange [*:*]; set ytics font ',7'; set xtics font ',7'\n"
                 "plot '%s.csv' every ::1 using 1:($5*1e4) with linespoints pt 7 ps 0.3 lc 'blue' notitle, 0 lc 'gray' notitle\n"
                 "set origin 0.5,0; set size 0.5,1; set title 'Fig. 2: phi_{RP}, N = 16000, against 3-D (KTS, Table 2)' font ',10'\n"
                 "set xlabel 'sigma'; set ylabel 'phi'; set yrange [0.6:1]; set xtics font ',10'; set key bottom right; "
                 "set ytics font ',10'\n"
                 "plot '%s.csv' every ::1 using 1:3 with lines lw 2 lc 'black' title 'RP (ours)', "
                 "'%s_table2.csv' every ::1 using ($5 == 0 ? $3 : 1/0):6:7 with yerrorbars pt 8 ps 1.5 lc 'red' "
                 "title 'KTS hard spheres (Table 2)'\n"
                 "unset multiplot\n",
                 prefix.c_str(), prefix.c_str(), prefix.c_str(), prefix.c_str(), prefix.c_str());
    std::fclose(g);
    if (std::system(("gnuplot " + gpf + " 2>&1").c_str()) != 0) std::printf("gnuplot failed or missing\n");
    return failures ? 1 : 0;
}
