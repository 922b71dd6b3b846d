// SPDX-License-Identifier: MIT
// Reading a size-distribution text (see psd_text.hpp).
//
// Steps: the encoding (UTF-16 with a byte-order mark decoded to UTF-8);
// lines (BOM, CRLF/CR/LF, comments and blank lines dropped); for each
// candidate separator the fields of every line and which rows are numeric;
// a horizontal table (sizes across a labelled row, values across the next)
// if one reading has it, else the vertical table: the header (the last
// non-numeric line before the last data row: everything between must be
// data of one width), the lines after the table (a statistics block, each
// line labelled in its first field) left out, and how well the header
// fits; the best-fitting separator; the decimal mark and the thousands
// separator, one for the whole file; column roles from the header words;
// the candidates for the value column and the one chosen; the kind (from
// the roles, else from the columns' values, else refused); the classes or
// the sample. A long list of one or two columns of numbers is read on its
// first lines this way and streamed from there (read_long_list), with the
// same result; a sample without weights is sorted once (sort_sizes).
#include "psd/psd_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <string_view>
#include <utility>

namespace rcpack {
namespace {

using std::string_view;

struct Line {
    std::int64_t number;
    string_view text;
};

struct Field {
    string_view text;
    bool quoted = false;
};

enum Sep : int { kTab = 0, kSemicolon, kComma, kBlank, kSepCount };
constexpr char kSepChar[kSepCount] = {'\t', ';', ',', ' '};
constexpr const char* kSepName[kSepCount] = {"tab", "';'", "','", "blanks"};

struct Refusal {
    Status status;
};

[[noreturn]] void refuse(PsdDiagnostic& diag, Status s, std::int64_t line, int column, const char* fmt, ...)
    __attribute__((format(printf, 5, 6)));

void refuse(PsdDiagnostic& diag, Status s, std::int64_t line, int column, const char* fmt, ...) {
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    std::vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    diag.line = line;
    diag.column = column;
    // Every message that has a line starts with it.
    if (line > 0 && std::strncmp(msg, "line", 4) != 0)
        diag.message = "line " + std::to_string(line) + (std::strncmp(msg, "column", 6) == 0 ? ", " : ": ") + msg;
    else
        diag.message = msg;
    throw Refusal{s};
}

// The option that would decide a refusal, and its values (the C API spells
// them; each front end in its own words): set just before refuse().
void decided_by(PsdDiagnostic& diag, PsdDecide by, std::initializer_list<int> values) {
    diag.decide_by = by;
    diag.decide_values.assign(values.begin(), values.end());
}

constexpr std::initializer_list<int> kAllFormats = {1, 2, 3, 4, 5, 6};

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

string_view trim(string_view s) {
    while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
    return s;
}

// A text shown in a message: at most 40 bytes, control characters as '?'.
std::string shown(string_view s) {
    std::string out;
    for (char c : s.substr(0, 40)) out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? '?' : c;
    if (s.size() > 40) out += "...";
    return out;
}

// ---- Encoding ---------------------------------------------------------------

void put_utf8(std::string& out, std::uint32_t c) {
    if (c < 0x80) {
        out += static_cast<char>(c);
    } else if (c < 0x800) {
        out += static_cast<char>(0xC0 | (c >> 6));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        out += static_cast<char>(0xE0 | (c >> 12));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (c >> 18));
        out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    }
}

// UTF-16 (after its byte-order mark) to UTF-8. Line numbers are counted as
// the decoded text's, so a refusal names the line an editor shows.
void decode_utf16(const char* s, std::size_t n, bool big_endian, std::string& out, PsdDiagnostic& diag) {
    const char* name = big_endian ? "UTF-16 BE" : "UTF-16 LE";
    std::int64_t line = 1;
    out.reserve(n / 2 + 1);
    auto unit = [&](std::size_t i) {
        const unsigned char a = static_cast<unsigned char>(s[i]), b = static_cast<unsigned char>(s[i + 1]);
        return static_cast<std::uint32_t>(big_endian ? (a << 8 | b) : (b << 8 | a));
    };
    std::size_t i = 2;
    for (; i + 1 < n; i += 2) {
        std::uint32_t c = unit(i);
        if (c >= 0xD800 && c <= 0xDBFF) {
            const std::uint32_t lo = i + 3 < n ? unit(i + 2) : 0;
            if (!(lo >= 0xDC00 && lo <= 0xDFFF))
                refuse(diag, Status::bad_format, line, 0,
                       "line %lld: a lone UTF-16 surrogate (0x%04X): the %s text is damaged", (long long)line,
                       (unsigned)c, name);
            c = 0x10000 + ((c - 0xD800) << 10) + (lo - 0xDC00);
            i += 2;
        } else if (c >= 0xDC00 && c <= 0xDFFF) {
            refuse(diag, Status::bad_format, line, 0, "line %lld: a lone UTF-16 surrogate (0x%04X): the %s text is damaged",
                   (long long)line, (unsigned)c, name);
        }
        if (c == 0)
            refuse(diag, Status::bad_format, line, 0, "line %lld: a NUL character: not a text file", (long long)line);
        if (c == '\n' || (c == '\r' && !(i + 3 < n && unit(i + 2) == '\n'))) ++line;
        put_utf8(out, c);
    }
    if (i < n)
        refuse(diag, Status::bad_format, line, 0,
               "line %lld: the text has a %s byte-order mark but an odd number of bytes (%zu): cut short?",
               (long long)line, name, n);
}

// ---- Lines and fields ---------------------------------------------------------

// Lines at LF, CRLF or CR, the line numbers as an editor shows them. A
// UTF-8 byte-order mark is skipped; a NUL byte refuses the text.
std::vector<Line> split_lines(const char* s, std::size_t n, PsdDiagnostic& diag) {
    std::vector<Line> lines;
    std::size_t i = n >= 3 && std::memcmp(s, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0, start = i;
    std::int64_t number = 1;
    for (; i < n; ++i) {
        const char c = s[i];
        if (c == '\0')
            refuse(diag, Status::bad_format, number, 0,
                   "line %lld: a NUL byte: not a text file (UTF-16 without a byte-order mark? save it as UTF-8, or "
                   "as UTF-16 with one)", (long long)number);
        if (c == '\n' || c == '\r') {
            lines.push_back({number, string_view(s + start, i - start)});
            if (c == '\r' && i + 1 < n && s[i + 1] == '\n') ++i;
            ++number;
            start = i + 1;
        }
    }
    if (start < n) lines.push_back({number, string_view(s + start, n - start)});
    // Content lines only: not blank, not a '#' comment.
    std::vector<Line> content;
    for (const Line& l : lines) {
        const string_view t = trim(l.text);
        if (!t.empty() && t.front() != '#') content.push_back({l.number, t});
    }
    return content;
}

// The fields of a line. Quotes ("...", with "" inside) protect separators;
// trailing empty fields (a separator at the end of the line) are dropped.
std::vector<Field> split_fields(string_view line, Sep sep) {
    std::vector<Field> out;
    const char sc = kSepChar[sep];
    std::size_t i = 0;
    const std::size_t n = line.size();
    auto at_sep = [&](std::size_t k) { return sep == kBlank ? is_blank(line[k]) : line[k] == sc; };
    while (i <= n) {
        if (sep == kBlank) {
            while (i < n && is_blank(line[i])) ++i;
            if (i == n) break;
        } else {
            while (i < n && is_blank(line[i]) && line[i] != sc) ++i;
        }
        Field f;
        const std::size_t begin = i;
        if (i < n && line[i] == '"') {
            std::size_t j = i + 1;
            while (j < n && !(line[j] == '"' && !(j + 1 < n && line[j + 1] == '"'))) j += line[j] == '"' ? 2 : 1;
            if (j < n) {  // closed: only blanks may follow before the separator
                std::size_t k = j + 1;
                while (k < n && is_blank(line[k]) && !at_sep(k)) ++k;
                if (sep == kBlank ? (k == n || is_blank(line[k])) : (k == n || line[k] == sc)) {
                    f.text = line.substr(i + 1, j - i - 1);
                    f.quoted = true;
                    i = k;
                }
            }
        }
        if (!f.quoted) {
            while (i < n && !at_sep(i)) ++i;
            f.text = trim(line.substr(begin, i - begin));
        }
        out.push_back(f);
        if (i >= n) break;
        ++i;  // past the separator
        if (sep != kBlank && i == n) out.push_back(Field{});  // "a,b," ends with an empty field
    }
    while (!out.empty() && out.back().text.empty() && !out.back().quoted) out.pop_back();
    return out;
}

// ---- Numbers -------------------------------------------------------------------

// A field read as a number in each of the two ways of writing one: with a
// decimal point (',' then groups thousands) or with a decimal comma ('.'
// then groups thousands). Which one the file uses is decided for the whole
// file (decide_marks). A '%' suffix, or a unit of size after the number
// ("12.5 um"), is kept apart.
struct Cell {
    double point = 0.0, comma = 0.0;  // the values in the two readings
    bool ok_point = false, ok_comma = false;
    bool has_point = false, has_comma = false;
    bool pct = false;
    SizeUnit unit = SizeUnit::none;   // a unit suffix
    bool numeric() const { return ok_point || ok_comma; }
    bool differ() const { return ok_point && ok_comma && point != comma; }
};

// from_chars of s, with a leading '+' allowed; finite only.
bool read_double(const char* b, const char* e, double& v) {
    if (b < e && *b == '+') {
        if (b + 1 < e && (b[1] == '-' || b[1] == '+')) return false;
        ++b;
    }
    const auto r = std::from_chars(b, e, v, std::chars_format::general);
    return r.ec == std::errc() && r.ptr == e && std::isfinite(v);
}

// Whether s[0..n) (after its sign) is an integer part written with thousands
// separators g: 1 to 3 digits, not a leading 0, then groups of exactly 3.
bool grouped(const char* s, std::size_t n, char g) {
    std::size_t i = 0;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t first = i;
    while (i < n && is_digit(s[i])) ++i;
    if (i == first || i - first > 3 || s[first] == '0' || i == n) return false;  // needs a separator
    while (i < n) {
        if (s[i] != g) return false;
        const std::size_t g0 = ++i;
        while (i < n && is_digit(s[i])) ++i;
        if (i - g0 != 3) return false;
    }
    return true;
}

// One reading: dec is the decimal mark, grp the thousands separator.
bool read_with(const char* s, std::size_t n, char dec, char grp, double& v) {
    char buf[64];
    const char* d = static_cast<const char*>(std::memchr(s, dec, n));
    if (d && std::memchr(d + 1, dec, n - static_cast<std::size_t>(d - s) - 1)) return false;  // two decimal marks
    const std::size_t int_end = d ? static_cast<std::size_t>(d - s) : n;
    const bool has_grp = std::memchr(s, grp, n) != nullptr;
    if (has_grp) {
        if (std::memchr(s, 'e', n) || std::memchr(s, 'E', n)) return false;
        if (d && std::memchr(d, grp, n - int_end)) return false;  // a separator after the decimal mark
        if (!grouped(s, int_end, grp)) return false;
    }
    if (dec == ',' && d) {  // a decimal comma needs digits on both sides
        const std::size_t k = int_end;
        if (k == 0 || k + 1 == n || !is_digit(s[k - 1]) || !is_digit(s[k + 1])) return false;
    }
    std::size_t m = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (s[i] == grp) continue;
        buf[m++] = s[i] == dec ? '.' : s[i];
    }
    return read_double(buf, buf + m, v);
}

SizeUnit suffix_unit(string_view w) {
    if (w == "nm") return SizeUnit::nm;
    if (w == "um" || w == "\xC2\xB5m" || w == "\xCE\xBCm" || w == "\xB5m" || w == "micron" || w == "microns")
        return SizeUnit::um;
    if (w == "mm") return SizeUnit::mm;
    return SizeUnit::none;
}

// points_group: whether '.' may be a thousands separator (in ';' files, the
// separator of the locales that write decimal commas); elsewhere a '.' is a
// decimal point. A ',' may be either in every file.
bool parse_cell(const Field& f, bool points_group, Cell& c) {
    c = Cell{};
    string_view t = trim(f.text);
    if (t.empty() || t.size() >= 64) return false;
    if (t.back() == '%') {
        c.pct = true;
        t = trim(t.substr(0, t.size() - 1));
    } else {
        std::size_t k = t.size();
        while (k > 0 && (std::isalpha(static_cast<unsigned char>(t[k - 1])) || static_cast<unsigned char>(t[k - 1]) >= 0x80))
            --k;
        if (k > 0 && k < t.size()) {
            c.unit = suffix_unit(t.substr(k));
            if (c.unit == SizeUnit::none) return false;
            t = trim(t.substr(0, k));
        }
    }
    if (t.empty() || !std::any_of(t.begin(), t.end(), is_digit)) return false;
    c.has_point = t.find('.') != string_view::npos;
    c.has_comma = t.find(',') != string_view::npos;
    c.ok_point = read_with(t.data(), t.size(), '.', ',', c.point);
    c.ok_comma = (points_group || !c.has_point) && read_with(t.data(), t.size(), ',', '.', c.comma);
    return c.numeric();
}

// A label (of a statistics line, or of a horizontal table's row): a text
// that does not start as a number does, so that a broken data row ("8,n/a")
// is never taken for one.
bool is_label(const Field& f) {
    const string_view t = trim(f.text);
    if (t.empty() || is_digit(t[0]) || std::strchr("+-.,<>", t[0]) || t.rfind("\xE2\x89\xA4", 0) == 0 ||
        t.rfind("\xE2\x89\xA5", 0) == 0)  // also not "<0.063", ">63" or their Unicode signs
        return false;
    // Nor the rows of a sieve analysis that have no number for a size: the
    // pan below the finest sieve, or a value that is missing.
    std::string low;
    for (char c : t) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* w : {"pan", "receiver", "receptacle", "fines", "bottom", "nan", "n/a", "na", "none", "null"})
        if (low == w) return false;
    return true;
}

