/* SPDX-License-Identifier: MIT */
/* cli_parse() of the command line, driven directly: a table of cases (every
 * verb, rcpack batch included), then 200,000 random argument vectors built
 * from option names, numbers and garbage (a deterministic mini-fuzzer;
 * built with ASan and UBSan when the compiler has them). Every call must
 * return 0 with consistent options or 2 with a one-line message - never
 * crash, leak or overrun. Then the messages built from the header: the
 * reader's refusals in each front end's words, the supported range. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_args.h"
#include "cli_values.h"
#include "rcpack.h"

static int failures = 0;
#define CHECK(cond, ...)                                             \
    do {                                                             \
        if (!(cond)) {                                               \
            printf("FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond);   \
            printf(__VA_ARGS__);                                     \
            printf("\n");                                            \
            ++failures;                                              \
        }                                                            \
    } while (0)

/* Checks the contract of cli_parse for one call; returns its status. */
static int parse_checked(int argc, char **argv, struct cli_options *opt) {
    struct cli_text err = CLI_TEXT_INIT;
    const int rc = cli_parse(argc, argv, opt, &err);
    CHECK(rc == 0 || rc == 2, "rc %d", rc);
    if (rc == 2) {
        const char *msg = cli_text_str(&err);
        CHECK(strlen(msg) > 0 && strlen(msg) == err.len, "message length %zu", strlen(msg));
        CHECK(strchr(msg, '\n') == NULL, "newline in '%s'", msg);
        CHECK(opt->components == NULL && opt->n_components == 0 && !opt->batch.psd_dir, "options not cleared");
    } else {
        CHECK(cli_text_empty(&err), "a message on success: '%s'", cli_text_str(&err));
    }
    cli_text_free(&err);
    if (rc == 2) {
    } else if (opt->action == CLI_BATCH) {
        const struct cli_batch_options *b = &opt->batch;
        CHECK(b->input && !(b->resume && b->overwrite) && (!b->resume || b->output), "batch: input, output");
        CHECK(b->threads >= 0 && b->threads <= CLI_MAX_THREADS, "batch: threads %d", b->threads);
        CHECK(opt->n_components == 0 && !opt->rods_path, "batch: foreign options");
        CHECK((opt->tol > 0) == (!opt->have_n || opt->have_tol), "batch: limit or fixed N");
    } else if (opt->action == CLI_HELP) {
        CHECK(opt->usage && opt->usage[0], "help without a text");
    } else if (opt->action == CLI_OPTIMIZE) {
        CHECK(opt->n_components > 0 && opt->n_components <= RCPACK_OPT_MAX_COMPONENTS, "optimize: %zu components",
              opt->n_components);
        for (size_t i = 0; i < opt->n_components; ++i) {
            const struct cli_component *c = &opt->components[i];
            CHECK(c->d43 > 0 && isfinite(c->d43) && c->sigma >= 0 && isfinite(c->sigma) && !c->psd_path,
                  "optimize component %zu", i);
            if (opt->lower) CHECK(opt->lower[i] >= 0 && opt->lower[i] <= 1, "lower %zu", i);
            if (opt->upper) CHECK(opt->upper[i] >= 0 && opt->upper[i] <= 1, "upper %zu", i);
        }
        CHECK(opt->tol == 0 && !opt->rods_path && !opt->phis, "optimize: foreign options");
    } else if (opt->action == CLI_VISCOSITY) {
        CHECK(opt->phis && opt->n_phis >= 1 && opt->n_phis <= CLI_MAX_PHIS, "viscosity: phis");
        for (size_t i = 0; i < opt->n_phis; ++i) CHECK(opt->phis[i] >= 0 && opt->phis[i] < 1, "phi %zu", i);
        CHECK((opt->phi_max > 0) != (opt->n_components > 0), "viscosity: phi_max xor components");
        CHECK(opt->intrinsic >= 0 && isfinite(opt->intrinsic), "intrinsic");
    } else if (opt->action == CLI_PACK3D) {
        const struct cli_pack3d_options *p = &opt->pack3d;
        CHECK(opt->n_components > 0, "pack3d: no component");
        CHECK(p->spheres >= 2 && p->spheres <= CLI_MAX_SPHERES, "pack3d: spheres %lld", (long long)p->spheres);
        CHECK(p->packings >= 1 && p->packings <= CLI_MAX_PACKINGS, "pack3d: packings %d", p->packings);
        CHECK(p->seed <= UINT64_MAX - (uint64_t)(p->packings - 1), "pack3d: seeds wrap around");
        CHECK(p->phi_init == 0 || (p->phi_init > 0 && p->phi_init <= RCPACK_PACK3D_PHI_INIT_MAX), "pack3d: phi_init");
        CHECK(p->growth_rate == 0 || (p->growth_rate > 0 && isfinite(p->growth_rate)), "pack3d: growth_rate");
        CHECK(p->threads >= 0 && p->threads <= CLI_MAX_THREADS && opt->batch.threads == 0, "pack3d: threads");
        CHECK(!p->config_path || p->packings == 1 || strstr(p->config_path, CLI_SEED_PLACEHOLDER), "pack3d: {seed}");
        CHECK(opt->tol == 0 && !opt->rods_path && !opt->phis, "pack3d: foreign options");
    } else if (opt->action == CLI_PHI) {
        CHECK(opt->n_components > 0, "no component");
        CHECK(opt->tol == 0 || (opt->tol > 0 && isfinite(opt->tol) && !opt->rods_path && !opt->positions_path),
              "tol %g", opt->tol);
        /* The limit (tol > 0) unless -n alone was given; its cap: -n, or automatic. */
        CHECK((opt->tol > 0) == (!opt->have_n || opt->tol != 0), "limit or fixed N");
        CHECK(opt->have_n ? (opt->n >= 1 && opt->n <= RCPACK_MAX_RODS) : opt->n == RCPACK_N_AUTO, "n %lld",
              (long long)opt->n);
        for (size_t i = 0; i < opt->n_components; ++i) {
            const struct cli_component *c = &opt->components[i];
            if (c->psd_path) { /* --psd FILE[,VOLUME]: a copy of the path, a volume >= 0 */
                CHECK(c->psd_path != c->text && strlen(c->psd_path) > 0 && !strncmp(c->psd_path, c->text, strlen(c->psd_path)) &&
                          c->volume >= 0 && isfinite(c->volume) && !c->mono,
                      "psd component %zu", i);
                CHECK(c->psd_format >= 0 && c->psd_format <= RCP_PSD_SAMPLE && c->psd_unit >= 0 &&
                          c->psd_unit <= RCP_UNIT_PHI,
                      "psd format and unit %zu", i);
                /* a column by index (>= 1) or by name (not only digits, not empty), not both */
                CHECK(c->psd_column >= 0 && !(c->psd_column > 0 && c->psd_column_name) &&
                          (!c->psd_column_name ||
                           (c->psd_column_name[0] && c->psd_column_name[strspn(c->psd_column_name, "0123456789")])),
                      "psd column %zu", i);
                CHECK(c->psd_decimal == 0 || c->psd_decimal == '.' || c->psd_decimal == ',', "psd decimal %zu", i);
                continue;
            }
            CHECK(isfinite(c->d43) && c->d43 > 0 && isfinite(c->sigma) && c->sigma >= 0 && isfinite(c->volume) &&
                      c->volume >= 0,
                  "component %zu", i);
            CHECK(!c->mono || c->sigma == 0, "mono with sigma");
        }
    }
    return rc;
}

