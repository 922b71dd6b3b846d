/* Argument parsing of the rcpack command line (see cli_args.h). */
#include "cli_args.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rcpack.h"

const char cli_usage[] =
    "usage: rcpack phi [--lognormal D43,SIGMA,VOLUME]... [--mono D,VOLUME]... [-n N]\n"
    "                  [--json] [--rods FILE] [--positions FILE]\n"
    "       rcpack --help | --version\n"
    "\n"
    "Random close packing fraction phi_RP of a mixture of spheres by 1D rod\n"
    "packing (Farr & Groot 2009; Farr 2013), with f = RCPACK_GAP_FRACTION.\n"
    "\n"
    "  --lognormal D43,SIGMA,VOLUME  a lognormal component: volume-weighted mean\n"
    "                     diameter D43 > 0, log-width SIGMA >= 0, volume >= 0\n"
    "  --mono D,VOLUME    a monodisperse component of diameter D > 0\n"
    "  --psd FILE         a measured component of VOLUME 1: size classes (rows\n"
    "                     'lower,upper,volume %') or a sample (one diameter per\n"
    "                     row, optionally a number weight); see cli/psd_file.h\n"
    "                     (components repeat; only volume ratios matter)\n"
    "  -n N               number of rods (default 16000; 1e6 is accepted)\n"
    "  --json             print a JSON object instead of text\n"
    "  --rods FILE        write the N rods, one per line, longest first\n"
    "  --positions FILE   write the packed periodic line: per rod its left end\n"
    "                     and length (in --rods order), and the line length\n"
    "  -h, --help         this text;  --version  the library's version\n"
    "\n"
    "Options also take --opt=VALUE. Exit status: 0 success, 1 the computation\n"
    "or writing failed, 2 bad arguments. A progress line is shown on stderr for\n"
    "runs over a second when stderr is a terminal.\n";

/* Writes "fmt..." to err, one line: control characters become '?'. */
static void fail(char err[CLI_ERROR_SIZE], const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, CLI_ERROR_SIZE, fmt, ap);
    va_end(ap);
    for (char *p = err; *p; ++p)
        if (iscntrl((unsigned char)*p)) *p = '?';
}

/* A user value quoted for a message: at most 40 bytes, then "...". */
struct quoted {
    char s[48];
};

static struct quoted quote(const char *v) {
    struct quoted q;
    size_t n = strlen(v);
    if (n <= 40) {
        snprintf(q.s, sizeof q.s, "%s", v);
    } else {
        memcpy(q.s, v, 37);
        memcpy(q.s + 37, "...", 4);
    }
    return q;
}

/* A finite decimal number spanning all of [s, s + len) (no hex, no spaces). */
static int parse_double(const char *s, size_t len, double *out) {
    char buf[64];
    if (len == 0 || len >= sizeof buf) return 0;
    memcpy(buf, s, len);
    buf[len] = '\0';
    if (buf[strspn(buf, "0123456789.eE+-")] != '\0') return 0;
    char *end;
    errno = 0;
    const double v = strtod(buf, &end);
    if (*end != '\0' || !isfinite(v)) return 0;
    if (errno == ERANGE && fabs(v) > 1.0) return 0; /* overflow; underflow to 0 or tiny is a number */
    *out = v;
    return 1;
}

static const char *const lognormal_fields[] = {"D43", "SIGMA", "VOLUME"};
static const char *const mono_fields[] = {"D", "VOLUME"};

