/* SPDX-License-Identifier: MIT */
/* rcpack batch: the input read as a list of jobs (see batch_jobs.h). JSON
 * is parsed by cJSON; CSV by the splitter below (RFC 4180 quoting, one row
 * a line). Values are read and checked as the command line's are
 * (cli_values.h). */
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

#include "cli_values.h"
#include "rcpack.h"

/* ---- messages ---- */

/* The job's error (the first problem of a line is the one reported), after
 * "components[INDEX]: " if index >= 0. */
static void job_vfail(struct batch_job *job, int index, const char *fmt, va_list ap) {
    if (job->error) return;
    struct cli_text t = CLI_TEXT_INIT;
    if (index >= 0) cli_text_add(&t, "components[%d]: ", index);
    cli_text_vadd(&t, fmt, ap);
    job->error = cli_text_take(&t); /* NULL if out of memory: then batch_parse's "out of memory" */
    cli_text_free(&t);
}

static void job_fail(struct batch_job *job, const char *fmt, ...) CLI_PRINTF(2, 3);
static void job_fail(struct batch_job *job, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    job_vfail(job, -1, fmt, ap);
    va_end(ap);
}

static void job_fail_at(struct batch_job *job, int index, const char *fmt, ...) CLI_PRINTF(3, 4);
static void job_fail_at(struct batch_job *job, int index, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    job_vfail(job, index, fmt, ap);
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
    if (path[0] == '/' || !d->psd_dir || !d->psd_dir[0]) return cli_strdup(path);
    const size_t a = strlen(d->psd_dir), b = strlen(path);
    char *out = malloc(a + b + 2);
    if (!out) return NULL;
    memcpy(out, d->psd_dir, a);
    size_t k = a;
    if (d->psd_dir[a - 1] != '/') out[k++] = '/';
    memcpy(out + k, path, b + 1);
    return out;
}

/* An id: printable UTF-8, not empty, at most BATCH_MAX_ID bytes. */
static int valid_id(const char *s) {
    const size_t len = strlen(s);
    if (len == 0 || len > BATCH_MAX_ID || !cli_valid_utf8(s)) return 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; ++p)
        if (*p < 0x20 || *p == 0x7f) return 0;
    return 1;
}

/* ---- JSON Lines: a component ---- */

/* The key of an object that is not in names (NULL-terminated), or a key
 * given twice: a message into the job. Returns 1 if all keys are fine. */
static int check_keys(const cJSON *obj, const char *const *names, int index, struct batch_job *job) {
    for (const cJSON *k = obj->child; k; k = k->next) {
        int known = 0;
        for (const char *const *n = names; *n; ++n) known |= !strcmp(*n, k->string);
        if (!known) {
            struct cli_text list = CLI_TEXT_INIT;
            for (const char *const *n = names; *n; ++n) cli_text_add(&list, "%s%s", n == names ? "" : ", ", *n);
            job_fail_at(job, index, "unknown field \"%s\" (expected %s)", cli_quote(k->string).s,
                        cli_text_str(&list));
            cli_text_free(&list);
            return 0;
        }
        for (const cJSON *e = obj->child; e != k; e = e->next)
            if (!strcmp(e->string, k->string)) {
                job_fail_at(job, index, "field \"%s\" given twice", cli_quote(k->string).s);
                return 0;
            }
    }
    return 1;
}

/* A finite number field; required or with a default. */
static int number_field(const cJSON *obj, const char *name, int required, double fallback, double *out, int index,
                        struct batch_job *job) {
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, name);
    if (!v) {
        if (required) job_fail_at(job, index, "\"%s\" is missing", name);
        *out = fallback;
        return !required;
    }
    if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble)) {
        job_fail_at(job, index, "\"%s\" must be a finite number", name);
        return 0;
    }
    *out = v->valuedouble;
    return 1;
}

static const char *const job_keys[] = {"id",      "task",     "components", "n",        "tol",         "lower",
                                       "upper",   "spheres",  "packings",   "seed",     "phi_init",    "growth_rate",
                                       NULL};
/* The fields of a pack3d job only, as rcpack pack3d's options. */
static const char *const pack3d_keys[] = {"spheres", "packings", "seed", "phi_init", "growth_rate", NULL};
static const char *const lognormal_keys[] = {"kind", "d43", "sigma", "volume", NULL};
static const char *const mono_keys[] = {"kind", "d", "volume", NULL};
static const char *const optimize_lognormal_keys[] = {"kind", "d43", "sigma", NULL};
static const char *const optimize_mono_keys[] = {"kind", "d", NULL};
static const char *const psd_keys[] = {"kind", "path", "volume", "format", "unit", "column", "decimal", "columns",
                                       NULL};

/* A psd component's "format" and "unit", as --psd-format and --psd-unit. */
static int parse_psd_names(const cJSON *c, struct cli_component *out, int index, struct batch_job *job) {
    for (int is_format = 1; is_format >= 0; --is_format) {
        const char *key = is_format ? "format" : "unit";
        const cJSON *v = cJSON_GetObjectItemCaseSensitive(c, key);
        if (!v) continue;
        const int value = cJSON_IsString(v) ? cli_psd_name_value(v->valuestring, is_format) : -1;
        if (value >= 0) {
            *(is_format ? &out->psd_format : &out->psd_unit) = value;
            continue;
        }
        struct cli_text names = CLI_TEXT_INIT;
        if (is_format) cli_text_add_format_names(&names);
        else cli_text_add_unit_names(&names);
        job_fail_at(job, index, "\"%s\" must be %s%s", key, is_format ? "one of " : "", cli_text_str(&names));
        cli_text_free(&names);
        return 0;
    }
    return 1;
}

