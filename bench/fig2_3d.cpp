// SPDX-License-Identifier: MIT
// bench/fig2_3d: the rod-packing estimate against packings in 3-D for single
// lognormals (the paper's Fig. 2 with the 3-D packer beside it), through
// the public C API. For sigma = 0, 0.1, ..., 0.6 (lognormal width by
// volume, d43 = 1): K packings (rcp_pack3d_many, seeds 1..K, the default
// protocol of docs/pack3d.md; phi_init 0.2 for sigma = 0 as Table 2 row
// 1, 0.15 otherwise as row 2) beside phi_RP of the same distribution
// (rcp_phi_converged, tol 1e-4). N = 1024, or where the box cannot hold
// the largest sphere at that N (sigma 0.6) the n_min of rcp_spheres
// (printed).
//
// Usage: fig2_3d [--packings K (3)] [-j THREADS (1)] [--n N (1024)] [--out PREFIX (fig2_3d)]
//                [--no-plot | --replot]
//
// Writes PREFIX.csv (one row per sigma), PREFIX_rp.csv (phi_RP over sigma
// in [0, 0.6], 61 points) and, with gnuplot, PREFIX.png: the phi_RP curve,
// the 3-D points with error bars (sd of the K packings) and the paper's
// KTS points of Table 2 rows 1 and 2 (sigma 0, N = 1024; sigma 0.3,
// N = 2048). --replot: draw the CSVs again, nothing computed. Exit
// status 1 if a call fails or a packing stops without jamming.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "rcpack.h"

