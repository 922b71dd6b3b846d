/* SPDX-License-Identifier: MIT */
/* rcpack batch: a job run and its row; the output's head; --resume's check
 * (see batch_rows.h). */
#define _POSIX_C_SOURCE 200809L

#include "batch_rows.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "cli_common.h"
#include "cli_values.h"
#include "rcpack.h"

/* The columns of a CSV output; a pack3d job's three are last, so that the
 * others keep their places. */
const char batch_csv_columns[] =
    "id,line,status,phi,err,n_used,mode,shares,warnings,message,phi_3d,phi_3d_sd,phi_3d_packings";
enum { CSV_COLUMNS = 13 };

/* A CSV field: quoted if it holds a comma, a quote or a blank at either end
 * (quotes doubled); NULL is the empty field. */
static void csv_field(FILE *out, const char *s) {
    if (!s) return;
    const size_t len = strlen(s);
    const int quote = strpbrk(s, ",\"\r\n") != NULL || (len && (s[0] == ' ' || s[len - 1] == ' ')) ||
                      s[0] == '#';
    if (!quote) {
        fputs(s, out);
        return;
    }
    fputc('"', out);
    for (const char *p = s; *p; ++p) {
        if (*p == '"') fputc('"', out);
        fputc(*p, out);
    }
    fputc('"', out);
}

/* What a row says of a job: its status, and what it computed (r: phi, err,
 * n_used, warnings; shares of an optimize job), or why it did not. */
struct row {
    const char *status; /* "ok", "not_converged", "bad_job" (the line or its distribution is not valid), "failed" */
    const struct phi_result *r;
    const char *message;
    const double *shares;
    size_t k;
    const struct pack3d_outcome *p3; /* a pack3d job's packings (phi, err: its phi_RP), or NULL */
};

/* The warnings, " | "-separated, as one CSV field. */
static void csv_warnings(FILE *out, const struct phi_result *r) {
    struct cli_text all = CLI_TEXT_INIT;
    for (size_t i = 0; i < r->n_warnings; ++i) cli_text_add(&all, "%s%s", i ? " | " : "", r->warnings[i]);
    if (r->n_warnings) csv_field(out, cli_text_str(&all));
    cli_text_free(&all);
}

static void write_csv_row(FILE *out, const struct batch_job *job, const struct row *w, const char *phi,
                          const char *err, const char *n_used, const char *mode) {
    csv_field(out, job->id);
    fprintf(out, ",%lld,%s,%s,%s,%s,%s,", (long long)job->line, w->status, phi, err, n_used, mode ? mode : "");
    for (size_t i = 0; w->shares && i < w->k; ++i) fprintf(out, "%s%s", i ? ";" : "", num(w->shares[i]).s);
    fputc(',', out);
    if (w->r) csv_warnings(out, w->r);
    fputc(',', out);
    csv_field(out, w->message);
    if (w->p3) {
        fprintf(out, ",%s,%s,", num(w->p3->mean).s, isfinite(w->p3->sd) ? num(w->p3->sd).s : "");
        for (int j = 0; j < w->p3->k; ++j) fprintf(out, "%s%s", j ? ";" : "", num(w->p3->results[j].phi).s);
    } else {
        fputs(",,,", out);
    }
    fputc('\n', out);
}

/* A pack3d job's packings in its JSON row: phi_3D, and each packing's
 * numbers but its wall time (rows do not depend on the run). */
static void json_pack3d(FILE *out, const struct pack3d_outcome *p) {
    fprintf(out, ", \"phi_3d\": %s, \"phi_3d_sd\": %s, \"spheres\": %lld, \"packings\": [", num(p->mean).s,
            isfinite(p->sd) ? num(p->sd).s : "null", (long long)p->n);
    for (int j = 0; j < p->k; ++j) {
        const rcp_pack3d_result *r = &p->results[j];
        fprintf(out,
                "%s{\"seed\": %llu, \"phi\": %s, \"collisions\": %lld, \"reduced_pressure\": %s, \"contacts\": %s, "
                "\"rattlers\": %lld, \"q6\": %s, \"jammed\": %s, \"stop\": \"%s\"}",
                j ? ", " : "", (unsigned long long)r->seed, num(r->phi).s, (long long)r->collisions,
                num(r->reduced_pressure).s, num(r->contacts).s, (long long)r->rattlers, num(r->q6).s,
                r->jammed ? "true" : "false", pack3d_stop_name(r->stop));
    }
    fputc(']', out);
}