struct Row {
    std::int64_t line;
    std::vector<Field> fields;
    std::vector<Cell> cells;
    std::vector<double> values;  // once the decimal mark is decided
    std::vector<int> field_no;   // a transposed table: the field of each value, 1-based
    int first_bad = -1;  // first non-numeric field, -1 if numeric
    int n_numbers = 0;   // fields that are numbers
    bool numeric() const { return first_bad < 0 && !fields.empty(); }
    // A row labelled in its first field: a text there, numbers after it.
    bool labelled() const {
        return first_bad == 0 && is_label(fields[0]) && n_numbers == static_cast<int>(fields.size()) - 1;
    }
};

// The table as one separator reads it.
struct Layout {
    Sep sep;
    std::vector<Row> rows;  // content lines (a horizontal table: its header and rows, transposed)
    bool ok = false;
    std::int64_t header = -1;      // index into rows of the header line, -1: none
    std::size_t ncols = 0;         // fields per data row
    std::size_t n_data = 0;        // data rows
    std::int64_t lines_after = 0;  // content lines after the table, left out
    std::vector<Field> header_fields;
    bool header_fits = false;      // the header has one field per column
    bool used_decimal_comma = false;
    std::size_t numeric_rows = 0;  // for choosing which error to report
    std::size_t numbers = 0;       // fields that are numbers, all rows
    PsdDiagnostic error;
    Status error_status = Status::bad_format;
    // Per column: its number as the caller names it (1-based), and for a
    // horizontal table the line of its row and a role the layout imposes.
    bool horizontal = false;
    std::vector<int> col_no;
    std::vector<std::int64_t> col_line;
    std::vector<int> col_role;  // -1: from the header words
    std::vector<char> col_in_um;  // sizes already converted from phi
    char decimal_mark = 0, thousands_mark = 0;
    std::size_t first_row() const { return static_cast<std::size_t>(header + 1); }
};

void number_columns(Layout& L) {
    L.col_no.resize(L.ncols);
    for (std::size_t c = 0; c < L.ncols; ++c) L.col_no[c] = static_cast<int>(c) + 1;
    L.col_line.assign(L.ncols, 0);
    L.col_role.assign(L.ncols, -1);
    L.col_in_um.assign(L.ncols, 0);
}

Row read_row(const Line& line, Sep sep) {
    Row r{line.number, split_fields(line.text, sep), {}, {}, {}, -1, 0};
    r.cells.resize(r.fields.size());
    for (std::size_t i = 0; i < r.fields.size(); ++i) {
        if (!parse_cell(r.fields[i], sep == kSemicolon, r.cells[i])) {
            if (r.first_bad < 0) r.first_bad = static_cast<int>(i);
        } else {
            ++r.n_numbers;
        }
    }
    return r;
}

Layout read_layout(const std::vector<Line>& lines, Sep sep) {
    Layout L;
    L.sep = sep;
    for (const Line& line : lines) {
        Row r = read_row(line, sep);
        for (const Cell& c : r.cells) L.used_decimal_comma = L.used_decimal_comma || (c.has_comma && c.numeric());
        L.numeric_rows += r.numeric();
        L.numbers += static_cast<std::size_t>(r.n_numbers);
        L.rows.push_back(std::move(r));
    }
    try {
        if (L.rows.empty()) refuse(L.error, Status::bad_format, 0, 0, "no data rows (only blank or '#' lines)");
        // The lines after the last data row are a block left out (statistics,
        // a comment) when each is labelled in its first field: a text there,
        // not a number. A line that starts with a number is a data row.
        std::size_t end = L.rows.size();
        for (std::size_t i = L.rows.size(); i-- > 0;)
            if (L.rows[i].numeric()) {
                end = i + 1;
                break;
            }
        if (end < L.rows.size()) {
            bool labelled = true;
            for (std::size_t i = end; i < L.rows.size(); ++i) {
                const Row& r = L.rows[i];
                labelled = labelled && r.first_bad == 0 && is_label(r.fields[0]);
            }
            if (labelled) {
                L.lines_after = static_cast<std::int64_t>(L.rows.size() - end);
                L.rows.resize(end);
            }
        }
        const Row& last = L.rows.back();
        std::int64_t h = -1;
        for (std::size_t i = L.rows.size(); i-- > 0;)
            if (!L.rows[i].numeric()) {
                h = static_cast<std::int64_t>(i);
                break;
            }
        if (h == static_cast<std::int64_t>(L.rows.size()) - 1) {
            if (last.fields.empty() || (L.numeric_rows == 0 && last.n_numbers == 0))
                refuse(L.error, Status::bad_format, last.line, 0, "line %lld: no numeric rows follow the header",
                       (long long)last.line);
            refuse(L.error, Status::bad_format, last.line, last.first_bad + 1,
                   "line %lld, column %d: '%s' is not a number (every line after the header must be a data row)",
                   (long long)last.line, last.first_bad + 1, shown(last.fields[last.first_bad].text).c_str());
        }
        const Row& first = L.rows[h + 1];
        L.ncols = first.fields.size();
        for (std::size_t i = h + 1; i < L.rows.size(); ++i) {
            const Row& r = L.rows[i];
            if (r.fields.size() != L.ncols)
                refuse(L.error, Status::bad_format, r.line, 0,
                       "line %lld: %zu fields, but line %lld has %zu (separator %s)%s", (long long)r.line,
                       r.fields.size(), (long long)first.line, L.ncols, kSepName[sep],
                       sep == kComma ? "; with decimal commas, separate the fields by ';' or tabs" : "");
        }
        // A non-numeric line with rows of the data's width above it is not a
        // header but a bad data row.
        if (h >= 0) {
            const Row& hr = L.rows[h];
            for (std::int64_t i = 0; i < h; ++i)
                if (L.rows[i].numeric() && L.rows[i].fields.size() == L.ncols) {
                    const int c = hr.first_bad;
                    if (c >= 0 && !hr.fields[c].text.empty())
                        refuse(L.error, Status::bad_format, hr.line, c + 1,
                               "line %lld, column %d: '%s' is not a number%s", (long long)hr.line, c + 1,
                               shown(hr.fields[c].text).c_str(),
                               std::memchr(hr.fields[c].text.data(), ',', hr.fields[c].text.size()) && sep == kComma
                                   ? " (a decimal comma? then separate the fields by ';' or tabs)"
                                   : "");
                    refuse(L.error, Status::bad_format, hr.line, c + 1, "line %lld, column %d: an empty field",
                           (long long)hr.line, c + 1);
                }
            L.header_fields = hr.fields;
            if (sep == kBlank && L.header_fields.size() != L.ncols) {
                // "Size um   Passing %": columns named by words split at runs
                // of two or more blanks.
                std::vector<Field> wide;
                const string_view t = lines[static_cast<std::size_t>(h)].text;
                std::size_t i = 0;
                while (i < t.size()) {
                    std::size_t j = i;
                    while (j < t.size() && !(is_blank(t[j]) && (t[j] == '\t' || (j + 1 < t.size() && is_blank(t[j + 1])))))
                        ++j;
                    wide.push_back(Field{trim(t.substr(i, j - i))});
                    while (j < t.size() && is_blank(t[j])) ++j;
                    i = j;
                }
                if (wide.size() == L.ncols) L.header_fields = wide;
            }
            L.header_fits = L.header_fields.size() == L.ncols;
        }
        L.header = h;
        L.n_data = L.rows.size() - static_cast<std::size_t>(h + 1);
        number_columns(L);
        L.ok = true;
    } catch (const Refusal& r) {
        L.ok = false;
        L.error_status = r.status;
    }
    return L;
}

// The decimal mark of the whole file, from the cells of its table: a
// number that only one way of writing reads decides it ("0.5", "1,5",
// "1,000.5", "1.000,5"); one that both read differently ("1,000", "1.000")
// is read the way the others decide, and refused when nothing does; one
// file never mixes the two. forced: the caller's mark, or 0.
struct CellRef {
    Row* row;
    std::size_t field;
};

void decide_marks(const std::vector<CellRef>& cells, char forced, char& decimal_mark, char& thousands_mark,
                  PsdDiagnostic& diag) {
    const CellRef* only_point = nullptr;
    const CellRef* only_comma = nullptr;
    const CellRef* both = nullptr;
    for (const CellRef& r : cells) {
        const Cell& c = r.row->cells[r.field];
        if (c.ok_point && !c.ok_comma && !only_point) only_point = &r;
        if (c.ok_comma && !c.ok_point && !only_comma) only_comma = &r;
        if (c.differ() && !both) both = &r;
    }
    auto text = [](const CellRef* r) { return shown(r->row->fields[r->field].text); };
    auto line = [](const CellRef* r) { return (long long)r->row->line; };
    auto col = [](const CellRef* r) {
        return r->row->field_no.empty() ? static_cast<int>(r->field) + 1 : r->row->field_no[r->field];
    };
    bool comma = false;
    if (forced) {
        comma = forced == ',';
        for (const CellRef& r : cells) {
            const Cell& c = r.row->cells[r.field];
            if (!(comma ? c.ok_comma : c.ok_point))
                refuse(diag, Status::bad_format, r.row->line, col(&r),
                       "line %lld, column %d: '%s' is not a number written with a decimal %s", line(&r), col(&r),
                       text(&r).c_str(), comma ? "comma" : "point");
        }
    } else if (only_point && only_comma) {
        const CellRef* later = only_point->row->line > only_comma->row->line ? only_point : only_comma;
        const CellRef* earlier = later == only_point ? only_comma : only_point;
        refuse(diag, Status::bad_format, later->row->line, col(later),
               "line %lld, column %d: '%s' is written with a decimal %s, but line %lld, column %d: '%s' with a "
               "decimal %s: one file must write its numbers one way", line(later), col(later), text(later).c_str(),
               later == only_point ? "point" : "comma", line(earlier), col(earlier), text(earlier).c_str(),
               earlier == only_point ? "point" : "comma");
    } else if (only_comma) {
        comma = true;
    } else if (!only_point && both) {
        const Cell& c = both->row->cells[both->field];
        const char mark = c.has_comma ? ',' : '.';
        const double as_grp = mark == ',' ? c.point : c.comma, as_dec = mark == ',' ? c.comma : c.point;
        decided_by(diag, PsdDecide::decimal, {'.', ','});
        refuse(diag, Status::ambiguous, both->row->line, col(both),
               "line %lld, column %d: '%s' is %.10g with '%c' a thousands separator or %.10g with '%c' a decimal "
               "%s, and no other number in the file decides; say which", line(both), col(both), text(both).c_str(),
               as_grp, mark, as_dec, mark, mark == ',' ? "comma" : "point");
    }
    decimal_mark = thousands_mark = 0;
    for (const CellRef& r : cells) {
        Row& row = *r.row;
        const Cell& c = row.cells[r.field];
        if (row.values.size() != row.cells.size()) row.values.assign(row.cells.size(), 0.0);
        row.values[r.field] = comma ? c.comma : c.point;
        const char dec = comma ? ',' : '.', grp = comma ? '.' : ',';
        if ((comma ? c.has_comma : c.has_point) && !decimal_mark) decimal_mark = dec;
        if ((comma ? c.has_point : c.has_comma) && !thousands_mark) thousands_mark = grp;
    }
}

void decide_layout_marks(Layout& L, char forced, PsdDiagnostic& diag) {
    std::vector<CellRef> cells;
    for (std::size_t i = L.first_row(); i < L.rows.size(); ++i)
        for (std::size_t f = 0; f < L.rows[i].cells.size(); ++f) cells.push_back({&L.rows[i], f});
    decide_marks(cells, forced, L.decimal_mark, L.thousands_mark, diag);
}
// ---- Header words ----------------------------------------------------------

enum Role : int { kUnknown = 0, kLower, kUpper, kSize, kUnder, kOver, kCount, kValue, kDensity, kMesh, kNumberShare };

// Roles of columns that hold sizes (kept when a value column is chosen).
bool size_role(int r) { return r == kLower || r == kUpper || r == kSize || r == kMesh; }

struct ColumnWords {
    Role role = kUnknown;
    SizeUnit unit = SizeUnit::none;
};