namespace {

bool check(int status, const char* what) {
    if (status == RCP_SUCCESS) return true;
    std::printf("%s failed: %s\n", what, rcp_strerror(status));
    return false;
}

// phi_RP of a single lognormal (d43 = 1), or NaN on failure.
double phi_rp(double sigma, double* err) {
    rcp_dist* d = nullptr;
    double phi = NAN;
    *err = NAN;
    std::int64_t used = 0;
    if (check(rcp_dist_create(&d), "rcp_dist_create")) {
        if (!check(rcp_dist_add_lognormal(d, 1.0, sigma, 1.0), "rcp_dist_add_lognormal") ||
            !check(rcp_phi_converged(d, 1e-4, RCPACK_N_AUTO, &phi, err, &used), "rcp_phi_converged"))
            phi = NAN;
        rcp_dist_destroy(d);
    }
    return phi;
}

void plot(const std::string& prefix) {
    const std::string gpf = prefix + ".gp";
    FILE* g = std::fopen(gpf.c_str(), "w");
    if (!g) return;
    std::fprintf(g,
                 "set datafile separator ','\n"
                 "set terminal pngcairo size 720,540\n"
                 "set output '%s.png'\n"
                 "set xlabel 'sigma (lognormal width by volume)'; set ylabel 'phi'\n"
                 "set xrange [-0.02:0.62]; set key top left\n"
                 "set title 'Single lognormals: rod-packing estimate against 3-D packings'\n"
                 "$kts << EOD\n0,0.6426,0.0005\n0.3,0.6671,0.0006\nEOD\n"
                 "plot '%s_rp.csv' using 1:2 skip 1 with lines lw 2 lc 'black' title 'phi_{RP} (rod packing)', "
                 "'%s.csv' using 1:3:4 skip 1 with yerrorbars pt 7 ps 1 lc 'red' title '3-D packings (this library)', "
                 "$kts using 1:2:3 with yerrorbars pt 6 ps 1.6 lw 1.5 lc 'blue' title 'paper, KTS (Table 2 rows 1-2)'\n",
                 prefix.c_str(), prefix.c_str(), prefix.c_str());
    std::fclose(g);
    const std::string gp = "gnuplot " + gpf + " 2>&1 && rm -f " + gpf;
    if (std::system(gp.c_str()) != 0) std::printf("gnuplot failed or missing: no %s.png\n", prefix.c_str());
    else std::printf("wrote %s.png\n", prefix.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    std::string prefix = "fig2_3d";
    int packings = 3, threads = 1;
    std::int64_t n_wanted = 1024;
    bool draw = true, replot = false;
    for (int a = 1; a < argc; ++a) {
        const bool more = a + 1 < argc;
        if (!std::strcmp(argv[a], "--packings") && more) packings = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "-j") && more) threads = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "--n") && more) n_wanted = std::atoll(argv[++a]);
        else if (!std::strcmp(argv[a], "--out") && more) prefix = argv[++a];
        else if (!std::strcmp(argv[a], "--no-plot")) draw = false;
        else if (!std::strcmp(argv[a], "--replot")) replot = true;
        else {
            std::printf("usage: fig2_3d [--packings K] [-j THREADS] [--n N] [--out PREFIX] [--no-plot | --replot]\n");
            return 2;
        }
    }
    if (replot) {
        plot(prefix);
        return 0;
    }
    if (packings < 1 || threads < 1 || n_wanted < 2) {
        std::printf("--packings and -j must be at least 1, --n at least 2\n");
        return 2;
    }
    rcp_pack3d_options def{};
    def.struct_size = sizeof def;
    if (!check(rcp_pack3d_defaults(&def), "rcp_pack3d_defaults")) return 1;
    bool failed = false;

    const std::string rp_path = prefix + "_rp.csv", csv_path = prefix + ".csv";
    FILE* rp = std::fopen(rp_path.c_str(), "w");
    FILE* csv = std::fopen(csv_path.c_str(), "w");
    if (!rp || !csv) {
        std::printf("cannot write %s or %s\n", rp_path.c_str(), csv_path.c_str());
        return 1;
    }
    std::fprintf(rp, "sigma,phi_rp,phi_rp_err\n");
    for (int k = 0; k <= 60; ++k) {
        const double s = 0.01 * k;
        double err;
        const double phi = phi_rp(s, &err);
        if (std::isnan(phi)) failed = true;
        std::fprintf(rp, "%.2f,%.6f,%.2e\n", s, phi, err);
    }
    std::fclose(rp);

    std::fprintf(csv, "sigma,n,phi_3d,phi_3d_sd,phi_init,growth_rate,packings,phi_rp,phi_rp_err,difference,contacts,"
                      "pressure_min,jammed,seconds\n");
    std::printf("Single lognormals (d43 = 1), %d packings each (seeds %llu..), Gamma %g, %d thread(s)\n", packings,
                static_cast<unsigned long long>(def.seed), def.growth_rate, threads);
    std::printf("sigma     N  phi_init  phi_3D (sd)        phi_RP    RP - 3D    Z      p_min     s/packing\n");
    for (int k = 0; k <= 6; ++k) {
        const double sigma = 0.1 * k;
        rcp_dist* d = nullptr;
        if (!check(rcp_dist_create(&d), "rcp_dist_create")) return 1;
        bool ok = check(rcp_dist_add_lognormal(d, 1.0, sigma, 1.0), "rcp_dist_add_lognormal");
        std::int64_t n_min = 0, warnings = 0;
        // The smallest N the box allows (rcp_spheres reports it whether or not n is enough).
        const int st = ok ? rcp_spheres(d, n_wanted, nullptr, nullptr, &warnings, &n_min) : RCP_SUCCESS;
        if (ok && st != RCP_SUCCESS && st != RCP_EN_RANGE) ok = check(st, "rcp_spheres");
        rcp_pack3d_options o = def;
        o.spheres = n_wanted > n_min ? n_wanted : n_min;
        o.phi_init = k == 0 ? 0.2 : 0.15;
        std::vector<rcp_pack3d_result> res(static_cast<std::size_t>(packings));
        for (rcp_pack3d_result& r : res) r.struct_size = sizeof r;
        const int st3 = ok ? rcp_pack3d_many(d, &o, packings, threads, res.data(), nullptr, nullptr) : RCP_SUCCESS;
        ok = ok && check(st3, "rcp_pack3d_many");
        rcp_dist_destroy(d);
        double err = NAN;
        const double rp_phi = phi_rp(sigma, &err);
        if (!ok || std::isnan(rp_phi)) {
            failed = true;
            continue;
        }
        double m = 0.0, sd = 0.0, z = 0.0, p_min = INFINITY, seconds = 0.0;
        bool jammed = true;
        for (const rcp_pack3d_result& r : res) {
            m += r.phi / packings;
            z += r.contacts / packings;
            seconds += r.seconds / packings;
            p_min = std::min(p_min, r.reduced_pressure);
            jammed = jammed && r.jammed;
        }
        for (const rcp_pack3d_result& r : res) sd += (r.phi - m) * (r.phi - m);
        sd = packings > 1 ? std::sqrt(sd / (packings - 1)) : 0.0;
        std::printf("%.1f  %5lld  %.2f      %.4f (%.4f)    %.4f   %+.4f   %.3f  %.2e  %.1f%s\n", sigma,
                    static_cast<long long>(o.spheres), o.phi_init, m, sd, rp_phi, rp_phi - m, z, p_min, seconds,
                    jammed ? "" : "  NOT JAMMED");
        std::fprintf(csv, "%.1f,%lld,%.6f,%.6f,%.2f,%g,%d,%.6f,%.2e,%.6f,%.4f,%.4e,%d,%.3f\n", sigma,
                     static_cast<long long>(o.spheres), m, sd, o.phi_init, o.growth_rate, packings, rp_phi, err,
                     rp_phi - m, z, p_min, jammed ? 1 : 0, seconds);
        if (!jammed) failed = true;
    }
    std::fclose(csv);
    std::printf("wrote %s and %s\n", csv_path.c_str(), rp_path.c_str());
    if (draw) plot(prefix);
    return failed ? 1 : 0;
}
