/* SPDX-License-Identifier: MIT */
/* The rcpack command line's arguments (see cli_args.h): the command table,
 * the option table, and the one loop that reads argv by them, for every
 * verb. What an option's value means is its take function's
 * (cli_options.c; batch's cli_batch_args.c). */
#include "cli_args.h"

#include <stdlib.h>
#include <string.h>

#include "cli_parse.h"
#include "rcpack.h"

/* ---- the command table ---- */

/* A verb: what cli_parse reads for it. The commands that run each verb
 * are bound to its action in main.c (cmd_NAME.c). */
struct cli_verb {
    const char *name;
    enum cli_action action;
    const char *const *usage; /* its --help */
    const char *prefix;       /* before each message ("batch: ") */
    const char *hint;         /* after a message about an unknown argument */
    int hint_always;          /* 1: after every message */
    cli_take *positional;     /* takes a bare argument (batch's INPUT); NULL: none is taken */
    cli_check *check;         /* once every option is read */
};

/* In this order in messages ("phi, pack3d, optimize, viscosity or batch"). */
static const struct cli_verb verbs[] = {
    {"phi", CLI_PHI, cli_usage, "", " (try 'rcpack --help')", 0, NULL, cli_check_phi},
    {"pack3d", CLI_PACK3D, cli_usage, "", " (try 'rcpack --help')", 0, NULL, cli_check_pack3d},
    {"optimize", CLI_OPTIMIZE, cli_usage, "", " (try 'rcpack --help')", 0, NULL, cli_check_optimize},
    {"viscosity", CLI_VISCOSITY, cli_usage, "", " (try 'rcpack --help')", 0, NULL, cli_check_viscosity},
    {"batch", CLI_BATCH, cli_batch_usage, "batch: ", " (try 'rcpack batch --help')", 1, cli_take_input,
     cli_check_batch},
};
#define N_VERBS (sizeof verbs / sizeof verbs[0])

/* ---- the option table ---- */

enum {
    PHI = 1 << CLI_PHI,
    OPTIMIZE = 1 << CLI_OPTIMIZE,
    VISCOSITY = 1 << CLI_VISCOSITY,
    BATCH = 1 << CLI_BATCH,
    PACK3D = 1 << CLI_PACK3D,
    COMPONENTS = PHI | OPTIMIZE | VISCOSITY | PACK3D,
    PSD = PHI | VISCOSITY | PACK3D,
    ALL = COMPONENTS | BATCH
};

struct cli_option {
    const char *name, *alias; /* "-o", "--output"; alias NULL if none */
    int takes_value;
    unsigned verbs;           /* bits 1 << action of the verbs that take it */
    const char *twice;        /* given twice is a bad argument, with this after "given twice"; NULL: the last counts */
    cli_take *take;
};

static const struct cli_option options[] = {
    {"--lognormal", NULL, 1, COMPONENTS, NULL, cli_take_component},
    {"--mono", NULL, 1, COMPONENTS, NULL, cli_take_component},
    {"--psd", NULL, 1, PSD, NULL, cli_take_psd},
    {"--psd-format", NULL, 1, PSD, NULL, cli_take_psd_format},
    {"--psd-unit", NULL, 1, PSD, NULL, cli_take_psd_unit},
    {"--psd-column", NULL, 1, PSD, NULL, cli_take_psd_column},
    {"--psd-decimal", NULL, 1, PSD, NULL, cli_take_psd_decimal},
    {"-n", NULL, 1, PHI | OPTIMIZE | VISCOSITY | BATCH, "", cli_take_n},
    {"--tol", NULL, 1, PHI | VISCOSITY | BATCH, "", cli_take_tol},
    {"--rods", NULL, 1, PHI, "", cli_take_output_file},
    {"--positions", NULL, 1, PHI, "", cli_take_output_file},
    {"--range", NULL, 1, OPTIMIZE, NULL, cli_take_range},
    {"--lower", NULL, 1, OPTIMIZE, "", cli_take_bounds},
    {"--upper", NULL, 1, OPTIMIZE, "", cli_take_bounds},
    {"--phi", NULL, 1, VISCOSITY, " (give a list: --phi 0.3,0.4,0.5)", cli_take_phis},
    {"--phi-max", NULL, 1, VISCOSITY, "", cli_take_phi_max},
    {"--intrinsic", NULL, 1, VISCOSITY, "", cli_take_intrinsic},
    {"--json", NULL, 0, COMPONENTS, NULL, cli_take_json},
    {"-o", "--output", 1, BATCH, "", cli_take_output},
    {"--output-format", NULL, 1, BATCH, NULL, cli_take_table_format},
    {"--input-format", NULL, 1, BATCH, NULL, cli_take_table_format},
    {"-j", "--threads", 1, BATCH | PACK3D, NULL, cli_take_threads},
    {"--resume", NULL, 0, BATCH, NULL, cli_take_resume},
    {"--overwrite", NULL, 0, BATCH, NULL, cli_take_overwrite},
    {"--no-progress", NULL, 0, BATCH, NULL, cli_take_no_progress},
    {"--psd-dir", NULL, 1, BATCH, NULL, cli_take_psd_dir},
    {"--spheres", NULL, 1, PACK3D, "", cli_take_spheres},
    {"--packings", NULL, 1, PACK3D, "", cli_take_packings},
    {"--seed", NULL, 1, PACK3D, "", cli_take_seed},
    {"--phi-init", NULL, 1, PACK3D, "", cli_take_phi_init},
    {"--growth-rate", NULL, 1, PACK3D, "", cli_take_growth_rate},
    {"--config", NULL, 1, PACK3D, "", cli_take_pack3d_file},
    {"--picture", NULL, 1, PACK3D, "", cli_take_pack3d_file},
    {"--help", "-h", 0, ALL, NULL, cli_take_help},
};
#define N_OPTIONS (sizeof options / sizeof options[0])