/* "a,b,c" into k doubles. */
static int parse_component(const char *opt, const char *value, int mono, struct cli_component *c,
                           char err[CLI_ERROR_SIZE]) {
    const int k = mono ? 2 : 3;
    const char *const *names = mono ? mono_fields : lognormal_fields;
    const char *expect = mono ? "D,VOLUME" : "D43,SIGMA,VOLUME";
    double v[3];
    int count = 0;
    const char *p = value;
    for (;;) {
        const char *comma = strchr(p, ',');
        const size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (count < k) {
            if (!parse_double(p, len, &v[count])) {
                char field[48];
                snprintf(field, sizeof field, "%.*s", (int)(len < 40 ? len : 40), p);
                if (len == 0)
                    fail(err, "%s '%s': %s is missing (expected %s)", opt, quote(value).s, names[count], expect);
                else
                    fail(err, "%s '%s': %s '%s' is not a finite number", opt, quote(value).s, names[count],
                         field);
                return 0;
            }
        }
        ++count;
        if (!comma) break;
        p = comma + 1;
    }
    if (count != k) {
        fail(err, "%s '%s': expected %d numbers %s, got %d", opt, quote(value).s, k, expect, count);
        return 0;
    }
    memset(c, 0, sizeof *c); /* every field, psd_path (NULL) included: realloc'd memory is not zeroed */
    c->mono = mono;
    c->text = value;
    c->d43 = v[0];
    c->sigma = mono ? 0.0 : v[1];
    c->volume = mono ? v[1] : v[2];
    if (!(c->d43 > 0.0)) {
        fail(err, "%s '%s': %s must be > 0", opt, quote(value).s, names[0]);
        return 0;
    }
    if (!mono && !(c->sigma >= 0.0)) {
        fail(err, "%s '%s': SIGMA must be >= 0", opt, quote(value).s);
        return 0;
    }
    if (!(c->volume >= 0.0)) {
        fail(err, "%s '%s': VOLUME must be >= 0", opt, quote(value).s);
        return 0;
    }
    return 1;
}

static int parse_n(const char *opt, const char *value, int64_t *out, char err[CLI_ERROR_SIZE]) {
    const size_t len = strlen(value);
    char *end;
    if (len > 0 && !isspace((unsigned char)value[0])) {
        errno = 0;
        const long long v = strtoll(value, &end, 10);
        if (*end == '\0' && errno == 0) {
            if (v < 1 || v > RCPACK_MAX_RODS) {
                fail(err, "%s '%s': the number of rods must be between 1 and %lld", opt, quote(value).s,
                     (long long)RCPACK_MAX_RODS);
                return 0;
            }
            *out = (int64_t)v;
            return 1;
        }
    }
    double d;
    if (!parse_double(value, len, &d) || d != floor(d)) {
        fail(err, "%s '%s': not a whole number", opt, quote(value).s);
        return 0;
    }
    if (!(d >= 1.0 && d <= (double)RCPACK_MAX_RODS)) {
        fail(err, "%s '%s': the number of rods must be between 1 and %lld", opt, quote(value).s,
             (long long)RCPACK_MAX_RODS);
        return 0;
    }
    *out = (int64_t)d;
    return 1;
}

void cli_free(struct cli_options *opt) {
    free(opt->components);
    memset(opt, 0, sizeof *opt);
}

static void clear(struct cli_options *opt) {
    memset(opt, 0, sizeof *opt);
    opt->n = CLI_DEFAULT_N;
}

