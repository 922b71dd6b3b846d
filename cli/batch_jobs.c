/* rcpack batch: the input read as a list of jobs (see batch_jobs.h). JSON
 * is parsed by cJSON; CSV by the splitter below (RFC 4180 quoting, one row
 * a line). */
#define _POSIX_C_SOURCE 200809L

#include "batch_jobs.h"

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "cli_text.h"
#include "rcpack.h"

/* ---- messages ---- */

static void job_fail(struct batch_job *job, const char *fmt, ...) {
    if (job->error) return; /* the first problem of a line is the one reported */
    char text[BATCH_ERROR_SIZE];
    va_list ap;
    va_start(ap, fmt);
    cli_vformat(text, sizeof text, fmt, ap);
    va_end(ap);
    job->error = strdup(text); /* NULL if out of memory: then batch_parse's "out of memory" */
}

static void set_err(char err[BATCH_ERROR_SIZE], const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    cli_vformat(err, BATCH_ERROR_SIZE, fmt, ap);
    va_end(ap);
}


/* ---- what jobs share ---- */

static struct cli_component *add_component(struct batch_job *job) {
    struct cli_options *o = &job->opt;
    struct cli_component *c = realloc(o->components, (o->n_components + 1) * sizeof *c);
    if (!c) return NULL;
    o->components = c;
    c = &o->components[o->n_components++];
    memset(c, 0, sizeof *c);
    c->batch_index = (int)o->n_components;
    c->text = "";
    c->psd_format = RCP_PSD_AUTO;
    c->psd_unit = RCP_UNIT_NONE;
    return c;
}

/* n and tol of a job: its own if it names either (n alone: fixed N, as
 * rcpack phi -n), else the batch's. */
static void set_n_tol(struct batch_job *job, int have_n, int64_t n, int have_tol, double tol,
                      const struct batch_defaults *d) {
    struct cli_options *o = &job->opt;
    o->quiet = 1;
    if (have_n || have_tol) {
        o->tol = have_tol ? tol : 0.0;
        o->n = have_n ? n : RCPACK_N_AUTO;
        o->have_n = have_n;
    } else {
        o->tol = d->tol;
        o->n = d->n;
        o->have_n = d->n != RCPACK_N_AUTO;
    }
}

static int valid_n(double v) { return v == floor(v) && v >= 1.0 && v <= (double)RCPACK_MAX_RODS; }

/* The file of a psd component: joined to psd_dir if relative. */
static char *psd_path_of(const char *path, const struct batch_defaults *d) {
    if (path[0] == '/' || !d->psd_dir || !d->psd_dir[0]) return strdup(path);
    const size_t a = strlen(d->psd_dir), b = strlen(path);
    char *out = malloc(a + b + 2);
    if (!out) return NULL;
    memcpy(out, d->psd_dir, a);
    size_t k = a;
    if (d->psd_dir[a - 1] != '/') out[k++] = '/';
    memcpy(out + k, path, b + 1);
    return out;
}

/* An id: printable UTF-8, not empty, at most 256 bytes. */
static int valid_id(const char *s) {
    const size_t len = strlen(s);
    if (len == 0 || len > 256 || !cli_valid_utf8(s)) return 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; ++p)
        if (*p < 0x20 || *p == 0x7f) return 0;
    return 1;
}

/* ---- JSON Lines ---- */

/* The key of an object that is not in names (NULL-terminated), or a key
 * given twice: a message into the job. Returns 1 if all keys are fine. */
static int check_keys(const cJSON *obj, const char *const *names, const char *where, struct batch_job *job) {
    for (const cJSON *k = obj->child; k; k = k->next) {
        int known = 0;
        for (const char *const *n = names; *n; ++n) known |= !strcmp(*n, k->string);
        if (!known) {
            char list[160] = "";
            for (const char *const *n = names; *n; ++n)
                snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", n == names ? "" : ", ", *n);
            job_fail(job, "%sunknown field \"%s\" (expected %s)", where, cli_quote(k->string).s, list);
            return 0;
        }
        for (const cJSON *e = obj->child; e != k; e = e->next)
            if (!strcmp(e->string, k->string)) {
                job_fail(job, "%sfield \"%s\" given twice", where, cli_quote(k->string).s);
                return 0;
            }
    }
    return 1;
}

/* A finite number field; required or with a default. */
static int number_field(const cJSON *obj, const char *name, int required, double fallback, double *out,
                        const char *where, struct batch_job *job) {
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, name);
    if (!v) {
        if (required) {
            job_fail(job, "%s\"%s\" is missing", where, name);
            return 0;
        }
        *out = fallback;
        return 1;
    }
    if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble)) {
        job_fail(job, "%s\"%s\" must be a finite number", where, name);
        return 0;
    }
    *out = v->valuedouble;
    return 1;
}

