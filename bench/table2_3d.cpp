// SPDX-License-Identifier: MIT
// bench/table2_3d: the paper's Table 2 (Farr 2013, section 3.1) through the
// public C API: for each of its six distributions, k packings in 3-D
// (rcp_pack3d_many, seeds 1..k, the default protocol of docs/pack3d.md)
// against the paper's KTS packing fraction, and the rod-packing estimate
// phi_RP of the same distribution (rcp_phi_converged, tol 1e-4).
//
// Usage: table2_3d [--rows 123456] [--packings K (3)] [-j THREADS (1)]
//                  [--gamma G[,G...] (the default)] [--out PREFIX (table2_3d)]
//                  [--max-difference X]
//
// The distributions (rcp_dist_add_lognormal: d43 and the lognormal width
// sigma by volume; a monodisperse component is sigma = 0): rows 3-6 mix a
// component a (d43 = 1) and b (d43 = 2, R = 2) with half of the volume
// each. rcp_spheres gives the N diameters by deterministic number
// quantiles. Prints the table (phi_3D mean +- sd of the K packings, the
// difference to the paper's, phi_RP, the mean contact number Z of the
// non-rattlers averaged over the K and the smallest, the smallest reduced
// pressure p of the K, wall seconds per packing) and writes PREFIX.csv
// (one row per row and Gamma)
// and PREFIX_packings.csv (one row per packing). With several Gammas
// (--gamma 0.005,0.01,0.02) the table is printed for each, to see how the
// rows move with the growth rate. Exit status 1 if a call fails, a
// packing stops without jamming, or (--max-difference X) a row's phi_3D is
// further than X from the paper's phi_KTS: CTest pack3d_table2_long runs
// all six rows at the default with X = 0.003.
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

struct Component {
    double d43, sigma, volume;
};

struct Row {
    int number;
    std::int64_t n;
    std::vector<Component> parts;
    double phi_init;
    double kts, kts_sd;  // the paper's Table 2
};

// Table 2 of the paper: N_s, components, phi_init, phi_KTS mean +- sd of three repeats.
const std::vector<Row>& table2() {
    static const std::vector<Row> rows = {
        {1, 1024, {{1.0, 0.0, 1.0}}, 0.2, 0.6426, 0.0005},
        {2, 2048, {{1.0, 0.3, 1.0}}, 0.15, 0.6671, 0.0006},
        {3, 2048, {{1.0, 0.0, 0.5}, {2.0, 0.0, 0.5}}, 0.15, 0.6736, 0.0007},
        {4, 2048, {{1.0, 0.3, 0.5}, {2.0, 0.0, 0.5}}, 0.15, 0.6939, 0.0011},
        {5, 2048, {{1.0, 0.0, 0.5}, {2.0, 0.3, 0.5}}, 0.15, 0.6724, 0.0005},
        {6, 2048, {{1.0, 0.3, 0.5}, {2.0, 0.3, 0.5}}, 0.15, 0.6931, 0.0002},
    };
    return rows;
}

void mean_sd(const std::vector<double>& x, double& m, double& sd) {
    m = 0.0;
    for (const double v : x) m += v;
    m /= static_cast<double>(x.size());
    sd = 0.0;
    for (const double v : x) sd += (v - m) * (v - m);
    sd = x.size() > 1 ? std::sqrt(sd / static_cast<double>(x.size() - 1)) : 0.0;
}

