// SPDX-License-Identifier: MIT
// rcp_pack of the same rods in several builds of librcpack, side by side in
// one process: each build is opened with dlopen (RTLD_LOCAL, so each keeps
// its own symbols) and, in every repeat, each build packs the rods of one
// lognormal at sigma = 0 and at sigma = 3 in turn. For comparing a change to
// the packer with the build before it on a machine whose speed drifts.
//
//   ./build/bench/ab_pack N REPEATS BUILD_DIR...   (each holding librcpack.so)
//
// Prints per build the median ns per rod at both sigmas, their ratio, and
// phi at sigma = 3 (which must agree between builds). The rods come from the
// first build.
#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {
using pack_fn = int (*)(std::int64_t, const double*, double, double*);
using create_fn = int (*)(void**);
using destroy_fn = void (*)(void*);
using add_fn = int (*)(void*, double, double, double);
using rods_fn = int (*)(const void*, std::int64_t, double*);

template <class F>
F symbol(void* lib, const char* name) {
    void* s = dlsym(lib, name);
    if (!s) {
        std::fprintf(stderr, "%s: %s\n", name, dlerror());
        std::exit(1);
    }
    return reinterpret_cast<F>(s);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: %s N REPEATS BUILD_DIR...\n", argv[0]);
        return 2;
    }
    const long n = std::atol(argv[1]);
    const int repeats = std::atoi(argv[2]);
    if (n < 1 || repeats < 1) return 2;
    const int builds = argc - 3;
    std::vector<void*> libs;
    for (int b = 0; b < builds; ++b) {
        const std::string path = std::string(argv[3 + b]) + "/librcpack.so";
        void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!lib) {
            std::fprintf(stderr, "%s\n", dlerror());
            return 1;
        }
        libs.push_back(lib);
    }
    const double sigmas[2] = {0.0, 3.0};
    const double f = 0.7654;  // RCPACK_GAP_FRACTION
    std::vector<double> rods[2];
    for (int k = 0; k < 2; ++k) {
        void* d = nullptr;
        rods[k].resize(static_cast<std::size_t>(n));
        if (symbol<create_fn>(libs[0], "rcp_dist_create")(&d) != 0 ||
            symbol<add_fn>(libs[0], "rcp_dist_add_lognormal")(d, 1.0, sigmas[k], 1.0) != 0 ||
            symbol<rods_fn>(libs[0], "rcp_rods")(d, n, rods[k].data()) != 0)
            return 1;
        symbol<destroy_fn>(libs[0], "rcp_dist_destroy")(d);
    }
    std::vector<std::vector<double>> ns(2 * static_cast<std::size_t>(builds));
    std::vector<double> phi(2 * static_cast<std::size_t>(builds));
    for (int r = 0; r < repeats; ++r)
        for (int b = 0; b < builds; ++b)
            for (int k = 0; k < 2; ++k) {
                const pack_fn pack = symbol<pack_fn>(libs[b], "rcp_pack");
                const auto t0 = std::chrono::steady_clock::now();
                if (pack(n, rods[k].data(), f, &phi[2 * b + k]) != 0) return 1;
                const auto t1 = std::chrono::steady_clock::now();
                ns[2 * b + k].push_back(std::chrono::duration<double>(t1 - t0).count() * 1e9 / static_cast<double>(n));
            }
    std::printf("N = %ld, medians of %d, ns per rod\n%-28s %8s %8s %7s  %s\n", n, repeats, "build", "sigma 0",
                "sigma 3", "ratio", "phi at sigma 3");
    for (int b = 0; b < builds; ++b) {
        const double s0 = median(ns[2 * b]), s3 = median(ns[2 * b + 1]);
        std::printf("%-28s %8.2f %8.2f %6.2fx  %.17g\n", argv[3 + b], s0, s3, s3 / s0, phi[2 * b + 1]);
    }
    return 0;
}
