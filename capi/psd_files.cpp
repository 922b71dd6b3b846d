// SPDX-License-Identifier: MIT
// extern "C" layer of the size-distribution files of section 2 of
// rcpack.h: rcp_dist_add_psd (a buffer), rcp_dist_add_psd_file (the one
// place that reads a file), and the names of formats and units. The parsing
// is libsrc/psd/psd_text.cpp; the classes or the sample go in through the table
// and sample kernels.
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "distribution/component.hpp"
#include "dist_handle.hpp"  // struct rcp_dist
#include "psd/psd_text.hpp"
#include "distribution/shape.hpp"

namespace {

using rcpack::PsdData;
using rcpack::PsdDiagnostic;
using rcpack::PsdKind;
using rcpack::SizeUnit;
using rcpack::Status;

static_assert(RCP_PSD_AUTO == static_cast<int>(PsdKind::automatic), "kind map");
static_assert(RCP_PSD_CLASSES == static_cast<int>(PsdKind::classes), "kind map");
static_assert(RCP_PSD_LOWER_EDGES == static_cast<int>(PsdKind::lower_edges), "kind map");
static_assert(RCP_PSD_UPPER_EDGES == static_cast<int>(PsdKind::upper_edges), "kind map");
static_assert(RCP_PSD_UNDERSIZE == static_cast<int>(PsdKind::undersize), "kind map");
static_assert(RCP_PSD_OVERSIZE == static_cast<int>(PsdKind::oversize), "kind map");
static_assert(RCP_PSD_SAMPLE == static_cast<int>(PsdKind::sample), "kind map");
static_assert(RCP_PSD_SAMPLE + 1 == rcpack::kPsdKindCount, "kind map");
static_assert(RCP_UNIT_NONE == static_cast<int>(SizeUnit::none), "unit map");
static_assert(RCP_UNIT_NM == static_cast<int>(SizeUnit::nm), "unit map");
static_assert(RCP_UNIT_UM == static_cast<int>(SizeUnit::um), "unit map");
static_assert(RCP_UNIT_MM == static_cast<int>(SizeUnit::mm), "unit map");
static_assert(RCP_UNIT_PHI == static_cast<int>(SizeUnit::phi), "unit map");
static_assert(RCP_UNIT_PHI + 1 == rcpack::kSizeUnitCount, "unit map");
static_assert(RCP_TEXT_UTF8 == static_cast<int>(rcpack::TextEncoding::utf8), "encoding map");
static_assert(RCP_TEXT_UTF16LE == static_cast<int>(rcpack::TextEncoding::utf16le), "encoding map");
static_assert(RCP_TEXT_UTF16BE == static_cast<int>(rcpack::TextEncoding::utf16be), "encoding map");

// The sizes of the versions of rcp_psd_info: a caller provides at least
// the first. Later versions only append fields, so these never change.
constexpr std::int64_t kInfoSizeV1 = offsetof(rcp_psd_info, message) + RCPACK_PSD_MESSAGE_SIZE;
constexpr std::int64_t kInfoSizeV2 = offsetof(rcp_psd_info, value_name) + RCPACK_PSD_NAME_SIZE;
static_assert(kInfoSizeV1 == RCPACK_PSD_INFO_SIZE_V1 && kInfoSizeV1 == 328, "rcp_psd_info version 1 layout");
static_assert(kInfoSizeV2 == RCPACK_PSD_INFO_SIZE_V2, "rcp_psd_info version 2 layout");
constexpr std::int64_t kInfoSizeV3 = offsetof(rcp_psd_info, reserved2) + sizeof(int);
static_assert(kInfoSizeV3 == RCPACK_PSD_INFO_SIZE_V3 && sizeof(rcp_psd_info) == kInfoSizeV3,
              "rcp_psd_info version 3 layout");
static_assert(RCP_PSD_DECIDE_FORMAT == static_cast<int>(rcpack::PsdDecide::format) &&
                  RCP_PSD_DECIDE_UNIT == static_cast<int>(rcpack::PsdDecide::unit) &&
                  RCP_PSD_DECIDE_COLUMN == static_cast<int>(rcpack::PsdDecide::column) &&
                  RCP_PSD_DECIDE_DECIMAL == static_cast<int>(rcpack::PsdDecide::decimal),
              "decide map");

// This API's spelling of the option that would decide a refusal (the
// header's rcp_psd_info, version 3): "format RCP_PSD_LOWER_EDGES or
// RCP_PSD_UPPER_EDGES".
std::string c_spelling(const PsdDiagnostic& diag) {
    static const char* const kinds[] = {"RCP_PSD_AUTO",      "RCP_PSD_CLASSES",   "RCP_PSD_LOWER_EDGES",
                                        "RCP_PSD_UPPER_EDGES", "RCP_PSD_UNDERSIZE", "RCP_PSD_OVERSIZE",
                                        "RCP_PSD_SAMPLE"};
    static const char* const units[] = {"RCP_UNIT_NONE", "RCP_UNIT_NM", "RCP_UNIT_UM", "RCP_UNIT_MM", "RCP_UNIT_PHI"};
    static_assert(sizeof kinds / sizeof *kinds == rcpack::kPsdKindCount, "kind names");
    static_assert(sizeof units / sizeof *units == rcpack::kSizeUnitCount, "unit names");
    auto list = [&](const char* const* names, int count) {
        std::string out;
        const std::size_t n = diag.decide_values.size();
        for (std::size_t k = 0; k < n; ++k) {
            const int v = diag.decide_values[k];
            if (k) out += k + 1 == n ? " or " : ", ";
            out += v >= 0 && v < count ? names[v] : "?";
        }
        return out;
    };
    switch (diag.decide_by) {
        case rcpack::PsdDecide::format: return "format " + list(kinds, rcpack::kPsdKindCount);
        case rcpack::PsdDecide::unit: return "unit " + list(units, rcpack::kSizeUnitCount);
        case rcpack::PsdDecide::column: return "column (a number) or column_name";
        case rcpack::PsdDecide::decimal: return "decimal_mark '.' or ','";
        default: return "";
    }
}
constexpr std::int64_t kOptionsSizeV1 = offsetof(rcp_psd_options, column_name) + sizeof(const char*);
static_assert(kOptionsSizeV1 == RCPACK_PSD_OPTIONS_SIZE_V1 && sizeof(rcp_psd_options) == kOptionsSizeV1,
              "rcp_psd_options version 1 layout");

// A diagnostic of this layer: a message, no line.
PsdDiagnostic said(std::string message) {
    PsdDiagnostic d;
    d.message = std::move(message);
    return d;
}

bool info_ok(const rcp_psd_info* info) { return !info || info->struct_size >= kInfoSizeV1; }

// Writes the fields of info that its struct_size holds (never past them).
void report(rcp_psd_info* info, int status, const PsdData* data, const PsdDiagnostic& diag) {
    if (!info) return;
    info->kind = data ? static_cast<int>(data->kind) : 0;
    info->unit = data ? static_cast<int>(data->unit) : 0;
    info->rows = data ? data->rows : 0;
    info->line = status == RCP_SUCCESS ? 0 : diag.line;
    info->column = status == RCP_SUCCESS ? 0 : diag.column;
    info->reserved = 0;
    info->size_min = data ? data->size_min : 0.0;
    info->size_max = data ? data->size_max : 0.0;
    info->value_sum = data ? data->value_sum : 0.0;
    info->full_scale = data ? data->full_scale : 0.0;
    std::string msg = status == RCP_SUCCESS ? std::string() : diag.message.empty() ? rcp_strerror(status) : diag.message;
    // The reader's words, cut to leave room for the option's spelling.
    const bool decide = status != RCP_SUCCESS && diag.decide_by != rcpack::PsdDecide::none;
    const std::string spelled = decide ? " with " + c_spelling(diag) : std::string();
    const std::size_t room = RCPACK_PSD_MESSAGE_SIZE - 1 - spelled.size();
    if (msg.size() > room) {
        std::size_t n = room - 3;
        while (n > 0 && (static_cast<unsigned char>(msg[n]) & 0xC0) == 0x80) --n;  // not inside a character
        msg = msg.substr(0, n) + "...";
    }
    const std::size_t base = msg.size();
    msg += spelled;
    std::memset(info->message, 0, RCPACK_PSD_MESSAGE_SIZE);
    std::memcpy(info->message, msg.data(), msg.size());
    if (info->struct_size < kInfoSizeV2) return;
    info->lines_after = data ? data->lines_after : 0;
    info->value_column = data ? data->value_column : 0;
    info->value_columns = data ? data->value_columns : static_cast<int>(diag.candidates.size());
    info->horizontal = data && data->horizontal;
    info->encoding = data ? static_cast<int>(data->encoding) : 0;
    info->decimal_mark = data ? data->decimal_mark : 0;
    info->thousands_mark = data ? data->thousands_mark : 0;
    std::memset(info->value_name, 0, RCPACK_PSD_NAME_SIZE);
    if (data) {
        std::size_t n = std::min<std::size_t>(data->value_name.size(), RCPACK_PSD_NAME_SIZE - 1);
        while (n > 0 && n < data->value_name.size() && (static_cast<unsigned char>(data->value_name[n]) & 0xC0) == 0x80)
            --n;  // not inside a UTF-8 character
        std::memcpy(info->value_name, data->value_name.data(), n);
    }
    if (info->struct_size < kInfoSizeV3) return;
    info->decide_by = decide ? static_cast<int>(diag.decide_by) : 0;
    info->message_base = static_cast<int>(base);
    std::memset(info->decide_values, 0, sizeof info->decide_values);
    info->n_decide_values = 0;
    if (decide)
        for (int v : diag.decide_values)
            if (info->n_decide_values < 8) info->decide_values[info->n_decide_values++] = v;
    info->reserved2 = 0;
}

// The options as the kernel takes them; false (and the message) if invalid.
bool options_of(const rcp_psd_options* opt, rcpack::PsdOptions& o, PsdDiagnostic& diag) {
    if (!opt) return true;
    if (opt->struct_size < kOptionsSizeV1) {
        diag.message = "rcp_psd_options: struct_size is smaller than version 1 of the struct";
        return false;
    }
    if (opt->format < 0 || opt->format >= rcpack::kPsdKindCount || opt->unit < 0 || opt->unit >= rcpack::kSizeUnitCount) {
        diag.message = "format or unit out of range";
        return false;
    }
    if (opt->column < 0 || (opt->column > 0 && opt->column_name)) {
        diag.message = opt->column < 0 ? "the column must be >= 1 (0: decided by the text)"
                                       : "give the column by its number or by its name, not both";
        return false;
    }
    if (!(opt->decimal_mark == 0 || opt->decimal_mark == '.' || opt->decimal_mark == ',')) {
        diag.message = "the decimal mark must be '.', ',' or 0 (decided by the text)";
        return false;
    }
    o.format = static_cast<PsdKind>(opt->format);
    o.assumed = static_cast<SizeUnit>(opt->unit);
    o.column = opt->column;
    o.column_name = opt->column_name;
    o.decimal_mark = static_cast<char>(opt->decimal_mark);
    return true;
}

// A file's bytes: a buffer not value-initialised (every byte kept is read
// into it), grown by doubling when the file's size is not known.
struct FileText {
    std::unique_ptr<char[]> bytes;
    std::size_t size = 0, capacity = 0;
    const char* data() const { return bytes ? bytes.get() : ""; }
    void reserve(std::size_t n) {
        if (n <= capacity) return;
        std::unique_ptr<char[]> more(new char[n]);
        if (size) std::memcpy(more.get(), bytes.get(), size);
        bytes = std::move(more);
        capacity = n;
    }
    void release() {
        bytes.reset();
        size = capacity = 0;
    }
};

// The whole file at path; RCP_SUCCESS or RCP_EIO (why says why) or RCP_ENOMEM.
// Read once into a buffer of the file's size where it has one (a regular
// file), so that a long list costs its own size and no more; then to the
// end in pieces (a pipe, or a file that grew).
int read_file(const char* path, FileText& text, std::string& why) {
    return rcpack_capi::guarded([&] {
        std::FILE* f = std::fopen(path, "rb");
        if (!f) {
            why = std::string("cannot open: ") + std::strerror(errno);
            return Status::io_error;
        }
        int read_errno = 0;
        try {
            // A first piece, so that what cannot be read (a directory) is
            // refused by the read, before any size is believed.
            char first[1 << 12];
            const std::size_t head = std::fread(first, 1, sizeof first, f);
            if (std::ferror(f)) read_errno = errno;
            long size = static_cast<long>(head);
            if (!std::ferror(f) && head == sizeof first) {
                if (std::fseek(f, 0, SEEK_END) == 0) {  // a file that has a size: back to where the piece ended
                    size = std::max(size, std::ftell(f));
                    if (std::fseek(f, static_cast<long>(head), SEEK_SET) != 0) {
                        why = std::string("cannot read: ") + std::strerror(errno);
                        std::fclose(f);
                        return Status::io_error;
                    }
                } else {
                    std::clearerr(f);  // no size (a pipe): read on from where the piece ended
                }
            }
            if (!std::ferror(f)) {
                text.reserve(static_cast<std::size_t>(size) + 1);  // + 1: the end is seen without a regrowth
                std::memcpy(text.bytes.get(), first, head);
                text.size = head;
                for (;;) {
                    if (text.size == text.capacity) text.reserve(2 * text.capacity + (1 << 16));
                    const std::size_t got = std::fread(text.bytes.get() + text.size, 1, text.capacity - text.size, f);
                    text.size += got;
                    if (got == 0) break;
                }
                if (std::ferror(f)) read_errno = errno;
            }
        } catch (...) {
            std::fclose(f);
            throw;
        }
        const bool failed = std::ferror(f);
        std::fclose(f);
        if (failed) {
            why = std::string("cannot read: ") + std::strerror(read_errno);
            return Status::io_error;
        }
        return Status::ok;
    });
}

// Reads the text and adds what it holds. release is called once the text
// has been read and before the component is built, so that a long file's
// bytes are not held beside the sample's sums.
template <class Release>
int add_text(rcp_dist* d, const char* text, std::size_t len, const rcpack::PsdOptions& opt, double volume,
             rcp_psd_info* info, Release release) {
    PsdDiagnostic diag;
    if (!std::isfinite(volume) || !(volume >= 0.0)) {
        diag.message = "the volume must be finite and >= 0";
        report(info, RCP_EINVAL, nullptr, diag);
        return RCP_EINVAL;
    }
    PsdData data;
    int s = rcpack_capi::guarded([&] {
        return rcpack::parse_psd_text(text, len, opt, data, diag);
    });
    release();
    if (s == RCP_SUCCESS) {
        s = rcpack_capi::guarded([&] {
            rcpack::ShapePtr shape;
            const Status made =
                data.kind == PsdKind::sample
                    ? rcpack::make_sample(static_cast<std::int64_t>(data.diameters.size()), data.diameters.data(),
                                          data.weights.empty() ? nullptr : data.weights.data(), shape)
                    : rcpack::make_table(static_cast<std::int64_t>(data.shares.size()), data.edges.data(),
                                         data.shares.data(), shape);
            if (made != Status::ok) return made;
            return d->add(rcpack::shape_component(std::move(shape), volume));
        });
        if (s != RCP_SUCCESS) {
            diag.message = std::string("the ") + rcpack::psd_kind_name(static_cast<int>(data.kind)) +
                           " read cannot be added: " + rcp_strerror(s);
            if (s == RCP_ERANGE)
                diag.message += " (sizes may span at most RCPACK_DIAMETER_RATIO_MAX, with the other components too)";
        }
    }
    report(info, s, s == RCP_SUCCESS || s == RCP_ERANGE ? &data : nullptr, diag);
    return s;
}


// Options from the arguments of the functions without an options struct.
bool legacy_options(int format, int unit, rcpack::PsdOptions& o) {
    if (format < 0 || format >= rcpack::kPsdKindCount || unit < 0 || unit >= rcpack::kSizeUnitCount) return false;
    o.format = static_cast<PsdKind>(format);
    o.assumed = static_cast<SizeUnit>(unit);
    return true;
}

int add_psd(rcp_dist* d, const char* text, int64_t len, const rcpack::PsdOptions& o, double volume,
            rcp_psd_info* info) {
    if (!d || !text) {
        report(info, RCP_ENULL, nullptr, said(rcp_strerror(RCP_ENULL)));
        return RCP_ENULL;
    }
    if (len < 0) {
        report(info, RCP_EINVAL, nullptr, said("the length must be >= 0"));
        return RCP_EINVAL;
    }
    return add_text(d, text, static_cast<std::size_t>(len), o, volume, info, [] {});
}

int add_psd_file(rcp_dist* d, const char* path, const rcpack::PsdOptions& o, double volume, rcp_psd_info* info) {
    if (!d || !path) {
        report(info, RCP_ENULL, nullptr, said(rcp_strerror(RCP_ENULL)));
        return RCP_ENULL;
    }
    FileText text;
    std::string why;
    const int s = read_file(path, text, why);
    if (s != RCP_SUCCESS) {
        report(info, s, nullptr, said(s == RCP_EIO ? why : rcp_strerror(s)));
        return s;
    }
    return add_text(d, text.data(), text.size, o, volume, info, [&text] { text.release(); });
}

int columns_of(const char* text, std::size_t len, rcpack::PsdOptions o, int* columns, int capacity, int* count,
               rcp_psd_info* info) {
    o.list_columns = true;
    o.column = 0;
    o.column_name = nullptr;
    PsdData data;
    PsdDiagnostic diag;
    int s = rcpack_capi::guarded([&] { return rcpack::parse_psd_text(text, len, o, data, diag); });
    if (s != RCP_SUCCESS) {
        report(info, s, nullptr, diag);
        return s;
    }
    *count = static_cast<int>(data.candidates.size());
    for (int k = 0; k < *count && k < capacity; ++k) columns[k] = data.candidates[static_cast<std::size_t>(k)];
    data.kind = PsdKind::automatic;
    data.value_columns = *count;
    report(info, RCP_SUCCESS, &data, diag);
    return RCP_SUCCESS;
}

int check_columns_args(const rcp_psd_options* opt, int* columns, int capacity, int* count, rcpack::PsdOptions& o,
                       rcp_psd_info* info) {
    PsdDiagnostic diag;
    if (!count || (capacity > 0 && !columns)) {
        report(info, RCP_ENULL, nullptr, said(rcp_strerror(RCP_ENULL)));
        return RCP_ENULL;
    }
    if (capacity < 0) {
        report(info, RCP_EINVAL, nullptr, said("the capacity must be >= 0"));
        return RCP_EINVAL;
    }
    rcp_psd_options copy;
    if (opt && opt->struct_size < kOptionsSizeV1) {
        report(info, RCP_EINVAL, nullptr, said("rcp_psd_options: struct_size is smaller than version 1 of the struct"));
        return RCP_EINVAL;
    }
    if (opt) {
        std::memcpy(&copy, opt, kOptionsSizeV1);  // version 1: all this library reads
        copy.column = 0;
        copy.column_name = nullptr;
    }
    if (!options_of(opt ? &copy : nullptr, o, diag)) {
        report(info, RCP_EINVAL, nullptr, diag);
        return RCP_EINVAL;
    }
    return RCP_SUCCESS;
}

}  // namespace

