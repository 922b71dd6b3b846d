// Reading a size-distribution text (see psd_text.hpp).
//
// Steps: lines (BOM, CRLF/CR/LF, comments and blank lines dropped); for each
// candidate separator the fields of every line, which rows are numeric, the
// header (the last non-numeric line: everything after it must be data of one
// width) and how well the header fits; the best-fitting separator; column
// roles from the header words; the kind (from the roles, else from the
// columns' values, else refused); the classes or the sample.
#include "psd_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <new>
#include <string_view>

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

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }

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

// Lines at LF, CRLF or CR, the line numbers as an editor shows them. A
// UTF-8 byte-order mark is skipped; a NUL byte refuses the text.
std::vector<Line> split_lines(const char* s, std::size_t n, PsdDiagnostic& diag) {
    std::vector<Line> lines;
    std::size_t i = n >= 3 && std::memcmp(s, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0, start = i;
    std::int64_t number = 1;
    for (; i < n; ++i) {
        const char c = s[i];
        if (c == '\0') refuse(diag, Status::bad_format, number, 0, "line %lld: a NUL byte: not a text file", (long long)number);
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

// A finite number in C notation, or with a decimal comma (one comma between
// digits, no point) where comma_ok. Locale-independent.
bool parse_number(const Field& f, bool comma_ok, double& v, bool& used_comma) {
    const string_view t = trim(f.text);
    if (t.empty() || t.size() >= 64) return false;
    char buf[64];
    std::memcpy(buf, t.data(), t.size());
    const std::size_t n = t.size();
    buf[n] = '\0';
    const char* comma = static_cast<const char*>(std::memchr(buf, ',', n));
    used_comma = false;
    if (comma) {
        const std::size_t k = static_cast<std::size_t>(comma - buf);
        if (!comma_ok || std::memchr(buf, '.', n) || std::memchr(buf + k + 1, ',', n - k - 1) || k == 0 ||
            k + 1 == n || !(buf[k - 1] >= '0' && buf[k - 1] <= '9') || !(buf[k + 1] >= '0' && buf[k + 1] <= '9'))
            return false;
        buf[k] = '.';
        used_comma = true;
    }
    const char* b = buf;
    if (*b == '+' && (b[1] == '-' || b[1] == '+')) return false;
    if (*b == '+') ++b;
    const auto r = std::from_chars(b, buf + n, v, std::chars_format::general);
    return r.ec == std::errc() && r.ptr == buf + n && std::isfinite(v);
}

struct Row {
    std::int64_t line;
    std::vector<Field> fields;
    std::vector<double> values;
    int first_bad = -1;  // first non-numeric field, -1 if numeric
    int n_numbers = 0;   // fields that are numbers
    bool numeric() const { return first_bad < 0 && !fields.empty(); }
};

// The table as one separator reads it.
struct Layout {
    Sep sep;
    std::vector<Row> rows;  // content lines
    bool ok = false;
    std::int64_t header = -1;      // index into rows of the header line, -1: none
    std::size_t ncols = 0;         // fields per data row
    std::size_t n_data = 0;        // data rows
    std::vector<Field> header_fields;
    bool header_fits = false;      // the header has one field per column
    bool used_decimal_comma = false;
    std::size_t numeric_rows = 0;  // for choosing which error to report
    std::size_t numbers = 0;       // fields that are numbers, all rows
    PsdDiagnostic error;
};

Layout read_layout(const std::vector<Line>& lines, Sep sep) {
    Layout L;
    L.sep = sep;
    const bool comma_ok = sep != kComma;
    for (const Line& line : lines) {
        Row r{line.number, split_fields(line.text, sep), {}, -1, 0};
        r.values.resize(r.fields.size());
        for (std::size_t i = 0; i < r.fields.size(); ++i) {
            bool used = false;
            if (!parse_number(r.fields[i], comma_ok || r.fields[i].quoted, r.values[i], used)) {
                if (r.first_bad < 0) r.first_bad = static_cast<int>(i);
            } else {
                ++r.n_numbers;
                L.used_decimal_comma = L.used_decimal_comma || used;
            }
        }
        L.numeric_rows += r.numeric();
        L.numbers += static_cast<std::size_t>(r.n_numbers);
        L.rows.push_back(std::move(r));
    }
    try {
        if (L.rows.empty()) refuse(L.error, Status::bad_format, 0, 0, "no data rows (only blank or '#' lines)");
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
        L.ok = true;
    } catch (const Refusal&) {
        L.ok = false;
    }
    return L;
}

// ---- Header words ----------------------------------------------------------

enum Role : int { kUnknown = 0, kLower, kUpper, kSize, kUnder, kOver, kCount, kValue, kDensity, kMesh, kNumberShare };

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
                           "sieve", "opening"}))
        w.role = kSize;
    else if (pct || any_of(toks, {"volume", "vol", "mass", "weight", "wt", "fraction", "frac", "share", "frequency",
                                  "freq", "amount", "value", "percentage", "chan", "channel"}))
        w.role = kValue;
    return w;
}

