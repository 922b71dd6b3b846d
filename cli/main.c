/* rcpack: the command line of librcpack. Uses only include/rcpack.h; the
 * argument parsing is cli_args.c, what the commands share cli_common.c, the
 * commands optimize and viscosity cmd_design.c, batch cmd_batch.c; phi is
 * here. */
#define _XOPEN_SOURCE 700 /* realpath, mkstemp, fchmod */

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli_args.h"
#include "cli_common.h"
#include "cmd_batch.h"
#include "cmd_design.h"
#include "rcpack.h"

/* An output file (--rods, --positions). A regular file (or a new one) is
 * written to a temporary next to it and renamed over it only when the run
 * succeeds, so that a failed run leaves whatever was there before; a device
 * or FIFO, or a path under /dev or /proc (/dev/stdout), is written in place. */
struct output_file {
    const char *option, *path;
    char *dest; /* where the file lands: the resolved path (malloc'd) */
    char *tmp;  /* the temporary written, renamed onto dest on success; NULL: in place */
    FILE *fp;
};

/* The resolved destination of path: realpath of the file if it exists (a
 * symlink's target), else of its directory joined with its name. NULL if
 * the directory does not resolve. */
static char *destination(const char *path) {
    char *real = realpath(path, NULL);
    if (real) return real;
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    char *dir;
    if (!slash) {
        dir = realpath(".", NULL);
    } else {
        const size_t len = slash == path ? 1 : (size_t)(slash - path);
        char *d = malloc(len + 1);
        if (!d) return NULL;
        memcpy(d, path, len);
        d[len] = '\0';
        dir = realpath(d, NULL);
        free(d);
    }
    if (!dir) return NULL;
    char *out = malloc(strlen(dir) + strlen(base) + 2);
    if (out) sprintf(out, "%s%s%s", dir, strcmp(dir, "/") ? "/" : "", base);
    free(dir);
    return out;
}

/* Opens the file and writes its first line at once, so that a file that
 * cannot be written (a directory, /dev/full, /proc/version) is reported as a
 * bad argument before any computation. */
static int open_output(struct output_file *f, const char *option, const char *path, const char *first_line,
                       int64_t n) {
    char shown[CLI_SHOWN_SIZE];
    memset(f, 0, sizeof *f);
    f->option = option;
    f->path = path;
    if (!path) return 1;
    cli_printable(path, shown, sizeof shown);
    struct stat st;
    const int exists = stat(path, &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) {
        fprintf(stderr, "rcpack: %s '%s': is a directory\n", option, shown);
        return 0;
    }
    /* In place, appending: devices and FIFOs, and anything named under /dev
     * or /proc (/dev/stdout of a shell redirected to a file resolves to that
     * regular file, which must be written through at its end, neither
     * replaced nor truncated under the shell's feet). */
    if ((exists && !S_ISREG(st.st_mode)) || !strncmp(path, "/dev/", 5) || !strncmp(path, "/proc/", 6)) {
        f->fp = fopen(path, "a");
    } else {
        f->dest = destination(path);
        f->tmp = f->dest ? malloc(strlen(f->dest) + sizeof ".rcpack-XXXXXX") : NULL;
        int fd = -1;
        if (f->tmp) {
            sprintf(f->tmp, "%s.rcpack-XXXXXX", f->dest);
            fd = mkstemp(f->tmp);
        } else {
            errno = f->dest ? ENOMEM : errno;
        }
        if (fd >= 0) {
            mode_t mask = umask(0);
            umask(mask);
            if (fchmod(fd, exists ? (st.st_mode & 07777) : (0666 & ~mask)) != 0) { /* mkstemp made it 0600 */
            }
            f->fp = fdopen(fd, "w");
            if (!f->fp) {
                const int e = errno;
                close(fd);
                remove(f->tmp);
                errno = e;
            }
        }
        if (!f->fp) {
            free(f->tmp);
            f->tmp = NULL;
        }
    }
    if (!f->fp) {
        fprintf(stderr, "rcpack: %s '%s': cannot open for writing: %s\n", option, shown, strerror(errno));
        free(f->dest);
        f->dest = NULL;
        return 0;
    }
    errno = 0;
    if (fprintf(f->fp, first_line, (long long)n) < 0 || fflush(f->fp) != 0) {
        const int e = errno;
        fclose(f->fp);
        f->fp = NULL;
        if (f->tmp) remove(f->tmp);
        free(f->tmp);
        free(f->dest);
        f->tmp = f->dest = NULL;
        fprintf(stderr, "rcpack: %s '%s': cannot write: %s\n", option, shown, strerror(e ? e : EIO));
        return 0;
    }
    return 1;
}

