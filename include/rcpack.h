/* SPDX-License-Identifier: MIT */
/*
 * rcpack.h - random close packing of polydisperse hard spheres by 1D rod packing.
 *
 * The one public header of librcpack, valid C99 and C++. It states each
 * function's contract; the manual (docs/, one chapter per concept) explains
 * and measures. The library implements the rod-packing (RP) estimate of
 * Farr & Groot (2009), as applied to lognormal distributions and their
 * mixtures by Farr (2013), as defined in docs/algorithm.md.
 *
 * Sections, in the order of the data flow:
 *   1. conventions and status      4. caller workspace
 *   2. distributions               5. the limit N -> infinity
 *   3. rods and packing            6. design and viscosity
 *                                  7. 3-D packing (the model's check)
 *
 * Names: functions and types rcp_*, enumerators RCP_*, macros RCPACK_*.
 */
#ifndef RCPACK_H
#define RCPACK_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ==== 1. Conventions and status (docs/c-api.md, "Conventions") ==========
 *
 *   - every int function returns RCP_SUCCESS (0) or a negative status;
 *   - outputs are written only on success (stated exceptions: the best
 *     estimate of rcp_phi_converged with RCP_ENOTCONV, and rcp_psd_info,
 *     which explains a refusal); a refused call leaves the distribution and
 *     the caller's variables and arrays as they were;
 *   - the caller owns all memory for results; there is no global mutable
 *     state: calls on different objects, and const calls on one object,
 *     may run concurrently from any number of threads;
 *   - no C++ exception crosses this interface.
 */

#define RCPACK_VERSION_MAJOR 0
#define RCPACK_VERSION_MINOR 1
#define RCPACK_VERSION_PATCH 0

/* Status codes: one per cause, in numeric order. */
enum {
    RCP_SUCCESS      = 0,
    RCP_ENULL        = -1,  /* a required pointer argument is NULL */
    RCP_EINVAL       = -2,  /* a value is NaN, infinite, negative or otherwise invalid */
    RCP_EN_RANGE     = -3,  /* a number of rods n (or n_max) out of range */
    RCP_ENOMEM       = -4,  /* memory could not be allocated */
    RCP_EEMPTY       = -5,  /* distribution has no component with positive volume */
    RCP_EUNSORTED    = -6,  /* rods are not in non-increasing order */
    RCP_EBADROD      = -7,  /* a rod is NaN, infinite or negative */
    RCP_EZERORODS    = -8,  /* every rod has length zero: phi is undefined */
    RCP_ERANGE       = -9,  /* input valid but outside the supported range, or a
                               result not representable as a normal double */
    RCP_EINTERNAL    = -10, /* an internal invariant failed; unreachable by
                               construction: please report it if seen */
    RCP_EUNSUPPORTED = -11, /* this build lacks the feature (the optimizer without GSL) */
    RCP_ENOTCONV     = -12, /* tolerance not reached within n_max; best estimate returned */
    RCP_EEDGES       = -13, /* class edges are not finite, > 0 and strictly increasing */
    RCP_ESHARES      = -14, /* volume shares are not finite and >= 0, or do not sum to
                               1 within RCPACK_SHARE_SUM_TOLERANCE */
    RCP_ESAMPLE      = -15, /* a sample diameter is not finite and > 0, a weight is not
                               finite and >= 0, or every weight is 0 */
    RCP_ECOUNT       = -16, /* the number of classes or sample diameters is < 1 or
                               > RCPACK_MAX_POINTS */
    RCP_EWORKSPACE   = -17, /* workspace too small: lwork < rcp_workspace_size(n) */
    RCP_EFORMAT      = -18, /* a size-distribution text has a malformed row, column
                               or value: rcp_psd_info names its line and column */
    RCP_EAMBIGUOUS   = -19, /* what a size-distribution text holds is not decided by
                               it: give its format (RCP_PSD_*) or unit (RCP_UNIT_*) */
    RCP_EIO          = -20, /* a file could not be opened or read */
    RCP_ECANCELLED   = -21  /* a progress callback asked the call to stop */
};

/* Constants and limits. */
#define RCPACK_GAP_FRACTION 0.7654            /* f of the RP packing (docs/algorithm.md 2) */
#define RCPACK_MAX_RODS ((int64_t)1 << 40)    /* largest n any call accepts (RCP_EN_RANGE above) */
#define RCPACK_MAX_POINTS ((int64_t)1 << 40)  /* most classes or sample diameters (RCP_ECOUNT) */
#define RCPACK_SIGMA_MAX 6.0                  /* widest lognormal supported (RCP_ERANGE above) */
#define RCPACK_DIAMETER_RATIO_MAX 1e12        /* widest span of sizes in one distribution */
#define RCPACK_SHARE_SUM_TOLERANCE 0.005      /* class shares must sum to 1 within this */
#define RCPACK_RR_UNIFORMITY_MIN 1.1          /* Rosin-Rammler uniformity supported */
#define RCPACK_RR_UNIFORMITY_MAX 30.0
#define RCPACK_POWER_EXPONENT_MAX 10.0        /* largest |q| of a power law */
#define RCPACK_GAUSSIAN_MEAN_OVER_SD_MAX 1e6  /* largest mean / sd of a truncated Gaussian */
#define RCPACK_PSD_MESSAGE_SIZE 256           /* bytes of rcp_psd_info.message */
#define RCPACK_PSD_NAME_SIZE 64               /* bytes of rcp_psd_info.value_name */
#define RCPACK_PSD_INFO_SIZE_V1 328           /* rcp_psd_info up to message */
#define RCPACK_PSD_INFO_SIZE_V2 424           /* rcp_psd_info up to value_name */
#define RCPACK_PSD_INFO_SIZE_V3 472           /* rcp_psd_info up to reserved2 */
#define RCPACK_PSD_OPTIONS_SIZE_V1 32         /* rcp_psd_options up to column_name */
#define RCPACK_N_AUTO ((int64_t)0)            /* n_max: the library chooses (section 5) */
#define RCPACK_OPT_MAX_COMPONENTS 64          /* most components rcp_optimize_shares takes */

