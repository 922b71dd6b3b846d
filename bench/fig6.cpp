// bench/fig6: the paper's Fig. 6. Tridisperse monodisperse mixtures d1 < d2 <
// d3: the largest phi_RP over all compositions (rcp_optimize_shares) on a
// log-spaced grid of (d2/d1, d3/d1) in [1, 10]^2.
//
// Usage: fig6 [--grid G (20)] [--n N (16000)] [--out PREFIX (fig6)] [--no-plot | --replot]
// (--replot: read PREFIX.csv of an earlier run of the same G and N, draw only)
// Writes PREFIX.csv (one row per grid point, independent of how the points
// were distributed) and, with gnuplot, PREFIX.png (contours every 0.01, bold
// at 0.65, 0.70, ...). Prints the wall time and the number of workers.
//
// Grid points run in parallel with OpenMP threads (dynamic schedule; the
// kernel is reentrant). Built with MPI (RCPACK_WITH_MPI), the same program
// under `mpirun -np P` deals the points round-robin to the P ranks (each with
// its OpenMP threads) and rank 0 collects them: the CSV is bit-identical to a
// run on one process, since each point's optimization is deterministic.
// Without mpirun it runs as one process and does not initialise MPI.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "rcpack.h"

#ifdef _OPENMP
#include <omp.h>
#endif
#if RCPACK_WITH_MPI
#include <mpi.h>
#endif

namespace {

struct Point {
    double phi, x[3], size;
    double evals, status;  // doubles: one MPI reduction for everything
};

bool under_mpirun() {
    // Set by Open MPI's mpirun (and PMIx/PMI launchers) in every rank.
    return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
}

}  // namespace

int main(int argc, char** argv) {
    int grid = 20;
    std::int64_t n = 16000;
    std::string prefix = "fig6";
    bool plot = true, replot = false;  // replot: read PREFIX.csv, only draw
    for (int a = 1; a < argc; ++a) {
        if (!std::strcmp(argv[a], "--grid") && a + 1 < argc)
            grid = std::atoi(argv[++a]);
        else if (!std::strcmp(argv[a], "--n") && a + 1 < argc)
            n = std::atoll(argv[++a]);
        else if (!std::strcmp(argv[a], "--out") && a + 1 < argc)
            prefix = argv[++a];
        else if (!std::strcmp(argv[a], "--no-plot"))
            plot = false;
        else if (!std::strcmp(argv[a], "--replot"))
            replot = true;
        else {
            std::fprintf(stderr, "usage: fig6 [--grid G] [--n N] [--out PREFIX] [--no-plot | --replot]\n");
            return 2;
        }
    }
    if (grid < 2 || n < 1) return 2;

    int rank = 0, size = 1;
#if RCPACK_WITH_MPI
    const bool mpi = under_mpirun();
    if (mpi) {
        MPI_Init(&argc, &argv);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
    }
#endif
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif

    std::vector<double> ratio(grid);
    for (int i = 0; i < grid; ++i) ratio[i] = std::pow(10.0, double(i) / (grid - 1));
    const int points = grid * grid;
    std::vector<Point> local(points, Point{0, {0, 0, 0}, 0, 0, 0});
    std::vector<int> mine;
    for (int p = rank; p < points; p += size) mine.push_back(p);

    if (replot) {
        FILE* in = std::fopen((prefix + ".csv").c_str(), "r");
        char line[512];
        int p = 0;
        if (!in || !std::fgets(line, sizeof line, in)) return 1;
        double a, b;
        while (p < points && std::fgets(line, sizeof line, in)) {
            Point& r = local[p++];
            if (std::sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &a, &b, &r.phi, &r.x[0], &r.x[1], &r.x[2],
                            &r.evals, &r.size) != 8)
                return 1;
        }
        std::fclose(in);
        if (p != points) return 1;
        mine.clear();
    }
    const double ms = time_ms([&] {
#pragma omp parallel for schedule(dynamic, 1)
        for (std::size_t q = 0; q < mine.size(); ++q) {
            const int p = mine[q];
            const double d43[3] = {1.0, ratio[p % grid], ratio[p / grid]};
            Point& r = local[p];
            std::int64_t ev = 0;
            const int s = rcp_optimize_shares(3, d43, nullptr, nullptr, nullptr, n, r.x, &r.phi, &ev, &r.size);
            r.evals = static_cast<double>(ev);
            r.status = s;
        }
    });

    std::vector<Point> all = local;
