/* SPDX-License-Identifier: MIT */
/* The options of rcpack phi, optimize and viscosity: the take functions of
 * the option table (cli_args.c) and each verb's checks once all are read. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_parse.h"
#include "cli_values.h"
#include "rcpack.h"

/* ---- components ---- */

/* Room for k more components. */
static int reserve(struct cli_parse *p, size_t k, const char *name, struct cli_text *err) {
    struct cli_options *opt = p->opt;
    if (opt->n_components + k <= p->cap) return 1;
    size_t cap = p->cap ? 2 * p->cap : 4;
    while (cap < opt->n_components + k) cap *= 2;
    struct cli_component *c = realloc(opt->components, cap * sizeof *c);
    if (!c) {
        cli_text_add(err, "%s: out of memory", name);
        return 0;
    }
    opt->components = c;
    p->cap = cap;
    return 1;
}

/* The k comma-separated numbers of "a,b,c" (named names[] in messages;
 * expect: how they are written) into v. */
static int read_numbers(const char *opt, const char *value, const char *const *names, int k, const char *expect,
                        double v[3], int with_volume, struct cli_text *err) {
    int count = 0;
    const char *p = value;
    for (;;) {
        const char *comma = strchr(p, ',');
        const size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (count < k && !cli_parse_number(p, len, &v[count])) {
            if (len == 0)
                cli_text_add(err, "%s '%s': %s is missing (expected %s)", opt, cli_quote(value).s, names[count],
                             expect);
            else
                cli_text_add(err, "%s '%s': %s '%.*s' is not a finite number", opt, cli_quote(value).s,
                             names[count], (int)(len < 40 ? len : 40), p);
            return 0;
        }
        ++count;
        if (!comma) break;
        p = comma + 1;
    }
    if (count == k) return 1;
    cli_text_add(err, "%s '%s': expected %d number%s %s, got %d%s", opt, cli_quote(value).s, k, k == 1 ? "" : "s",
                 expect, count,
                 !with_volume && count == k + 1 ? " (optimize takes no VOLUME: the shares are the result)" : "");
    return 0;
}

/* --lognormal D43,SIGMA[,VOLUME] or --mono D[,VOLUME] (optimize: no VOLUME). */
int cli_take_component(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    static const char *const lognormal_fields[] = {"D43", "SIGMA", "VOLUME"};
    static const char *const mono_fields[] = {"D", "VOLUME"};
    const int mono = !strcmp(name, "--mono"), with_volume = p->opt->action != CLI_OPTIMIZE;
    const int k = (mono ? 1 : 2) + with_volume;
    const char *const *names = mono ? mono_fields : lognormal_fields;
    const char *expect = mono ? (with_volume ? "D,VOLUME" : "D") : (with_volume ? "D43,SIGMA,VOLUME" : "D43,SIGMA");
    double v[3] = {0.0, 0.0, 0.0};
    if (!read_numbers(name, value, names, k, expect, v, with_volume, err) || !reserve(p, 1, name, err))
        return CLI_TAKE_BAD;
    struct cli_component *c = &p->opt->components[p->opt->n_components];
    memset(c, 0, sizeof *c); /* every field, psd_path (NULL) included: realloc'd memory is not zeroed */
    c->mono = mono;
    c->text = value;
    c->d43 = v[0];
    c->sigma = mono ? 0.0 : v[1];
    c->volume = with_volume ? v[k - 1] : 0.0;
    const enum cli_field bad = cli_component_check(c);
    if (bad != CLI_FIELD_NONE) {
        const char *field = bad == CLI_FIELD_D43 ? names[0] : bad == CLI_FIELD_SIGMA ? "SIGMA" : "VOLUME";
        cli_text_add(err, "%s '%s': %s %s", name, cli_quote(value).s, field, cli_field_rule(bad));
        return CLI_TAKE_BAD;
    }
    ++p->opt->n_components;
    return CLI_TAKE_OK;
}

