/* SPDX-License-Identifier: MIT */
/* A distribution from the parsed components, and the words that name a
 * component in messages (see cli_common.h). */
#define _POSIX_C_SOURCE 200809L

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli_common.h"
#include "cli_values.h"

int exit_status_of(int s) {
    return s == RCP_ERANGE || s == RCP_EINVAL || s == RCP_EEMPTY || s == RCP_EN_RANGE ? EXIT_USAGE : EXIT_FAILED;
}

/* The option a component came from. */
static const char *component_option(const struct cli_component *c) {
    return c->psd_path ? "--psd" : c->from_range ? "--range" : c->mono ? "--mono" : "--lognormal";
}

void cli_text_add_component(struct cli_text *t, const struct cli_component *c) {
    if (c->batch_index > 0)
        cli_text_add(t, "components[%d] (%s)", c->batch_index - 1,
                     c->psd_path ? "psd" : c->mono ? "mono" : "lognormal");
    else
        cli_text_add(t, "%s '%s'", component_option(c), cli_shown(c->psd_path ? c->psd_path : c->text).s);
}

void cli_psd_options(const struct cli_component *c, rcp_psd_options *po) {
    memset(po, 0, sizeof *po);
    po->struct_size = sizeof *po;
    po->format = c->psd_format;
    po->unit = c->psd_unit;
    po->column = c->psd_column;
    po->decimal_mark = c->psd_decimal;
    po->column_name = c->psd_column_name;
}

/* --psd 'x,2' where a file 'x,2' exists: which is meant? */
static int volume_or_file_name(const struct cli_component *c, struct cli_text *msg) {
    if (!c->psd_split || access(c->text, F_OK) != 0) return 0;
    const struct cli_shown whole = cli_shown(c->text);
    cli_text_add(msg, "--psd '%s': is the file '%s' (write '%s,1'), or '%s' with VOLUME %.40s?", whole.s, whole.s,
                 whole.s, cli_shown(c->psd_path).s, strrchr(c->text, ',') + 1);
    return 1;
}

/* A psd component, read and added by the library's reader. 0, or the exit
 * status with a message naming the component and the reader's reason. */
static int add_psd(rcp_dist *d, const struct cli_options *opt, const struct cli_component *c, rcp_psd_info *info,
                   struct cli_text *msg) {
    if (volume_or_file_name(c, msg)) return EXIT_USAGE;
    memset(info, 0, sizeof *info);
    info->struct_size = sizeof *info;
    rcp_psd_options po;
    cli_psd_options(c, &po);
    const int s = rcp_dist_add_psd_file_opt(d, c->psd_path, &po, c->volume, info);
    if (s == RCP_SUCCESS) return 0;
    if (c->batch_index > 0) cli_text_add_component(msg, c);
    else cli_text_add(msg, "--psd");
    cli_text_add(msg, " '%s': ", cli_shown(c->psd_path).s);
    cli_text_add_psd_refusal(msg, info, opt->words);
    return s == RCP_ENOMEM ? EXIT_FAILED : EXIT_USAGE;
}

/* A lognormal or mono component. */
static int add_lognormal(rcp_dist *d, const struct cli_component *c, struct cli_text *msg) {
    const int s = rcp_dist_add_lognormal(d, c->d43, c->sigma, c->volume);
    if (s == RCP_SUCCESS) return 0;
    cli_text_add_component(msg, c);
    cli_text_add(msg, ": %s", rcp_strerror(s));
    if (s == RCP_ERANGE) cli_text_add_supported_range(msg);
    return exit_status_of(s);
}

/* A psd file in stated units mixed with one whose unit is unknown: the
 * numbers of the second could be in any unit (known only once both are
 * read). */
static int units_mix(const struct cli_options *opt, int known, int unknown, struct cli_text *msg) {
    const struct cli_component *u = &opt->components[unknown], *k = &opt->components[known];
    if (opt->words == CLI_WORDS_BATCH)
        cli_text_add(msg,
                     "components[%d] (psd '%s') names no unit, but components[%d] (psd '%s') does: give the unit of "
                     "the first with its \"unit\" field",
                     unknown, cli_shown(u->psd_path).s, known, cli_shown(k->psd_path).s);
    else
        cli_text_add(msg,
                     "--psd '%s' names no unit, but --psd '%s' does: give the unit of the first with --psd-unit UNIT "
                     "before it",
                     cli_shown(u->psd_path).s, cli_shown(k->psd_path).s);
    return EXIT_USAGE;
}

/* Every component into d; the indices of a psd file with a unit and of one without. */
static int add_components(rcp_dist *d, const struct cli_options *opt, rcp_psd_info *infos, int *known, int *unknown,
                          struct cli_text *msg) {
    for (size_t i = 0; i < opt->n_components; ++i) {
        const struct cli_component *c = &opt->components[i];
        if (!c->psd_path) {
            const int status = add_lognormal(d, c, msg);
            if (status != 0) return status;
            continue;
        }
        rcp_psd_info scratch;
        rcp_psd_info *info = infos ? &infos[i] : &scratch;
        const int status = add_psd(d, opt, c, info, msg);
        if (status != 0) return status;
        *(info->unit == RCP_UNIT_NONE ? unknown : known) = (int)i;
    }
    return 0;
}

int build_distribution(const struct cli_options *opt, rcp_dist **out, rcp_psd_info *infos, struct cli_text *msg) {
    rcp_dist *d = NULL;
    const int s = rcp_dist_create(&d);
    if (s != RCP_SUCCESS) {
        cli_text_add(msg, "%s", rcp_strerror(s));
        return EXIT_FAILED;
    }
    int known = -1, unknown = -1;
    int status = add_components(d, opt, infos, &known, &unknown, msg);
    if (status == 0 && known >= 0 && unknown >= 0) status = units_mix(opt, known, unknown, msg);
    if (status != 0) {
        rcp_dist_destroy(d);
        return status;
    }
    *out = d;
    return 0;
}

int build_distribution_read(const struct cli_options *opt, rcp_dist **out, rcp_psd_info **infos,
                            struct cli_text *msg) {
    *infos = calloc(opt->n_components ? opt->n_components : 1, sizeof **infos);
    if (!*infos) {
        cli_text_add(msg, "out of memory");
        return EXIT_FAILED;
    }
    return build_distribution(opt, out, *infos, msg);
}
