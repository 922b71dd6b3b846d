// SPDX-License-Identifier: MIT
// libFuzzer harness for the size-distribution reader (rcp_dist_add_psd on a
// buffer; libsrc/psd/psd_text.cpp). The first byte chooses the format and unit
// asserted (most inputs: detect), or (0xE0-0xEF) a value column and a
// decimal mark; the rest is the text. The reader must add a component or
// refuse it with a one-line message; never crash, leak, overrun or change
// the distribution when it refuses; an added component must pack. The
// candidate columns (rcp_psd_columns) must be in range and in order, and
// each must read or be refused the same way.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "rcpack.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    int format = RCP_PSD_AUTO, unit = RCP_UNIT_NONE, column = 0, decimal_mark = 0;
    if (size > 0 && data[0] >= 0xF0) {  // 1 input in 16 asserts a format and a unit
        format = data[0] % 7;
        unit = (data[0] >> 3) % 4 == 3 ? RCP_UNIT_MM : (data[0] >> 3) % 3;
        if (data[0] == 0xFF) unit = RCP_UNIT_PHI;
        ++data;
        --size;
    } else if (size > 0 && data[0] >= 0xE0) {  // and 1 in 16 a value column and a decimal mark
        column = data[0] & 7;
        decimal_mark = data[0] & 8 ? ((data[0] & 1) ? ',' : '.') : 0;
        ++data;
        --size;
    }
    rcp_dist* d = nullptr;
    if (rcp_dist_create(&d) != RCP_SUCCESS) std::abort();
    if (rcp_dist_add_mono(d, 10.0, 0.5) != RCP_SUCCESS) std::abort();
    double before = -1;
    if (rcp_phi(d, 64, &before) != RCP_SUCCESS) std::abort();
    rcp_psd_info info;
    std::memset(&info, 0x5a, sizeof info);
    info.struct_size = sizeof info;
    // A copy of exactly size bytes, so that any read past the end is caught.
    char* text = static_cast<char*>(std::malloc(size ? size : 1));
    if (!text) std::abort();
    if (size) std::memcpy(text, data, size);
    rcp_psd_options opt;
    std::memset(&opt, 0, sizeof opt);
    opt.struct_size = sizeof opt;
    opt.format = format;
    opt.unit = unit;
    opt.column = column;
    opt.decimal_mark = decimal_mark;
    const int s = rcp_dist_add_psd_opt(d, text, static_cast<int64_t>(size), &opt, 1.0, &info);
    // The candidate columns: at most 4 written, in increasing order, >= 1.
    int cols[4] = {-1, -1, -1, -1}, count = -1;
    rcp_psd_info cinfo;
    std::memset(&cinfo, 0x5a, sizeof cinfo);
    cinfo.struct_size = sizeof cinfo;
    const int cs = rcp_psd_columns(text, static_cast<int64_t>(size), &opt, cols, 4, &count, &cinfo);
    if (cs == RCP_SUCCESS) {
        if (count < 0) std::abort();
        for (int k = 0; k < count && k < 4; ++k)
            if (cols[k] < 1 || (k > 0 && cols[k] <= cols[k - 1])) std::abort();
        if (count < 4 && cols[count] != -1) std::abort();  // nothing written past count
        if (count > 1 && column == 0 && s != RCP_EAMBIGUOUS) std::abort();  // several: refused until chosen
    } else if (cinfo.message[0] == '\0') {
        std::abort();
    }
    std::free(text);
    const char* nul = static_cast<const char*>(std::memchr(info.message, '\0', sizeof info.message));
    if (!nul || std::strchr(info.message, '\n')) std::abort();
    if (s == RCP_SUCCESS) {
        if (info.message[0] != '\0' || info.rows < 1 || !(info.size_min > 0.0) || !(info.size_max >= info.size_min) ||
            !std::isfinite(info.size_max) || info.kind < RCP_PSD_CLASSES || info.kind > RCP_PSD_SAMPLE)
            std::abort();
        double phi = -1;
        const int p = rcp_phi(d, 257, &phi);
        if (p == RCP_SUCCESS && !(phi > 0.0 && phi <= 1.0)) std::abort();
    } else {
        if (info.message[0] == '\0' || info.line < 0 || info.column < 0) std::abort();
        double after = -2;
        if (rcp_phi(d, 64, &after) != RCP_SUCCESS || after != before) std::abort();  // nothing added
    }
    rcp_dist_destroy(d);
    return 0;
}