extern "C" {

int rcp_dist_add_psd(rcp_dist* d, const char* text, int64_t len, int format, int unit, double volume,
                     rcp_psd_info* info) {
    if (!info_ok(info)) return RCP_EINVAL;
    rcpack::PsdOptions o;
    if (d && text && len >= 0 && std::isfinite(volume) && volume >= 0.0 && !legacy_options(format, unit, o)) {
        report(info, RCP_EINVAL, nullptr, said("format or unit out of range"));
        return RCP_EINVAL;
    }
    return add_psd(d, text, len, o, volume, info);
}

int rcp_dist_add_psd_file(rcp_dist* d, const char* path, int format, int unit, double volume,
                          rcp_psd_info* info) {
    if (!info_ok(info)) return RCP_EINVAL;
    rcpack::PsdOptions o;
    if (d && path && std::isfinite(volume) && volume >= 0.0 && !legacy_options(format, unit, o)) {
        report(info, RCP_EINVAL, nullptr, said("format or unit out of range"));
        return RCP_EINVAL;
    }
    return add_psd_file(d, path, o, volume, info);
}

int rcp_dist_add_psd_opt(rcp_dist* d, const char* text, int64_t len, const rcp_psd_options* opt, double volume,
                         rcp_psd_info* info) {
    if (!info_ok(info)) return RCP_EINVAL;
    rcpack::PsdOptions o;
    PsdDiagnostic diag;
    if (d && text && len >= 0 && !options_of(opt, o, diag)) {
        report(info, RCP_EINVAL, nullptr, diag);
        return RCP_EINVAL;
    }
    return add_psd(d, text, len, o, volume, info);
}

int rcp_dist_add_psd_file_opt(rcp_dist* d, const char* path, const rcp_psd_options* opt, double volume,
                              rcp_psd_info* info) {
    if (!info_ok(info)) return RCP_EINVAL;
    rcpack::PsdOptions o;
    PsdDiagnostic diag;
    if (d && path && !options_of(opt, o, diag)) {
        report(info, RCP_EINVAL, nullptr, diag);
        return RCP_EINVAL;
    }
    return add_psd_file(d, path, o, volume, info);
}

int rcp_psd_columns(const char* text, int64_t len, const rcp_psd_options* opt, int* columns, int capacity,
                    int* count, rcp_psd_info* info) {
    if (!info_ok(info)) return RCP_EINVAL;
    if (!text) {
        report(info, RCP_ENULL, nullptr, said(rcp_strerror(RCP_ENULL)));
        return RCP_ENULL;
    }
    if (len < 0) {
        report(info, RCP_EINVAL, nullptr, said("the length must be >= 0"));
        return RCP_EINVAL;
    }
    rcpack::PsdOptions o;
    const int s = check_columns_args(opt, columns, capacity, count, o, info);
    if (s != RCP_SUCCESS) return s;
    return columns_of(text, static_cast<std::size_t>(len), o, columns, capacity, count, info);
}

int rcp_psd_file_columns(const char* path, const rcp_psd_options* opt, int* columns, int capacity, int* count,
                         rcp_psd_info* info) {
    if (!info_ok(info)) return RCP_EINVAL;
    if (!path) {
        report(info, RCP_ENULL, nullptr, said(rcp_strerror(RCP_ENULL)));
        return RCP_ENULL;
    }
    rcpack::PsdOptions o;
    int s = check_columns_args(opt, columns, capacity, count, o, info);
    if (s != RCP_SUCCESS) return s;
    FileText text;
    std::string why;
    s = read_file(path, text, why);
    if (s != RCP_SUCCESS) {
        report(info, s, nullptr, said(s == RCP_EIO ? why : rcp_strerror(s)));
        return s;
    }
    return columns_of(text.data(), text.size, o, columns, capacity, count, info);
}

const char* rcp_psd_kind_name(int kind) { return rcpack::psd_kind_name(kind); }

const char* rcp_unit_name(int unit) { return rcpack::size_unit_name(unit); }

}  // extern "C"