static const char *const job_keys[] = {"id", "task", "components", "n", "tol", "lower", "upper", NULL};
static const char *const lognormal_keys[] = {"kind", "d43", "sigma", "volume", NULL};
static const char *const mono_keys[] = {"kind", "d", "volume", NULL};
static const char *const optimize_lognormal_keys[] = {"kind", "d43", "sigma", NULL};
static const char *const optimize_mono_keys[] = {"kind", "d", NULL};
static const char *const psd_keys[] = {"kind", "path", "volume", "format", "unit", "column", "decimal", "columns",
                                       NULL};


/* A psd component's "column" (a header as a string, or an index from 1),
 * "decimal" ("point" or "comma") and "columns" ("each": one job per
 * candidate value column, expanded by batch_expand_columns). */
static int parse_psd_column(const cJSON *c, struct cli_component *out, const char *where, struct batch_job *job) {
    const cJSON *column = cJSON_GetObjectItemCaseSensitive(c, "column");
    const cJSON *columns = cJSON_GetObjectItemCaseSensitive(c, "columns");
    const cJSON *decimal = cJSON_GetObjectItemCaseSensitive(c, "decimal");
    if (column && columns) {
        job_fail(job, "%s\"column\" and \"columns\": give one (\"column\" reads one value column, \"columns\": "
                      "\"each\" makes a job of each)", where);
        return 0;
    }
    if (columns) {
        if (!cJSON_IsString(columns) || strcmp(columns->valuestring, "each") != 0) {
            job_fail(job, "%s\"columns\" must be \"each\" (a job for each candidate value column of the file)", where);
            return 0;
        }
        out->psd_each = 1;
    }
    if (column) {
        const double v = cJSON_IsNumber(column) ? column->valuedouble : 0.0;
        if (cJSON_IsString(column) && column->valuestring[0]) {
            if (!(out->psd_column_name = strdup(column->valuestring))) {
                job_fail(job, "out of memory");
                return 0;
            }
        } else if (cJSON_IsNumber(column) && v == floor(v) && v >= 1.0 && v <= (double)INT_MAX) {
            out->psd_column = (int)v;
        } else {
            job_fail(job, "%s\"column\" must be the value column's header as written (a string) or its index "
                          "from 1 (a whole number)", where);
            return 0;
        }
    }
    if (decimal) {
        out->psd_decimal = cJSON_IsString(decimal) ? cli_psd_decimal_value(decimal->valuestring) : 0;
        if (!out->psd_decimal) {
            job_fail(job, "%s\"decimal\" must be \"point\" or \"comma\"", where);
            return 0;
        }
    }
    return 1;
}

static void parse_json_component(const cJSON *c, int index, const struct batch_defaults *d, struct batch_job *job) {
    const int optimize = job->opt.action == CLI_OPTIMIZE;
    char where[48];
    snprintf(where, sizeof where, "components[%d]: ", index);
    if (!cJSON_IsObject(c)) {
        job_fail(job, "%sa component is an object with a \"kind\"", where);
        return;
    }
    const cJSON *kind = cJSON_GetObjectItemCaseSensitive(c, "kind");
    if (!cJSON_IsString(kind)) {
        job_fail(job, "%s\"kind\" is missing (\"lognormal\", \"mono\" or \"psd\")", where);
        return;
    }
    const char *k = kind->valuestring;
    const int lognormal = !strcmp(k, "lognormal"), mono = !strcmp(k, "mono"), psd = !strcmp(k, "psd");
    if (!lognormal && !mono && !psd) {
        job_fail(job, "%sunknown kind \"%s\" (expected \"lognormal\", \"mono\" or \"psd\")", where, cli_quote(k).s);
        return;
    }
    if (optimize && psd) {
        job_fail(job, "%san optimize job takes lognormal and mono components", where);
        return;
    }
    if (optimize && cJSON_GetObjectItemCaseSensitive(c, "volume")) {
        job_fail(job, "%san optimize job's components take no \"volume\": the shares are the result", where);
        return;
    }
    if (!check_keys(c,
                    lognormal ? (optimize ? optimize_lognormal_keys : lognormal_keys)
                    : mono    ? (optimize ? optimize_mono_keys : mono_keys)
                              : psd_keys,
                    where, job))
        return;
    struct cli_component *out = add_component(job);
    if (!out) {
        job_fail(job, "out of memory");
        return;
    }
    if (psd) {
        const cJSON *path = cJSON_GetObjectItemCaseSensitive(c, "path");
        if (!cJSON_IsString(path) || !path->valuestring[0]) {
            job_fail(job, "%s\"path\" (the file, a string) is missing", where);
            return;
        }
        if (!number_field(c, "volume", 0, 1.0, &out->volume, where, job)) return;
        for (int f = 0; f < 2; ++f) {
            const char *key = f == 0 ? "format" : "unit";
            const cJSON *v = cJSON_GetObjectItemCaseSensitive(c, key);
            if (!v) continue;
            const int value = cJSON_IsString(v) ? cli_psd_name_value(v->valuestring, f == 0) : -1;
            if (value < 0) {
                char units[CLI_UNIT_NAMES_SIZE];
                cli_psd_unit_names(units);
                job_fail(job, "%s\"%s\" must be %s%s", where, key, f == 0 ? "one of " : "",
                         f == 0 ? "auto, classes, lower-edges, upper-edges, undersize, oversize or sample" : units);
                return;
            }
            *(f == 0 ? &out->psd_format : &out->psd_unit) = value;
        }
        if (!parse_psd_column(c, out, where, job)) return;
        out->psd_path = psd_path_of(path->valuestring, d);
        if (!out->psd_path) job_fail(job, "out of memory");
    } else {
        out->mono = mono;
        if (!number_field(c, mono ? "d" : "d43", 1, 0.0, &out->d43, where, job)) return;
        if (!mono && !number_field(c, "sigma", 1, 0.0, &out->sigma, where, job)) return;
        if (!optimize && !number_field(c, "volume", 1, 0.0, &out->volume, where, job)) return;
        if (!(out->d43 > 0.0)) job_fail(job, "%s\"%s\" must be > 0", where, mono ? "d" : "d43");
        if (!(out->sigma >= 0.0)) job_fail(job, "%s\"sigma\" must be >= 0", where);
    }
    if (!(out->volume >= 0.0)) job_fail(job, "%s\"volume\" must be >= 0", where);
}