bool any_of(const std::vector<std::string>& toks, std::initializer_list<const char*> words) {
    for (const std::string& t : toks)
        for (const char* w : words)
            if (t == w) return true;
    return false;
}

ColumnWords read_words(string_view s) {
    std::vector<std::string> toks, raw;  // lower-cased, and as written
    std::string cur, cur_raw;
    auto flush = [&] {
        if (!cur.empty()) {
            toks.push_back(cur);
            raw.push_back(cur_raw);
        }
        cur.clear();
        cur_raw.clear();
    };
    for (std::size_t i = 0; i < s.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (std::isalnum(c) && c < 0x80) {
            cur += static_cast<char>(std::tolower(c));
            cur_raw += static_cast<char>(c);
        } else if (i + 1 < s.size() && ((c == 0xC2 && static_cast<unsigned char>(s[i + 1]) == 0xB5) ||
                                        (c == 0xCE && static_cast<unsigned char>(s[i + 1]) == 0xBC))) {
            cur += 'u';  // micro sign or Greek mu: "µm" reads as "um"
            cur_raw += 'u';
            ++i;
        } else if (c == 0xB5) {  // the micro sign in Latin-1 / Windows-1252 exports
            cur += 'u';
            cur_raw += 'u';
        } else if (i + 1 < s.size() && c == 0xCF &&
                   (static_cast<unsigned char>(s[i + 1]) == 0x86 || static_cast<unsigned char>(s[i + 1]) == 0x95)) {
            flush();  // the Greek letter phi (either form): the phi scale
            toks.push_back("phi");
            raw.push_back("phi");
            ++i;
        } else {
            flush();
            if (c == '%') {
                toks.push_back("%");
                raw.push_back("%");
            }
        }
    }
    flush();
    ColumnWords w;
    if (any_of(toks, {"nm", "nanometer", "nanometers", "nanometre", "nanometres"})) w.unit = SizeUnit::nm;
    else if (any_of(toks, {"um", "micron", "microns", "micrometer", "micrometers", "micrometre", "micrometres"}))
        w.unit = SizeUnit::um;
    else if (any_of(toks, {"mm", "millimeter", "millimeters", "millimetre", "millimetres"})) w.unit = SizeUnit::mm;
    else if (any_of(toks, {"phi"})) w.unit = SizeUnit::phi;
    bool q3 = false, big_q3 = false, r3 = false, q0 = false;
    for (const std::string& r : raw) {
        q3 = q3 || r == "q3" || r == "q3lg" || r == "q3log";
        big_q3 = big_q3 || r == "Q3";
        r3 = r3 || r == "R3";
        q0 = q0 || r == "Q0" || r == "q0";
    }
    const bool pct = any_of(toks, {"%", "percent", "pct"});
    if (any_of(toks, {"mesh"})) w.role = kMesh;
    else if (any_of(toks, {"lower", "low", "from", "lo", "bottom", "start", "xl", "xlo"})) w.role = kLower;
    else if (any_of(toks, {"upper", "high", "to", "hi", "top", "end", "xu", "xhi"})) w.role = kUpper;
    else if (q0 || (pct && any_of(toks, {"number", "count", "counts"}))) w.role = kNumberShare;
    else if (any_of(toks, {"density", "dens"}) || q3) w.role = kDensity;
    else if (any_of(toks, {"individual", "indiv", "differential", "dq3", "g", "grams", "kg", "mg"})) w.role = kValue;
    else if (any_of(toks, {"passing", "pass", "passed", "undersize", "under", "finer", "below"})) w.role = kUnder;
    else if (any_of(toks, {"oversize", "over", "retained", "residue", "coarser", "above"}) || r3) w.role = kOver;
    else if (any_of(toks, {"cumulative", "cum", "cumul", "cumulated"}) || big_q3) w.role = kUnder;
    else if (any_of(toks, {"count", "counts", "number", "num", "n", "particles"})) w.role = kCount;
    else if (any_of(toks, {"size", "sizes", "diameter", "diameters", "diam", "d", "dp", "x", "x0", "aperture",
                           "sieve", "opening", "phi"}))
        w.role = kSize;
    else if (pct || any_of(toks, {"volume", "vol", "mass", "weight", "wt", "fraction", "frac", "share", "frequency",
                                  "freq", "amount", "value", "percentage", "chan", "channel"}))
        w.role = kValue;
    return w;
}

// ---- Building the classes ---------------------------------------------------

constexpr double kUnitFactor[kSizeUnitCount] = {1.0, 1e-3, 1.0, 1e3, 1.0};  // to micrometres (phi: converted before)

double phi_to_um(double phi) { return 1000.0 * std::exp2(-phi); }

struct Table {
    const Layout& L;
    PsdDiagnostic& diag;
    std::vector<std::string> names;  // column names for messages
    SizeUnit unit = SizeUnit::none;  // of the sizes as written, for messages
    const Row& row(std::size_t k) const { return L.rows[L.first_row() + k]; }
    std::size_t n() const { return L.n_data; }
    double at(std::size_t k, int c) const { return row(k).values[static_cast<std::size_t>(c)]; }
    std::string name_of(int c) const {
        return static_cast<std::size_t>(c) < names.size() && !names[c].empty() ? " ('" + names[c] + "')" : "";
    }
    // A column: "column 3 ('Volume')"; in a horizontal table its row, "line 5 ('Volume In (%)')".
    std::string col(int c) const {
        if (L.horizontal) return "line " + std::to_string(L.col_line[c]) + name_of(c);
        return "column " + std::to_string(L.col_no[c]) + name_of(c);
    }
    std::int64_t line_of(std::size_t k, int c) const { return L.horizontal ? L.col_line[c] : row(k).line; }
    int field_of(std::size_t k, int c) const { return L.horizontal ? row(k).field_no[c] : L.col_no[c]; }
    // One value: "line 32, column 2 ('Undersize(%)')" or "line 5 ('Volume In (%)'), column 33".
    std::string cell(std::size_t k, int c) const {
        if (L.horizontal) return col(c) + ", column " + std::to_string(field_of(k, c));
        return "line " + std::to_string(row(k).line) + ", " + col(c);
    }
    // Another row of the same column, named beside a cell: "line 31" or "column 32".
    std::string ref(std::size_t k, int c) const {
        return L.horizontal ? "column " + std::to_string(field_of(k, c)) : "line " + std::to_string(row(k).line);
    }
    // The whole column: "lines 2-61, column 3 ('volume_percent')" or "line 5 ('...'), columns 2-41".
    std::string span(int c) const {
        if (!L.horizontal)
            return "lines " + std::to_string(row(0).line) + "-" + std::to_string(row(n() - 1).line) + ", " + col(c);
        int lo = field_of(0, c), hi = lo;
        for (std::size_t k = 0; k < n(); ++k) {
            lo = std::min(lo, field_of(k, c));
            hi = std::max(hi, field_of(k, c));
        }
        return col(c) + ", columns " + std::to_string(lo) + "-" + std::to_string(hi);
    }
    std::int64_t header_line() const { return L.rows[L.header >= 0 ? L.header : 0].line; }
    mutable bool by_values = false;  // decide() chose the kind from the values, not the header
};

// The full scale (100 or 1) that x is within tolerance of, else 0.
double scale_of(double x) {
    if (std::fabs(x - 100.0) <= 100.0 * kPsdScaleTolerance) return 100.0;
    if (std::fabs(x - 1.0) <= kPsdScaleTolerance) return 1.0;
    return 0.0;
}

// Row indices in increasing order of column c; equal values refused.
std::vector<std::size_t> by_size(const Table& t, int c, bool allow_equal) {
    std::vector<std::size_t> idx(t.n());
    for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return t.at(a, c) < t.at(b, c); });
    for (std::size_t k = 0; k < idx.size(); ++k) {
        const double x = t.at(idx[k], c);
        if (!(x > 0.0))
            refuse(t.diag, Status::bad_format, t.line_of(idx[k], c), t.field_of(idx[k], c),
                   "%s: a size must be > 0 (got %g)", t.cell(idx[k], c).c_str(), x);
        if (!allow_equal && k > 0 && x == t.at(idx[k - 1], c))
            refuse(t.diag, Status::bad_format, t.line_of(idx[k], c), t.field_of(idx[k], c),
                   "%s: the size %g appears twice (also on %s)", t.cell(idx[k], c).c_str(), x,
                   t.ref(idx[k - 1], c).c_str());
    }
    return idx;
}

void check_nonnegative(const Table& t, int c) {
    for (std::size_t k = 0; k < t.n(); ++k)
        if (!(t.at(k, c) >= 0.0))
            refuse(t.diag, Status::bad_format, t.line_of(k, c), t.field_of(k, c), "%s: a value must be >= 0 (got %g)",
                   t.cell(k, c).c_str(), t.at(k, c));
}

// Per-class values in file order of the classes: scale check and shares.
void set_shares(const Table& t, const std::vector<double>& values, int c, PsdData& out) {
    double sum = 0.0;
    for (double v : values) sum += v;
    out.value_sum = sum;
    out.full_scale = scale_of(sum);
    if (out.full_scale == 0.0)
        refuse(t.diag, Status::bad_shares, t.line_of(0, c), t.field_of(0, c),
               "%s: the class values sum to %.6g; expected 100 (percent) or 1 (fractions), within 0.5%%",
               t.span(c).c_str(), sum);
    out.shares.resize(values.size());
    for (std::size_t k = 0; k < values.size(); ++k) out.shares[k] = values[k] / sum;
}

void build_classes(const Table& t, int lo, int hi, int val, PsdData& out) {
    check_nonnegative(t, val);
    const std::vector<std::size_t> idx = by_size(t, lo, false);
    std::vector<double> values;
    for (std::size_t k = 0; k < idx.size(); ++k) {
        const Row& r = t.row(idx[k]);
        const double a = t.at(idx[k], lo), b = t.at(idx[k], hi);
        if (!(b > a))
            refuse(t.diag, Status::bad_format, r.line, t.field_of(idx[k], hi),
                   "line %lld: a class must have lower < upper (got %g, %g)", (long long)r.line, a, b);
        if (k > 0 && a != out.edges.back())
            refuse(t.diag, Status::bad_format, r.line, t.field_of(idx[k], lo),
                   "line %lld: the class starts at %.10g but the one below it (line %lld) ends at %.10g: classes must "
                   "be contiguous", (long long)r.line, a, (long long)t.row(idx[k - 1]).line, out.edges.back());
        if (k == 0) out.edges.push_back(a);
        out.edges.push_back(b);
        values.push_back(t.at(idx[k], val));
    }
    set_shares(t, values, val, out);
}

// One size column and a per-class value: the size is the lower (or the
// upper) edge of the class; the value of the last (first) row closes the
// table and must be 0.
void build_edges(const Table& t, int sz, int val, bool lower, PsdData& out) {
    check_nonnegative(t, val);
    const std::vector<std::size_t> idx = by_size(t, sz, false);
    if (idx.size() < 2)
        refuse(t.diag, Status::bad_format, t.row(0).line, 0, "one row: a class needs two sizes");
    const std::size_t end = lower ? idx.back() : idx.front();
    if (t.at(end, val) != 0.0)
        refuse(t.diag, Status::bad_format, t.line_of(end, val), t.field_of(end, val),
               "%s: the %s size's value must be 0 (got %g): with sizes as %s edges it belongs to no class",
               t.cell(end, val).c_str(), lower ? "largest" : "smallest", t.at(end, val), lower ? "lower" : "upper");
    std::vector<double> values;
    for (std::size_t k = 0; k < idx.size(); ++k) {
        out.edges.push_back(t.at(idx[k], sz));
        if (lower ? k + 1 < idx.size() : k > 0) values.push_back(t.at(idx[k], val));
    }
    set_shares(t, values, val, out);
}

