// SPDX-License-Identifier: MIT
// bench/optimize_time: the issue's target "one tridisperse optimization at
// N = 16,000 in under 0.5 s". Times rcp_optimize_shares (median of 5 calls)
// for a few tridisperse mixtures of Fig. 6, with the evaluations it made.
// Usage: optimize_time [N (16000)]
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_util.hpp"
#include "rcpack.h"

int main(int argc, char** argv) {
    const long long n = argc > 1 ? std::atoll(argv[1]) : 16000;
    const double cases[][3] = {{1, 2, 5}, {1, 3, 10}, {1, 1.5, 8}, {1, 1.584893192, 10}, {1, 1.2, 1.5}, {1, 5, 6}};
    std::printf("%-22s %12s %8s %10s %10s %s\n", "d1, d2, d3", "phi_max", "evals", "ms", "us/eval", "shares");
    double worst = 0.0;
    int failures = 0;
    for (const auto& d : cases) {
        double x[3], phi = 0.0, size = 0.0;
        std::int64_t ev = 0;
        int status = 0;
        std::vector<double> ms;
        for (int r = 0; r < 5; ++r)
            ms.push_back(time_ms([&] { status |= rcp_optimize_shares(3, d, nullptr, nullptr, nullptr, n, x, &phi, &ev, &size); }));
        if (status) {
            std::printf("status %d: %s\n", status, rcp_strerror(status));
            ++failures;
            continue;
        }
        const double t = median(ms);
        worst = t > worst ? t : worst;
        std::printf("%5g, %5g, %8.4g   %12.8f %8lld %10.1f %10.1f %.4f %.4f %.4f\n", d[0], d[1], d[2], phi,
                    static_cast<long long>(ev), t, 1000.0 * t / ev, x[0], x[1], x[2]);
    }
    std::printf("N = %lld: slowest median %.1f ms (target: under 500 ms)\n", n, worst);
    return failures ? 1 : 0;
}