static void parse_json_job(char *text, const struct batch_defaults *d, struct batch_job *job) {
    const char *end = NULL;
    /* cJSON would end a string at an escaped NUL: "mono\u0000x" read as
     * "mono". Refused (so is a literal backslash before u0000, rarer). */
    if (strstr(text, "\\u0000")) {
        job_fail(job, "a NUL character (\\u0000) in a string");
        return;
    }
    cJSON *root = cJSON_ParseWithOpts(text, &end, 1);
    if (!root) {
        const size_t at = end && end >= text ? (size_t)(end - text) : 0;
        job_fail(job, "not JSON (at byte %zu: '%s')", at + 1, cli_quote(text + (at < strlen(text) ? at : 0)).s);
        return;
    }
    if (!cJSON_IsObject(root)) {
        job_fail(job, "a job is a JSON object {\"id\": ..., \"components\": [...]}");
        cJSON_Delete(root);
        return;
    }
    const cJSON *id = cJSON_GetObjectItemCaseSensitive(root, "id");
    if (cJSON_IsString(id) && valid_id(id->valuestring)) {
        job->id = strdup(id->valuestring);
    } else if (cJSON_IsNumber(id) && id->valuedouble == floor(id->valuedouble) && fabs(id->valuedouble) < 9e15) {
        char buf[32];
        snprintf(buf, sizeof buf, "%.0f", id->valuedouble);
        job->id = strdup(buf);
    } else {
        job_fail(job, id ? "\"id\" must be a string of 1 to 256 bytes of printable UTF-8, or a whole number"
                         : "\"id\" is missing");
    }
    const cJSON *task = cJSON_GetObjectItemCaseSensitive(root, "task");
    if (task && !(cJSON_IsString(task) && (!strcmp(task->valuestring, "phi") || !strcmp(task->valuestring, "optimize"))))
        job_fail(job, "\"task\" must be \"phi\" (the default) or \"optimize\"");
    else if (task && !strcmp(task->valuestring, "optimize"))
        job->opt.action = CLI_OPTIMIZE;
    const int optimize = job->opt.action == CLI_OPTIMIZE;
    if (!job->error && check_keys(root, job_keys, "", job)) {
        const cJSON *comps = cJSON_GetObjectItemCaseSensitive(root, "components");
        if (!cJSON_IsArray(comps) || !comps->child) {
            job_fail(job, "\"components\" must be a non-empty array of components");
        } else if (cJSON_GetArraySize(comps) > (optimize ? RCPACK_OPT_MAX_COMPONENTS : BATCH_MAX_COMPONENTS)) {
            job_fail(job, "\"components\": more than %d", optimize ? RCPACK_OPT_MAX_COMPONENTS : BATCH_MAX_COMPONENTS);
        } else {
            int i = 0;
            for (const cJSON *c = comps->child; c && !job->error; c = c->next) parse_json_component(c, i++, d, job);
            int each = -1;
            for (size_t k = 0; k < job->opt.n_components && !job->error; ++k) {
                if (!job->opt.components[k].psd_each) continue;
                if (each >= 0)
                    job_fail(job, "components[%zu]: \"columns\": \"each\" again (components[%d] has it): at most one "
                                  "component of a job expands into its columns", k, each);
                each = (int)k;
            }
        }
        double n = 0.0, tol = 0.0;
        const int have_n = cJSON_GetObjectItemCaseSensitive(root, "n") != NULL;
        const int have_tol = cJSON_GetObjectItemCaseSensitive(root, "tol") != NULL;
        if (have_n && number_field(root, "n", 1, 0.0, &n, "", job) && !valid_n(n))
            job_fail(job, "\"n\" must be a whole number from 1 to %lld", (long long)RCPACK_MAX_RODS);
        if (have_tol && number_field(root, "tol", 1, 0.0, &tol, "", job) && !(tol > 0.0))
            job_fail(job, "\"tol\" must be > 0");
        for (int b = 0; b < 2; ++b) {
            const char *key = b ? "upper" : "lower";
            const cJSON *v = cJSON_GetObjectItemCaseSensitive(root, key);
            if (!v) continue;
            if (!optimize) {
                job_fail(job, "\"%s\": only an optimize job (\"task\": \"optimize\") takes bounds", key);
                break;
            }
            const int k = cJSON_GetArraySize(v);
            if (!cJSON_IsArray(v) || k != (int)job->opt.n_components) {
                job_fail(job, "\"%s\" must be an array of %zu numbers, one per component", key,
                         job->opt.n_components);
                break;
            }
            double *x = malloc((size_t)(k ? k : 1) * sizeof *x);
            if (!x) {
                job_fail(job, "out of memory");
                break;
            }
            *(b ? &job->opt.upper : &job->opt.lower) = x;
            int i = 0;
            for (const cJSON *e = v->child; e; e = e->next, ++i) {
                if (!cJSON_IsNumber(e) || !(e->valuedouble >= 0.0 && e->valuedouble <= 1.0)) {
                    job_fail(job, "\"%s\"[%d] must be a number in [0, 1]", key, i);
                    break;
                }
                x[i] = e->valuedouble;
            }
        }
        if (optimize) {
            if (have_tol) job_fail(job, "an optimize job takes no \"tol\" (its phi_RP are at a fixed \"n\")");
            job->opt.quiet = 1;
            job->opt.tol = 0.0;
            job->opt.n = have_n && valid_n(n) ? (int64_t)n : CLI_DEFAULT_N;
            job->opt.have_n = have_n;
        } else {
            set_n_tol(job, have_n, valid_n(n) ? (int64_t)n : 1, have_tol, tol, d);
        }
    }
    cJSON_Delete(root);
}