struct expected {
    const char *args[10];
    int rc;
    long long n;
    size_t components;
    const char *message_part;
};

static const struct expected table[] = {
    {{"phi", "--lognormal", "1.0,0.5,1", "--mono", "2.0,0.5", "-n", "64000"}, 0, 64000, 2, NULL},
    {{"phi", "--mono=2,0.5", "-n1e6"}, 0, 1000000, 1, NULL},
    {{"phi", "--mono", "2,0.5"}, 0, RCPACK_N_AUTO, 1, NULL}, /* the limit, automatic cap */
    {{"phi", "--mono", "2,0.5", "--tol", "1e-6", "-n", "5000"}, 0, 5000, 1, NULL},
    {{"phi", "--psd", "a.csv,2", "--psd", "b,c.csv"}, 0, RCPACK_N_AUTO, 2, NULL},
    {{"phi", "--psd-format", "lower-edges", "--psd", "a.csv"}, 0, RCPACK_N_AUTO, 1, NULL},
    {{"phi", "--psd", "a.csv", "--psd-unit", "mm"}, 2, 0, 0, "--psd-unit applies to the --psd files after it"},
    {{"phi", "--psd-format", "volume", "--psd", "a.csv"}, 2, 0, 0, "--psd-format 'volume': expected auto, classes"},
    {{"phi", "--psd-unit", "inch", "--psd", "a.csv"}, 2, 0, 0, "expected nm, um, mm"},
    {{"phi", "--psd-column", "Sample A (%)", "--psd", "a.csv", "--psd-column=4", "--psd", "b.csv"}, 0, RCPACK_N_AUTO,
     2, NULL},
    {{"phi", "--psd-decimal", "comma", "--psd", "a.csv"}, 0, RCPACK_N_AUTO, 1, NULL},
    {{"viscosity", "--phi", "0.5", "--psd-column", "3", "--psd", "a.csv"}, 0, RCPACK_N_AUTO, 1, NULL},
    {{"phi", "--psd", "a.csv", "--psd-column", "3"}, 2, 0, 0, "--psd-column applies to the --psd files after it"},
    {{"phi", "--psd", "a.csv", "--psd-decimal", "point"}, 2, 0, 0, "--psd-decimal applies to the --psd files"},
    {{"phi", "--psd-column", "0", "--psd", "a.csv"}, 2, 0, 0, "--psd-column '0': columns are counted from 1"},
    {{"phi", "--psd-column", "000", "--psd", "a.csv"}, 2, 0, 0, "counted from 1"},
    {{"phi", "--psd-column=", "--psd", "a.csv"}, 2, 0, 0, "--psd-column '': empty"},
    {{"phi", "--psd-column", "2147483648", "--psd", "a.csv"}, 2, 0, 0, "too large"},
    {{"phi", "--psd-decimal", "dot", "--psd", "a.csv"}, 2, 0, 0, "expected point or comma"},
    {{"optimize", "--psd-column", "3", "--mono", "1"}, 2, 0, 0, "not an option of 'optimize'"},
    {{"phi", "--psd", "a.csv,-1"}, 2, 0, 0, "VOLUME must be >= 0"},
    {{"phi", "--psd", ",2"}, 2, 0, 0, "empty file name"},
    {{"phi", "--mono", "1,1", "--rods", "r.txt"}, 2, 0, 0, "--rods needs one fixed -n N"},
    {{"phi", "--mono", "1,1", "--positions=p.txt", "-n10", "--tol", "1e-3"}, 2, 0, 0, "(not --tol)"},
    {{"optimize", "--mono", "1", "--mono", "2"}, 0, CLI_DEFAULT_N, 2, NULL},
    {{"pack3d", "--mono", "1,1", "--psd", "a.csv", "--spheres", "2e3", "-j", "2"}, 0, CLI_DEFAULT_N, 2, NULL},
    {{"pack3d", "--mono", "1,1", "--packings", "2", "--config", "c{seed}.xyz"}, 0, CLI_DEFAULT_N, 1, NULL},
    {{"pack3d", "--mono", "1,1", "--packings", "2", "--config", "c.xyz"}, 2, 0, 0, "must hold {seed}"},
    {{"pack3d", "--mono", "1,1", "--spheres", "1"}, 2, 0, 0, "--spheres '1'"},
    {{"pack3d", "--mono", "1,1", "--spheres", "2147483648"}, 2, 0, 0, "--spheres '2147483648'"},
    {{"pack3d", "--mono", "1,1", "--seed", "18446744073709551615"}, 2, 0, 0, "would pass 2^64 - 1"},
    {{"pack3d", "--mono", "1,1", "--phi-init", "0.5000001"}, 2, 0, 0, "must be in (0, 0.5]"},
    {{"pack3d", "--mono", "1,1", "--growth-rate", "-0"}, 2, 0, 0, "must be > 0"},
    {{"pack3d", "--mono", "1,1", "--tol", "1e-3"}, 2, 0, 0, "--tol is not an option of 'pack3d'"},
    {{"phi", "--mono", "1,1", "--spheres", "100"}, 2, 0, 0, "--spheres is not an option of 'phi'"},
    {{"phi", "--mono", "2,0.5", "-n", "1099511627776"}, 0, 1099511627776LL, 1, NULL},
    {{"phi", "--mono", "2,0.5", "-n", "1099511627777"}, 2, 0, 0, "-n '1099511627777'"},
    {{"phi", "--mono", "2,0.5", "-n", "0x10"}, 2, 0, 0, "-n '0x10'"},
    {{"phi", "--lognormal", "1,0.5"}, 2, 0, 0, "expected 3 numbers"},
    {{"phi", "--lognormal", "1,0.5,1,"}, 2, 0, 0, "got 4"},
    {{"phi", "--lognormal", "1,0.5,1", "--json=x"}, 2, 0, 0, "--json takes no value"},
    {{"phi", "--lognormal"}, 2, 0, 0, "--lognormal: missing value"},
    {{"phi", "--mono", "1,1", "-n9", "--rods", "a", "--positions", "a"}, 2, 0, 0, "same file"},
    {{"phi", "--mono", "1,-0"}, 0, RCPACK_N_AUTO, 1, NULL}, /* -0 is >= 0 */
    {{"nope"}, 2, 0, 0, "unknown command 'nope' (expected phi, pack3d, optimize, viscosity or batch; try 'rcpack --help')"},
    {{"--mono"}, 2, 0, 0, "'--mono': expected a command first: phi, pack3d, optimize, viscosity or batch"},
    {{NULL}, 2, 0, 0, "missing command"},
    {{"phi", "--mono", "1,1", "--bogus"}, 2, 0, 0, "unknown option '--bogus' (try 'rcpack --help')"},
    {{"phi", "--mono", "1,1", "stray"}, 2, 0, 0, "unexpected argument 'stray' (try 'rcpack --help')"},
    {{"phi", "--mono", "1,1", "-o", "x"}, 2, 0, 0, "-o is not an option of 'phi' (try 'rcpack --help')"},
    {{"phi", "--lognormal", "1,7,1"}, 0, RCPACK_N_AUTO, 1, NULL}, /* the supported range: the library's */
    {{"phi", "--phi", "0.5"}, 2, 0, 0, "--phi is not an option of 'phi'"},
    {{"viscosity", "--phi", "0.5", "--phi", "0.6", "--phi-max", "0.6"}, 2, 0, 0,
     "--phi given twice (give a list: --phi 0.3,0.4,0.5)"},
    /* batch: the same table of options, its own checks; every message prefixed and hinted */
    {{"batch", "in.jsonl"}, 0, RCPACK_N_AUTO, 0, NULL},
    {{"batch", "-", "-n", "1e6", "-j2", "-o", "-", "--output-format=jsonl"}, 0, 1000000, 0, NULL},
    {{"batch", "in.jsonl", "-o", "out.csv", "--resume", "--tol=1e-3", "--psd-dir", "d", "--no-progress"}, 0,
     RCPACK_N_AUTO, 0, NULL},
    {{"batch"}, 2, 0, 0, "batch: no INPUT given ('-' reads stdin) (try 'rcpack batch --help')"},
    {{"batch", "a", "b"}, 2, 0, 0, "batch: a second INPUT 'b' (one input a run) (try 'rcpack batch --help')"},
    {{"batch", "a", "--frobnicate"}, 2, 0, 0, "batch: unknown option '--frobnicate' (try 'rcpack batch --help')"},
    {{"batch", "a", "--psd", "x"}, 2, 0, 0, "batch: --psd is not an option of 'batch' (try 'rcpack batch --help')"},
    {{"batch", "a", "-j", "0"}, 2, 0, 0, "batch: -j '0': expected a whole number of threads from 1 to 4096"},
    {{"batch", "a", "-n", "5", "-n", "6"}, 2, 0, 0, "batch: -n given twice (try 'rcpack batch --help')"},
    {{"batch", "a", "-o", "x", "--output", "y"}, 2, 0, 0, "batch: --output given twice"},
    {{"batch", "a", "--tol", "-1"}, 2, 0, 0, "batch: --tol '-1': must be > 0"},
    {{"batch", "a", "--resume"}, 2, 0, 0, "batch: --resume needs -o OUTPUT (a file to continue)"},
    {{"batch", "a", "-o", "x", "--resume", "--overwrite"}, 2, 0, 0, "batch: --resume and --overwrite: give one"},
    {{"batch", "a", "--output-format", "xml"}, 2, 0, 0, "batch: --output-format 'xml': expected csv or jsonl"},
    {{"batch", "a", "--resume=yes", "-o", "x"}, 2, 0, 0, "batch: --resume takes no value (got 'yes')"},
    {{"batch", "a", "--json"}, 2, 0, 0, "batch: --json is not an option of 'batch'"},
};

