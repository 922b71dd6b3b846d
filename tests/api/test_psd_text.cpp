// SPDX-License-Identifier: MIT
// The size-distribution reader through the public API (rcp_dist_add_psd,
// rcp_dist_add_psd_file): the export corpus of tests/data/psd (each styled
// file gives the classes of its plain twin, phi equal to 1e-12), the bad
// variants (a one-line message naming a line, the distribution unchanged),
// every format feature on small texts, forced formats and units, and the
// argument checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "psd_test_util.hpp"
#include "rcpack.h"
#include "test_util.hpp"

namespace {

// ---- The corpus: styled exports against their plain twins --------------------

struct Styled {
    const char* file;
    const char* twin;
    int kind, unit;
    int64_t rows;
    double full_scale;
};

const Styled kStyled[] = {
    {"mastersizer_classes.txt", "plain_laser.csv", RCP_PSD_CLASSES, RCP_UNIT_UM, 60, 100.0},
    {"horiba_la_undersize.csv", "plain_laser.csv", RCP_PSD_UNDERSIZE, RCP_UNIT_UM, 61, 100.0},
    {"sympatec_helos_q3.txt", "plain_laser.csv", RCP_PSD_UNDERSIZE, RCP_UNIT_UM, 61, 100.0},
    {"microtrac_pass.csv", "plain_laser.csv", RCP_PSD_UNDERSIZE, RCP_UNIT_UM, 61, 100.0},
    {"oversize_fraction_nm.tsv", "plain_laser.csv", RCP_PSD_OVERSIZE, RCP_UNIT_NM, 61, 1.0},
    {"fractions_quoted.csv", "plain_laser.csv", RCP_PSD_CLASSES, RCP_UNIT_UM, 60, 1.0},
    {"sieve_en933_passing.csv", "plain_sieve.csv", RCP_PSD_UNDERSIZE, RCP_UNIT_MM, 11, 100.0},
    {"astm_c136_retained.csv", "plain_sieve.csv", RCP_PSD_OVERSIZE, RCP_UNIT_MM, 11, 100.0},
};

TEST(PsdCorpus, EveryStyleGivesTheClassesOfItsPlainTwin) {
    for (const Styled& s : kStyled) {
        SCOPED_TRACE(s.file);
        const Read twin = read_file(data_path(s.twin));
        ASSERT_EQ(twin.status, RCP_SUCCESS) << twin.info.message;
        EXPECT_EQ(twin.info.kind, RCP_PSD_CLASSES);
        const Read r = read_file(data_path(s.file));
        ASSERT_EQ(r.status, RCP_SUCCESS) << r.info.message;
        EXPECT_EQ(r.info.kind, s.kind) << rcp_psd_kind_name(r.info.kind);
        EXPECT_EQ(r.info.unit, s.unit) << rcp_unit_name(r.info.unit);
        EXPECT_EQ(r.info.rows, s.rows);
        EXPECT_EQ(r.info.full_scale, s.full_scale);
        EXPECT_EQ(r.info.message[0], '\0');
        EXPECT_EQ(r.info.line, 0);
        // Sizes in micrometres whatever the file's unit.
        EXPECT_NEAR(r.info.size_min, twin.info.size_min, 1e-12 * twin.info.size_min);
        EXPECT_NEAR(r.info.size_max, twin.info.size_max, 1e-12 * twin.info.size_max);
        EXPECT_NEAR(r.info.value_sum, 1e-2 * s.full_scale * twin.info.value_sum, 1e-9 * s.full_scale);
        EXPECT_NEAR(r.phi, twin.phi, 1e-12) << r.phi - twin.phi;
        std::printf("%-26s %-10s %2s %3lld rows, sum %-6g phi %.15f (twin %+.1e)\n", s.file,
                    rcp_psd_kind_name(r.info.kind), rcp_unit_name(r.info.unit), (long long)r.info.rows,
                    r.info.value_sum, r.phi, r.phi - twin.phi);
    }
}

// The twins differ: the test above would pass a reader that ignored them.
TEST(PsdCorpus, TheTwoDistributionsDiffer) {
    const double a = read_file(data_path("plain_laser.csv")).phi, b = read_file(data_path("plain_sieve.csv")).phi;
    EXPECT_GT(std::fabs(a - b), 1e-3);
}

struct Bad {
    const char* file;
    int status;
    int64_t line;
    const char* says;  // a piece of the message
};

const Bad kBad[] = {
    {"bad_size_volume_ambiguous.csv", RCP_EAMBIGUOUS, 1, "Say so with format RCP_PSD_LOWER_EDGES or RCP_PSD_UPPER_EDGES"},
    {"bad_no_header_two_columns.csv", RCP_EAMBIGUOUS, 1, "say which with format RCP_PSD_CLASSES, "},
    {"bad_cumulative_falls.csv", RCP_EFORMAT, 32, "falls from 33.65 (line 31) to 31.32"},
    {"bad_sum.csv", RCP_ESHARES, 2, "lines 2-61, column 3 ('volume_percent'): the class values sum to 96.59"},
    {"bad_fines_below_smallest_sieve.csv", RCP_EFORMAT, 12, "below the smallest size"},
    {"bad_decimal_comma_with_comma_separator.csv", RCP_EFORMAT, 17, "separate the fields by ';' or tabs"},
    {"bad_text_in_data.csv", RCP_EFORMAT, 9, "'n/a' is not a number"},
    {"bad_mesh.csv", RCP_EFORMAT, 1, "mesh numbers are not sizes"},
    {"bad_units_disagree.csv", RCP_EFORMAT, 1, "is in um but column 1 ('Lower (mm)') in mm"},
    {"bad_classes_overlap.csv", RCP_EFORMAT, 23, "contiguous"},
    {"bad_thousands_undecided.csv", RCP_EAMBIGUOUS, 2, "is 1000 with ',' a thousands separator or 1 with ','"},
    {"bad_mixed_decimal_marks.csv", RCP_EFORMAT, 6, "one file must write its numbers one way"},
    {"bad_utf16_no_bom.txt", RCP_EFORMAT, 1, "UTF-16 without a byte-order mark"},
    {"bad_utf16_odd_length.txt", RCP_EFORMAT, 4, "odd number of bytes"},
    {"bad_stats_between_rows.csv", RCP_EFORMAT, 23, "'D50 (um)' is not a number"},
    {"bad_cumulative_ends_98.csv", RCP_ESHARES, 12, "reaches 98"},
    {"bad_horizontal_edges_undecided.csv", RCP_EAMBIGUOUS, 1, "lower or the upper edge"},
};

TEST(PsdCorpus, BadVariantsAreRefusedNamingTheLine) {
    for (const Bad& b : kBad) {
        SCOPED_TRACE(b.file);
        DistPtr d = make_dist({{1.0, 0.5, 1.0}});
        const double before = phi_of(d.get(), 4000);
        rcp_psd_info info = new_info();
        const int s = rcp_dist_add_psd_file(d.get(), data_path(b.file).c_str(), RCP_PSD_AUTO, RCP_UNIT_NONE, 1.0, &info);
        EXPECT_EQ(s, b.status) << rcp_strerror(s) << ": " << info.message;
        EXPECT_EQ(info.line, b.line) << info.message;
        const std::string msg = info.message;
        EXPECT_TRUE(msg.rfind("line " + std::to_string(b.line), 0) == 0 || msg.rfind("lines " + std::to_string(b.line), 0) == 0)
            << msg;
        EXPECT_NE(msg.find(b.says), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
        EXPECT_LT(msg.size(), static_cast<std::size_t>(RCPACK_PSD_MESSAGE_SIZE));
        EXPECT_EQ(msg.find("--psd-"), std::string::npos) << msg;  // no front end's spelling
        // The reader's words, then this API's spelling of what would decide.
        ASSERT_LE(info.message_base, (int)msg.size());
        if (info.decide_by != RCP_PSD_DECIDE_NONE) EXPECT_EQ(msg.substr(info.message_base, 6), " with ") << msg;
        else EXPECT_EQ(info.message_base, (int)msg.size());
        EXPECT_EQ(phi_of(d.get(), 4000), before);  // nothing added
        std::printf("%-44s %s\n", b.file, info.message);
    }
}

// A format given by the caller decides what the text does not.
TEST(PsdCorpus, TheFormatOptionDecidesTheAmbiguousFile) {
    const Read lower = read_file(data_path("bad_size_volume_ambiguous.csv"), RCP_PSD_LOWER_EDGES);
    // Its last row's value is not 0: with lower edges it belongs to no class.
    EXPECT_EQ(lower.status, RCP_EFORMAT) << lower.info.message;
    EXPECT_NE(std::string(lower.info.message).find("must be 0"), std::string::npos) << lower.info.message;
    // Made consistent: a closing row of value 0 for lower edges.
    std::string text = "Size (um),Volume (%)\n1,20\n2,30\n4,50\n8,0\n";
    const Read a = read_text(text);
    EXPECT_EQ(a.status, RCP_EAMBIGUOUS) << a.info.message;
    const Read b = read_text(text, RCP_PSD_LOWER_EDGES);
    ASSERT_EQ(b.status, RCP_SUCCESS) << b.info.message;
    EXPECT_EQ(b.info.kind, RCP_PSD_LOWER_EDGES);
    EXPECT_EQ(b.phi, read_text("1,2,20\n2,4,30\n4,8,50\n").phi);
    const Read c = read_text("Size (um),Volume (%)\n1,0\n2,20\n4,30\n8,50\n", RCP_PSD_UPPER_EDGES);
    ASSERT_EQ(c.status, RCP_SUCCESS) << c.info.message;
    EXPECT_EQ(c.phi, b.phi);
    // The same words in the header decide it without the option.
    EXPECT_EQ(read_text("Lower size (um),Volume (%)\n1,20\n2,30\n4,50\n8,0\n").phi, b.phi);
    EXPECT_EQ(read_text("Upper size (um),Volume (%)\n1,0\n2,20\n4,30\n8,50\n").phi, b.phi);
}

// ---- Format features on small texts -----------------------------------------

const char kPlain[] = "lower,upper,percent\n1,2,20\n2,4,30\n4,8,50\n";

TEST(PsdText, SeparatorsQuotesLineEndsAndOrderAllReadAlike) {
    const Read ref = read_text(kPlain);
    ASSERT_EQ(ref.status, RCP_SUCCESS) << ref.info.message;
    const char* same[] = {
        "1,2,20\n2,4,30\n4,8,50\n",                                      // no header: three columns
        "lower;upper;percent\n1;2;20\n2;4;30\n4;8;50\n",                  // semicolons
        "lower\tupper\tpercent\r\n1\t2\t20\r\n2\t4\t30\r\n4\t8\t50\r\n",  // tabs, CRLF
        "lower upper percent\n  1   2  20\n 2 4 30\n4\t 8 50",            // blanks, no final newline
        "\xEF\xBB\xBFlower,upper,percent\n1,2,20\n2,4,30\n4,8,50\n",      // BOM
        "\"lower\",\"upper\",\"percent\"\n\"1\",\"2\",\"20\"\n2,4,\"30\"\n4,8,50\n",  // quotes
        "lower,upper,percent,\n1,2,20,\n2,4,30,,\n4,8,50,\n",             // trailing separators
        "lower,upper,percent\n\n1,2,20\n\n\n2,4,30\n# note\n4,8,50\n\n",   // empty lines, comments
        "lower,upper,percent\n4,8,50\n2,4,30\n1,2,20\n",                  // descending
        "lower,upper,percent\n2,4,30\n4,8,50\n1,2,20\n",                  // any order
        "lower,upper,fraction\n1,2,0.2\n2,4,0.3\n4,8,0.5\n",              // fractions
        "lower;upper;percent\n1;2;20,0\n2;4;30,0\n4;8;50,0\n",            // decimal commas
        "lower upper percent\n1 2 20,0\n2 4 30,0\n4 8 50,0\n",
        "Operator: A. N. Other\nDate: 2026-12-15\nInstrument\tLD-1\n\nlower,upper,percent\n1,2,20\n2,4,30\n4,8,50\n",
        "lower,upper,percent\r1,2,20\r2,4,30\r4,8,50\r",                  // old Mac line ends
        "Lower (um),Upper (um),Volume in class (%)\n1,2,20\n2,4,30\n4,8,50\n",
        "size,passing\n1,0\n2,20\n4,50\n8,100\n",                        // cumulative undersize
        "size,retained\n1,100\n2,80\n4,50\n8,0\n",                       // cumulative oversize
        "1,0\n2,20\n4,50\n8,100\n",                                      // monotone 0 -> 100, no header
        "8,0\n4,50\n2,80\n1,100\n",                                      // monotone 100 -> 0, descending
        "x\tQ3\n1\t0\n2\t0.2\n4\t0.5\n8\t1\n",                            // Q3 as fractions
        "d;R3 (%)\n8;0\n4;50\n2;80\n1;100\n",
        "Size (mm),Cumulative passing (%)\n0.001,0\n0.002,20\n0.004,50\n0.008,100\n",
        "Size (nm);Undersize (%)\n1000;0\n2000;20\n4000;50\n8000;100\n",
    };
    for (const char* t : same) {
        const Read r = read_text(t);
        ASSERT_EQ(r.status, RCP_SUCCESS) << t << ": " << r.info.message;
        EXPECT_NEAR(r.phi, ref.phi, 1e-12) << t;
    }
}

TEST(PsdText, WhatWasReadIsReported) {
    const Read r = read_text("Size (mm);Passing (%)\n0,002;20,0\n0,001;0,0\n0,004;50,0\n0,008;99,7\n");
    ASSERT_EQ(r.status, RCP_SUCCESS) << r.info.message;
    EXPECT_EQ(r.info.kind, RCP_PSD_UNDERSIZE);
    EXPECT_EQ(r.info.unit, RCP_UNIT_MM);
    EXPECT_EQ(r.info.rows, 4);
    EXPECT_DOUBLE_EQ(r.info.size_min, 1.0);  // micrometres
    EXPECT_DOUBLE_EQ(r.info.size_max, 8.0);
    EXPECT_DOUBLE_EQ(r.info.value_sum, 99.7);
    EXPECT_EQ(r.info.full_scale, 100.0);
    EXPECT_EQ(r.info.reserved, 0);
    const Read s = read_text("diameter (um),count\n3,10\n1.5,20\n2,5\n");
    ASSERT_EQ(s.status, RCP_SUCCESS) << s.info.message;
    EXPECT_EQ(s.info.kind, RCP_PSD_SAMPLE);
    EXPECT_EQ(s.info.value_sum, 35.0);
    EXPECT_EQ(s.info.full_scale, 0.0);
    EXPECT_EQ(s.info.size_min, 1.5);
}

TEST(PsdText, SamplesOnlyWhereTheHeaderOrTheFormatSaysSo) {
    const char* column = "3\n1.5\n2\n";
    EXPECT_EQ(read_text(column).status, RCP_EAMBIGUOUS);
    const Read named = read_text(std::string("diameter\n") + column);
    ASSERT_EQ(named.status, RCP_SUCCESS) << named.info.message;
    EXPECT_EQ(named.info.kind, RCP_PSD_SAMPLE);
    const Read forced = read_text(column, RCP_PSD_SAMPLE);
    ASSERT_EQ(forced.status, RCP_SUCCESS) << forced.info.message;
    EXPECT_EQ(forced.phi, named.phi);
    // Two columns of sizes and weights are not taken for a sample unnamed...
    EXPECT_EQ(read_text("3 10\n1 20\n").status, RCP_EAMBIGUOUS);
    // ...but are with a header or the format.
    const Read w = read_text("diameter count\n3 10\n1 20\n");
    ASSERT_EQ(w.status, RCP_SUCCESS) << w.info.message;
    EXPECT_EQ(read_text("3 10\n1 20\n", RCP_PSD_SAMPLE).phi, w.phi);
    DistPtr d = make_dist({});
    const double dia[] = {3, 1}, wt[] = {10, 20};
    ASSERT_EQ(rcp_dist_add_sample(d.get(), 2, dia, wt, 1.0), RCP_SUCCESS);
    EXPECT_EQ(w.phi, phi_of(d.get(), 16000));
}

TEST(PsdText, UnitsConvertSoThatFilesInDifferentUnitsMix) {
    const char* mm = "Lower (mm),Upper (mm),%\n0.001,0.002,20\n0.002,0.004,30\n0.004,0.008,50\n";
    const char* um = "Lower (\xC2\xB5m),Upper (\xC2\xB5m),%\n10,20,40\n20,40,60\n";
    const char* um_greek = "Lower (\xCE\xBCm),Upper (\xCE\xBCm),%\n10,20,40\n20,40,60\n";
    const char* nm = "Lower [nm];Upper [nm];Volume %\n10000;20000;40\n20000;40000;60\n";
    const char* um_latin1 = "Lower (\xB5m),Upper (\xB5m),%\n10,20,40\n20,40,60\n";  // Windows-1252
    auto mix = [](const char* a, const char* b, int unit_b = RCP_UNIT_NONE) {
        DistPtr d = make_dist({});
        rcp_psd_info info = new_info();
        EXPECT_EQ(rcp_dist_add_psd(d.get(), a, (int64_t)std::strlen(a), 0, RCP_UNIT_NONE, 1.0, &info), RCP_SUCCESS)
            << info.message;
        EXPECT_EQ(rcp_dist_add_psd(d.get(), b, (int64_t)std::strlen(b), 0, unit_b, 1.0, &info), RCP_SUCCESS)
            << info.message;
        return phi_of(d.get(), 16000);
    };
    const double ref = mix(kPlain, "10,20,40\n20,40,60\n");  // both in um, no unit
    EXPECT_NEAR(mix(mm, um), ref, 1e-12);
    EXPECT_NEAR(mix(mm, um_greek), ref, 1e-12);
    EXPECT_NEAR(mix(mm, nm), ref, 1e-12);
    EXPECT_NEAR(mix(mm, um_latin1), ref, 1e-12);
    EXPECT_NEAR(mix(mm, "10,20,40\n20,40,60\n", RCP_UNIT_UM), ref, 1e-12);  // the unit given for a bare file
    // Unconverted, the mixture would differ: the test can fail.
    EXPECT_GT(std::fabs(mix(mm, "0.01,0.02,40\n0.02,0.04,60\n") - ref), 1e-3);
    // A unit given that contradicts the header is refused.
    const Read r = read_text(mm, RCP_PSD_AUTO, RCP_UNIT_UM);
    EXPECT_EQ(r.status, RCP_EAMBIGUOUS);
    EXPECT_NE(std::string(r.info.message).find("states mm"), std::string::npos) << r.info.message;
}

TEST(PsdText, RefusalsNameLineAndColumn) {
    const struct {
        const char* text;
        int status;
        int64_t line;
        int column;
        const char* says;
    } cases[] = {
        {"lower,upper,percent\n1,2,50\n2,x,50\n", RCP_EFORMAT, 3, 2, "'x' is not a number"},
        {"1,2,50\n2,,50\n4,5,0\n", RCP_EFORMAT, 2, 2, "an empty field"},
        {"1,2,50\n2,3\n", RCP_EFORMAT, 2, 0, "2 fields, but line 1 has 3"},
        {"1,2,40\n2,4,50\n", RCP_ESHARES, 1, 3, "sum to 90"},
        {"1,2,40\n2,4,50\n4,8,5\n", RCP_ESHARES, 1, 3, "expected 100 (percent) or 1 (fractions)"},
        {"1,2,50\n3,4,50\n", RCP_EFORMAT, 2, 1, "contiguous"},
        {"lower,upper,%\n1,2,50\n2,1.5,50\n", RCP_EFORMAT, 3, 2, "lower < upper"},
        {"1,2,50\n2,1.5,50\n", RCP_EAMBIGUOUS, 1, 0, "with format RCP_PSD_CLASSES"},
        {"1,2,-5\n2,3,105\n", RCP_EFORMAT, 1, 3, "must be >= 0"},
        {"size,passing\n1,0\n2,60\n2,80\n4,100\n", RCP_EFORMAT, 4, 1, "appears twice"},
        {"size,passing\n1,0\n2,60\n4,98\n", RCP_ESHARES, 4, 2, "reaches 98"},
        {"size,passing\n1,5\n2,60\n4,100\n", RCP_EFORMAT, 2, 2, "below the smallest size"},
        {"size,retained\n1,100\n2,60\n4,3\n", RCP_EFORMAT, 4, 2, "above the largest size"},
        {"size,passing\n-1,0\n2,60\n4,100\n", RCP_EFORMAT, 2, 1, "must be > 0"},
        {"diameter\n1\n0\n", RCP_EFORMAT, 3, 1, "must be > 0"},
        {"diameter,count\n1,0\n2,0\n", RCP_EFORMAT, 2, 2, "lines 2-3, column 2 ('count'): every number weight is 0"},
        {"1,2,50\n2,4,nan\n", RCP_EFORMAT, 2, 3, "'nan' is not a number"},
        {"1,2,50\n2,4,1e999\n", RCP_EFORMAT, 2, 3, "is not a number"},
        {"1,2,50\n2,4,0x32\n", RCP_EFORMAT, 2, 3, "is not a number"},
        {"a\tb\n1\t1.234,5\n", RCP_EFORMAT, 2, 2, "is not a number"},
        {"# only comments\n\n", RCP_EFORMAT, 0, 0, "no data rows"},
        {"", RCP_EFORMAT, 0, 0, "no data rows"},
        {"header\n", RCP_EFORMAT, 1, 0, "no numeric rows"},
        {"1,2,50\n2,4,50\n3,4,n/a\n", RCP_EFORMAT, 3, 3, "'n/a' is not a number"},
        {"1,2,50\n\0\n", RCP_EFORMAT, 2, 0, "NUL"},
        {"Size,Volume density (%)\n1,20\n2,80\n", RCP_EAMBIGUOUS, 1, 2, "density"},
        {"Size,Number (%)\n1,20\n2,80\n", RCP_EAMBIGUOUS, 1, 2, "by number"},
        {"Size,Passing,Undersize\n1,0,0\n2,100,100\n", RCP_EAMBIGUOUS, 1, 0, "columns 2 ('Passing') and 3 ('Undersize') could each hold"},
        {"Lower,Lower,Volume %\n1,2,50\n2,4,50\n", RCP_EAMBIGUOUS, 1, 2, "name the same thing"},
        {"a b c d\n1 2 3 4\n", RCP_EAMBIGUOUS, 1, 0, "with format RCP_PSD_CLASSES"},
        {"12,5\n13,5\n", RCP_EAMBIGUOUS, 1, 0, "with format RCP_PSD_CLASSES"},
        {"a,b,c\n1,2,50\n2,1,50\n", RCP_EAMBIGUOUS, 1, 0, "with format RCP_PSD_CLASSES"},
    };
    for (const auto& c : cases) {
        std::string t = c.text;
        if (!std::strcmp(c.text, "1,2,50\n")) t = std::string("1,2,50\n\0\n", 9);
        const Read r = read_text(t);
        SCOPED_TRACE(c.text);
        EXPECT_EQ(r.status, c.status) << r.info.message;
        EXPECT_EQ(r.info.line, c.line) << r.info.message;
        EXPECT_EQ(r.info.column, c.column) << r.info.message;
        EXPECT_NE(std::string(r.info.message).find(c.says), std::string::npos) << r.info.message;
        EXPECT_EQ(std::string(r.info.message).find('\n'), std::string::npos);
    }
    // Both readings of the commas make sense: refused.
    const Read commas = read_text("1,5\n2,5\n4,5\n", RCP_PSD_SAMPLE);
    EXPECT_EQ(commas.status, RCP_EAMBIGUOUS) << commas.info.message;
    EXPECT_NE(std::string(commas.info.message).find("decimal commas"), std::string::npos) << commas.info.message;
    EXPECT_EQ(read_text("1;5\n2;5\n4;5\n", RCP_PSD_SAMPLE).status, RCP_SUCCESS);
    const Read nul = read_text(std::string("1,2,50\n\0\n", 9));
    EXPECT_EQ(nul.status, RCP_EFORMAT);
    EXPECT_EQ(nul.info.line, 2);
}

TEST(PsdText, ArgumentChecksAndTheDistributionUnchanged) {
    DistPtr d = make_dist({{1.0, 0.0, 1.0}});
    const double before = phi_of(d.get(), 1000);
    rcp_psd_info info = new_info();
    const int64_t n = (int64_t)std::strlen(kPlain);
    EXPECT_EQ(rcp_dist_add_psd(nullptr, kPlain, n, 0, 0, 1.0, &info), RCP_ENULL);
    EXPECT_STRNE(info.message, "");
    EXPECT_EQ(rcp_dist_add_psd(d.get(), nullptr, n, 0, 0, 1.0, &info), RCP_ENULL);
    EXPECT_EQ(rcp_dist_add_psd(d.get(), kPlain, -1, 0, 0, 1.0, &info), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_psd(d.get(), kPlain, n, 7, 0, 1.0, &info), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_psd(d.get(), kPlain, n, -1, 0, 1.0, &info), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_psd(d.get(), kPlain, n, 0, RCP_UNIT_PHI + 1, 1.0, &info), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_psd(d.get(), kPlain, n, 0, 0, -1.0, &info), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_psd(d.get(), kPlain, n, 0, 0, NAN, &info), RCP_EINVAL);
    EXPECT_EQ(rcp_dist_add_psd_file(d.get(), nullptr, 0, 0, 1.0, &info), RCP_ENULL);
    // A struct from a caller that does not know this version: refused, untouched.
    rcp_psd_info small = new_info();
    small.struct_size = 16;
    EXPECT_EQ(rcp_dist_add_psd(d.get(), kPlain, n, 0, 0, 1.0, &small), RCP_EINVAL);
    EXPECT_EQ(small.kind, 0x5a5a5a5a);
    // A larger struct (a later version's) is fine; info may be NULL.
    struct {
        rcp_psd_info info;
        double later;
    } big;
    std::memset(&big, 0x5a, sizeof big);
    big.info.struct_size = sizeof big;
    DistPtr e = make_dist({});
    EXPECT_EQ(rcp_dist_add_psd(e.get(), kPlain, n, 0, 0, 1.0, &big.info), RCP_SUCCESS);
    EXPECT_EQ(big.info.kind, RCP_PSD_CLASSES);
    EXPECT_EQ(rcp_dist_add_psd(e.get(), kPlain, n, 0, 0, 1.0, nullptr), RCP_SUCCESS);
    // Files that cannot be read.
    info = new_info();
    EXPECT_EQ(rcp_dist_add_psd_file(d.get(), "/nonexistent/psd.csv", 0, 0, 1.0, &info), RCP_EIO);
    EXPECT_NE(std::string(info.message).find("cannot open"), std::string::npos) << info.message;
    EXPECT_EQ(rcp_dist_add_psd_file(d.get(), RCPACK_TEST_DATA_DIR, 0, 0, 1.0, &info), RCP_EIO);  // a directory
    // Beyond the supported range of sizes: the table kernel's status.
    const char* wide = "lower,upper,percent\n1e-6,1,50\n1,1e7,50\n";
    EXPECT_EQ(rcp_dist_add_psd(d.get(), wide, (int64_t)std::strlen(wide), 0, 0, 1.0, &info), RCP_ERANGE);
    EXPECT_NE(std::string(info.message).find("RCPACK_DIAMETER_RATIO_MAX"), std::string::npos) << info.message;
    EXPECT_EQ(phi_of(d.get(), 1000), before);
    EXPECT_STREQ(rcp_psd_kind_name(RCP_PSD_UNDERSIZE), "undersize");
    EXPECT_STREQ(rcp_unit_name(RCP_UNIT_UM), "um");
    EXPECT_EQ(rcp_psd_kind_name(7), nullptr);
    EXPECT_EQ(rcp_unit_name(-1), nullptr);
}

// The example files of tests/data/psd against what they were drawn from.
TEST(PsdCorpus, ExampleFilesNearTheirSources) {
    const Read t = read_file(data_path("laser_diffraction.csv"));
    ASSERT_EQ(t.status, RCP_SUCCESS) << t.info.message;
    EXPECT_EQ(t.info.rows, 40);
    EXPECT_EQ(t.info.size_min, 0.5);
    EXPECT_EQ(t.info.size_max, 500.0);
    // A bimodal powder (30% lognormal about 8 um, sigma 0.45; 70% about 60 um,
    // sigma 0.55; volume medians), binned into 40 classes, rounded to 0.01%.
    DistPtr ref = make_dist({{8.0 * std::exp(0.5 * 0.45 * 0.45), 0.45, 0.3}, {60.0 * std::exp(0.5 * 0.55 * 0.55), 0.55, 0.7}});
    EXPECT_NEAR(t.phi, phi_of(ref.get(), 16000), 2e-3);
    const Read s = read_file(data_path("sample_diameters.txt"));
    ASSERT_EQ(s.status, RCP_SUCCESS) << s.info.message;
    EXPECT_EQ(s.info.kind, RCP_PSD_SAMPLE);
    EXPECT_EQ(s.info.rows, 2000);
    DistPtr g = make_dist({});
    ASSERT_EQ(rcp_dist_add_gaussian(g.get(), 45.0, 8.0, 1.0), RCP_SUCCESS);
    EXPECT_NEAR(s.phi, phi_of(g.get(), 16000), 3e-3);
}

}  // namespace