/* A short static message for a status; non-NULL for any int. */
const char *rcp_strerror(int status);

/* Library version (may differ from the RCPACK_VERSION_* of the header used to
 * compile the caller). Any pointer may be NULL. Always RCP_SUCCESS. */
int rcp_version(int *major, int *minor, int *patch);

/* ==== 2. Distributions (docs/c-api.md, "Distributions") =================
 *
 * A distribution is a mixture of components. Each component has an
 * occluded volume `volume` (>= 0, finite; only ratios between components
 * matter) that weights it by its share of surface, volume / d32 (Eq. 15),
 * and a size distribution of one of the kinds below. All kinds mix freely.
 * Every add call checks all its input before changing anything; a refused
 * call leaves the distribution unchanged. Common statuses: RCP_ENULL for a
 * NULL d or required array; RCP_EINVAL for an invalid volume or parameter;
 * RCP_ERANGE beyond the supported range, or if the new component's sizes
 * and any present one's differ by more than RCPACK_DIAMETER_RATIO_MAX;
 * RCP_ENOMEM. Not thread-safe on one distribution while it is changed.
 */

/* Opaque size distribution: a mixture of components. */
typedef struct rcp_dist rcp_dist;

/* Create an empty distribution in *out. RCP_ENULL if out is NULL. */
int rcp_dist_create(rcp_dist **out);

/* Free a distribution. NULL is a no-op. */
void rcp_dist_destroy(rcp_dist *d);

/* A lognormal component: volume-weighted mean diameter d43 (> 0, finite),
 * log-width sigma (>= 0, finite; sigma = sqrt(ln(d43/d32)); at most
 * RCPACK_SIGMA_MAX). sigma == 0 is exactly a monodisperse component. */
int rcp_dist_add_lognormal(rcp_dist *d, double d43, double sigma, double volume);

/* A monodisperse component; identical to rcp_dist_add_lognormal(d, D, 0, v). */
int rcp_dist_add_mono(rcp_dist *d, double diameter, double volume);

/* A measured size distribution (laser diffraction, sieving): nclasses size
 * classes [edges[k], edges[k+1]] (edges holds nclasses + 1 values, finite,
 * > 0, strictly increasing: else RCP_EEDGES) with volume (= mass) fractions
 * volume_share[k] (finite, >= 0, summing to 1 within
 * RCPACK_SHARE_SUM_TOLERANCE: else RCP_ESHARES; they are scaled to sum 1).
 * Inside a class the volume density is uniform in ln D (as laser-
 * diffraction software assumes): a class [a, b] with share p has
 * p ln(D/a)/ln(b/a) of its volume below D. Empty classes at either end are
 * dropped. nclasses < 1 or > RCPACK_MAX_POINTS: RCP_ECOUNT. */
int rcp_dist_add_table(rcp_dist *d, int64_t nclasses, const double *edges, const double *volume_share,
                       double volume);

/* An empirical set of n particle diameters (image analysis, a DEM run):
 * diameters[i] finite and > 0, with NUMBER weights weights[i] (finite,
 * >= 0, not all 0; particle i stands for weights[i] particles), or
 * weights == NULL: each diameter is one particle (else RCP_ESAMPLE). The
 * rod CDF is Eq. 30 over the points. n < 1 or > RCPACK_MAX_POINTS:
 * RCP_ECOUNT. The distribution keeps its own copy. */
int rcp_dist_add_sample(rcp_dist *d, int64_t n, const double *diameters, const double *weights,
                        double volume);

/* Gates-Gaudin-Schuhmann / Fuller-Andreasen / Dinger-Funk power law by
 * volume: the volume fraction passing D is (D^q - dmin^q)/(dmax^q - dmin^q)
 * for dmin <= D <= dmax (ln(D/dmin)/ln(dmax/dmin) for q = 0). 0 < dmin <
 * dmax finite, q finite (else RCP_EINVAL); |q| <= RCPACK_POWER_EXPONENT_MAX
 * and dmax/dmin <= RCPACK_DIAMETER_RATIO_MAX (else RCP_ERANGE). dmin = 0 is
 * not accepted (for q <= 1 the surface would be infinite). */
int rcp_dist_add_power_law(rcp_dist *d, double dmin, double dmax, double q, double volume);

/* Rosin-Rammler (RRSB, Weibull) by volume: the volume fraction passing D is
 * 1 - exp(-(D/d63)^uniformity), d63 > 0. uniformity must be > 1 (else
 * RCP_EINVAL: the surface is infinite) and within [RCPACK_RR_UNIFORMITY_MIN,
 * RCPACK_RR_UNIFORMITY_MAX] (else RCP_ERANGE). */