/* "column": a header as a string, or an index from 1. */
static int parse_psd_column(const cJSON *column, struct cli_component *out, int index, struct batch_job *job) {
    const double v = cJSON_IsNumber(column) ? column->valuedouble : 0.0;
    if (cJSON_IsString(column) && column->valuestring[0]) {
        if ((out->psd_column_name = cli_strdup(column->valuestring))) return 1;
        job_fail(job, "out of memory");
        return 0;
    }
    if (cJSON_IsNumber(column) && v == floor(v) && v >= 1.0 && v <= (double)INT_MAX) {
        out->psd_column = (int)v;
        return 1;
    }
    job_fail_at(job, index, "\"column\" must be the value column's header as written (a string) or its index "
                            "from 1 (a whole number)");
    return 0;
}

/* A psd component's "column", "columns" ("each": one job per candidate
 * value column, expanded by batch_expand_columns) and "decimal" ("point"
 * or "comma"), as --psd-column and --psd-decimal. */
static int parse_psd_choices(const cJSON *c, struct cli_component *out, int index, struct batch_job *job) {
    const cJSON *column = cJSON_GetObjectItemCaseSensitive(c, "column");
    const cJSON *columns = cJSON_GetObjectItemCaseSensitive(c, "columns");
    const cJSON *decimal = cJSON_GetObjectItemCaseSensitive(c, "decimal");
    if (column && columns) {
        job_fail_at(job, index, "\"column\" and \"columns\": give one (\"column\" reads one value column, "
                                "\"columns\": \"each\" makes a job of each)");
        return 0;
    }
    if (columns) {
        if (!cJSON_IsString(columns) || strcmp(columns->valuestring, "each") != 0) {
            job_fail_at(job, index, "\"columns\" must be \"each\" (a job for each candidate value column of the file)");
            return 0;
        }
        out->psd_each = 1;
    }
    if (column && !parse_psd_column(column, out, index, job)) return 0;
    if (decimal) {
        out->psd_decimal = cJSON_IsString(decimal) ? cli_psd_decimal_value(decimal->valuestring) : 0;
        if (!out->psd_decimal) {
            job_fail_at(job, index, "\"decimal\" must be \"point\" or \"comma\"");
            return 0;
        }
    }
    return 1;
}

/* {"kind": "psd", "path": ..., "volume": ..., ...} */
static void parse_psd_component(const cJSON *c, int index, const struct batch_defaults *d, struct cli_component *out,
                                struct batch_job *job) {
    const cJSON *path = cJSON_GetObjectItemCaseSensitive(c, "path");
    if (!cJSON_IsString(path) || !path->valuestring[0]) {
        job_fail_at(job, index, "\"path\" (the file, a string) is missing");
        return;
    }
    if (!number_field(c, "volume", 0, 1.0, &out->volume, index, job) || !parse_psd_names(c, out, index, job) ||
        !parse_psd_choices(c, out, index, job))
        return;
    if (!(out->psd_path = psd_path_of(path->valuestring, d))) job_fail(job, "out of memory");
}

/* {"kind": "lognormal", "d43": ..., "sigma": ..., "volume": ...} or {"kind": "mono", "d": ..., "volume": ...} */
static void parse_size_component(const cJSON *c, int index, int mono, struct cli_component *out,
                                 struct batch_job *job) {
    const int optimize = job->opt.action == CLI_OPTIMIZE;
    out->mono = mono;
    if (!number_field(c, mono ? "d" : "d43", 1, 0.0, &out->d43, index, job)) return;
    if (!mono && !number_field(c, "sigma", 1, 0.0, &out->sigma, index, job)) return;
    if (!optimize && !number_field(c, "volume", 1, 0.0, &out->volume, index, job)) return;
}

/* The component's kind: 0 lognormal, 1 mono, 2 psd; -1 after a message. */
static int component_kind(const cJSON *c, int index, struct batch_job *job) {
    const int optimize = job->opt.action == CLI_OPTIMIZE;
    if (!cJSON_IsObject(c)) {
        job_fail_at(job, index, "a component is an object with a \"kind\"");
        return -1;
    }
    const cJSON *kind = cJSON_GetObjectItemCaseSensitive(c, "kind");
    if (!cJSON_IsString(kind)) {
        job_fail_at(job, index, "\"kind\" is missing (\"lognormal\", \"mono\" or \"psd\")");
        return -1;
    }
    const char *k = kind->valuestring;
    const int which = !strcmp(k, "lognormal") ? 0 : !strcmp(k, "mono") ? 1 : !strcmp(k, "psd") ? 2 : -1;
    if (which < 0)
        job_fail_at(job, index, "unknown kind \"%s\" (expected \"lognormal\", \"mono\" or \"psd\")", cli_quote(k).s);
    else if (optimize && which == 2)
        job_fail_at(job, index, "an optimize job takes lognormal and mono components");
    else if (optimize && cJSON_GetObjectItemCaseSensitive(c, "volume"))
        job_fail_at(job, index, "an optimize job's components take no \"volume\": the shares are the result");
    else
        return which;
    return -1;
}

