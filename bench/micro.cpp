// SPDX-License-Identifier: MIT
// Micro-benchmarks (Google Benchmark) of the rod generator and the packer
// separately, and of rcp_phi, through the public API.
//   ./build/bench/micro --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <vector>

#include "rcpack.h"

namespace {

rcp_dist* lognormal(double sigma) {
    rcp_dist* d = nullptr;
    rcp_dist_create(&d);
    rcp_dist_add_lognormal(d, 1.0, sigma, 1.0);
    return d;
}

void BM_rods(benchmark::State& st) {
    const double sigma = static_cast<double>(st.range(0)) / 10.0;
    const std::int64_t n = st.range(1);
    rcp_dist* d = lognormal(sigma);
    std::vector<double> rods(static_cast<std::size_t>(n));
    for (auto _ : st) {
        if (rcp_rods(d, n, rods.data())) st.SkipWithError("rcp_rods failed");
        benchmark::DoNotOptimize(rods.data());
    }
    st.SetItemsProcessed(st.iterations() * n);
    rcp_dist_destroy(d);
}

void BM_pack(benchmark::State& st) {
    const double sigma = static_cast<double>(st.range(0)) / 10.0;
    const std::int64_t n = st.range(1);
    rcp_dist* d = lognormal(sigma);
    std::vector<double> rods(static_cast<std::size_t>(n));
    rcp_rods(d, n, rods.data());
    double phi = 0;
    for (auto _ : st) {
        if (rcp_pack(n, rods.data(), RCPACK_GAP_FRACTION, &phi)) st.SkipWithError("rcp_pack failed");
        benchmark::DoNotOptimize(phi);
    }
    st.SetItemsProcessed(st.iterations() * n);
    rcp_dist_destroy(d);
}

void BM_phi(benchmark::State& st) {
    const double sigma = static_cast<double>(st.range(0)) / 10.0;
    const std::int64_t n = st.range(1);
    rcp_dist* d = lognormal(sigma);
    double phi = 0;
    for (auto _ : st) {
        if (rcp_phi(d, n, &phi)) st.SkipWithError("rcp_phi failed");
        benchmark::DoNotOptimize(phi);
    }
    st.SetItemsProcessed(st.iterations() * n);
    rcp_dist_destroy(d);
}

// sigma x 10, n
void args(benchmark::internal::Benchmark* b) {
    for (long s : {0, 5, 10, 30})
        for (long n : {16000, 64000, 1000000}) b->Args({s, n});
    b->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK(BM_rods)->Apply(args);
BENCHMARK(BM_pack)->Apply(args);
BENCHMARK(BM_phi)->Apply(args);
BENCHMARK_MAIN();