static unsigned long long rng_state = 0x9E3779B97F4A7C15ULL;
static unsigned long long next_random(void) {
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return rng_state;
}

static const char *const pool[] = {
    "phi", "--lognormal", "--mono", "-n", "--json", "--rods", "--positions", "--help", "-h", "--version",
    "--lognormal=", "--mono=", "-n", "--rods=", "1,0.5,1", "2,0.5", "1", "0", "-1", "1e6", "1e400", "nan",
    "inf", "-inf", "1,2,3,4", ",,", ",", "", "0x1p3,0,1", "1e-320,0,1", "9999999999999999999999",
    "1099511627776", "-9223372036854775808", " 1", "1 ", "=", "--=", "-", "--", "phi phi", "\xff\xfe",
    "1,nan,1", "1,0.5,inf", "out.txt", "-nnn", "-n-1", "--lognormal=1,0,0", "--mono=1,0", "--psd",
    "--psd=in.csv", "--psd=in.csv,2", "--psd-format", "undersize", "--psd-unit", "mm", "--psd-column",
    "--psd-column=3", "Sample A (%)", "--psd-decimal", "comma", "point", "--psd-decimal=point", "optimize", "viscosity", "--tol", "--tol=1e-6", "1e-6", "--range", "1,10,3", "--range=1,10,65",
    "--lower", "--upper", "0.5,0.6", "0.1,0.2,0.3", "--phi", "--phi=0.5,0.6", "--phi-max", "0.64", "--intrinsic",
    "2.5", "--mono=3", "--lognormal=1,0.5", "1,0.5", "--phi-max=0.64", "batch", "-o", "-o-", "--output=x",
    "--resume", "--overwrite", "-j", "-j3", "--threads=0", "--psd-dir", "--input-format=csv", "--output-format",
    "jsonl", "--no-progress", "in.jsonl", "-", "pack3d", "--spheres", "--spheres=300", "--packings=2",
    "--packings", "--seed", "--seed=18446744073709551615", "--phi-init=0.2", "--growth-rate", "--config=c{seed}",
    "--config", "--picture=p.png", "{seed}",
};
#define POOL (sizeof pool / sizeof pool[0])

