// SPDX-License-Identifier: MIT
// Self-check of tests/reference/extended_reference.hpp (not wired into CTest).
//
//   g++ -O2 -std=c++17 -pthread -I tests/reference -o /tmp/extended_reference_check
//       tests/reference/extended_reference_check.cpp   (one line)
//   /tmp/extended_reference_check [threads] [--quick]
//
// Checks: docs/algorithm.md section 3, Table 1 (N = 16000) to 1e-11; N = 1 gives 1/(1+f); mono rods equal
// the correctly rounded D sqrt(target); rods in Real agree with the same bisection in
// cpp_bin_float_100 to 1e-30; timing. Exit status 0 if all pass. --quick skips Table 1
// (which takes ~2 minutes single-threaded).
#include "extended_reference.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace rcref;

static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int main(int argc, char** argv) {
    unsigned threads = 1;
    bool quick = false;
    for (int a = 1; a < argc; ++a) {
        if (std::strcmp(argv[a], "--quick") == 0) quick = true;
        else threads = static_cast<unsigned>(std::atoi(argv[a]));
    }
    if (threads < 1) threads = 1;
    int fails = 0;

    if (!quick) {
        struct Row { double sigma; long n; double want; } rows[] = {
            {0.0, 16000, 0.643485469177}, {0.5, 16000, 0.707259088814}, {1.0, 16000, 0.801351148960}};
        for (const Row& r : rows) {
            double t0 = now();
            std::vector<double> rods = ref_rods({{1.0, r.sigma, 1.0}}, r.n, threads);
            double t1 = now();
            long double phi = ref_pack(rods);
            double t2 = now();
            long double d = phi - static_cast<long double>(r.want);
            bool ok = std::fabs(static_cast<double>(d)) <= 1e-11;
            fails += !ok;
            std::printf("Table 1 sigma=%.1f N=%ld: phi=%.15Lf want %.12f diff %+.2Le %s  (rods %.1f s on %u thread(s), pack %.4f s)\n",
                        r.sigma, r.n, phi, r.want, d, ok ? "ok" : "FAIL", t1 - t0, threads, t2 - t1);
        }
    }

    {
        long double phi = ref_phi({{1.0, 0.5, 1.0}}, 1), want = 1.0L / (1.0L + 0.7654L);
        bool ok = std::fabs(static_cast<double>(phi - want)) <= 1e-18;
        fails += !ok;
        std::printf("N=1 sigma=0.5: phi=%.18Lf 1/(1+f)=%.18Lf %s\n", phi, want, ok ? "ok" : "FAIL");
    }

    {
        double worst = 0;
        int count = 0;
        for (double D : {1e-9, 1.0, 3.7, 1e9})
            for (long n : {1L, 2L, 7L, 1000L, 1000000000L})
                for (long i : {1L, 2L, 3L, n / 2, n / 2 + 1, n - 1, n}) {
                    if (i < 1 || i > n) continue;
                    Real T = Real(2 * n - 2 * i + 1) / Real(2 * n);
                    double want = detail::to_double_nearest(Real(D) * sqrt(T));
                    double got = ref_rod({{D, 0.0, 1.0}}, n, i);
                    worst = std::fmax(worst, std::fabs(got - want) / want);
                    ++count;
                }
        bool ok = worst == 0;
        fails += !ok;
        std::printf("mono: %d rods vs D*sqrt(target): max rel diff %.3g %s\n", count, worst, ok ? "ok" : "FAIL");
    }

    {
        std::vector<std::vector<Comp>> cases = {
            {{1.0, 1e-12, 1.0}}, {{1.0, 1e-8, 1.0}}, {{1e-9, 5.0, 1.0}}, {{1e9, 2.0, 1.0}},
            {{1.0, 3.0, 1.0}, {1e6, 0.0, 1e-12}},
            {{1e-3, 1e-8, 1.0}, {1e3, 0.3, 1e-12}}};
        double worst = 0;
        int count = 0;
        for (const auto& c : cases)
            for (long n : {1L, 16000L, 1000000000L})
                for (long i : {1L, n / 2 + 1, n}) {
                    if (i < 1 || i > n) continue;
                    Real a = ref_rod_real(c, n, i);
                    Real100 b = ref_rod_real_t<Real100>(c, n, i);
                    worst = std::fmax(worst, static_cast<double>(abs((Real100(a) - b) / b)));
                    ++count;
                }
        bool ok = worst <= 1e-30;
        fails += !ok;
        std::printf("Real vs cpp_bin_float_100 bisection: %d rods, max rel diff %.2e %s\n", count, worst, ok ? "ok" : "FAIL");
    }

    for (double s : {0.0, 1e-12, 1e-8, 0.5, 5.0}) {
        double t0 = now();
        int k = 0;
        for (long i : {1L, 2L, 500000000L, 500000001L, 999999999L, 1000000000L}) {
            (void)ref_rod({{1.0, s, 1.0}}, 1000000000L, i);
            ++k;
        }
        std::printf("timing: sigma=%g ref_rod %.2f ms/call (N = 1e9, ends and median)\n", s, (now() - t0) / k * 1e3);
    }

    std::printf("%s\n", fails ? "FAILED" : "all checks passed");
    return fails ? 1 : 0;
}
