/* SPDX-License-Identifier: MIT */
/* Values of the command line and of batch jobs (see cli_values.h). */
#include "cli_values.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rcpack.h"

int cli_parse_number(const char *s, size_t len, double *out) {
    char buf[64]; /* a number is shorter: longer is not one */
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

int cli_parse_one(const char *opt, const char *value, double *out, struct cli_text *err) {
    if (cli_parse_number(value, strlen(value), out)) return 1;
    cli_text_add(err, "%s '%s': not a finite number", opt, cli_quote(value).s);
    return 0;
}

static int rods_out_of_range(const char *opt, const char *value, struct cli_text *err) {
    cli_text_add(err, "%s '%s': the number of rods must be between 1 and %lld", opt, cli_quote(value).s,
                 (long long)RCPACK_MAX_RODS);
    return 0;
}

int cli_parse_n(const char *opt, const char *value, int64_t *out, struct cli_text *err) {
    const size_t len = strlen(value);
    if (len > 0 && !isspace((unsigned char)value[0])) { /* digits: exact beyond 2^53 */
        char *end;
        errno = 0;
        const long long v = strtoll(value, &end, 10);
        if (*end == '\0' && errno == 0) {
            if (v < 1 || v > RCPACK_MAX_RODS) return rods_out_of_range(opt, value, err);
            *out = (int64_t)v;
            return 1;
        }
    }
    double d; /* 1e6 */
    if (!cli_parse_number(value, len, &d) || d != floor(d)) {
        cli_text_add(err, "%s '%s': not a whole number", opt, cli_quote(value).s);
        return 0;
    }
    if (!(d >= 1.0 && d <= (double)RCPACK_MAX_RODS)) return rods_out_of_range(opt, value, err);
    *out = (int64_t)d;
    return 1;
}

int cli_parse_tol(const char *opt, const char *value, double *out, struct cli_text *err) {
    if (!cli_parse_one(opt, value, out, err)) return 0;
    if (*out > 0.0) return 1;
    cli_text_add(err, "%s '%s': must be > 0", opt, cli_quote(value).s);
    return 0;
}

int cli_parse_list(const char *opt, const char *value, size_t max, double **out, size_t *count,
                   struct cli_text *err) {
    size_t k = 1;
    for (const char *p = value; *p; ++p) k += *p == ',';
    if (k > max) {
        cli_text_add(err, "%s: more than %zu values", opt, max);
        return 0;
    }
    double *v = malloc(k * sizeof *v);
    if (!v) {
        cli_text_add(err, "%s: out of memory", opt);
        return 0;
    }
    const char *p = value;
    for (size_t i = 0; i < k; ++i) {
        const char *comma = strchr(p, ',');
        const size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (!cli_parse_number(p, len, &v[i])) {
            if (len == 0)
                cli_text_add(err, "%s '%s': value %zu is missing", opt, cli_quote(value).s, i + 1);
            else
                cli_text_add(err, "%s '%s': '%.*s' is not a finite number", opt, cli_quote(value).s,
                             (int)(len < 40 ? len : 40), p);
            free(v);
            return 0;
        }
        p = comma ? comma + 1 : p + len;
    }
    *out = v;
    *count = k;
    return 1;
}

/* ---- psd formats, units, columns, decimal marks ---- */

int cli_psd_name_value(const char *value, int is_format) {
    for (int k = 0; k < 16; ++k) {
        const char *n = is_format ? rcp_psd_kind_name(k) : rcp_unit_name(k);
        if (!n) break;
        if (!strcmp(n, value)) return k;
    }
    return -1;
}

/* "a, b, c or d" of the names name(first..), then of name(last) if last >= 0. */
static void add_names(struct cli_text *t, const char *(*name)(int), int first, int last) {
    int count = 0;
    while (name(first + count)) ++count;
    const int total = count + (last >= 0);
    for (int i = 0; i < total; ++i) {
        const char *n = i < count ? name(first + i) : name(last);
        cli_text_add(t, "%s%s", i == 0 ? "" : i + 1 == total ? " or " : ", ", n);
    }
}

void cli_text_add_format_names(struct cli_text *t) { add_names(t, rcp_psd_kind_name, RCP_PSD_AUTO, -1); }

void cli_text_add_unit_names(struct cli_text *t) { add_names(t, rcp_unit_name, RCP_UNIT_NONE + 1, RCP_UNIT_NONE); }

int cli_psd_column_value(const char *opt, const char *value, int *index, int *is_name, struct cli_text *err) {
    *index = 0;
    *is_name = 0;
    if (value[0] == '\0') {
        cli_text_add(err, "%s '': empty (give the value column's header as written, or its index from 1)", opt);
        return 0;
    }
    if (value[strspn(value, "0123456789")] != '\0') {
        *is_name = 1;
        return 1;
    }
    long long v = 0;
    for (const char *p = value; *p && v <= INT_MAX; ++p) v = 10 * v + (*p - '0');
    if (v < 1 || v > INT_MAX) {
        cli_text_add(err, "%s '%s': %s", opt, cli_quote(value).s,
                     v < 1 ? "columns are counted from 1" : "not a column index (too large)");
        return 0;
    }
    *index = (int)v;
    return 1;
}

int cli_psd_decimal_value(const char *value) {
    return !strcmp(value, "point") ? '.' : !strcmp(value, "comma") ? ',' : 0;
}

const char *cli_psd_decimal_name(int mark) { return mark == '.' ? "point" : mark == ',' ? "comma" : NULL; }

/* ---- a component's ranges, the library's limits ---- */

enum cli_field cli_component_check(const struct cli_component *c) {
    if (!c->psd_path) {
        if (!(c->d43 > 0.0)) return CLI_FIELD_D43;
        if (!(c->sigma >= 0.0)) return CLI_FIELD_SIGMA;
    }
    return c->volume >= 0.0 ? CLI_FIELD_NONE : CLI_FIELD_VOLUME;
}

const char *cli_field_rule(enum cli_field field) { return field == CLI_FIELD_D43 ? "must be > 0" : "must be >= 0"; }

/* A limit as written in messages: %g, the exponent without its sign and
 * leading zeros (1e12, not 1e+12). */
static void add_limit(struct cli_text *t, double v) {
    char g[32];
    snprintf(g, sizeof g, "%g", v);
    char *e = strchr(g, 'e');
    if (!e) {
        cli_text_add(t, "%s", g);
        return;
    }
    const char *digits = e + 1 + (e[1] == '+' || e[1] == '-');
    while (digits[0] == '0' && digits[1]) ++digits;
    cli_text_add(t, "%.*s%s%s", (int)(e - g + 1), g, e[1] == '-' ? "-" : "", digits);
}

void cli_text_add_supported_range(struct cli_text *t) {
    cli_text_add(t, " (sigma <= ");
    add_limit(t, RCPACK_SIGMA_MAX);
    cli_text_add(t, ", d43 ratios <= ");
    add_limit(t, RCPACK_DIAMETER_RATIO_MAX);
    cli_text_add(t, ")");
}

char *cli_strdup(const char *s) {
    const size_t len = strlen(s) + 1;
    char *out = malloc(len);
    if (out) memcpy(out, s, len);
    return out;
}
