/* SPDX-License-Identifier: MIT */
/* A header in rcpack.h's style exercising every kind of declaration the
 * Fortran generator supports (tests/bindings/test_gen_fortran.py). */
#ifndef SYNTHETIC_H
#define SYNTHETIC_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SYN_INT 7
#define SYN_NEG (-5)
#define SYN_BIG ((int64_t)3 << 33)
#define SYN_DBL 2.5e-3
#define SYN_DERIVED (SYN_INT * 2 + 1)

enum {
    SYN_A = -1,   /* minus one */
    SYN_B,        /* follows: zero */
    SYN_C = 10
};

typedef struct syn_obj syn_obj;

/* Create in *out (value 0). */
int syn_create(syn_obj **out);

/* Free; NULL is a no-op. */
void syn_destroy(syn_obj *o);

/* Set the object's value. */
int syn_set(syn_obj *o, double value);

/* Sum of x[0..n-1]. */
double syn_sum(int64_t n, const double *x);

/* 2 k, in 64 bits. */
int64_t syn_twice(int64_t k);

/* vals[i] = value * (i + 1); vals must hold n doubles. *count = n and
 * *flag = 1: single output values. */
int syn_fill(const syn_obj *o, int64_t n, double *vals, int64_t *count, int *flag);

/* "alpha" for 0, "beta" otherwise. */
const char *syn_name(int which);

/* out_values[i] = in[i] * k + (int64_t)scale, ivals[i] = i; out_values
 * must hold n values and ivals must hold n ints. */
int syn_ints(int64_t n, const int64_t *in, int64_t *out_values, int *ivals, double scale, int k);

/* *length = strlen(text). */
int syn_label(const char *text, int *length);

/* Sets the first byte of buf to size (void *: type(c_ptr), value). */
int syn_void_ptr(void *buf, int64_t size);

#define SYN_NAME_SIZE 8

/* A struct of every field kind (a bind(C) type in Fortran). */
typedef struct syn_record {
    int64_t id;
    int flag;
    int pad;
    double value;
    char name[SYN_NAME_SIZE];
} syn_record;

/* Fills r from seed: id = seed, flag = -seed, value = seed / 2, name "rec";
 * returns sizeof *r. */
int syn_rec_fill(syn_record *r, int seed);

/* *total = r->id + r->flag + r->value (const struct pointer: intent(in)). */
int syn_rec_total(const syn_record *r, double *total);

/* A struct with pointer fields (type(c_ptr) in Fortran, set with c_loc). */
typedef struct syn_options {
    int64_t struct_size;
    int which;
    int pad;
    const char *label;
    double *target;
} syn_options;

/* *length = strlen(opt->label) (-1 if label is NULL) + opt->which, and
 * *opt->target = 2.5 where target is not NULL; returns sizeof *opt. */
int syn_opt_len(const syn_options *opt, int *length);

#define SYN_N_VALUES 3

/* A struct with fixed-size arrays of int, int64_t and double (arrays in
 * the bind(C) type), the size a macro or a number. */
typedef struct syn_arrays {
    int n;
    int ivals[SYN_N_VALUES];
    int64_t big[2];
    double dvals[SYN_N_VALUES];
    int tail;
} syn_arrays;

/* a->ivals[i] = 10 i + 1, a->big[i] = (2^33 + i), a->dvals[i] = i + 0.5,
 * a->n = 3, a->tail = the sum of the ivals given in (before filling);
 * returns sizeof *a. */
int syn_arrays_fill(syn_arrays *a);

/* *y = x[0] + x[1], or -1 if x is NULL; x may be NULL, and y (if not NULL)
 * receives the result, which is also returned. */
double syn_maybe(const double *x, double *y);

#ifdef __cplusplus
}
#endif

#endif /* SYNTHETIC_H */