static void parse_json_component(const cJSON *c, int index, const struct batch_defaults *d, struct batch_job *job) {
    const int optimize = job->opt.action == CLI_OPTIMIZE;
    const int kind = component_kind(c, index, job);
    if (kind < 0) return;
    const char *const *keys[3][2] = {{lognormal_keys, optimize_lognormal_keys}, {mono_keys, optimize_mono_keys},
                                     {psd_keys, psd_keys}};
    if (!check_keys(c, keys[kind][optimize], index, job)) return;
    struct cli_component *out = add_component(job);
    if (!out) {
        job_fail(job, "out of memory");
        return;
    }
    if (kind == 2) parse_psd_component(c, index, d, out, job);
    else parse_size_component(c, index, kind == 1, out, job);
    const enum cli_field bad = job->error ? CLI_FIELD_NONE : cli_component_check(out);
    if (bad != CLI_FIELD_NONE)
        job_fail_at(job, index, "\"%s\" %s",
                    bad == CLI_FIELD_D43 ? (out->mono ? "d" : "d43") : bad == CLI_FIELD_SIGMA ? "sigma" : "volume",
                    cli_field_rule(bad));
}

/* ---- JSON Lines: a job ---- */

static void parse_json_id(const cJSON *root, struct batch_job *job) {
    const cJSON *id = cJSON_GetObjectItemCaseSensitive(root, "id");
    if (cJSON_IsString(id) && valid_id(id->valuestring)) {
        job->id = cli_strdup(id->valuestring);
    } else if (cJSON_IsNumber(id) && id->valuedouble == floor(id->valuedouble) && fabs(id->valuedouble) < 9e15) {
        char buf[32]; /* a whole number below 9e15 */
        snprintf(buf, sizeof buf, "%.0f", id->valuedouble);
        job->id = cli_strdup(buf);
    } else {
        if (id)
            job_fail(job, "\"id\" must be a string of 1 to %d bytes of printable UTF-8, or a whole number",
                     BATCH_MAX_ID);
        else job_fail(job, "\"id\" is missing");
    }
}

static void parse_json_task(const cJSON *root, struct batch_job *job) {
    const cJSON *task = cJSON_GetObjectItemCaseSensitive(root, "task");
    if (!task) return;
    if (!(cJSON_IsString(task) && (!strcmp(task->valuestring, "phi") || !strcmp(task->valuestring, "optimize") ||
                                   !strcmp(task->valuestring, "pack3d"))))
        job_fail(job, "\"task\" must be \"phi\" (the default), \"optimize\" or \"pack3d\"");
    else if (!strcmp(task->valuestring, "optimize"))
        job->opt.action = CLI_OPTIMIZE;
    else if (!strcmp(task->valuestring, "pack3d"))
        job->opt.action = CLI_PACK3D;
}

/* A whole-number field in [lo, hi] (hi at most 2^53, exact in a double). */
static int whole_field(const cJSON *root, const char *name, double lo, double hi, double *out, struct batch_job *job) {
    if (!number_field(root, name, 1, 0.0, out, -1, job)) return 0;
    if (*out == floor(*out) && *out >= lo && *out <= hi) return 1;
    job_fail(job, "\"%s\" must be a whole number from %.0f to %.0f", name, lo, hi);
    return 0;
}

/* A pack3d job's "spheres", "packings", "seed", "phi_init" and
 * "growth_rate", checked as rcpack pack3d checks its options (the
 * defaults: rcpack pack3d's). Another job naming one is refused. A pack3d
 * job's phi_RP is the limit rcpack pack3d gives, so it takes no "n" or
 * "tol". */
static void parse_json_pack3d(const cJSON *root, struct batch_job *job) {
    struct cli_pack3d_options *p = &job->opt.pack3d;
    if (job->opt.action != CLI_PACK3D) {
        for (const char *const *k = pack3d_keys; *k; ++k)
            if (cJSON_GetObjectItemCaseSensitive(root, *k)) {
                job_fail(job, "\"%s\": only a pack3d job (\"task\": \"pack3d\") takes it", *k);
                return;
            }
        return;
    }
    p->spheres = RCPACK_PACK3D_SPHERES_DEFAULT;
    p->packings = CLI_DEFAULT_PACKINGS;
    p->seed = 1;
    p->threads = 1; /* a job's packings one after another: the pool's threads are the batch's parallelism */
    double v;
    for (const char *const *k = (const char *const[]){"n", "tol", NULL}; *k; ++k)
        if (cJSON_GetObjectItemCaseSensitive(root, *k)) {
            job_fail(job, "a pack3d job takes no \"%s\" (its phi_RP is the limit to %g, as rcpack pack3d's)", *k,
                     CLI_DEFAULT_TOL);
            return;
        }
    if (cJSON_GetObjectItemCaseSensitive(root, "spheres")) {
        if (!whole_field(root, "spheres", 2, (double)CLI_MAX_SPHERES, &v, job)) return;
        p->spheres = (int64_t)v;
    }
    if (cJSON_GetObjectItemCaseSensitive(root, "packings")) {
        if (!whole_field(root, "packings", 1, CLI_MAX_PACKINGS, &v, job)) return;
        p->packings = (int)v;
    }
    if (cJSON_GetObjectItemCaseSensitive(root, "seed")) {
        if (!whole_field(root, "seed", 0, 9007199254740992.0, &v, job)) return;
        p->seed = (uint64_t)v;
    }
    if (cJSON_GetObjectItemCaseSensitive(root, "phi_init")) {
        if (!number_field(root, "phi_init", 1, 0.0, &v, -1, job)) return;
        if (!(v > 0.0 && v <= RCPACK_PACK3D_PHI_INIT_MAX)) {
            job_fail(job, "\"phi_init\" must be in (0, %g]", RCPACK_PACK3D_PHI_INIT_MAX);
            return;
        }
        p->phi_init = v;
    }
    if (cJSON_GetObjectItemCaseSensitive(root, "growth_rate")) {
        if (!number_field(root, "growth_rate", 1, 0.0, &v, -1, job)) return;
        if (!(v > 0.0)) {
            job_fail(job, "\"growth_rate\" must be > 0");
            return;
        }
        p->growth_rate = v;
    }
}

