// SPDX-License-Identifier: MIT
// bench/embedding: what a simulator that calls rcpack once per time step or
// cell pays, against packing ready rods, side by side in this process.
//
//   1. small N: rcp_phi at N = 500, 2000, 16000 on a fresh distribution per
//      call (one lognormal with sigma drifting 0.3 -> 0.8 over the calls; a
//      lognormal + monodisperse mixture), on the same distribution again and
//      again, and rcp_pack on the N ready rods;
//   2. wide distributions: rcp_pack per rod at sigma = 0, 1, 3, 6, and the
//      ratio to sigma = 0, at each wide N; at N <= 4e6 also a plain binary
//      heap of all gaps (std::priority_queue, the textbook structure: the
//      paper method's packer, bench/paper_method.hpp).
// CPU time of this thread, medians of REPEATS runs, the loops alternated.
// Usage: embedding [repeats >= 5] [wide N ... (default 4e6)]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_util.hpp"
#include "paper_method.hpp"
#include "rcpack.h"

namespace {

rcp_dist* lognormal(double sigma, bool with_mono) {
    rcp_dist* d = nullptr;
    if (rcp_dist_create(&d) != RCP_SUCCESS || rcp_dist_add_lognormal(d, 1.0, sigma, 1.0) != RCP_SUCCESS) std::abort();
    if (with_mono && rcp_dist_add_mono(d, 3.0, 0.5) != RCP_SUCCESS) std::abort();
    return d;
}

double sink = 0.0;  // keeps the results alive

}  // namespace

int main(int argc, char** argv) {
    const int repeats = argc > 1 && std::atoi(argv[1]) >= 5 ? std::atoi(argv[1]) : 5;
    std::vector<long> wide;
    for (int a = 2; a < argc; ++a) wide.push_back(std::atol(argv[a]));
    if (wide.empty()) wide.push_back(4000000);
    const int calls = 400;
    std::printf("bench/embedding: CPU time per call, medians of %d runs of %d calls (us)\n", repeats, calls);
    std::printf("%7s %-24s %12s %12s %12s %10s %10s\n", "N", "distribution", "fresh (us)", "same (us)", "pack (us)",
                "fresh/pack", "same/pack");
    for (long n : {500L, 2000L, 16000L}) {
        for (bool mix : {false, true}) {
            std::vector<double> fresh, same, pack;
            rcp_dist* fixed = lognormal(0.5, mix);
            std::vector<double> rods(static_cast<std::size_t>(n));
            if (rcp_rods(fixed, n, rods.data()) != RCP_SUCCESS) std::abort();
            for (int r = 0; r < repeats; ++r) {
                fresh.push_back(cpu_ms([&] {
                    for (int c = 0; c < calls; ++c) {
                        rcp_dist* d = lognormal(0.3 + 0.5 * c / (calls - 1), mix);
                        double phi;
                        if (rcp_phi(d, n, &phi) != RCP_SUCCESS) std::abort();
                        sink += phi;
                        rcp_dist_destroy(d);
                    }
                }) * 1e3 / calls);
                same.push_back(cpu_ms([&] {
                    for (int c = 0; c < calls; ++c) {
                        double phi;
                        if (rcp_phi(fixed, n, &phi) != RCP_SUCCESS) std::abort();
                        sink += phi;
                    }
                }) * 1e3 / calls);
                pack.push_back(cpu_ms([&] {
                    for (int c = 0; c < calls; ++c) {
                        double phi;
                        if (rcp_pack(n, rods.data(), RCPACK_GAP_FRACTION, &phi) != RCP_SUCCESS) std::abort();
                        sink += phi;
                    }
                }) * 1e3 / calls);
            }
            rcp_dist_destroy(fixed);
            std::printf("%7ld %-24s %12.2f %12.2f %12.2f %9.1fx %9.1fx\n", n,
                        mix ? "lognormal + mono" : "lognormal, drifting", median(fresh), median(same), median(pack),
                        median(fresh) / median(pack), median(same) / median(pack));
        }
    }
    std::printf("\nrcp_pack of N ready rods of one lognormal, ns per rod (medians of %d)\n", repeats);
    std::printf("%11s %6s %10s %14s %18s\n", "N", "sigma", "ns/rod", "ratio to s=0", "plain heap ns/rod");
    const double sigmas[] = {0.0, 1.0, 3.0, 6.0};
    for (long wide_n : wide) {
        // All rods first, then the sigmas alternated in every repeat, so that
        // the ratios compare runs made side by side.
        std::vector<std::vector<double>> rods;
        for (double sigma : sigmas) {
            rcp_dist* d = lognormal(sigma, false);
            rods.emplace_back(static_cast<std::size_t>(wide_n));
            if (rcp_rods(d, wide_n, rods.back().data()) != RCP_SUCCESS) std::abort();
            rcp_dist_destroy(d);
        }
        const bool plain = wide_n <= 4000000;
        std::vector<std::vector<double>> t(4), tp(4);
        for (int r = 0; r < repeats; ++r)
            for (int k = 0; k < 4; ++k) {
                t[k].push_back(cpu_ms([&] {
                    double phi;
                    if (rcp_pack(wide_n, rods[k].data(), RCPACK_GAP_FRACTION, &phi) != RCP_SUCCESS) std::abort();
                    sink += phi;
                }) * 1e6 / static_cast<double>(wide_n));
                if (plain)
                    tp[k].push_back(cpu_ms([&] { sink += paper::pack_heap(rods[k], RCPACK_GAP_FRACTION); }) * 1e6 /
                                    static_cast<double>(wide_n));
            }
        for (int k = 0; k < 4; ++k) {
            const double ns = median(t[k]), ratio = ns / median(t[0]);
            if (plain)
                std::printf("%11ld %6.1f %10.2f %13.2fx %18.2f\n", wide_n, sigmas[k], ns, ratio, median(tp[k]));
            else
                std::printf("%11ld %6.1f %10.2f %13.2fx %18s\n", wide_n, sigmas[k], ns, ratio, "-");
        }
    }
    return sink > 0.0 ? 0 : 1;
}
