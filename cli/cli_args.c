/* Argument parsing of the rcpack command line (see cli_args.h). */
#include "cli_args.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_text.h"
#include "rcpack.h"

/* In parts: ISO C compilers need support strings of only 4095 bytes. */
const char *const cli_usage[] = {
    "usage: rcpack phi [--lognormal D43,SIGMA,VOLUME]... [--mono D,VOLUME]... [--psd FILE[,VOLUME]]...\n"
    "                  [--psd-format KIND] [--psd-unit UNIT] [--psd-column NAME|INDEX]\n"
    "                  [--psd-decimal point|comma] [-n N] [--tol TOL] [--json]\n"
    "                  [--rods FILE] [--positions FILE]\n"
    "       rcpack optimize [--lognormal D43,SIGMA]... [--mono D]... [--range DMIN,DMAX,K]\n"
    "                  [--lower X1,X2,...] [--upper X1,X2,...] [-n N] [--json]\n"
    "       rcpack viscosity --phi PHI[,PHI...] (--phi-max PHI_MAX | COMPONENTS [-n N] [--tol TOL])\n"
    "                  [--intrinsic ETA] [--json]\n"
    "       rcpack batch INPUT ...  (many jobs: rcpack batch --help)\n"
    "       rcpack --help | --version\n"
    "\n"
    "Random close packing fraction phi_RP of a mixture of spheres by 1D rod\n"
    "packing (Farr & Groot 2009; Farr 2013), with f = RCPACK_GAP_FRACTION.\n"
    "\n"
    "phi: phi_RP of a mixture, by default its N -> infinity limit with an error\n"
    "bar (to 1e-4; only the digits the error bar supports are printed).\n"
    "  --lognormal D43,SIGMA,VOLUME  a lognormal component: volume-weighted mean\n"
    "                     diameter D43 > 0, log-width SIGMA >= 0, volume >= 0\n"
    "  --mono D,VOLUME    a monodisperse component of diameter D > 0\n"
    "  --psd FILE[,VOLUME]  a measured size distribution (volume 1 if not given):\n"
    "                     the export of a laser-diffraction, sieve or image-\n"
    "                     analysis program; its format, separator, decimal mark,\n"
    "                     unit and order of rows are read from the file, and a\n"
    "                     file whose meaning is not decided by it is refused\n"
    "  --psd-format KIND  for the --psd files after it: classes, lower-edges,\n"
    "                     upper-edges, undersize, oversize, sample, or auto\n"
    "  --psd-unit UNIT    for the --psd files after it whose header names no\n"
    "                     unit: nm, um, mm or phi. Sizes with a unit are converted\n"
    "                     to um, so --lognormal and --mono sizes mixed with them\n"
    "                     are in um\n"
    "  --psd-column NAME|INDEX  for the --psd files after it: the value column\n"
    "                     to read, by its header as written (\"Sample A (%)\") or\n"
    "                     its index from 1 (digits only); a file with several\n"
    "                     value columns (samples) is refused without it\n"
    "  --psd-decimal point|comma  for the --psd files after it whose numbers do\n"
    "                     not decide it: the decimal mark (the other mark is then\n"
    "                     read as a thousands separator)\n"
    "                     (components repeat; only volume ratios matter)\n"
    "  -n N               phi at a fixed number of rods N, as the paper reports\n"
    "                     it (a warning names any component with too few rods)\n"
    "  --tol TOL          the N -> infinity limit to an absolute error TOL\n"
    "                     (rcp_phi_converged; default 1e-4); with -n, N is the\n"
    "                     largest N allowed, else the library chooses it from\n"
    "                     the components and the memory; exit status 1 if TOL\n"
    "                     is not reached (the message says what it would take)\n"
    "  --json             print a JSON object instead of text\n"
    "  --rods FILE        write the N rods (needs -n), one per line, longest first\n"
    "  --positions FILE   write the packed periodic line (needs -n): per rod its\n"
    "                     left end and length (in --rods order), and the length\n"
    "\n",
    "optimize: the volume shares of components of fixed size that maximise\n"
    "phi_RP (rcp_optimize_shares: GSL Nelder-Mead with restarts).\n"
    "  --lognormal D43,SIGMA, --mono D   the components (no volume: the shares\n"
    "                     are the result); at most 64\n"
    "  --range DMIN,DMAX,K  K monodisperse sizes log-spaced from DMIN to DMAX\n"
    "  --lower, --upper X1,X2,...  bounds on the shares, one per component in\n"
    "                     order (default 0 and 1)\n"
    "  -n N               rods per phi_RP evaluation (default 16000)\n"
    "\n"
    "viscosity: Krieger-Dougherty relative viscosity (Eq. 1)\n"
    "eta_r = (1 - phi/phi_max)^(-ETA phi_max) at each volume fraction PHI.\n"
    "  --phi PHI[,PHI...] volume fractions, 0 <= PHI < phi_max\n"
    "  --phi-max PHI_MAX  the maximum packing fraction, or else phi_RP of the\n"
    "                     components given as for phi (the limit by default,\n"
    "                     or -n, --tol as for phi)\n"
    "  --intrinsic ETA    intrinsic viscosity (default 2.5, hard spheres)\n"
    "\n"
    "  -h, --help         this text;  --version  the library's version\n"
    "\n"
    "Options also take --opt=VALUE. Exit status: 0 success, 1 the computation\n"
    "or writing failed (or --tol was not reached), 2 bad arguments or a file\n"
    "that cannot be read as a size distribution. A progress line is shown on\n"
    "stderr for runs over a second when stderr is a terminal.\n",
    NULL};