/* ---- CSV ---- */

/* Splits a line into at most max fields (quotes: RFC 4180, "" inside a
 * quoted field), trimmed of spaces outside quotes; into buf (as long as the
 * line + 1), fields[] pointing into it. Returns the number of fields, or -1
 * for a quote left open or text after a closing quote. */
int batch_split_csv(const char *line, char *buf, char **fields, int max) {
    int n = 0;
    const char *p = line;
    char *w = buf;
    for (;;) {
        while (*p == ' ' || *p == '\t') ++p;
        if (n == max) return max + 1;
        fields[n++] = w;
        if (*p == '"') {
            ++p;
            for (;;) {
                if (!*p) return -1;
                if (*p == '"') {
                    if (p[1] == '"') {
                        *w++ = '"';
                        p += 2;
                        continue;
                    }
                    ++p;
                    break;
                }
                *w++ = *p++;
            }
            while (*p == ' ' || *p == '\t') ++p;
            if (*p && *p != ',') return -1;
        } else {
            char *start = w;
            while (*p && *p != ',') *w++ = *p++;
            while (w > start && (w[-1] == ' ' || w[-1] == '\t')) --w;
        }
        *w++ = '\0';
        if (!*p) return n;
        ++p; /* the comma */
    }
}

/* What each column of the CSV header is. */
enum { COL_ID, COL_N, COL_TOL, COL_D43, COL_SIGMA, COL_VOLUME };
struct csv_layout {
    int columns;
    int *what, *component; /* per column: COL_*, and for the component columns 0 (unsuffixed) or K >= 1 */
    int components;        /* 0: the unsuffixed d43, sigma[, volume]; else d43_K.. for K = 1..components */
};

#define CSV_MAX_COLUMNS (3 * 64 + 3)

