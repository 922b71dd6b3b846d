/* Argument parsing of the rcpack command line, separate from main() so that
 * it can be unit-tested and fuzzed: cli_parse() only reads argv and fills a
 * struct (no I/O, no exit, no global state). */
#ifndef RCPACK_CLI_ARGS_H
#define RCPACK_CLI_ARGS_H

#include <stddef.h>
#include <stdint.h>

enum cli_action { CLI_PHI = 0, CLI_HELP, CLI_VERSION, CLI_OPTIMIZE, CLI_VISCOSITY };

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

struct cli_options {
    enum cli_action action;
    struct cli_component *components; /* malloc'd; free with cli_free */
    size_t n_components;
    int64_t n;                  /* number of rods, default CLI_DEFAULT_N */
    int json;
    const char *rods_path;      /* NULL if not given (points into argv) */
    const char *positions_path; /* NULL if not given (points into argv) */
    int have_n;                 /* -n was given */
    double tol;                 /* phi, viscosity: the tolerance of the N -> infinity limit (--tol, else
                                   CLI_DEFAULT_TOL unless -n is given alone); 0: phi at fixed N = n */
    double *lower, *upper;      /* optimize --lower/--upper: n_components values each, or NULL (malloc'd) */
    double *phis;               /* viscosity --phi LIST (malloc'd) */
    size_t n_phis;
    double phi_max;             /* viscosity --phi-max, in (0, 1]; 0 if not given (then: the components') */
    double intrinsic;           /* viscosity --intrinsic, >= 0; default 2.5 (spheres) */
    int quiet;                  /* warnings only into the result, not on stderr (batch jobs) */
};

/* optimize: rods per phi_RP evaluation without -n. */
#define CLI_DEFAULT_N 16000
/* phi and viscosity without -n: the N -> infinity limit to this tolerance,
 * with the library's automatic cap on N (n = RCPACK_N_AUTO). */
#define CLI_DEFAULT_TOL 1e-4
/* Most values a --phi list takes. */
#define CLI_MAX_PHIS 1000

/* Length of the message buffers given to cli_parse. */
#define CLI_ERROR_SIZE 256

/* Parses argv[1..argc-1]. On success returns 0 and fills *opt (free with
 * cli_free). On a bad argument returns 2 (the command line's exit status),
 * leaves *opt empty and writes a one-line message naming the argument to
 * err (at most CLI_ERROR_SIZE bytes, no trailing newline). Values are range
 * checked as the library would (d43 > 0, sigma >= 0, volume >= 0, all
 * finite, 1 <= n <= RCPACK_MAX_RODS); the library's supported-range limits
 * (RCP_ERANGE) are left to the library. */
int cli_parse(int argc, char *const argv[], struct cli_options *opt, char err[CLI_ERROR_SIZE]);

void cli_free(struct cli_options *opt);

/* A finite decimal number spanning all of [s, s + len) (no hex, no spaces,
 * no inf or nan): 1 with *out set, else 0. */
int cli_parse_number(const char *s, size_t len, double *out);

/* A number of rods for option opt (-n): a whole number from 1 to
 * RCPACK_MAX_RODS. 1 with *out set, else 0 with a message naming opt. */
int cli_parse_n(const char *opt, const char *value, int64_t *out, char err[CLI_ERROR_SIZE]);

/* A psd format or unit name (auto, classes, ...; nm, um, mm, phi, none): its
 * RCP_PSD_* or RCP_UNIT_* value, or -1. */
int cli_psd_name_value(const char *value, int is_format);

/* The units --psd-unit and a batch job's "unit" take, for messages, into
 * buf: "nm, um, mm, phi or none" (the names the library knows). */
#define CLI_UNIT_NAMES_SIZE 96
void cli_psd_unit_names(char buf[CLI_UNIT_NAMES_SIZE]);

/* A value column as --psd-column takes it (and a batch job's "column"
 * string): only decimal digits, an index from 1 (*index set, *is_name 0);
 * anything else, a column's header as written (*is_name 1). 0 for an empty
 * value, index 0 or one too large, with a message naming opt in err. */
int cli_psd_column_value(const char *opt, const char *value, int *index, int *is_name, char err[CLI_ERROR_SIZE]);

/* A decimal mark name: "point" '.', "comma" ','; else 0. */
int cli_psd_decimal_value(const char *value);

/* A malloc'd copy of s (NULL if out of memory). */
char *cli_strdup(const char *s);

/* The usage text, in parts (NULL-terminated): print them one after another. */
extern const char *const cli_usage[];

#endif