/* --range DMIN,DMAX,K: K monodisperse components log-spaced in [DMIN, DMAX]. */
int cli_take_range(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    double *v = NULL;
    size_t k = 0;
    if (!cli_parse_list(name, value, 3, &v, &k, err)) return CLI_TAKE_BAD;
    const double dmin = v[0], dmax = k > 1 ? v[1] : 0.0, kk = k > 2 ? v[2] : 0.0;
    free(v);
    if (k != 3) {
        cli_text_add(err, "%s '%s': expected DMIN,DMAX,K", name, cli_quote(value).s);
        return CLI_TAKE_BAD;
    }
    if (!(dmin > 0.0) || !(dmax >= dmin)) {
        cli_text_add(err, "%s '%s': need 0 < DMIN <= DMAX", name, cli_quote(value).s);
        return CLI_TAKE_BAD;
    }
    if (kk != floor(kk) || kk < 1 || kk > RCPACK_OPT_MAX_COMPONENTS || (kk > 1) != (dmax > dmin)) {
        cli_text_add(err, "%s '%s': K must be a whole number from 1 to %d, and DMAX > DMIN exactly when K > 1", name,
                     cli_quote(value).s, RCPACK_OPT_MAX_COMPONENTS);
        return CLI_TAKE_BAD;
    }
    const int n = (int)kk;
    if (!reserve(p, (size_t)n, name, err)) return CLI_TAKE_BAD;
    for (int i = 0; i < n; ++i) {
        struct cli_component *c = &p->opt->components[p->opt->n_components++];
        memset(c, 0, sizeof *c);
        c->mono = 1;
        c->from_range = 1;
        c->text = value;
        c->d43 = n == 1 ? dmin : (i == n - 1 ? dmax : dmin * pow(dmax / dmin, (double)i / (n - 1)));
    }
    return CLI_TAKE_OK;
}

/* --psd FILE[,VOLUME]: a trailing ",NUMBER" is the volume (a file whose
 * name ends so is written FILE,1). The file name is copied. */
static int read_psd(const char *value, struct cli_component *c, struct cli_text *err) {
    const char *comma = strrchr(value, ',');
    struct cli_component probe = {.psd_path = value, .volume = 1.0};
    size_t len = strlen(value);
    if (comma && cli_parse_number(comma + 1, strlen(comma + 1), &probe.volume)) {
        len = (size_t)(comma - value);
        c->psd_split = 1;
        if (cli_component_check(&probe) == CLI_FIELD_VOLUME) {
            cli_text_add(err, "--psd '%s': VOLUME %s", cli_quote(value).s, cli_field_rule(CLI_FIELD_VOLUME));
            return 0;
        }
    }
    if (len == 0) {
        cli_text_add(err, "--psd '%s': empty file name", cli_quote(value).s);
        return 0;
    }
    char *path = malloc(len + 1);
    if (!path) {
        cli_text_add(err, "--psd: out of memory");
        return 0;
    }
    memcpy(path, value, len);
    path[len] = '\0';
    c->psd_path = path;
    c->text = value;
    c->volume = probe.volume;
    return 1;
}

/* --psd FILE[,VOLUME], read (by the command) with the --psd-* options given before it. */
int cli_take_psd(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    if (!reserve(p, 1, name, err)) return CLI_TAKE_BAD;
    struct cli_component *c = &p->opt->components[p->opt->n_components];
    memset(c, 0, sizeof *c);
    if (!read_psd(value, c, err)) return CLI_TAKE_BAD;
    ++p->opt->n_components; /* counted now: cli_free frees its copies if what follows fails */
    c->psd_format = p->psd.format;
    c->psd_unit = p->psd.unit;
    c->psd_column = p->psd.column;
    c->psd_decimal = p->psd.decimal;
    if (p->psd.column_name && !(c->psd_column_name = cli_strdup(p->psd.column_name))) {
        cli_text_add(err, "--psd: out of memory");
        return CLI_TAKE_BAD;
    }
    p->psd.pending = NULL;
    return CLI_TAKE_OK;
}

/* ---- the --psd-* options, for the --psd files after them ---- */

static int take_psd_name(struct cli_parse *p, const char *name, const char *value, int is_format,
                         struct cli_text *err) {
    const int k = cli_psd_name_value(value, is_format);
    if (k < 0) {
        cli_text_add(err, "%s '%s': expected ", name, cli_quote(value).s);
        if (is_format) cli_text_add_format_names(err);
        else cli_text_add_unit_names(err);
        return CLI_TAKE_BAD;
    }
    *(is_format ? &p->psd.format : &p->psd.unit) = k;
    p->psd.pending = is_format ? "--psd-format" : "--psd-unit";
    return CLI_TAKE_OK;
}

int cli_take_psd_format(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    return take_psd_name(p, name, value, 1, err);
}

int cli_take_psd_unit(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    return take_psd_name(p, name, value, 0, err);
}

int cli_take_psd_column(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    int index, is_name;
    if (!cli_psd_column_value(name, value, &index, &is_name, err)) return CLI_TAKE_BAD;
    p->psd.column = index;
    p->psd.column_name = is_name ? value : NULL;
    p->psd.pending = "--psd-column";
    return CLI_TAKE_OK;
}