static void write_json_row(FILE *out, const struct batch_job *job, const struct row *w, const char *phi,
                           const char *err, const char *n_used, const char *mode) {
    fputs("{\"id\": ", out);
    json_string(out, job->id);
    fprintf(out, ", \"line\": %lld, \"status\": \"%s\", \"phi\": %s, \"err\": %s, \"n_used\": %s, \"mode\": ",
            (long long)job->line, w->status, w->r ? phi : "null", err[0] ? err : "null", w->r ? n_used : "null");
    json_string(out, mode);
    fputs(", \"shares\": ", out);
    if (w->shares) {
        fputc('[', out);
        for (size_t i = 0; i < w->k; ++i) fprintf(out, "%s%s", i ? ", " : "", num(w->shares[i]).s);
        fputc(']', out);
    } else {
        fputs("null", out);
    }
    fputs(", ", out);
    if (w->r) json_warnings(out, w->r);
    else fputs("\"warnings\": []", out);
    fputs(", \"message\": ", out);
    json_string(out, w->message);
    if (w->p3) json_pack3d(out, w->p3);
    fputs("}\n", out);
}

/* The row of a job, in the output's format. */
static void write_row(FILE *out, enum batch_format format, const struct batch_job *job, const struct row *w) {
    struct num phi = {""}, err = {""};
    char n_used[24] = ""; /* a whole number */
    const char *mode = NULL;
    if (w->r) {
        phi = num(w->r->phi);
        if (w->r->limit && !isinf(w->r->err)) err = num(w->r->err);
        snprintf(n_used, sizeof n_used, "%lld", (long long)w->r->n);
        mode = w->p3 ? "pack3d" : w->shares ? "optimize" : w->r->limit ? "limit" : "fixed";
    }
    if (format == BATCH_CSV) write_csv_row(out, job, w, phi.s, err.s, n_used, mode);
    else write_json_row(out, job, w, phi.s, err.s, n_used, mode);
}

/* The row of a job that did not run: its status and why. */
static void write_refusal(FILE *out, enum batch_format format, const struct batch_job *job, int exit_status,
                          const char *why) {
    const struct row w = {exit_status == EXIT_USAGE ? "bad_job" : "failed", NULL, why, NULL, 0, NULL};
    write_row(out, format, job, &w);
}

/* An optimize job (as rcpack optimize): 1 if ok. */
static int optimize_job(FILE *out, enum batch_format format, const struct batch_job *job) {
    struct optimize_result res;
    struct progress none;
    memset(&none, 0, sizeof none);
    struct cli_text msg = CLI_TEXT_INIT;
    const int status = run_optimize(&job->opt, &none, &res, &msg);
    if (status == 0) {
        struct phi_result r;
        memset(&r, 0, sizeof r);
        r.phi = res.phi;
        r.n = job->opt.n;
        const struct row w = {"ok", &r, NULL, res.shares, job->opt.n_components, NULL};
        write_row(out, format, job, &w);
    } else {
        write_refusal(out, format, job, status, cli_text_str(&msg));
    }
    cli_text_free(&msg);
    return status == 0;
}

/* A phi job (as rcpack phi --json): 1 if ok. */
static int phi_job(FILE *out, enum batch_format format, const struct batch_job *job) {
    rcp_dist *d = NULL;
    struct cli_text msg = CLI_TEXT_INIT;
    int status = build_distribution(&job->opt, &d, NULL, &msg);
    int ok = 0;
    if (status == 0) {
        struct phi_result r;
        struct progress none;
        memset(&none, 0, sizeof none);
        const int s = compute_phi(d, &job->opt, &none, NULL, &r);
        if (s != RCP_SUCCESS) {
            status = phi_failure(&job->opt, s, "phi", exit_status_of(s), &msg);
        } else if (!r.converged) {
            r.seconds = 0.0; /* the message names no time: rows do not depend on the run */
            tol_not_reached(&job->opt, &r, "phi is the best estimate, err its error bar", &msg);
            const struct row w = {"not_converged", &r, cli_text_str(&msg), NULL, 0, NULL};
            write_row(out, format, job, &w);
        } else {
            const struct row w = {"ok", &r, NULL, NULL, 0, NULL};
            write_row(out, format, job, &w);
            ok = 1;
        }
        phi_result_free(&r);
        rcp_dist_destroy(d);
    }
    if (status != 0) write_refusal(out, format, job, status, cli_text_str(&msg));
    cli_text_free(&msg);
    return ok;
}

