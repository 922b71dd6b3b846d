// SPDX-License-Identifier: MIT
// bench/fig6: the paper's Fig. 6. Tridisperse monodisperse mixtures d1 < d2 <
// d3: the largest phi_RP over all compositions (rcp_optimize_shares) on a
// log-spaced grid of (d2/d1, d3/d1) in [1, R]^2, R = 100 by default (the
// paper's whole range, with its bold contours at 0.85 and 0.9).
//
// Usage: fig6 [--grid G (20)] [--n N (16000)] [--max-ratio R (100)] [--out PREFIX (fig6)]
//             [-j THREADS] [--launcher "mpirun -np 2"] [--rcpack PATH] [--no-plot | --replot]
//
// A thin user of rcpack batch: it writes the grid as optimize jobs
// (PREFIX_jobs.jsonl), runs `[LAUNCHER] rcpack batch` on them (threads,
// and under an MPI launcher the ranks; --resume if an earlier run was cut
// short), and turns the rows into PREFIX.csv (one row per grid point) and,
// with gnuplot, PREFIX.png (contours every 0.01, bold every 0.05). The CSV
// is byte-identical however the batch was spread (tests/reference). Prints
// the wall time. --replot: draw PREFIX.csv again, nothing computed.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "rcpack.h"

#ifndef RCPACK_CLI_PATH
#define RCPACK_CLI_PATH "rcpack"
#endif

namespace {

struct Point {
    double phi = 0.0, x[3] = {0, 0, 0};
    bool ok = false;
};

// "a;b;c" -> 3 doubles.
bool parse_shares(const std::string& s, double x[3]) {
    return std::sscanf(s.c_str(), "%lf;%lf;%lf", &x[0], &x[1], &x[2]) == 3;
}

// The fields of a batch row whose id, status and numbers hold no quotes
// (ok rows: empty warnings and message).
std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> f(1);
    for (char c : line) {
        if (c == ',') f.emplace_back();
        else if (c != '\n') f.back() += c;
    }
    return f;
}

}  // namespace