// ---- Building the classes ---------------------------------------------------

constexpr double kUnitFactor[kSizeUnitCount] = {1.0, 1e-3, 1.0, 1e3};  // to micrometres

struct Table {
    const Layout& L;
    PsdDiagnostic& diag;
    std::vector<std::string> names;  // column names for messages
    SizeUnit unit = SizeUnit::none;  // of the sizes as written, for messages
    std::size_t first_row() const { return static_cast<std::size_t>(L.header + 1); }
    const Row& row(std::size_t k) const { return L.rows[first_row() + k]; }
    std::size_t n() const { return L.n_data; }
    double at(std::size_t k, int c) const { return row(k).values[static_cast<std::size_t>(c)]; }
    std::string col(int c) const {
        std::string s = "column " + std::to_string(c + 1);
        if (static_cast<std::size_t>(c) < names.size() && !names[c].empty()) s += " ('" + names[c] + "')";
        return s;
    }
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
            refuse(t.diag, Status::bad_format, t.row(idx[k]).line, c + 1, "line %lld, %s: a size must be > 0 (got %g)",
                   (long long)t.row(idx[k]).line, t.col(c).c_str(), x);
        if (!allow_equal && k > 0 && x == t.at(idx[k - 1], c))
            refuse(t.diag, Status::bad_format, t.row(idx[k]).line, c + 1,
                   "line %lld, %s: the size %g appears twice (also on line %lld)", (long long)t.row(idx[k]).line,
                   t.col(c).c_str(), x, (long long)t.row(idx[k - 1]).line);
    }
    return idx;
}

void check_nonnegative(const Table& t, int c) {
    for (std::size_t k = 0; k < t.n(); ++k)
        if (!(t.at(k, c) >= 0.0))
            refuse(t.diag, Status::bad_format, t.row(k).line, c + 1, "line %lld, %s: a value must be >= 0 (got %g)",
                   (long long)t.row(k).line, t.col(c).c_str(), t.at(k, c));
}

