/* SPDX-License-Identifier: MIT */
/* The rcpack command line's arguments, apart from main() so that they can be
 * unit-tested and fuzzed: cli_parse() only reads argv and fills a struct (no
 * I/O, no exit, no global state). One command table (cli_args.c: a verb a
 * row, with the options it takes and the checks made once all are read) and
 * one table of options (each with the function that takes its value), for
 * every verb, rcpack batch included. The values themselves (numbers, N, psd
 * formats and units, value columns) are read by cli_values.h, which batch
 * jobs use too. */
#ifndef RCPACK_CLI_ARGS_H
#define RCPACK_CLI_ARGS_H

#include <stddef.h>
#include <stdint.h>

#include "cli_text.h"

/* What to do: a verb of the command table, or print the usage or version. */
enum cli_action {
    CLI_PHI = 0,
    CLI_HELP,
    CLI_VERSION,
    CLI_OPTIMIZE,
    CLI_VISCOSITY,
    CLI_BATCH,
    CLI_PACK3D,
    CLI_N_ACTIONS
};

/* Whose words a message is in: the command line's options (--psd-format
 * lower-edges, -n) or a batch job's fields ("format": "lower-edges", n). */
enum cli_words { CLI_WORDS_COMMAND_LINE = 0, CLI_WORDS_BATCH = 1 };

/* The tables rcpack batch reads and writes. */
enum { CLI_FORMAT_UNSET = -1, CLI_FORMAT_JSONL = 0, CLI_FORMAT_CSV = 1 };

struct cli_component {
    double d43, sigma, volume; /* --mono D,V is {D, 0, V}; optimize: --mono D is {D, 0, 0} */
    int mono;                  /* given as --mono (or made by --range) */
    int from_range;            /* made by optimize --range (text: its value) */
    const char *text;          /* the option's value, for messages (points into argv) */
    const char *psd_path;      /* --psd FILE[,VOLUME]: the file (malloc'd copy; volume 1 if not given); else NULL */
    int psd_format, psd_unit;  /* --psd: RCP_PSD_* and RCP_UNIT_* from the --psd-format/--psd-unit before it */
    int psd_column;            /* --psd: the value column from the --psd-column INDEX before it (1-based); 0: none */
    char *psd_column_name;     /* --psd: the value column from the --psd-column NAME before it (malloc'd); or NULL */
    int psd_decimal;           /* --psd: '.' or ',' from the --psd-decimal before it; 0: decided by the file */
    int psd_each;              /* a batch job's psd component with "columns": "each" (expanded before running) */
    int psd_split;             /* --psd: a ",VOLUME" was split off the value */
    int batch_index;           /* a batch job's component: 1 + its index in "components"; 0: the command line */
};

/* rcpack batch's own options (the jobs' default n and tol are the options'). */
struct cli_batch_options {
    const char *input;         /* INPUT, "-": stdin (points into argv) */
    const char *output;        /* -o OUTPUT (points into argv); NULL: stdout ("-o -" or none) */
    int output_format;         /* --output-format: CLI_FORMAT_*, CLI_FORMAT_UNSET if not given */
    int input_format;          /* --input-format: likewise */
    int threads;               /* -j; 0: not given */
    int resume, overwrite;     /* --resume, --overwrite */
    int progress;              /* 0: --no-progress */
    char *psd_dir;             /* --psd-dir, else INPUT's directory (malloc'd); NULL: paths as given */
};

/* rcpack pack3d's own options (and a batch pack3d job's fields). Zero
 * phi_init and growth_rate: the library's defaults (rcp_pack3d_defaults). */