// Cumulative undersize (or oversize): the classes are the differences.
void build_cumulative(const Table& t, int sz, int val, bool under, PsdData& out) {
    check_nonnegative(t, val);
    const std::vector<std::size_t> idx = by_size(t, sz, false);
    if (idx.size() < 2) refuse(t.diag, Status::bad_format, t.row(0).line, 0, "one row: a class needs two sizes");
    const char* what = under ? "undersize" : "oversize";
    for (std::size_t k = 1; k < idx.size(); ++k) {
        const double a = t.at(idx[k - 1], val), b = t.at(idx[k], val);
        if (under ? b < a : b > a)
            refuse(t.diag, Status::bad_format, t.line_of(idx[k], val), t.field_of(idx[k], val),
                   "%s: the cumulative %s %s from %g (%s) to %g as the size grows", t.cell(idx[k], val).c_str(), what,
                   under ? "falls" : "rises", a, t.ref(idx[k - 1], val).c_str(), b);
    }
    const std::size_t full_row = under ? idx.back() : idx.front(), zero_row = under ? idx.front() : idx.back();
    const double full = t.at(full_row, val), zero = t.at(zero_row, val);
    out.full_scale = scale_of(full);
    if (out.full_scale == 0.0)
        refuse(t.diag, Status::bad_shares, t.line_of(full_row, val), t.field_of(full_row, val),
               "%s: the cumulative %s reaches %g at the %s size; expected 100 (percent) or 1 (fraction), within 0.5%%",
               t.cell(full_row, val).c_str(), what, full, under ? "largest" : "smallest");
    if (zero > kPsdScaleTolerance * out.full_scale)
        refuse(t.diag, Status::bad_format, t.line_of(zero_row, val), t.field_of(zero_row, val),
               "%s: %g%s of the volume is %s the %s size %g%s%s, a class with no %s edge: add a row with the size %s "
               "which the cumulative %s is 0", t.cell(zero_row, val).c_str(), zero, out.full_scale == 100.0 ? "%" : "",
               under ? "below" : "above", under ? "smallest" : "largest", t.at(zero_row, sz),
               t.unit != SizeUnit::none ? " " : "",
               t.unit != SizeUnit::none ? size_unit_name(static_cast<int>(t.unit)) : "", under ? "lower" : "upper",
               under ? "below" : "above", what);
    out.value_sum = full - zero;
    for (std::size_t k = 0; k < idx.size(); ++k) out.edges.push_back(t.at(idx[k], sz));
    out.shares.resize(idx.size() - 1);
    for (std::size_t k = 0; k + 1 < idx.size(); ++k)
        out.shares[k] = std::fabs(t.at(idx[k + 1], val) - t.at(idx[k], val)) / out.value_sum;
}

void build_sample(const Table& t, int sz, int weight, PsdData& out) {
    for (std::size_t k = 0; k < t.n(); ++k) {
        const double x = t.at(k, sz);
        if (!(x > 0.0))
            refuse(t.diag, Status::bad_format, t.line_of(k, sz), t.field_of(k, sz), "%s: a diameter must be > 0 (got %g)",
                   t.cell(k, sz).c_str(), x);
        out.diameters.push_back(x);
    }
    out.value_sum = static_cast<double>(t.n());
    if (weight >= 0) {
        check_nonnegative(t, weight);
        double sum = 0.0;
        for (std::size_t k = 0; k < t.n(); ++k) {
            out.weights.push_back(t.at(k, weight));
            sum += t.at(k, weight);
        }
        if (!(sum > 0.0))
            refuse(t.diag, Status::bad_format, t.line_of(0, weight), t.field_of(0, weight),
                   "%s: every number weight is 0", t.span(weight).c_str());
        out.value_sum = sum;
    }
}

// Whether column c, in increasing order of column sz, runs monotonically
// from about 0 to a full scale: +1 rising (undersize), -1 falling, 0 not.
int monotone_cumulative(const Table& t, int sz, int c) {
    std::vector<std::size_t> idx(t.n());
    for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return t.at(a, sz) < t.at(b, sz); });
    if (idx.size() < 2) return 0;
    bool up = true, down = true;
    for (std::size_t k = 1; k < idx.size(); ++k) {
        const double a = t.at(idx[k - 1], c), b = t.at(idx[k], c);
        up = up && b >= a;
        down = down && b <= a;
    }
    const double first = t.at(idx.front(), c), last = t.at(idx.back(), c);
    if (up && !down && scale_of(last) > 0.0 && first >= 0.0 && first <= kPsdScaleTolerance * scale_of(last)) return 1;
    if (down && !up && scale_of(first) > 0.0 && last >= 0.0 && last <= kPsdScaleTolerance * scale_of(first)) return -1;
    return 0;
}

// Several columns could hold the values (samples side by side, or the rows
// of several measurements): refused, naming them, until one is chosen.
[[noreturn]] void refuse_candidates(const Table& t, const std::vector<int>& cols, const char* what) {
    std::string list;
    t.diag.candidates.clear();
    for (std::size_t i = 0; i < cols.size(); ++i) {
        const int c = cols[i];
        if (i) list += i + 1 == cols.size() ? " and " : ", ";
        list += std::to_string(t.L.col_no[c]);
        if (t.L.horizontal)
            list += " (line " + std::to_string(t.L.col_line[c]) + (t.names[c].empty() ? "" : ", '" + t.names[c] + "'") + ")";
        else
            list += t.name_of(c);
        t.diag.candidates.push_back(t.L.col_no[c]);
    }
    decided_by(t.diag, PsdDecide::column, {});
    if (t.L.horizontal)
        refuse(t.diag, Status::ambiguous, t.header_line(), 0,
               "rows %s of the table (numbered from its size row, 1) could each hold the %s; choose one",
               list.c_str(), what);
    refuse(t.diag, Status::ambiguous, t.header_line(), 0, "columns %s could each hold the %s; choose one",
           list.c_str(), what);
}

PsdKind decide(const Layout& L, const Table& t, const std::vector<ColumnWords>& w, PsdKind format, int& c_size,
               int& c_size2, int& c_value) {
    const int ncols = static_cast<int>(L.ncols);
    const std::int64_t hline = t.header_line();  // the header, else the first row
    int role_col[kNumberShare + 1];
    std::fill(std::begin(role_col), std::end(role_col), -1);
    for (int c = 0; c < ncols; ++c) {
        const Role r = w[c].role;
        if (r == kUnknown) continue;
        if (role_col[r] < 0) role_col[r] = c;
    }
    if (role_col[kMesh] >= 0)
        refuse(t.diag, Status::bad_format, hline, L.col_no[role_col[kMesh]],
               "%s: mesh numbers are not sizes: give the sieve apertures (in um or mm)", t.col(role_col[kMesh]).c_str());
    if (role_col[kNumberShare] >= 0 && format == PsdKind::automatic) {
        decided_by(t.diag, PsdDecide::format, kAllFormats);
        refuse(t.diag, Status::ambiguous, hline, L.col_no[role_col[kNumberShare]],
               "%s: a share by number, not by volume: export the volume distribution, or say which",
               t.col(role_col[kNumberShare]).c_str());
    }
    const int lo = role_col[kLower], hi = role_col[kUpper], sz = role_col[kSize];
    const int under = role_col[kUnder], over = role_col[kOver], count = role_col[kCount];
    const int value = role_col[kValue], density = role_col[kDensity];
    auto other_than = [&](std::initializer_list<int> used) {  // the one column left, or -1
        int found = -1;
        for (int c = 0; c < ncols; ++c) {
            if (std::find(used.begin(), used.end(), c) != used.end()) continue;
            if (found >= 0) return -2;
            found = c;
        }
        return found;
    };
    // The value column: the one left, several refused as candidates.
    auto value_left = [&](std::initializer_list<int> used, const char* what) {
        std::vector<int> left, values;  // the columns left; those of them not named as sizes
        for (int c = 0; c < ncols; ++c)
            if (std::find(used.begin(), used.end(), c) == used.end()) {
                left.push_back(c);
                if (!size_role(w[c].role)) values.push_back(c);
            }
        if (values.size() > 1) refuse_candidates(t, values, what);
        if (values.size() == 1) return values[0];
        return left.size() == 1 ? left[0] : -1;
    };
    auto need = [&](int c, const char* what) {
        if (c < 0)
            refuse(t.diag, Status::ambiguous, hline, 0,
                   "%zu columns: which one holds the %s is not named by the header; name it (e.g. 'lower', 'upper', "
                   "'size', 'passing', 'retained', 'volume %%', 'count')", L.ncols, what);
        return c;
    };
    if (format != PsdKind::automatic) {
        const int s0 = sz >= 0 ? sz : lo >= 0 ? lo : hi >= 0 ? hi : 0;
        switch (format) {
            case PsdKind::classes:
                c_size = lo >= 0 ? lo : (ncols == 3 ? 0 : -1);
                c_size2 = hi >= 0 ? hi : (ncols == 3 ? 1 : -1);
                need(c_size, "lower edges");
                need(c_size2, "upper edges");
                c_value = value >= 0 ? value : need(value_left({c_size, c_size2}, "class values"), "class values");
                return format;
            case PsdKind::sample:
                c_size = s0;
                c_value = count >= 0 ? count : ncols == 1 ? -1 : ncols == 2 ? 1 - s0 : need(-1, "number weights");
                return format;
            default: {
                c_size = s0;
                const int by_role = format == PsdKind::undersize ? under : format == PsdKind::oversize ? over : value;
                c_value = by_role >= 0 ? by_role : need(value_left({c_size}, "values"), "values");
                return format;
            }
        }
    }
    // Size column: "size", else a lone lower or upper edge.
    const int s = sz >= 0 ? sz : (lo >= 0) != (hi >= 0) ? std::max(lo, hi) : -1;
    if (under >= 0 || over >= 0) {
        c_size = need(s >= 0 ? s : lo >= 0 && hi >= 0 ? -1 : other_than({under >= 0 ? under : over}), "sizes");
        c_value = under >= 0 ? under : over;
        return under >= 0 ? PsdKind::undersize : PsdKind::oversize;
    }
    if (lo >= 0 && hi >= 0) {
        c_size = lo;
        c_size2 = hi;
        c_value = value >= 0 ? value : density >= 0 ? -3 : need(value_left({lo, hi}, "class values"), "class values");
        if (c_value == -3) {
            decided_by(t.diag, PsdDecide::format, {static_cast<int>(PsdKind::classes)});
            refuse(t.diag, Status::ambiguous, hline, L.col_no[density],
                   "%s is a density (per unit of log size), not a share per class: if its values are shares per "
                   "class, say so", t.col(density).c_str());
        }
        return PsdKind::classes;
    }
    if (count >= 0) {
        c_size = need(s >= 0 ? s : other_than({count}), "diameters");
        c_value = count;
        return PsdKind::sample;
    }
    if (density >= 0) {
        decided_by(t.diag, PsdDecide::format, kAllFormats);
        refuse(t.diag, Status::ambiguous, hline, L.col_no[density],
               "%s is a density (per unit of log size), not a share per class: say which",
               t.col(density).c_str());
    }
    if (value >= 0 && s >= 0) {
        c_size = s;
        c_value = value;
        if (s == lo) return PsdKind::lower_edges;
        if (s == hi) return PsdKind::upper_edges;
        decided_by(t.diag, PsdDecide::format,
                   {static_cast<int>(PsdKind::lower_edges), static_cast<int>(PsdKind::upper_edges)});
        refuse(t.diag, Status::ambiguous, hline, L.col_no[s],
               "%s with one value per size (%s): is each size the lower or the upper edge of its class? Say so",
               t.col(s).c_str(), t.col(value).c_str());
    }
    if (ncols == 1 && s >= 0) {
        c_size = s;
        c_value = -1;
        return PsdKind::sample;
    }
    // No decisive header: the columns' values.
    if (ncols == 3 && lo < 0 && hi < 0 && s < 0) {
        bool ordered = true;
        for (std::size_t k = 0; k < t.n(); ++k) ordered = ordered && t.at(k, 0) < t.at(k, 1);
        if (ordered) {
            c_size = 0;
            c_size2 = 1;
            c_value = 2;
            t.by_values = true;
            return PsdKind::classes;
        }
    }
    if (ncols == 2 && (s < 0 || s == 0) && value < 0) {
        const int dir = monotone_cumulative(t, 0, 1);
        if (dir != 0) {
            double sum = 0.0;
            for (std::size_t k = 0; k < t.n(); ++k) sum += t.at(k, 1);
            if (scale_of(sum) == 0.0) {
                c_size = 0;
                c_value = 1;
                t.by_values = true;
                return dir > 0 ? PsdKind::undersize : PsdKind::oversize;
            }
        }
    }
    if (ncols == 1) {
        decided_by(t.diag, PsdDecide::format, {static_cast<int>(PsdKind::sample)});
        refuse(t.diag, Status::ambiguous, hline, 1,
               "one column of numbers: if these are particle diameters, name the column 'diameter' or say so");
    }
    decided_by(t.diag, PsdDecide::format, kAllFormats);
    refuse(t.diag, Status::ambiguous, hline, 0, "%zu columns%s: what they hold is not decided by the %s; say which",
           L.ncols, L.header >= 0 ? "" : " and no header", L.header >= 0 ? "header or the values" : "values");
}

SizeUnit header_unit(const Table& t, const std::vector<ColumnWords>& w, std::initializer_list<int> cols,
                     SizeUnit assumed) {
    SizeUnit u = SizeUnit::none;
    int from = -1;
    for (int c : cols) {
        if (c < 0 || w[c].unit == SizeUnit::none) continue;
        if (u != SizeUnit::none && w[c].unit != u)
            refuse(t.diag, Status::bad_format, t.header_line(), t.L.col_no[c],
                   "%s is in %s but %s in %s", t.col(c).c_str(), size_unit_name(static_cast<int>(w[c].unit)),
                   t.col(from).c_str(), size_unit_name(static_cast<int>(u)));
        u = w[c].unit;
        from = c;
    }
    if (u != SizeUnit::none && assumed != SizeUnit::none && u != assumed)
        refuse(t.diag, Status::ambiguous, t.header_line(), t.L.col_no[from],
               "%s states %s, but the unit given is %s", t.col(from).c_str(), size_unit_name(static_cast<int>(u)),
               size_unit_name(static_cast<int>(assumed)));
    return u != SizeUnit::none ? u : assumed;
}


