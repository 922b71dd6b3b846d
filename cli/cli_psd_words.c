/* SPDX-License-Identifier: MIT */
/* The reader's refusals in the words of each front end (see
 * cli_text_add_psd_refusal in cli_values.h). The library says which option
 * would decide (rcp_psd_info.decide_by) and with which values
 * (decide_values); how a user gives that option is the front end's:
 *
 *   the command line   --psd-format lower-edges or --psd-format upper-edges
 *   a batch job        "format": "lower-edges" or "format": "upper-edges"
 *
 * One value: that one; two: "A or B"; more: the option with a placeholder
 * and the values listed ("--psd-format KIND (classes, ... or sample)"). */
#define _POSIX_C_SOURCE 200809L /* strnlen */
#include <string.h>

#include "cli_values.h"
#include "rcpack.h"

/* How a front end writes an option and its values. */
struct spelling {
    const char *option; /* before the value: "--psd-format " or "\"format\": " */
    const char *quote;  /* around a value: "" or "\"" */
    const char *placeholder; /* for any of several values: "KIND" */
};

/* The option of decide_by in the words of a front end (NULL: none). */
static const struct spelling *spelling_of(int decide_by, enum cli_words words) {
    static const struct spelling command_line[] = {
        {NULL, NULL, NULL},
        {"--psd-format ", "", "KIND"},
        {"--psd-unit ", "", "UNIT"},
        {"--psd-column ", "", "NAME or INDEX"},
        {"--psd-decimal ", "", "MARK"},
    };
    static const struct spelling batch[] = {
        {NULL, NULL, NULL},
        {"\"format\": ", "\"", "KIND"},
        {"\"unit\": ", "\"", "UNIT"},
        {"\"column\": ", "\"", "NAME or INDEX"},
        {"\"decimal\": ", "\"", "MARK"},
    };
    if (decide_by <= RCP_PSD_DECIDE_NONE || decide_by > RCP_PSD_DECIDE_DECIMAL) return NULL;
    return words == CLI_WORDS_BATCH ? &batch[decide_by] : &command_line[decide_by];
}

/* The name of a value of decide_by: "lower-edges", "um", "comma"; NULL if unknown. */
static const char *value_name(int decide_by, int value) {
    switch (decide_by) {
        case RCP_PSD_DECIDE_FORMAT: return rcp_psd_kind_name(value);
        case RCP_PSD_DECIDE_UNIT: return rcp_unit_name(value);
        case RCP_PSD_DECIDE_DECIMAL: return cli_psd_decimal_name(value);
        default: return NULL;
    }
}

/* 1 if the library said which option decides, and every value it named has a name. */
static int decision_known(const rcp_psd_info *info, size_t len) {
    if (info->struct_size < RCPACK_PSD_INFO_SIZE_V3 || !spelling_of(info->decide_by, CLI_WORDS_COMMAND_LINE))
        return 0;
    if (info->message_base < 0 || (size_t)info->message_base > len) return 0;
    if (info->n_decide_values < 0 || info->n_decide_values > 8) return 0;
    for (int i = 0; i < info->n_decide_values; ++i)
        if (!value_name(info->decide_by, info->decide_values[i])) return 0;
    return 1;
}

/* "--psd-format A", "--psd-format A or --psd-format B", or "--psd-format
 * KIND (A, B, ... or Z)"; a column: "--psd-column NAME or INDEX". */
static void add_decision(struct cli_text *t, const rcp_psd_info *info, enum cli_words words) {
    const struct spelling *s = spelling_of(info->decide_by, words);
    const int n = info->n_decide_values;
    if (n == 0 || n > 2) {
        cli_text_add(t, "%s%s", s->option, s->placeholder);
        for (int i = 0; i < n; ++i)
            cli_text_add(t, "%s%s", i == 0 ? " (" : i + 1 == n ? " or " : ", ",
                         value_name(info->decide_by, info->decide_values[i]));
        if (n > 0) cli_text_add(t, ")");
        return;
    }
    for (int i = 0; i < n; ++i)
        cli_text_add(t, "%s%s%s%s%s", i ? " or " : "", s->option, s->quote,
                     value_name(info->decide_by, info->decide_values[i]), s->quote);
}

void cli_text_add_psd_refusal(struct cli_text *t, const rcp_psd_info *info, enum cli_words words) {
    const size_t len = strnlen(info->message, sizeof info->message);
    if (!decision_known(info, len)) {
        cli_text_add_bytes(t, info->message, len);
        return;
    }
    cli_text_add_bytes(t, info->message, (size_t)info->message_base);
    cli_text_add(t, " with ");
    add_decision(t, info, words);
}
