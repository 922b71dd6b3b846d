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
#include "rcpack.h"

const char batch_csv_columns[] = "id,line,status,phi,err,n_used,mode,shares,warnings,message";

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

/* The row of a job: status "ok", "not_converged", "bad_job" (the line or
 * its distribution is not valid) or "failed" (the computation failed). */
static void write_row(FILE *out, enum batch_format format, const struct batch_job *job, const char *status,
                      const struct phi_result *r, const char *message, const double *shares, int k) {
    char phi[32] = "", err[32] = "", n_used[24] = "";
    const char *mode = NULL;
    if (r) {
        snprintf(phi, sizeof phi, "%s", num(r->phi).s);
        if (r->limit && !isinf(r->err)) snprintf(err, sizeof err, "%s", num(r->err).s);
        snprintf(n_used, sizeof n_used, "%lld", (long long)r->n);
        mode = shares ? "optimize" : r->limit ? "limit" : "fixed";
    }
    if (format == BATCH_CSV) {
        csv_field(out, job->id);
        fprintf(out, ",%lld,%s,%s,%s,%s,%s,", (long long)job->line, status, phi, err, n_used, mode ? mode : "");
        for (int i = 0; shares && i < k; ++i) fprintf(out, "%s%s", i ? ";" : "", num(shares[i]).s);
        fputc(',', out);
        if (r && r->n_warnings) {
            size_t len = 0;
            for (int i = 0; i < r->n_warnings; ++i) len += strlen(r->warnings[i]) + 3;
            char *all = malloc(len + 1);
            if (all) {
                all[0] = '\0';
                for (int i = 0; i < r->n_warnings; ++i) {
                    if (i) strcat(all, " | ");
                    strcat(all, r->warnings[i]);
                }
                csv_field(out, all);
                free(all);
            }
        }
        fputc(',', out);
        csv_field(out, message);
        fputc('\n', out);
        return;
    }
    fputs("{\"id\": ", out);
    json_string(out, job->id);
    fprintf(out, ", \"line\": %lld, \"status\": \"%s\", \"phi\": %s, \"err\": %s, \"n_used\": %s, \"mode\": ",
            (long long)job->line, status, r ? phi : "null", err[0] ? err : "null", r ? n_used : "null");
    json_string(out, mode);
    fputs(", \"shares\": ", out);
    if (shares) {
        fputc('[', out);
        for (int i = 0; i < k; ++i) fprintf(out, "%s%s", i ? ", " : "", num(shares[i]).s);
        fputc(']', out);
    } else {
        fputs("null", out);
    }
    fputs(", ", out);
    if (r) {
        json_warnings(out, r);
    } else {
        fputs("\"warnings\": []", out);
    }
    fputs(", \"message\": ", out);
    json_string(out, message);
    fputs("}\n", out);
}

/* An optimize job (rcp_optimize_shares, as rcpack optimize): 1 if ok. */
static int run_optimize(FILE *out, enum batch_format output, const struct batch_job *job) {
    const struct cli_options *o = &job->opt;
    const int k = (int)o->n_components; /* <= RCPACK_OPT_MAX_COMPONENTS (batch_parse) */
    double d43[RCPACK_OPT_MAX_COMPONENTS], sigma[RCPACK_OPT_MAX_COMPONENTS], shares[RCPACK_OPT_MAX_COMPONENTS];
    for (int i = 0; i < k; ++i) {
        d43[i] = o->components[i].d43;
        sigma[i] = o->components[i].sigma;
    }
    struct phi_result r;
    memset(&r, 0, sizeof r);
    r.n = o->n;
    int64_t evaluations = 0;
    double simplex = 0.0;
    const int s = rcp_optimize_shares(k, d43, sigma, o->lower, o->upper, o->n, shares, &r.phi, &evaluations, &simplex);
    if (s == RCP_SUCCESS) {
        write_row(out, output, job, "ok", &r, NULL, shares, k);
        return 1;
    }
    char msg[CLI_MESSAGE_SIZE];
    if (s == RCP_EINVAL && (o->lower || o->upper))
        snprintf(msg, sizeof msg, "lower/upper: %s (lower <= upper for each component, sum of lower <= 1 <= sum of "
                                  "upper)", rcp_strerror(s));
    else if (s == RCP_ERANGE || s == RCP_EINVAL)
        snprintf(msg, sizeof msg, "optimize: %s (sigma <= 6, d43 ratios <= 1e12)", rcp_strerror(s));
    else
        snprintf(msg, sizeof msg, "optimize with n %lld: %s", (long long)o->n, rcp_strerror(s));
    write_row(out, output, job, s == RCP_EUNSUPPORTED || exit_status_of(s) != EXIT_USAGE ? "failed" : "bad_job", NULL,
              msg, NULL, 0);
    return 0;
}