/* A refusal of the reader as the library writes it (version 3: its words,
 * message_base bytes, then the C API's spelling), rendered in a front end's
 * words: want, and nothing of another front end's. */
static void check_refusal(const char *base, int decide_by, const int *values, int n, enum cli_words words,
                          const char *want) {
    rcp_psd_info info;
    memset(&info, 0, sizeof info);
    info.struct_size = sizeof info;
    snprintf(info.message, sizeof info.message, "%s with format RCP_PSD_LOWER_EDGES", base);
    info.message_base = (int)strlen(base);
    info.decide_by = decide_by;
    info.n_decide_values = n;
    for (int i = 0; i < n; ++i) info.decide_values[i] = values[i];
    struct cli_text t = CLI_TEXT_INIT;
    cli_text_add_psd_refusal(&t, &info, words);
    const char *got = cli_text_str(&t);
    CHECK(!strcmp(got, want), "refusal: '%s', want '%s'", got, want);
    if (!strstr(want, "RCP_")) CHECK(!strstr(got, "RCP_"), "the C API's words in '%s'", got);
    CHECK(!strstr(got, words == CLI_WORDS_BATCH ? "--psd-" : "\": "), "another front end's words in '%s'", got);
    cli_text_free(&t);
}

/* The messages built from the header: refusals in each front end's words,
 * the supported range, the names of formats and units, the component check. */