int cli_parse(int argc, char *const argv[], struct cli_options *opt, char err[CLI_ERROR_SIZE]) {
    clear(opt);
    err[0] = '\0';
    if (argc < 2 || !argv[1]) {
        fail(err, "missing command (try 'rcpack --help')");
        return 2;
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) {
        opt->action = CLI_HELP;
        return 0;
    }
    if (!strcmp(cmd, "--version")) {
        opt->action = CLI_VERSION;
        return 0;
    }
    if (strcmp(cmd, "phi") != 0) {
        if (cmd[0] == '-')
            fail(err, "'%s': expected the command 'phi' first (try 'rcpack --help')", quote(cmd).s);
        else
            fail(err, "unknown command '%s' (expected 'phi'; try 'rcpack --help')", quote(cmd).s);
        return 2;
    }
    opt->action = CLI_PHI;
    size_t cap = 0;
    int have_n = 0;
    for (int i = 2; i < argc; ++i) {
        const char *arg = argv[i];
        if (!arg) break;
        /* Split "--opt=value". */
        char name[32];
        const char *value = NULL;
        const char *eq = strncmp(arg, "--", 2) == 0 ? strchr(arg, '=') : NULL;
        if (eq) {
            const size_t len = (size_t)(eq - arg);
            if (len >= sizeof name) {
                fail(err, "unknown option '%s' (try 'rcpack --help')", quote(arg).s);
                goto bad;
            }
            memcpy(name, arg, len);
            name[len] = '\0';
            value = eq + 1;
        } else if (strncmp(arg, "-n", 2) == 0 && arg[2] != '\0' && arg[1] != '-') {
            strcpy(name, "-n"); /* -nVALUE */
            value = arg + 2;
        } else {
            snprintf(name, sizeof name, "%s", strlen(arg) < sizeof name ? arg : "?");
            if (strlen(arg) >= sizeof name) {
                fail(err, "unknown option '%s' (try 'rcpack --help')", quote(arg).s);
                goto bad;
            }
        }
        const int takes_value = !strcmp(name, "--lognormal") || !strcmp(name, "--mono") || !strcmp(name, "-n") ||
                                !strcmp(name, "--psd") ||
                                !strcmp(name, "--rods") || !strcmp(name, "--positions");
        const int is_flag = !strcmp(name, "--json") || !strcmp(name, "--help") || !strcmp(name, "-h");
        if (!takes_value && !is_flag) {
            if (arg[0] == '-' && arg[1] != '\0')
                fail(err, "unknown option '%s' (try 'rcpack --help')", quote(arg).s);
            else
                fail(err, "unexpected argument '%s' (try 'rcpack --help')", quote(arg).s);
            goto bad;
        }
        if (is_flag) {
            if (value) {
                fail(err, "%s takes no value (got '%s')", name, quote(value).s);
                goto bad;
            }
            if (!strcmp(name, "--json")) {
                opt->json = 1;
            } else {
                opt->action = CLI_HELP;
            }
            continue;
        }
        if (!value) {
            if (i + 1 >= argc || !argv[i + 1]) {
                fail(err, "%s: missing value", name);
                goto bad;
            }
            value = argv[++i];
        }
        if (!strcmp(name, "--lognormal") || !strcmp(name, "--mono") || !strcmp(name, "--psd")) {
            if (opt->n_components == cap) {
                const size_t ncap = cap ? 2 * cap : 4;
                struct cli_component *c = realloc(opt->components, ncap * sizeof *c);
                if (!c) {
                    fail(err, "%s: out of memory", name);
                    goto bad;
                }
                opt->components = c;
                cap = ncap;
            }
            if (!strcmp(name, "--psd")) { /* the file is read by main (psd_file.c) */
                if (value[0] == '\0') {
                    fail(err, "--psd: empty file name");
                    goto bad;
                }
                struct cli_component *c = &opt->components[opt->n_components];
                memset(c, 0, sizeof *c);
                c->volume = 1.0;
                c->text = c->psd_path = value;
            } else if (!parse_component(name, value, name[2] == 'm', &opt->components[opt->n_components], err)) {
                goto bad;
            }
            ++opt->n_components;
        } else if (!strcmp(name, "-n")) {
            if (have_n) {
                fail(err, "-n given twice");
                goto bad;
            }
            if (!parse_n(name, value, &opt->n, err)) goto bad;
            have_n = 1;
        } else {
            const char **path = !strcmp(name, "--rods") ? &opt->rods_path : &opt->positions_path;
            if (*path) {
                fail(err, "%s given twice", name);
                goto bad;
            }
            if (value[0] == '\0') {
                fail(err, "%s: empty file name", name);
                goto bad;
            }
            *path = value;
        }
    }
    if (opt->action == CLI_PHI && opt->n_components == 0) {
        fail(err, "phi: no component given (use --lognormal D43,SIGMA,VOLUME, --mono D,VOLUME or --psd FILE)");
        goto bad;
    }
    if (opt->rods_path && opt->positions_path && !strcmp(opt->rods_path, opt->positions_path)) {
        fail(err, "--rods and --positions name the same file '%s'", quote(opt->rods_path).s);
        goto bad;
    }
    return 0;
bad:
    cli_free(opt);
    clear(opt);
    return 2;
}
