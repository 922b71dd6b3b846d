/* SPDX-License-Identifier: MIT */
/* Values of the command line and of batch jobs, read and checked one way
 * (cli_values.c, no I/O): numbers, numbers of rods, lists, the psd formats,
 * units, value columns and decimal marks, a component's ranges, and the
 * names and limits that messages list, built from include/rcpack.h. Each
 * reader returns 1 with its result, or 0 with a message naming `opt` (the
 * option or field) added to err. */
#ifndef RCPACK_CLI_VALUES_H
#define RCPACK_CLI_VALUES_H

#include <stddef.h>
#include <stdint.h>

#include "cli_args.h"
#include "cli_text.h"
#include "rcpack.h"

/* A finite decimal number spanning all of [s, s + len) (no hex, no spaces,
 * no inf or nan): 1 with *out set, else 0 (no message). */
int cli_parse_number(const char *s, size_t len, double *out);

/* One finite number. */
int cli_parse_one(const char *opt, const char *value, double *out, struct cli_text *err);

/* A number of rods (-n): a whole number from 1 to RCPACK_MAX_RODS. */
int cli_parse_n(const char *opt, const char *value, int64_t *out, struct cli_text *err);

/* A tolerance (--tol): a finite number > 0. */
int cli_parse_tol(const char *opt, const char *value, double *out, struct cli_text *err);

/* "x1,x2,..." (at most max finite numbers) into a malloc'd array. */
int cli_parse_list(const char *opt, const char *value, size_t max, double **out, size_t *count,
                   struct cli_text *err);

/* A psd format or unit name (auto, classes, ...; nm, um, mm, phi, none):
 * its RCP_PSD_* or RCP_UNIT_* value, or -1. */
int cli_psd_name_value(const char *value, int is_format);

/* The names --psd-format and a batch job's "format" take, for messages:
 * "auto, classes, lower-edges, upper-edges, undersize, oversize or sample";
 * and those of --psd-unit and "unit": "nm, um, mm, phi or none" (the names
 * the library knows, rcp_psd_kind_name and rcp_unit_name). */
void cli_text_add_format_names(struct cli_text *t);
void cli_text_add_unit_names(struct cli_text *t);

/* A value column as --psd-column takes it (and a batch job's "column"
 * string): only decimal digits, an index from 1 (*index set, *is_name 0);
 * anything else, a column's header as written (*is_name 1). 0 for an
 * empty value, index 0 or one too large. */
int cli_psd_column_value(const char *opt, const char *value, int *index, int *is_name, struct cli_text *err);

/* A decimal mark name: "point" '.', "comma" ','; else 0. And back: '.'
 * "point", ',' "comma", else NULL. */
int cli_psd_decimal_value(const char *value);
const char *cli_psd_decimal_name(int mark);

/* The one check of a component's numbers, for every front end: which of
 * its values is out of range, if any (d43 > 0, sigma >= 0, volume >= 0;
 * a psd component has only its volume), and what it must be ("must be >
 * 0"). Each front end names the value its own way (D43, "d43", d43_2). */
enum cli_field { CLI_FIELD_NONE = 0, CLI_FIELD_D43, CLI_FIELD_SIGMA, CLI_FIELD_VOLUME };
enum cli_field cli_component_check(const struct cli_component *c);
const char *cli_field_rule(enum cli_field field);

/* The library's supported range (RCP_ERANGE), from the header's constants:
 * " (sigma <= 6, d43 ratios <= 1e12)". */
void cli_text_add_supported_range(struct cli_text *t);

/* The reader's refusal of a psd file (info->message) in the words of a
 * front end: where the library says which option would decide
 * (rcp_psd_info version 3: decide_by), its first message_base bytes and
 * " with " and the front end's own spelling of that option and its values
 * (the command line: "--psd-format lower-edges or --psd-format
 * upper-edges"; a batch job: "\"format\": \"lower-edges\" or \"format\":
 * \"upper-edges\""); else the message as it is. */
void cli_text_add_psd_refusal(struct cli_text *t, const rcp_psd_info *info, enum cli_words words);

/* A malloc'd copy of s (NULL if out of memory). */
char *cli_strdup(const char *s);

#endif