// Per-class values in file order of the classes: scale check and shares.
void set_shares(const Table& t, const std::vector<double>& values, int c, PsdData& out) {
    double sum = 0.0;
    for (double v : values) sum += v;
    out.value_sum = sum;
    out.full_scale = scale_of(sum);
    if (out.full_scale == 0.0)
        refuse(t.diag, Status::bad_shares, t.row(0).line, c + 1,
               "lines %lld-%lld, %s: the class values sum to %.6g; expected 100 (percent) or 1 (fractions), within "
               "0.5%%", (long long)t.row(0).line, (long long)t.row(t.n() - 1).line, t.col(c).c_str(), sum);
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
            refuse(t.diag, Status::bad_format, r.line, hi + 1,
                   "line %lld: a class must have lower < upper (got %g, %g)", (long long)r.line, a, b);
        if (k > 0 && a != out.edges.back())
            refuse(t.diag, Status::bad_format, r.line, lo + 1,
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
        refuse(t.diag, Status::bad_format, t.row(end).line, val + 1,
               "line %lld, %s: the %s size's value must be 0 (got %g): with sizes as %s edges it belongs to no class",
               (long long)t.row(end).line, t.col(val).c_str(), lower ? "largest" : "smallest", t.at(end, val),
               lower ? "lower" : "upper");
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
            refuse(t.diag, Status::bad_format, t.row(idx[k]).line, val + 1,
                   "line %lld, %s: the cumulative %s %s from %g (line %lld) to %g as the size grows",
                   (long long)t.row(idx[k]).line, t.col(val).c_str(), what, under ? "falls" : "rises", a,
                   (long long)t.row(idx[k - 1]).line, b);
    }
    const std::size_t full_row = under ? idx.back() : idx.front(), zero_row = under ? idx.front() : idx.back();
    const double full = t.at(full_row, val), zero = t.at(zero_row, val);
    out.full_scale = scale_of(full);
    if (out.full_scale == 0.0)
        refuse(t.diag, Status::bad_shares, t.row(full_row).line, val + 1,
               "line %lld, %s: the cumulative %s reaches %g at the %s size; expected 100 (percent) or 1 (fraction), "
               "within 0.5%%", (long long)t.row(full_row).line, t.col(val).c_str(), what, full,
               under ? "largest" : "smallest");
    if (zero > kPsdScaleTolerance * out.full_scale)
        refuse(t.diag, Status::bad_format, t.row(zero_row).line, val + 1,
               "line %lld, %s: %g%s of the volume is %s the %s size %g%s%s, a class with no %s edge: add a row with "
               "the size %s which the cumulative %s is 0", (long long)t.row(zero_row).line, t.col(val).c_str(), zero,
               out.full_scale == 100.0 ? "%" : "", under ? "below" : "above", under ? "smallest" : "largest",
               t.at(zero_row, sz), t.unit != SizeUnit::none ? " " : "",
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
            refuse(t.diag, Status::bad_format, t.row(k).line, sz + 1, "line %lld, %s: a diameter must be > 0 (got %g)",
                   (long long)t.row(k).line, t.col(sz).c_str(), x);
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
            refuse(t.diag, Status::bad_format, t.row(0).line, weight + 1, "lines %lld-%lld, %s: every number weight is 0",
                   (long long)t.row(0).line, (long long)t.row(t.n() - 1).line, t.col(weight).c_str());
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

const char kFormats[] = "classes, lower-edges, upper-edges, undersize, oversize or sample";

PsdKind decide(const Layout& L, const Table& t, const std::vector<ColumnWords>& w, PsdKind format, int& c_size,
               int& c_size2, int& c_value) {
    const int ncols = static_cast<int>(L.ncols);
    const std::int64_t hline = L.rows[L.header >= 0 ? L.header : 0].line;  // the header, else the first row
    int role_col[kNumberShare + 1];
    std::fill(std::begin(role_col), std::end(role_col), -1);
    for (int c = 0; c < ncols; ++c) {
        const Role r = w[c].role;
        if (r == kUnknown) continue;
        if (role_col[r] < 0) role_col[r] = c;
    }
    if (role_col[kMesh] >= 0)
        refuse(t.diag, Status::bad_format, hline, role_col[kMesh] + 1,
               "%s: mesh numbers are not sizes: give the sieve apertures (in um or mm)", t.col(role_col[kMesh]).c_str());
    if (role_col[kNumberShare] >= 0 && format == PsdKind::automatic)
        refuse(t.diag, Status::ambiguous, hline, role_col[kNumberShare] + 1,
               "%s: a share by number, not by volume: export the volume distribution, or name the format with "
               "--psd-format (%s)", t.col(role_col[kNumberShare]).c_str(), kFormats);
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
                c_value = value >= 0 ? value : need(other_than({c_size, c_size2}), "class values");
                return format;
            case PsdKind::sample:
                c_size = s0;
                c_value = count >= 0 ? count : ncols == 1 ? -1 : ncols == 2 ? 1 - s0 : need(-1, "number weights");
                return format;
            default: {
                c_size = s0;
                const int by_role = format == PsdKind::undersize ? under : format == PsdKind::oversize ? over : value;
                c_value = by_role >= 0 ? by_role : need(other_than({c_size}), "values");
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
        c_value = value >= 0 ? value : density >= 0 ? -3 : need(other_than({lo, hi}), "class values");
        if (c_value == -3)
            refuse(t.diag, Status::ambiguous, hline, density + 1,
                   "%s is a density (per unit of log size), not a share per class: if its values are shares per "
                   "class, say so with --psd-format classes", t.col(density).c_str());
        return PsdKind::classes;
    }
    if (count >= 0) {
        c_size = need(s >= 0 ? s : other_than({count}), "diameters");
        c_value = count;
        return PsdKind::sample;
    }
    if (density >= 0)
        refuse(t.diag, Status::ambiguous, hline, density + 1,
               "%s is a density (per unit of log size), not a share per class: name the format with --psd-format "
               "(%s)", t.col(density).c_str(), kFormats);
    if (value >= 0 && s >= 0) {
        c_size = s;
        c_value = value;
        if (s == lo) return PsdKind::lower_edges;
        if (s == hi) return PsdKind::upper_edges;
        refuse(t.diag, Status::ambiguous, hline, s + 1,
               "%s with one value per size (%s): is each size the lower or the upper edge of its class? Say so "
               "with --psd-format lower-edges or --psd-format upper-edges", t.col(s).c_str(), t.col(value).c_str());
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
                return dir > 0 ? PsdKind::undersize : PsdKind::oversize;
            }
        }
    }
    if (ncols == 1)
        refuse(t.diag, Status::ambiguous, hline, 1,
               "one column of numbers: if these are particle diameters, name the column 'diameter' or give "
               "--psd-format sample");
    refuse(t.diag, Status::ambiguous, hline, 0,
           "%zu columns%s: what they hold is not decided by the %s; name the format with --psd-format (%s)", L.ncols,
           L.header >= 0 ? "" : " and no header", L.header >= 0 ? "header or the values" : "values", kFormats);
}