/* "components", and at most one of them with "columns": "each". */
static void parse_json_components(const cJSON *root, const struct batch_defaults *d, struct batch_job *job) {
    const int max = job->opt.action == CLI_OPTIMIZE ? RCPACK_OPT_MAX_COMPONENTS : BATCH_MAX_COMPONENTS;
    const cJSON *comps = cJSON_GetObjectItemCaseSensitive(root, "components");
    if (!cJSON_IsArray(comps) || !comps->child) {
        job_fail(job, "\"components\" must be a non-empty array of components");
        return;
    }
    if (cJSON_GetArraySize(comps) > max) {
        job_fail(job, "\"components\": more than %d", max);
        return;
    }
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

/* "lower", "upper": an optimize job's bounds, one per component in [0, 1]. */
static void parse_json_bounds(const cJSON *root, struct batch_job *job) {
    for (int b = 0; b < 2 && !job->error; ++b) {
        const char *key = b ? "upper" : "lower";
        const cJSON *v = cJSON_GetObjectItemCaseSensitive(root, key);
        if (!v) continue;
        if (job->opt.action != CLI_OPTIMIZE) {
            job_fail(job, "\"%s\": only an optimize job (\"task\": \"optimize\") takes bounds", key);
            return;
        }
        const int k = cJSON_GetArraySize(v);
        if (!cJSON_IsArray(v) || k != (int)job->opt.n_components) {
            job_fail(job, "\"%s\" must be an array of %zu numbers, one per component", key, job->opt.n_components);
            return;
        }
        double *x = malloc((size_t)(k ? k : 1) * sizeof *x);
        if (!x) {
            job_fail(job, "out of memory");
            return;
        }
        *(b ? &job->opt.upper : &job->opt.lower) = x;
        int i = 0;
        for (const cJSON *e = v->child; e; e = e->next, ++i) {
            if (!cJSON_IsNumber(e) || !(e->valuedouble >= 0.0 && e->valuedouble <= 1.0)) {
                job_fail(job, "\"%s\"[%d] must be a number in [0, 1]", key, i);
                return;
            }
            x[i] = e->valuedouble;
        }
    }
}

/* "n" and "tol" (an optimize job: its n, default CLI_DEFAULT_N; its "tol"
 * is refused by parse_json_job). */
static void parse_json_n_tol(const cJSON *root, const struct batch_defaults *d, struct batch_job *job) {
    double n = 0.0, tol = 0.0;
    const int have_n = cJSON_GetObjectItemCaseSensitive(root, "n") != NULL;
    const int have_tol = cJSON_GetObjectItemCaseSensitive(root, "tol") != NULL;
    if (have_n && number_field(root, "n", 1, 0.0, &n, -1, job) && !valid_n(n))
        job_fail(job, "\"n\" must be a whole number from 1 to %lld", (long long)RCPACK_MAX_RODS);
    if (have_tol && number_field(root, "tol", 1, 0.0, &tol, -1, job) && !(tol > 0.0))
        job_fail(job, "\"tol\" must be > 0");
    if (job->opt.action != CLI_OPTIMIZE) {
        set_n_tol(job, have_n, valid_n(n) ? (int64_t)n : 1, have_tol, tol, d);
        return;
    }
    job->opt.tol = 0.0;
    job->opt.n = have_n && valid_n(n) ? (int64_t)n : CLI_DEFAULT_N;
    job->opt.have_n = have_n;
}

/* The object of a line, or NULL after a message. */
static cJSON *parse_json_object(const char *text, struct batch_job *job) {
    /* cJSON would end a string at an escaped NUL: "mono\u0000x" read as
     * "mono". Refused (so is a literal backslash before u0000, rarer). */
    if (strstr(text, "\\u0000")) {
        job_fail(job, "a NUL character (\\u0000) in a string");
        return NULL;
    }
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithOpts(text, &end, 1);
    if (!root) {
        const size_t at = end && end >= text ? (size_t)(end - text) : 0;
        job_fail(job, "not JSON (at byte %zu: '%s')", at + 1, cli_quote(text + (at < strlen(text) ? at : 0)).s);
        return NULL;
    }
    if (cJSON_IsObject(root)) return root;
    job_fail(job, "a job is a JSON object {\"id\": ..., \"components\": [...]}");
    cJSON_Delete(root);
    return NULL;
}

static void parse_json_job(const char *text, const struct batch_defaults *d, struct batch_job *job) {
    cJSON *root = parse_json_object(text, job);
    if (!root) return;
    parse_json_id(root, job);
    parse_json_task(root, job);
    if (!job->error && check_keys(root, job_keys, -1, job)) {
        parse_json_components(root, d, job);
        parse_json_pack3d(root, job);
        parse_json_n_tol(root, d, job);
        parse_json_bounds(root, job);
        if (job->opt.action == CLI_OPTIMIZE && cJSON_GetObjectItemCaseSensitive(root, "tol"))
            job_fail(job, "an optimize job takes no \"tol\" (its phi_RP are at a fixed \"n\")");
    }
    cJSON_Delete(root);
}

/* ---- CSV ---- */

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
static const char *const column_names[] = {"id", "n", "tol", "d43", "sigma", "volume"};
struct csv_layout {
    int columns;
    int *what, *component; /* per column: COL_*, and for the component columns 0 (unsuffixed) or K >= 1 */
    int components;        /* 0: the unsuffixed d43, sigma[, volume]; else d43_K.. for K = 1..components */
};

#define CSV_MAX_COMPONENTS 64
#define CSV_MAX_COLUMNS (3 * CSV_MAX_COMPONENTS + 3)

/* A header field (lower case): its COL_* and component K (0: none), or -1. */
static int column_kind(const char *f, int *k) {
    *k = 0;
    for (int kind = COL_ID; kind <= COL_VOLUME; ++kind) {
        const char *base = column_names[kind];
        const size_t len = strlen(base);
        if (strncmp(f, base, len)) continue;
        if (f[len] == '\0') return kind;
        if (kind < COL_D43 || f[len] != '_' || !isdigit((unsigned char)f[len + 1]) || f[len + 1] == '0') continue;
        char *end;
        const long v = strtol(f + len + 1, &end, 10);
        if (*end == '\0' && v >= 1 && v <= CSV_MAX_COMPONENTS) {
            *k = (int)v;
            return kind;
        }
    }
    return -1;
}

/* The header's component columns make whole components, one way. */
static int check_header_components(struct csv_layout *L, struct cli_text *err) {
    unsigned char has[CSV_MAX_COMPONENTS + 1][3];
    memset(has, 0, sizeof has);
    int plain = 0, max_k = 0, id = 0;
    for (int i = 0; i < L->columns; ++i) {
        id |= L->what[i] == COL_ID;
        if (L->what[i] < COL_D43) continue;
        has[L->component[i]][L->what[i] - COL_D43] = 1;
        plain |= L->component[i] == 0;
        if (L->component[i] > max_k) max_k = L->component[i];
    }
    if (!id) cli_text_add(err, "CSV header: no id column (every row needs an id)");
    else if (plain && max_k > 0)
        cli_text_add(err, "CSV header: both d43/sigma/volume and d43_K/sigma_K/volume_K columns: use one way");
    else if (!plain && max_k == 0)
        cli_text_add(err, "CSV header: no component columns (d43, sigma[, volume], or d43_1, sigma_1, volume_1, ...)");
    else if (plain && !(has[0][0] && has[0][1]))
        cli_text_add(err, "CSV header: the component needs both d43 and sigma columns (volume is optional)");
    for (int k = 1; k <= max_k && cli_text_empty(err); ++k)
        if (!(has[k][0] && has[k][1] && has[k][2]))
            cli_text_add(err, "CSV header: component %d needs the columns d43_%d, sigma_%d and volume_%d", k, k, k, k);
    if (!cli_text_empty(err)) return 0;
    L->components = max_k;
    return 1;
}

/* What each column of the fields is; a column unknown or given twice is refused. */
static int read_header_columns(char **fields, struct csv_layout *L, struct cli_text *err) {
    for (int i = 0; i < L->columns; ++i) {
        char *f = fields[i];
        for (char *q = f; *q; ++q) *q = (char)tolower((unsigned char)*q);
        int k;
        const int kind = column_kind(f, &k);
        if (kind < 0) {
            cli_text_add(err,
                         "CSV header: unknown column '%s' (expected id, d43, sigma, volume or d43_K, sigma_K, "
                         "volume_K for K = 1, 2, ..., and optionally n, tol)",
                         cli_quote(fields[i]).s);
            return 0;
        }
        for (int j = 0; j < i; ++j)
            if (L->what[j] == kind && L->component[j] == k) {
                cli_text_add(err, "CSV header: column '%s' given twice", cli_quote(fields[i]).s);
                return 0;
            }
        L->what[i] = kind;
        L->component[i] = k;
    }
    return 1;
}

static int parse_csv_header(const char *line, struct csv_layout *L, struct cli_text *err) {
    char *buf = malloc(strlen(line) + 1);
    char *fields[CSV_MAX_COLUMNS + 1];
    int ok = 0;
    L->what = L->component = NULL;
    const int n = buf ? batch_split_csv(line, buf, fields, CSV_MAX_COLUMNS) : 0;
    if (!buf) {
        cli_text_add(err, "out of memory");
    } else if (n < 0 || n > CSV_MAX_COLUMNS) {
        if (n < 0) cli_text_add(err, "the CSV header has a quote left open");
        else cli_text_add(err, "the CSV header has more than %d columns", CSV_MAX_COLUMNS);
    } else {
        L->columns = n;
        L->what = calloc((size_t)n, sizeof *L->what);
        L->component = calloc((size_t)n, sizeof *L->component);
        if (!L->what || !L->component) cli_text_add(err, "out of memory");
        else ok = read_header_columns(fields, L, err) && check_header_components(L, err);
    }
    free(buf);
    if (!ok) {
        free(L->what);
        free(L->component);
        L->what = L->component = NULL;
    }
    return ok;
}

/* A row's cells: its numbers by component, and where each was written. */
struct csv_cells {
    double (*v)[3];
    const char *(*text)[3]; /* NULL: the cell is empty */
    double n, tol;
    int have_n, have_tol;
};

/* "d43_2", "volume", "n" */
static void add_column_name(struct cli_text *t, int what, int k) {
    cli_text_add(t, "%s", column_names[what]);
    if (k) cli_text_add(t, "_%d", k);
}

/* The row's numbers (an empty cell: the default, or a component absent). */
static void read_csv_numbers(char **fields, const struct csv_layout *L, struct csv_cells *cells,
                             struct batch_job *job) {
    for (int i = 0; i < L->columns && !job->error; ++i) {
        const char *f = fields[i];
        const int what = L->what[i], k = L->component[i];
        if (what == COL_ID || !f[0]) continue;
        double x;
        struct cli_text col = CLI_TEXT_INIT;
        add_column_name(&col, what, k);
        if (!cli_parse_number(f, strlen(f), &x)) {
            job_fail(job, "%s '%s' is not a finite number", cli_text_str(&col), cli_quote(f).s);
        } else if (what == COL_N) {
            if (!valid_n(x))
                job_fail(job, "n '%s' must be a whole number from 1 to %lld", cli_quote(f).s,
                         (long long)RCPACK_MAX_RODS);
            cells->n = x;
            cells->have_n = 1;
        } else if (what == COL_TOL) {
            if (!(x > 0.0)) job_fail(job, "tol '%s' must be > 0", cli_quote(f).s);
            cells->tol = x;
            cells->have_tol = 1;
        } else {
            cells->v[k][what - COL_D43] = x;
            cells->text[k][what - COL_D43] = f;
        }
        cli_text_free(&col);
    }
}

/* The row's components, each whole or absent, checked as the command line's. */
static void add_csv_components(const struct csv_layout *L, const struct csv_cells *cells, struct batch_job *job) {
    for (int k = L->components ? 1 : 0; k <= L->components && !job->error; ++k) {
        const char *const *t = cells->text[k];
        const int count = !!t[0] + !!t[1] + !!t[2];
        if (L->components && count == 0) continue; /* this row has fewer components */
        if (L->components ? count != 3 : !(t[0] && t[1])) {
            if (L->components)
                job_fail(job, "component %d: d43_%d, sigma_%d and volume_%d are all given or all empty", k, k, k, k);
            else
                job_fail(job, "d43 and sigma are both needed");
            return;
        }
        struct cli_component *c = add_component(job);
        if (!c) {
            job_fail(job, "out of memory");
            return;
        }
        c->d43 = cells->v[k][0];
        c->sigma = cells->v[k][1];
        c->volume = t[2] ? cells->v[k][2] : 1.0;
        const enum cli_field bad = cli_component_check(c);
        if (bad == CLI_FIELD_NONE) continue;
        struct cli_text col = CLI_TEXT_INIT;
        add_column_name(&col, COL_D43 + (bad - CLI_FIELD_D43), k);
        job_fail(job, "%s '%s' %s", cli_text_str(&col), cli_quote(t[bad - CLI_FIELD_D43]).s, cli_field_rule(bad));
        cli_text_free(&col);
    }
}

static void parse_csv_row(const char *line, const struct csv_layout *L, const struct batch_defaults *d,
                          struct batch_job *job) {
    const int k_max = L->components ? L->components : 1;
    char *buf = malloc(strlen(line) + 1);
    char **fields = malloc((size_t)(L->columns + 1) * sizeof *fields);
    struct csv_cells cells = {calloc((size_t)k_max + 1, sizeof *cells.v), calloc((size_t)k_max + 1, sizeof *cells.text),
                              0.0, 0.0, 0, 0};
    const int n = buf && fields && cells.v && cells.text ? batch_split_csv(line, buf, fields, L->columns) : -2;
    if (n == -2) job_fail(job, "out of memory");
    else if (n < 0) job_fail(job, "a quote left open, or text after a closing quote");
    else if (n != L->columns)
        job_fail(job, "%s%d fields where the header has %d", n > L->columns ? "more than " : "",
                 n > L->columns ? L->columns : n, L->columns);
    for (int i = 0; i < n && !job->error; ++i)
        if (L->what[i] == COL_ID) {
            if (valid_id(fields[i])) job->id = cli_strdup(fields[i]);
            else job_fail(job, "the id must be 1 to %d bytes of printable UTF-8", BATCH_MAX_ID);
        }
    if (!job->error) read_csv_numbers(fields, L, &cells, job);
    if (!job->error) add_csv_components(L, &cells, job);
    if (!job->error && job->opt.n_components == 0) job_fail(job, "no component: every component's cells are empty");
    if (!job->error)
        set_n_tol(job, cells.have_n, valid_n(cells.n) ? (int64_t)cells.n : 1, cells.have_tol, cells.tol, d);
    free(buf);
    free(fields);
    free(cells.v);
    free(cells.text);
}

/* ---- "columns": "each" ---- */

static int check_unique_ids(struct batch_input *in, struct cli_text *err);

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
    to->batch.psd_dir = NULL;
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
        if (f->psd_path && !(c->psd_path = cli_strdup(f->psd_path))) ok = 0;
        if (f->psd_column_name && !(c->psd_column_name = cli_strdup(f->psd_column_name))) ok = 0;
    }
    return ok;
}