/* Writes "fmt..." to err, one line: control characters become '?'. */
static void fail(char err[CLI_ERROR_SIZE], const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    cli_vformat(err, CLI_ERROR_SIZE, fmt, ap);
    va_end(ap);
}


int cli_parse_number(const char *s, size_t len, double *out) {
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
static int parse_component(const char *opt, const char *value, int mono, int with_volume, struct cli_component *c,
                           char err[CLI_ERROR_SIZE]) {
    const int k = (mono ? 1 : 2) + (with_volume ? 1 : 0);
    const char *const *names = mono ? mono_fields : lognormal_fields;
    const char *expect = mono ? (with_volume ? "D,VOLUME" : "D") : (with_volume ? "D43,SIGMA,VOLUME" : "D43,SIGMA");
    double v[3];
    int count = 0;
    const char *p = value;
    for (;;) {
        const char *comma = strchr(p, ',');
        const size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (count < k) {
            if (!cli_parse_number(p, len, &v[count])) {
                char field[48];
                snprintf(field, sizeof field, "%.*s", (int)(len < 40 ? len : 40), p);
                if (len == 0)
                    fail(err, "%s '%s': %s is missing (expected %s)", opt, cli_quote(value).s, names[count], expect);
                else
                    fail(err, "%s '%s': %s '%s' is not a finite number", opt, cli_quote(value).s, names[count],
                         field);
                return 0;
            }
        }
        ++count;
        if (!comma) break;
        p = comma + 1;
    }
    if (count != k) {
        fail(err, "%s '%s': expected %d number%s %s, got %d%s", opt, cli_quote(value).s, k, k == 1 ? "" : "s", expect,
             count, !with_volume && count == k + 1 ? " (optimize takes no VOLUME: the shares are the result)" : "");
        return 0;
    }
    memset(c, 0, sizeof *c); /* every field, psd_path (NULL) included: realloc'd memory is not zeroed */
    c->mono = mono;
    c->text = value;
    c->d43 = v[0];
    c->sigma = mono ? 0.0 : v[1];
    c->volume = with_volume ? (mono ? v[1] : v[2]) : 0.0;
    if (!(c->d43 > 0.0)) {
        fail(err, "%s '%s': %s must be > 0", opt, cli_quote(value).s, names[0]);
        return 0;
    }
    if (!mono && !(c->sigma >= 0.0)) {
        fail(err, "%s '%s': SIGMA must be >= 0", opt, cli_quote(value).s);
        return 0;
    }
    if (!(c->volume >= 0.0)) {
        fail(err, "%s '%s': VOLUME must be >= 0", opt, cli_quote(value).s);
        return 0;
    }
    return 1;
}

int cli_parse_n(const char *opt, const char *value, int64_t *out, char err[CLI_ERROR_SIZE]) {
    const size_t len = strlen(value);
    char *end;
    if (len > 0 && !isspace((unsigned char)value[0])) {
        errno = 0;
        const long long v = strtoll(value, &end, 10);
        if (*end == '\0' && errno == 0) {
            if (v < 1 || v > RCPACK_MAX_RODS) {
                fail(err, "%s '%s': the number of rods must be between 1 and %lld", opt, cli_quote(value).s,
                     (long long)RCPACK_MAX_RODS);
                return 0;
            }
            *out = (int64_t)v;
            return 1;
        }
    }
    double d;
    if (!cli_parse_number(value, len, &d) || d != floor(d)) {
        fail(err, "%s '%s': not a whole number", opt, cli_quote(value).s);
        return 0;
    }
    if (!(d >= 1.0 && d <= (double)RCPACK_MAX_RODS)) {
        fail(err, "%s '%s': the number of rods must be between 1 and %lld", opt, cli_quote(value).s,
             (long long)RCPACK_MAX_RODS);
        return 0;
    }
    *out = (int64_t)d;
    return 1;
}

void cli_free(struct cli_options *opt) {
    for (size_t i = 0; i < opt->n_components; ++i) {
        free((char *)opt->components[i].psd_path);
        free(opt->components[i].psd_column_name);
    }
    free(opt->components);
    free(opt->lower);
    free(opt->upper);
    free(opt->phis);
    memset(opt, 0, sizeof *opt);
}

static void clear(struct cli_options *opt) {
    memset(opt, 0, sizeof *opt);
    opt->n = CLI_DEFAULT_N;
    opt->intrinsic = 2.5;
}

/* "x1,x2,..." (at most max finite numbers) into a malloc'd array. */
static int parse_list(const char *opt, const char *value, size_t max, double **out, size_t *count,
                      char err[CLI_ERROR_SIZE]) {
    size_t k = 1;
    for (const char *p = value; *p; ++p) k += *p == ',';
    if (k > max) {
        fail(err, "%s: more than %zu values", opt, max);
        return 0;
    }
    double *v = malloc(k * sizeof *v);
    if (!v) {
        fail(err, "%s: out of memory", opt);
        return 0;
    }
    const char *p = value;
    for (size_t i = 0; i < k; ++i) {
        const char *comma = strchr(p, ',');
        const size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (!cli_parse_number(p, len, &v[i])) {
            char field[48];
            snprintf(field, sizeof field, "%.*s", (int)(len < 40 ? len : 40), p);
            if (len == 0)
                fail(err, "%s '%s': value %zu is missing", opt, cli_quote(value).s, i + 1);
            else
                fail(err, "%s '%s': '%s' is not a finite number", opt, cli_quote(value).s, field);
            free(v);
            return 0;
        }
        p = comma ? comma + 1 : p + len;
    }
    *out = v;
    *count = k;
    return 1;
}

/* One finite number. */
static int parse_one(const char *opt, const char *value, double *out, char err[CLI_ERROR_SIZE]) {
    if (!cli_parse_number(value, strlen(value), out)) {
        fail(err, "%s '%s': not a finite number", opt, cli_quote(value).s);
        return 0;
    }
    return 1;
}

/* Room for k more components. */
static int reserve(struct cli_options *opt, size_t *cap, size_t k, const char *name, char err[CLI_ERROR_SIZE]) {
    if (opt->n_components + k <= *cap) return 1;
    size_t ncap = *cap ? 2 * *cap : 4;
    while (ncap < opt->n_components + k) ncap *= 2;
    struct cli_component *c = realloc(opt->components, ncap * sizeof *c);
    if (!c) {
        fail(err, "%s: out of memory", name);
        return 0;
    }
    opt->components = c;
    *cap = ncap;
    return 1;
}

/* --range DMIN,DMAX,K: K monodisperse components log-spaced in [DMIN, DMAX]. */
static int parse_range(const char *value, struct cli_options *opt, size_t *cap, char err[CLI_ERROR_SIZE]) {
    double *v = NULL;
    size_t k = 0;
    if (!parse_list("--range", value, 3, &v, &k, err)) return 0;
    const double dmin = v[0], dmax = k > 1 ? v[1] : 0.0, kk = k > 2 ? v[2] : 0.0;
    free(v);
    if (k != 3) {
        fail(err, "--range '%s': expected DMIN,DMAX,K", cli_quote(value).s);
        return 0;
    }
    if (!(dmin > 0.0) || !(dmax >= dmin)) {
        fail(err, "--range '%s': need 0 < DMIN <= DMAX", cli_quote(value).s);
        return 0;
    }
    if (kk != floor(kk) || kk < 1 || kk > RCPACK_OPT_MAX_COMPONENTS || (kk > 1) != (dmax > dmin)) {
        fail(err, "--range '%s': K must be a whole number from 1 to %d, and DMAX > DMIN exactly when K > 1",
             cli_quote(value).s, RCPACK_OPT_MAX_COMPONENTS);
        return 0;
    }
    const int n = (int)kk;
    if (!reserve(opt, cap, (size_t)n, "--range", err)) return 0;
    for (int i = 0; i < n; ++i) {
        struct cli_component *c = &opt->components[opt->n_components++];
        memset(c, 0, sizeof *c);
        c->mono = 1;
        c->from_range = 1;
        c->text = value;
        c->d43 = n == 1 ? dmin : (i == n - 1 ? dmax : dmin * pow(dmax / dmin, (double)i / (n - 1)));
    }
    return 1;
}

/* --psd FILE[,VOLUME]: a trailing ",NUMBER" is the volume (a file whose
 * name ends so is written FILE,1). The file name is copied. */
static int parse_psd(const char *value, struct cli_component *c, char err[CLI_ERROR_SIZE]) {
    const char *comma = strrchr(value, ',');
    double v = 1.0;
    size_t len = strlen(value);
    if (comma && cli_parse_number(comma + 1, strlen(comma + 1), &v)) {
        len = (size_t)(comma - value);
        c->psd_split = 1;
        if (!(v >= 0.0)) {
            fail(err, "--psd '%s': VOLUME must be >= 0", cli_quote(value).s);
            return 0;
        }
    }
    if (len == 0) {
        fail(err, "--psd '%s': empty file name", cli_quote(value).s);
        return 0;
    }
    char *path = malloc(len + 1);
    if (!path) {
        fail(err, "--psd: out of memory");
        return 0;
    }
    memcpy(path, value, len);
    path[len] = '\0';
    c->psd_path = path;
    c->text = value;
    c->volume = v;
    return 1;
}

int cli_psd_name_value(const char *value, int is_format) {
    for (int k = 0; k < 16; ++k) {
        const char *n = is_format ? rcp_psd_kind_name(k) : rcp_unit_name(k);
        if (!n) break;
        if (!strcmp(n, value)) return k;
    }
    return -1;
}

void cli_psd_unit_names(char buf[CLI_UNIT_NAMES_SIZE]) {
    buf[0] = '\0';
    for (int k = 1; k < 16; ++k) { /* RCP_UNIT_NONE (0) last */
        const char *n = rcp_unit_name(k);
        if (!n) break;
        const size_t len = strlen(buf);
        snprintf(buf + len, CLI_UNIT_NAMES_SIZE - len, "%s%s", k > 1 ? ", " : "", n);
    }
    const size_t len = strlen(buf);
    snprintf(buf + len, CLI_UNIT_NAMES_SIZE - len, " or %s", rcp_unit_name(RCP_UNIT_NONE));
}

int cli_psd_column_value(const char *opt, const char *value, int *index, int *is_name, char err[CLI_ERROR_SIZE]) {
    *index = 0;
    *is_name = 0;
    if (value[0] == '\0') {
        fail(err, "%s '': empty (give the value column's header as written, or its index from 1)", opt);
        return 0;
    }
    if (value[strspn(value, "0123456789")] != '\0') {
        *is_name = 1;
        return 1;
    }
    long long v = 0;
    for (const char *p = value; *p; ++p) {
        v = 10 * v + (*p - '0');
        if (v > INT_MAX) break;
    }
    if (v < 1 || v > INT_MAX) {
        fail(err, "%s '%s': %s", opt, cli_quote(value).s,
             v < 1 ? "columns are counted from 1" : "not a column index (too large)");
        return 0;
    }
    *index = (int)v;
    return 1;
}

int cli_psd_decimal_value(const char *value) {
    return !strcmp(value, "point") ? '.' : !strcmp(value, "comma") ? ',' : 0;
}

char *cli_strdup(const char *s) {
    const size_t len = strlen(s) + 1;
    char *out = malloc(len);
    if (out) memcpy(out, s, len);
    return out;
}

/* Which command takes which option. */
enum { FOR_PHI = 1, FOR_OPTIMIZE = 2, FOR_VISCOSITY = 4, FOR_ALL = 7 };
struct option_spec {
    const char *name;
    int takes_value, commands;
};
static const struct option_spec options[] = {
    {"--lognormal", 1, FOR_ALL},       {"--mono", 1, FOR_ALL},          {"--psd", 1, FOR_PHI | FOR_VISCOSITY},
    {"--psd-format", 1, FOR_PHI | FOR_VISCOSITY},                       {"--psd-unit", 1, FOR_PHI | FOR_VISCOSITY},
    {"--psd-column", 1, FOR_PHI | FOR_VISCOSITY},                       {"--psd-decimal", 1, FOR_PHI | FOR_VISCOSITY},
    {"-n", 1, FOR_ALL},                {"--tol", 1, FOR_PHI | FOR_VISCOSITY},
    {"--rods", 1, FOR_PHI},            {"--positions", 1, FOR_PHI},     {"--range", 1, FOR_OPTIMIZE},
    {"--lower", 1, FOR_OPTIMIZE},      {"--upper", 1, FOR_OPTIMIZE},    {"--phi", 1, FOR_VISCOSITY},
    {"--phi-max", 1, FOR_VISCOSITY},   {"--intrinsic", 1, FOR_VISCOSITY},
    {"--json", 0, FOR_ALL},            {"--help", 0, FOR_ALL},          {"-h", 0, FOR_ALL},
};

static const struct option_spec *find_option(const char *name) {
    for (size_t i = 0; i < sizeof options / sizeof options[0]; ++i)
        if (!strcmp(options[i].name, name)) return &options[i];
    return NULL;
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
    int command;
    if (!strcmp(cmd, "phi")) {
        opt->action = CLI_PHI;
        command = FOR_PHI;
    } else if (!strcmp(cmd, "optimize")) {
        opt->action = CLI_OPTIMIZE;
        command = FOR_OPTIMIZE;
    } else if (!strcmp(cmd, "viscosity")) {
        opt->action = CLI_VISCOSITY;
        command = FOR_VISCOSITY;
    } else {
        if (cmd[0] == '-')
            fail(err, "'%s': expected a command first: phi, optimize, viscosity or batch (try 'rcpack --help')",
                 cli_quote(cmd).s);
        else
            fail(err, "unknown command '%s' (expected phi, optimize, viscosity or batch; try 'rcpack --help')",
                 cli_quote(cmd).s);
        return 2;
    }
    size_t cap = 0, n_lower = 0, n_upper = 0;
    int have_tol = 0, have_phi_max = 0, have_intrinsic = 0;
    int psd_format = RCP_PSD_AUTO, psd_unit = RCP_UNIT_NONE, psd_column = 0, psd_decimal = 0;
    const char *psd_column_name = NULL;    /* points into argv */
    const char *pending_psd_option = NULL; /* a --psd-format/-unit/-column/-decimal no --psd has followed yet */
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
                fail(err, "unknown option '%s' (try 'rcpack --help')", cli_quote(arg).s);
                goto bad;
            }
            memcpy(name, arg, len);
            name[len] = '\0';
            value = eq + 1;
        } else if (strncmp(arg, "-n", 2) == 0 && arg[2] != '\0' && arg[1] != '-') {
            strcpy(name, "-n"); /* -nVALUE or -n=VALUE */
            value = arg + (arg[2] == '=' ? 3 : 2);
        } else {
            snprintf(name, sizeof name, "%s", strlen(arg) < sizeof name ? arg : "?");
            if (strlen(arg) >= sizeof name) {
                fail(err, "unknown option '%s' (try 'rcpack --help')", cli_quote(arg).s);
                goto bad;
            }
        }
        const struct option_spec *spec = find_option(name);
        if (!spec) {
            if (arg[0] == '-' && arg[1] != '\0')
                fail(err, "unknown option '%s' (try 'rcpack --help')", cli_quote(arg).s);
            else
                fail(err, "unexpected argument '%s' (try 'rcpack --help')", cli_quote(arg).s);
            goto bad;
        }
        if (!(spec->commands & command)) {
            fail(err, "%s is not an option of '%s' (try 'rcpack --help')", name, cmd);
            goto bad;
        }
        if (!spec->takes_value) {
            if (value) {
                fail(err, "%s takes no value (got '%s')", name, cli_quote(value).s);
                goto bad;
            }
            if (!strcmp(name, "--json")) {
                opt->json = 1;
                continue;
            }
            /* --help: the usage text, whatever follows. */
            cli_free(opt);
            clear(opt);
            opt->action = CLI_HELP;
            return 0;
        }
        if (!value) {
            if (i + 1 >= argc || !argv[i + 1]) {
                fail(err, "%s: missing value", name);
                goto bad;
            }
            value = argv[++i];
        }
        if (!strcmp(name, "--lognormal") || !strcmp(name, "--mono") || !strcmp(name, "--psd")) {
            if (!reserve(opt, &cap, 1, name, err)) goto bad;
            if (!strcmp(name, "--psd")) { /* the file is read by build_distribution */
                struct cli_component *c = &opt->components[opt->n_components];
                memset(c, 0, sizeof *c);
                if (!parse_psd(value, c, err)) goto bad;
                ++opt->n_components; /* counted now: cli_free frees its copies if what follows fails */
                c->psd_format = psd_format;
                c->psd_unit = psd_unit;
                c->psd_column = psd_column;
                c->psd_decimal = psd_decimal;
                if (psd_column_name && !(c->psd_column_name = cli_strdup(psd_column_name))) {
                    fail(err, "--psd: out of memory");
                    goto bad;
                }
                pending_psd_option = NULL;
                continue;
            } else if (!parse_component(name, value, name[2] == 'm', command != FOR_OPTIMIZE,
                                        &opt->components[opt->n_components], err)) {
                goto bad;
            }
            ++opt->n_components;
        } else if (!strcmp(name, "--psd-format") || !strcmp(name, "--psd-unit")) {
            const int is_format = name[6] == 'f';
            const int k = cli_psd_name_value(value, is_format);
            if (k < 0) {
                char units[CLI_UNIT_NAMES_SIZE];
                cli_psd_unit_names(units);
                fail(err, "%s '%s': expected %s", name, cli_quote(value).s,
                     is_format ? "auto, classes, lower-edges, upper-edges, undersize, oversize or sample" : units);
                goto bad;
            }
            *(is_format ? &psd_format : &psd_unit) = k;
            pending_psd_option = is_format ? "--psd-format" : "--psd-unit";
        } else if (!strcmp(name, "--psd-column")) {
            int index, is_name;
            if (!cli_psd_column_value(name, value, &index, &is_name, err)) goto bad;
            psd_column = index;
            psd_column_name = is_name ? value : NULL;
            pending_psd_option = "--psd-column";
        } else if (!strcmp(name, "--psd-decimal")) {
            const int mark = cli_psd_decimal_value(value);
            if (!mark) {
                fail(err, "--psd-decimal '%s': expected point or comma", cli_quote(value).s);
                goto bad;
            }
            psd_decimal = mark;
            pending_psd_option = "--psd-decimal";
        } else if (!strcmp(name, "--range")) {
            if (!parse_range(value, opt, &cap, err)) goto bad;
        } else if (!strcmp(name, "-n")) {
            if (opt->have_n) {
                fail(err, "-n given twice");
                goto bad;
            }
            if (!cli_parse_n(name, value, &opt->n, err)) goto bad;
            opt->have_n = 1;
        } else if (!strcmp(name, "--tol")) {
            if (have_tol) {
                fail(err, "--tol given twice");
                goto bad;
            }
            if (!parse_one(name, value, &opt->tol, err)) goto bad;
            if (!(opt->tol > 0.0)) {
                fail(err, "--tol '%s': must be > 0", cli_quote(value).s);
                goto bad;
            }
            have_tol = 1;
        } else if (!strcmp(name, "--lower") || !strcmp(name, "--upper")) {
            double **list = name[2] == 'l' ? &opt->lower : &opt->upper;
            size_t *count = name[2] == 'l' ? &n_lower : &n_upper;
            if (*list) {
                fail(err, "%s given twice", name);
                goto bad;
            }
            if (!parse_list(name, value, RCPACK_OPT_MAX_COMPONENTS, list, count, err)) goto bad;
            for (size_t k = 0; k < *count; ++k)
                if (!((*list)[k] >= 0.0 && (*list)[k] <= 1.0)) {
                    fail(err, "%s '%s': value %zu is outside [0, 1]", name, cli_quote(value).s, k + 1);
                    goto bad;
                }
        } else if (!strcmp(name, "--phi")) {
            if (opt->phis) {
                fail(err, "--phi given twice (give a list: --phi 0.3,0.4,0.5)");
                goto bad;
            }
            if (!parse_list(name, value, CLI_MAX_PHIS, &opt->phis, &opt->n_phis, err)) goto bad;
            for (size_t k = 0; k < opt->n_phis; ++k)
                if (!(opt->phis[k] >= 0.0 && opt->phis[k] < 1.0)) {
                    fail(err, "--phi '%s': value %zu is outside [0, 1)", cli_quote(value).s, k + 1);
                    goto bad;
                }
        } else if (!strcmp(name, "--phi-max")) {
            if (have_phi_max) {
                fail(err, "--phi-max given twice");
                goto bad;
            }
            if (!parse_one(name, value, &opt->phi_max, err)) goto bad;
            if (!(opt->phi_max > 0.0 && opt->phi_max <= 1.0)) {
                fail(err, "--phi-max '%s': must be in (0, 1]", cli_quote(value).s);
                goto bad;
            }
            have_phi_max = 1;
        } else if (!strcmp(name, "--intrinsic")) {
            if (have_intrinsic) {
                fail(err, "--intrinsic given twice");
                goto bad;
            }
            if (!parse_one(name, value, &opt->intrinsic, err)) goto bad;
            if (!(opt->intrinsic >= 0.0)) {
                fail(err, "--intrinsic '%s': must be >= 0", cli_quote(value).s);
                goto bad;
            }
            have_intrinsic = 1;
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
    if (pending_psd_option) {
        fail(err, "%s applies to the --psd files after it, and none follows", pending_psd_option);
        goto bad;
    }
    if (opt->action == CLI_PHI) {
        if (opt->n_components == 0) {
            fail(err, "phi: no component given (use --lognormal D43,SIGMA,VOLUME, --mono D,VOLUME or --psd FILE)");
            goto bad;
        }
        if ((have_tol || !opt->have_n) && (opt->rods_path || opt->positions_path)) {
            fail(err, "%s needs one fixed -n N%s", opt->rods_path ? "--rods" : "--positions",
                 have_tol ? " (not --tol)" : "");
            goto bad;
        }
    } else if (opt->action == CLI_OPTIMIZE) {
        if (opt->n_components == 0) {
            fail(err, "optimize: no component given (use --lognormal D43,SIGMA, --mono D or --range DMIN,DMAX,K)");
            goto bad;
        }
        if (opt->n_components > RCPACK_OPT_MAX_COMPONENTS) {
            fail(err, "optimize: %zu components, at most %d", opt->n_components, RCPACK_OPT_MAX_COMPONENTS);
            goto bad;
        }
        if ((opt->lower && n_lower != opt->n_components) || (opt->upper && n_upper != opt->n_components)) {
            fail(err, "%s: %zu values for %zu components (one per component, in order)",
                 opt->lower && n_lower != opt->n_components ? "--lower" : "--upper",
                 opt->lower && n_lower != opt->n_components ? n_lower : n_upper, opt->n_components);
            goto bad;
        }
        /* Bounds that admit no shares (the library allows k ulps of rounding). */
        double sum_lower = 0.0, sum_upper = 0.0;
        const double slack = (double)opt->n_components * DBL_EPSILON; /* as rcp_optimize_shares */
        for (size_t i = 0; i < opt->n_components; ++i) {
            const double lo = opt->lower ? opt->lower[i] : 0.0, hi = opt->upper ? opt->upper[i] : 1.0;
            if (lo > hi) {
                fail(err, "--lower/--upper: component %zu has lower %g > upper %g", i + 1, lo, hi);
                goto bad;
            }
            sum_lower += lo;
            sum_upper += hi;
        }
        if (sum_lower > 1.0 + slack) {
            fail(err, "--lower: the lower bounds sum to %g > 1: no shares satisfy them", sum_lower);
            goto bad;
        }
        if (sum_upper < 1.0 - slack) {
            fail(err, "--upper: the upper bounds sum to %g < 1: no shares satisfy them", sum_upper);
            goto bad;
        }
    } else { /* CLI_VISCOSITY */
        if (!opt->phis) {
            fail(err, "viscosity: --phi PHI[,PHI...] is required");
            goto bad;
        }
        if (have_phi_max == (opt->n_components > 0)) {
            fail(err, have_phi_max ? "viscosity: give --phi-max or components, not both"
                                   : "viscosity: give --phi-max PHI_MAX, or components whose phi_RP is phi_max");
            goto bad;
        }
        if (have_phi_max && (opt->have_n || have_tol)) {
            fail(err, "%s: only with components (with --phi-max there is nothing to compute)",
                 opt->have_n ? "-n" : "--tol");
            goto bad;
        }
    }
    if (opt->rods_path && opt->positions_path && !strcmp(opt->rods_path, opt->positions_path)) {
        fail(err, "--rods and --positions name the same file '%s'", cli_quote(opt->rods_path).s);
        goto bad;
    }
    /* phi and viscosity of components: the limit unless -n alone asks for a
     * fixed N; without -n, the library chooses the largest N. */
    if (opt->action != CLI_OPTIMIZE && opt->n_components > 0) {
        if (!have_tol && !opt->have_n) opt->tol = CLI_DEFAULT_TOL;
        if (!opt->have_n) opt->n = RCPACK_N_AUTO;
    }
    return 0;
bad:
    cli_free(opt);
    clear(opt);
    return 2;
}
