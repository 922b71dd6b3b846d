// extern "C" layer of the size-distribution files of section 2 of
// rcpack.h: rcp_dist_add_psd (a buffer), rcp_dist_add_psd_file (the one
// place that reads a file), and the names of formats and units. The parsing
// is libsrc/psd_text.cpp; the classes or the sample go in through the table
// and sample kernels.
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "component.hpp"
#include "dist_handle.hpp"  // struct rcp_dist
#include "psd_text.hpp"
#include "shape.hpp"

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
static_assert(RCP_UNIT_MM + 1 == rcpack::kSizeUnitCount, "unit map");

// The size of the first version of rcp_psd_info: what a caller must provide.
// Later versions only append fields, so this number never changes.
constexpr std::int64_t kInfoSizeV1 = offsetof(rcp_psd_info, message) + RCPACK_PSD_MESSAGE_SIZE;
static_assert(kInfoSizeV1 == 328, "rcp_psd_info version 1 layout");

bool info_ok(const rcp_psd_info* info) { return !info || info->struct_size >= kInfoSizeV1; }

// Writes the version-1 fields of info (never past them).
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
    if (msg.size() >= RCPACK_PSD_MESSAGE_SIZE) msg = msg.substr(0, RCPACK_PSD_MESSAGE_SIZE - 4) + "...";
    std::memset(info->message, 0, RCPACK_PSD_MESSAGE_SIZE);
    std::memcpy(info->message, msg.data(), msg.size());
}

int add_text(rcp_dist* d, const char* text, std::size_t len, int format, int unit, double volume,
             rcp_psd_info* info) {
    PsdDiagnostic diag;
    if (format < 0 || format >= rcpack::kPsdKindCount || unit < 0 || unit >= rcpack::kSizeUnitCount ||
        !std::isfinite(volume) || !(volume >= 0.0)) {
        diag.message = !std::isfinite(volume) || !(volume >= 0.0) ? "the volume must be finite and >= 0"
                                                                  : "format or unit out of range";
        report(info, RCP_EINVAL, nullptr, diag);
        return RCP_EINVAL;
    }
    PsdData data;
    int s = rcpack_capi::guarded([&] {
        return rcpack::parse_psd_text(text, len, static_cast<PsdKind>(format), static_cast<SizeUnit>(unit), data,
                                      diag);
    });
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

}  // namespace

extern "C" {

int rcp_dist_add_psd(rcp_dist* d, const char* text, int64_t len, int format, int unit, double volume,
                     rcp_psd_info* info) {
    if (!info_ok(info)) return RCP_EINVAL;
    if (!d || !text) {
        report(info, RCP_ENULL, nullptr, PsdDiagnostic{0, 0, rcp_strerror(RCP_ENULL)});
        return RCP_ENULL;
    }
    if (len < 0) {
        report(info, RCP_EINVAL, nullptr, PsdDiagnostic{0, 0, "the length must be >= 0"});
        return RCP_EINVAL;
    }
    return add_text(d, text, static_cast<std::size_t>(len), format, unit, volume, info);
}

int rcp_dist_add_psd_file(rcp_dist* d, const char* path, int format, int unit, double volume,
                          rcp_psd_info* info) {
    if (!info_ok(info)) return RCP_EINVAL;
    if (!d || !path) {
        report(info, RCP_ENULL, nullptr, PsdDiagnostic{0, 0, rcp_strerror(RCP_ENULL)});
        return RCP_ENULL;
    }
    std::vector<char> text;
    std::string why;
    const int s = rcpack_capi::guarded([&] {
        std::FILE* f = std::fopen(path, "rb");
        if (!f) {
            why = std::string("cannot open: ") + std::strerror(errno);
            return Status::io_error;
        }
        char buf[1 << 16];
        std::size_t got;
        try {
            while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) text.insert(text.end(), buf, buf + got);
        } catch (...) {
            std::fclose(f);
            throw;
        }
        const int e = errno;
        const bool failed = std::ferror(f);
        std::fclose(f);
        if (failed) {
            why = std::string("cannot read: ") + std::strerror(e);
            return Status::io_error;
        }
        return Status::ok;
    });
    if (s != RCP_SUCCESS) {
        report(info, s, nullptr, PsdDiagnostic{0, 0, s == RCP_EIO ? why : rcp_strerror(s)});
        return s;
    }
    return add_text(d, text.data() ? text.data() : "", text.size(), format, unit, volume, info);
}

const char* rcp_psd_kind_name(int kind) { return rcpack::psd_kind_name(kind); }

const char* rcp_unit_name(int unit) { return rcpack::size_unit_name(unit); }

}  // extern "C"