/* The jobs the plan makes (one per column of an "ok" line, one bad_job of
 * a "bad" line, one of each job that does not expand); 0 with a message if
 * the plan does not fit the jobs. */
static int count_planned(const struct batch_input *in, const char *plan, size_t len, size_t *total,
                         size_t *expanding, struct cli_text *err) {
    size_t pos = 0;
    *total = *expanding = 0;
    for (size_t i = 0; i < in->n_jobs; ++i) {
        size_t comp;
        if (!batch_job_expands(&in->jobs[i], &comp)) {
            ++*total;
            continue;
        }
        ++*expanding;
        const char *p = plan + pos, *nl = pos < len ? memchr(p, '\n', len - pos) : NULL;
        if (!nl) {
            cli_text_add(err, "the columns of line %lld's \"columns\": \"each\" are not known (internal)",
                         (long long)in->jobs[i].line);
            return 0;
        }
        if (!strncmp(p, "ok ", 3)) {
            for (const char *q = p + 2; q < nl; ++q) *total += *q == ' ';
        } else if (!strncmp(p, "bad ", 4)) {
            ++*total;
        } else {
            cli_text_add(err, "a line of the columns plan is neither ok nor bad (internal)");
            return 0;
        }
        pos = (size_t)(nl - plan) + 1;
    }
    if (pos == len) return 1;
    cli_text_add(err, "the columns plan has more lines than there are jobs to expand (internal)");
    return 0;
}