int rcp_dist_add_rosin_rammler(rcp_dist *d, double d63, double uniformity, double volume);

/* A Gaussian by NUMBER truncated at 0: number density proportional to
 * exp(-(D - mean)^2 / (2 sd^2)) for D > 0, mean and sd those of the parent
 * normal. mean finite, sd > 0 finite (else RCP_EINVAL); 0 <= mean <=
 * RCPACK_GAUSSIAN_MEAN_OVER_SD_MAX sd (else RCP_ERANGE). */
int rcp_dist_add_gaussian(rcp_dist *d, double mean, double sd, double volume);

/* Expected number of rods of each component among n (1 <= n <=
 * RCPACK_MAX_RODS): n times its share of surface, volume / d32 normalised
 * over the components, rounded to the nearest integer (halves away from
 * zero), so the counts may miss n by up to half the number of components.
 * counts must hold one int64_t per component added, in the order added (0
 * for a component of zero volume). RCP_ENULL, RCP_EN_RANGE, RCP_EEMPTY. */
int rcp_component_rods(const rcp_dist *d, int64_t n, int64_t *counts);

/* ---- Size-distribution files (docs/psd-files.md) ----
 *
 * One reader for the text exports of particle-sizing software, used by the
 * command line and every binding: per-class tables, cumulative undersize or
 * oversize columns, edge-named size columns and diameter samples, in the
 * separators, decimal marks, units and orders that instruments write. A
 * text whose meaning it does not decide is refused with RCP_EAMBIGUOUS and
 * a message naming what would decide it: never guessed. */

/* Kinds of size-distribution table: the format argument (RCP_PSD_AUTO:
 * detect it) and rcp_psd_info.kind. */
enum {
    RCP_PSD_AUTO        = 0,
    RCP_PSD_CLASSES     = 1, /* lower edge, upper edge, value of the class */
    RCP_PSD_LOWER_EDGES = 2, /* size, value of the class from it to the next larger size */
    RCP_PSD_UPPER_EDGES = 3, /* size, value of the class from the next smaller size to it */
    RCP_PSD_UNDERSIZE   = 4, /* size, cumulative share below it (passing, Q3) */
    RCP_PSD_OVERSIZE    = 5, /* size, cumulative share above it (retained, R3) */
    RCP_PSD_SAMPLE      = 6  /* particle diameters, optionally a number weight each */
};

/* Units of size: the unit argument (the unit when the header states none;
 * RCP_UNIT_NONE: take sizes as they are) and rcp_psd_info.unit. Sizes with
 * a known unit are converted to micrometres, so that files in different
 * units mix correctly with each other and with components in micrometres.
 * RCP_UNIT_PHI is the sedimentologists' phi scale, phi = -log2(D / 1 mm):
 * a column headed "phi" (or the Greek letter) holds it; D = 1000 * 2^-phi um. */
enum { RCP_UNIT_NONE = 0, RCP_UNIT_NM = 1, RCP_UNIT_UM = 2, RCP_UNIT_MM = 3, RCP_UNIT_PHI = 4 };

/* The text encoding read (rcp_psd_info.encoding): UTF-8 or a single-byte
 * code page (Latin-1 / Windows-1252: only ASCII and the micro sign matter),
 * or UTF-16 with a byte-order mark, decoded before reading. */
enum { RCP_TEXT_UTF8 = 0, RCP_TEXT_UTF16LE = 1, RCP_TEXT_UTF16BE = 2 };

/* What the reader found. The caller sets struct_size = sizeof(rcp_psd_info)
 * (fields may be added at the end in later versions; the library writes
 * only what struct_size holds). Written on every return once struct_size
 * is valid, failures included: message is then the reason, one line, with
 * the 1-based line and column (field) of the text where one applies (0
 * where none does); on success message is empty. */
typedef struct rcp_psd_info {
    int64_t struct_size; /* in: sizeof(rcp_psd_info) */
    int kind;            /* RCP_PSD_* read */
    int unit;            /* RCP_UNIT_* of the sizes: stated by the header, else the one given */
    int64_t rows;        /* data rows read */
    int64_t line;        /* failure: the line of the text, else 0 */
    int column;          /* failure: the column (field, 1-based), else 0 */
    int reserved;        /* 0 */
    double size_min;     /* smallest and largest size (edge or diameter), in micrometres */
    double size_max;     /*   when unit is known, else in the text's own numbers */
    double value_sum;    /* the values' sum before normalisation: the classes' sum, the
                            cumulative column's span, or the sample's total weight */
    double full_scale;   /* 100 (percent) or 1 (fractions); 0 for a sample */
    char message[RCPACK_PSD_MESSAGE_SIZE];
    /* Version 2 (struct_size >= RCPACK_PSD_INFO_SIZE_V2); on success only,
     * except value_columns, which a refusal for several candidate columns
     * also sets. */
    int64_t lines_after; /* content lines after the table left out (a statistics block) */
    int value_column;    /* the column read as values, 1-based (a horizontal table: its
                            row's place in the table, the size row being 1); 0: none */
    int value_columns;   /* how many columns could hold the values (> 1: one was chosen) */
    int horizontal;      /* 1: sizes across a row and values across the next */
    int encoding;        /* RCP_TEXT_* */
    int decimal_mark;    /* '.' or ',': how the numbers' fractions were written (0: none had one) */
    int thousands_mark;  /* ',' or '.': the thousands separator met, else 0 */
    char value_name[RCPACK_PSD_NAME_SIZE]; /* the value column's header as written (cut), or "" */
    /* Version 3 (struct_size >= RCPACK_PSD_INFO_SIZE_V3): on a refusal that
     * an option would decide, which one and with what. message is then
     * message_base bytes in the reader's words, ending with the words that
     * take the option ("... of its class? Say so"), then " with " and this
     * API's spelling of it: "format RCP_PSD_LOWER_EDGES or
     * RCP_PSD_UPPER_EDGES" (one value: "format RCP_PSD_SAMPLE"; more:
     * "format RCP_PSD_CLASSES, ... or RCP_PSD_SAMPLE"), "unit RCP_UNIT_UM",
     * "column (a number) or column_name", "decimal_mark '.' or ','". A front
     * end keeps the first message_base bytes and adds " with " and its own
     * spelling (the command line: "--psd-format lower-edges or --psd-format
     * upper-edges"). decide_by is RCP_PSD_DECIDE_NONE (0) otherwise, and
     * message_base the message's whole length. */
    int decide_by;           /* RCP_PSD_DECIDE_*: the option that would decide */
    int message_base;        /* bytes of message before the decision's spelling */
    int decide_values[8];    /* the values that would: RCP_PSD_* (format), RCP_UNIT_*
                                (unit) or '.' and ',' (decimal mark); none for a column */
    int n_decide_values;     /* how many of decide_values are set (0 to 8) */
    int reserved2;           /* 0 */
} rcp_psd_info;