int batch_run_job(const struct batch_job *job, enum batch_format output, struct batch_row *row) {
    memset(row, 0, sizeof *row);
    FILE *out = open_memstream(&row->text, &row->len);
    if (!out) return -1;
    char msg[CLI_MESSAGE_SIZE];
    if (!job->error && job->id && job->opt.action == CLI_OPTIMIZE) {
        row->ok = run_optimize(out, output, job);
    } else if (job->error || !job->id) {
        write_row(out, output, job, "bad_job", NULL, job->error ? job->error : "out of memory", NULL, 0);
    } else {
        rcp_dist *d = NULL;
        const int built = build_distribution_msg(&job->opt, &d, NULL, msg);
        if (built != 0) {
            write_row(out, output, job, built == EXIT_USAGE ? "bad_job" : "failed", NULL, msg, NULL, 0);
        } else {
            struct phi_result *r = malloc(sizeof *r);
            struct progress none;
            memset(&none, 0, sizeof none);
            const int s = r ? compute_phi(d, &job->opt, &none, NULL, r) : RCP_ENOMEM;
            if (s != RCP_SUCCESS) {
                if (s == RCP_EEMPTY)
                    snprintf(msg, sizeof msg, "every component's volume is 0");
                else if (job->opt.tol > 0.0)
                    snprintf(msg, sizeof msg, "phi (the N -> infinity limit to tol %g): %s", job->opt.tol,
                             rcp_strerror(s));
                else
                    snprintf(msg, sizeof msg, "phi at N = %lld: %s", (long long)job->opt.n, rcp_strerror(s));
                write_row(out, output, job, exit_status_of(s) == EXIT_USAGE ? "bad_job" : "failed", NULL, msg, NULL, 0);
            } else if (!r->converged) {
                r->seconds = 0.0; /* the message names no time: rows do not depend on the run */
                tol_not_reached_text(&job->opt, r, "phi is the best estimate, err its error bar", msg, sizeof msg);
                write_row(out, output, job, "not_converged", r, msg, NULL, 0);
            } else {
                write_row(out, output, job, "ok", r, NULL, NULL, 0);
                row->ok = 1;
            }
            free(r);
            rcp_dist_destroy(d);
        }
    }
    if (fclose(out) != 0 || !row->text || row->len == 0 || row->text[row->len - 1] != '\n') {
        free(row->text);
        memset(row, 0, sizeof *row);
        return -1;
    }
    return 0;
}