static int parse_csv_header(const char *line, struct csv_layout *L, char err[BATCH_ERROR_SIZE]) {
    char *buf = malloc(strlen(line) + 1);
    char *fields[CSV_MAX_COLUMNS + 1];
    if (!buf) {
        set_err(err, "out of memory");
        return 0;
    }
    const int n = batch_split_csv(line, buf, fields, CSV_MAX_COLUMNS);
    int ok = 0;
    L->what = L->component = NULL;
    if (n < 0 || n > CSV_MAX_COLUMNS) {
        set_err(err, n < 0 ? "the CSV header has a quote left open" : "the CSV header has more than %d columns",
                CSV_MAX_COLUMNS);
        goto out;
    }
    L->columns = n;
    L->what = calloc((size_t)n, sizeof *L->what);
    L->component = calloc((size_t)n, sizeof *L->component);
    if (!L->what || !L->component) {
        set_err(err, "out of memory");
        goto out;
    }
    int seen_plain = 0, max_k = 0, have_id = 0;
    unsigned char has[65][3];
    memset(has, 0, sizeof has);
    for (int i = 0; i < n; ++i) {
        char *f = fields[i];
        for (char *q = f; *q; ++q) *q = (char)tolower((unsigned char)*q);
        const char *base[] = {"d43", "sigma", "volume"};
        int kind = -1, k = 0;
        if (!strcmp(f, "id")) kind = COL_ID;
        else if (!strcmp(f, "n")) kind = COL_N;
        else if (!strcmp(f, "tol")) kind = COL_TOL;
        for (int b = 0; b < 3 && kind < 0; ++b) {
            const size_t len = strlen(base[b]);
            if (strncmp(f, base[b], len)) continue;
            if (f[len] == '\0') {
                kind = COL_D43 + b;
            } else if (f[len] == '_' && isdigit((unsigned char)f[len + 1])) {
                char *end;
                const long v = strtol(f + len + 1, &end, 10);
                if (*end == '\0' && v >= 1 && v <= 64 && f[len + 1] != '0') {
                    kind = COL_D43 + b;
                    k = (int)v;
                }
            }
        }
        if (kind < 0) {
            set_err(err,
                    "CSV header: unknown column '%s' (expected id, d43, sigma, volume or d43_K, sigma_K, "
                    "volume_K for K = 1, 2, ..., and optionally n, tol)",
                    cli_quote(fields[i]).s);
            goto out;
        }
        for (int j = 0; j < i; ++j)
            if (L->what[j] == kind && L->component[j] == k) {
                set_err(err, "CSV header: column '%s' given twice", cli_quote(fields[i]).s);
                goto out;
            }
        L->what[i] = kind;
        L->component[i] = k;
        have_id |= kind == COL_ID;
        if (kind >= COL_D43) {
            has[k][kind - COL_D43] = 1;
            if (k == 0) seen_plain = 1;
            if (k > max_k) max_k = k;
        }
    }
    if (!have_id) {
        set_err(err, "CSV header: no id column (every row needs an id)");
        goto out;
    }
    if (seen_plain && max_k > 0) {
        set_err(err, "CSV header: both d43/sigma/volume and d43_K/sigma_K/volume_K columns: use one way");
        goto out;
    }
    if (!seen_plain && max_k == 0) {
        set_err(err, "CSV header: no component columns (d43, sigma[, volume], or d43_1, sigma_1, volume_1, ...)");
        goto out;
    }
    if (seen_plain && !(has[0][0] && has[0][1])) {
        set_err(err, "CSV header: the component needs both d43 and sigma columns (volume is optional)");
        goto out;
    }
    for (int k = 1; k <= max_k; ++k)
        if (!(has[k][0] && has[k][1] && has[k][2])) {
            set_err(err, "CSV header: component %d needs the columns d43_%d, sigma_%d and volume_%d", k, k, k, k);
            goto out;
        }
    L->components = max_k;
    ok = 1;
out:
    free(buf);
    if (!ok) {
        free(L->what);
        free(L->component);
        L->what = L->component = NULL;
    }
    return ok;
}