/* The options a refusal names (rcp_psd_info.decide_by). */
enum {
    RCP_PSD_DECIDE_NONE    = 0,
    RCP_PSD_DECIDE_FORMAT  = 1, /* rcp_psd_options.format (or the format argument) */
    RCP_PSD_DECIDE_UNIT    = 2, /* rcp_psd_options.unit */
    RCP_PSD_DECIDE_COLUMN  = 3, /* rcp_psd_options.column or column_name: one of the candidates */
    RCP_PSD_DECIDE_DECIMAL = 4  /* rcp_psd_options.decimal_mark */
};

/* Options of the reader. A zeroed struct with struct_size set (or a NULL
 * pointer) is the default: detect the format, no unit assumed, refuse a
 * text with several candidate value columns, decimal mark from the text.
 * Versioned like rcp_psd_info (struct_size >= RCPACK_PSD_OPTIONS_SIZE_V1). */
typedef struct rcp_psd_options {
    int64_t struct_size;     /* in: sizeof(rcp_psd_options) */
    int format;              /* RCP_PSD_* (RCP_PSD_AUTO: detect) */
    int unit;                /* RCP_UNIT_*: the unit when the header states none */
    int column;              /* the value column, 1-based as rcp_psd_info.value_column;
                                0: decided by the text (refused if several could be) */
    int decimal_mark;        /* 0: decided by the text; '.' or ',': how fractions are
                                written (the other mark is then a thousands separator) */
    const char *column_name; /* NULL, or the value column by its header as written
                                (exact bytes, blanks at the ends ignored); column must be 0 */
} rcp_psd_options;

/* Reads the size distribution in text[0..len-1] (bytes; need not be
 * NUL-terminated) and adds it to d as one component of occluded volume
 * `volume`, as rcp_dist_add_table or rcp_dist_add_sample would. format:
 * RCP_PSD_AUTO or the kind the caller asserts; unit: as above. info may be
 * NULL; else info->struct_size must be at least the size of this version
 * of the struct (RCP_EINVAL otherwise, nothing written). Statuses:
 * RCP_ENULL (d or text NULL); RCP_EINVAL (len < 0, a format or unit out of
 * range, volume invalid, struct_size too small); RCP_EFORMAT;
 * RCP_EAMBIGUOUS; RCP_ESHARES (the values do not sum to 100 or 1 within
 * 0.5%: the message gives the sum); the statuses of rcp_dist_add_table and
 * rcp_dist_add_sample; RCP_ENOMEM. No I/O. */
int rcp_dist_add_psd(rcp_dist *d, const char *text, int64_t len, int format, int unit, double volume,
                     rcp_psd_info *info);

/* rcp_dist_add_psd of the whole file at path (a NUL-terminated name).
 * Also RCP_EIO when the file cannot be opened or read (the message says
 * why). */
int rcp_dist_add_psd_file(rcp_dist *d, const char *path, int format, int unit, double volume,
                          rcp_psd_info *info);

/* rcp_dist_add_psd and rcp_dist_add_psd_file with options (opt may be
 * NULL: the defaults). Also RCP_EINVAL for an option out of range, a
 * struct_size too small, or both column and column_name given;
 * RCP_EAMBIGUOUS, with value_columns set and the candidates named in the
 * message, for several candidate value columns and no column chosen;
 * RCP_EFORMAT for a chosen column that the table does not have or that
 * holds sizes. */
int rcp_dist_add_psd_opt(rcp_dist *d, const char *text, int64_t len, const rcp_psd_options *opt, double volume,
                         rcp_psd_info *info);
int rcp_dist_add_psd_file_opt(rcp_dist *d, const char *path, const rcp_psd_options *opt, double volume,
                              rcp_psd_info *info);

