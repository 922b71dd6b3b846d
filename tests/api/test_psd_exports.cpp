// SPDX-License-Identifier: MIT
// Exports as instruments write them, through the public API: UTF-16 with a
// byte-order mark, horizontal tables (Mastersizer 3000), statistics blocks
// after the table, '%' and unit suffixes, thousands separators (Excel in an
// English locale, a German sheet), several samples in one file (a column
// chosen by name or number, or refused naming the candidates), and the phi
// scale of sedimentology. Each corpus file gives its plain twin's phi to
// 1e-12; the options decide what a file does not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "psd_test_util.hpp"
#include "rcpack.h"
#include "test_util.hpp"

namespace {

struct Export {
    const char* file;
    const char* twin;
    int column;  // the value column chosen (0: none)
    int kind, unit;
    int64_t rows, lines_after;
    int horizontal, encoding, decimal_mark, thousands_mark;
};

const Export kExports[] = {
    {"mastersizer3000_horizontal.csv", "plain_powder.csv", 0, RCP_PSD_CLASSES, RCP_UNIT_UM, 40, 0, 1, RCP_TEXT_UTF8, '.', 0},
    {"mastersizer3000_records.csv", "plain_powder.csv", 2, RCP_PSD_CLASSES, RCP_UNIT_UM, 40, 0, 1, RCP_TEXT_UTF8, '.', 0},
    {"mastersizer3000_records.csv", "plain_powder_q.csv", 3, RCP_PSD_CLASSES, RCP_UNIT_UM, 40, 0, 1, RCP_TEXT_UTF8, '.', 0},
    {"mastersizer2000_stats.txt", "plain_powder.csv", 0, RCP_PSD_CLASSES, RCP_UNIT_UM, 40, 8, 0, RCP_TEXT_UTF8, '.', 0},
    {"horiba_la960_utf16.txt", "plain_powder.csv", 0, RCP_PSD_UNDERSIZE, RCP_UNIT_UM, 41, 0, 0, RCP_TEXT_UTF16LE, '.', 0},
    {"utf16be_classes.txt", "plain_powder.csv", 0, RCP_PSD_CLASSES, RCP_UNIT_UM, 40, 0, 0, RCP_TEXT_UTF16BE, '.', 0},
    {"sympatec_stats.csv", "plain_powder.csv", 0, RCP_PSD_UNDERSIZE, RCP_UNIT_UM, 41, 3, 0, RCP_TEXT_UTF8, '.', 0},
    {"percent_suffix.csv", "plain_powder.csv", 0, RCP_PSD_UNDERSIZE, RCP_UNIT_UM, 41, 0, 0, RCP_TEXT_UTF8, '.', 0},
    {"unit_suffix.csv", "plain_powder.csv", 0, RCP_PSD_CLASSES, RCP_UNIT_UM, 40, 0, 0, RCP_TEXT_UTF8, '.', 0},
    {"excel_thousands.csv", "plain_sieve.csv", 0, RCP_PSD_UNDERSIZE, RCP_UNIT_UM, 11, 0, 0, RCP_TEXT_UTF8, '.', ','},
    {"semicolon_thousands.csv", "plain_sieve.csv", 0, RCP_PSD_UNDERSIZE, RCP_UNIT_UM, 11, 0, 0, RCP_TEXT_UTF8, ',', '.'},
    {"two_samples.csv", "plain_powder.csv", 3, RCP_PSD_CLASSES, RCP_UNIT_UM, 40, 0, 0, RCP_TEXT_UTF8, '.', 0},
    {"two_samples.csv", "plain_powder_q.csv", 4, RCP_PSD_CLASSES, RCP_UNIT_UM, 40, 0, 0, RCP_TEXT_UTF8, '.', 0},
    {"gradistat_phi.csv", "plain_sediment.csv", 0, RCP_PSD_UNDERSIZE, RCP_UNIT_PHI, 21, 0, 0, RCP_TEXT_UTF8, '.', 0},
    {"sediment_phi.txt", "plain_sediment.csv", 0, RCP_PSD_OVERSIZE, RCP_UNIT_PHI, 21, 0, 0, RCP_TEXT_UTF8, '.', 0},
};

TEST(PsdExports, EveryStyleGivesTheClassesOfItsPlainTwin) {
    for (const Export& e : kExports) {
        SCOPED_TRACE(std::string(e.file) + " column " + std::to_string(e.column));
        const Read twin = read_file(data_path(e.twin));
        ASSERT_EQ(twin.status, RCP_SUCCESS) << twin.info.message;
        const Read r = read_file_opt(data_path(e.file), options(e.column));
        ASSERT_EQ(r.status, RCP_SUCCESS) << r.info.message;
        EXPECT_EQ(r.info.kind, e.kind) << rcp_psd_kind_name(r.info.kind);
        EXPECT_EQ(r.info.unit, e.unit) << rcp_unit_name(r.info.unit);
        EXPECT_EQ(r.info.rows, e.rows);
        EXPECT_EQ(r.info.lines_after, e.lines_after);
        EXPECT_EQ(r.info.horizontal, e.horizontal);
        EXPECT_EQ(r.info.encoding, e.encoding);
        EXPECT_EQ(r.info.decimal_mark, e.decimal_mark);
        EXPECT_EQ(r.info.thousands_mark, e.thousands_mark);
        EXPECT_EQ(r.info.full_scale, 100.0);
        if (e.column) EXPECT_EQ(r.info.value_column, e.column);
        EXPECT_EQ(r.info.value_columns, e.column ? 2 : 1);
        EXPECT_NE(r.info.value_name[0], '\0');
        EXPECT_NEAR(r.info.size_min, twin.info.size_min, 1e-12 * twin.info.size_min);
        EXPECT_NEAR(r.info.size_max, twin.info.size_max, 1e-12 * twin.info.size_max);
        EXPECT_NEAR(r.phi, twin.phi, 1e-12) << r.phi - twin.phi;
        std::printf("%-32s %d %-9s %-3s %2lld rows, %lld after, phi %.15f (twin %+.1e)\n", e.file, e.column,
                    rcp_psd_kind_name(r.info.kind), rcp_unit_name(r.info.unit), (long long)r.info.rows,
                    (long long)r.info.lines_after, r.phi, r.phi - twin.phi);
    }
}

// The twins differ, so the test above would fail a reader that mixed them up.
TEST(PsdExports, TheTwinsDiffer) {
    const double p = read_file(data_path("plain_powder.csv")).phi, q = read_file(data_path("plain_powder_q.csv")).phi,
                 s = read_file(data_path("plain_sediment.csv")).phi;
    EXPECT_GT(std::fabs(p - q), 1e-3);
    EXPECT_GT(std::fabs(p - s), 1e-3);
}

double mixture_phi(const std::string& file, const rcp_psd_options& opt) {
    DistPtr d = make_dist({{100.0, 0.3, 1.0}});
    rcp_psd_info info = new_info();
    const int s = rcp_dist_add_psd_file_opt(d.get(), data_path(file).c_str(), &opt, 1.0, &info);
    EXPECT_EQ(s, RCP_SUCCESS) << file << ": " << info.message;
    return s == RCP_SUCCESS ? phi_of(d.get(), 16000) : -1.0;
}

// phi of one file alone does not depend on its scale: mixed with a second
// component it does. "1,000" read as 1 would put the sieve curve 1000 times
// too fine.
TEST(PsdExports, ThousandsSeparatorsAreReadAtTheRightScale) {
    const double twin = mixture_phi("plain_sieve.csv", options());
    EXPECT_NEAR(mixture_phi("excel_thousands.csv", options()), twin, 1e-12);
    EXPECT_NEAR(mixture_phi("semicolon_thousands.csv", options()), twin, 1e-12);
    // The curve read 1000 times too fine gives another phi: the check above can fail.
    const std::string wrong = "Sieve (um),Passing (%)\n0.063,0.00\n0.125,0.00\n0.25,1.80\n0.5,6.00\n1,15.10\n"
                              "2,27.80\n4,41.70\n8,53.50\n16,68.10\n31.5,85.60\n63,100.00\n";
    DistPtr d = make_dist({{100.0, 0.3, 1.0}});
    rcp_psd_info info = new_info();
    ASSERT_EQ(rcp_dist_add_psd(d.get(), wrong.data(), (int64_t)wrong.size(), RCP_PSD_AUTO, RCP_UNIT_NONE, 1.0, &info),
              RCP_SUCCESS)
        << info.message;
    EXPECT_GT(std::fabs(phi_of(d.get(), 16000) - twin), 1e-2);
    // Where nothing in the file decides, the caller's decimal mark does.
    const Read a = read_file_opt(data_path("bad_thousands_undecided.csv"), options(0, nullptr, '.'));
    const Read b = read_file_opt(data_path("bad_thousands_undecided.csv"), options(0, nullptr, ','));
    ASSERT_EQ(a.status, RCP_SUCCESS) << a.info.message;
    ASSERT_EQ(b.status, RCP_SUCCESS) << b.info.message;
    EXPECT_EQ(a.info.size_min, 1000.0);
    EXPECT_EQ(b.info.size_min, 1.0);
    EXPECT_EQ(a.info.thousands_mark, ',');
    EXPECT_EQ(b.info.decimal_mark, ',');
    EXPECT_NEAR(a.phi, b.phi, 1e-12);  // one file alone: the same shape
}

TEST(PsdExports, NumbersAreReadOneWayPerFile) {
    struct Case {
        const char* text;
        int status;
        double size_max;  // if read
    } cases[] = {
        {"\"Size\",\"Passing (%)\"\n\"1,000\",\"0.5\"\n\"2,000\",\"100\"\n", RCP_SUCCESS, 2000.0},  // a point elsewhere
        {"\"Size\",\"Passing (%)\"\n\"1,000\",\"0,5\"\n\"2,000\",\"100\"\n", RCP_SUCCESS, 2.0},     // a comma elsewhere
        {"\"Size\",\"Passing (%)\"\n\"1,000\",\"0\"\n\"1,000,000\",\"100\"\n", RCP_SUCCESS, 1e6},   // groups of three
        {"Size;Passing (%)\n1.000;0\n2.000,5;100\n", RCP_SUCCESS, 2000.5},
        {"Size;Passing (%)\n1.000;0,5\n2.000;100\n", RCP_SUCCESS, 2000.0},
        {"Size;Passing (%)\n1.000;0.5\n2.000;100\n", RCP_SUCCESS, 2.0},
        {"Size;Passing (%)\n1.000;0\n2.000;100\n", RCP_EAMBIGUOUS, 0},
        {"Size;Passing (%)\n1.000;0,5\n2.5;100\n", RCP_EFORMAT, 0},  // a comma and a point
        {"\"Size\",\"Passing (%)\"\n\"1,000\",\"0\"\n\"2,000\",\"100\"\n", RCP_EAMBIGUOUS, 0},
        {"Size\tPassing (%)\n1.000\t0\n2.000\t100\n", RCP_SUCCESS, 2.0},  // tabs: '.' is a decimal point
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        const Read r = read_text(c.text);
        EXPECT_EQ(r.status, c.status) << r.info.message;
        if (c.status == RCP_SUCCESS) EXPECT_EQ(r.info.size_max, c.size_max);
    }
}

TEST(PsdExports, Utf16IsDecodedAndItsAbsenceNamed) {
    const Read r = read_file(data_path("horiba_la960_utf16.txt"));
    ASSERT_EQ(r.status, RCP_SUCCESS) << r.info.message;
    EXPECT_EQ(r.info.encoding, RCP_TEXT_UTF16LE);
    // The same bytes without the byte-order mark: refused, naming UTF-16.
    std::string bytes = read_bytes(data_path("horiba_la960_utf16.txt"));
    ASSERT_GT(bytes.size(), 2u);
    const Read no_bom = read_text(bytes.substr(2));
    EXPECT_EQ(no_bom.status, RCP_EFORMAT);
    EXPECT_NE(std::string(no_bom.info.message).find("UTF-16"), std::string::npos) << no_bom.info.message;
    // A lone surrogate is refused with its line.
    const std::string lone("\xFF\xFE" "1\0,\0" "2\0\n\0" "\x00\xD8" "3\0", 14);
    const Read bad = read_text(lone);
    EXPECT_EQ(bad.status, RCP_EFORMAT);
    EXPECT_EQ(bad.info.line, 2) << bad.info.message;
    EXPECT_NE(std::string(bad.info.message).find("surrogate"), std::string::npos) << bad.info.message;
    // UTF-16 BE of a small table equals its UTF-8.
    const std::string utf8 = "Lower (um),Upper (um),Volume (%)\n1,2,40\n2,4,60\n";
    std::string be("\xFE\xFF", 2);
    for (char c : utf8) {
        be += '\0';
        be += c;
    }
    EXPECT_EQ(read_text(be).phi, read_text(utf8).phi);
}

TEST(PsdExports, TheBlockAfterTheTableIsLeftOutAndCounted) {
    const std::string table = "Size (um),Passing (%)\n1,0\n2,40\n4,100\n";
    const Read plain = read_text(table);
    ASSERT_EQ(plain.status, RCP_SUCCESS) << plain.info.message;
    const Read r = read_text(table + "\nD10 (um),1.2\nD50 (um),2.2\nSpan,1.1,-\n");
    ASSERT_EQ(r.status, RCP_SUCCESS) << r.info.message;
    EXPECT_EQ(r.info.lines_after, 3);
    EXPECT_EQ(r.phi, plain.phi);
    EXPECT_EQ(r.info.rows, 3);
    // Between data rows a labelled line is still an error, and a row that
    // starts with a number is a data row, never left out.
    EXPECT_EQ(read_text("Size (um),Passing (%)\n1,0\nD50 (um),2.2\n2,40\n4,100\n").status, RCP_EFORMAT);
    const Read cut = read_text(table + "8,n/a\n");
    EXPECT_EQ(cut.status, RCP_EFORMAT) << cut.info.message;
    EXPECT_EQ(cut.info.line, 5) << cut.info.message;
}

TEST(PsdExports, SuffixesAreReadWhereTheyBelong) {
    const Read ref = read_text("Size (um),Passing (%)\n1,0\n2,40\n4,100\n");
    EXPECT_EQ(read_text("Size,Passing\n1 um,0%\n2 um,40%\n4 um,100%\n").phi, ref.phi);
    const Read mm = read_text("Size,Passing\n1 mm,0\n2 mm,40\n4 mm,100\n");
    EXPECT_EQ(mm.info.unit, RCP_UNIT_MM);
    EXPECT_EQ(mm.info.size_max, 4000.0);
    struct Case {
        const char* text;
        int status;
        const char* says;
    } cases[] = {
        {"Size,Passing\n1 um,0\n2 mm,40\n4 um,100\n", RCP_EFORMAT, "'2 mm' is in mm, but line 2 in um"},
        {"Size (mm),Passing\n1 um,0\n2 um,40\n4 um,100\n", RCP_EFORMAT, "but the header says mm"},
        {"Size,Passing\n1%,0\n2%,40\n4%,100\n", RCP_EFORMAT, "a size with a % sign"},
        {"Size,Passing\n1,0 um\n2,40 um\n4,100 um\n", RCP_EFORMAT, "a value with a unit of size"},
        {"Size,Passing\n1,0%\n2,0.4%\n4,1%\n", RCP_ESHARES, "written with a % sign"},
        {"Size,Passing\n1,0\n2,40 parsecs\n4,100\n", RCP_EFORMAT, "is not a number"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        const Read r = read_text(c.text);
        EXPECT_EQ(r.status, c.status) << r.info.message;
        EXPECT_NE(std::string(r.info.message).find(c.says), std::string::npos) << r.info.message;
    }
}

std::vector<int> columns_of(const std::string& file, int* status = nullptr) {
    int count = -1;
    rcp_psd_info info = new_info();
    int s = rcp_psd_file_columns(data_path(file).c_str(), nullptr, nullptr, 0, &count, &info);
    std::vector<int> cols(count > 0 ? count : 0);
    if (s == RCP_SUCCESS && count > 0)
        s = rcp_psd_file_columns(data_path(file).c_str(), nullptr, cols.data(), count, &count, &info);
    if (status) *status = s;
    return s == RCP_SUCCESS ? cols : std::vector<int>{};
}

TEST(PsdExports, SeveralSamplesAreRefusedUntilOneIsChosen) {
    const Read both = read_file(data_path("two_samples.csv"));
    EXPECT_EQ(both.status, RCP_EAMBIGUOUS);
    EXPECT_EQ(both.info.value_columns, 2);
    const std::string msg = both.info.message;
    EXPECT_NE(msg.find("columns 3 ('Sample A (%)') and 4 ('Sample B (%)') could each hold"), std::string::npos) << msg;
    EXPECT_NE(msg.find("choose one with column (a number) or column_name"), std::string::npos) << msg;
    EXPECT_EQ(both.info.decide_by, RCP_PSD_DECIDE_COLUMN);
    EXPECT_EQ(read_file_opt(data_path("two_samples.csv"), options(0, "Sample A (%)")).phi,
              read_file_opt(data_path("two_samples.csv"), options(3)).phi);
    EXPECT_EQ(read_file_opt(data_path("two_samples.csv"), options(0, " Sample B (%) ")).phi,
              read_file_opt(data_path("two_samples.csv"), options(4)).phi);
    EXPECT_EQ(columns_of("two_samples.csv"), (std::vector<int>{3, 4}));
    EXPECT_EQ(columns_of("mastersizer3000_records.csv"), (std::vector<int>{2, 3}));
    EXPECT_EQ(columns_of("plain_powder.csv"), (std::vector<int>{3}));
    EXPECT_EQ(columns_of("horiba_la_undersize.csv"), (std::vector<int>{3}));
    int s = 0;
    EXPECT_TRUE(columns_of("sample_diameters.txt", &s).empty());
    EXPECT_EQ(s, RCP_SUCCESS);
    columns_of("bad_mesh.csv", &s);
    EXPECT_EQ(s, RCP_EFORMAT);
    const Read rec = read_file(data_path("mastersizer3000_records.csv"));
    EXPECT_EQ(rec.status, RCP_EAMBIGUOUS);
    EXPECT_NE(std::string(rec.info.message).find("rows 2 (line 8"), std::string::npos) << rec.info.message;
    const Read by_name = read_file_opt(data_path("mastersizer3000_records.csv"), options(0, "Volume In (%) - Q-1 record 2"));
    ASSERT_EQ(by_name.status, RCP_SUCCESS) << by_name.info.message;
    EXPECT_EQ(by_name.info.value_column, 3);
    EXPECT_STREQ(by_name.info.value_name, "Volume In (%) - Q-1 record 2");
    // Choices the table cannot honour.
    struct Case {
        rcp_psd_options opt;
        const char* file;
        int status;
        const char* says;
    } cases[] = {
        {options(1), "two_samples.csv", RCP_EFORMAT, "column 1 ('Lower (um)') holds the sizes"},
        {options(7), "two_samples.csv", RCP_EFORMAT, "there is no column 7: the table has 4"},
        {options(0, "Sample C (%)"), "two_samples.csv", RCP_EFORMAT, "no column of the table is named 'Sample C (%)'"},
        {options(1), "mastersizer3000_records.csv", RCP_EFORMAT, "holds the sizes"},
        {options(4), "mastersizer3000_records.csv", RCP_EFORMAT, "there is no row 4"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.says);
        const Read r = read_file_opt(data_path(c.file), c.opt);
        EXPECT_EQ(r.status, c.status) << r.info.message;
        EXPECT_NE(std::string(r.info.message).find(c.says), std::string::npos) << r.info.message;
    }
    // A column chosen in a one-sample file: the same reading.
    EXPECT_EQ(read_file_opt(data_path("plain_powder.csv"), options(3)).phi, read_file(data_path("plain_powder.csv")).phi);
}

TEST(PsdExports, HorizontalTablesReadAsTheirVerticalTwins) {
    const std::string vertical = "Size (um),Volume below (%)\n1,0\n2,25\n4,70\n8,100\n";
    const Read v = read_text(vertical);
    ASSERT_EQ(v.status, RCP_SUCCESS) << v.info.message;
    // Sizes at the edges with a cumulative row; descending too.
    EXPECT_EQ(read_text("Size (um),1,2,4,8\nVolume below (%),0,25,70,100\n").phi, v.phi);
    EXPECT_EQ(read_text("Size (um);8;4;2;1\nVolume below (%);100;70;25;0\n").phi, v.phi);
    // N + 1 edges with N class values.
    const Read h = read_text("Name,x\nSize Classes (um),1,2,4,8\nVolume In (%),25,45,30\n");
    ASSERT_EQ(h.status, RCP_SUCCESS) << h.info.message;
    EXPECT_EQ(h.phi, v.phi);
    EXPECT_EQ(h.info.horizontal, 1);
    EXPECT_EQ(h.info.value_column, 2);
    // A class row beside a cumulative row: the cumulative one is read.
    EXPECT_EQ(read_text("Size Classes (um),1,2,4,8\nVolume In (%),25,45,30\nVolume Below (%),0,25,70,100\n").phi, v.phi);
    // Refusals name the row and the column of the file.
    const Read neg = read_text("Size Classes (um),1,2,4,8\nVolume In (%),25,-45,30\n");
    EXPECT_EQ(neg.status, RCP_EFORMAT);
    EXPECT_NE(std::string(neg.info.message).find("line 2 ('Volume In (%)'), column 3: a value must be >= 0"),
              std::string::npos)
        << neg.info.message;
    EXPECT_EQ(neg.info.line, 2);
    EXPECT_EQ(neg.info.column, 3);
    const Read order = read_text("Size Classes (um),1,4,2,8\nVolume In (%),25,45,30\n");
    EXPECT_EQ(order.status, RCP_EFORMAT);
    EXPECT_NE(std::string(order.info.message).find("must rise or fall"), std::string::npos) << order.info.message;
}

TEST(PsdExports, ThePhiScale) {
    // phi = -log2(D / mm): 2 phi is 250 um, -1 phi is 2 mm.
    const Read r = read_text("phi,Cumulative finer (%)\n2,0\n1,30\n0,60\n-1,100\n");
    ASSERT_EQ(r.status, RCP_SUCCESS) << r.info.message;
    EXPECT_EQ(r.info.unit, RCP_UNIT_PHI);
    EXPECT_EQ(r.info.size_min, 250.0);
    EXPECT_EQ(r.info.size_max, 2000.0);
    EXPECT_EQ(r.phi, read_text("Size (um),Cumulative finer (%)\n250,0\n500,30\n1000,60\n2000,100\n").phi);
    // The Greek letter names it too; a caller's unit decides a headerless file.
    EXPECT_EQ(read_text("\xCF\x86,Cumulative finer (%)\n2,0\n1,30\n0,60\n-1,100\n").phi, r.phi);
    EXPECT_EQ(read_text("2,0\n1,30\n0,60\n-1,100\n", RCP_PSD_UNDERSIZE, RCP_UNIT_PHI).phi, r.phi);
    EXPECT_EQ(read_text("Size,Finer\n2,0\n1,30\n0,60\n-1,100\n", RCP_PSD_UNDERSIZE, RCP_UNIT_PHI).phi, r.phi);
    // Without a format, what unnamed columns hold is read from values that
    // run the other way on the phi scale: refused, not guessed.
    EXPECT_EQ(read_text("2,0\n1,30\n0,60\n-1,100\n", RCP_PSD_AUTO, RCP_UNIT_PHI).status, RCP_EAMBIGUOUS);
    EXPECT_EQ(read_text("A,B\n1,0\n2,40\n3,100\n", RCP_PSD_AUTO, RCP_UNIT_PHI).status, RCP_EAMBIGUOUS);
    // Only columns of sizes are on the phi scale: a count "per phi" is a count.
    EXPECT_EQ(read_text("Diameter (um),Count per phi\n10,5\n20,3\n30,1\n").phi,
              read_text("Diameter (um),Count\n10,5\n20,3\n30,1\n").phi);
    // A size column that states no unit is not taken for phi: its negative
    // values are refused as sizes.
    EXPECT_EQ(read_text("Size,Cumulative finer (%)\n2,0\n1,30\n0,60\n-1,100\n").status, RCP_EFORMAT);
}

// Cases found by review: each was read as something other than it holds.
TEST(PsdExports, ReviewedCornerCases) {
    // Metadata with a size word and numbers is not the horizontal table.
    EXPECT_EQ(read_text("Sample Name,P-3\nSize Range (um),0.02,2000\nRecord Number,1\nSize Classes (um),1,2,4,8\n"
                        "Volume In (%),20,30,50\n").phi,
              read_text("Size Classes (um),1,2,4,8\nVolume In (%),20,30,50\n").phi);
    // Mesh numbers across a row are no more sizes than down a column.
    const Read mesh = read_text("Mesh,10,20,40\nVolume (%),50,50\n");
    EXPECT_EQ(mesh.status, RCP_EFORMAT) << mesh.info.message;
    // Value rows of two widths, neither a cumulative row beside classes: two samples.
    const std::string mixed = "Size (um),1,2,4,8\nVolume A (%),20,30,50\nVolume B (%),0,20,30,50\n";
    const Read m = read_text(mixed);
    EXPECT_EQ(m.status, RCP_EAMBIGUOUS) << m.info.message;
    EXPECT_EQ(m.info.value_columns, 2);
    DistPtr d = make_dist({});
    rcp_psd_info info = new_info();
    rcp_psd_options o = options(3);  // row B, its sizes as upper edges (B's first value is 0)
    o.format = RCP_PSD_UPPER_EDGES;
    ASSERT_EQ(rcp_dist_add_psd_opt(d.get(), mixed.data(), (int64_t)mixed.size(), &o, 1.0, &info), RCP_SUCCESS)
        << info.message;
    EXPECT_EQ(info.kind, RCP_PSD_UPPER_EDGES);
    // A row of values of another width under the table is refused, not left out.
    EXPECT_EQ(read_text("Size (um),1,2,4,8\nVolume A (%),20,30,50\nVolume B (%),60,40\n").status, RCP_EFORMAT);
    // A chosen column keeps its name where the header has more fields than the rows.
    const Read named = read_file_opt(data_path("two_samples.csv"), options(4));
    const std::string extra = "Lower (um),Upper (um),Sample A (%),Sample B (%),Note\n1,2,50,10\n2,4,50,90\n";
    DistPtr e = make_dist({});
    rcp_psd_info ei = new_info();
    o = options(4);
    ASSERT_EQ(rcp_dist_add_psd_opt(e.get(), extra.data(), (int64_t)extra.size(), &o, 1.0, &ei), RCP_SUCCESS) << ei.message;
    EXPECT_STREQ(ei.value_name, "Sample B (%)");
    EXPECT_STREQ(named.info.value_name, "Sample B (%)");
    // Columns of sizes known only by their place stay when a column is chosen.
    DistPtr f = make_dist({});
    rcp_psd_info fi = new_info();
    const std::string sample = "10\t3\n20\t1\n30\t5\n";
    o = options(2);
    o.format = RCP_PSD_SAMPLE;
    ASSERT_EQ(rcp_dist_add_psd_opt(f.get(), sample.data(), (int64_t)sample.size(), &o, 1.0, &fi), RCP_SUCCESS);
    EXPECT_EQ(fi.size_min, 10.0);
    EXPECT_EQ(phi_of(f.get(), 16000), read_text(sample, RCP_PSD_SAMPLE).phi);
    o = options(3);
    const std::string three = "1,2,40\n2,4,60\n";
    DistPtr g = make_dist({});
    ASSERT_EQ(rcp_dist_add_psd_opt(g.get(), three.data(), (int64_t)three.size(), &o, 1.0, &fi), RCP_SUCCESS)
        << fi.message;
    EXPECT_EQ(phi_of(g.get(), 16000), read_text(three).phi);
    // Rows after the table that are data without a number for their size
    // (the pan, "<0.063") are refused, not left out as statistics.
    EXPECT_EQ(read_text("Lower (mm),Upper (mm),Mass (%)\n0.063,0.125,40\n0.125,0.25,59.6\n<0.063,0.063,0.4\n").status,
              RCP_EFORMAT);
    EXPECT_EQ(read_text("Opening (mm),Cumulative retained (%)\n0.25,100\n0.5,60\n1,0\nPan,100\n").status,
              RCP_EFORMAT);
    // One unit a column: a size without one beside sizes with one is refused.
    EXPECT_EQ(read_text("Size,Passing\n1,0\n2 um,40\n4 um,100\n").status, RCP_EFORMAT);
}

// A refusal that an option would decide says which and with what, the
// reader's words apart from this API's spelling (each front end adds its own).
TEST(PsdExports, RefusalsSayWhatWouldDecideThem) {
    struct Case {
        const char* text;
        int by;
        std::vector<int> values;
        const char* spelled;
    } cases[] = {
        {"Size (um),Volume (%)\n1,20\n2,80\n", RCP_PSD_DECIDE_FORMAT, {RCP_PSD_LOWER_EDGES, RCP_PSD_UPPER_EDGES},
         " with format RCP_PSD_LOWER_EDGES or RCP_PSD_UPPER_EDGES"},
        {"1\n2\n3\n", RCP_PSD_DECIDE_FORMAT, {RCP_PSD_SAMPLE}, " with format RCP_PSD_SAMPLE"},
        {"\"Size\",\"Passing\"\n\"1,000\",0\n\"2,000\",100\n", RCP_PSD_DECIDE_DECIMAL, {'.', ','},
         " with decimal_mark '.' or ','"},
        {"lower,upper,A %,B %\n1,2,50,40\n2,4,50,60\n", RCP_PSD_DECIDE_COLUMN, {},
         " with column (a number) or column_name"},
        {"lower,upper,percent\n1,2,50\n2,4,49\n", RCP_PSD_DECIDE_NONE, {}, ""},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        const Read r = read_text(c.text);
        ASSERT_NE(r.status, RCP_SUCCESS);
        EXPECT_EQ(r.info.decide_by, c.by) << r.info.message;
        EXPECT_EQ(std::vector<int>(r.info.decide_values, r.info.decide_values + r.info.n_decide_values), c.values);
        const std::string msg = r.info.message;
        EXPECT_EQ(msg.substr(r.info.message_base), c.spelled) << msg;
        EXPECT_EQ(msg.find("--psd"), std::string::npos) << msg;
    }
}

// A caller compiled against version 1 of rcp_psd_info gets nothing written
// past it; options are checked.
TEST(PsdExports, StructVersionsAndOptionChecks) {
    struct {
        rcp_psd_info info;
    } big;
    std::memset(&big, 0x5a, sizeof big);
    big.info.struct_size = RCPACK_PSD_INFO_SIZE_V1;
    DistPtr d = make_dist({});
    const std::string text = read_bytes(data_path("plain_powder.csv"));
    ASSERT_EQ(rcp_dist_add_psd(d.get(), text.data(), (int64_t)text.size(), 0, 0, 1.0, &big.info), RCP_SUCCESS);
    const unsigned char* p = reinterpret_cast<const unsigned char*>(&big.info);
    for (std::size_t i = RCPACK_PSD_INFO_SIZE_V1; i < sizeof big.info; ++i) ASSERT_EQ(p[i], 0x5a) << i;
    rcp_psd_info info = new_info();
    const double before = phi_of(d.get(), 1000);
    rcp_psd_options o = options(3, "Sample A (%)");
    EXPECT_EQ(rcp_dist_add_psd_opt(d.get(), text.data(), (int64_t)text.size(), &o, 1.0, &info), RCP_EINVAL);
    o = options(-1);
    EXPECT_EQ(rcp_dist_add_psd_opt(d.get(), text.data(), (int64_t)text.size(), &o, 1.0, &info), RCP_EINVAL);
    o = options(0, nullptr, ';');
    EXPECT_EQ(rcp_dist_add_psd_opt(d.get(), text.data(), (int64_t)text.size(), &o, 1.0, &info), RCP_EINVAL);
    o = options();
    o.struct_size = 8;
    EXPECT_EQ(rcp_dist_add_psd_opt(d.get(), text.data(), (int64_t)text.size(), &o, 1.0, &info), RCP_EINVAL);
    EXPECT_EQ(phi_of(d.get(), 1000), before);
    DistPtr d2 = make_dist({{1.0, 0.5, 1.0}});
    const double alone = phi_of(d2.get(), 1000);
    EXPECT_EQ(rcp_dist_add_psd_opt(d2.get(), text.data(), (int64_t)text.size(), nullptr, 1.0, &info), RCP_SUCCESS);
    EXPECT_NE(phi_of(d2.get(), 1000), alone);
    int count = 0;
    EXPECT_EQ(rcp_psd_columns(text.data(), (int64_t)text.size(), nullptr, nullptr, 1, &count, &info), RCP_ENULL);
    EXPECT_EQ(rcp_psd_columns(text.data(), (int64_t)text.size(), nullptr, nullptr, 0, nullptr, &info), RCP_ENULL);
    EXPECT_EQ(rcp_psd_columns(text.data(), -1, nullptr, nullptr, 0, &count, &info), RCP_EINVAL);
    EXPECT_EQ(rcp_psd_file_columns("/nonexistent/file.csv", nullptr, nullptr, 0, &count, &info), RCP_EIO);
}

}  // namespace
