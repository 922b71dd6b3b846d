// SPDX-License-Identifier: MIT
// The 3-D reference packer (libsrc/pack3d: event-driven Lubachevsky-
// Stillinger with growing polydisperse spheres, KTS): its speed and memory,
// and the paper's Table 2 rows that it reproduces.
//   1. One packing of 1000 spheres, lognormal by number with sigma = 0.2, at
//      the default protocol: wall and thread CPU time, collisions per second,
//      memory per sphere (targets: 5 s, 1.5 million collisions/s, 1 KB).
//   1b. The same at size ratio 100 (500 + 500 spheres): its cost.
//   2. Table 2 row 1: 1024 monodisperse spheres, phi_init 0.2, three seeds:
//      phi mean +- sd against the paper's 0.6426 +- 0.0005.
//   3. How phi moves with the growth rate Gamma (three seeds each).
//   4. With "row2": Table 2 row 2, 2048 spheres lognormal sigma = 0.3 by
//      volume (d43 = 1, number median d43 exp(-7 sigma^2 / 2)), three seeds,
//      against 0.6671 +- 0.0006.
//   5. Against N: one packing each of N = 1e3 and 1e4 spheres as in 1
//      (with "big" also 1e5, some minutes): collisions per second (thread
//      CPU time) and memory per sphere. "sizes": only this.
// Usage: pack3d [row2] [norates] [only1] [sizes] [big]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "bench_util.hpp"
#include "common/normal.hpp"
#include "pack3d/analysis.hpp"
#include "pack3d/packer3d.hpp"

namespace {

using namespace rcpack::pack3d;

// D_i = median exp(sigma Phi^-1((i + 0.5) / n)), largest first.
std::vector<double> lognormal(int n, double median, double sigma) {
    std::vector<double> d(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) d[i] = median * std::exp(sigma * rcpack::normal_q_inv((i + 0.5) / n));
    return d;
}

struct Run {
    Result res;
    double cpu_s;
    ContactStats st;
    double q6;
};

Run pack_one(const std::vector<double>& d, const Options& o) {
    const std::int64_t n = static_cast<std::int64_t>(d.size());
    std::vector<double> pos(3 * d.size()), r(d.size());
    std::vector<std::uint8_t> rattler(d.size());
    Run run{};
    rcpack::Status s = rcpack::Status::ok;
    run.cpu_s = cpu_ms([&] { s = pack(d.data(), n, o, pos.data(), r.data(), &run.res); }) * 1e-3;
    if (s != rcpack::Status::ok) {
        std::printf("pack failed: status %d\n", static_cast<int>(s));
        return run;
    }
    contact_stats(n, run.res.box, pos.data(), r.data(), 1e-9, &run.st, rattler.data());
    std::int64_t bonds = 0;
    q6_global(n, run.res.box, pos.data(), r.data(), 1.2, nullptr, &run.q6, &bonds);
    return run;
}

const char* stop_name(Stop s) {
    switch (s) {
    case Stop::jammed: return "jammed";
    case Stop::collision_cap: return "collision cap";
    case Stop::wall_cap: return "wall cap";
    case Stop::cancelled: return "cancelled";
    case Stop::time_cap: return "time cap";
    }
    return "?";
}

void print_run(const char* what, const Run& r, std::int64_t n) {
    std::printf("%-22s phi %.5f  p %.2e  %-8s  coll %9lld  wall %6.2f s  cpu %6.2f s  %.2f Mcoll/s (cpu)  Z %.3f  "
                "rattlers %lld  Q6 %.3f\n",
                what, r.res.phi, r.res.pressure, stop_name(r.res.stop),
                static_cast<long long>(r.res.collisions + r.res.collisions_init), r.res.wall_seconds, r.cpu_s,
                (r.res.collisions + r.res.collisions_init) / r.cpu_s * 1e-6, r.st.mean_contacts,
                static_cast<long long>(r.st.rattlers), r.q6);
    (void)n;
}

void mean_sd(const std::vector<double>& x, double& m, double& sd) {
    m = 0;
    for (double v : x) m += v;
    m /= x.size();
    sd = 0;
    for (double v : x) sd += (v - m) * (v - m);
    sd = x.size() > 1 ? std::sqrt(sd / (x.size() - 1)) : 0.0;
}

// Three seeds of one distribution and protocol: phi mean +- sd.
void row(const char* name, const std::vector<double>& d, Options o, double paper, double paper_sd) {
    std::vector<double> phis;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        o.seed = seed;
        const Run r = pack_one(d, o);
        char what[64];
        std::snprintf(what, sizeof what, "  seed %llu", static_cast<unsigned long long>(seed));
        print_run(what, r, static_cast<std::int64_t>(d.size()));
        phis.push_back(r.res.phi);
    }
    double m, sd;
    mean_sd(phis, m, sd);
    if (paper > 0)
        std::printf("%s: phi_3D = %.4f +- %.4f (sd of 3)   paper (KTS): %.4f +- %.4f   difference %+.4f\n", name, m, sd,
                    paper, paper_sd, m - paper);
    else
        std::printf("%s: phi_3D = %.4f +- %.4f (sd of 3)\n", name, m, sd);
}