static void check_messages(void) {
    const int edges[] = {RCP_PSD_LOWER_EDGES, RCP_PSD_UPPER_EDGES}, sample[] = {RCP_PSD_SAMPLE};
    const int all[] = {RCP_PSD_CLASSES, RCP_PSD_LOWER_EDGES, RCP_PSD_UPPER_EDGES, RCP_PSD_UNDERSIZE, RCP_PSD_OVERSIZE,
                       RCP_PSD_SAMPLE};
    const int um[] = {RCP_UNIT_UM}, marks[] = {'.', ','}, unknown[] = {99};
    const enum cli_words cl = CLI_WORDS_COMMAND_LINE, batch = CLI_WORDS_BATCH;
    check_refusal("edge? Say so", RCP_PSD_DECIDE_FORMAT, edges, 2, cl,
                  "edge? Say so with --psd-format lower-edges or --psd-format upper-edges");
    check_refusal("edge? Say so", RCP_PSD_DECIDE_FORMAT, edges, 2, batch,
                  "edge? Say so with \"format\": \"lower-edges\" or \"format\": \"upper-edges\"");
    check_refusal("or say so", RCP_PSD_DECIDE_FORMAT, sample, 1, cl, "or say so with --psd-format sample");
    check_refusal("or say so", RCP_PSD_DECIDE_FORMAT, sample, 1, batch, "or say so with \"format\": \"sample\"");
    check_refusal("say which", RCP_PSD_DECIDE_FORMAT, all, 6, cl,
                  "say which with --psd-format KIND (classes, lower-edges, upper-edges, undersize, oversize or "
                  "sample)");
    check_refusal("say which", RCP_PSD_DECIDE_FORMAT, all, 6, batch,
                  "say which with \"format\": KIND (classes, lower-edges, upper-edges, undersize, oversize or sample)");
    check_refusal("say so", RCP_PSD_DECIDE_UNIT, um, 1, cl, "say so with --psd-unit um");
    check_refusal("say so", RCP_PSD_DECIDE_UNIT, um, 1, batch, "say so with \"unit\": \"um\"");
    check_refusal("say which", RCP_PSD_DECIDE_DECIMAL, marks, 2, cl,
                  "say which with --psd-decimal point or --psd-decimal comma");
    check_refusal("say which", RCP_PSD_DECIDE_DECIMAL, marks, 2, batch,
                  "say which with \"decimal\": \"point\" or \"decimal\": \"comma\"");
    check_refusal("choose one", RCP_PSD_DECIDE_COLUMN, NULL, 0, cl, "choose one with --psd-column NAME or INDEX");
    check_refusal("choose one", RCP_PSD_DECIDE_COLUMN, NULL, 0, batch, "choose one with \"column\": NAME or INDEX");
    /* What the front ends cannot spell: the library's message as it is. */
    check_refusal("say so", RCP_PSD_DECIDE_FORMAT, unknown, 1, cl, "say so with format RCP_PSD_LOWER_EDGES");
    check_refusal("line 2: not a number", RCP_PSD_DECIDE_NONE, NULL, 0, batch,
                  "line 2: not a number with format RCP_PSD_LOWER_EDGES");
    struct cli_text t = CLI_TEXT_INIT;
    cli_text_add_supported_range(&t);
    CHECK(!strcmp(cli_text_str(&t), " (sigma <= 6, d43 ratios <= 1e12)"), "supported range '%s'", cli_text_str(&t));
    cli_text_clear(&t);
    cli_text_add_format_names(&t);
    cli_text_add(&t, "; ");
    cli_text_add_unit_names(&t);
    CHECK(!strcmp(cli_text_str(&t), "auto, classes, lower-edges, upper-edges, undersize, oversize or sample; nm, um, "
                                    "mm, phi or none"),
          "names '%s'", cli_text_str(&t));
    cli_text_clear(&t);
    cli_text_add(&t, "a\tb\nc \xff");
    CHECK(!strcmp(cli_text_str(&t), "a?b?c ?"), "one printable line: '%s'", cli_text_str(&t));
    cli_text_free(&t);
    const struct cli_component bad[] = {{.d43 = 0.0}, {.d43 = 1.0, .sigma = -1.0}, {.d43 = 1.0, .volume = -0.5},
                                        {.psd_path = "f", .volume = NAN}, {.d43 = 2.0, .sigma = 0.5, .volume = 1.0}};
    const enum cli_field want[] = {CLI_FIELD_D43, CLI_FIELD_SIGMA, CLI_FIELD_VOLUME, CLI_FIELD_VOLUME, CLI_FIELD_NONE};
    for (int i = 0; i < 5; ++i) CHECK(cli_component_check(&bad[i]) == want[i], "component check %d", i);
}