struct cli_pack3d_options {
    int64_t spheres;           /* --spheres N, 2 .. CLI_MAX_SPHERES; default RCPACK_PACK3D_SPHERES_DEFAULT */
    int packings;              /* --packings K, 1 .. CLI_MAX_PACKINGS; default CLI_DEFAULT_PACKINGS */
    uint64_t seed;             /* --seed S (seeds S .. S + K - 1, no wrap-around); default 1 */
    double phi_init;           /* --phi-init, in (0, RCPACK_PACK3D_PHI_INIT_MAX]; 0: the default */
    double growth_rate;        /* --growth-rate, > 0 and finite; 0: the default */
    int threads;               /* -j; 0: not given (every core, as rcpack batch) */
    const char *config_path;   /* --config FILE (points into argv), holding {seed} if packings > 1; or NULL */
    const char *picture_path;  /* --picture FILE.png (points into argv); or NULL */
};

struct cli_options {
    enum cli_action action;
    const char *const *usage;   /* CLI_HELP: the text to print, in parts (NULL-terminated) */
    enum cli_words words;       /* the command line's, or CLI_WORDS_BATCH for a batch job */
    struct cli_component *components; /* malloc'd; free with cli_free */
    size_t n_components;
    int64_t n;                  /* number of rods, default CLI_DEFAULT_N */
    int json;
    const char *rods_path;      /* NULL if not given (points into argv) */
    const char *positions_path; /* NULL if not given (points into argv) */
    int have_n;                 /* -n was given */
    int have_tol;               /* --tol was given */
    double tol;                 /* phi, viscosity, batch: the tolerance of the N -> infinity limit (--tol,
                                   else CLI_DEFAULT_TOL unless -n is given alone); 0: phi at fixed N = n */
    double *lower, *upper;      /* optimize --lower/--upper: n_components values each, or NULL (malloc'd) */
    double *phis;               /* viscosity --phi LIST (malloc'd) */
    size_t n_phis;
    double phi_max;             /* viscosity --phi-max, in (0, 1]; 0 if not given (then: the components') */
    double intrinsic;           /* viscosity --intrinsic, >= 0; default 2.5 (spheres) */
    int quiet;                  /* warnings only into the result, not on stderr (batch jobs) */
    struct cli_batch_options batch; /* CLI_BATCH */
    struct cli_pack3d_options pack3d; /* CLI_PACK3D, and a batch pack3d job */
};

/* optimize: rods per phi_RP evaluation without -n. */
#define CLI_DEFAULT_N 16000
/* phi, viscosity and batch without -n: the N -> infinity limit to this
 * tolerance, with the library's automatic cap on N (n = RCPACK_N_AUTO). */
#define CLI_DEFAULT_TOL 1e-4
/* Most values a --phi list takes. */
#define CLI_MAX_PHIS 1000
/* Most threads rcpack batch -j and rcpack pack3d -j take. */
#define CLI_MAX_THREADS 4096
/* rcpack pack3d: packings without --packings; the most --spheres (below
 * 2^31, as rcp_spheres takes) and --packings take. */
#define CLI_DEFAULT_PACKINGS 3
#define CLI_MAX_SPHERES 2147483647LL
#define CLI_MAX_PACKINGS 100000
/* The placeholder of --config FILE that each packing's seed replaces. */
#define CLI_SEED_PLACEHOLDER "{seed}"

/* Parses argv[1..argc-1] (argv[1] the verb). On success returns 0 and fills
 * *opt (free with cli_free). On a bad argument returns 2 (the command
 * line's exit status), leaves *opt empty and adds to err a one-line message
 * naming the argument (no trailing newline; err: CLI_TEXT_INIT, freed by
 * the caller). Values are range checked as the library would (d43 > 0,
 * sigma >= 0, volume >= 0, all finite, 1 <= n <= RCPACK_MAX_RODS); the
 * library's supported-range limits (RCP_ERANGE) are left to the library. */
int cli_parse(int argc, char *const argv[], struct cli_options *opt, struct cli_text *err);

/* Frees what cli_parse (or a batch job) allocated; *opt is then empty. */
void cli_free(struct cli_options *opt);

/* The usage texts, in parts (NULL-terminated): print one after another. */
extern const char *const cli_usage[];
extern const char *const cli_batch_usage[];

#endif