// ---- Choosing the value column -------------------------------------------------

// Keeps the columns of L (and their words and names) where keep is true:
// the header and data rows, and the columns' numbers, which stay those of
// the text.
void project(Layout& L, std::vector<ColumnWords>& words, std::vector<std::string>& names, const std::vector<char>& keep) {
    auto filter = [&](auto& v) {
        if (v.size() != keep.size()) return;
        std::size_t m = 0;
        for (std::size_t c = 0; c < keep.size(); ++c)
            if (keep[c]) v[m++] = v[c];
        v.resize(m);
    };
    for (std::size_t i = L.header >= 0 ? static_cast<std::size_t>(L.header) : 0; i < L.rows.size(); ++i) {
        Row& r = L.rows[i];
        filter(r.fields);
        filter(r.cells);
        filter(r.values);
        filter(r.field_no);
    }
    filter(L.header_fields);
    filter(L.col_no);
    filter(L.col_line);
    filter(L.col_role);
    filter(L.col_in_um);
    filter(words);
    filter(names);
    L.ncols = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), 1));
}

// The column the caller chose, by its number or its header.
int chosen_column(const Table& t, const std::vector<ColumnWords>& w, const PsdOptions& opt) {
    const Layout& L = t.L;
    const int nc = static_cast<int>(L.ncols);
    const char* table = L.horizontal ? "row" : "column";
    if (opt.column_name) {
        const string_view name = trim(string_view(opt.column_name));
        std::vector<int> found;
        for (int c = 0; c < nc; ++c)
            if (static_cast<std::size_t>(c) < L.header_fields.size() && trim(L.header_fields[c].text) == name &&
                (found.empty() || L.col_no[found.back()] != L.col_no[c]))
                found.push_back(c);
        if (found.empty()) {
            std::string list;
            for (int c = 0; c < nc; ++c)
                if (c == 0 || L.col_no[c] != L.col_no[c - 1])
                    list += std::string(list.empty() ? "" : ", ") + "'" + t.names[c] + "'";
            refuse(t.diag, Status::bad_format, t.header_line(), 0, "no %s of the table is named '%s' (%s %s)", table,
                   shown(name).c_str(), L.horizontal ? "its rows are labelled" : "its columns are", list.c_str());
        }
        if (found.size() > 1)
            refuse(t.diag, Status::ambiguous, t.header_line(), L.col_no[found[1]],
                   "%ss %d and %d are both named '%s': choose one by its INDEX", table, L.col_no[found[0]],
                   L.col_no[found[1]], shown(name).c_str());
        const int c = found[0];
        if (size_role(w[c].role))
            refuse(t.diag, Status::bad_format, t.header_line(), L.col_no[c], "%s holds the sizes: choose a %s of values",
                   t.col(c).c_str(), table);
        return c;
    }
    int size_col = -1;
    for (int c = 0; c < nc; ++c)
        if (L.col_no[c] == opt.column) {
            if (!size_role(w[c].role)) return c;
            size_col = c;
        }
    if (size_col >= 0)
        refuse(t.diag, Status::bad_format, t.header_line(), opt.column, "%s holds the sizes: choose a %s of values",
               t.col(size_col).c_str(), table);
    refuse(t.diag, Status::bad_format, t.header_line(), 0, "there is no %s %d: the table has %d", table, opt.column,
           nc == 0 ? 0 : L.col_no[nc - 1]);
}

// ---- Horizontal tables -----------------------------------------------------------

// Sizes across one labelled row ("Size Classes (um),1,1.142,...") and values
// across the labelled rows under it: N + 1 edges with N values a row are
// classes, N sizes with N values a row are read as a vertical table of those
// columns would be. Each value row is a column of the table, numbered by its
// place (the size row being 1).
struct Horizontal {
    std::vector<Row> rows;
    std::size_t size_row = 0;
    std::vector<std::size_t> value_rows;
    std::size_t numbers = 0;
    std::size_t bad_after = 0;  // 1 + the index of a row of values of another width after the table
    bool found = false;
};

Horizontal find_horizontal(const std::vector<Line>& lines, Sep sep) {
    Horizontal best;
    std::vector<Row> rows;
    for (const Line& l : lines) rows.push_back(read_row(l, sep));
    // Every labelled row of sizes with the rows of values under it; the
    // largest such table is the table (a "Size range (um),0.02,2000" line
    // of the metadata is not, having no rows of values).
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        if (!(r.labelled() && r.fields.size() >= 3 && size_role(read_words(r.fields[0].text).role))) continue;
        const std::size_t n = r.fields.size() - 1;
        Horizontal h;
        std::size_t j = i + 1;
        for (; j < rows.size(); ++j) {
            const Row& v = rows[j];
            const std::size_t w = v.fields.size() - 1;
            if (!v.labelled() || w < 2 || (w != n && w + 1 != n)) break;
            h.value_rows.push_back(j);
        }
        if (h.value_rows.empty()) continue;
        bool after_ok = true;  // after the table: labelled lines only
        for (std::size_t k = j; k < rows.size(); ++k) {
            if (!(rows[k].first_bad == 0 && is_label(rows[k].fields[0]))) after_ok = false;
            // A labelled row of numbers under the table is a row of values of
            // another width, not a statistic: refused (transpose).
            if (rows[k].labelled() && rows[k].n_numbers >= 2 && !h.bad_after) h.bad_after = k + 1;
        }
        if (!after_ok) continue;
        h.size_row = i;
        h.numbers = n;
        for (std::size_t v : h.value_rows) h.numbers += rows[v].fields.size() - 1;
        if (!best.found || h.numbers > best.numbers) {
            h.found = true;
            best = std::move(h);
        }
    }
    if (best.found) best.rows = std::move(rows);
    return best;
}

// The horizontal table as a vertical layout. In list mode, a table whose
// value rows differ in width lists them all (listed) and returns no layout.
Layout transpose(Horizontal& h, const PsdOptions& opt, std::vector<int>* listed, PsdDiagnostic& diag) {
    Row& sr = h.rows[h.size_row];
    const std::size_t n = sr.fields.size() - 1;
    if (h.bad_after) {
        const Row& r = h.rows[h.bad_after - 1];
        refuse(diag, Status::bad_format, r.line, 0,
               "line %lld ('%s'): %zu values under the table, whose sizes on line %lld are %zu: a row of another "
               "width", (long long)r.line, shown(r.fields[0].text).c_str(), r.fields.size() - 1, (long long)sr.line, n);
    }
    // Rows of one width: that of the chosen row; where the widths differ
    // and none is chosen, the cumulative rows at the sizes beside rows of
    // classes (Mastersizer's "Volume Below" beside its "Volume In", as a
    // vertical table's cumulative column is read beside its per-class one);
    // any other mix is several samples, refused until one is chosen.
    std::vector<std::size_t> rows = h.value_rows;
    std::size_t width = h.rows[rows[0]].fields.size() - 1;
    bool mixed = false;
    for (std::size_t v : rows) mixed = mixed || h.rows[v].fields.size() - 1 != width;
    if (mixed) {
        long chosen = -1;
        for (std::size_t k = 0; k < rows.size(); ++k) {
            const Row& r = h.rows[rows[k]];
            if (!opt.list_columns && ((opt.column > 0 && static_cast<std::size_t>(opt.column) == k + 2) ||
                                      (opt.column_name && trim(r.fields[0].text) == trim(string_view(opt.column_name)))))
                chosen = static_cast<long>(k);
        }
        if (chosen >= 0) {
            width = h.rows[rows[static_cast<std::size_t>(chosen)]].fields.size() - 1;
        } else {
            bool at_sizes_cumulative = true, classes_cumulative = false;
            for (std::size_t v : rows) {
                const Role r = read_words(h.rows[v].fields[0].text).role;
                const bool cumulative = r == kUnder || r == kOver;
                if (h.rows[v].fields.size() - 1 == n) at_sizes_cumulative = at_sizes_cumulative && cumulative;
                else classes_cumulative = classes_cumulative || cumulative;
            }
            if (at_sizes_cumulative && !classes_cumulative) {
                width = n;
            } else {
                std::string list;
                diag.candidates.clear();
                for (std::size_t k = 0; k < rows.size(); ++k) {
                    const Row& r = h.rows[rows[k]];
                    if (k) list += k + 1 == rows.size() ? " and " : ", ";
                    list += std::to_string(k + 2) + " (line " + std::to_string(r.line) + ", '" +
                            shown(r.fields[0].text) + "')";
                    diag.candidates.push_back(static_cast<int>(k) + 2);
                }
                if (listed) {
                    *listed = diag.candidates;
                    return Layout{};
                }
                decided_by(diag, PsdDecide::column, {});
                refuse(diag, Status::ambiguous, sr.line, 0,
                       "rows %s of the table (numbered from its size row, 1) could each hold the values (some at the "
                       "sizes, some between them); choose one", list.c_str());
            }
        }
    }
    std::vector<std::size_t> kept;
    std::vector<int> place;
    for (std::size_t k = 0; k < rows.size(); ++k)
        if (h.rows[rows[k]].fields.size() - 1 == width) {
            kept.push_back(rows[k]);
            place.push_back(static_cast<int>(k) + 2);
        }
    Layout T;
    T.sep = kComma;
    T.horizontal = true;
    std::vector<CellRef> cells;
    for (std::size_t f = 1; f <= n; ++f) cells.push_back({&sr, f});
    for (std::size_t v : kept)
        for (std::size_t f = 1; f <= width; ++f) cells.push_back({&h.rows[v], f});
    decide_marks(cells, opt.decimal_mark, T.decimal_mark, T.thousands_mark, diag);
    const ColumnWords sw = read_words(sr.fields[0].text);
    const bool phi = sw.unit == SizeUnit::phi || (sw.unit == SizeUnit::none && opt.assumed == SizeUnit::phi);
    std::vector<double> size(n);
    for (std::size_t q = 0; q < n; ++q) size[q] = phi ? phi_to_um(sr.values[q + 1]) : sr.values[q + 1];
    const bool classes = width + 1 == n;
    bool ascending = true;
    if (classes) {
        ascending = size[1] > size[0];
        for (std::size_t q = 1; q < n; ++q)
            if (ascending ? !(size[q] > size[q - 1]) : !(size[q] < size[q - 1]))
                refuse(diag, Status::bad_format, sr.line, static_cast<int>(q) + 2,
                       "line %lld ('%s'), column %d: the class edges across the row must rise or fall (%g after %g)",
                       (long long)sr.line, shown(sr.fields[0].text).c_str(), static_cast<int>(q) + 2,
                       sr.values[q + 1], sr.values[q]);
    }
    const std::size_t nsize = classes ? 2 : 1;
    T.ncols = nsize + kept.size();
    Row head{sr.line, {}, {}, {}, {}, 0, 0};
    for (std::size_t c = 0; c < nsize; ++c) {
        head.fields.push_back(sr.fields[0]);
        T.col_no.push_back(1);
        T.col_line.push_back(sr.line);
        T.col_role.push_back(sw.role == kMesh ? kMesh : classes ? (c == 0 ? kLower : kUpper) : -1);
        T.col_in_um.push_back(phi);
    }
    for (std::size_t k = 0; k < kept.size(); ++k) {
        head.fields.push_back(h.rows[kept[k]].fields[0]);
        T.col_no.push_back(place[k]);
        T.col_line.push_back(h.rows[kept[k]].line);
        T.col_role.push_back(-1);
        T.col_in_um.push_back(0);
    }
    T.header_fields = head.fields;
    T.rows.push_back(std::move(head));
    for (std::size_t j = 0; j < width; ++j) {
        Row r{sr.line, {}, {}, {}, {}, -1, 0};
        auto put = [&](const Row& from, std::size_t f, double value) {
            r.fields.push_back(from.fields[f]);
            r.cells.push_back(from.cells[f]);
            r.values.push_back(value);
            r.field_no.push_back(static_cast<int>(f) + 1);
        };
        if (classes) {
            const std::size_t lo = ascending ? j : j + 1, hi = ascending ? j + 1 : j;
            put(sr, lo + 1, size[lo]);
            put(sr, hi + 1, size[hi]);
        } else {
            put(sr, j + 1, size[j]);
        }
        for (std::size_t v : kept) put(h.rows[v], j + 1, h.rows[v].values[j + 1]);
        r.n_numbers = static_cast<int>(r.fields.size());
        T.rows.push_back(std::move(r));
    }
    T.header = 0;
    T.n_data = width;
    T.header_fits = true;
    T.lines_after = static_cast<std::int64_t>(h.rows.size() - 1 - h.value_rows.back());
    T.ok = true;
    return T;
}

// ---- One reading ---------------------------------------------------------------

const char* values_word(PsdKind k) {
    switch (k) {
        case PsdKind::undersize:
        case PsdKind::oversize: return "cumulative values";
        case PsdKind::sample: return "number weights";
        default: return "class values";
    }
}