/* A pack3d job (as rcpack pack3d --json, its packings on this thread): 1 if ok. */
static int pack3d_job(FILE *out, enum batch_format format, const struct batch_job *job) {
    rcp_dist *d = NULL;
    struct cli_text msg = CLI_TEXT_INIT;
    int status = build_distribution(&job->opt, &d, NULL, &msg);
    int ok = 0;
    if (status == 0) {
        struct pack3d_outcome p;
        struct progress none;
        memset(&none, 0, sizeof none);
        status = pack3d_compute(d, &job->opt, job->opt.pack3d.threads, 0, NULL, NULL, &none, &p, &msg);
        if (status == 0) {
            struct phi_result r = p.rp; /* phi, err, n_used: phi_RP's; the warnings: the packings' */
            r.warnings = p.warnings;
            r.n_warnings = p.n_warnings;
            if (!r.converged) {
                struct cli_options rp = job->opt;
                rp.tol = CLI_DEFAULT_TOL;
                rp.have_n = 0;
                r.seconds = 0.0; /* the message names no time: rows do not depend on the run */
                tol_not_reached(&rp, &r, "phi is the best estimate of phi_RP, err its error bar", &msg);
            }
            const struct row w = {r.converged ? "ok" : "not_converged", &r, r.converged ? NULL : cli_text_str(&msg),
                                  NULL, 0, &p};
            write_row(out, format, job, &w);
            ok = r.converged;
        }
        pack3d_outcome_free(&p);
        rcp_dist_destroy(d);
    }
    if (status != 0) write_refusal(out, format, job, status, cli_text_str(&msg));
    cli_text_free(&msg);
    return ok;
}

int batch_run_job(const struct batch_job *job, enum batch_format output, struct batch_row *row) {
    memset(row, 0, sizeof *row);
    FILE *out = open_memstream(&row->text, &row->len);
    if (!out) return -1;
    if (job->error || !job->id)
        write_refusal(out, output, job, EXIT_USAGE, job->error ? job->error : "out of memory");
    else if (job->opt.action == CLI_OPTIMIZE)
        row->ok = optimize_job(out, output, job);
    else if (job->opt.action == CLI_PACK3D)
        row->ok = pack3d_job(out, output, job);
    else
        row->ok = phi_job(out, output, job);
    if (fclose(out) != 0 || !row->text || row->len == 0 || row->text[row->len - 1] != '\n') {
        free(row->text);
        memset(row, 0, sizeof *row);
        return -1;
    }
    return 0;
}

/* The candidate value columns of a psd file ("columns": "each"), into
 * *columns (grown as needed). The library status. */
static int file_columns(const struct cli_component *c, int **columns, int *capacity, int *count,
                        rcp_psd_info *info) {
    rcp_psd_options po;
    cli_psd_options(c, &po);
    memset(info, 0, sizeof *info);
    info->struct_size = sizeof *info;
    for (;;) { /* until columns holds them all */
        const int s = rcp_psd_file_columns(c->psd_path, &po, *columns, *capacity, count, info);
        if (s != RCP_SUCCESS || *count <= *capacity) return s;
        int *bigger = realloc(*columns, (size_t)*count * sizeof *bigger);
        if (!bigger) return RCP_ENOMEM;
        *columns = bigger;
        *capacity = *count;
    }
}

/* The plan's line for one job: "ok K1 K2 ...", or "bad MESSAGE". 0 if out of memory. */
static int plan_line(FILE *out, const struct cli_component *c, int **columns, int *capacity) {
    rcp_psd_info info;
    int count = 0;
    const int s = file_columns(c, columns, capacity, &count, &info);
    if (s == RCP_SUCCESS && count > 0) {
        fputs("ok", out);
        for (int j = 0; j < count; ++j) fprintf(out, " %d", (*columns)[j]);
        fputc('\n', out);
        return 1;
    }
    struct cli_text why = CLI_TEXT_INIT;
    cli_text_add_component(&why, c);
    cli_text_add(&why, " '%s': ", cli_shown(c->psd_path).s);
    if (s != RCP_SUCCESS)
        cli_text_add_psd_refusal(&why, &info, CLI_WORDS_BATCH);
    else
        cli_text_add(&why, "\"columns\": \"each\": the file has no value columns (a sample of diameters has none): "
                           "leave \"columns\" out");
    fprintf(out, "bad %s\n", cli_text_str(&why));
    cli_text_free(&why);
    return s != RCP_ENOMEM;
}

