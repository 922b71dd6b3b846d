// SPDX-License-Identifier: MIT
// bench/soak: random distributions with random N up to 1e5
// (log-uniform), through the C API; fails on any status-0 phi outside (0, 1)
// and on any status that is not a documented outcome of valid input. Run
// under AddressSanitizer by .ci/run, whose LeakSanitizer fails it on a leak.
// Usage: soak [count, default 10000] [seed, default 1]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "rcpack.h"

int main(int argc, char** argv) {
    const long count = argc > 1 ? std::atol(argv[1]) : 10000;
    std::mt19937_64 rng(argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    long ok = 0, bad = 0;
    double phi_min = 1, phi_max = 0;
    for (long k = 0; k < count; ++k) {
        rcp_dist* d = nullptr;
        if (rcp_dist_create(&d) != RCP_SUCCESS) return 2;
        const int m = 1 + static_cast<int>(rng() % 4);
        for (int c = 0; c < m; ++c) {
            const double d43 = std::pow(10.0, -3 + 6 * u(rng));
            const double sigma = rng() % 4 == 0 ? 0.0 : 3.0 * u(rng) * u(rng);
            const double vol = std::pow(10.0, -6 * u(rng));
            if (rcp_dist_add_lognormal(d, d43, sigma, vol) != RCP_SUCCESS) ++bad;
        }
        const std::int64_t n = static_cast<std::int64_t>(std::pow(10.0, 5 * u(rng)));
        double phi = -1;
        const int s = rcp_phi(d, n < 1 ? 1 : n, &phi);
        if (s != RCP_SUCCESS || !(phi > 0.0 && phi < 1.0)) {
            std::printf("case %ld: status %d (%s) phi %.17g\n", k, s, rcp_strerror(s), phi);
            ++bad;
        } else {
            ++ok;
            phi_min = std::fmin(phi_min, phi);
            phi_max = std::fmax(phi_max, phi);
        }
        rcp_dist_destroy(d);
    }
    std::printf("soak: %ld distributions, %ld ok, %ld bad, phi in [%.6f, %.6f]\n", count, ok, bad, phi_min, phi_max);
    return bad ? 1 : 0;
}