// Units written after the sizes ("12.5 um") and '%' after the values: one
// unit a column, agreeing with the header; no '%' on a size nor a unit on a
// value. Returns whether the values carry '%'.
bool check_suffixes(const Table& t, std::vector<ColumnWords>& w, std::initializer_list<int> sizes, int value) {
    for (int c : sizes) {
        if (c < 0) continue;
        SizeUnit u = SizeUnit::none;
        std::size_t from = 0;
        for (std::size_t k = 0; k < t.n(); ++k) {
            const Cell& cell = t.row(k).cells[static_cast<std::size_t>(c)];
            if (cell.pct)
                refuse(t.diag, Status::bad_format, t.line_of(k, c), t.field_of(k, c), "%s: a size with a %% sign ('%s')",
                       t.cell(k, c).c_str(), shown(t.row(k).fields[c].text).c_str());
            if (cell.unit == SizeUnit::none) continue;
            if (u != SizeUnit::none && cell.unit != u)
                refuse(t.diag, Status::bad_format, t.line_of(k, c), t.field_of(k, c), "%s: '%s' is in %s, but %s in %s",
                       t.cell(k, c).c_str(), shown(t.row(k).fields[c].text).c_str(),
                       size_unit_name(static_cast<int>(cell.unit)), t.ref(from, c).c_str(),
                       size_unit_name(static_cast<int>(u)));
            if (u == SizeUnit::none) from = k;
            u = cell.unit;
        }
        if (u == SizeUnit::none) continue;
        for (std::size_t k = 0; k < t.n(); ++k)
            if (t.row(k).cells[static_cast<std::size_t>(c)].unit == SizeUnit::none)
                refuse(t.diag, Status::bad_format, t.line_of(k, c), t.field_of(k, c),
                       "%s: '%s' has no unit, but %s: '%s' is in %s: one column, one unit", t.cell(k, c).c_str(),
                       shown(t.row(k).fields[c].text).c_str(), t.ref(from, c).c_str(),
                       shown(t.row(from).fields[c].text).c_str(), size_unit_name(static_cast<int>(u)));
        if (w[c].unit != SizeUnit::none && w[c].unit != u)
            refuse(t.diag, Status::bad_format, t.line_of(from, c), t.field_of(from, c),
                   "%s: '%s' is in %s, but the header says %s", t.cell(from, c).c_str(),
                   shown(t.row(from).fields[c].text).c_str(), size_unit_name(static_cast<int>(u)),
                   size_unit_name(static_cast<int>(w[c].unit)));
        w[c].unit = u;
    }
    bool pct = false;
    if (value >= 0)
        for (std::size_t k = 0; k < t.n(); ++k) {
            const Cell& cell = t.row(k).cells[static_cast<std::size_t>(value)];
            if (cell.unit != SizeUnit::none)
                refuse(t.diag, Status::bad_format, t.line_of(k, value), t.field_of(k, value),
                       "%s: '%s' is a value with a unit of size", t.cell(k, value).c_str(),
                       shown(t.row(k).fields[value].text).c_str());
            pct = pct || cell.pct;
        }
    return pct;
}

// The fields (0-based) a sample was read from, and whether its sizes were
// converted from the phi scale: what the streamed rows of a long list are
// read by (read_long_list).
struct ColumnsRead {
    int size_field = -1, weight_field = -1;
    bool size_phi = false;
};

// The classes or sample of one reading of the text (throws a Refusal).
void interpret(Layout& L, const PsdOptions& opt, PsdData& out, PsdDiagnostic& diag, ColumnsRead* read = nullptr) {
    Table t{L, diag, {}};
    // One header field a column (a header with fewer fields names the first
    // columns; the rest have no name), so that columns keep their names
    // when some are left out.
    if (L.header >= 0 && L.header_fields.size() != L.ncols) L.header_fields.resize(L.ncols);
    std::vector<ColumnWords> words(L.ncols);
    for (std::size_t c = 0; c < L.ncols; ++c) {
        if (c < L.header_fields.size()) {
            words[c] = read_words(L.header_fields[c].text);
            t.names.push_back(shown(L.header_fields[c].text));
        } else {
            t.names.emplace_back();
        }
        if (L.col_role[c] >= 0) words[c].role = static_cast<Role>(L.col_role[c]);
    }
    // Sizes on the phi scale, in micrometres before anything compares them:
    // the columns named as sizes whose unit is phi, stated or given.
    auto to_um = [&](std::size_t c) {
        for (std::size_t i = L.first_row(); i < L.rows.size(); ++i) L.rows[i].values[c] = phi_to_um(L.rows[i].values[c]);
        L.col_in_um[c] = 1;
    };
    for (std::size_t c = 0; c < L.ncols; ++c)
        if (size_role(words[c].role) && !L.col_in_um[c] &&
            (words[c].unit == SizeUnit::phi || (opt.assumed == SizeUnit::phi && words[c].unit == SizeUnit::none)))
            to_um(c);
    bool by_values = false;  // the kind was read from the values, not from the header
    int c_size = -1, c_size2 = -1, c_value = -1;
    // The candidates for the value column, on the whole table.
    std::vector<int> cand;
    PsdKind kind = PsdKind::automatic;
    {
        PsdDiagnostic first;
        Table t0{L, first, t.names};
        try {
            kind = decide(L, t0, words, opt.format, c_size, c_size2, c_value);
            by_values = t0.by_values;
            if (c_value >= 0) {
                cand.push_back(c_value);
                if (words[c_value].role != kUnknown)
                    for (int c = 0; c < static_cast<int>(L.ncols); ++c)
                        if (c != c_value && words[c].role == words[c_value].role) cand.push_back(c);
                std::sort(cand.begin(), cand.end());
            }
        } catch (const Refusal&) {
            // Refused for several candidates (listed), or for another reason:
            // final unless a column is chosen, which may decide it.
            for (int no : first.candidates)
                for (int c = 0; c < static_cast<int>(L.ncols); ++c)
                    if (L.col_no[c] == no) {
                        cand.push_back(c);
                        break;
                    }
            if ((opt.column == 0 && !opt.column_name) || opt.list_columns) {
                if (!(opt.list_columns && cand.size() > 1)) {
                    diag = first;
                    throw;
                }
            }
            kind = PsdKind::automatic;
            c_size = c_size2 = c_value = -1;
        }
    }
    if (opt.list_columns) {
        for (int c : cand) out.candidates.push_back(L.col_no[c]);
        out.horizontal = L.horizontal;
        out.lines_after = L.lines_after;
        return;
    }
    const bool chosen = opt.column > 0 || opt.column_name;
    if (!chosen) {
        if (cand.size() > 1) refuse_candidates(t, cand, values_word(kind));
    } else {
        // The chosen column in place of the other candidates and of every
        // other column named as values; columns of sizes, named or not, stay.
        const int c_star = chosen_column(t, words, opt);
        std::vector<char> keep(L.ncols, 1);
        for (std::size_t c = 0; c < L.ncols; ++c) {
            const Role r = words[c].role;
            const bool named_values = r == kUnder || r == kOver || r == kValue || r == kCount || r == kDensity ||
                                      r == kNumberShare;
            const bool candidate = std::find(cand.begin(), cand.end(), static_cast<int>(c)) != cand.end();
            if (static_cast<int>(c) != c_star && (named_values || candidate)) keep[c] = 0;
        }
        project(L, words, t.names, keep);
        c_size = c_size2 = c_value = -1;
        kind = decide(L, t, words, opt.format, c_size, c_size2, c_value);
        by_values = t.by_values;
    }
    // A unit of phi given for sizes that no header word names: the columns
    // the format puts them in, unless the kind came from the values (which
    // run the other way on the phi scale).
    for (int c : {c_size, c_size2}) {
        if (c < 0 || L.col_in_um[c] || opt.assumed != SizeUnit::phi || words[c].unit != SizeUnit::none) continue;
        if (by_values) {
            decided_by(diag, PsdDecide::format, kAllFormats);
            refuse(diag, Status::ambiguous, t.header_line(), 0,
                   "sizes on the phi scale in columns that no header word names: what the columns hold is decided "
                   "from values that run the other way on that scale; say which");
        }
        to_um(static_cast<std::size_t>(c));
    }
    for (int c : {c_size, c_size2, c_value}) {  // a column chosen by its name must be the only one of that name
        if (c < 0 || words[c].role == kUnknown) continue;
        for (std::size_t o = 0; o < L.ncols; ++o)
            if (static_cast<int>(o) != c && words[o].role == words[c].role && L.col_no[o] != L.col_no[c]) {
                decided_by(diag, PsdDecide::format, kAllFormats);
                refuse(diag, Status::ambiguous, t.header_line(), L.col_no[o],
                       "line %lld: %s and %s name the same thing; say which", (long long)t.header_line(),
                       t.col(std::min<int>(c, o)).c_str(), t.col(std::max<int>(c, o)).c_str());
            }
    }
    const bool pct = check_suffixes(t, words, {c_size, c_size2}, c_value);
    const SizeUnit unit = header_unit(t, words, {c_size, c_size2}, opt.assumed);
    t.unit = unit == SizeUnit::phi ? SizeUnit::um : unit;
    switch (kind) {
        case PsdKind::classes: build_classes(t, c_size, c_size2, c_value, out); break;
        case PsdKind::lower_edges: build_edges(t, c_size, c_value, true, out); break;
        case PsdKind::upper_edges: build_edges(t, c_size, c_value, false, out); break;
        case PsdKind::undersize: build_cumulative(t, c_size, c_value, true, out); break;
        case PsdKind::oversize: build_cumulative(t, c_size, c_value, false, out); break;
        default: build_sample(t, c_size, c_value, out); break;
    }
    if (pct && out.full_scale != 100.0)
        refuse(diag, Status::bad_shares, t.line_of(0, c_value), t.field_of(0, c_value),
               "%s: the values are written with a %% sign but their full scale is %g, not 100", t.span(c_value).c_str(),
               out.full_scale);
    const double f = kUnitFactor[static_cast<int>(unit)];
    std::vector<double>& sizes = kind == PsdKind::sample ? out.diameters : out.edges;
    if (f != 1.0)
        for (double& x : sizes) x *= f;
    if (sizes.empty()) refuse(diag, Status::internal_error, 0, 0, "no sizes were read (please report this file)");
    out.size_min = *std::min_element(sizes.begin(), sizes.end());
    out.size_max = *std::max_element(sizes.begin(), sizes.end());
    if (!std::isfinite(out.size_max) || !(out.size_min > 0.0))
        refuse(diag, Status::bad_format, 0, L.col_no[c_size], "%s: sizes out of the range of a double once converted to um",
               t.col(c_size).c_str());
    out.kind = kind;
    out.unit = unit;
    out.rows = static_cast<std::int64_t>(L.n_data);
    out.lines_after = L.lines_after;
    out.horizontal = L.horizontal;
    out.decimal_mark = L.decimal_mark;
    out.thousands_mark = L.thousands_mark;
    out.value_column = c_value >= 0 ? L.col_no[c_value] : 0;
    out.value_columns = c_value >= 0 ? std::max<int>(1, static_cast<int>(cand.size())) : 0;
    if (c_value >= 0 && static_cast<std::size_t>(c_value) < L.header_fields.size())
        out.value_name = std::string(trim(L.header_fields[c_value].text));
    if (read && !L.horizontal) {
        read->size_field = L.col_no[c_size] - 1;
        read->weight_field = c_value >= 0 ? L.col_no[c_value] - 1 : -1;
        read->size_phi = L.col_in_um[c_size] != 0;
    }
}

// ---- The sample's order ---------------------------------------------------------

// Sorts x (positive and finite) in ascending order: an LSD radix sort of
// the bit patterns (which order as the values do for x > 0), 11 bits a
// pass, a pass skipped where every value has the same digit; O(n) with a
// buffer of n, so that a sample of ten million diameters is sorted once,
// here, and not by a comparison sort of (diameter, weight) pairs.
void sort_sizes(std::vector<double>& x) {
    const std::size_t n = x.size();
    if (n < 4096) {
        std::sort(x.begin(), x.end());
        return;
    }
    constexpr int kBits = 11, kPasses = (64 + kBits - 1) / kBits;
    constexpr std::size_t kBuckets = std::size_t{1} << kBits;
    auto digit = [](double v, int p) {
        std::uint64_t k;
        std::memcpy(&k, &v, sizeof k);
        return static_cast<std::size_t>((k >> (p * kBits)) & (kBuckets - 1));
    };
    std::vector<std::size_t> hist(kPasses * kBuckets, 0);
    for (const double v : x)
        for (int p = 0; p < kPasses; ++p) ++hist[p * kBuckets + digit(v, p)];
    std::unique_ptr<double[]> tmp;  // not value-initialised: each pass writes every element first
    double* from = x.data();
    for (int p = 0; p < kPasses; ++p) {
        std::size_t* h = &hist[p * kBuckets];
        if (h[digit(x[0], p)] == n) continue;  // one digit: in order already
        if (!tmp) tmp.reset(new double[n]);
        double* to = from == x.data() ? tmp.get() : x.data();
        std::size_t sum = 0;
        for (std::size_t b = 0; b < kBuckets; ++b) sum += std::exchange(h[b], sum);
        for (std::size_t i = 0; i < n; ++i) to[h[digit(from[i], p)]++] = from[i];
        from = to;
    }
    if (from != x.data()) std::memcpy(x.data(), from, n * sizeof(double));
}