int main(void) {
    struct cli_options opt;
    for (size_t t = 0; t < sizeof table / sizeof table[0]; ++t) {
        const struct expected *e = &table[t];
        char *argv[12] = {"rcpack"};
        int argc = 1;
        while (argc - 1 < 10 && e->args[argc - 1]) {
            argv[argc] = (char *)e->args[argc - 1];
            ++argc;
        }
        struct cli_text err = CLI_TEXT_INIT;
        const int rc = cli_parse(argc, argv, &opt, &err);
        CHECK(rc == e->rc, "case %zu: rc %d", t, rc);
        if (rc == 0) {
            CHECK(opt.n == e->n, "case %zu: n %lld", t, (long long)opt.n);
            CHECK(opt.n_components == e->components, "case %zu: %zu components", t, opt.n_components);
        } else if (e->message_part) {
            CHECK(strstr(cli_text_str(&err), e->message_part) != NULL, "case %zu: message '%s'", t,
                  cli_text_str(&err));
        }
        cli_text_free(&err);
        cli_free(&opt);
    }
    /* A --lognormal or --mono component has psd_path NULL even when its slot
     * reuses memory that held --psd components (CI found main() calling
     * fopen on a stale pointer): parse --psd x4, free, parse --mono x4; the
     * allocator hands back the same block. */
    for (int round = 0; round < 4; ++round) {
        char *with_psd[] = {"rcpack", "phi", "--psd", "a.csv", "--psd", "b.csv", "--psd", "c.csv", "--psd", "d.csv"};
        char *with_mono[] = {"rcpack", "phi", "--mono", "1,1", "--lognormal", "1,0.5,1", "--mono", "2,1", "--mono", "3,1"};
        CHECK(parse_checked(10, with_psd, &opt) == 0, "--psd x4");
        CHECK(opt.n_components == 4 && opt.components[3].psd_path != NULL, "--psd parsed");
        cli_free(&opt);
        CHECK(parse_checked(10, with_mono, &opt) == 0, "--mono x4");
        for (size_t i = 0; i < opt.n_components; ++i)
            CHECK(opt.components[i].psd_path == NULL, "round %d: component %zu has a stale psd_path", round, i);
        cli_free(&opt);
    }
    /* --psd-format and --psd-unit hold for the --psd files after them; a
     * trailing ",NUMBER" is the volume, and only a number is split off. */
    {
        char *argv[] = {"rcpack", "phi", "--psd", "a.csv", "--psd-format", "undersize", "--psd-unit", "mm",
                        "--psd", "b,1.5", "--psd-format", "auto", "--psd", "c,x.csv"};
        CHECK(parse_checked(14, argv, &opt) == 0, "--psd with formats");
        CHECK(opt.n_components == 3, "3 psd components");
        if (opt.n_components == 3) {
            const struct cli_component *c = opt.components;
            CHECK(!strcmp(c[0].psd_path, "a.csv") && c[0].psd_format == RCP_PSD_AUTO && c[0].psd_unit == RCP_UNIT_NONE &&
                      c[0].volume == 1.0 && !c[0].psd_split,
                  "a.csv as given");
            CHECK(!strcmp(c[1].psd_path, "b") && c[1].volume == 1.5 && c[1].psd_split &&
                      c[1].psd_format == RCP_PSD_UNDERSIZE && c[1].psd_unit == RCP_UNIT_MM,
                  "b with volume 1.5, undersize in mm");
            CHECK(!strcmp(c[2].psd_path, "c,x.csv") && c[2].volume == 1.0 && c[2].psd_format == RCP_PSD_AUTO &&
                      c[2].psd_unit == RCP_UNIT_MM,
                  "c,x.csv whole, auto, still mm");
        }
        cli_free(&opt);
    }
    /* --psd-column and --psd-decimal hold for the --psd files after them: an
     * index (digits only) or a name (copied, whole), the last one given. */
    {
        char *argv[] = {"rcpack", "phi", "--psd", "a.csv", "--psd-column", "Sample A (%)", "--psd-decimal", "comma",
                        "--psd", "b.csv", "--psd-column", "04", "--psd", "c.csv", "--psd-column", "x3", "--psd",
                        "d.csv"};
        CHECK(parse_checked(18, argv, &opt) == 0, "--psd with columns");
        CHECK(opt.n_components == 4, "4 psd components");
        if (opt.n_components == 4) {
            const struct cli_component *c = opt.components;
            CHECK(c[0].psd_column == 0 && !c[0].psd_column_name && c[0].psd_decimal == 0, "a.csv as given");
            CHECK(c[1].psd_column == 0 && c[1].psd_column_name && !strcmp(c[1].psd_column_name, "Sample A (%)") &&
                      c[1].psd_decimal == ',',
                  "b.csv: column 'Sample A (%%)', decimal comma");
            CHECK(c[2].psd_column == 4 && !c[2].psd_column_name && c[2].psd_decimal == ',', "c.csv: column 4");
            CHECK(c[3].psd_column == 0 && c[3].psd_column_name && !strcmp(c[3].psd_column_name, "x3"),
                  "d.csv: column 'x3'");
        }
        cli_free(&opt);
    }
    /* pack3d's options as given; the defaults otherwise. */
    {
        char *given[] = {"rcpack", "pack3d", "--mono", "1,1", "--spheres", "300", "--packings", "4", "--seed",
                         "18446744073709551612", "--phi-init", "0.3", "--growth-rate", "0.5", "-j", "3",
                         "--config", "x{seed}", "--picture", "p.png"};
        CHECK(parse_checked(20, given, &opt) == 0, "pack3d with every option");
        const struct cli_pack3d_options *p = &opt.pack3d;
        CHECK(p->spheres == 300 && p->packings == 4 && p->seed == 18446744073709551612ULL && p->phi_init == 0.3 &&
                  p->growth_rate == 0.5 && p->threads == 3 && !strcmp(p->config_path, "x{seed}") &&
                  !strcmp(p->picture_path, "p.png"),
              "pack3d options");
        cli_free(&opt);
        char *bare[] = {"rcpack", "pack3d", "--lognormal", "1,0.5,1"};
        CHECK(parse_checked(4, bare, &opt) == 0, "pack3d with defaults");
        CHECK(opt.pack3d.spheres == RCPACK_PACK3D_SPHERES_DEFAULT && opt.pack3d.packings == CLI_DEFAULT_PACKINGS &&
                  opt.pack3d.seed == 1 && opt.pack3d.phi_init == 0 && opt.pack3d.growth_rate == 0 &&
                  opt.pack3d.threads == 0 && !opt.pack3d.config_path && !opt.pack3d.picture_path && opt.json == 0,
              "pack3d defaults");
        cli_free(&opt);
    }
    /* The mini-fuzzer. */
    char buf[8][96];
    int accepted = 0, rejected = 0, by_action[8] = {0};
    for (int iter = 0; iter < 200000; ++iter) {
        char *argv[10] = {"rcpack"};
        const int argc = 1 + (int)(next_random() % 9);
        for (int i = 1; i < argc; ++i) {
            const char *a = pool[next_random() % POOL];
            const char *b = pool[next_random() % POOL];
            switch (next_random() % 6) {
                case 0: /* concatenation */
                    snprintf(buf[i - 1], sizeof buf[i - 1], "%s%s", a, b);
                    break;
                case 1: { /* random bytes */
                    const size_t len = next_random() % 20;
                    for (size_t k = 0; k < len; ++k) buf[i - 1][k] = (char)(1 + next_random() % 255);
                    buf[i - 1][len] = '\0';
                    break;
                }
                case 2: /* a truncated entry */
                    snprintf(buf[i - 1], sizeof buf[i - 1], "%.*s", (int)(next_random() % 8), a);
                    break;
                default:
                    snprintf(buf[i - 1], sizeof buf[i - 1], "%s", a);
            }
            argv[i] = buf[i - 1];
        }
        if (iter % 3 == 0 && argc > 1) argv[1] = iter % 9 == 0 ? "phi" : iter % 9 == 3 ? "optimize" : "viscosity";
        if (iter % 9 == 6 && argc > 2) argv[2] = "--phi=0.3,0.5"; /* viscosity needs it */
        if (iter % 6 == 1 && argc > 1) argv[1] = "batch";
        if (iter % 12 == 1 && argc > 2) argv[2] = "in.jsonl"; /* batch needs it */
        if (iter % 12 == 7 && argc > 1) argv[1] = "pack3d";
        if (parse_checked(argc, argv, &opt) == 0) {
            ++accepted;
            ++by_action[opt.action];
        } else {
            ++rejected;
        }
        cli_free(&opt);
    }
    printf("table: %zu cases; fuzz: %d accepted (%d optimize, %d viscosity, %d batch, %d pack3d), %d rejected\n",
           sizeof table / sizeof table[0], accepted, by_action[CLI_OPTIMIZE], by_action[CLI_VISCOSITY],
           by_action[CLI_BATCH], by_action[CLI_PACK3D], rejected);
    CHECK(accepted > 100 && rejected > 100, "the fuzzer should reach both outcomes");
    CHECK(by_action[CLI_OPTIMIZE] > 10 && by_action[CLI_VISCOSITY] > 10 && by_action[CLI_BATCH] > 10 &&
              by_action[CLI_PACK3D] > 10,
          "the fuzzer should reach every command");
    check_messages();
    return failures == 0 ? 0 : 1;
}