char *batch_columns_plan(const struct batch_input *in, size_t *len) {
    char *text = NULL;
    *len = 0;
    FILE *out = open_memstream(&text, len);
    if (!out) return NULL;
    int *columns = NULL, capacity = 0, ok = 1;
    for (size_t i = 0; i < in->n_jobs && ok; ++i) {
        size_t k;
        if (batch_job_expands(&in->jobs[i], &k))
            ok = plan_line(out, &in->jobs[i].opt.components[k], &columns, &capacity);
    }
    free(columns);
    if (fclose(out) != 0 || !ok) {
        free(text);
        return NULL;
    }
    if (!text) text = calloc(1, 1);
    return text;
}

unsigned long long batch_fnv1a64(const char *p, size_t n, unsigned long long h) {
    for (size_t i = 0; i < n; ++i) {
        h ^= (unsigned char)p[i];
        h *= 1099511628211ULL;
    }
    return h;
}

/* The CSV head: a '#' line that names the run, then the column names. */
static void csv_head(FILE *out, const int version[3], unsigned long long h, size_t input_len, size_t n_jobs,
                     const struct batch_defaults *d, unsigned long long psd_hash, size_t psd_files) {
    fprintf(out, "# rcpack batch %d.%d.%d: input fnv1a64 %016llx, %zu bytes, %zu jobs; jobs without n or tol: tol %s",
            version[0], version[1], version[2], h, input_len, n_jobs, d->tol > 0.0 ? num(d->tol).s : "none");
    if (d->n == RCPACK_N_AUTO) fputs(", n auto", out);
    else fprintf(out, ", n %lld", (long long)d->n);
    if (psd_files) fprintf(out, "; psd files fnv1a64 %016llx (%zu)", psd_hash, psd_files);
    fprintf(out, "\n%s\n", batch_csv_columns);
}

/* The JSON Lines head: an object that names the run. */
static void jsonl_head(FILE *out, const int version[3], unsigned long long h, size_t input_len, size_t n_jobs,
                       const struct batch_defaults *d, unsigned long long psd_hash, size_t psd_files) {
    fprintf(out,
            "{\"rcpack_batch\": \"%d.%d.%d\", \"input_fnv1a64\": \"%016llx\", \"input_bytes\": %zu, \"jobs\": %zu, "
            "\"default_tol\": %s, \"default_n\": ",
            version[0], version[1], version[2], h, input_len, n_jobs, d->tol > 0.0 ? num(d->tol).s : "null");
    if (d->n == RCPACK_N_AUTO) fputs("\"auto\"", out);
    else fprintf(out, "%lld", (long long)d->n);
    if (psd_files) fprintf(out, ", \"psd_fnv1a64\": \"%016llx\", \"psd_files\": %zu", psd_hash, psd_files);
    fputs("}\n", out);
}

char *batch_output_head(enum batch_format output, const char *input_bytes, size_t input_len, size_t n_jobs,
                        const struct batch_defaults *d, unsigned long long psd_hash, size_t psd_files) {
    char *text = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&text, &len);
    if (!out) return NULL;
    int version[3] = {0, 0, 0};
    rcp_version(&version[0], &version[1], &version[2]);
    const unsigned long long h = batch_fnv1a64(input_bytes, input_len, BATCH_FNV_START);
    if (output == BATCH_CSV) csv_head(out, version, h, input_len, n_jobs, d, psd_hash, psd_files);
    else jsonl_head(out, version, h, input_len, n_jobs, d, psd_hash, psd_files);
    if (fclose(out) != 0) {
        free(text);
        return NULL;
    }
    return text;
}