/* The job its plan line "bad MESSAGE" (p..nl) refuses: moved into *out. */
static int refuse_expansion(struct batch_job *job, const char *p, const char *nl, struct batch_job *out) {
    *out = *job;
    memset(job, 0, sizeof *job);
    const size_t n = (size_t)(nl - (p + 4));
    if (!(out->error = malloc(n + 1))) return 0;
    memcpy(out->error, p + 4, n);
    out->error[n] = '\0';
    out->each_error = 1;
    return 1;
}

/* The jobs of the plan line "ok K1 K2 ..." (p..nl): one per column K, its
 * component `comp` reading column K, its id ID#K; into out, *made of them. */
static int expand_job(const struct batch_job *job, size_t comp, const char *p, const char *nl, struct batch_job *out,
                      size_t *made, struct cli_text *err) {
    for (const char *q = p + 2; q < nl;) {
        ++q; /* the blank */
        char *end;
        const long column = strtol(q, &end, 10);
        if (end == q || (end != nl && *end != ' ') || column < 1 || column > INT_MAX) {
            cli_text_add(err, "a bad column in the columns plan (internal)");
            return 0;
        }
        q = end;
        struct batch_job *e = &out[(*made)++];
        e->line = job->line;
        e->each_column = (int)column;
        const size_t id_len = strlen(job->id);
        if (!(e->id = malloc(id_len + 24)) || !copy_options(&job->opt, &e->opt)) return 0;
        snprintf(e->id, id_len + 24, "%s#%ld", job->id, column);
        e->opt.components[comp].psd_each = 0;
        e->opt.components[comp].psd_column = (int)column;
    }
    return 1;
}

