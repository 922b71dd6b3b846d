// SPDX-License-Identifier: MIT
// libFuzzer harness: random call sequences on the C API. The input
// is a byte program: each op byte picks a call, following bytes give its
// arguments (doubles drawn from a table of edge values or raw bits). Any
// crash, sanitizer report, leak or broken invariant (abort) is a finding.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "rcpack.h"

namespace {

struct Reader {
    const uint8_t* p;
    size_t n;
    bool empty() const { return n == 0; }
    uint8_t byte() {
        if (!n) return 0;
        --n;
        return *p++;
    }
    double real() {
        static const double edges[] = {0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 1e-300, 1e300, 5e-324, 1.7976931348623157e308,
                                       NAN, INFINITY, -INFINITY, 1e-12, 1e12, 6.0, 6.0000001, 0.7654, 3.0, 1e-9};
        const uint8_t b = byte();
        if (b < 200) return edges[b % (sizeof edges / sizeof edges[0])];
        if (b < 230) return static_cast<double>(byte()) / 16.0;
        uint64_t bits = 0;
        for (int k = 0; k < 8; ++k) bits = bits << 8 | byte();
        double x;
        std::memcpy(&x, &bits, sizeof x);
        return x;
    }
    int64_t count() {  // mostly small, sometimes edge values
        const uint8_t b = byte();
        switch (b % 16) {
            case 0: return 0;
            case 1: return -1;
            case 2: return RCPACK_MAX_RODS + 1;
            case 3: return INT64_MIN;
            case 4: return 1 + byte() * 64;  // up to ~16k rods
            default: return 1 + b % 64;
        }
    }
};

void check(bool ok) {
    if (!ok) std::abort();
}

void check_phi(int status, double phi) {
    if (status == RCP_SUCCESS) check(std::isfinite(phi) && phi > 0.0 && phi <= 1.0);
    check(rcp_strerror(status) != nullptr);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    Reader in{data, size};
    rcp_dist* dists[3] = {nullptr, nullptr, nullptr};
    std::vector<double> rods;
    int steps = 0;
    while (!in.empty() && steps++ < 64) {
        const uint8_t op = in.byte();
        rcp_dist*& d = dists[op % 3];
        switch ((op / 3) % 9) {
            case 0:
                if (!d) check(rcp_dist_create(&d) == RCP_SUCCESS);
                break;
            case 1:
                rcp_dist_destroy(d);
                d = nullptr;
                break;
            case 2: {
                const double a = in.real(), b = in.real(), c = in.real();
                const int s = rcp_dist_add_lognormal(d, a, b, c);
                check(d || s == RCP_ENULL);
                break;
            }
            case 3: {
                const double a = in.real(), b = in.real();
                rcp_dist_add_mono(d, a, b);
                break;
            }
            case 4: {
                const int64_t n = in.count();
                double phi = -7.0;
                const int s = rcp_phi(d, n, &phi);
                check_phi(s, phi);
                if (s != RCP_SUCCESS) check(phi == -7.0);
                // The caller-owned workspace variant: the same status and phi
                // with enough workspace, RCP_EWORKSPACE with one double less.
                int64_t lwork = 0;
                if (n >= 1 && n <= 20000 && rcp_workspace_size(n, &lwork) == RCP_SUCCESS) {
                    const int64_t lw = in.byte() % 4 == 0 ? lwork - 1 : lwork;
                    std::vector<double> work(static_cast<size_t>(lwork), std::nan(""));
                    double phi_ws = -7.0;
                    const int s_ws = rcp_phi_ws(d, n, &phi_ws, work.data(), lw);
                    if (!d)
                        check(s_ws == RCP_ENULL);
                    else if (lw < lwork)
                        check(s_ws == RCP_EWORKSPACE && phi_ws == -7.0);
                    else
                        check(s_ws == s && (s != RCP_SUCCESS || phi_ws == phi));
                }
                break;
            }
            case 5: {
                const int64_t n = in.count();
                if (n >= 1 && n <= 20000) {
                    rods.assign(static_cast<size_t>(n), -3.0);
                    const int s = rcp_rods(d, n, rods.data());
                    if (s == RCP_SUCCESS) {
                        for (int64_t i = 0; i < n; ++i) check(std::isfinite(rods[i]) && rods[i] > 0.0 && (i == 0 || rods[i] <= rods[i - 1]));
                        double p1 = 0, p2 = 0;
                        check(rcp_pack(n, rods.data(), RCPACK_GAP_FRACTION, &p1) == RCP_SUCCESS);
                        check(rcp_phi(d, n, &p2) == RCP_SUCCESS && p1 == p2);
                    } else {
                        for (double x : rods) check(x == -3.0);
                    }
                } else {
                    double dummy = 0;
                    check(rcp_rods(d, n, &dummy) != RCP_SUCCESS || n == 1);
                }
                break;
            }
            case 6: {  // pack rods from the input
                const int64_t n = 1 + in.byte() % 32;
                std::vector<double> r(static_cast<size_t>(n));
                for (double& x : r) x = in.real();
                double phi = -7.0;
                const double f = in.byte() % 2 ? RCPACK_GAP_FRACTION : in.real();
                const int s = rcp_pack(n, r.data(), f, &phi);
                check_phi(s, phi);
                std::vector<double> work(64);  // >= rcp_workspace_size(32) = 38
                double phi_ws = -7.0;
                check(rcp_pack_ws(n, r.data(), f, &phi_ws, work.data(), 64) == s && (s != RCP_SUCCESS || phi_ws == phi));
                break;
            }
            case 7: {  // positions of the rods last made
                if (rods.empty() || rods[0] < 0) break;
                const int64_t n = static_cast<int64_t>(rods.size());
                std::vector<double> left(rods.size());
                double line = 0, phi = 0, phi2 = 0;
                const int s = rcp_pack_positions(n, rods.data(), RCPACK_GAP_FRACTION, left.data(), &line, &phi);
                if (s == RCP_SUCCESS) {
                    check(rcp_pack(n, rods.data(), RCPACK_GAP_FRACTION, &phi2) == RCP_SUCCESS);
                    check(std::fabs(phi - phi2) <= 1e-12);
                }
                break;
            }
            default:
                check(rcp_strerror(static_cast<int>(in.byte()) - 128) != nullptr);
                break;
        }
    }
    for (rcp_dist* d : dists) rcp_dist_destroy(d);
    return 0;
}