int cli_take_psd_decimal(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    const int mark = cli_psd_decimal_value(value);
    if (!mark) {
        cli_text_add(err, "%s '%s': expected point or comma", name, cli_quote(value).s);
        return CLI_TAKE_BAD;
    }
    p->psd.decimal = mark;
    p->psd.pending = "--psd-decimal";
    return CLI_TAKE_OK;
}

/* ---- numbers ---- */

int cli_take_n(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    if (!cli_parse_n(name, value, &p->opt->n, err)) return CLI_TAKE_BAD;
    p->opt->have_n = 1;
    return CLI_TAKE_OK;
}

int cli_take_tol(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    if (!cli_parse_tol(name, value, &p->opt->tol, err)) return CLI_TAKE_BAD;
    p->opt->have_tol = 1;
    return CLI_TAKE_OK;
}

/* --lower, --upper X1,...: one share bound in [0, 1] per component. */
int cli_take_bounds(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    const int lower = !strcmp(name, "--lower");
    double **list = lower ? &p->opt->lower : &p->opt->upper;
    size_t *count = lower ? &p->n_lower : &p->n_upper;
    if (!cli_parse_list(name, value, RCPACK_OPT_MAX_COMPONENTS, list, count, err)) return CLI_TAKE_BAD;
    for (size_t k = 0; k < *count; ++k)
        if (!((*list)[k] >= 0.0 && (*list)[k] <= 1.0)) {
            cli_text_add(err, "%s '%s': value %zu is outside [0, 1]", name, cli_quote(value).s, k + 1);
            return CLI_TAKE_BAD;
        }
    return CLI_TAKE_OK;
}

int cli_take_phis(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    struct cli_options *opt = p->opt;
    if (!cli_parse_list(name, value, CLI_MAX_PHIS, &opt->phis, &opt->n_phis, err)) return CLI_TAKE_BAD;
    for (size_t k = 0; k < opt->n_phis; ++k)
        if (!(opt->phis[k] >= 0.0 && opt->phis[k] < 1.0)) {
            cli_text_add(err, "%s '%s': value %zu is outside [0, 1)", name, cli_quote(value).s, k + 1);
            return CLI_TAKE_BAD;
        }
    return CLI_TAKE_OK;
}

int cli_take_phi_max(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    if (!cli_parse_one(name, value, &p->opt->phi_max, err)) return CLI_TAKE_BAD;
    if (!(p->opt->phi_max > 0.0 && p->opt->phi_max <= 1.0)) {
        cli_text_add(err, "%s '%s': must be in (0, 1]", name, cli_quote(value).s);
        return CLI_TAKE_BAD;
    }
    p->have_phi_max = 1;
    return CLI_TAKE_OK;
}

int cli_take_intrinsic(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    if (!cli_parse_one(name, value, &p->opt->intrinsic, err)) return CLI_TAKE_BAD;
    if (!(p->opt->intrinsic >= 0.0)) {
        cli_text_add(err, "%s '%s': must be >= 0", name, cli_quote(value).s);
        return CLI_TAKE_BAD;
    }
    p->have_intrinsic = 1;
    return CLI_TAKE_OK;
}

/* ---- pack3d ---- */

/* --spheres N: a whole number from 2 to CLI_MAX_SPHERES (written as -n is: 2000, 2e3). */
int cli_take_spheres(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    double v;
    if (!cli_parse_number(value, strlen(value), &v) || v != floor(v) || v < 2.0 || v > (double)CLI_MAX_SPHERES) {
        cli_text_add(err, "%s '%s': expected a whole number of spheres from 2 to %lld", name, cli_quote(value).s,
                     (long long)CLI_MAX_SPHERES);
        return CLI_TAKE_BAD;
    }
    p->opt->pack3d.spheres = (int64_t)v;
    return CLI_TAKE_OK;
}

/* --packings K: a whole number from 1 to CLI_MAX_PACKINGS. */
int cli_take_packings(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    double v;
    if (!cli_parse_number(value, strlen(value), &v) || v != floor(v) || v < 1.0 || v > CLI_MAX_PACKINGS) {
        cli_text_add(err, "%s '%s': expected a whole number of packings from 1 to %d", name, cli_quote(value).s,
                     CLI_MAX_PACKINGS);
        return CLI_TAKE_BAD;
    }
    p->opt->pack3d.packings = (int)v;
    return CLI_TAKE_OK;
}