/* The option named name[0..len), or NULL. */
static const struct cli_option *find_option(const char *name, size_t len) {
    for (size_t i = 0; i < N_OPTIONS; ++i) {
        const char *a = options[i].alias;
        if ((strlen(options[i].name) == len && !strncmp(options[i].name, name, len)) ||
            (a && strlen(a) == len && !strncmp(a, name, len)))
            return &options[i];
    }
    return NULL;
}

/* ---- reading argv ---- */

/* One argument split into an option and its value: "--opt=VALUE", a short
 * option with its value joined ("-n1e6", "-j=2"), or the option alone
 * (value NULL: the next argument, if it takes one). */
struct split {
    const struct cli_option *option; /* NULL: no such option */
    const char *name;                /* the option as given (a copy if split) */
    size_t name_len;
    const char *value;
};

static struct split split_argument(const char *arg) {
    struct split s = {NULL, arg, strlen(arg), NULL};
    const char *eq = !strncmp(arg, "--", 2) ? strchr(arg, '=') : NULL;
    if (eq) {
        s.name_len = (size_t)(eq - arg);
        s.value = eq + 1;
    } else if (arg[0] == '-' && arg[1] && arg[1] != '-' && arg[2]) { /* -nVALUE, -n=VALUE */
        const struct cli_option *o = find_option(arg, 2);
        if (o && o->takes_value) {
            s.name_len = 2;
            s.value = arg + 2 + (arg[2] == '=');
        }
    }
    s.option = find_option(arg, s.name_len);
    return s;
}

struct scan {
    struct cli_parse *p;
    int argc;
    char *const *argv;
    int i;
    int given[N_OPTIONS];
    int unknown; /* the message is about an argument that is not one (the hint follows) */
};

/* The option at s->argv[s->i] (its value taken from the next argument if
 * it needs one): its take function's answer. */
static int take_option(struct scan *s, const char *arg, struct cli_text *err) {
    const struct cli_verb *verb = s->p->verb;
    struct split a = split_argument(arg);
    char *name = malloc(a.name_len + 1);
    if (!name) {
        cli_text_add(err, "out of memory");
        return CLI_TAKE_BAD;
    }
    memcpy(name, arg, a.name_len);
    name[a.name_len] = '\0';
    int r = CLI_TAKE_BAD;
    const struct cli_option *o = a.option;
    if (!o) {
        s->unknown = 1;
        cli_text_add(err, "unknown option '%s'", cli_quote(arg).s);
    } else if (!(o->verbs & (1u << verb->action))) {
        s->unknown = 1;
        cli_text_add(err, "%s is not an option of '%s'", name, verb->name);
    } else if (!o->takes_value && a.value) {
        cli_text_add(err, "%s takes no value (got '%s')", name, cli_quote(a.value).s);
    } else if (o->takes_value && !a.value && (s->i + 1 >= s->argc || !s->argv[s->i + 1])) {
        cli_text_add(err, "%s: missing value", name);
    } else if (o->twice && s->given[o - options]) {
        cli_text_add(err, "%s given twice%s", name, o->twice);
    } else {
        const char *value = o->takes_value && !a.value ? s->argv[++s->i] : a.value;
        s->given[o - options] = 1;
        r = o->take(s->p, name, value, err);
    }
    free(name);
    return r;
}