SizeUnit header_unit(const Table& t, const std::vector<ColumnWords>& w, std::initializer_list<int> cols,
                     SizeUnit assumed) {
    SizeUnit u = SizeUnit::none;
    int from = -1;
    for (int c : cols) {
        if (c < 0 || w[c].unit == SizeUnit::none) continue;
        if (u != SizeUnit::none && w[c].unit != u)
            refuse(t.diag, Status::bad_format, t.L.rows[t.L.header >= 0 ? t.L.header : 0].line, c + 1,
                   "%s is in %s but %s in %s", t.col(c).c_str(), size_unit_name(static_cast<int>(w[c].unit)),
                   t.col(from).c_str(), size_unit_name(static_cast<int>(u)));
        u = w[c].unit;
        from = c;
    }
    if (u != SizeUnit::none && assumed != SizeUnit::none && u != assumed)
        refuse(t.diag, Status::ambiguous, t.L.rows[t.L.header >= 0 ? t.L.header : 0].line, from + 1,
               "%s states %s, but the unit given is %s", t.col(from).c_str(), size_unit_name(static_cast<int>(u)),
               size_unit_name(static_cast<int>(assumed)));
    return u != SizeUnit::none ? u : assumed;
}

// The classes or sample of one reading of the text (throws a Refusal).
void interpret(const Layout& L, PsdKind format, SizeUnit assumed, PsdData& out, PsdDiagnostic& diag);

void parse(const char* text, std::size_t len, PsdKind format, SizeUnit assumed, PsdData& out, PsdDiagnostic& diag) {
    const std::vector<Line> lines = split_lines(text, len, diag);
    std::vector<Layout> layouts;
    for (int s = 0; s < kSepCount; ++s) layouts.push_back(read_layout(lines, static_cast<Sep>(s)));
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
    const Layout* best = nullptr;
    for (const Layout& l : layouts)
        if (l.ok && (!best || better(l, *best))) best = &l;
    // The error to report: that of the reading in which most rows are
    // numbers, if it has more of them than the best reading has data rows
    // ("1,2,50" then "2,3": a short row, not one decimal-comma number).
    const Layout* most = &layouts[0];
    for (const Layout& l : layouts)
        if (l.numeric_rows > most->numeric_rows || (l.numeric_rows == most->numeric_rows && l.numbers > most->numbers))
            most = &l;
    if (!best || (!most->ok && most->numeric_rows > best->n_data)) {
        diag = most->error;
        throw Refusal{Status::bad_format};
    }
    // Commas as separators, or as the decimal commas of another reading of
    // the same rows: where both readings make sense, refuse.
    const Layout* alt = nullptr;
    for (const Layout& l : layouts) {
        if (l.sep == kComma || !l.ok || !comma.ok || !l.used_decimal_comma || l.n_data != comma.n_data ||
            l.header_fits != comma.header_fits)
            continue;
        if (best == &comma) alt = &l;
        else if (best == &l) alt = &comma;
    }
    if (!alt) {
        interpret(*best, format, assumed, out, diag);
        return;
    }
    PsdData a, b;
    PsdDiagnostic da, db;
    Status sa = Status::ok, sb = Status::ok;
    try {
        interpret(*best, format, assumed, a, da);
    } catch (const Refusal& r) {
        sa = r.status;
    }
    try {
        interpret(*alt, format, assumed, b, db);
    } catch (const Refusal& r) {
        sb = r.status;
    }
    if (sa == Status::ok && sb == Status::ok)
        refuse(diag, Status::ambiguous, best->rows[static_cast<std::size_t>(best->header + 1)].line, 0,
               "commas could separate fields or be decimal commas; separate the fields by ';' or tabs, or name "
               "the columns in a header");
    if (sa != Status::ok && sb == Status::ok) {
        out = std::move(b);
        return;
    }
    diag = da;
    if (sa != Status::ok) throw Refusal{sa};
    out = std::move(a);
}

