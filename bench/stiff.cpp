// SPDX-License-Identifier: MIT
// bench/stiff: for each stiff / extreme case (tests/reference/stiff_cases.hpp)
// (tests/reference/stiff_cases.hpp), the largest relative error of sampled
// rods against the extended-precision reference (quad precision, bisection:
// tests/reference/extended_reference.hpp), phi, |phi - long double packer|,
// and the time of rcp_phi (median of 5).
#include <cmath>
#include <cstdio>
#include <vector>

#include "bench_util.hpp"
#include "rcpack.h"
#include "reference/extended_reference.hpp"
#include "reference/stiff_cases.hpp"

int main() {
    std::printf("%-34s %9s %8s %11s %16s %10s %10s\n", "case", "N", "rods", "max rel err", "phi", "|phi-ref|",
                "ms");
    double worst = 0;
    for (const stiff::Case& c : stiff::cases()) {
        rcp_dist* d = nullptr;
        rcp_dist_create(&d);
        for (const auto& k : c.comps) rcp_dist_add_lognormal(d, k.d43, k.sigma, k.volume);
        std::vector<double> rods(static_cast<std::size_t>(c.n));
        if (rcp_rods(d, c.n, rods.data())) return 1;
        const std::vector<std::int64_t> idx = stiff::sample_indices(c.n);
        double err = 0;
        for (std::int64_t i : idx) {
            const double ref = rcref::ref_rod(c.comps, c.n, i);
            err = std::fmax(err, std::fabs(rods[static_cast<std::size_t>(i - 1)] - ref) / ref);
        }
        worst = std::fmax(worst, err);
        double phi = 0;
        std::vector<double> ms;
        for (int k = 0; k < 5; ++k) ms.push_back(time_ms([&] { rcp_phi(d, c.n, &phi); }));
        char dref[32] = "-";
        if (c.n <= 1000000)
            std::snprintf(dref, sizeof dref, "%.1e",
                          std::fabs(phi - static_cast<double>(rcref::ref_pack(rods, RCPACK_GAP_FRACTION))));
        std::printf("%-34s %9lld %8zu %11.2e %16.12f %10s %10.3f\n", c.name.c_str(), static_cast<long long>(c.n),
                    idx.size(), err, phi, dref, median(ms));
        rcp_dist_destroy(d);
    }
    std::printf("\nlargest relative rod error over all cases: %.2e (contract: 1e-13)\n", worst);
    return worst <= 1e-13 ? 0 : 1;
}
