// SPDX-License-Identifier: MIT
// Reading a size-distribution text (the export of a laser-diffraction,
// sieve or image-analysis program) from a memory buffer: which kind of
// table it is, which columns hold what, the unit, and the classes or sample
// it describes. No I/O: the caller supplies the bytes.
//
// What is read without being told (docs/psd-files.md has the table):
//   - per-class tables: lower edge, upper edge, value;
//   - one size column with cumulative undersize (passing, Q3) or oversize
//     (retained, R3), from header words or from a column that runs
//     monotonically between 0 and its full scale;
//   - one size column with a per-class value, when the header says which
//     edge the size is ("lower", "upper");
//   - diameter samples, only when the header says so ("diameter" alone, or
//     with a "count"/"number" column).
// Values in percent (sum or end point near 100) or fractions (near 1), rows
// in either order, separators tab, ';', ',' or blanks, decimal commas where
// the separator is not a comma, metadata lines above the header. Anything
// whose meaning the text does not decide is refused (Status::ambiguous)
// with a message naming the kinds that would decide it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/status.hpp"

namespace rcpack {

// The kinds of table (values fixed: the C API's RCP_PSD_*).
enum class PsdKind : int {
    automatic = 0,    // as a request only: detect it
    classes = 1,      // lower edge, upper edge, value per class
    lower_edges = 2,  // size, value of the class from this size to the next larger
    upper_edges = 3,  // size, value of the class from the next smaller size to this one
    undersize = 4,    // size, cumulative share below it
    oversize = 5,     // size, cumulative share above it
    sample = 6,       // particle diameters [, number weights]
};
constexpr int kPsdKindCount = 7;

// Units of size (values fixed: the C API's RCP_UNIT_*). Sizes with a known
// unit are returned in micrometres.
// phi: the sedimentologists' phi scale, phi = -log2(D / 1 mm).
enum class SizeUnit : int { none = 0, nm = 1, um = 2, mm = 3, phi = 4 };
constexpr int kSizeUnitCount = 5;

// Encodings of the text (values fixed: the C API's RCP_TEXT_*).
enum class TextEncoding : int { utf8 = 0, utf16le = 1, utf16be = 2 };

// Share values within this of their full scale (100 or 1) count as summing
// to it; also the tolerance of a cumulative column's end points. The same
// 0.5% as rcp_dist_add_table.
constexpr double kPsdScaleTolerance = 0.005;

struct PsdData {
    PsdKind kind = PsdKind::automatic;
    SizeUnit unit = SizeUnit::none;  // as stated by the header or assumed
    std::int64_t rows = 0;           // data rows read
    // classes, lower/upper edges, undersize, oversize: edges (ascending, one
    // more than shares) and shares normalised to sum 1 (zero-share classes
    // kept: the table kernel drops those at the ends).
    std::vector<double> edges, shares;
    // sample: diameters and number weights (empty: one particle each; the
    // diameters are then in ascending order, else in the file's).
    std::vector<double> diameters, weights;
    double size_min = 0.0, size_max = 0.0;  // in micrometres if unit is known
    double value_sum = 0.0;    // before normalisation, in the file's scale
    double full_scale = 0.0;   // 100 (percent) or 1 (fractions); sample: 0
    std::int64_t lines_after = 0;  // content lines after the table, left out
    int value_column = 0;          // 1-based (a horizontal table: the row's place); 0: none
    int value_columns = 0;         // columns that could hold the values
    bool horizontal = false;       // sizes across a row, values across the next
    TextEncoding encoding = TextEncoding::utf8;
    char decimal_mark = 0;         // '.' or ',' if a number had a fraction
    char thousands_mark = 0;       // ',' or '.' if a number had a thousands separator
    std::string value_name;        // the value column's header as written
    std::vector<int> candidates;   // list mode: the columns that could hold the values
};

// What the caller decides that the text may not.
struct PsdOptions {
    PsdKind format = PsdKind::automatic;  // automatic: detect
    SizeUnit assumed = SizeUnit::none;    // the unit when the header states none
    int column = 0;                       // the value column, 1-based; 0: decided by the text
    const char* column_name = nullptr;    // or by its header as written
    char decimal_mark = 0;                // 0: decided by the text; '.' or ','
    bool list_columns = false;            // stop once the value column's candidates are known
    // A long list (a diameter sample of one or two columns of numbers) is
    // read by the general reader on its first stream_after content lines
    // and the row after them, and streamed from there: every later row
    // checked against the layout decided and read straight into the
    // numbers kept, with the result and any refusal identical to the
    // general reading's (a row that does not fit, and any refusal, is
    // left to the general reader of the whole text). 0: never streamed.
    // Texts shorter than stream_min_bytes are read by the general reader
    // alone (streaming pays off on long lists only, and a class table of a
    // few hundred lines is not read twice). Tests set small values of both
    // to compare the two readings.
    std::size_t stream_after = 64;
    std::size_t stream_min_bytes = 64 * 1024;
};

// Where and why a text was refused: 1-based line and column (field), 0
// where none applies, and a one-line message (no file name: the caller
// knows it).
// The option that would decide a refusal (values fixed: the C API's
// RCP_PSD_DECIDE_*).
enum class PsdDecide : int { none = 0, format = 1, unit = 2, column = 3, decimal = 4 };

struct PsdDiagnostic {
    std::int64_t line = 0;
    int column = 0;
    // In the reader's words, naming no front end's spelling of an option:
    // where one would decide, the message ends with the words that take it
    // ("Say so") and decide_by and decide_values say which and with what
    // (PsdKind values for the format, SizeUnit for the unit, '.' and ','
    // for the decimal mark, none for a column).
    std::string message;
    std::vector<int> candidates;  // a refusal for several value columns: them, 1-based
    PsdDecide decide_by = PsdDecide::none;
    std::vector<int> decide_values;
};

// Parses text[0..len). format: PsdKind::automatic to detect, else the kind
// the caller asserts (columns are still matched by header words where there
// are some). assumed: the unit when the header states none (SizeUnit::none:
// sizes as they are); a header unit that contradicts it is refused.
// Statuses: ok; bad_format (a malformed row, column or value); ambiguous
// (the meaning is not decided by the text); bad_shares (the values do not
// sum to their full scale); out_of_memory. out is filled only on ok; diag
// always (empty message on ok).
Status parse_psd_text(const char* text, std::size_t len, PsdKind format, SizeUnit assumed, PsdData& out,
                      PsdDiagnostic& diag) noexcept;

// The same with every option. With options.list_columns, out holds only
// candidates (and the reading's layout fields): the columns that could
// hold the values, 1-based, in column order (empty for a diameter sample
// without weights); options.column and column_name are then ignored.
// Statuses as above, and invalid_value for an option out of range.
Status parse_psd_text(const char* text, std::size_t len, const PsdOptions& options, PsdData& out,
                      PsdDiagnostic& diag) noexcept;

// Names used in messages and by the command line's --psd-format and
// --psd-unit ("classes", "lower-edges", ..., "um"); nullptr if out of range.
const char* psd_kind_name(int kind) noexcept;
const char* size_unit_name(int unit) noexcept;

}  // namespace rcpack