/* The columns that could hold the values of the text (the samples of a
 * file with several), 1-based as rcp_psd_options.column takes them, in
 * column order: *count of them, the first min(*count, capacity) written to
 * columns (capacity 0 and columns NULL: a size query). opt's column and
 * column_name are ignored. RCP_SUCCESS when the table is read up to the
 * choice of its value column (a text with one candidate gives 1); else the
 * reader's refusal, in info. No distribution is changed. */
int rcp_psd_columns(const char *text, int64_t len, const rcp_psd_options *opt, int *columns, int capacity,
                    int *count, rcp_psd_info *info);
int rcp_psd_file_columns(const char *path, const rcp_psd_options *opt, int *columns, int capacity, int *count,
                         rcp_psd_info *info);

/* The name of a format ("auto", "classes", "lower-edges", "upper-edges",
 * "undersize", "oversize", "sample") or unit ("none", "nm", "um", "mm",
 * "phi"); NULL for a value out of range. */
const char *rcp_psd_kind_name(int kind);
const char *rcp_unit_name(int unit);

/* ==== 3. Rods and packing (docs/c-api.md, "Rods and packing") ===========
 *
 * Thread-safe: d is not changed (threads may share a const distribution).
 * Time O(n log n); memory about 5 bytes per rod for phi, 40 for positions,
 * none kept after the call, except that a distribution keeps its rod
 * quantile tables for the last 16 n it was asked (kilobytes each, a few
 * hundred at 1e8 rods; dropped when a component is added, freed by
 * rcp_dist_destroy): asked again at such an n it costs the rods and the
 * packing only, with results bit for bit those of a fresh distribution. */

/* The n rods of Eq. 24, L_i = F^-1((2n - 2i + 1) / (2n)), i = 1..n, written
 * to rods[0..n-1] in non-increasing order. rods must hold n doubles.
 * RCP_ENULL, RCP_EN_RANGE (n < 1 or > RCPACK_MAX_RODS), RCP_EEMPTY,
 * RCP_ERANGE (a rod not a normal double), RCP_ENOMEM. */
int rcp_rods(const rcp_dist *d, int64_t n, double *rods);

/* Pack n caller-supplied rods (finite, >= 0, non-increasing, not all zero)
 * with gap fraction f (>= 0, finite) and return the packing fraction.
 * RCP_ENULL, RCP_EN_RANGE, RCP_EBADROD, RCP_EUNSORTED, RCP_EZERORODS,
 * RCP_EINVAL (f), RCP_ERANGE (f so large the line length overflows),
 * RCP_ENOMEM. */
int rcp_pack(int64_t n, const double *rods, double f, double *phi);

/* phi_RP of the distribution with n rods and f = RCPACK_GAP_FRACTION:
 * bit for bit rcp_pack(n, rcp_rods(d, n), RCPACK_GAP_FRACTION), storing no
 * rods. Statuses of rcp_rods and rcp_pack. phi at fixed n is biased: see
 * section 5 for its limit. */
int rcp_phi(const rcp_dist *d, int64_t n, double *phi);

/* Pack like rcp_pack (same rods, f, validation and statuses, and the same phi
 * up to rounding) and report where each rod sits on the final periodic line
 * of length *line_length: rods[i] occupies [left_ends[i], left_ends[i] +
 * rods[i]], with rods[0] at 0 and every left end in [0, *line_length]. Where
 * the largest gap is not unique, the rod goes into the left-most one
 * (docs/algorithm.md section 2). left_ends must hold n doubles and may be rods
 * itself. RCP_ERANGE if the line length is not a finite double in the rods'
 * units (rcp_pack, which returns a ratio only, may still succeed). */
int rcp_pack_positions(int64_t n, const double *rods, double f, double *left_ends,
                       double *line_length, double *phi);

/* ==== 4. Caller workspace (docs/c-api.md, "Caller workspace") ===========
 *
 * For hosts that manage their own memory: rcp_pack_ws and rcp_phi_ws are
 * rcp_pack and rcp_phi with the gap structure (the only memory that grows
 * with n) in a workspace the caller owns, giving bit-identical phi. work
 * must hold lwork >= rcp_workspace_size(n) doubles (RCP_EWORKSPACE
 * otherwise, checked before anything else is read) and must not overlap
 * rods or phi; its contents on entry do not matter and on return are
 * unspecified. One workspace serves any number of calls in turn (concurrent
 * calls need one each). rcp_pack_ws allocates no memory at all; rcp_phi_ws
 * only the distribution's rod CDF and quantile tables, which grow like
 * log n, never in proportion to n. Statuses are those of rcp_pack and
 * rcp_phi, plus RCP_ENULL for a NULL work and RCP_EWORKSPACE. */

/* *lwork = the doubles of workspace either call needs for n rods (n/2 + n/8
 * + 18, and 262400 more from n = 2^20 on: 5 bytes per rod, plus 2.1 MB for
 * large n). RCP_ENULL, RCP_EN_RANGE. */
int rcp_workspace_size(int64_t n, int64_t *lwork);

/* rcp_pack with a caller-owned workspace: work must hold lwork doubles. */
int rcp_pack_ws(int64_t n, const double *rods, double f, double *phi, double *work, int64_t lwork);

/* rcp_phi with a caller-owned workspace: work must hold lwork doubles. */
int rcp_phi_ws(const rcp_dist *d, int64_t n, double *phi, double *work, int64_t lwork);