char *batch_columns_plan(const struct batch_input *in, size_t *len) {
    char *text = NULL;
    *len = 0;
    FILE *out = open_memstream(&text, len);
    if (!out) return NULL;
    int *columns = NULL;
    int capacity = 0, ok = 1;
    for (size_t i = 0; i < in->n_jobs && ok; ++i) {
        size_t k;
        if (!batch_job_expands(&in->jobs[i], &k)) continue;
        const struct cli_component *c = &in->jobs[i].opt.components[k];
        rcp_psd_options po;
        cli_psd_options(c, &po);
        rcp_psd_info info;
        memset(&info, 0, sizeof info);
        info.struct_size = sizeof info;
        int count = 0, s;
        for (;;) { /* until columns holds them all */
            s = rcp_psd_file_columns(c->psd_path, &po, columns, capacity, &count, &info);
            if (s != RCP_SUCCESS || count <= capacity) break;
            int *bigger = realloc(columns, (size_t)count * sizeof *bigger);
            if (!bigger) {
                ok = 0;
                break;
            }
            columns = bigger;
            capacity = count;
        }
        if (!ok) break;
        char name[CLI_SHOWN_SIZE + 32], shown[CLI_SHOWN_SIZE], why[RCPACK_PSD_MESSAGE_SIZE + 8];
        component_name(c, name, sizeof name);
        cli_printable(c->psd_path, shown, sizeof shown);
        if (s != RCP_SUCCESS) {
            if (s == RCP_ENOMEM) ok = 0;
            fprintf(out, "bad %s '%s': %s\n", name, shown, cli_printable(info.message, why, sizeof why));
        } else if (count < 1) {
            fprintf(out, "bad %s '%s': \"columns\": \"each\": the file has no value columns (a sample of "
                         "diameters has none): leave \"columns\" out\n", name, shown);
        } else {
            fputs("ok", out);
            for (int j = 0; j < count; ++j) fprintf(out, " %d", columns[j]);
            fputc('\n', out);
        }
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

char *batch_output_head(enum batch_format output, const char *input_bytes, size_t input_len, size_t n_jobs,
                        const struct batch_defaults *d, unsigned long long psd_hash, size_t psd_files) {
    char *text = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&text, &len);
    if (!out) return NULL;
    int a = 0, b = 0, c = 0;
    rcp_version(&a, &b, &c);
    const unsigned long long h = batch_fnv1a64(input_bytes, input_len, BATCH_FNV_START);
    char psd[64] = "";
    char tol[32] = "none", n[24] = "auto";
    if (d->tol > 0.0) snprintf(tol, sizeof tol, "%s", num(d->tol).s);
    if (d->n != RCPACK_N_AUTO) snprintf(n, sizeof n, "%lld", (long long)d->n);
    if (output == BATCH_CSV) {
        if (psd_files) snprintf(psd, sizeof psd, "; psd files fnv1a64 %016llx (%zu)", psd_hash, psd_files);
        fprintf(out,
                "# rcpack batch %d.%d.%d: input fnv1a64 %016llx, %zu bytes, %zu jobs; jobs without n or tol: tol %s, "
                "n %s%s\n%s\n",
                a, b, c, h, input_len, n_jobs, tol, n, psd, batch_csv_columns);
    } else {
        fprintf(out,
                "{\"rcpack_batch\": \"%d.%d.%d\", \"input_fnv1a64\": \"%016llx\", \"input_bytes\": %zu, \"jobs\": %zu, "
                "\"default_tol\": %s, \"default_n\": ",
                a, b, c, h, input_len, n_jobs, d->tol > 0.0 ? tol : "null");
        if (d->n == RCPACK_N_AUTO) fputs("\"auto\"", out);
        else fputs(n, out);
        if (psd_files) fprintf(out, ", \"psd_fnv1a64\": \"%016llx\", \"psd_files\": %zu", psd_hash, psd_files);
        fputs("}\n", out);
    }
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
        char *fields[11];
        if (!buf) return 0;
        const int n = batch_split_csv(row, buf, fields, 10);
        char *end = NULL;
        int ok = n == 10;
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

int batch_resume_point(const char *text, size_t len, const char *head, enum batch_format output,
                       const struct batch_input *in, size_t *k, size_t *keep, size_t *failed,
                       char err[BATCH_ERROR_SIZE]) {
    const size_t head_len = strlen(head);
    *failed = 0;
    *k = 0;
    *keep = 0;
    if (len == 0) return 0; /* an empty file: nothing done yet */
    if (len < head_len || memcmp(text, head, head_len) != 0) {
        const int ours = !strncmp(text, "# rcpack batch", len < 14 ? len : 14) ||
                         !strncmp(text, "{\"rcpack_batch\"", len < 15 ? len : 15);
        snprintf(err, BATCH_ERROR_SIZE, "%s",
                 ours ? "its first line differs from this run's: it is the output of a run of another input, "
                        "output format, version of rcpack, or -n/--tol"
                      : "it is not the output of an rcpack batch run");
        return 2;
    }
    size_t pos = head_len, done = 0;
    while (pos < len) {
        const char *nl = memchr(text + pos, '\n', len - pos);
        if (!nl) break; /* a row cut short: dropped */
        const size_t n = (size_t)(nl - (text + pos));
        char *row = malloc(n + 1);
        if (!row) {
            snprintf(err, BATCH_ERROR_SIZE, "out of memory");
            return 2;
        }
        memcpy(row, text + pos, n);
        row[n] = '\0';
        char *id = NULL;
        long long line = 0;
        int ok_row = 0;
        const int ok = row_id_line(row, output, &id, &line, &ok_row);
        free(row);
        if (!ok || done >= in->n_jobs || line != in->jobs[done].line ||
            strcmp(id, in->jobs[done].id ? in->jobs[done].id : "") != 0) {
            if (!ok)
                snprintf(err, BATCH_ERROR_SIZE, "its row %zu cannot be read as a row of rcpack batch", done + 1);
            else if (done >= in->n_jobs)
                snprintf(err, BATCH_ERROR_SIZE, "it has more rows than the input has jobs (%zu)", in->n_jobs);
            else
                snprintf(err, BATCH_ERROR_SIZE, "its row %zu is not job %zu of the input (line %lld)", done + 1,
                         done + 1, (long long)in->jobs[done].line);
            free(id);
            return 2;
        }
        free(id);
        pos += n + 1;
        ++done;
        *failed += !ok_row;
    }
    *k = done;
    *keep = pos;
    return 0;
}