static void parse_csv_row(const char *line, const struct csv_layout *L, const struct batch_defaults *d,
                          struct batch_job *job) {
    char *buf = malloc(strlen(line) + 1);
    char **fields = malloc((size_t)(L->columns + 1) * sizeof *fields);
    const int k_max = L->components ? L->components : 1;
    double(*v)[3] = calloc((size_t)k_max + 1, sizeof *v);
    unsigned char(*given)[3] = calloc((size_t)k_max + 1, sizeof *given);
    if (!buf || !fields || !v || !given) {
        job_fail(job, "out of memory");
        goto out;
    }
    const int n = batch_split_csv(line, buf, fields, L->columns);
    if (n < 0) {
        job_fail(job, "a quote left open, or text after a closing quote");
        goto out;
    }
    if (n != L->columns) {
        job_fail(job, "%s%d fields where the header has %d", n > L->columns ? "more than " : "",
                 n > L->columns ? L->columns : n, L->columns);
        goto out;
    }
    double n_rods = 0.0, tol = 0.0;
    int have_n = 0, have_tol = 0;
    for (int i = 0; i < n; ++i)
        if (L->what[i] == COL_ID) {
            if (valid_id(fields[i])) job->id = strdup(fields[i]);
            else job_fail(job, "the id must be 1 to 256 bytes of printable UTF-8");
        }
    for (int i = 0; i < n && !job->error; ++i) {
        const char *f = fields[i];
        if (L->what[i] == COL_ID) continue;
        static const char *const names[] = {"", "n", "tol", "d43", "sigma", "volume"};
        char col[16];
        if (L->component[i]) snprintf(col, sizeof col, "%s_%d", names[L->what[i]], L->component[i]);
        else snprintf(col, sizeof col, "%s", names[L->what[i]]);
        if (!f[0]) continue; /* empty: n, tol the default; a component absent (checked below) */
        double x;
        if (!cli_parse_number(f, strlen(f), &x)) {
            job_fail(job, "%s '%s' is not a finite number", col, cli_quote(f).s);
            break;
        }
        if (L->what[i] == COL_N) {
            if (!valid_n(x)) job_fail(job, "n '%s' must be a whole number from 1 to %lld", cli_quote(f).s,
                                      (long long)RCPACK_MAX_RODS);
            n_rods = x;
            have_n = 1;
        } else if (L->what[i] == COL_TOL) {
            if (!(x > 0.0)) job_fail(job, "tol '%s' must be > 0", cli_quote(f).s);
            tol = x;
            have_tol = 1;
        } else {
            const int k = L->component[i], w = L->what[i] - COL_D43;
            v[k][w] = x;
            given[k][w] = 1;
            if (w == 0 && !(x > 0.0)) job_fail(job, "%s '%s' must be > 0", col, cli_quote(f).s);
            if (w > 0 && !(x >= 0.0)) job_fail(job, "%s '%s' must be >= 0", col, cli_quote(f).s);
        }
    }
    if (job->error) goto out;
    const int first = L->components ? 1 : 0, last = L->components;
    for (int k = first; k <= last; ++k) {
        const int count = given[k][0] + given[k][1] + given[k][2];
        if (L->components && count == 0) continue; /* this row has fewer components */
        if (L->components ? count != 3 : !(given[0][0] && given[0][1])) {
            if (L->components)
                job_fail(job, "component %d: d43_%d, sigma_%d and volume_%d are all given or all empty", k, k, k, k);
            else
                job_fail(job, "d43 and sigma are both needed");
            goto out;
        }
        struct cli_component *c = add_component(job);
        if (!c) {
            job_fail(job, "out of memory");
            goto out;
        }
        c->d43 = v[k][0];
        c->sigma = v[k][1];
        c->volume = L->components || given[0][2] ? v[k][2] : 1.0;
    }
    if (job->opt.n_components == 0) job_fail(job, "no component: every component's cells are empty");
    set_n_tol(job, have_n, valid_n(n_rods) ? (int64_t)n_rods : 1, have_tol, tol, d);
out:
    free(buf);
    free(fields);
    free(v);
    free(given);
}

/* ---- "columns": "each" ---- */

static int check_unique_ids(struct batch_input *in, char err[BATCH_ERROR_SIZE]);

int batch_job_expands(const struct batch_job *job, size_t *component) {
    if (job->error) return 0;
    for (size_t k = 0; k < job->opt.n_components; ++k)
        if (job->opt.components[k].psd_each) {
            *component = k;
            return 1;
        }
    return 0;
}

/* A copy of a phi job's options (components and their strings; a job that
 * expands is never an optimize job, so has no bounds). 0 if out of memory. */
static int copy_options(const struct cli_options *from, struct cli_options *to) {
    *to = *from;
    to->lower = to->upper = to->phis = NULL;
    to->n_phis = 0;
    to->components = malloc((from->n_components ? from->n_components : 1) * sizeof *to->components);
    if (!to->components) {
        to->n_components = 0;
        return 0;
    }
    for (size_t k = 0; k < from->n_components; ++k) {
        struct cli_component *c = &to->components[k];
        *c = from->components[k];
        c->psd_path = NULL;
        c->psd_column_name = NULL;
    }
    int ok = 1;
    for (size_t k = 0; k < from->n_components; ++k) {
        const struct cli_component *f = &from->components[k];
        struct cli_component *c = &to->components[k];
        if (f->psd_path && !(c->psd_path = strdup(f->psd_path))) ok = 0;
        if (f->psd_column_name && !(c->psd_column_name = strdup(f->psd_column_name))) ok = 0;
    }
    return ok;
}