/* --seed S: decimal digits, 0 to 2^64 - 1 (the library's seeds are 64-bit). */
int cli_take_seed(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    const size_t len = strlen(value);
    uint64_t v = 0;
    int ok = len > 0 && len <= 20 && strspn(value, "0123456789") == len;
    for (size_t i = 0; ok && i < len; ++i) {
        const unsigned d = (unsigned)(value[i] - '0');
        ok = v <= (UINT64_MAX - d) / 10;
        v = 10 * v + d;
    }
    if (!ok) {
        cli_text_add(err, "%s '%s': expected a whole number from 0 to %llu (decimal digits)", name,
                     cli_quote(value).s, (unsigned long long)UINT64_MAX);
        return CLI_TAKE_BAD;
    }
    p->opt->pack3d.seed = v;
    return CLI_TAKE_OK;
}

/* --phi-init X: in (0, RCPACK_PACK3D_PHI_INIT_MAX]. */
int cli_take_phi_init(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    double v;
    if (!cli_parse_one(name, value, &v, err)) return CLI_TAKE_BAD;
    if (!(v > 0.0 && v <= RCPACK_PACK3D_PHI_INIT_MAX)) {
        cli_text_add(err, "%s '%s': must be in (0, %g]", name, cli_quote(value).s, RCPACK_PACK3D_PHI_INIT_MAX);
        return CLI_TAKE_BAD;
    }
    p->opt->pack3d.phi_init = v;
    return CLI_TAKE_OK;
}

/* --growth-rate G: > 0 and finite (cli_parse_one refuses NaN and infinity). */
int cli_take_growth_rate(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    double v;
    if (!cli_parse_one(name, value, &v, err)) return CLI_TAKE_BAD;
    if (!(v > 0.0)) {
        cli_text_add(err, "%s '%s': must be > 0", name, cli_quote(value).s);
        return CLI_TAKE_BAD;
    }
    p->opt->pack3d.growth_rate = v;
    return CLI_TAKE_OK;
}

/* --config FILE, --picture FILE */
int cli_take_pack3d_file(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    if (value[0] == '\0') {
        cli_text_add(err, "%s: empty file name", name);
        return CLI_TAKE_BAD;
    }
    *(!strcmp(name, "--config") ? &p->opt->pack3d.config_path : &p->opt->pack3d.picture_path) = value;
    return CLI_TAKE_OK;
}

/* ---- files, flags ---- */

/* --rods FILE, --positions FILE */
int cli_take_output_file(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    if (value[0] == '\0') {
        cli_text_add(err, "%s: empty file name", name);
        return CLI_TAKE_BAD;
    }
    *(!strcmp(name, "--rods") ? &p->opt->rods_path : &p->opt->positions_path) = value;
    return CLI_TAKE_OK;
}

int cli_take_json(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    (void)name, (void)value, (void)err;
    p->opt->json = 1;
    return CLI_TAKE_OK;
}

int cli_take_help(struct cli_parse *p, const char *name, const char *value, struct cli_text *err) {
    (void)p, (void)name, (void)value, (void)err;
    return CLI_TAKE_STOP;
}

/* ---- each verb's checks ---- */

void cli_default_n_tol(struct cli_options *opt) {
    if (!opt->have_tol && !opt->have_n) opt->tol = CLI_DEFAULT_TOL;
    if (!opt->have_n) opt->n = RCPACK_N_AUTO;
}

/* A --psd-* option that no --psd follows. */
static int psd_options_used(const struct cli_parse *p, struct cli_text *err) {
    if (!p->psd.pending) return 1;
    cli_text_add(err, "%s applies to the --psd files after it, and none follows", p->psd.pending);
    return 0;
}

int cli_check_phi(struct cli_parse *p, struct cli_text *err) {
    struct cli_options *opt = p->opt;
    if (!psd_options_used(p, err)) return 0;
    if (opt->n_components == 0) {
        cli_text_add(err, "phi: no component given (use --lognormal D43,SIGMA,VOLUME, --mono D,VOLUME or --psd FILE)");
        return 0;
    }
    if ((opt->have_tol || !opt->have_n) && (opt->rods_path || opt->positions_path)) {
        cli_text_add(err, "%s needs one fixed -n N%s", opt->rods_path ? "--rods" : "--positions",
                     opt->have_tol ? " (not --tol)" : "");
        return 0;
    }
    if (opt->rods_path && opt->positions_path && !strcmp(opt->rods_path, opt->positions_path)) {
        cli_text_add(err, "--rods and --positions name the same file '%s'", cli_quote(opt->rods_path).s);
        return 0;
    }
    cli_default_n_tol(opt);
    return 1;
}