int batch_expand_columns(struct batch_input *in, const char *plan, size_t len, struct cli_text *err) {
    size_t total, expanding;
    if (!count_planned(in, plan, len, &total, &expanding, err)) return 2;
    if (expanding == 0) return 0;
    struct batch_job *jobs = calloc(total ? total : 1, sizeof *jobs);
    if (!jobs) {
        cli_text_add(err, "out of memory expanding \"columns\": \"each\" into %zu jobs", total);
        return 2;
    }
    size_t n = 0, pos = 0;
    int ok = 1;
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
        ok = p[0] == 'b' ? refuse_expansion(job, p, nl, &jobs[n++]) : expand_job(job, comp, p, nl, jobs, &n, err);
    }
    if (!ok) { /* the run cannot start: every job freed, *in left empty */
        if (cli_text_empty(err)) cli_text_add(err, "out of memory expanding \"columns\": \"each\"");
        struct batch_input made = {jobs, n};
        batch_input_free(&made);
        batch_input_free(in); /* what was not moved */
        return 2;
    }
    batch_input_free(in); /* the originals of the expanded jobs */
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

/* Jobs with ids, by id, then in input order. */
struct id_ref {
    const char *id;
    size_t index;
};

static int by_id_then_index(const void *a, const void *b) {
    const struct id_ref *x = a, *y = b;
    const int c = strcmp(x->id, y->id);
    return c ? c : (x->index > y->index) - (x->index < y->index);
}

/* An id names a row of the output (--resume finds rows by it): of jobs
 * with equal ids, every one after the first (in input order) is refused.
 * 0 (out of memory, with err) or 1. */
