// SPDX-License-Identifier: MIT
// bench/error_vs_time: what each digit of phi costs.
//
//   error_vs_time [prefix (default error_vs_time)] [max N exponent of 2 over 1000 (default 14)]
//                 [repeats (default 5)] [limits csv (default: the source tree's)]
//
// 1. Targets: rcp_phi_converged on sigma = 1 to tol 1e-7, sigma = 3 to 1e-4,
//    a 50/50 bimodal monodisperse mixture of size ratio 1000 to 1e-5:
//    median time of `repeats` runs.
// 2. For sigma in {0, 0.5, 1, 2, 3} and the mixtures of the paper's Table 2:
//    phi_N for N = 1000 * 2^k (k = 0..max), |phi_N - phi_limit| and the time
//    of rcp_phi (median of `repeats`, 1 run above 4e6 rods); then
//    rcp_phi_converged for tol = 1e-3 ... 1e-9 (n_max = the ladder's top):
//    its error, error bar and time. phi_limit: tests/reference/convergence_limits.csv
//    (N up to 1.3e8 plus extrapolation). Writes <prefix>.csv and, with gnuplot,
//    <prefix>.png (log-log error against time, one line per case, the converged
//    estimates as filled points).
// 3. Eq. 27 and phi at N = 64,000 (the paper's Fig. 1 setting) against the
//    limit (rcp_phi_converged, tol 1e-6, n_max 2^23) for sigma = 0, 0.1, ..., 3:
//    <prefix>_eq27.csv and <prefix>_eq27.png.
// Timings are on a shared 2-core machine: medians, and noisy.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "rcpack.h"

namespace {

struct Comp {
    double d43, sigma, volume;
};
struct Case {
    std::string name;  // as in tests/reference/convergence_limits.csv
    std::string label;
    std::vector<Comp> comps;
};

rcp_dist* make(const std::vector<Comp>& comps) {
    rcp_dist* d = nullptr;
    if (rcp_dist_create(&d) != RCP_SUCCESS) std::exit(1);
    for (const Comp& c : comps)
        if (rcp_dist_add_lognormal(d, c.d43, c.sigma, c.volume) != RCP_SUCCESS) std::exit(1);
    return d;
}

std::map<std::string, double> load_limits(const std::string& path) {
    std::map<std::string, double> m;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::stringstream ss(line);
        std::string name, phi;
        std::getline(ss, name, ',');
        std::getline(ss, phi, ',');
        m[name] = std::strtod(phi.c_str(), nullptr);
    }
    return m;
}

struct Conv {
    int status;
    double phi, err, ms;
    int64_t n_used;
};