/* Bounds that admit no shares (the library allows k ulps of rounding, as
 * rcp_optimize_shares). */
static int bounds_admit_shares(const struct cli_options *opt, struct cli_text *err) {
    double sum_lower = 0.0, sum_upper = 0.0;
    const double slack = (double)opt->n_components * DBL_EPSILON;
    for (size_t i = 0; i < opt->n_components; ++i) {
        const double lo = opt->lower ? opt->lower[i] : 0.0, hi = opt->upper ? opt->upper[i] : 1.0;
        if (lo > hi) {
            cli_text_add(err, "--lower/--upper: component %zu has lower %g > upper %g", i + 1, lo, hi);
            return 0;
        }
        sum_lower += lo;
        sum_upper += hi;
    }
    if (sum_lower > 1.0 + slack) {
        cli_text_add(err, "--lower: the lower bounds sum to %g > 1: no shares satisfy them", sum_lower);
        return 0;
    }
    if (sum_upper < 1.0 - slack) {
        cli_text_add(err, "--upper: the upper bounds sum to %g < 1: no shares satisfy them", sum_upper);
        return 0;
    }
    return 1;
}

int cli_check_optimize(struct cli_parse *p, struct cli_text *err) {
    const struct cli_options *opt = p->opt;
    const size_t k = opt->n_components;
    if (k == 0) {
        cli_text_add(err, "optimize: no component given (use --lognormal D43,SIGMA, --mono D or --range DMIN,DMAX,K)");
        return 0;
    }
    if (k > RCPACK_OPT_MAX_COMPONENTS) {
        cli_text_add(err, "optimize: %zu components, at most %d", k, RCPACK_OPT_MAX_COMPONENTS);
        return 0;
    }
    const int bad_lower = opt->lower && p->n_lower != k;
    if (bad_lower || (opt->upper && p->n_upper != k)) {
        cli_text_add(err, "%s: %zu values for %zu components (one per component, in order)",
                     bad_lower ? "--lower" : "--upper", bad_lower ? p->n_lower : p->n_upper, k);
        return 0;
    }
    return bounds_admit_shares(opt, err);
}

int cli_check_viscosity(struct cli_parse *p, struct cli_text *err) {
    struct cli_options *opt = p->opt;
    if (!psd_options_used(p, err)) return 0;
    if (!opt->phis) {
        cli_text_add(err, "viscosity: --phi PHI[,PHI...] is required");
        return 0;
    }
    if (p->have_phi_max == (opt->n_components > 0)) {
        cli_text_add(err, p->have_phi_max ? "viscosity: give --phi-max or components, not both"
                                          : "viscosity: give --phi-max PHI_MAX, or components whose phi_RP is phi_max");
        return 0;
    }
    if (p->have_phi_max && (opt->have_n || opt->have_tol)) {
        cli_text_add(err, "%s: only with components (with --phi-max there is nothing to compute)",
                     opt->have_n ? "-n" : "--tol");
        return 0;
    }
    if (opt->n_components > 0) cli_default_n_tol(opt);
    return 1;
}

int cli_check_pack3d(struct cli_parse *p, struct cli_text *err) {
    const struct cli_options *opt = p->opt;
    const struct cli_pack3d_options *o = &opt->pack3d;
    if (!psd_options_used(p, err)) return 0;
    if (opt->n_components == 0) {
        cli_text_add(err,
                     "pack3d: no component given (use --lognormal D43,SIGMA,VOLUME, --mono D,VOLUME or --psd FILE)");
        return 0;
    }
    if (o->seed > UINT64_MAX - (uint64_t)(o->packings - 1)) {
        cli_text_add(err, "--seed %llu: the seeds of %d packings would pass 2^64 - 1", (unsigned long long)o->seed,
                     o->packings);
        return 0;
    }
    if (o->config_path && o->packings > 1 && !strstr(o->config_path, CLI_SEED_PLACEHOLDER)) {
        cli_text_add(err, "--config '%s': with --packings %d the name must hold %s (each packing's seed replaces it)",
                     cli_quote(o->config_path).s, o->packings, CLI_SEED_PLACEHOLDER);
        return 0;
    }
    if (o->config_path && o->picture_path && !strcmp(o->config_path, o->picture_path)) {
        cli_text_add(err, "--config and --picture name the same file '%s'", cli_quote(o->picture_path).s);
        return 0;
    }
    return 1;
}