static int check_unique_ids(struct batch_input *in, struct cli_text *err) {
    struct id_ref *refs = malloc((in->n_jobs ? in->n_jobs : 1) * sizeof *refs);
    if (!refs) {
        cli_text_add(err, "out of memory");
        return 0;
    }
    size_t k = 0;
    for (size_t i = 0; i < in->n_jobs; ++i)
        if (in->jobs[i].id) refs[k++] = (struct id_ref){in->jobs[i].id, i};
    qsort(refs, k, sizeof *refs, by_id_then_index);
    for (size_t i = 1, first = 0; i < k; ++i) {
        if (strcmp(refs[i].id, refs[first].id) != 0) {
            first = i;
            continue;
        }
        const struct batch_job *f = &in->jobs[refs[first].index];
        struct batch_job *job = &in->jobs[refs[i].index];
        struct cli_text made = CLI_TEXT_INIT;
        if (f->each_column > 0) cli_text_add(&made, " (its \"columns\": \"each\", column %d)", f->each_column);
        job_fail(job, "id '%s' is the id of line %lld too%s: ids name rows and must be unique", cli_quote(job->id).s,
                 (long long)f->line, cli_text_str(&made));
        cli_text_free(&made);
    }
    free(refs);
    return 1;
}

/* Reading the input line by line. */
struct line_reader {
    const char *bytes;
    size_t len, pos;
    int64_t number;
    char *line; /* the current line, NUL-terminated (malloc'd) */
    size_t cap, n;
};

/* The next line that is not blank: 1 (reader->line, ->n, ->number), 0 at
 * the end, -1 out of memory. */
static int next_line(struct line_reader *r) {
    while (r->pos < r->len) {
        const char *start = r->bytes + r->pos, *nl = memchr(start, '\n', r->len - r->pos);
        size_t n = nl ? (size_t)(nl - start) : r->len - r->pos;
        r->pos += n + (nl ? 1 : 0);
        ++r->number;
        if (n > 0 && start[n - 1] == '\r') --n;
        size_t b = 0;
        while (b < n && isspace((unsigned char)start[b])) ++b;
        if (b == n) continue; /* blank */
        if (n + 1 > r->cap) {
            free(r->line);
            r->cap = 2 * (n + 1);
            if (!(r->line = malloc(r->cap))) return -1;
        }
        memcpy(r->line, start, n);
        r->line[n] = '\0';
        r->n = n;
        return 1;
    }
    return 0;
}

/* Room for one more job. */
static struct batch_job *new_job(struct batch_input *in, size_t *cap) {
    if (in->n_jobs == *cap) {
        const size_t more = *cap ? 2 * *cap : 256;
        struct batch_job *j = realloc(in->jobs, more * sizeof *j);
        if (!j) return NULL;
        in->jobs = j;
        *cap = more;
    }
    struct batch_job *job = &in->jobs[in->n_jobs++];
    memset(job, 0, sizeof *job);
    job->opt.quiet = 1; /* warnings into the row, not on stderr */
    job->opt.words = CLI_WORDS_BATCH;
    return job;
}

/* The CSV header (reader->line). */
static int read_header(const struct line_reader *r, struct csv_layout *layout, struct cli_text *err) {
    struct cli_text why = CLI_TEXT_INIT;
    int ok = 0;
    if (strlen(r->line) != r->n) cli_text_add(&why, "a NUL byte: not a text file");
    else ok = parse_csv_header(r->line, layout, &why);
    if (!ok)
        cli_text_add(err, "line %lld%s: %s", (long long)r->number, strlen(r->line) != r->n ? " (the CSV header)" : "",
                     cli_text_str(&why));
    cli_text_free(&why);
    return ok;
}

int batch_parse(const char *bytes, size_t len, enum batch_format format, const struct batch_defaults *defaults,
                struct batch_input *in, struct cli_text *err) {
    memset(in, 0, sizeof *in);
    struct line_reader r = {bytes, len, len >= 3 && !memcmp(bytes, "\xEF\xBB\xBF", 3) ? 3 : 0, 0, NULL, 0, 0};
    struct csv_layout layout = {0, NULL, NULL, 0};
    int header_done = format != BATCH_CSV, got = 0, ok = 1;
    size_t cap = 0;
    while (ok && (got = next_line(&r)) > 0) {
        if (!header_done) {
            ok = header_done = read_header(&r, &layout, err);
            continue;
        }
        struct batch_job *job = new_job(in, &cap);
        if (!job) {
            cli_text_add(err, "out of memory at line %lld", (long long)r.number);
            ok = 0;
            break;
        }
        job->line = r.number;
        if (strlen(r.line) != r.n) job_fail(job, "a NUL byte in the line");
        else if (format == BATCH_JSONL) parse_json_job(r.line, defaults, job);
        else parse_csv_row(r.line, &layout, defaults, job);
        if (!job->error && !job->id) job_fail(job, "out of memory");
    }
    if (ok && got < 0) {
        cli_text_add(err, "out of memory reading line %lld", (long long)r.number);
        ok = 0;
    }
    if (ok && !header_done) {
        cli_text_add(err, "no CSV header line (the input is empty)");
        ok = 0;
    }
    if (ok) ok = check_unique_ids(in, err);
    free(r.line);
    free(layout.what);
    free(layout.component);
    if (!ok) batch_input_free(in);
    return ok ? 0 : 2;
}