// ---- The choice of reading ---------------------------------------------------------

// Which separator's reading is the table (best), the reading whose error is
// reported instead (most, when refused), and a reading of the same rows that
// takes the commas the other way (alt, or null). Decided from the readings'
// counts and header alone (ok, n_data, header, header_fits, ncols,
// numeric_rows, numbers, used_decimal_comma), so that a long list's choice
// can be made from counts (read_long_list).
struct Choice {
    Layout* best = nullptr;
    const Layout* most = nullptr;
    Layout* alt = nullptr;
    bool refused = false;  // with most's error
};

Choice choose(std::vector<Layout>& layouts, const std::vector<Line>& lines) {
    // A header with commas in it that fits the comma reading is evidence
    // against the readings that take those commas for decimal commas.
    Layout& comma = layouts[kComma];
    for (Layout& l : layouts)
        if (l.sep != kComma && l.used_decimal_comma && l.header >= 0 && comma.ok && comma.header_fits &&
            lines[static_cast<std::size_t>(l.header)].text.find(',') != string_view::npos)
            l.header_fits = false;
    // The best reading: most data rows, then a header that fits, then more
    // columns, then the separator order tab, ';', ',', blanks.
    auto better = [](const Layout& a, const Layout& b) {
        if (a.n_data != b.n_data) return a.n_data > b.n_data;
        if (a.header_fits != b.header_fits) return a.header_fits;
        return a.ncols > b.ncols;
    };
    Choice c;
    for (Layout& l : layouts)
        if (l.ok && (!c.best || better(l, *c.best))) c.best = &l;
    // The error to report: that of the reading in which most rows are
    // numbers, if it has more of them than the best reading has data rows
    // ("1,2,50" then "2,3": a short row, not one decimal-comma number).
    c.most = &layouts[0];
    for (const Layout& l : layouts)
        if (l.numeric_rows > c.most->numeric_rows ||
            (l.numeric_rows == c.most->numeric_rows && l.numbers > c.most->numbers))
            c.most = &l;
    if (!c.best || (!c.most->ok && c.most->numeric_rows > c.best->n_data)) {
        c.refused = true;
        return c;
    }
    // Commas as separators, or as the decimal commas of another reading of
    // the same rows: where both readings make sense, refuse.
    for (Layout& l : layouts) {
        if (l.sep == kComma || !l.ok || !comma.ok || !l.used_decimal_comma || l.n_data != comma.n_data ||
            l.header_fits != comma.header_fits)
            continue;
        if (c.best == &comma) c.alt = &l;
        else if (c.best == &l) c.alt = &comma;
    }
    return c;
}

// ---- Long lists ---------------------------------------------------------------------
//
// An image-analysis export has a row per particle: a million rows or more
// of one or two numbers (a diameter, perhaps a count). The general reading
// above keeps every line as fields and cells for each of the four
// separators (hundreds of bytes a row); this one reads such a list in one
// pass, with the general reader's result (a text of opt.stream_min_bytes
// or more; shorter ones are not worth it):
//   - the general reader reads the first opt.stream_after content lines and
//     the row after them (r1), and decides the reading (separator, header,
//     decimal mark, kind, columns) on them;
//   - every later content line must be a plain row: digits, '.', ',', ';',
//     tabs and blanks, starting with a digit, shorter than kPlainMax bytes.
//     What the general reader makes of such a row under each separator
//     (its fields, which are numbers, how they read with either decimal
//     mark) depends only on its shape, the row with each run of digits
//     reduced to its length class (1, 2, 3, more; a leading 0 or not):
//     those are what thousands groups and decimal commas are told by. So
//     the general reader reads one row of each shape (read_row), and the
//     rows of that shape are counted and read straight into numbers;
//   - at the end the choice of reading is made again on the counts of the
//     whole text (choose, decide_marks' rules), and must be the one the
//     rows were read by.
// A sample only, in a vertical table; anything else, any row that is not
// plain or does not read as the first did, and any refusal returns false:
// the general reader then reads the whole text (and words any refusal).

constexpr std::size_t kPlainMax = 60;  // a plain row's fields are shorter than parse_cell's 64 bytes
constexpr std::size_t kMaxShapes = 64;