/* ==== 5. The limit N -> infinity (docs/c-api.md, "The limit") ===========
 *
 * phi_N is biased at finite N (docs/algorithm.md section 4); the limit is
 * extrapolated from a ladder of rcp_phi calls: N_0, N_0 sqrt 2 (rounded),
 * 2 N_0, ... (each rung exactly twice the one two below). N_0 is the larger
 * of 1000 and the smallest N at which every component holding at least
 * 1e-6 of the volume expects 100 rods (rcp_component_rods); the first error
 * bar comes at rung 7 (about 11.3 N_0). All rungs together cost about 3.4
 * times the top rung's rods in time, and the top rung's memory (5 bytes per
 * rod). Thread-safe. */

/* The limit with an absolute error estimate: *phi to within *err. Returns
 * RCP_SUCCESS as soon as *err <= tol, and RCP_ENOTCONV when the next rung
 * would exceed n_max: then *phi, *err and *n_used still hold the best
 * estimate (*err is +infinity if no rung with an error bar fits below
 * n_max; then *phi is phi_N of the top rung, or of n_max rods if not even
 * N_0 fits). *n_used is the largest N used. n_max = RCPACK_N_AUTO lets the
 * library choose the cap: rung 12 of the ladder (64 N_0), at least 2^26,
 * at most the rods whose gap structure fills half the memory this process
 * may use (physical memory or a smaller cgroup limit) and RCPACK_MAX_RODS.
 * Statuses (outputs untouched unless RCP_SUCCESS or RCP_ENOTCONV):
 * RCP_ENULL (any pointer NULL); RCP_EINVAL (tol NaN, infinite or <= 0);
 * RCP_EN_RANGE (n_max < 0 or > RCPACK_MAX_RODS); RCP_EEMPTY; RCP_ENOMEM. */
int rcp_phi_converged(const rcp_dist *d, double tol, int64_t n_max, double *phi, double *err,
                      int64_t *n_used);

/* The ladder rcp_phi_converged would climb for d with this n_max (or
 * RCPACK_N_AUTO): *n_start = N_0, *n_first_error = the first rung with an
 * error bar (it may exceed the cap, and both may exceed RCPACK_MAX_RODS),
 * *n_cap = the largest N it may use. Any output may be NULL. Cheap (no
 * rods). RCP_ENULL (d), RCP_EN_RANGE (n_max < 0 or > RCPACK_MAX_RODS),
 * RCP_EEMPTY. */
int rcp_phi_converged_plan(const rcp_dist *d, int64_t n_max, int64_t *n_start, int64_t *n_first_error,
                           int64_t *n_cap);

/* The paper's fit of phi_RP for a single lognormal of width sigma, Eq. 27:
 * 1 - 0.57 e^-s + 0.2135 e^(-0.57 s / 0.2135)
 *   + 0.0019 (cos(2 pi (1 - e^(-0.75 s^0.7 - 0.025 s^4))) - 1).
 * NaN for sigma NaN or < 0. Fitted by the paper to phi_RP at N = 64,000
 * over sigma in (0, 3); outside that range it is an extrapolation. */
double rcp_phi_lognormal_fit(double sigma);

/* ==== 6. Design and viscosity (docs/c-api.md, "Design and viscosity") ===
 */

/* The volume shares that maximise phi_RP (n rods, f = RCPACK_GAP_FRACTION) of
 * a mixture of k components with fixed sizes: component i is lognormal with
 * volume-weighted mean diameter d43[i] and log-width sigma[i] (sigma NULL:
 * all 0, monodisperse), as in rcp_dist_add_lognormal. The shares x are
 * searched in {x : lower[i] <= x[i] <= upper[i], sum x = 1}; lower NULL means
 * all 0, upper NULL all 1. shares_out must hold k doubles; on success it
 * holds the best shares found (each exactly within its bounds, summing to 1
 * up to rounding) and *phi_out their phi_RP, which rcp_phi of that mixture
 * reproduces exactly. *evaluations (if not NULL) receives the number of
 * phi_RP evaluations made, *simplex_size (if not NULL) the size of the final
 * Nelder-Mead simplex (in parameter units; above 1e-4 where phi is flat
 * along some direction). Outputs may alias inputs. Deterministic. phi_RP
 * can have several local maxima in the shares: the global one is likely,
 * not guaranteed (method: docs/c-api.md).
 * Statuses: RCP_ENULL (d43, shares_out or phi_out NULL); RCP_EINVAL (k < 1, a
 * component value as in rcp_dist_add_lognormal, a bound NaN, infinite,
 * outside [0, 1] or lower > upper, or bounds that admit no shares: sum lower
 * > 1 or sum upper < 1, beyond k ulps); RCP_ERANGE (k >
 * RCPACK_OPT_MAX_COMPONENTS, sigma > RCPACK_SIGMA_MAX, or d43 ratios beyond
 * RCPACK_DIAMETER_RATIO_MAX); RCP_EN_RANGE; RCP_ENOMEM; RCP_EUNSUPPORTED
 * (library built without GSL: the symbol exists in every build, and returns
 * this whatever its arguments; so a call with NULL pointers, RCP_ENULL with
 * GSL, tells whether a build has the optimizer).
 * Thread-safe; the library's private GSL's error handler is switched off
 * while any call runs, and a caller's own GSL is never touched. */
int rcp_optimize_shares(int k, const double *d43, const double *sigma, const double *lower,
                        const double *upper, int64_t n, double *shares_out, double *phi_out,
                        int64_t *evaluations, double *simplex_size);

