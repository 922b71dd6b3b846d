// SPDX-License-Identifier: MIT
// Helpers of the size-distribution reader's tests: the corpus path, an
// info struct filled with a pattern, and a file or text read into a fresh
// distribution with the phi of the component alone.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "rcpack.h"
#include "test_util.hpp"

namespace {

std::string data_path(const std::string& name) { return std::string(RCPACK_TEST_DATA_DIR) + "/psd/" + name; }

rcp_psd_info new_info() {
    rcp_psd_info info;
    std::memset(&info, 0x5a, sizeof info);
    info.struct_size = sizeof info;
    return info;
}

struct Read {
    int status;
    rcp_psd_info info;
    double phi;  // phi at N = 16000 of the component alone (-1 if refused)
};

Read read_file(const std::string& path, int format = RCP_PSD_AUTO, int unit = RCP_UNIT_NONE) {
    DistPtr d = make_dist({});
    Read r{0, new_info(), -1.0};
    r.status = rcp_dist_add_psd_file(d.get(), path.c_str(), format, unit, 1.0, &r.info);
    if (r.status == RCP_SUCCESS) r.phi = phi_of(d.get(), 16000);
    return r;
}

Read read_text(const std::string& text, int format = RCP_PSD_AUTO, int unit = RCP_UNIT_NONE) {
    DistPtr d = make_dist({});
    Read r{0, new_info(), -1.0};
    r.status = rcp_dist_add_psd(d.get(), text.data(), static_cast<int64_t>(text.size()), format, unit, 1.0, &r.info);
    if (r.status == RCP_SUCCESS) r.phi = phi_of(d.get(), 16000);
    return r;
}

std::string read_bytes(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// The same through the options struct.
Read read_file_opt(const std::string& path, const rcp_psd_options& opt) {
    DistPtr d = make_dist({});
    Read r{0, new_info(), -1.0};
    r.status = rcp_dist_add_psd_file_opt(d.get(), path.c_str(), &opt, 1.0, &r.info);
    if (r.status == RCP_SUCCESS) r.phi = phi_of(d.get(), 16000);
    return r;
}

rcp_psd_options options(int column = 0, const char* name = nullptr, int decimal_mark = 0) {
    rcp_psd_options o;
    std::memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    o.column = column;
    o.column_name = name;
    o.decimal_mark = decimal_mark;
    return o;
}

}  // namespace
