// SPDX-License-Identifier: MIT
// convergence_limits: the N -> infinity limits of phi_RP for the cases of
// tests/reference/convergence_cases.hpp, written as the CSV that
// tests/api/test_convergence.cpp checks rcp_phi_converged against.
//
//   convergence_limits [out.csv (default: stdout)] [kmax (default 17)] [name filter]
//
// Method, per case:
//   - main ladder: phi_N by rcp_phi at N = 1000 * 2^k, k = 0..kmax (kmax = 17:
//     N up to 131,072,000); offset ladder: N = 1414 * 2^k, k = 0..kmax-1 (up
//     to 92,667,904);
//   - limit: the extrapolation of the main ladder at its top rung
//     (rcpack::fit_subladder: the drift variant of Aitken's delta^2, else
//     Aitken, else the top phi itself);
//   - uncertainty: the largest of
//       |Aitken - drift| at the top (twice the weight rcp_phi_converged gives
//       it), or kQMax/(1-kQMax) times the last two differences when either is
//       not valid (an irregular sequence),
//       |limit - estimate at the two rungs below| (main ladder),
//       |limit - estimate at the top of the offset ladder|,
//     and 1e-14.
// The extrapolation formulas are the library's, but applied at 100 times the
// N that rcp_phi_converged reaches in the tests, where the extrapolated
// corrections are 10-100 times smaller; the test only uses a case at a
// tolerance where this uncertainty is at most a tenth of the error bar.
// Also writes every phi_N (main ladder) to <out>.ladders.csv if out is given.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "limit/convergence.hpp"
#include "convergence_cases.hpp"
#include "rcpack.h"

namespace {

double estimate_at(const std::vector<double>& y, int m, rcpack::SubLadderFit* fit = nullptr) {
    const rcpack::SubLadderFit f = rcpack::fit_subladder(y.data(), m);
    if (fit) *fit = f;
    return f.estimate;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string out_path = argc > 1 ? argv[1] : "";
    const int kmax = argc > 2 ? std::atoi(argv[2]) : 17;
    const std::string filter = argc > 3 ? argv[3] : "";
    if (kmax < 5 || kmax > 20) {
        std::fprintf(stderr, "kmax must be in 5..20\n");
        return 2;
    }
    FILE* out = out_path.empty() ? stdout : std::fopen(out_path.c_str(), "w");
    FILE* lad = out_path.empty() ? nullptr : std::fopen((out_path + ".ladders.csv").c_str(), "w");
    if (!out || (!out_path.empty() && !lad)) {
        std::perror("output");
        return 1;
    }
    std::fprintf(out, "# N -> infinity limits of phi_RP (f = %.4f), made by tests/reference/limits.cpp:\n",
                 RCPACK_GAP_FRACTION);
    std::fprintf(out, "#   convergence_limits <this file> %d%s%s\n", kmax, filter.empty() ? "" : " ",
                 filter.c_str());
    std::fprintf(out, "# main ladder N = 1000 * 2^k, k = 0..%d; offset ladder N = 1414 * 2^k, k = 0..%d.\n", kmax,
                 kmax - 1);
    std::fprintf(out, "# name,phi_limit,uncertainty,n_top,phi_top,seconds\n");
    if (lad) std::fprintf(lad, "name,N,phi\n");
    int failures = 0;
    for (const rcconv::Case& c : rcconv::convergence_cases()) {
        if (!filter.empty() && c.name.find(filter) == std::string::npos) continue;
        const auto t0 = std::chrono::steady_clock::now();
        rcp_dist* d = nullptr;
        if (rcp_dist_create(&d) != RCP_SUCCESS) return 1;
        for (const rcconv::Comp& p : c.comps)
            if (rcp_dist_add_lognormal(d, p.d43, p.sigma, p.volume) != RCP_SUCCESS) return 1;
        std::vector<double> main_phi, off_phi;
        int status = 0;
        for (int k = 0; k <= kmax; ++k) {
            const int64_t n = int64_t(1000) << k;
            double phi = 0.0;
            status |= rcp_phi(d, n, &phi);
            main_phi.push_back(phi);
            if (lad) std::fprintf(lad, "%s,%lld,%.17g\n", c.name.c_str(), static_cast<long long>(n), phi);
            if (k < kmax) {
                status |= rcp_phi(d, int64_t(1414) << k, &phi);
                off_phi.push_back(phi);
            }
        }
        rcp_dist_destroy(d);
        if (status != RCP_SUCCESS) {
            std::fprintf(stderr, "%s: rcp_phi failed\n", c.name.c_str());
            ++failures;
            continue;
        }
        rcpack::SubLadderFit top;
        const double limit = estimate_at(main_phi, kmax, &top);
        double u = 1e-14;
        if (top.aitken_ok && top.drift_ok)
            u = std::fmax(u, std::fabs(top.aitken - top.drift));
        else
            u = std::fmax(u, top.model_err);
        for (int i = 1; i <= 2; ++i) u = std::fmax(u, std::fabs(limit - estimate_at(main_phi, kmax - i)));
        u = std::fmax(u, std::fabs(limit - estimate_at(off_phi, kmax - 1)));
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(out, "%s,%.15f,%.3e,%lld,%.15f,%.1f\n", c.name.c_str(), limit, u,
                     static_cast<long long>(int64_t(1000) << kmax), main_phi.back(), secs);
        std::fflush(out);
        if (lad) std::fflush(lad);
    }
    if (out != stdout) std::fclose(out);
    if (lad) std::fclose(lad);
    return failures ? 1 : 0;
}