int batch_expand_columns(struct batch_input *in, const char *plan, size_t len, char err[BATCH_ERROR_SIZE]) {
    err[0] = '\0';
    /* First pass: how many jobs, and that the plan has a line per job to expand. */
    size_t total = 0, pos = 0, expanding = 0;
    for (size_t i = 0; i < in->n_jobs; ++i) {
        size_t comp;
        if (!batch_job_expands(&in->jobs[i], &comp)) {
            ++total;
            continue;
        }
        ++expanding;
        const char *nl = pos < len ? memchr(plan + pos, '\n', len - pos) : NULL;
        if (!nl) {
            set_err(err, "the columns of line %lld's \"columns\": \"each\" are not known (internal)",
                    (long long)in->jobs[i].line);
            return 2;
        }
        const char *p = plan + pos;
        if (!strncmp(p, "ok ", 3)) {
            size_t k = 0;
            for (const char *q = p + 2; q < nl; ++q) k += *q == ' ';
            total += k;
        } else if (!strncmp(p, "bad ", 4)) {
            ++total;
        } else {
            set_err(err, "a line of the columns plan is neither ok nor bad (internal)");
            return 2;
        }
        pos = (size_t)(nl - plan) + 1;
    }
    if (pos != len) {
        set_err(err, "the columns plan has more lines than there are jobs to expand (internal)");
        return 2;
    }
    if (expanding == 0) return 0;
    struct batch_job *jobs = calloc(total ? total : 1, sizeof *jobs);
    if (!jobs) {
        set_err(err, "out of memory expanding \"columns\": \"each\" into %zu jobs", total);
        return 2;
    }
    size_t n = 0;
    int ok = 1;
    pos = 0;
    for (size_t i = 0; i < in->n_jobs && ok; ++i) {
        struct batch_job *job = &in->jobs[i];
        size_t comp;
        if (!batch_job_expands(job, &comp)) {
            jobs[n++] = *job; /* moved */
            memset(job, 0, sizeof *job);
            continue;
        }
        const char *p = plan + pos, *nl = memchr(plan + pos, '\n', len - pos);
        pos = (size_t)(nl - plan) + 1;
        if (p[0] == 'b') { /* the file could not be read: one bad_job row */
            jobs[n] = *job;
            memset(job, 0, sizeof *job);
            jobs[n].error = malloc((size_t)(nl - (p + 4)) + 1);
            if (!jobs[n].error) {
                ok = 0;
                ++n;
                break;
            }
            memcpy(jobs[n].error, p + 4, (size_t)(nl - (p + 4)));
            jobs[n].error[nl - (p + 4)] = '\0';
            jobs[n].each_error = 1;
            ++n;
            continue;
        }
        for (const char *q = p + 2; q < nl && ok;) {
            ++q; /* the blank */
            char *end;
            const long column = strtol(q, &end, 10);
            if (end == q || (end != nl && *end != ' ') || column < 1 || column > INT_MAX) {
                set_err(err, "a bad column in the columns plan (internal)");
                ok = 0;
                break;
            }
            q = end;
            struct batch_job *out = &jobs[n++];
            out->line = job->line;
            out->each_column = (int)column;
            const size_t id_len = strlen(job->id);
            out->id = malloc(id_len + 24);
            if (!out->id || !copy_options(&job->opt, &out->opt)) {
                ok = 0;
                break;
            }
            snprintf(out->id, id_len + 24, "%s#%ld", job->id, column);
            struct cli_component *c = &out->opt.components[comp];
            c->psd_each = 0;
            c->psd_column = (int)column;
        }
    }
    if (!ok) { /* the run cannot start: every job freed, *in left empty */
        if (!err[0]) set_err(err, "out of memory expanding \"columns\": \"each\"");
        struct batch_input made = {jobs, n};
        batch_input_free(&made);
        batch_input_free(in); /* what was not moved */
        return 2;
    }
    for (size_t i = 0; i < in->n_jobs; ++i) { /* the originals of the expanded jobs */
        free(in->jobs[i].id);
        free(in->jobs[i].error);
        cli_free(&in->jobs[i].opt);
    }
    free(in->jobs);
    in->jobs = jobs;
    in->n_jobs = n;
    return check_unique_ids(in, err) ? 0 : 2;
}

/* ---- the whole input ---- */

int batch_format_of_name(const char *name, enum batch_format *format) {
    const char *dot = name ? strrchr(name, '.') : NULL;
    if (dot && (!strcmp(dot, ".jsonl") || !strcmp(dot, ".ndjson") || !strcmp(dot, ".json"))) *format = BATCH_JSONL;
    else if (dot && !strcmp(dot, ".csv")) *format = BATCH_CSV;
    else return 0;
    return 1;
}

enum batch_format batch_guess_format(const char *name, const char *bytes, size_t len) {
    enum batch_format f;
    if (batch_format_of_name(name, &f)) return f;
    size_t i = len >= 3 && !memcmp(bytes, "\xEF\xBB\xBF", 3) ? 3 : 0;
    while (i < len && isspace((unsigned char)bytes[i])) ++i;
    return i < len && bytes[i] == '{' ? BATCH_JSONL : BATCH_CSV;
}

void batch_input_free(struct batch_input *in) {
    for (size_t i = 0; i < in->n_jobs; ++i) {
        free(in->jobs[i].id);
        free(in->jobs[i].error);
        cli_free(&in->jobs[i].opt);
    }
    free(in->jobs);
    in->jobs = NULL;
    in->n_jobs = 0;
}

/* An id names a row of the output (--resume finds rows by it): of jobs
 * with equal ids, every one after the first (in input order) is refused.
 * 0 (out of memory, with err) or 1. */
