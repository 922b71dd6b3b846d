/* SPDX-License-Identifier: MIT */
/* Numbers and JSON of the command line's output (see cli_common.h). */
#define _POSIX_C_SOURCE 200809L

#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"

struct num num(double v) {
    struct num n;
    for (int digits = 15; digits <= 17; ++digits) {
        snprintf(n.s, sizeof n.s, "%.*g", digits, v);
        if (strtod(n.s, NULL) == v) break;
    }
    return n;
}

struct num num17(double v) {
    struct num n;
    if (isfinite(v)) snprintf(n.s, sizeof n.s, "%.17g", v);
    else snprintf(n.s, sizeof n.s, "null");
    return n;
}

void json_string(FILE *out, const char *s) {
    if (!s) {
        fputs("null", out);
        return;
    }
    fputc('"', out);
    for (const unsigned char *p = (const unsigned char *)s; *p; ++p) {
        if (*p == '"' || *p == '\\')
            fprintf(out, "\\%c", *p);
        else if (*p < 0x20)
            fprintf(out, "\\u%04x", *p);
        else
            fputc(*p, out);
    }
    fputc('"', out);
}

/* A character as a JSON string ("."), or null for 0. */
static void json_mark(FILE *out, int mark) {
    if (mark > 0x20 && mark < 0x7f) {
        const char s[2] = {(char)mark, '\0'};
        json_string(out, s);
    } else {
        fputs("null", out);
    }
}

static const char *encoding_name(int encoding) {
    return encoding == RCP_TEXT_UTF16LE ? "utf-16le" : encoding == RCP_TEXT_UTF16BE ? "utf-16be" : "utf-8";
}

/* The value column's header as the library cut it (RCPACK_PSD_NAME_SIZE
 * bytes), made valid UTF-8; null if it has none. */
static void json_value_name(FILE *out, const rcp_psd_info *r) {
    struct cli_text name = CLI_TEXT_INIT;
    cli_text_add_bytes(&name, r->value_name, sizeof r->value_name);
    json_string(out, cli_text_empty(&name) ? NULL : cli_text_str(&name));
    cli_text_free(&name);
}

/* The version-2 fields of what a psd file read: ", \"lines_after\": ...". */
static void json_psd_info_v2(FILE *out, const rcp_psd_info *r) {
    fprintf(out, ", \"lines_after\": %lld, \"value_column\": %d, \"value_columns\": %d, \"value_name\": ",
            (long long)r->lines_after, r->value_column, r->value_columns);
    json_value_name(out, r);
    fprintf(out, ", \"horizontal\": %s, \"encoding\": \"%s\", \"decimal_mark\": ", r->horizontal ? "true" : "false",
            encoding_name(r->encoding));
    json_mark(out, r->decimal_mark);
    fputs(", \"thousands_mark\": ", out);
    json_mark(out, r->thousands_mark);
}

/* A psd component: the file, its volume, and what was read (the object
 * left open: the caller closes it). */
static void json_psd_component(FILE *out, const struct cli_component *c, const rcp_psd_info *r) {
    fputs("{\"kind\": \"psd\", \"file\": ", out);
    json_string(out, c->psd_path);
    fprintf(out, ", \"volume\": %s", num(c->volume).s);
    if (r) {
        fprintf(out,
                ", \"read\": {\"format\": \"%s\", \"rows\": %lld, \"unit\": \"%s\", \"size_min\": %s, "
                "\"size_max\": %s, \"value_sum\": %s, \"full_scale\": %s",
                rcp_psd_kind_name(r->kind), (long long)r->rows, rcp_unit_name(r->unit), num(r->size_min).s,
                num(r->size_max).s, num(r->value_sum).s, num(r->full_scale).s);
        json_psd_info_v2(out, r);
        fputc('}', out);
    }
}

void json_components_counted(FILE *out, const struct cli_options *opt, const rcp_psd_info *infos,
                             const int64_t *counts) {
    fputc('[', out);
    for (size_t i = 0; i < opt->n_components; ++i) {
        const struct cli_component *c = &opt->components[i];
        if (i) fputs(", ", out);
        if (c->psd_path)
            json_psd_component(out, c, infos ? &infos[i] : NULL);
        else
            fprintf(out, "{\"kind\": \"%s\", \"d43\": %s, \"sigma\": %s, \"volume\": %s",
                    c->mono ? "mono" : "lognormal", num(c->d43).s, num(c->sigma).s, num(c->volume).s);
        if (counts) fprintf(out, ", \"spheres\": %" PRId64, counts[i]);
        fputc('}', out);
    }
    fputc(']', out);
}

void json_components(FILE *out, const struct cli_options *opt, const rcp_psd_info *infos) {
    json_components_counted(out, opt, infos, NULL);
}

void json_version(FILE *out) {
    int a = 0, b = 0, c = 0;
    rcp_version(&a, &b, &c);
    fprintf(out, "\"library_version\": \"%d.%d.%d\"", a, b, c);
}