/* Every argument after the verb, in order. */
static int scan_arguments(struct scan *s, struct cli_text *err) {
    for (s->i = 2; s->i < s->argc && s->argv[s->i]; ++s->i) {
        const char *arg = s->argv[s->i];
        int r;
        if (arg[0] == '-' && arg[1]) {
            r = take_option(s, arg, err);
        } else if (s->p->verb->positional) {
            r = s->p->verb->positional(s->p, NULL, arg, err);
        } else {
            s->unknown = 1;
            cli_text_add(err, "unexpected argument '%s'", cli_quote(arg).s);
            r = CLI_TAKE_BAD;
        }
        if (r != CLI_TAKE_OK) return r;
    }
    return CLI_TAKE_OK;
}

static void clear(struct cli_options *opt) {
    memset(opt, 0, sizeof *opt);
    opt->n = CLI_DEFAULT_N;
    opt->intrinsic = 2.5;
    opt->batch.output_format = opt->batch.input_format = CLI_FORMAT_UNSET;
    opt->batch.progress = 1;
    opt->pack3d.spheres = RCPACK_PACK3D_SPHERES_DEFAULT;
    opt->pack3d.packings = CLI_DEFAULT_PACKINGS;
    opt->pack3d.seed = 1;
}

/* "phi, pack3d, optimize, viscosity or batch" */
static void add_verb_names(struct cli_text *t) {
    for (size_t i = 0; i < N_VERBS; ++i)
        cli_text_add(t, "%s%s", i == 0 ? "" : i + 1 == N_VERBS ? " or " : ", ", verbs[i].name);
}

/* The verb of argv[1], or NULL after a message (or with opt's action set
 * to CLI_HELP or CLI_VERSION). */
static const struct cli_verb *find_verb(int argc, char *const argv[], struct cli_options *opt, struct cli_text *err) {
    if (argc < 2 || !argv[1]) {
        cli_text_add(err, "missing command (try 'rcpack --help')");
        return NULL;
    }
    const char *name = argv[1];
    for (size_t i = 0; i < N_VERBS; ++i)
        if (!strcmp(name, verbs[i].name)) return &verbs[i];
    if (!strcmp(name, "--help") || !strcmp(name, "-h") || !strcmp(name, "help")) {
        opt->action = CLI_HELP;
        opt->usage = cli_usage;
    } else if (!strcmp(name, "--version")) {
        opt->action = CLI_VERSION;
    } else if (name[0] == '-') {
        cli_text_add(err, "'%s': expected a command first: ", cli_quote(name).s);
        add_verb_names(err);
        cli_text_add(err, " (try 'rcpack --help')");
    } else {
        cli_text_add(err, "unknown command '%s' (expected ", cli_quote(name).s);
        add_verb_names(err);
        cli_text_add(err, "; try 'rcpack --help')");
    }
    return NULL;
}

/* The verb's options, then its checks; the message of a bad one, with the
 * verb's prefix and hint, into err. */
static int parse_verb(const struct cli_verb *verb, int argc, char *const argv[], struct cli_options *opt,
                      struct cli_text *err) {
    struct cli_parse p;
    memset(&p, 0, sizeof p);
    p.opt = opt;
    p.verb = verb;
    opt->action = verb->action;
    struct scan s = {&p, argc, argv, 0, {0}, 0};
    struct cli_text why = CLI_TEXT_INIT;
    int r = scan_arguments(&s, &why);
    if (r == CLI_TAKE_STOP) { /* --help: the usage text, whatever else was given */
        cli_free(opt);
        clear(opt);
        opt->action = CLI_HELP;
        opt->usage = verb->usage;
        cli_text_free(&why);
        return 0;
    }
    if (r == CLI_TAKE_OK && !verb->check(&p, &why)) r = CLI_TAKE_BAD;
    if (r != CLI_TAKE_OK)
        cli_text_add(err, "%s%s%s", verb->prefix, cli_text_str(&why), verb->hint_always || s.unknown ? verb->hint : "");
    cli_text_free(&why);
    return r == CLI_TAKE_OK ? 0 : 2;
}

int cli_parse(int argc, char *const argv[], struct cli_options *opt, struct cli_text *err) {
    clear(opt);
    const struct cli_verb *verb = find_verb(argc, argv, opt, err);
    if (!verb) return opt->action == CLI_HELP || opt->action == CLI_VERSION ? 0 : 2;
    if (parse_verb(verb, argc, argv, opt, err) == 0) return 0;
    cli_free(opt);
    clear(opt);
    return 2;
}

void cli_free(struct cli_options *opt) {
    for (size_t i = 0; i < opt->n_components; ++i) {
        free((char *)opt->components[i].psd_path);
        free(opt->components[i].psd_column_name);
    }
    free(opt->components);
    free(opt->lower);
    free(opt->upper);
    free(opt->phis);
    free(opt->batch.psd_dir);
    memset(opt, 0, sizeof *opt);
}