int main(int argc, char** argv) {
    int grid = 20;
    std::int64_t n = 16000;
    double max_ratio = 100.0;
    std::string prefix = "fig6", launcher, rcpack = RCPACK_CLI_PATH, threads;
    bool plot = true, replot = false;
    for (int a = 1; a < argc; ++a) {
        const bool more = a + 1 < argc;
        if (!std::strcmp(argv[a], "--grid") && more) grid = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "--n") && more) n = std::atoll(argv[++a]);
        else if (!std::strcmp(argv[a], "--max-ratio") && more) max_ratio = std::atof(argv[++a]);
        else if (!std::strcmp(argv[a], "--out") && more) prefix = argv[++a];
        else if (!std::strcmp(argv[a], "-j") && more) threads = argv[++a];
        else if (!std::strcmp(argv[a], "--launcher") && more) launcher = argv[++a];
        else if (!std::strcmp(argv[a], "--rcpack") && more) rcpack = argv[++a];
        else if (!std::strcmp(argv[a], "--no-plot")) plot = false;
        else if (!std::strcmp(argv[a], "--replot")) replot = true;
        else {
            std::fprintf(stderr, "usage: fig6 [--grid G] [--n N] [--max-ratio R] [--out PREFIX] [-j THREADS] "
                                 "[--launcher CMD] [--rcpack PATH] [--no-plot | --replot]\n");
            return 2;
        }
    }
    if (grid < 2 || n < 1 || !(max_ratio > 1.0)) return 2;

    std::vector<double> ratio(grid);
    for (int i = 0; i < grid; ++i) ratio[i] = std::pow(max_ratio, double(i) / (grid - 1));
    const int points = grid * grid;
    std::vector<Point> all(points);
    const std::string csv_path = prefix + ".csv";
    double seconds = 0.0;

    if (replot) {
        FILE* in = std::fopen(csv_path.c_str(), "r");
        char line[512];
        int p = 0;
        if (!in || !std::fgets(line, sizeof line, in)) return 1;
        double a, b;
        while (p < points && std::fgets(line, sizeof line, in)) {
            Point& r = all[p++];
            if (std::sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf", &a, &b, &r.phi, &r.x[0], &r.x[1], &r.x[2]) != 6) return 1;
            r.ok = true;
        }
        std::fclose(in);
        if (p != points) return 1;
    } else {
        // The jobs: point p = i + grid * j is (d2, d3) = (ratio[i], ratio[j]).
        const std::string jobs = prefix + "_jobs.jsonl", rows = prefix + "_batch.csv";
        FILE* f = std::fopen(jobs.c_str(), "w");
        if (!f) {
            std::perror(jobs.c_str());
            return 1;
        }
        for (int p = 0; p < points; ++p)
            std::fprintf(f,
                         "{\"id\": \"p%d\", \"task\": \"optimize\", \"n\": %lld, \"components\": [{\"kind\": "
                         "\"mono\", \"d\": 1}, {\"kind\": \"mono\", \"d\": %.17g}, {\"kind\": \"mono\", \"d\": "
                         "%.17g}]}\n",
                         p, static_cast<long long>(n), ratio[p % grid], ratio[p / grid]);
        std::fclose(f);
        // An earlier run's rows of the same jobs are kept (--resume); a
        // different grid or N is a different input, which --resume refuses:
        // then start again.
        FILE* old = std::fopen(rows.c_str(), "r");
        const bool resume = old != nullptr;
        if (old) std::fclose(old);
        std::string cmd = (launcher.empty() ? "" : launcher + " ") + "'" + rcpack + "' batch '" + jobs + "' -o '" +
                          rows + "' --no-progress" + (threads.empty() ? "" : " -j " + threads);
        const auto t0 = std::chrono::steady_clock::now();
        int rc = std::system((cmd + (resume ? " --resume" : "")).c_str());
        if (resume && rc != 0) rc = std::system((cmd + " --overwrite").c_str());
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (rc != 0) {
            std::fprintf(stderr, "fig6: rcpack batch failed (%d): %s\n", rc, cmd.c_str());
            return 1;
        }
        FILE* in = std::fopen(rows.c_str(), "r");
        if (!in) {
            std::perror(rows.c_str());
            return 1;
        }
        char buf[4096];
        int line = 0;
        while (std::fgets(buf, sizeof buf, in)) {
            if (++line <= 2) continue;  // the run's '#' line, the column names
            const auto fields = split(buf);
            int p = -1;
            if (fields.size() < 8 || std::sscanf(fields[0].c_str(), "p%d", &p) != 1 || p < 0 || p >= points) continue;
            Point& r = all[p];
            r.ok = fields[2] == "ok" && parse_shares(fields[7], r.x);
            r.phi = r.ok ? std::strtod(fields[3].c_str(), nullptr) : 0.0;
        }
        std::fclose(in);
    }

    int failures = 0;
    FILE* csv = std::fopen((csv_path + (replot ? ".tmp" : "")).c_str(), "w");
    if (!csv) {
        std::perror("csv");
        return 1;
    }
    std::fprintf(csv, "d2_over_d1,d3_over_d1,phi_max,x1,x2,x3\n");
    double max_asym = 0.0, best = 0.0;
    int best_p = 0;
    for (int p = 0; p < points; ++p) {
        const Point& r = all[p];
        if (!r.ok) {
            std::printf("point %d: no result\n", p);
            ++failures;
        }
        std::fprintf(csv, "%.10g,%.10g,%.12f,%.10f,%.10f,%.10f\n", ratio[p % grid], ratio[p / grid], r.phi, r.x[0],
                     r.x[1], r.x[2]);
        const int t = (p % grid) * grid + p / grid;  // (a, b) and (b, a) are the same set of sizes
        max_asym = std::fmax(max_asym, std::fabs(r.phi - all[t].phi));
        if (r.phi > best) best = r.phi, best_p = p;
    }
    std::fclose(csv);
    if (replot) std::remove((csv_path + ".tmp").c_str());
    std::printf("fig6: %d x %d grid to ratio %g, N = %lld, rcpack batch%s%s%s: %.1f s; largest phi %.6f at d = (1, "
                "%.4g, %.4g); max |phi(a,b) - phi(b,a)| = %.2e\n",
                grid, grid, max_ratio, static_cast<long long>(n), threads.empty() ? "" : " -j ",
                threads.c_str(), launcher.empty() ? "" : (" under " + launcher).c_str(), seconds, best,
                ratio[best_p % grid], ratio[best_p / grid], max_asym);
    if (plot) {
        // In log10 coordinates the grid is uniform: an image plus contour
        // lines (computed by gnuplot into tables), all in 2-D.
        const std::string dat = prefix + ".dat";
        FILE* f = std::fopen(dat.c_str(), "w");
        for (int j = 0; f && j < grid; ++j) {
            for (int i = 0; i < grid; ++i)
                std::fprintf(f, "%.10g %.10g %.12f\n", std::log10(ratio[i]), std::log10(ratio[j]),
                             all[j * grid + i].phi);
            std::fprintf(f, "\n");
        }
        if (f) std::fclose(f);
        const std::string gpf = prefix + ".gp";
        FILE* g = std::fopen(gpf.c_str(), "w");
        if (g) {
            const double top = std::log10(max_ratio);
            std::fprintf(g,
                         "set contour base; unset surface; set view map\n"
                         "set cntrparam linear levels incremental 0.64,0.01,0.95\n"
                         "set table '%s_c1.dat'; splot '%s' using 1:2:3 with lines; unset table\n"
                         "set cntrparam levels incremental 0.65,0.05,0.95\n"
                         "set table '%s_c2.dat'; splot '%s' using 1:2:3 with lines; unset table\n"
                         "set terminal pngcairo size 720,640\n"
                         "set output '%s.png'\n"
                         "set xrange [0:%g]; set yrange [0:%g]; set size square\n"
                         "set xtics (\"1\" 0, \"2\" log10(2), \"5\" log10(5), \"10\" 1, \"20\" log10(20), "
                         "\"50\" log10(50), \"100\" 2)\n"
                         "set ytics (\"1\" 0, \"2\" log10(2), \"5\" log10(5), \"10\" 1, \"20\" log10(20), "
                         "\"50\" log10(50), \"100\" 2)\n"
                         "set palette rgbformulae 33,13,10; set cblabel 'max phi_{RP}'\n"
                         "set xlabel 'd_2 / d_1'; set ylabel 'd_3 / d_1'; set key off\n"
                         "set title \"Fig. 6: max phi_{RP} over compositions (N = %lld, %d x %d)\\n"
                         "contours every 0.01, bold every 0.05 (0.65 ... 0.90)\"\n"
                         "plot '%s' using 1:2:3 with image, '%s_c1.dat' using 1:2 with lines lc 'black' "
                         "lw 0.6, '%s_c2.dat' using 1:2 with lines lc 'black' lw 2.5\n",
                         prefix.c_str(), dat.c_str(), prefix.c_str(), dat.c_str(), prefix.c_str(), top, top,
                         static_cast<long long>(n), grid, grid, dat.c_str(), prefix.c_str(), prefix.c_str());
            std::fclose(g);
        }
        const std::string gp = "gnuplot " + gpf + " 2>&1 && rm -f " + prefix + "_c1.dat " + prefix + "_c2.dat";
        if (std::system(gp.c_str()) != 0) std::printf("gnuplot failed or missing: no %s.png\n", prefix.c_str());
    }
    return failures ? 1 : 0;
}