bool check(int status, const char* what) {
    if (status == RCP_SUCCESS) return true;
    std::printf("%s failed: %s\n", what, rcp_strerror(status));
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    std::string rows_wanted = "123456", prefix = "table2_3d", gammas;
    int packings = 3, threads = 1;
    double max_difference = INFINITY;
    for (int a = 1; a < argc; ++a) {
        const bool more = a + 1 < argc;
        if (!std::strcmp(argv[a], "--rows") && more) rows_wanted = argv[++a];
        else if (!std::strcmp(argv[a], "--packings") && more) packings = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "-j") && more) threads = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "--gamma") && more) gammas = argv[++a];
        else if (!std::strcmp(argv[a], "--out") && more) prefix = argv[++a];
        else if (!std::strcmp(argv[a], "--max-difference") && more) max_difference = std::atof(argv[++a]);
        else {
            std::printf("usage: table2_3d [--rows 123456] [--packings K] [-j THREADS] [--gamma G[,G...]] "
                        "[--out PREFIX] [--max-difference X]\n");
            return 2;
        }
    }
    if (packings < 1 || threads < 1) {
        std::printf("--packings and -j must be at least 1\n");
        return 2;
    }
    rcp_pack3d_options def{};
    def.struct_size = sizeof def;
    if (!check(rcp_pack3d_defaults(&def), "rcp_pack3d_defaults")) return 1;
    std::vector<double> rates;
    for (std::size_t at = 0; at < gammas.size();) {
        const std::size_t comma = gammas.find(',', at);
        const std::string g = gammas.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
        rates.push_back(std::atof(g.c_str()));
        if (comma == std::string::npos) break;
        at = comma + 1;
    }
    if (rates.empty()) rates.push_back(def.growth_rate);

    const std::string csv_path = prefix + ".csv", packings_path = prefix + "_packings.csv";
    FILE* csv = std::fopen(csv_path.c_str(), "w");
    FILE* per = std::fopen(packings_path.c_str(), "w");
    if (!csv || !per) {
        std::printf("cannot write %s or %s\n", csv_path.c_str(), packings_path.c_str());
        return 1;
    }
    std::fprintf(csv, "row,n,phi_init,growth_rate,packings,phi_3d,phi_3d_sd,phi_kts,phi_kts_sd,difference,phi_rp,"
                      "phi_rp_err,contacts,contacts_min,pressure_min,jammed,seconds\n");
    std::fprintf(per, "row,n,growth_rate,seed,phi,reduced_pressure,stop,contacts,rattlers,q6,max_overlap,"
                      "collisions,seconds\n");
    std::printf("Table 2 in 3-D: %d packings per row (seeds %llu..), phi_init as the paper, pressure stop %.0e, "
                "%d thread(s)\n",
                packings, static_cast<unsigned long long>(def.seed), def.pressure_max, threads);
    bool failed = false;
    for (const double gamma : rates) {
        std::printf("\nGamma = %g\n", gamma);
        std::printf("row     N  phi_3D (sd)        phi_KTS (sd)       3D - KTS  phi_RP    RP - 3D    Z (min)        p_min     "
                    "s/packing\n");
        for (const Row& row : table2()) {
            if (rows_wanted.find(static_cast<char>('0' + row.number)) == std::string::npos) continue;
            rcp_dist* d = nullptr;
            if (!check(rcp_dist_create(&d), "rcp_dist_create")) return 1;
            bool ok = true;
            for (const Component& c : row.parts)
                ok = ok && check(rcp_dist_add_lognormal(d, c.d43, c.sigma, c.volume), "rcp_dist_add_lognormal");
            double phi_rp = NAN, rp_err = NAN;
            std::int64_t n_used = 0;
            ok = ok && check(rcp_phi_converged(d, 1e-4, RCPACK_N_AUTO, &phi_rp, &rp_err, &n_used), "rcp_phi_converged");
            rcp_pack3d_options o = def;
            o.spheres = row.n;
            o.phi_init = row.phi_init;
            o.growth_rate = gamma;
            std::vector<rcp_pack3d_result> res(static_cast<std::size_t>(packings));
            for (rcp_pack3d_result& r : res) r.struct_size = sizeof r;
            ok = ok && check(rcp_pack3d_many(d, &o, packings, threads, res.data(), nullptr, nullptr), "rcp_pack3d_many");
            rcp_dist_destroy(d);
            if (!ok) {
                failed = true;
                continue;
            }
            std::vector<double> phi, z;
            double p_min = INFINITY, z_min = INFINITY, seconds = 0.0;
            bool jammed = true;
            for (const rcp_pack3d_result& r : res) {
                phi.push_back(r.phi);
                z.push_back(r.contacts);
                z_min = std::min(z_min, r.contacts);
                p_min = std::min(p_min, r.reduced_pressure);
                seconds += r.seconds;
                jammed = jammed && r.jammed;
                std::fprintf(per, "%d,%lld,%g,%llu,%.6f,%.4e,%d,%.4f,%lld,%.4f,%.2e,%lld,%.3f\n", row.number,
                             static_cast<long long>(row.n), gamma, static_cast<unsigned long long>(r.seed), r.phi,
                             r.reduced_pressure, r.stop, r.contacts, static_cast<long long>(r.rattlers), r.q6,
                             r.max_overlap, static_cast<long long>(r.collisions + r.collisions_init), r.seconds);
            }
            double m, sd, zm, zsd;
            mean_sd(phi, m, sd);
            mean_sd(z, zm, zsd);
            seconds /= packings;
            std::printf("%3d %5lld  %.4f (%.4f)    %.4f (%.4f)    %+.4f   %.4f   %+.4f   %.3f (%.3f)  %.2e  %.1f%s\n",
                        row.number, static_cast<long long>(row.n), m, sd, row.kts, row.kts_sd, m - row.kts, phi_rp,
                        phi_rp - m, zm, z_min, p_min, seconds, jammed ? "" : "  NOT JAMMED");
            std::fprintf(csv, "%d,%lld,%g,%g,%d,%.6f,%.6f,%.4f,%.4f,%.6f,%.6f,%.2e,%.4f,%.4f,%.4e,%d,%.3f\n", row.number,
                         static_cast<long long>(row.n), row.phi_init, gamma, packings, m, sd, row.kts, row.kts_sd,
                         m - row.kts, phi_rp, rp_err, zm, z_min, p_min, jammed ? 1 : 0, seconds);
            if (!jammed) failed = true;
            if (!(std::fabs(m - row.kts) <= max_difference)) {
                std::printf("row %d: |phi_3D - phi_KTS| = %.4f above %g\n", row.number, std::fabs(m - row.kts),
                            max_difference);
                failed = true;
            }
        }
    }
    std::fclose(csv);
    std::fclose(per);
    std::printf("\nwrote %s and %s\n", csv_path.c_str(), packings_path.c_str());
    return failed ? 1 : 0;
}
