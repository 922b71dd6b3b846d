// bench/embedding: what a simulator that calls rcpack once per time step or
// cell pays, against packing ready rods, side by side in this process.
//
//   1. small N: rcp_phi at N = 500, 2000, 16000 on a fresh distribution per
//      call (one lognormal with sigma drifting 0.3 -> 0.8 over the calls; a
//      lognormal + monodisperse mixture), on the same distribution again and
//      again, and rcp_pack on the N ready rods;
//   2. wide distributions: rcp_pack per rod at sigma = 3 against sigma = 0.
// CPU time of this thread, medians of REPEATS runs, the loops alternated.
// Usage: embedding [repeats >= 5] [wide N (default 4e6)]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_util.hpp"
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
    const long wide_n = argc > 2 ? std::atol(argv[2]) : 4000000;
    const int calls = 400;
    std::printf("bench/embedding: CPU time per call, medians of %d runs of %d calls (us)\n", repeats, calls);
    std::printf("%7s %-24s %12s %12s %12s %10s\n", "N", "distribution", "fresh (us)", "same (us)", "pack (us)",
                "fresh/pack");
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
            std::printf("%7ld %-24s %12.2f %12.2f %12.2f %9.1fx\n", n,
                        mix ? "lognormal + mono" : "lognormal, drifting", median(fresh), median(same), median(pack),
                        median(fresh) / median(pack));
        }
    }
    std::printf("\nrcp_pack of N = %ld ready rods, ns per rod (medians of %d)\n", wide_n, repeats);
    std::printf("%6s %12s %8s\n", "sigma", "ns/rod", "ratio");
    double base = 0.0;
    for (double sigma : {0.0, 1.0, 3.0}) {
        rcp_dist* d = lognormal(sigma, false);
        std::vector<double> rods(static_cast<std::size_t>(wide_n));
        if (rcp_rods(d, wide_n, rods.data()) != RCP_SUCCESS) std::abort();
        std::vector<double> t;
        for (int r = 0; r < repeats; ++r)
            t.push_back(cpu_ms([&] {
                double phi;
                if (rcp_pack(wide_n, rods.data(), RCPACK_GAP_FRACTION, &phi) != RCP_SUCCESS) std::abort();
                sink += phi;
            }) * 1e6 / static_cast<double>(wide_n));
        if (sigma == 0.0) base = median(t);
        std::printf("%6.1f %12.2f %7.2fx\n", sigma, median(t), median(t) / base);
        rcp_dist_destroy(d);
    }
    return sink > 0.0 ? 0 : 1;
}