/* Krieger-Dougherty relative viscosity (Eq. 1 of the paper):
 * *eta_r = (1 - phi/phi_max)^(-intrinsic_viscosity * phi_max), for
 * 0 <= phi < phi_max <= 1 and intrinsic_viscosity >= 0 (2.5 for spheres).
 * RCP_ENULL if eta_r is NULL; RCP_EINVAL for a NaN or infinite value,
 * phi < 0, phi_max <= 0 or > 1, or intrinsic_viscosity < 0; RCP_ERANGE for
 * phi >= phi_max (the viscosity diverges there) or a result that overflows. */
int rcp_kd_viscosity(double phi, double phi_max, double intrinsic_viscosity, double *eta_r);

/* ==== 7. 3-D packing (docs/c-api.md, "3-D packing"; docs/pack3d.md) =====
 *
 * The rod-packing estimate is a model; its error bars (section 5) are
 * numerical only. To see how far it is from packings of real spheres, the
 * library packs spheres of the same distribution in 3-D by the method the
 * paper compares with: Lubachevsky-Stillinger growing hard spheres as
 * generalised to polydisperse spheres by Kansal, Torquato & Stillinger
 * (J. Chem. Phys. 117, 8212, 2002), event-driven in a periodic cube. The
 * protocol and its defaults are written down in docs/pack3d.md.
 * Deterministic: a seed gives the same bytes on every run and thread
 * count. Thread-safe (const distribution; no global state). */

#define RCPACK_PACK3D_SPHERES_DEFAULT 2000  /* rcpack pack3d's N */
#define RCPACK_PACK3D_FEW_SPHERES 10        /* fewer spheres in a component: a warning */
#define RCPACK_PACK3D_PHI_LIMIT 0.74        /* the box the finite-size warning is given at */
#define RCPACK_PACK3D_LARGEST_DIAMETER 0.48 /* the largest sphere at most this times
                                               (sum of sphere volumes)^(1/3), the box
                                               side at phi = 1 (0.434 of it at 0.74) */
#define RCPACK_PACK3D_PHI_INIT_MAX 0.5      /* phi_init in (0, this] */

/* Why a packing stopped (rcp_pack3d_result.stop). */
enum {
    RCP_PACK3D_JAMMED         = 0, /* reduced pressure above pressure_max */
    RCP_PACK3D_COLLISION_CAP  = 1, /* max_collisions reached: not jammed */
    RCP_PACK3D_WALL_CAP       = 2, /* max_wall_seconds reached: not jammed */
    RCP_PACK3D_TIME_CAP       = 4  /* max_time reached: not jammed */
};

/* Warnings (bits of rcp_pack3d_result.warnings and of rcp_spheres). */
#define RCPACK_PACK3D_WARN_FEW_SPHERES 1  /* a component has fewer than RCPACK_PACK3D_FEW_SPHERES */
#define RCPACK_PACK3D_WARN_FINITE_SIZE 2  /* the largest sphere exceeds a quarter of the box
                                             at phi = RCPACK_PACK3D_PHI_LIMIT */
#define RCPACK_PACK3D_WARN_ORDERED 4      /* q6 above 0.1: crystallisation has begun */
#define RCPACK_PACK3D_WARN_NOT_JAMMED 8   /* stopped by a cap (stop != RCP_PACK3D_JAMMED) */

/* What the progress callback sees, after every pressure window (about N
 * collisions) of each packing. */
typedef struct rcp_pack3d_progress {
    int64_t struct_size;  /* sizeof(rcp_pack3d_progress) of the library */
    int packing;          /* index among the packings of the call, from 0 */
    int phase;            /* 0: growth to phi_init, 1: the protocol */
    uint64_t seed;        /* this packing's seed */
    int64_t collisions;   /* of this phase */
    double phi;
    double reduced_pressure; /* of the last window */
    double seconds;       /* wall time of this packing */
} rcp_pack3d_progress;

/* The protocol. The caller sets struct_size = sizeof(rcp_pack3d_options)
 * and calls rcp_pack3d_defaults, then changes what it wants. */
typedef struct rcp_pack3d_options {
    int64_t struct_size;     /* in: sizeof(rcp_pack3d_options) */
    int64_t spheres;         /* N >= 2 (default RCPACK_PACK3D_SPHERES_DEFAULT) */
    uint64_t seed;           /* the first packing's seed (default 1); packing k has seed + k */
    double phi_init;         /* start, in (0, RCPACK_PACK3D_PHI_INIT_MAX] (default 0.2) */
    double growth_rate;      /* Gamma > 0: growth of the number-mean diameter in units of
                                sqrt(kT/m) (default: docs/pack3d.md) */
    double pressure_max;     /* jammed above this reduced pressure, > 1 (default 1e12) */
    int64_t max_collisions;  /* cap of the protocol's collisions, >= 0; 0: 100000 N */
    double max_time;         /* cap of the protocol's time, >= 0; 0: none */
    double max_wall_seconds; /* cap of a packing's wall time, >= 0; 0: none */
    double renorm_interval;  /* kinetic energy renormalised every this many N collisions,
                                in (0, 1000] (default 1) */
    double skin;             /* neighbour-list skin, in (0, 10] (default 0.1) */
    /* Called from the thread running the packing (concurrently when
     * several run): non-zero stops every packing of the call, which then
     * returns RCP_ECANCELLED. NULL: none. */
    int (*progress)(void *user, const rcp_pack3d_progress *p);
    void *user;
} rcp_pack3d_options;
#define RCPACK_PACK3D_OPTIONS_SIZE_V1 104  /* rcp_pack3d_options up to user */

