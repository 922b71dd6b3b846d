// SPDX-License-Identifier: MIT
// bench/scaling: rcp_phi time, ns per rod and peak memory against N, for
// single lognormals sigma in {0, 0.5, 1, 3} and a measured 60-class table
// (tests/data/psd/plain_laser.csv, a bimodal powder), N = 1e3 ... 1e8.
// Usage: scaling [out_prefix (default scaling)] [max_exponent (default 8)]
// Writes <prefix>.csv and, with gnuplot, <prefix>.png (ns per rod against
// N); prints a table and the log-log slope of time against N per case.
//
// Each (sigma, N) runs in a forked child, so that getrusage's peak RSS is
// that of one rcp_phi call: bytes/rod = (peak RSS - RSS before the call) / N.
// Time is thread CPU time (user + system, so page faults count; robust to
// other load on the machine), the median of 3 calls in that child (1 for
// N = 1e8). The slope is fitted over all N and over N >= 1e5, where the
// fixed costs (table build, about 0.5 ms) no longer dominate.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "rcpack.h"

namespace {

long rss_now_kb() {
    FILE* f = std::fopen("/proc/self/statm", "r");
    long pages = 0, resident = 0;
    if (f) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
        std::fclose(f);
    }
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

struct Result {
    double ms, phi;
    long rss_kb_delta;
    int status;
};

// sigma < 0: the 60-class table.
Result run_child(double sigma, long n) {
    int fd[2];
    if (pipe(fd) != 0) return {0, 0, 0, -100};
    const pid_t pid = fork();
    if (pid == 0) {
        close(fd[0]);
        Result r{0, 0, 0, 0};
        rcp_dist* d = nullptr;
        rcp_dist_create(&d);
        if (sigma < 0.0) {
            if (rcp_dist_add_psd_file(d, RCPACK_SCALING_TABLE, RCP_PSD_AUTO, RCP_UNIT_NONE, 1.0, nullptr) !=
                RCP_SUCCESS)
                _exit(2);
        } else {
            rcp_dist_add_lognormal(d, 1.0, sigma, 1.0);
        }
        const long before = rss_now_kb();
        std::vector<double> ms;
        const int reps = n >= 100000000 ? 1 : 3;
        for (int k = 0; k < reps; ++k) ms.push_back(cpu_ms([&] { r.status |= rcp_phi(d, n, &r.phi); }));
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        r.ms = median(ms);
        r.rss_kb_delta = ru.ru_maxrss - before;
        if (write(fd[1], &r, sizeof r) != sizeof r) _exit(1);
        _exit(0);
    }
    close(fd[1]);
    Result r{0, 0, 0, -101};
    if (read(fd[0], &r, sizeof r) != sizeof r) r.status = -102;
    close(fd[0]);
    int ws = 0;
    waitpid(pid, &ws, 0);
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string prefix = argc > 1 ? argv[1] : "scaling";
    const int max_exp = argc > 2 ? std::atoi(argv[2]) : 8;
    const double sigmas[] = {0.0, 0.5, 1.0, 3.0, -1.0};  // -1: the 60-class table
    FILE* csv = std::fopen((prefix + ".csv").c_str(), "w");
    if (!csv) {
        std::perror("csv");
        return 1;
    }
    std::fprintf(csv, "case,N,ms,ns_per_rod,peak_rss_bytes_per_rod,phi\n");
    std::printf("%9s %10s %10s %10s %12s %15s\n", "case", "N", "ms", "ns/rod", "bytes/rod", "phi");
    int failures = 0;
    for (double sigma : sigmas) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "sigma=%.1f", sigma);
        const std::string name = sigma < 0.0 ? "60-class" : buf;
        double sx = 0, sy = 0, sxx = 0, sxy = 0, tx = 0, ty = 0, txx = 0, txy = 0;
        int m = 0, mt = 0;
        for (int e = 3; e <= max_exp; ++e) {
            const long n = std::lround(std::pow(10.0, e));
            const Result r = run_child(sigma, n);
            if (r.status) {
                std::printf("%s N %ld: status %d\n", name.c_str(), n, r.status);
                ++failures;
                continue;
            }
            const double ns = r.ms * 1e6 / static_cast<double>(n);
            const double bpr = r.rss_kb_delta * 1024.0 / static_cast<double>(n);
            std::printf("%9s %10ld %10.3f %10.2f %12.2f %15.12f\n", name.c_str(), n, r.ms, ns, bpr, r.phi);
            std::fprintf(csv, "%s,%ld,%.6f,%.4f,%.4f,%.15f\n", name.c_str(), n, r.ms, ns, bpr, r.phi);
            const double x = std::log10(static_cast<double>(n)), y = std::log10(r.ms);
            sx += x, sy += y, sxx += x * x, sxy += x * y, ++m;
            if (e >= 5) tx += x, ty += y, txx += x * x, txy += x * y, ++mt;
        }
        if (m > 1)
            std::printf("%s: log-log slope of time against N = %.3f (N >= 1e5: %.3f)\n\n", name.c_str(),
                        (m * sxy - sx * sy) / (m * sxx - sx * sx),
                        mt > 1 ? (mt * txy - tx * ty) / (mt * txx - tx * tx) : 0.0);
    }
    std::fclose(csv);
    const std::string gp = "gnuplot -e \"set terminal pngcairo size 900,600 noenhanced; set output '" + prefix +
                           ".png'; set datafile separator ','; set logscale xy; set key top right; "
                           "set xlabel 'N (rods)'; set ylabel 'rcp_phi CPU time per rod (ns)'; "
                           "set title 'rcp_phi: time per rod against N'; "
                           "plot for [s in 'sigma=0.0 sigma=0.5 sigma=1.0 sigma=3.0 60-class'] '" + prefix +
                           ".csv' using (strcol(1) eq s ? \\$2 : 1/0):4 with linespoints title s\" 2>&1";
    if (std::system(gp.c_str()) != 0) std::printf("gnuplot failed or missing: no %s.png\n", prefix.c_str());
    return failures ? 1 : 0;
}