// The content lines of a text one at a time, numbered and trimmed as
// split_lines does (after the UTF-8 byte-order mark, if any).
struct LineCursor {
    const char* s;
    std::size_t n, i;
    std::int64_t number = 1;
    bool nul = false;  // a NUL byte was met: the text is left to the general reader
    LineCursor(const char* text, std::size_t len)
        : s(text), n(len), i(len >= 3 && std::memcmp(text, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0) {}
    // The next content line, false at the end (or at a NUL byte).
    bool next(Line& out) {
        while (i < n) {
            const std::size_t start = i;
            while (i < n && s[i] != '\n' && s[i] != '\r' && s[i] != '\0') ++i;
            if (i < n && s[i] == '\0') {
                nul = true;
                return false;
            }
            const string_view t = trim(string_view(s + start, i - start));
            const std::int64_t line = number;
            if (i < n) {
                i += s[i] == '\r' && i + 1 < n && s[i + 1] == '\n' ? 2 : 1;
                ++number;
            }
            if (!t.empty() && t.front() != '#') {
                out = {line, t};
                return true;
            }
        }
        return false;
    }
};

// The shape of a plain row: each run of digits as a byte 1-8 (its length
// 1, 2, 3 or more, plus 4 with a leading 0), every other byte as itself,
// zero-padded to compare as a whole.
struct PlainShape {
    std::uint64_t w[8] = {};
    char* b() { return reinterpret_cast<char*>(w); }
    bool operator==(const PlainShape& o) const {
        std::uint64_t d = 0;
        for (int k = 0; k < 8; ++k) d |= w[k] ^ o.w[k];
        return d == 0;
    }
};
static_assert(kPlainMax <= 64, "a plain row's shape fits PlainShape");

bool plain_byte(char c) { return is_digit(c) || c == '.' || c == ',' || c == ';' || c == '\t' || c == ' '; }

// The shape of t; false if t is not a plain row.
bool row_shape(string_view t, PlainShape& shape) {
    shape = PlainShape{};
    if (t.empty() || t.size() >= kPlainMax || !is_digit(t[0])) return false;
    std::size_t i = 0, k = 0;
    while (i < t.size()) {
        const char c = t[i];
        if (is_digit(c)) {
            const std::size_t b = i;
            while (i < t.size() && is_digit(t[i])) ++i;
            shape.b()[k++] = static_cast<char>(std::min<std::size_t>(i - b, 4) + (t[b] == '0' ? 4 : 0));
            continue;
        }
        if (!plain_byte(c)) return false;
        shape.b()[k++] = c;
        ++i;
    }
    return true;
}

// The next content line after cur if it is a plain row (1, with its
// shape), the end of the text (0), or a line that is not (-1; cur is then
// of no further use). Lines as LineCursor::next reads them.
int next_plain(LineCursor& cur, Line& out, PlainShape& shape) {
    const char* s = cur.s;
    const std::size_t n = cur.n;
    std::size_t i = cur.i;
    for (;;) {
        while (i < n && is_blank(s[i])) ++i;
        if (i == n) break;
        const std::size_t b = i;
        bool plain = is_digit(s[i]);
        if (s[i] == '#') {  // a comment line: skipped
            while (i < n && s[i] != '\n' && s[i] != '\r' && s[i] != '\0') ++i;
            if (i < n && s[i] == '\0') return -1;
        } else {
            for (; i < n && s[i] != '\n' && s[i] != '\r'; ++i) plain = plain && plain_byte(s[i]);
        }
        std::size_t e = i;
        while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
        const std::int64_t line = cur.number;
        if (i < n) {
            i += s[i] == '\r' && i + 1 < n && s[i + 1] == '\n' ? 2 : 1;
            ++cur.number;
        }
        if (e == b || s[b] == '#') continue;  // blank (after blanks) or a comment
        if (!plain || e - b >= kPlainMax) return -1;
        out = {line, string_view(s + b, e - b)};
        cur.i = i;
        return row_shape(out.text, shape) ? 1 : -1;
    }
    cur.i = n;
    return 0;
}

// How many bytes of s[0..n) are c: eight at a time (a byte of x ^ c*0x01..
// is zero exactly where a byte of x is c; the product sums the eight
// flags into its top byte).
std::size_t count_byte(const char* s, std::size_t n, char c) {
    constexpr std::uint64_t kLow7 = 0x7F7F7F7F7F7F7F7FULL;
    const std::uint64_t pattern = 0x0101010101010101ULL * static_cast<unsigned char>(c);
    std::size_t count = 0, i = 0;
    for (; i + 8 <= n; i += 8) {
        std::uint64_t x;
        std::memcpy(&x, s + i, 8);
        x ^= pattern;
        const std::uint64_t hits = ~(((x & kLow7) + kLow7) | x | kLow7) >> 7;  // 1 in each byte that was c
        count += static_cast<std::size_t>((hits * 0x0101010101010101ULL) >> 56);
    }
    for (; i < n; ++i) count += s[i] == c;
    return count;
}

// A field of digits with at most one '.' as read_double reads it, when the
// digits (at most 15) make an integer below 2^53: that integer and the
// power of ten are exact, and one division rounds as from_chars does.
// False for any other field (from_chars then reads it).
bool plain_decimal(string_view f, double& v) {
    static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    std::uint64_t digits = 0;
    int count = 0, after = -1;
    for (const char c : f) {
        if (is_digit(c)) {
            digits = digits * 10 + static_cast<std::uint64_t>(c - '0');
            ++count;
            after += after >= 0;
        } else if (c == '.' && after < 0) {
            after = 0;
        } else {
            return false;
        }
    }
    if (count == 0 || count > 15) return false;
    v = static_cast<double>(digits) / kPow10[after < 0 ? 0 : after];
    return true;
}

// What the general reader makes of one shape of plain row, under each separator.
struct RowShape {
    PlainShape shape;
    std::size_t count = 0;  // rows of this shape after r1
    struct Under {
        std::size_t fields = 0;
        bool numeric = false;
        int numbers = 0;
        bool decimal_comma = false;                       // a number with a comma (Layout::used_decimal_comma)
        bool only_point = false, only_comma = false, both = false;  // decide_marks' three kinds of number
        bool has_point = false, has_comma = false;        // a number written with '.' or ','
        bool ok_point = true, ok_comma = true;            // every field reads with that decimal mark
        bool plain_fields = true;                         // every field digits and at most one '.' (from_chars as it is)
    } under[kSepCount];
};

RowShape shape_of(const Line& line, const PlainShape& shape) {
    RowShape r;
    r.shape = shape;
    for (int s = 0; s < kSepCount; ++s) {
        const Row row = read_row(line, static_cast<Sep>(s));
        RowShape::Under& u = r.under[s];
        u.fields = row.fields.size();
        u.numeric = row.numeric();
        u.numbers = row.n_numbers;
        for (std::size_t f = 0; f < row.cells.size(); ++f) {
            const Cell& c = row.cells[f];
            u.decimal_comma = u.decimal_comma || (c.has_comma && c.numeric());
            u.only_point = u.only_point || (c.ok_point && !c.ok_comma);
            u.only_comma = u.only_comma || (c.ok_comma && !c.ok_point);
            u.both = u.both || c.differ();
            u.has_point = u.has_point || c.has_point;
            u.has_comma = u.has_comma || c.has_comma;
            u.ok_point = u.ok_point && c.ok_point;
            u.ok_comma = u.ok_comma && c.ok_comma;
            u.plain_fields = u.plain_fields && !c.has_comma;
        }
    }
    return r;
}

// Field k (0-based) of a plain row as split_fields gives it (no quotes in a
// plain row); empty if there is none.
string_view field_at(string_view t, Sep sep, int k) {
    std::size_t i = 0;
    const std::size_t n = t.size();
    if (sep == kBlank) {
        for (int f = 0;; ++f) {
            while (i < n && is_blank(t[i])) ++i;
            const std::size_t b = i;
            while (i < n && !is_blank(t[i])) ++i;
            if (f == k || i == n) return f == k ? t.substr(b, i - b) : string_view();
        }
    }
    const char sc = kSepChar[sep];
    for (int f = 0;; ++f) {
        const std::size_t b = i;
        while (i < n && t[i] != sc) ++i;
        if (f == k) return trim(t.substr(b, i - b));
        if (i == n) return string_view();
        ++i;
    }
}

bool read_long_list(const char* text, std::size_t len, const PsdOptions& opt, PsdData& result) {
    if (opt.stream_after == 0 || opt.list_columns || len < opt.stream_min_bytes) return false;
    LineCursor cur(text, len);
    std::vector<Line> lines;
    Line line{};
    while (lines.size() <= opt.stream_after && cur.next(line)) lines.push_back(line);
    if (cur.nul || lines.size() <= opt.stream_after) return false;  // short: nothing to stream
    PlainShape shape;
    if (!row_shape(lines.back().text, shape)) return false;
    // The readings of the first lines, r1 their last: with every later row
    // as r1 reads under a separator (numeric there, or not), the reading
    // of the whole text is this one with more rows (no row after r1 can
    // start a table, a header or a block of lines left out).
    std::vector<Layout> layouts;
    for (int s = 0; s < kSepCount; ++s) layouts.push_back(read_layout(lines, static_cast<Sep>(s)));
    const RowShape first = shape_of(lines.back(), shape);
    std::vector<char> fits;  // choose() adjusts header_fits: made again on the whole text below
    for (const Layout& L : layouts) fits.push_back(L.header_fits);
    Choice choice = choose(layouts, lines);
    if (choice.refused || choice.alt || choice.best->horizontal) return false;
    const Sep sep = choice.best->sep;
    const std::size_t ncols = choice.best->ncols;
    // The decimal mark and the sample, as the general reader decides them
    // on these lines (a refusal there: the general reader's to word).
    Layout small = *choice.best;
    PsdData data;
    ColumnsRead cols;
    PsdDiagnostic scratch;
    bool comma = false;
    // decide_marks' three kinds of number (and the marks written) on these
    // lines' table, every column.
    bool only_point = false, only_comma = false, both = false, has_point = false, has_comma = false;
    for (std::size_t i = small.first_row(); i < small.rows.size(); ++i)
        for (const Cell& c : small.rows[i].cells) {
            if (c.pct || c.unit != SizeUnit::none) return false;  // suffixes: the general reader's
            only_point = only_point || (c.ok_point && !c.ok_comma);
            only_comma = only_comma || (c.ok_comma && !c.ok_point);
            both = both || c.differ();
            has_point = has_point || c.has_point;
            has_comma = has_comma || c.has_comma;
        }
    try {
        decide_layout_marks(small, opt.decimal_mark, scratch);
        comma = opt.decimal_mark ? opt.decimal_mark == ',' : only_comma;
        interpret(small, opt, data, scratch, &cols);
    } catch (const Refusal&) {
        return false;
    }
    if (data.kind != PsdKind::sample || cols.size_field < 0) return false;
    // Every later row: its shape (known ones counted), its numbers.
    std::vector<RowShape> shapes;
    const char dec = comma ? ',' : '.', grp = comma ? '.' : ',';
    const double factor = kUnitFactor[static_cast<int>(data.unit)];
    const bool weighted = cols.weight_field >= 0;
    double weight_sum = data.value_sum;
    {
        // Room for a row a line end (LF, else CR) after r1.
        std::size_t ends = count_byte(text + cur.i, len - cur.i, '\n');
        if (ends == 0) ends = count_byte(text + cur.i, len - cur.i, '\r');
        data.diameters.reserve(data.diameters.size() + ends + 1);
        if (weighted) data.weights.reserve(data.weights.size() + ends + 1);
    }
    double size_min = *std::min_element(data.diameters.begin(), data.diameters.end());
    double size_max = *std::max_element(data.diameters.begin(), data.diameters.end());
    auto number = [&](string_view f, double& v) {
        if (!comma && f.find(',') == string_view::npos) {
            if (plain_decimal(f, v)) return true;
            const auto r = std::from_chars(f.data(), f.data() + f.size(), v, std::chars_format::general);
            return r.ec == std::errc() && r.ptr == f.data() + f.size() && std::isfinite(v);
        }
        return read_with(f.data(), f.size(), dec, grp, v);
    };
    std::size_t last = 0;
    for (;;) {
        const int got = next_plain(cur, line, shape);
        if (got < 0) return false;
        if (got == 0) break;
        if (shapes.empty() || !(shapes[last].shape == shape)) {
            last = shapes.size();
            for (std::size_t k = 0; k < shapes.size(); ++k)
                if (shapes[k].shape == shape) last = k;
            if (last == shapes.size()) {
                if (shapes.size() == kMaxShapes) return false;
                shapes.push_back(shape_of(line, shape));
                const RowShape::Under& u = shapes.back().under[sep];
                if (!u.numeric || u.fields != ncols) return false;  // not a data row of this reading
            }
        }
        ++shapes[last].count;
        double x = 0.0;
        if (!number(field_at(line.text, sep, cols.size_field), x)) return false;
        if (cols.size_phi) x = phi_to_um(x);
        if (!(x > 0.0)) return false;  // refused: the general reader names the row
        if (factor != 1.0) x *= factor;
        data.diameters.push_back(x);
        size_min = std::min(size_min, x);
        size_max = std::max(size_max, x);
        if (weighted) {
            double w = 0.0;
            if (!number(field_at(line.text, sep, cols.weight_field), w) || !(w >= 0.0)) return false;
            data.weights.push_back(w);
            weight_sum += w;
        }
    }
    // The choice of reading on the whole text's counts. Under each separator
    // the rows after r1 read as r1 does (numeric with its width: the
    // reading has them as data rows), or none of them is numeric (the
    // reading is refused, as on these lines), or some are: a reading then
    // refused, or with fewer data rows than any reading of the first kind
    // (its header would be a row after r1), so never the best; taken as
    // refused, with the counts of numbers it has.
    std::size_t streamed = 0;
    for (const RowShape& r : shapes) streamed += r.count;
    bool mixed_comma = false;
    for (int s = 0; s < kSepCount; ++s) {
        Layout& L = layouts[s];
        bool all = first.under[s].numeric, none = !first.under[s].numeric;
        for (const RowShape& r : shapes) {
            const RowShape::Under& u = r.under[s];
            L.numbers += r.count * static_cast<std::size_t>(u.numbers);
            L.used_decimal_comma = L.used_decimal_comma || u.decimal_comma;
            if (u.numeric) L.numeric_rows += r.count;
            all = all && u.numeric && u.fields == first.under[s].fields;
            none = none && !u.numeric;
        }
        if (all) {
            L.n_data += streamed;
        } else if (!none) {
            L.ok = false;
            mixed_comma = mixed_comma || s == kComma;
        }
    }
    // The comma reading's header and fit decide whether another reading's
    // decimal commas count against it: unknown for a reading taken as refused.
    if (mixed_comma)
        for (const Layout& L : layouts)
            if (L.sep != kComma && L.used_decimal_comma) return false;
    for (std::size_t s = 0; s < layouts.size(); ++s) layouts[s].header_fits = fits[s] != 0;
    choice = choose(layouts, lines);
    if (choice.refused || choice.alt || choice.best->sep != sep) return false;
    // The decimal mark on every number of the table (decide_marks' rules):
    // the one the rows were read by.
    bool ok_forced = true;
    for (const RowShape& r : shapes) {
        const RowShape::Under& u = r.under[sep];
        only_point = only_point || u.only_point;
        only_comma = only_comma || u.only_comma;
        both = both || u.both;
        has_point = has_point || u.has_point;
        has_comma = has_comma || u.has_comma;
        ok_forced = ok_forced && (opt.decimal_mark == ',' ? u.ok_comma : opt.decimal_mark == '.' ? u.ok_point : true);
    }
    if (opt.decimal_mark) {
        if (!ok_forced) return false;
    } else if ((only_point && only_comma) || (!only_comma && !only_point && both) || only_comma != comma) {
        return false;
    }
    data.decimal_mark = (comma ? has_comma : has_point) ? dec : 0;
    data.thousands_mark = (comma ? has_point : has_comma) ? grp : 0;
    // The sample's totals, as build_sample and interpret make them.
    data.rows += static_cast<std::int64_t>(streamed);
    data.value_sum = weighted ? weight_sum : static_cast<double>(data.rows);
    if (weighted && !(weight_sum > 0.0)) return false;
    data.size_min = size_min;
    data.size_max = size_max;
    if (!std::isfinite(data.size_max) || !(data.size_min > 0.0)) return false;
    data.encoding = result.encoding;
    result = std::move(data);
    return true;
}

void parse(const char* text, std::size_t len, const PsdOptions& opt, PsdData& out, PsdDiagnostic& diag) {
    TextEncoding encoding = TextEncoding::utf8;
    std::string decoded;
    if (len >= 2 && ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF'))) {
        encoding = text[0] == '\xFF' ? TextEncoding::utf16le : TextEncoding::utf16be;
        decode_utf16(text, len, encoding == TextEncoding::utf16be, decoded, diag);
        text = decoded.data();
        len = decoded.size();
    }
    out.encoding = encoding;
    if (read_long_list(text, len, opt, out)) return;
    const std::vector<Line> lines = split_lines(text, len, diag);
    // A horizontal table, if a reading has one (the one with most numbers).
    {
        Horizontal best_h;
        for (int s = 0; s < kSepCount; ++s) {
            Horizontal h = find_horizontal(lines, static_cast<Sep>(s));
            if (h.found && (!best_h.found || h.numbers > best_h.numbers)) best_h = std::move(h);
        }
        if (best_h.found) {
            std::vector<int> listed;
            Layout T = transpose(best_h, opt, opt.list_columns ? &listed : nullptr, diag);
            if (!T.ok) {  // list mode, rows of several widths
                out.candidates = listed;
                out.horizontal = true;
                return;
            }
            interpret(T, opt, out, diag);
            return;
        }
    }
    std::vector<Layout> layouts;
    for (int s = 0; s < kSepCount; ++s) layouts.push_back(read_layout(lines, static_cast<Sep>(s)));
    const Choice choice = choose(layouts, lines);
    if (choice.refused) {
        diag = choice.most->error;
        throw Refusal{choice.most->error_status};
    }
    Layout* best = choice.best;
    Layout* alt = choice.alt;
    if (!alt) {
        decide_layout_marks(*best, opt.decimal_mark, diag);
        interpret(*best, opt, out, diag);
        return;
    }
    PsdData a, b;
    PsdDiagnostic da, db;
    Status sa = Status::ok, sb = Status::ok;
    try {
        decide_layout_marks(*best, opt.decimal_mark, da);
        interpret(*best, opt, a, da);
    } catch (const Refusal& r) {
        sa = r.status;
    }
    try {
        decide_layout_marks(*alt, opt.decimal_mark, db);
        interpret(*alt, opt, b, db);
    } catch (const Refusal& r) {
        sb = r.status;
    }
    if (sa == Status::ok && sb == Status::ok)
        refuse(diag, Status::ambiguous, best->rows[static_cast<std::size_t>(best->header + 1)].line, 0,
               "commas could separate fields or be decimal commas; separate the fields by ';' or tabs, or name "
               "the columns in a header");
    a.encoding = b.encoding = encoding;
    if (sa != Status::ok && sb == Status::ok) {
        out = std::move(b);
        return;
    }
    diag = da;
    if (sa != Status::ok) throw Refusal{sa};
    out = std::move(a);
}

}  // namespace

Status parse_psd_text(const char* text, std::size_t len, const PsdOptions& options, PsdData& out,
                      PsdDiagnostic& diag) noexcept {
    try {
        diag = PsdDiagnostic{};
        if (!text && len > 0) return Status::null_pointer;
        if (static_cast<int>(options.format) < 0 || static_cast<int>(options.format) >= kPsdKindCount ||
            static_cast<int>(options.assumed) < 0 || static_cast<int>(options.assumed) >= kSizeUnitCount ||
            options.column < 0 || (options.column > 0 && options.column_name) ||
            !(options.decimal_mark == 0 || options.decimal_mark == '.' || options.decimal_mark == ','))
            return Status::invalid_value;
        PsdData data;
        parse(text ? text : "", len, options, data, diag);
        if (data.kind == PsdKind::sample && data.weights.empty()) sort_sizes(data.diameters);
        out = std::move(data);
        return Status::ok;
    } catch (const Refusal& r) {
        return r.status;
    } catch (const std::bad_alloc&) {
        diag.message = "out of memory";
        return Status::out_of_memory;
    } catch (...) {
        diag.message = "internal error";
        return Status::internal_error;
    }
}

Status parse_psd_text(const char* text, std::size_t len, PsdKind format, SizeUnit assumed, PsdData& out,
                      PsdDiagnostic& diag) noexcept {
    PsdOptions options;
    options.format = format;
    options.assumed = assumed;
    return parse_psd_text(text, len, options, out, diag);
}

const char* psd_kind_name(int kind) noexcept {
    static const char* const names[kPsdKindCount] = {"auto",      "classes",  "lower-edges", "upper-edges",
                                                     "undersize", "oversize", "sample"};
    return kind >= 0 && kind < kPsdKindCount ? names[kind] : nullptr;
}

const char* size_unit_name(int unit) noexcept {
    static const char* const names[kSizeUnitCount] = {"none", "nm", "um", "mm", "phi"};
    return unit >= 0 && unit < kSizeUnitCount ? names[unit] : nullptr;
}

}  // namespace rcpack