/* One packing. The caller sets struct_size = sizeof(rcp_pack3d_result). */
typedef struct rcp_pack3d_result {
    int64_t struct_size;     /* in: sizeof(rcp_pack3d_result) */
    uint64_t seed;
    double phi;              /* the packing fraction reached */
    double box;              /* side L of the periodic cube, in the units of the diameters */
    double reduced_pressure; /* p = PV/(NkT) of the last window */
    int stop;                /* RCP_PACK3D_*: only RCP_PACK3D_JAMMED is a jammed packing */
    int jammed;              /* 1 if stop == RCP_PACK3D_JAMMED */
    int64_t collisions;      /* of the protocol (after phi_init) */
    int64_t collisions_init; /* of the growth to phi_init */
    double time;             /* protocol time, units sqrt(m/kT) x diameter units */
    double seconds;          /* wall time */
    double contacts;         /* mean contact number of the non-rattlers */
    int64_t rattlers;        /* spheres with fewer than 4 contacts, removed in turn */
    double q6;               /* bond-orientational order of the contacts of the non-rattlers */
    double max_overlap;      /* largest overlap of a pair, relative to its contact distance
                                (<= 0: none) */
    int64_t warnings;        /* RCPACK_PACK3D_WARN_* */
    int64_t bytes;           /* memory the packing held */
} rcp_pack3d_result;
#define RCPACK_PACK3D_RESULT_SIZE_V1 128  /* rcp_pack3d_result up to bytes */

/* Fill o with the defaults; o->struct_size must be set (else RCP_EINVAL;
 * RCP_ENULL for NULL). The library writes only what struct_size holds. */
int rcp_pack3d_defaults(rcp_pack3d_options *o);

/* The n sphere diameters a packing of d uses, by deterministic number
 * quantiles: component i gets its share of n by number, proportional to
 * volume_i / (its mean D^3 by number), rounded by largest remainders (so
 * the counts sum to n), and its spheres at the quantiles (j - 1/2) / n_i,
 * j = 1..n_i, of its number distribution. diameters: n doubles (or NULL),
 * component by component in the order added, counts[i] of component i,
 * each component's spheres largest first; counts: one int64_t per
 * component, in the order added (or NULL); *warnings (or NULL):
 * RCPACK_PACK3D_WARN_FEW_SPHERES and RCPACK_PACK3D_WARN_FINITE_SIZE;
 * *n_min (or NULL): an n from which on every n gives every component of
 * positive volume a sphere and keeps the largest sphere within
 * RCPACK_PACK3D_LARGEST_DIAMETER of the box side at phi = 1 (so below half
 * the box at any phi a packing reaches: the minimum-image convention, with
 * room for the neighbour lists): the least such n, or a little above it
 * where only a bound of the box is cheap; written on success and on
 * RCP_EN_RANGE. Statuses:
 * RCP_ENULL (d), RCP_EN_RANGE (n < 2, n >= 2^31 - 1, or n < *n_min: a
 * component would get no sphere, or the box could not hold the largest),
 * RCP_EEMPTY, RCP_ERANGE (a component whose number distribution has no
 * finite total: Rosin-Rammler with uniformity <= 3; or diameters that are
 * not normal doubles or span more than RCPACK_DIAMETER_RATIO_MAX, as the
 * lowest quantiles of Rosin-Rammler with uniformity just above 3 do),
 * RCP_ENOMEM. */
int rcp_spheres(const rcp_dist *d, int64_t n, double *diameters, int64_t *counts, int64_t *warnings,
                int64_t *n_min);

/* Pack o->spheres spheres of d (rcp_spheres) in 3-D (o NULL: the
 * defaults). r->struct_size must be set. positions (3 N doubles: x, y, z of
 * each sphere in [0, L)) and radii (N final radii), in the units of the
 * diameters and in the order of rcp_spheres, may each be NULL. A run
 * stopped by a cap succeeds with r->stop saying so. Statuses: those of
 * rcp_spheres; RCP_ENULL (r); RCP_EINVAL (a struct_size too small, an
 * option out of its range, NaN included); RCP_ECANCELLED (the callback);
 * RCP_ENOTCONV (the random start could not place a sphere). */
int rcp_pack3d(const rcp_dist *d, const rcp_pack3d_options *o, rcp_pack3d_result *r, double *positions,
               double *radii);

/* k packings (k >= 1) of d with seeds o->seed, o->seed + 1, ..., on up to
 * threads threads (>= 1), each giving the bytes rcp_pack3d gives for its
 * seed. results: k structs, each with struct_size set (all the same);
 * positions: k * 3 N doubles (packing j at j * 3 N) or NULL; radii: k * N
 * or NULL. Statuses as rcp_pack3d (the first in seed order; nothing
 * written unless RCP_SUCCESS); RCP_EINVAL also for k < 1 or threads < 1. */
int rcp_pack3d_many(const rcp_dist *d, const rcp_pack3d_options *o, int k, int threads,
                    rcp_pack3d_result *results, double *positions, double *radii);

#ifdef __cplusplus
}
#endif

#endif /* RCPACK_H */
