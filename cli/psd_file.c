/* Reading a particle-size distribution file (see psd_file.h). */
#include "psd_file.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_text.h"

static void fail(char err[PSD_ERROR_SIZE], const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    cli_vformat(err, PSD_ERROR_SIZE, fmt, ap);
    va_end(ap);
}

/* A growable array of doubles. */
struct vec {
    double *v;
    size_t n, cap;
};

static int push(struct vec *a, double x) {
    if (a->n == a->cap) {
        size_t cap = a->cap ? 2 * a->cap : 64;
        double *v = realloc(a->v, cap * sizeof *v);
        if (!v) return 0;
        a->v = v;
        a->cap = cap;
    }
    a->v[a->n++] = x;
    return 1;
}

#define MAX_FIELDS 4

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* Splits one line into fields: at each ',' or ';' if the line has one (empty
 * fields count), else at runs of blanks. Fields are trimmed. Returns the
 * number of fields (MAX_FIELDS + 1 if there are more), each [fs, fe). */
static int split(const char *s, const char *e, const char *fs[], const char *fe[]) {
    int n = 0;
    int delimited = memchr(s, ',', (size_t)(e - s)) || memchr(s, ';', (size_t)(e - s));
    const char *p = s;
    for (;;) {
        while (p < e && is_blank(*p)) ++p;
        if (!delimited && p == e) break;
        const char *q = p;
        if (delimited)
            while (q < e && *q != ',' && *q != ';') ++q;
        else
            while (q < e && !is_blank(*q)) ++q;
        const char *t = q;
        while (t > p && is_blank(t[-1])) --t;
        if (n == MAX_FIELDS) return MAX_FIELDS + 1;
        fs[n] = p;
        fe[n] = t;
        ++n;
        if (delimited) {
            if (q == e) break;
            p = q + 1;
        } else {
            p = q;
        }
    }
    return n;
}

/* A finite double spanning all of [s, e). */
static int number(const char *s, const char *e, double *out) {
    char buf[64];
    size_t len = (size_t)(e - s);
    if (len == 0 || len >= sizeof buf) return 0;
    memcpy(buf, s, len);
    buf[len] = '\0';
    char *end;
    errno = 0;
    double v = strtod(buf, &end);
    if (*end != '\0' || !isfinite(v)) return 0;
    if (errno == ERANGE && fabs(v) > 1.0) return 0;
    *out = v;
    return 1;
}

static const char *field_text(const char *s, const char *e, char buf[48]) {
    size_t len = (size_t)(e - s);
    if (len > 40) {
        memcpy(buf, s, 37);
        memcpy(buf + 37, "...", 4);
    } else {
        memcpy(buf, s, len);
        buf[len] = '\0';
    }
    return buf;
}