Conv converged(const rcp_dist* d, double tol, int64_t n_max, int repeats) {
    Conv c{0, 0, 0, 0, 0};
    std::vector<double> ms;
    for (int r = 0; r < repeats; ++r)
        ms.push_back(time_ms([&] { c.status = rcp_phi_converged(d, tol, n_max, &c.phi, &c.err, &c.n_used); }));
    c.ms = median(ms);
    return c;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string prefix = argc > 1 ? argv[1] : "error_vs_time";
    const int max_k = argc > 2 ? std::atoi(argv[2]) : 14;
    const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
    const std::string limits_path = argc > 4 ? argv[4] : RCPACK_LIMITS_CSV;
    const std::map<std::string, double> limits = load_limits(limits_path);
    if (limits.empty()) {
        std::fprintf(stderr, "no limits in %s\n", limits_path.c_str());
        return 1;
    }

    // 1. Targets.
    std::printf("Targets (median of %d runs of rcp_phi_converged, n_max = 1e9):\n", repeats);
    struct Target {
        const char* label;
        std::vector<Comp> comps;
        double tol, budget_ms;
    };
    const Target targets[] = {{"sigma = 1, tol = 1e-7", {{1, 1, 1}}, 1e-7, 1000},
                              {"sigma = 3, tol = 1e-4", {{1, 3, 1}}, 1e-4, 10000},
                              {"bimodal mono 50/50, R = 1000, tol = 1e-5", {{1, 0, 0.5}, {1000, 0, 0.5}}, 1e-5, 10000}};
    for (const Target& t : targets) {
        rcp_dist* d = make(t.comps);
        const Conv c = converged(d, t.tol, 1000000000, repeats);
        rcp_dist_destroy(d);
        std::printf("  %-42s status %d  phi %.10f  err %.2e  n_used %10lld  %9.1f ms  (target < %.0f ms)\n",
                    t.label, c.status, c.phi, c.err, static_cast<long long>(c.n_used), c.ms, t.budget_ms);
    }

    // 2. Error against time.
    const std::vector<Case> cases = {
        {"lognormal_s0.00", "sigma 0", {{1, 0, 1}}},
        {"lognormal_s0.50", "sigma 0.5", {{1, 0.5, 1}}},
        {"lognormal_s1.00", "sigma 1", {{1, 1, 1}}},
        {"lognormal_s2.00", "sigma 2", {{1, 2, 1}}},
        {"lognormal_s3.00", "sigma 3", {{1, 3, 1}}},
        {"table2_row2_s0.3", "T2 sigma 0.3", {{1, 0.3, 1}}},
        {"table2_row3_0_0", "T2 0/0 R2", {{1, 0, 0.5}, {2, 0, 0.5}}},
        {"table2_row4_0.3_0", "T2 0.3/0 R2", {{1, 0.3, 0.5}, {2, 0, 0.5}}},
        {"table2_row5_0_0.3", "T2 0/0.3 R2", {{1, 0, 0.5}, {2, 0.3, 0.5}}},
        {"table2_row6_0.3_0.3", "T2 0.3/0.3 R2", {{1, 0.3, 0.5}, {2, 0.3, 0.5}}},
    };
    FILE* csv = std::fopen((prefix + ".csv").c_str(), "w");
    if (!csv) {
        std::perror("csv");
        return 1;
    }
    std::fprintf(csv, "case,label,kind,N,tol,phi,abs_error,err_estimate,ms,status,phi_limit\n");
    const int64_t n_top = int64_t(1000) << max_k;
    std::printf("\nError against time (phi_limit: %s; ladder N = 1000 * 2^k up to %lld; converged: n_max = %lld)\n",
                limits_path.c_str(), static_cast<long long>(n_top), static_cast<long long>(n_top));
    int failures = 0;
    for (const Case& c : cases) {
        const auto it = limits.find(c.name);
        if (it == limits.end()) {
            std::printf("%s: no limit\n", c.name.c_str());
            ++failures;
            continue;
        }
        const double limit = it->second;
        rcp_dist* d = make(c.comps);
        std::printf("\n%s (limit %.12f)\n%12s %16s %10s %10s\n", c.label.c_str(), limit, "N", "phi_N", "|error|", "ms");
        for (int k = 0; k <= max_k; ++k) {
            const int64_t n = int64_t(1000) << k;
            double phi = 0;
            int st = 0;
            std::vector<double> ms;
            const int reps = n > 4000000 ? 1 : repeats;
            for (int r = 0; r < reps; ++r) ms.push_back(time_ms([&] { st |= rcp_phi(d, n, &phi); }));
            const double t = median(ms);
            failures += st != RCP_SUCCESS;
            std::printf("%12lld %16.12f %10.2e %10.2f\n", static_cast<long long>(n), phi, std::fabs(phi - limit), t);
            std::fprintf(csv, "%s,%s,ladder,%lld,,%.15f,%.6e,,%.6f,%d,%.15f\n", c.name.c_str(), c.label.c_str(),
                         static_cast<long long>(n), phi, std::fabs(phi - limit), t, st, limit);
        }
        std::printf("%8s %12s %16s %10s %10s %10s %6s\n", "tol", "n_used", "phi", "|error|", "err", "ms", "status");
        for (double tol = 1e-3; tol > 0.5e-9; tol /= 10) {
            const Conv r = converged(d, tol, n_top, n_top > 4000000 ? std::min(repeats, 3) : repeats);
            failures += r.status != RCP_SUCCESS && r.status != RCP_ENOTCONV;
            std::printf("%8.0e %12lld %16.12f %10.2e %10.2e %10.2f %6d\n", tol, static_cast<long long>(r.n_used),
                        r.phi, std::fabs(r.phi - limit), r.err, r.ms, r.status);
            std::fprintf(csv, "%s,%s,converged,%lld,%.0e,%.15f,%.6e,%.6e,%.6f,%d,%.15f\n", c.name.c_str(),
                         c.label.c_str(), static_cast<long long>(r.n_used), tol, r.phi, std::fabs(r.phi - limit),
                         r.err, r.ms, r.status, limit);
        }
        rcp_dist_destroy(d);
    }
    std::fclose(csv);

    // 3. Eq. 27 and N = 64,000 against the limits.
    FILE* eq = std::fopen((prefix + "_eq27.csv").c_str(), "w");
    if (!eq) {
        std::perror("eq27 csv");
        return 1;
    }
    std::fprintf(eq, "sigma,phi_limit,err,status,n_used,phi_64000,eq27,eq27_minus_limit,phi64000_minus_limit,eq27_minus_phi64000\n");
    std::printf("\nEq. 27 and N = 64,000 against the limit (rcp_phi_converged tol 1e-6, n_max 2^23)\n");
    std::printf("%5s %14s %9s %12s %12s %12s %12s %12s\n", "sigma", "limit", "err", "phi(64000)", "Eq. 27",
                "Eq27-limit", "64000-limit", "Eq27-64000");
    double max_eq = 0, max_eq_s = 0, max_64 = 0, max_64_s = 0, max_eq64 = 0;
    for (int k = 0; k <= 30; ++k) {
        const double s = 0.1 * k;
        rcp_dist* d = make({{1, s, 1}});
        const Conv r = converged(d, 1e-6, int64_t(1) << 23, 1);
        double p64 = 0;
        failures += rcp_phi(d, 64000, &p64) != RCP_SUCCESS;
        failures += r.status != RCP_SUCCESS && r.status != RCP_ENOTCONV;
        rcp_dist_destroy(d);
        const double fit = rcp_phi_lognormal_fit(s);
        std::printf("%5.1f %14.10f %9.1e %12.8f %12.8f %12.2e %12.2e %12.2e\n", s, r.phi, r.err, p64, fit,
                    fit - r.phi, p64 - r.phi, fit - p64);
        std::fprintf(eq, "%.1f,%.15f,%.3e,%d,%lld,%.15f,%.15f,%.6e,%.6e,%.6e\n", s, r.phi, r.err, r.status,
                     static_cast<long long>(r.n_used), p64, fit, fit - r.phi, p64 - r.phi, fit - p64);
        if (std::fabs(fit - r.phi) > max_eq) max_eq = std::fabs(fit - r.phi), max_eq_s = s;
        if (std::fabs(p64 - r.phi) > max_64) max_64 = std::fabs(p64 - r.phi), max_64_s = s;
        max_eq64 = std::max(max_eq64, std::fabs(fit - p64));
    }
    std::fclose(eq);
    std::printf("max |Eq. 27 - limit| = %.2e (sigma %.1f); max |phi(64000) - limit| = %.2e (sigma %.1f); "
                "max |Eq. 27 - phi(64000)| = %.2e\n",
                max_eq, max_eq_s, max_64, max_64_s, max_eq64);

    // Plots.
    std::string plot1 = "set terminal pngcairo size 1000,700; set output '" + prefix +
                        ".png'; set datafile separator ','; set logscale xy; set format y '10^{%L}'; "
                        "set key outside right; set xlabel 'run time (ms)'; set ylabel '|phi - phi_{limit}|'; "
                        "set title 'Error against run time: rcp\\_phi ladder N = 1000 2^k (lines), "
                        "rcp\\_phi\\_converged tol = 1e-3..1e-9 (filled points)'; plot ";
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::string sel = "(strcol(1) eq '" + cases[i].name + "' && strcol(3) eq '";
        static const char* colors[] = {"#000000", "#e41a1c", "#377eb8", "#4daf4a", "#984ea3",
                                       "#ff7f00", "#a65628", "#f781bf", "#17becf", "#999999"};
        const std::string lc = std::string(" lc rgb '") + colors[i % 10] + "'";
        plot1 += std::string(i ? ", " : "") + "'" + prefix + ".csv' using " + sel + "ladder' ? $9 : 1/0):($7 > 0 ? $7 : 1e-16) with linespoints pt 6 ps 0.6" + lc +
                 " title '" + cases[i].label + "', '" + prefix + ".csv' using " + sel +
                 "converged' ? $9 : 1/0):($7 > 0 ? $7 : 1e-16) with points pt 7 ps 1.2" + lc + " notitle";
    }
    const std::string plot2 = "set terminal pngcairo size 1000,700; set output '" + prefix +
                              "_eq27.png'; set datafile separator ','; set key bottom left; "
                              "set xlabel 'sigma'; set ylabel 'difference in phi'; set grid; "
                              "set title 'Eq. 27 and phi_{RP}(N = 64,000) against the N -> infinity limit'; "
                              "plot '" + prefix + "_eq27.csv' using 1:8 with linespoints pt 7 title 'Eq. 27 - limit', "
                              "'' using 1:9 with linespoints pt 5 title 'phi(N = 64,000) - limit', "
                              "'' using 1:10 with linespoints pt 9 title 'Eq. 27 - phi(N = 64,000)'";
    for (const std::string& p : {plot1, plot2}) {
        const std::string gp = prefix + ".gp.tmp";
        FILE* g = std::fopen(gp.c_str(), "w");
        if (!g) continue;
        std::fprintf(g, "%s\n", p.c_str());
        std::fclose(g);
        if (std::system(("gnuplot " + gp + " 2>&1").c_str()) != 0) std::printf("gnuplot failed or missing: no plot\n");
        std::remove(gp.c_str());
    }
    return failures ? 1 : 0;
}