void interpret(const Layout& L, PsdKind format, SizeUnit assumed, PsdData& out, PsdDiagnostic& diag) {
    Table t{L, diag, {}};
    std::vector<ColumnWords> words(L.ncols);
    for (std::size_t c = 0; c < L.ncols; ++c) {
        if (c < L.header_fields.size()) {
            words[c] = read_words(L.header_fields[c].text);
            t.names.push_back(shown(L.header_fields[c].text));
        } else {
            t.names.emplace_back();
        }
    }
    int c_size = -1, c_size2 = -1, c_value = -1;
    const PsdKind kind = decide(L, t, words, format, c_size, c_size2, c_value);
    for (int c : {c_size, c_size2, c_value}) {  // a column chosen by its name must be the only one of that name
        if (c < 0 || words[c].role == kUnknown) continue;
        for (std::size_t o = 0; o < L.ncols; ++o)
            if (static_cast<int>(o) != c && words[o].role == words[c].role)
                refuse(diag, Status::ambiguous, L.rows[L.header].line, static_cast<int>(o) + 1,
                       "line %lld: %s and %s name the same thing; name the format with --psd-format (%s)",
                       (long long)L.rows[L.header].line, t.col(std::min<int>(c, o)).c_str(),
                       t.col(std::max<int>(c, o)).c_str(), kFormats);
    }
    const SizeUnit unit = header_unit(t, words, {c_size, c_size2}, assumed);
    t.unit = unit;
    switch (kind) {
        case PsdKind::classes: build_classes(t, c_size, c_size2, c_value, out); break;
        case PsdKind::lower_edges: build_edges(t, c_size, c_value, true, out); break;
        case PsdKind::upper_edges: build_edges(t, c_size, c_value, false, out); break;
        case PsdKind::undersize: build_cumulative(t, c_size, c_value, true, out); break;
        case PsdKind::oversize: build_cumulative(t, c_size, c_value, false, out); break;
        default: build_sample(t, c_size, c_value, out); break;
    }
    const double f = kUnitFactor[static_cast<int>(unit)];
    std::vector<double>& sizes = kind == PsdKind::sample ? out.diameters : out.edges;
    if (f != 1.0)
        for (double& x : sizes) x *= f;
    out.size_min = *std::min_element(sizes.begin(), sizes.end());
    out.size_max = *std::max_element(sizes.begin(), sizes.end());
    if (!std::isfinite(out.size_max) || !(out.size_min > 0.0))
        refuse(diag, Status::bad_format, 0, c_size + 1, "%s: sizes out of the range of a double once converted to um",
               t.col(c_size).c_str());
    out.kind = kind;
    out.unit = unit;
    out.rows = static_cast<std::int64_t>(L.n_data);
}

}  // namespace

Status parse_psd_text(const char* text, std::size_t len, PsdKind format, SizeUnit assumed, PsdData& out,
                      PsdDiagnostic& diag) noexcept {
    try {
        diag = PsdDiagnostic{};
        if (!text && len > 0) return Status::null_pointer;
        if (static_cast<int>(format) < 0 || static_cast<int>(format) >= kPsdKindCount ||
            static_cast<int>(assumed) < 0 || static_cast<int>(assumed) >= kSizeUnitCount)
            return Status::invalid_value;
        PsdData data;
        parse(text ? text : "", len, format, assumed, data, diag);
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

const char* psd_kind_name(int kind) noexcept {
    static const char* const names[kPsdKindCount] = {"auto",      "classes",  "lower-edges", "upper-edges",
                                                     "undersize", "oversize", "sample"};
    return kind >= 0 && kind < kPsdKindCount ? names[kind] : nullptr;
}

const char* size_unit_name(int unit) noexcept {
    static const char* const names[kSizeUnitCount] = {"none", "nm", "um", "mm"};
    return unit >= 0 && unit < kSizeUnitCount ? names[unit] : nullptr;
}

}  // namespace rcpack