#if RCPACK_WITH_MPI
    if (mpi) {
        // Each point is filled by exactly one rank, zeros elsewhere: the sum is exact.
        const int count = points * static_cast<int>(sizeof(Point) / sizeof(double));
        MPI_Reduce(local.data(), all.data(), count, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
    }
#endif
    int failures = 0;
    if (rank == 0) {
        FILE* csv = std::fopen((prefix + (replot ? ".csv.tmp" : ".csv")).c_str(), "w");
        if (!csv) {
            std::perror("csv");
            return 1;
        }
        std::fprintf(csv, "d2_over_d1,d3_over_d1,phi_max,x1,x2,x3,evaluations,simplex_size\n");
        double max_asym = 0.0, total_evals = 0.0;
        for (int p = 0; p < points; ++p) {
            const Point& r = all[p];
            if (r.status != 0) {
                std::printf("point %d: %s\n", p, rcp_strerror(static_cast<int>(r.status)));
                ++failures;
            }
            total_evals += r.evals;
            std::fprintf(csv, "%.10g,%.10g,%.12f,%.10f,%.10f,%.10f,%.0f,%.3e\n", ratio[p % grid], ratio[p / grid],
                         r.phi, r.x[0], r.x[1], r.x[2], r.evals, r.size);
            // (a, b) and (b, a) are the same set of sizes.
            const int t = (p % grid) * grid + p / grid;
            max_asym = std::fmax(max_asym, std::fabs(r.phi - all[t].phi));
        }
        std::fclose(csv);
        if (replot) std::remove((prefix + ".csv.tmp").c_str());
        std::printf("fig6: %d x %d grid, N = %lld, %d process(es) x %d thread(s): %.1f s, %.0f evaluations "
                    "(%.0f per point), max |phi(a,b) - phi(b,a)| = %.2e\n",
                    grid, grid, static_cast<long long>(n), size, threads, ms / 1000.0, total_evals,
                    total_evals / points, max_asym);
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
                const char* tics = "(\"1\" 0, \"1.5\" log10(1.5), \"2\" log10(2), \"3\" log10(3), "
                                   "\"5\" log10(5), \"7\" log10(7), \"10\" 1)";
                std::fprintf(g,
                             "set contour base; unset surface; set view map\n"
                             "set cntrparam linear levels incremental 0.64,0.01,0.95\n"
                             "set table '%s_c1.dat'; splot '%s' using 1:2:3 with lines; unset table\n"
                             "set cntrparam levels incremental 0.65,0.05,0.95\n"
                             "set table '%s_c2.dat'; splot '%s' using 1:2:3 with lines; unset table\n"
                             "set terminal pngcairo size 720,640\n"
                             "set output '%s.png'\n"
                             "set xrange [0:1]; set yrange [0:1]; set size square\n"
                             "set xtics %s; set ytics %s\n"
                             "set palette rgbformulae 33,13,10; set cblabel 'max phi_{RP}'\n"
                             "set xlabel 'd_2 / d_1'; set ylabel 'd_3 / d_1'; set key off\n"
                             "set title \"Fig. 6: max phi_{RP} over compositions (N = %lld, %d x %d)\\n"
                             "contours every 0.01, bold at 0.65, 0.70, 0.75, 0.80\"\n"
                             "plot '%s' using 1:2:3 with image, '%s_c1.dat' using 1:2 with lines lc 'black' "
                             "lw 0.6, '%s_c2.dat' using 1:2 with lines lc 'black' lw 2.5\n",
                             prefix.c_str(), dat.c_str(), prefix.c_str(), dat.c_str(), prefix.c_str(), tics, tics,
                             static_cast<long long>(n), grid, grid, dat.c_str(), prefix.c_str(), prefix.c_str());
                std::fclose(g);
            }
            const std::string gp = "gnuplot " + gpf + " 2>&1 && rm -f " + prefix + "_c1.dat " + prefix + "_c2.dat";
            if (std::system(gp.c_str()) != 0) std::printf("gnuplot failed or missing: no %s.png\n", prefix.c_str());
        }
    }
#if RCPACK_WITH_MPI
    if (mpi) MPI_Finalize();
#endif
    return failures ? 1 : 0;
}