int psd_parse(const char *text, size_t len, const char *name, struct psd_data *out, char err[PSD_ERROR_SIZE]) {
    struct vec a = {0}, b = {0}, c = {0};
    int fields = 0; /* of the format, once known */
    int seen_data = 0, header_allowed = 1, weighted = 0;
    long line = 0;
    double prev_upper = 0.0;
    const char *p = text, *end = text + len;
    memset(out, 0, sizeof *out);
    if (!name) name = "input";
    err[0] = '\0';
    while (p < end) {
        const char *eol = memchr(p, '\n', (size_t)(end - p));
        if (!eol) eol = end;
        ++line;
        const char *s = p;
        p = eol < end ? eol + 1 : end;
        while (s < eol && (*s == ' ' || *s == '\t' || *s == '\r')) ++s;
        if (s == eol || *s == '#') continue;
        if (memchr(s, '\0', (size_t)(eol - s))) {
            fail(err, "%s:%ld: not a text line (NUL byte)", name, line);
            goto bad;
        }
        const char *fs[MAX_FIELDS], *fe[MAX_FIELDS];
        int n = split(s, eol, fs, fe);
        double x[MAX_FIELDS];
        int numeric = 1, any_number = 0, bad_field = -1;
        for (int i = 0; i < n && i < MAX_FIELDS; ++i) {
            if (!number(fs[i], fe[i], &x[i])) {
                numeric = 0;
                if (bad_field < 0) bad_field = i;
            } else {
                any_number = 1;
            }
        }
        if (!any_number && header_allowed && n <= MAX_FIELDS) { /* a header line: no field is a number */
            header_allowed = 0;
            continue;
        }
        header_allowed = 0;
        if (!seen_data) {
            if (n == 3) fields = 3;
            else if (n == 1 || n == 2) fields = n;
            else {
                fail(err, "%s:%ld: expected 3 fields (lower edge, upper edge, volume %%) or a diameter "
                          "[and a number weight], got %s%d fields", name, line, n > MAX_FIELDS ? "more than " : "",
                     n > MAX_FIELDS ? MAX_FIELDS : n);
                goto bad;
            }
            weighted = fields == 2;
        }
        if (n != fields) {
            if (fields == 3)
                fail(err, "%s:%ld: expected 3 fields (lower edge, upper edge, volume %%), got %s%d", name, line,
                     n > MAX_FIELDS ? "more than " : "", n > MAX_FIELDS ? MAX_FIELDS : n);
            else
                fail(err, "%s:%ld: expected %s, got %s%d fields", name, line,
                     fields == 1 ? "1 field (a diameter)" : "2 fields (diameter, number weight)",
                     n > MAX_FIELDS ? "more than " : "", n > MAX_FIELDS ? MAX_FIELDS : n);
            goto bad;
        }
        if (!numeric) {
            char buf[48];
            fail(err, "%s:%ld: field %d '%s' is not a finite number", name, line, bad_field + 1,
                 field_text(fs[bad_field], fe[bad_field], buf));
            goto bad;
        }
        if (fields == 3) {
            if (!(x[0] > 0.0) || !(x[1] > x[0])) {
                fail(err, "%s:%ld: class edges must satisfy 0 < lower < upper (got %g, %g)", name, line, x[0], x[1]);
                goto bad;
            }
            if (seen_data && x[0] != prev_upper) {
                fail(err, "%s:%ld: class starts at %.17g but the previous one ended at %.17g "
                          "(classes must be contiguous and increasing)", name, line, x[0], prev_upper);
                goto bad;
            }
            if (!(x[2] >= 0.0)) {
                fail(err, "%s:%ld: volume percent must be >= 0 (got %g)", name, line, x[2]);
                goto bad;
            }
            if ((!seen_data && !push(&a, x[0])) || !push(&a, x[1]) || !push(&b, x[2] / 100.0)) goto nomem;
            prev_upper = x[1];
        } else {
            if (!(x[0] > 0.0)) {
                fail(err, "%s:%ld: a diameter must be > 0 (got %g)", name, line, x[0]);
                goto bad;
            }
            if (weighted && !(x[1] >= 0.0)) {
                fail(err, "%s:%ld: a number weight must be >= 0 (got %g)", name, line, x[1]);
                goto bad;
            }
            if (!push(&c, x[0]) || (weighted && !push(&b, x[1]))) goto nomem;
        }
        seen_data = 1;
    }
    if (!seen_data) {
        fail(err, "%s: no data rows", name);
        goto bad;
    }
    if (fields == 3) {
        out->kind = PSD_TABLE;
        out->n = (int64_t)b.n;
        out->edges = a.v;
        out->shares = b.v;
    } else {
        out->kind = PSD_SAMPLE;
        out->n = (int64_t)c.n;
        out->diameters = c.v;
        out->weights = weighted ? b.v : NULL;
        if (!weighted) free(b.v);
        free(a.v);
    }
    return 0;
nomem:
    fail(err, "%s:%ld: out of memory", name, line);
bad:
    free(a.v);
    free(b.v);
    free(c.v);
    memset(out, 0, sizeof *out);
    return -1;
}

int psd_read(const char *path, struct psd_data *out, char err[PSD_ERROR_SIZE]) {
    memset(out, 0, sizeof *out);
    FILE *f = fopen(path, "rb");
    if (!f) {
        fail(err, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap);
    for (;;) {
        if (!buf) {
            fclose(f);
            fail(err, "%s: out of memory", path);
            return -1;
        }
        len += fread(buf + len, 1, cap - len, f);
        if (len < cap) break;
        char *nb = realloc(buf, 2 * cap);
        if (!nb) free(buf);
        buf = nb;
        cap *= 2;
    }
    const int read_error = ferror(f);
    fclose(f);
    if (read_error) {
        free(buf);
        fail(err, "%s: read error", path);
        return -1;
    }
    const int r = psd_parse(buf, len, path, out, err);
    free(buf);
    return r;
}

int psd_add(rcp_dist *d, const struct psd_data *data, double volume) {
    if (!data) return RCP_ENULL;
    if (data->kind == PSD_TABLE) return rcp_dist_add_table(d, data->n, data->edges, data->shares, volume);
    if (data->kind == PSD_SAMPLE) return rcp_dist_add_sample(d, data->n, data->diameters, data->weights, volume);
    return RCP_EINVAL;
}

void psd_free(struct psd_data *data) {
    if (!data) return;
    free(data->edges);
    free(data->shares);
    free(data->diameters);
    free(data->weights);
    memset(data, 0, sizeof *data);
}
