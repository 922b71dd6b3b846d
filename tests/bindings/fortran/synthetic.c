/* SPDX-License-Identifier: MIT */
/* The functions of synthetic.h, for tests/bindings/test_gen_fortran.py. */
#include "synthetic.h"

#include <stdlib.h>
#include <string.h>

struct syn_obj {
    double value;
};

int syn_create(syn_obj **out) {
    if (!out) return -1;
    *out = calloc(1, sizeof **out);
    return *out ? 0 : -4;
}

void syn_destroy(syn_obj *o) { free(o); }

int syn_set(syn_obj *o, double value) {
    if (!o) return -1;
    o->value = value;
    return 0;
}

double syn_sum(int64_t n, const double *x) {
    double s = 0.0;
    for (int64_t i = 0; i < n; ++i) s += x[i];
    return s;
}

int64_t syn_twice(int64_t k) { return 2 * k; }

int syn_fill(const syn_obj *o, int64_t n, double *vals, int64_t *count, int *flag) {
    if (!o || !vals || !count || !flag) return -1;
    for (int64_t i = 0; i < n; ++i) vals[i] = o->value * (double)(i + 1);
    *count = n;
    *flag = 1;
    return 0;
}

const char *syn_name(int which) { return which == 0 ? "alpha" : "beta"; }

int syn_ints(int64_t n, const int64_t *in, int64_t *out_values, int *ivals, double scale, int k) {
    for (int64_t i = 0; i < n; ++i) {
        out_values[i] = in[i] * k + (int64_t)scale;
        ivals[i] = (int)i;
    }
    return 0;
}

int syn_label(const char *text, int *length) {
    *length = (int)strlen(text);
    return 0;
}

int syn_void_ptr(void *buf, int64_t size) {
    ((unsigned char *)buf)[0] = (unsigned char)size;
    return 0;
}

int syn_rec_fill(syn_record *r, int seed) {
    r->id = seed;
    r->flag = -seed;
    r->pad = 0;
    r->value = seed / 2.0;
    memset(r->name, 0, sizeof r->name);
    memcpy(r->name, "rec", 3);
    return (int)sizeof *r;
}

int syn_rec_total(const syn_record *r, double *total) {
    *total = (double)r->id + r->flag + r->value;
    return 0;
}

double syn_maybe(const double *x, double *y) {
    const double v = x ? x[0] + x[1] : -1.0;
    if (y) *y = v;
    return v;
}

int syn_opt_len(const syn_options *opt, int *length) {
    *length = (opt->label ? (int)strlen(opt->label) : -1) + opt->which;
    if (opt->target) *opt->target = 2.5;
    return (int)sizeof *opt;
}

int syn_arrays_fill(syn_arrays *a) {
    int sum = 0;
    for (int i = 0; i < SYN_N_VALUES; ++i) sum += a->ivals[i];
    for (int i = 0; i < SYN_N_VALUES; ++i) {
        a->ivals[i] = 10 * i + 1;
        a->dvals[i] = i + 0.5;
    }
    for (int i = 0; i < 2; ++i) a->big[i] = ((int64_t)1 << 33) + i;
    a->n = SYN_N_VALUES;
    a->tail = sum;
    return (int)sizeof *a;
}
