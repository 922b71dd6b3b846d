// SPDX-License-Identifier: MIT
// bench/packed_line: a picture of one packed line (rcp_pack_positions) for a
// bimodal mixture: the rods as bars on the periodic line, shaded by length.
// Usage: packed_line [N (150)] [out_prefix (packed_line)]
// Mixture: lognormals d43 = 1 (sigma 0.1) and d43 = 4 (sigma 0.1), equal
// volumes. The line is cut into 3 rows for the picture.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rcpack.h"

int main(int argc, char** argv) {
    const long long n = argc > 1 ? std::atoll(argv[1]) : 150;
    const std::string prefix = argc > 2 ? argv[2] : "packed_line";
    rcp_dist* d = nullptr;
    int s = rcp_dist_create(&d);
    if (!s) s = rcp_dist_add_lognormal(d, 1.0, 0.1, 0.5);
    if (!s) s = rcp_dist_add_lognormal(d, 4.0, 0.1, 0.5);
    std::vector<double> rods(n), left(n);
    double line = 0.0, phi = 0.0, phi2 = 0.0;
    if (!s) s = rcp_rods(d, n, rods.data());
    if (!s) s = rcp_pack_positions(n, rods.data(), RCPACK_GAP_FRACTION, left.data(), &line, &phi);
    if (!s) s = rcp_phi(d, n, &phi2);
    rcp_dist_destroy(d);
    if (s) {
        std::printf("error: %s\n", rcp_strerror(s));
        return 1;
    }
    const int rows = 3;
    const double row_len = line / rows;
    FILE* dat = std::fopen((prefix + ".dat").c_str(), "w");
    if (!dat) return 1;
    // x_center y_center half_width half_height length (rods crossing a row end are split).
    for (long long i = 0; i < n; ++i) {
        double a = left[i], b = left[i] + rods[i];
        while (a < b) {
            const int row = static_cast<int>(a / row_len) % rows;
            const double row_end = (static_cast<int>(a / row_len) + 1) * row_len;
            const double e = b < row_end ? b : row_end;
            const double x0 = a - static_cast<int>(a / row_len) * row_len, x1 = x0 + (e - a);
            std::fprintf(dat, "%.9g %d %.9g 0.3 %.9g\n", 0.5 * (x0 + x1), rows - 1 - row, 0.5 * (x1 - x0), rods[i]);
            a = e;
            if (a >= line) a -= line, b -= line;  // periodic: the tail of the last rod wraps to 0
        }
    }
    std::fclose(dat);
    std::printf("packed_line: N = %lld rods, line length %.4f, phi = %.6f (rcp_phi: %.6f)\n", n, line, phi, phi2);
    const std::string gpf = prefix + ".gp";
    FILE* g = std::fopen(gpf.c_str(), "w");
    if (!g) return 1;
    std::fprintf(g,
                 "set terminal pngcairo size 1000,300 font ',10'\nset output '%s.png'\n"
                 "set title 'rcp\\_pack\\_positions: %lld rods, d_{43} = 1 and 4 ("
                 "sigma = 0.1, equal volumes), phi = %.4f, line cut into %d rows'\n"
                 "set xrange [0:%.6g]; set yrange [-0.6:%d.6]; unset ytics; set xlabel 'position on the periodic line'\n"
                 "set palette defined (0 '#d0e4ff', 1 '#08306b'); set cblabel 'rod length'\n"
                 "plot '%s.dat' using 1:2:3:4:5 with boxxyerror fs solid 1.0 border lc 'black' lw 0.3 lc palette notitle\n",
                 prefix.c_str(), n, phi, rows, row_len, rows - 1, prefix.c_str());
    std::fclose(g);
    if (std::system(("gnuplot " + gpf + " 2>&1").c_str()) != 0) std::printf("gnuplot failed or missing\n");
    return 0;
}