/* Closes; unless discard (or the writing failed), moves the temporary onto
 * the destination. A file written in place (a device) is never removed. */
static int close_output(struct output_file *f, int discard) {
    if (!f->fp) return 1;
    char shown[CLI_SHOWN_SIZE];
    cli_printable(f->path, shown, sizeof shown);
    int ok = !ferror(f->fp);
    ok = (fclose(f->fp) == 0) && ok;
    f->fp = NULL;
    const int e = errno;
    if (f->tmp) {
        if (ok && !discard && rename(f->tmp, f->dest) != 0) ok = 0;
        if (!ok || discard) remove(f->tmp);
    }
    if (!ok && !discard) fprintf(stderr, "rcpack: %s '%s': write failed: %s\n", f->option, shown, strerror(errno ? errno : e));
    free(f->tmp);
    free(f->dest);
    f->tmp = f->dest = NULL;
    return ok;
}

int main(int argc, char **argv) {
    struct cli_options opt;
    char err[CLI_ERROR_SIZE];
    if (argc >= 2 && !strcmp(argv[1], "batch")) return cmd_batch(argc, argv);
    if (cli_parse(argc, argv, &opt, err) != 0) {
        fprintf(stderr, "rcpack: %s\n", err);
        return EXIT_USAGE;
    }
    if (opt.action == CLI_HELP) {
        for (const char *const *part = cli_usage; *part; ++part) fputs(*part, stdout);
        cli_free(&opt);
        return flush_stdout();
    }
    if (opt.action == CLI_VERSION) {
        int a = 0, b = 0, c = 0;
        rcp_version(&a, &b, &c);
        printf("rcpack %d.%d.%d\n", a, b, c);
        cli_free(&opt);
        return flush_stdout();
    }
    if (opt.action == CLI_OPTIMIZE || opt.action == CLI_VISCOSITY) {
        const int status = opt.action == CLI_OPTIMIZE ? cmd_optimize(&opt) : cmd_viscosity(&opt);
        cli_free(&opt);
        return status;
    }

    int status = EXIT_FAILED;
    rcp_dist *d = NULL;
    rcp_psd_info *infos = NULL;
    struct phi_result res;
    double *rods = NULL, *left = NULL;
    struct output_file rods_file = {0}, positions_file = {0};
    struct progress progress;
    progress.running = 0;
    int s;

    /* --rods and --positions landing on one file (./x and x, a symlink). */
    if (opt.rods_path && opt.positions_path) {
        char *a = destination(opt.rods_path), *b = destination(opt.positions_path);
        const int same = a && b && !strcmp(a, b);
        free(a);
        free(b);
        if (same) {
            char shown[CLI_SHOWN_SIZE];
            fprintf(stderr, "rcpack: --rods and --positions name the same file '%s'\n",
                    cli_printable(opt.positions_path, shown, sizeof shown));
            cli_free(&opt);
            return EXIT_USAGE;
        }
    }
    /* Unwritable files are bad arguments: found before any computation. */
    if (!open_output(&rods_file, "--rods", opt.rods_path, "# rcpack rods (Eq. 24): N = %lld, longest first\n",
                     opt.n) ||
        !open_output(&positions_file, "--positions", opt.positions_path,
                     "# rcpack positions: N = %lld rods, longest first (the order of --rods)\n", opt.n)) {
        status = EXIT_USAGE;
        goto done;
    }
    infos = calloc(opt.n_components, sizeof *infos);
    if (!infos) {
        fprintf(stderr, "rcpack: out of memory\n");
        goto done;
    }
    if ((status = build_distribution(&opt, &d, infos)) != 0) goto done;
    status = EXIT_FAILED;

    progress_start(&progress);
    const int need_rods = opt.rods_path || opt.positions_path;
    double line_length = 0.0;
    if (need_rods) { /* fixed N (cli_parse made sure) */
        rods = malloc((size_t)opt.n * sizeof *rods);
        if (opt.positions_path) left = malloc((size_t)opt.n * sizeof *left);
        if (!rods || (opt.positions_path && !left)) {
            progress_stop(&progress);
            fprintf(stderr, "rcpack: -n %lld: out of memory for the rods\n", (long long)opt.n);
            goto done;
        }
    }
    s = compute_phi(d, &opt, &progress, rods, &res);
    if (s == RCP_SUCCESS && need_rods) {
        if (opt.positions_path) {
            double phi_positions;
            progress_stage(&progress, "placing the rods");
            s = rcp_pack_positions(opt.n, rods, RCPACK_GAP_FRACTION, left, &line_length, &phi_positions);
        }
    }
    if (s != RCP_SUCCESS) {
        progress_stop(&progress);
        status = phi_failed(s, "phi", opt.n, EXIT_FAILED);
        goto done;
    }

    if (rods_file.fp) {
        progress_stage(&progress, "writing the rods");
        for (int64_t i = 0; i < opt.n; ++i) fprintf(rods_file.fp, "%s\n", num(rods[i]).s);
    }
    if (positions_file.fp) {
        progress_stage(&progress, "writing the positions");
        FILE *f = positions_file.fp;
        fprintf(f, "# f %s\n# phi %s\n# line_length %s\n", num(RCPACK_GAP_FRACTION).s, num(res.phi).s,
                num(line_length).s);
        fprintf(f, "# left_end length   (per rod; the periodic line is [0, line_length))\n");
        for (int64_t i = 0; i < opt.n; ++i) fprintf(f, "%s %s\n", num(left[i]).s, num(rods[i]).s);
    }
    progress_stop(&progress);
    const int files_ok = close_output(&rods_file, 0) & close_output(&positions_file, 0);
    if (!files_ok) goto done;

    if (opt.json) {
        if (res.limit)
            printf("{\"phi\": %s, \"err\": %s, \"limit\": true, \"tol\": %s, \"converged\": %s, \"n\": %lld, "
                   "\"n_max\": %lld, ",
                   num(res.phi).s, isinf(res.err) ? "null" : num(res.err).s, num(opt.tol).s,
                   res.converged ? "true" : "false", (long long)res.n, (long long)res.n_cap);
        else
            printf("{\"phi\": %s, \"limit\": false, \"n\": %lld, ", num(res.phi).s, (long long)opt.n);
        printf("\"f\": %s, \"components\": ", num(RCPACK_GAP_FRACTION).s);
        json_components(stdout, &opt, infos);
        printf(", ");
        json_warnings(stdout, &res);
        printf(", \"rods_file\": ");
        json_string(stdout, opt.rods_path);
        printf(", \"positions_file\": ");
        json_string(stdout, opt.positions_path);
        if (opt.positions_path) printf(", \"line_length\": %s", num(line_length).s);
        printf(", ");
        json_version(stdout);
        printf("}\n");
    } else if (res.limit) {
        printf("phi = ");
        print_estimate(stdout, res.phi, res.err);
        printf("  (N -> infinity limit, from N up to %lld rods; f = %g)\n", (long long)res.n, RCPACK_GAP_FRACTION);
    } else {
        printf("phi = %.12f  (N = %lld rods, f = %g)\n", res.phi, (long long)opt.n, RCPACK_GAP_FRACTION);
    }
    if (flush_stdout() != 0) goto done;
    if (!res.converged) {
        tol_not_reached(&opt, &res, "the best estimate is printed");
        goto done;
    }
    status = 0;

done:
    progress_stop(&progress);
    close_output(&rods_file, status != 0);
    close_output(&positions_file, status != 0);
    free(rods);
    free(left);
    free(infos);
    rcp_dist_destroy(d);
    cli_free(&opt);
    return status;
}