static int check_unique_ids(struct batch_input *in, char err[BATCH_ERROR_SIZE]) {
    size_t m = in->n_jobs;
    size_t *order = malloc((m ? m : 1) * sizeof *order);
    if (!order) {
        set_err(err, "out of memory");
        return 0;
    }
    size_t k = 0;
    for (size_t i = 0; i < m; ++i)
        if (in->jobs[i].id) order[k++] = i;
    /* Insertion into a sorted list would be quadratic: sort indices by id,
     * stable by line (a merge sort through a scratch array). */
    size_t *tmp = malloc((k ? k : 1) * sizeof *tmp);
    if (!tmp) {
        free(order);
        set_err(err, "out of memory");
        return 0;
    }
    for (size_t width = 1; width < k; width *= 2) {
        for (size_t lo = 0; lo < k; lo += 2 * width) {
            size_t mid = lo + width < k ? lo + width : k, hi = lo + 2 * width < k ? lo + 2 * width : k;
            size_t a = lo, b2 = mid, t = lo;
            while (a < mid && b2 < hi)
                tmp[t++] = strcmp(in->jobs[order[a]].id, in->jobs[order[b2]].id) <= 0 ? order[a++] : order[b2++];
            while (a < mid) tmp[t++] = order[a++];
            while (b2 < hi) tmp[t++] = order[b2++];
        }
        memcpy(order, tmp, k * sizeof *order);
    }
    for (size_t i = 1; i < k; ++i) {
        struct batch_job *prev = &in->jobs[order[i - 1]], *job = &in->jobs[order[i]];
        if (!strcmp(prev->id, job->id)) {
            /* equal ids: order[] keeps them by line; every later one is refused */
            size_t first = i - 1;
            while (first > 0 && !strcmp(in->jobs[order[first - 1]].id, job->id)) --first;
            const struct batch_job *f = &in->jobs[order[first]];
            char made[64] = "";
            if (f->each_column > 0)
                snprintf(made, sizeof made, " (its \"columns\": \"each\", column %d)", f->each_column);
            job_fail(job, "id '%s' is the id of line %lld too%s: ids name rows and must be unique",
                     cli_quote(job->id).s, (long long)f->line, made);
        }
    }
    free(tmp);
    free(order);
    return 1;
}

int batch_parse(const char *bytes, size_t len, enum batch_format format, const struct batch_defaults *defaults,
                struct batch_input *in, char err[BATCH_ERROR_SIZE]) {
    memset(in, 0, sizeof *in);
    err[0] = '\0';
    size_t cap = 0, pos = 0;
    int64_t line_no = 0;
    int header_done = format != BATCH_CSV;
    struct csv_layout layout = {0, NULL, NULL, 0};
    char *line = NULL;
    size_t line_cap = 0;
    int status = 2;
    if (len >= 3 && !memcmp(bytes, "\xEF\xBB\xBF", 3)) pos = 3; /* a UTF-8 byte order mark */
    while (pos < len) {
        const char *nl = memchr(bytes + pos, '\n', len - pos);
        size_t n = nl ? (size_t)(nl - (bytes + pos)) : len - pos;
        const char *start = bytes + pos;
        pos += n + (nl ? 1 : 0);
        ++line_no;
        if (n > 0 && start[n - 1] == '\r') --n;
        size_t b = 0;
        while (b < n && isspace((unsigned char)start[b])) ++b;
        if (b == n) continue; /* blank */
        if (n + 1 > line_cap) {
            free(line);
            line_cap = 2 * (n + 1);
            if (!(line = malloc(line_cap))) {
                set_err(err, "out of memory reading line %lld", (long long)line_no);
                goto fail;
            }
        }
        memcpy(line, start, n);
        line[n] = '\0';
        const int has_nul = strlen(line) != n;
        if (!header_done) {
            if (has_nul) {
                set_err(err, "line %lld (the CSV header): a NUL byte: not a text file", (long long)line_no);
                goto fail;
            }
            if (!parse_csv_header(line, &layout, err)) {
                char text[BATCH_ERROR_SIZE];
                snprintf(text, sizeof text, "line %lld: %s", (long long)line_no, err);
                memcpy(err, text, BATCH_ERROR_SIZE);
                goto fail;
            }
            header_done = 1;
            continue;
        }
        if (in->n_jobs == cap) {
            cap = cap ? 2 * cap : 256;
            struct batch_job *j = realloc(in->jobs, cap * sizeof *j);
            if (!j) {
                set_err(err, "out of memory at line %lld", (long long)line_no);
                goto fail;
            }
            in->jobs = j;
        }
        struct batch_job *job = &in->jobs[in->n_jobs++];
        memset(job, 0, sizeof *job);
        job->line = line_no;
        if (has_nul) job_fail(job, "a NUL byte in the line");
        else if (format == BATCH_JSONL) parse_json_job(line, defaults, job);
        else parse_csv_row(line, &layout, defaults, job);
        if (!job->error && !job->id) job_fail(job, "out of memory");
    }
    if (!header_done) {
        set_err(err, "no CSV header line (the input is empty)");
        goto fail;
    }
    if (!check_unique_ids(in, err)) goto fail;
    status = 0;
fail:
    free(line);
    free(layout.what);
    free(layout.component);
    if (status != 0) batch_input_free(in);
    return status;
}