// 5. Against N: one packing each, as in 1.
void against_n(const Options& def, bool big) {
    std::printf("5. against N: lognormal by number, sigma 0.2, default protocol, seed 1, one packing each\n");
    for (const int n : {1000, 10000, 100000}) {
        if (n == 100000 && !big) break;
        const Run r = pack_one(lognormal(n, 1.0, 0.2), def);
        const double coll = static_cast<double>(r.res.collisions + r.res.collisions_init);
        std::printf("   N %6d  phi %.5f  %-8s  coll %10.0f (%.0f per sphere)  cpu %7.2f s  %.2f Mcoll/s  %.0f bytes per "
                    "sphere  %.1f list entries per sphere\n",
                    n, r.res.phi, stop_name(r.res.stop), coll, coll / n, r.cpu_s, coll / r.cpu_s * 1e-6,
                    static_cast<double>(r.res.bytes) / n, r.res.mean_neighbours);
    }
    std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    bool row2 = false, rates = true, only1 = false, big = false, sizes = false;
    for (int k = 1; k < argc; ++k) {
        if (!std::strcmp(argv[k], "row2")) row2 = true;
        else if (!std::strcmp(argv[k], "norates")) rates = false;
        else if (!std::strcmp(argv[k], "only1")) only1 = true;
        else if (!std::strcmp(argv[k], "big")) big = true;
        else if (!std::strcmp(argv[k], "sizes")) sizes = true;
    }
    const Options def;
    std::printf("protocol: phi_init %.2f, Gamma %.3g, p_max %.0e, renormalisation every %.0f n collisions, skin %.2f\n\n",
                def.phi_init, def.growth_rate, def.pressure_max, def.renorm_interval, def.skin);
    if (sizes) {
        against_n(def, big);
        return 0;
    }

    // 1. Speed and memory.
    {
        const std::vector<double> d = lognormal(1000, 1.0, 0.2);
        const Run r = pack_one(d, def);
        std::printf("1. 1000 spheres, lognormal by number, sigma 0.2 (D %.3f..%.3f), seed 1:\n", d.back(), d.front());
        print_run("", r, 1000);
        std::printf("   memory %.0f bytes per sphere (%lld bytes), %.1f list entries per sphere, %lld transfers, "
                    "%lld full list rebuilds, %lld renormalisations\n\n",
                    static_cast<double>(r.res.bytes) / 1000, static_cast<long long>(r.res.bytes), r.res.mean_neighbours,
                    static_cast<long long>(r.res.transfers), static_cast<long long>(r.res.rebuilds),
                    static_cast<long long>(r.res.renormalisations));
    }
    // 1b. Size ratio 100 (correctness is a unit test; here its cost): 500
    // spheres of D = 100 and 500 of D = 1, the small ones rattling in the
    // large ones' holes.
    {
        std::vector<double> d(1000, 100.0);
        for (int i = 0; i < 500; ++i) d[2 * i + 1] = 1.0;
        const Run r = pack_one(d, def);
        std::printf("1b. size ratio 100: 500 spheres D = 100, 500 D = 1, seed 1:\n");
        print_run("", r, 1000);
        std::printf("   memory %.0f bytes per sphere, %.1f list entries per sphere, max overlap %.1e\n\n",
                    static_cast<double>(r.res.bytes) / 1000, r.res.mean_neighbours, r.st.max_overlap);
    }
    if (only1) return 0;

    // 2. Table 2 row 1.
    std::printf("2. Table 2 row 1: 1024 monodisperse spheres, phi_init 0.2\n");
    row("   row 1", std::vector<double>(1024, 1.0), def, 0.6426, 0.0005);
    std::printf("\n");
    // 3. Growth rate.
    if (rates) {
        std::printf("3. phi against the growth rate Gamma (1024 monodisperse, 3 seeds each)\n");
        for (double g : {0.1, 0.03, 0.01, 0.003}) {
            Options o = def;
            o.growth_rate = g;
            char name[64];
            std::snprintf(name, sizeof name, "   Gamma %-6g", g);
            row(name, std::vector<double>(1024, 1.0), o, 0, 0);
        }
        std::printf("\n");
    }
    // 4. Table 2 row 2.
    if (row2) {
        const double sigma = 0.3;
        std::printf("4. Table 2 row 2: 2048 spheres, lognormal by volume, d43 = 1, sigma 0.3\n");
        row("   row 2", lognormal(2048, std::exp(-3.5 * sigma * sigma), sigma), def, 0.6671, 0.0006);
    }
    against_n(def, big);
    return 0;
}