/* The id and line of a row (a line of the output without its '\n'). */
static int row_id_line(const char *row, enum batch_format format, char **id, long long *line, int *ok_row) {
    *id = NULL;
    if (format == BATCH_CSV) {
        char *buf = malloc(strlen(row) + 1);
        char *fields[CSV_COLUMNS + 1];
        if (!buf) return 0;
        const int n = batch_split_csv(row, buf, fields, CSV_COLUMNS);
        char *end = NULL;
        int ok = n == CSV_COLUMNS;
        if (ok) {
            *line = strtoll(fields[1], &end, 10);
            ok = end != fields[1] && *end == '\0';
        }
        if (ok) *id = strdup(fields[0]);
        if (ok) *ok_row = !strcmp(fields[2], "ok");
        free(buf);
        return ok && *id;
    }
    cJSON *root = cJSON_ParseWithOpts(row, NULL, 1);
    const cJSON *i = root ? cJSON_GetObjectItemCaseSensitive(root, "id") : NULL;
    const cJSON *l = root ? cJSON_GetObjectItemCaseSensitive(root, "line") : NULL;
    const cJSON *st = root ? cJSON_GetObjectItemCaseSensitive(root, "status") : NULL;
    *ok_row = cJSON_IsString(st) && !strcmp(st->valuestring, "ok");
    /* A line number is a whole number >= 0; anything else (say 1e23, out of
       the range of long long: found by fuzzing) is not a row of ours. */
    const double v = cJSON_IsNumber(l) ? l->valuedouble : -1.0;
    const int ok = (cJSON_IsString(i) || cJSON_IsNull(i)) && v >= 0.0 && v <= 9007199254740992.0 &&
                   (double)(long long)v == v;
    if (ok) {
        *id = strdup(cJSON_IsString(i) ? i->valuestring : "");
        *line = (long long)v;
    }
    cJSON_Delete(root);
    return ok && *id;
}

/* Row `done` of the existing output (row, a line without its '\n') is job
 * `done` of the input, by id and line: 1 (*ok_row: its status is ok), or 0
 * with a message. */
static int row_is_job(const char *row, enum batch_format output, const struct batch_input *in, size_t done,
                      int *ok_row, struct cli_text *err) {
    char *id = NULL;
    long long line = 0;
    const int read = row_id_line(row, output, &id, &line, ok_row);
    const int same = read && done < in->n_jobs && line == in->jobs[done].line &&
                     !strcmp(id, in->jobs[done].id ? in->jobs[done].id : "");
    free(id);
    if (same) return 1;
    if (!read)
        cli_text_add(err, "its row %zu cannot be read as a row of rcpack batch", done + 1);
    else if (done >= in->n_jobs)
        cli_text_add(err, "it has more rows than the input has jobs (%zu)", in->n_jobs);
    else
        cli_text_add(err, "its row %zu is not job %zu of the input (line %lld)", done + 1, done + 1,
                     (long long)in->jobs[done].line);
    return 0;
}

int batch_resume_point(const char *text, size_t len, const char *head, enum batch_format output,
                       const struct batch_input *in, size_t *k, size_t *keep, size_t *failed, struct cli_text *err) {
    const size_t head_len = strlen(head);
    *failed = 0;
    *k = 0;
    *keep = 0;
    if (len == 0) return 0; /* an empty file: nothing done yet */
    if (len < head_len || memcmp(text, head, head_len) != 0) {
        const int ours = !strncmp(text, "# rcpack batch", len < 14 ? len : 14) ||
                         !strncmp(text, "{\"rcpack_batch\"", len < 15 ? len : 15);
        cli_text_add(err, "%s",
                     ours ? "its first line differs from this run's: it is the output of a run of another input, "
                            "output format, version of rcpack, or -n/--tol"
                          : "it is not the output of an rcpack batch run");
        return 2;
    }
    size_t pos = head_len, done = 0;
    /* Each whole row; a row cut short at the end (no '\n') is dropped. */
    for (const char *nl; pos < len && (nl = memchr(text + pos, '\n', len - pos)); ++done) {
        const size_t n = (size_t)(nl - (text + pos));
        char *row = malloc(n + 1);
        if (!row) {
            cli_text_add(err, "out of memory");
            return 2;
        }
        memcpy(row, text + pos, n);
        row[n] = '\0';
        int ok_row = 0;
        const int ok = row_is_job(row, output, in, done, &ok_row, err);
        free(row);
        if (!ok) return 2;
        pos += n + 1;
        *failed += !ok_row;
    }
    *k = done;
    *keep = pos;
    return 0;
}
