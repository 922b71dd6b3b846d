// SPDX-License-Identifier: MIT
// Every public function against every class of bad input. The table below
// is the single source: this program checks each
// row (the status, and that nothing was lost: the distribution's phi and the
// caller's outputs are as before), and `--markdown` prints it for docs/c-api.md,
// where tests/api/check_bad_input_table.py keeps the two identical.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "rcpack.h"

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
constexpr double kSentinel = 42.0;

const char* name(int s) {
    switch (s) {
        case RCP_SUCCESS: return "RCP_SUCCESS";
        case RCP_ENULL: return "RCP_ENULL";
        case RCP_EINVAL: return "RCP_EINVAL";
        case RCP_EN_RANGE: return "RCP_EN_RANGE";
        case RCP_ENOMEM: return "RCP_ENOMEM";
        case RCP_EEMPTY: return "RCP_EEMPTY";
        case RCP_EUNSORTED: return "RCP_EUNSORTED";
        case RCP_EBADROD: return "RCP_EBADROD";
        case RCP_EZERORODS: return "RCP_EZERORODS";
        case RCP_ERANGE: return "RCP_ERANGE";
        case RCP_EWORKSPACE: return "RCP_EWORKSPACE";
        case RCP_ESHARES: return "RCP_ESHARES";
        case RCP_EFORMAT: return "RCP_EFORMAT";
        case RCP_EAMBIGUOUS: return "RCP_EAMBIGUOUS";
        case RCP_EIO: return "RCP_EIO";
        case RCP_ECANCELLED: return "RCP_ECANCELLED";
        default: return "other";
    }
}

// Fixture for one row: a distribution with two components, its phi, and
// caller outputs preset to a sentinel.
struct Ctx {
    rcp_dist* d = nullptr;
    rcp_dist* empty = nullptr;
    double phi = kSentinel, line = kSentinel;
    std::vector<double> rods = std::vector<double>(8, kSentinel), left = std::vector<double>(8, kSentinel);
    std::vector<double> good = {1.0, 0.8, 0.8, 0.3, 0.1, 0.0, 0.0, 0.0};
    std::vector<double> work = std::vector<double>(64);  // scratch for 8 rods (23 doubles) and more
    int64_t lwork = 42;                                  // rcp_workspace_size's output
    Ctx() {
        rcp_dist_create(&d);
        rcp_dist_add_lognormal(d, 1.0, 0.5, 1.0);
        rcp_dist_add_mono(d, 2.0, 0.5);
        rcp_dist_create(&empty);
    }
    ~Ctx() {
        rcp_dist_destroy(d);
        rcp_dist_destroy(empty);
    }
    double phi_now() const {
        double p = -1;
        return rcp_phi(d, 1000, &p) == RCP_SUCCESS ? p : -1;
    }
};

struct Row {
    const char* function;
    const char* input;
    int expected;
    std::function<int(Ctx&)> call;
};

int add_psd(rcp_dist* d, const char* text) {
    return rcp_dist_add_psd(d, text, static_cast<int64_t>(std::strlen(text)), RCP_PSD_AUTO, RCP_UNIT_NONE, 1.0, nullptr);
}

// rcp_pack3d of two spheres of c.d with options edited by f: positions and
// radii into the sentinels.
int pack3d_with(Ctx& c, void (*f)(rcp_pack3d_options&)) {
    rcp_pack3d_options o;
    o.struct_size = sizeof o;
    rcp_pack3d_defaults(&o);
    o.spheres = 2;
    f(o);
    rcp_pack3d_result r;
    r.struct_size = sizeof r;
    return rcp_pack3d(c.d, &o, &r, c.rods.data(), c.left.data());
}

std::vector<Row> rows() {
    auto bad_rod = [](double x) {
        return [x](Ctx& c) {
            std::vector<double> r = c.good;
            r[2] = x;
            return rcp_pack(8, r.data(), RCPACK_GAP_FRACTION, &c.phi);
        };
    };
    auto bad_rod_pos = [](double x) {
        return [x](Ctx& c) {
            std::vector<double> r = c.good;
            r[2] = x;
            return rcp_pack_positions(8, r.data(), RCPACK_GAP_FRACTION, c.left.data(), &c.line, &c.phi);
        };
    };
    return {
        {"rcp_dist_create", "NULL out", RCP_ENULL, [](Ctx&) { return rcp_dist_create(nullptr); }},
        {"rcp_dist_destroy", "NULL", RCP_SUCCESS, [](Ctx&) { rcp_dist_destroy(nullptr); return RCP_SUCCESS; }},
        {"rcp_dist_add_lognormal", "NULL d", RCP_ENULL, [](Ctx&) { return rcp_dist_add_lognormal(nullptr, 1, 0.5, 1); }},
        {"rcp_dist_add_lognormal", "d43 NaN", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, kNaN, 0.5, 1); }},
        {"rcp_dist_add_lognormal", "d43 +Inf", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, kInf, 0.5, 1); }},
        {"rcp_dist_add_lognormal", "d43 -Inf", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, -kInf, 0.5, 1); }},
        {"rcp_dist_add_lognormal", "d43 negative", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, -1, 0.5, 1); }},
        {"rcp_dist_add_lognormal", "d43 zero", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, 0, 0.5, 1); }},
        {"rcp_dist_add_lognormal", "sigma NaN", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, 1, kNaN, 1); }},
        {"rcp_dist_add_lognormal", "sigma +Inf", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, 1, kInf, 1); }},
        {"rcp_dist_add_lognormal", "sigma negative", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, 1, -0.1, 1); }},
        {"rcp_dist_add_lognormal", "sigma > RCPACK_SIGMA_MAX", RCP_ERANGE, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, 1, 6.5, 1); }},
        {"rcp_dist_add_lognormal", "volume NaN", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, 1, 0.5, kNaN); }},
        {"rcp_dist_add_lognormal", "volume +Inf", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, 1, 0.5, kInf); }},
        {"rcp_dist_add_lognormal", "volume negative", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, 1, 0.5, -1); }},
        {"rcp_dist_add_lognormal", "d43 ratio > RCPACK_DIAMETER_RATIO_MAX", RCP_ERANGE, [](Ctx& c) { return rcp_dist_add_lognormal(c.d, 1e13, 0.5, 1); }},
        {"rcp_dist_add_mono", "NULL d", RCP_ENULL, [](Ctx&) { return rcp_dist_add_mono(nullptr, 1, 1); }},
        {"rcp_dist_add_mono", "diameter NaN", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_mono(c.d, kNaN, 1); }},
        {"rcp_dist_add_mono", "diameter +Inf", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_mono(c.d, kInf, 1); }},
        {"rcp_dist_add_mono", "diameter zero", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_mono(c.d, 0, 1); }},
        {"rcp_dist_add_mono", "volume negative", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_mono(c.d, 1, -1); }},
        {"rcp_dist_add_mono", "volume -Inf", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_mono(c.d, 1, -kInf); }},
        {"rcp_rods", "NULL d", RCP_ENULL, [](Ctx& c) { return rcp_rods(nullptr, 8, c.rods.data()); }},
        {"rcp_rods", "NULL rods", RCP_ENULL, [](Ctx& c) { return rcp_rods(c.d, 8, nullptr); }},
        {"rcp_rods", "n = 0", RCP_EN_RANGE, [](Ctx& c) { return rcp_rods(c.d, 0, c.rods.data()); }},
        {"rcp_rods", "n negative", RCP_EN_RANGE, [](Ctx& c) { return rcp_rods(c.d, -8, c.rods.data()); }},
        {"rcp_rods", "n > RCPACK_MAX_RODS", RCP_EN_RANGE, [](Ctx& c) { return rcp_rods(c.d, RCPACK_MAX_RODS + 1, c.rods.data()); }},
        {"rcp_rods", "empty distribution", RCP_EEMPTY, [](Ctx& c) { return rcp_rods(c.empty, 8, c.rods.data()); }},
        {"rcp_pack", "NULL rods", RCP_ENULL, [](Ctx& c) { return rcp_pack(8, nullptr, 0.7, &c.phi); }},
        {"rcp_pack", "NULL phi", RCP_ENULL, [](Ctx& c) { return rcp_pack(8, c.good.data(), 0.7, nullptr); }},
        {"rcp_pack", "n = 0", RCP_EN_RANGE, [](Ctx& c) { return rcp_pack(0, c.good.data(), 0.7, &c.phi); }},
        {"rcp_pack", "n > RCPACK_MAX_RODS", RCP_EN_RANGE, [](Ctx& c) { return rcp_pack(RCPACK_MAX_RODS + 1, c.good.data(), 0.7, &c.phi); }},
        {"rcp_pack", "rod NaN", RCP_EBADROD, bad_rod(kNaN)},
        {"rcp_pack", "rod +Inf", RCP_EBADROD, bad_rod(kInf)},
        {"rcp_pack", "rod negative", RCP_EBADROD, bad_rod(-0.5)},
        {"rcp_pack", "rods unsorted", RCP_EUNSORTED, bad_rod(0.9)},
        {"rcp_pack", "all rods zero", RCP_EZERORODS, [](Ctx& c) { std::vector<double> z(8, 0.0); return rcp_pack(8, z.data(), 0.7, &c.phi); }},
        {"rcp_pack", "f NaN", RCP_EINVAL, [](Ctx& c) { return rcp_pack(8, c.good.data(), kNaN, &c.phi); }},
        {"rcp_pack", "f -Inf", RCP_EINVAL, [](Ctx& c) { return rcp_pack(8, c.good.data(), -kInf, &c.phi); }},
        {"rcp_pack", "f negative", RCP_EINVAL, [](Ctx& c) { return rcp_pack(8, c.good.data(), -0.1, &c.phi); }},
        {"rcp_pack", "f so large the line length overflows (DBL_MAX)", RCP_ERANGE, [](Ctx& c) { return rcp_pack(8, c.good.data(), 1.7976931348623157e308, &c.phi); }},
        {"rcp_phi", "NULL d", RCP_ENULL, [](Ctx& c) { return rcp_phi(nullptr, 8, &c.phi); }},
        {"rcp_phi", "NULL phi", RCP_ENULL, [](Ctx& c) { return rcp_phi(c.d, 8, nullptr); }},
        {"rcp_phi", "n = 0", RCP_EN_RANGE, [](Ctx& c) { return rcp_phi(c.d, 0, &c.phi); }},
        {"rcp_phi", "n > RCPACK_MAX_RODS", RCP_EN_RANGE, [](Ctx& c) { return rcp_phi(c.d, RCPACK_MAX_RODS + 1, &c.phi); }},
        {"rcp_phi", "n that cannot be allocated (2^40)", RCP_ENOMEM, [](Ctx& c) { return rcp_phi(c.d, RCPACK_MAX_RODS, &c.phi); }},
        {"rcp_phi", "empty distribution", RCP_EEMPTY, [](Ctx& c) { return rcp_phi(c.empty, 8, &c.phi); }},
        {"rcp_pack_positions", "NULL rods", RCP_ENULL, [](Ctx& c) { return rcp_pack_positions(8, nullptr, 0.7, c.left.data(), &c.line, &c.phi); }},
        {"rcp_pack_positions", "NULL left_ends", RCP_ENULL, [](Ctx& c) { return rcp_pack_positions(8, c.good.data(), 0.7, nullptr, &c.line, &c.phi); }},
        {"rcp_pack_positions", "NULL line_length", RCP_ENULL, [](Ctx& c) { return rcp_pack_positions(8, c.good.data(), 0.7, c.left.data(), nullptr, &c.phi); }},
        {"rcp_pack_positions", "n = 0", RCP_EN_RANGE, [](Ctx& c) { return rcp_pack_positions(0, c.good.data(), 0.7, c.left.data(), &c.line, &c.phi); }},
        {"rcp_pack_positions", "rod NaN", RCP_EBADROD, bad_rod_pos(kNaN)},
        {"rcp_pack_positions", "rods unsorted", RCP_EUNSORTED, bad_rod_pos(0.9)},
        {"rcp_pack_positions", "f +Inf", RCP_EINVAL, [](Ctx& c) { return rcp_pack_positions(8, c.good.data(), kInf, c.left.data(), &c.line, &c.phi); }},
        {"rcp_workspace_size", "NULL lwork", RCP_ENULL, [](Ctx&) { return rcp_workspace_size(8, nullptr); }},
        {"rcp_workspace_size", "n = 0", RCP_EN_RANGE, [](Ctx& c) { return rcp_workspace_size(0, &c.lwork); }},
        {"rcp_workspace_size", "n > RCPACK_MAX_RODS", RCP_EN_RANGE, [](Ctx& c) { return rcp_workspace_size(RCPACK_MAX_RODS + 1, &c.lwork); }},
        {"rcp_pack_ws", "NULL work", RCP_ENULL, [](Ctx& c) { return rcp_pack_ws(8, c.good.data(), 0.7, &c.phi, nullptr, 64); }},
        {"rcp_pack_ws", "lwork too small (22 for n = 8)", RCP_EWORKSPACE, [](Ctx& c) { return rcp_pack_ws(8, c.good.data(), 0.7, &c.phi, c.work.data(), 22); }},
        {"rcp_pack_ws", "lwork negative", RCP_EWORKSPACE, [](Ctx& c) { return rcp_pack_ws(8, c.good.data(), 0.7, &c.phi, c.work.data(), -1); }},
        {"rcp_pack_ws", "n > RCPACK_MAX_RODS", RCP_EN_RANGE, [](Ctx& c) { return rcp_pack_ws(RCPACK_MAX_RODS + 1, c.good.data(), 0.7, &c.phi, c.work.data(), 64); }},
        {"rcp_pack_ws", "rod NaN (as rcp_pack)", RCP_EBADROD, [](Ctx& c) { std::vector<double> r = c.good; r[2] = kNaN; return rcp_pack_ws(8, r.data(), 0.7, &c.phi, c.work.data(), 64); }},
        {"rcp_pack_ws", "f NaN (as rcp_pack)", RCP_EINVAL, [](Ctx& c) { return rcp_pack_ws(8, c.good.data(), kNaN, &c.phi, c.work.data(), 64); }},
        {"rcp_phi_ws", "NULL d", RCP_ENULL, [](Ctx& c) { return rcp_phi_ws(nullptr, 8, &c.phi, c.work.data(), 64); }},
        {"rcp_phi_ws", "NULL work", RCP_ENULL, [](Ctx& c) { return rcp_phi_ws(c.d, 8, &c.phi, nullptr, 64); }},
        {"rcp_phi_ws", "n = 0", RCP_EN_RANGE, [](Ctx& c) { return rcp_phi_ws(c.d, 0, &c.phi, c.work.data(), 64); }},
        {"rcp_phi_ws", "lwork too small (64 for n = 100)", RCP_EWORKSPACE, [](Ctx& c) { return rcp_phi_ws(c.d, 100, &c.phi, c.work.data(), 64); }},
        {"rcp_phi_ws", "empty distribution", RCP_EEMPTY, [](Ctx& c) { return rcp_phi_ws(c.empty, 8, &c.phi, c.work.data(), 64); }},
        {"rcp_dist_add_psd", "NULL d", RCP_ENULL, [](Ctx&) { return add_psd(nullptr, "1,2,50\n2,4,50\n"); }},
        {"rcp_dist_add_psd", "NULL text", RCP_ENULL, [](Ctx& c) { return rcp_dist_add_psd(c.d, nullptr, 4, 0, 0, 1.0, nullptr); }},
        {"rcp_dist_add_psd", "len negative", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_psd(c.d, "1,2,50", -1, 0, 0, 1.0, nullptr); }},
        {"rcp_dist_add_psd", "format out of range", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_psd(c.d, "1,2,50", 6, 7, 0, 1.0, nullptr); }},
        {"rcp_dist_add_psd", "unit out of range", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_psd(c.d, "1,2,50", 6, 0, RCP_UNIT_PHI + 1, 1.0, nullptr); }},
        {"rcp_dist_add_psd", "volume NaN", RCP_EINVAL, [](Ctx& c) { return rcp_dist_add_psd(c.d, "1,2,100", 7, 0, 0, kNaN, nullptr); }},
        {"rcp_dist_add_psd", "info->struct_size too small", RCP_EINVAL, [](Ctx& c) { rcp_psd_info i; i.struct_size = 8; return rcp_dist_add_psd(c.d, "1,2,100", 7, 0, 0, 1.0, &i); }},
        {"rcp_dist_add_psd", "empty text", RCP_EFORMAT, [](Ctx& c) { return add_psd(c.d, ""); }},
        {"rcp_dist_add_psd", "a row that is not numbers", RCP_EFORMAT, [](Ctx& c) { return add_psd(c.d, "1,2,50\n2,x,50\n"); }},
        {"rcp_dist_add_psd", "classes not contiguous", RCP_EFORMAT, [](Ctx& c) { return add_psd(c.d, "1,2,50\n3,4,50\n"); }},
        {"rcp_dist_add_psd", "cumulative column falls", RCP_EFORMAT, [](Ctx& c) { return add_psd(c.d, "size,passing\n1,0\n2,60\n4,50\n8,100\n"); }},
        {"rcp_dist_add_psd", "values summing to neither 100 nor 1", RCP_ESHARES, [](Ctx& c) { return add_psd(c.d, "1,2,40\n2,4,50\n"); }},
        {"rcp_dist_add_psd", "size + value, no edge named", RCP_EAMBIGUOUS, [](Ctx& c) { return add_psd(c.d, "size,volume %\n1,50\n2,50\n"); }},
        {"rcp_dist_add_psd", "one unnamed column", RCP_EAMBIGUOUS, [](Ctx& c) { return add_psd(c.d, "1\n2\n3\n"); }},
        {"rcp_dist_add_psd", "sizes spanning > RCPACK_DIAMETER_RATIO_MAX", RCP_ERANGE, [](Ctx& c) { return add_psd(c.d, "1e-7,1,50\n1,1e7,50\n"); }},
        {"rcp_dist_add_psd_file", "NULL path", RCP_ENULL, [](Ctx& c) { return rcp_dist_add_psd_file(c.d, nullptr, 0, 0, 1.0, nullptr); }},
        {"rcp_dist_add_psd_file", "no such file", RCP_EIO, [](Ctx& c) { return rcp_dist_add_psd_file(c.d, "/nonexistent/x.csv", 0, 0, 1.0, nullptr); }},
        {"rcp_dist_add_psd_file", "a directory", RCP_EIO, [](Ctx& c) { return rcp_dist_add_psd_file(c.d, "/", 0, 0, 1.0, nullptr); }},
        {"rcp_dist_add_psd", "thousands separators the text does not decide", RCP_EAMBIGUOUS, [](Ctx& c) { return add_psd(c.d, "\"size\",\"passing\"\n\"1,000\",0\n\"2,000\",100\n"); }},
        {"rcp_dist_add_psd", "a decimal point and a decimal comma in one text", RCP_EFORMAT, [](Ctx& c) { return add_psd(c.d, "size;passing\n1,5;0\n2.5;100\n"); }},
        {"rcp_dist_add_psd", "UTF-16 cut to an odd number of bytes", RCP_EFORMAT, [](Ctx& c) { return rcp_dist_add_psd(c.d, "\xFF\xFE" "1", 3, 0, 0, 1.0, nullptr); }},
        {"rcp_dist_add_psd", "two candidate value columns", RCP_EAMBIGUOUS, [](Ctx& c) { return add_psd(c.d, "lower,upper,A %,B %\n1,2,50,40\n2,4,50,60\n"); }},
        {"rcp_dist_add_psd_opt", "column and column_name both given", RCP_EINVAL, [](Ctx& c) { rcp_psd_options o = {sizeof o, 0, 0, 3, 0, "A %"}; return rcp_dist_add_psd_opt(c.d, "1,2,100", 7, &o, 1.0, nullptr); }},
        {"rcp_dist_add_psd_opt", "decimal_mark not 0, '.' or ','", RCP_EINVAL, [](Ctx& c) { rcp_psd_options o = {sizeof o, 0, 0, 0, ';', nullptr}; return rcp_dist_add_psd_opt(c.d, "1,2,100", 7, &o, 1.0, nullptr); }},
        {"rcp_dist_add_psd_opt", "opt->struct_size too small", RCP_EINVAL, [](Ctx& c) { rcp_psd_options o = {8, 0, 0, 0, 0, nullptr}; return rcp_dist_add_psd_opt(c.d, "1,2,100", 7, &o, 1.0, nullptr); }},
        {"rcp_dist_add_psd_opt", "a column the table does not have", RCP_EFORMAT, [](Ctx& c) { rcp_psd_options o = {sizeof o, 0, 0, 9, 0, nullptr}; return rcp_dist_add_psd_opt(c.d, "lower,upper,percent\n1,2,100\n", 26, &o, 1.0, nullptr); }},
        {"rcp_dist_add_psd_opt", "a column of sizes chosen", RCP_EFORMAT, [](Ctx& c) { rcp_psd_options o = {sizeof o, 0, 0, 1, 0, nullptr}; return rcp_dist_add_psd_opt(c.d, "lower,upper,percent\n1,2,100\n", 26, &o, 1.0, nullptr); }},
        {"rcp_psd_columns", "NULL count", RCP_ENULL, [](Ctx&) { return rcp_psd_columns("1,2,100", 7, nullptr, nullptr, 0, nullptr, nullptr); }},
        {"rcp_psd_columns", "capacity > 0 and NULL columns", RCP_ENULL, [](Ctx&) { int n; return rcp_psd_columns("1,2,100", 7, nullptr, nullptr, 1, &n, nullptr); }},
        {"rcp_psd_columns", "capacity negative", RCP_EINVAL, [](Ctx&) { int n; return rcp_psd_columns("1,2,100", 7, nullptr, nullptr, -1, &n, nullptr); }},
        {"rcp_psd_file_columns", "no such file", RCP_EIO, [](Ctx&) { int n; return rcp_psd_file_columns("/nonexistent/x.csv", nullptr, nullptr, 0, &n, nullptr); }},
        {"rcp_phi_converged_plan", "NULL d", RCP_ENULL, [](Ctx&) { return rcp_phi_converged_plan(nullptr, 0, nullptr, nullptr, nullptr); }},
        {"rcp_phi_converged_plan", "n_max negative", RCP_EN_RANGE, [](Ctx& c) { return rcp_phi_converged_plan(c.d, -1, nullptr, nullptr, nullptr); }},
        {"rcp_phi_converged_plan", "empty distribution", RCP_EEMPTY, [](Ctx& c) { return rcp_phi_converged_plan(c.empty, 0, nullptr, nullptr, nullptr); }},
        {"rcp_pack3d_defaults", "NULL options", RCP_ENULL, [](Ctx&) { return rcp_pack3d_defaults(nullptr); }},
        {"rcp_pack3d_defaults", "struct_size too small", RCP_EINVAL, [](Ctx&) { rcp_pack3d_options o; o.struct_size = 8; return rcp_pack3d_defaults(&o); }},
        {"rcp_spheres", "NULL d", RCP_ENULL, [](Ctx& c) { return rcp_spheres(nullptr, 8, c.rods.data(), nullptr, nullptr, nullptr); }},
        {"rcp_spheres", "n < 2", RCP_EN_RANGE, [](Ctx& c) { return rcp_spheres(c.d, 1, c.rods.data(), nullptr, nullptr, nullptr); }},
        {"rcp_spheres", "too few spheres for a component", RCP_EN_RANGE, [](Ctx& c) { rcp_dist_add_mono(c.empty, 1.0, 1.0); rcp_dist_add_mono(c.empty, 100.0, 1.0); return rcp_spheres(c.empty, 8, c.rods.data(), nullptr, nullptr, nullptr); }},
        {"rcp_spheres", "empty distribution", RCP_EEMPTY, [](Ctx& c) { return rcp_spheres(c.empty, 8, c.rods.data(), nullptr, nullptr, nullptr); }},
        {"rcp_spheres", "Rosin-Rammler with no finite number of particles", RCP_ERANGE, [](Ctx& c) { rcp_dist_add_rosin_rammler(c.empty, 1.0, 2.0, 1.0); return rcp_spheres(c.empty, 8, c.rods.data(), nullptr, nullptr, nullptr); }},
        {"rcp_pack3d", "NULL d or result", RCP_ENULL, [](Ctx& c) { return rcp_pack3d(nullptr, nullptr, nullptr, c.rods.data(), c.left.data()); }},
        {"rcp_pack3d", "result struct_size too small", RCP_EINVAL, [](Ctx& c) { rcp_pack3d_result r; r.struct_size = 8; return rcp_pack3d(c.d, nullptr, &r, nullptr, nullptr); }},
        {"rcp_pack3d", "spheres < 2", RCP_EN_RANGE, [](Ctx& c) { return pack3d_with(c, [](rcp_pack3d_options& o) { o.spheres = 1; }); }},
        {"rcp_pack3d", "phi_init outside (0, RCPACK_PACK3D_PHI_INIT_MAX]", RCP_EINVAL, [](Ctx& c) { return pack3d_with(c, [](rcp_pack3d_options& o) { o.phi_init = 0.6; }); }},
        {"rcp_pack3d", "growth_rate <= 0 or NaN", RCP_EINVAL, [](Ctx& c) { return pack3d_with(c, [](rcp_pack3d_options& o) { o.growth_rate = kNaN; }); }},
        {"rcp_pack3d", "pressure_max <= 1 or infinite", RCP_EINVAL, [](Ctx& c) { return pack3d_with(c, [](rcp_pack3d_options& o) { o.pressure_max = kInf; }); }},
        {"rcp_pack3d", "a cap negative", RCP_EINVAL, [](Ctx& c) { return pack3d_with(c, [](rcp_pack3d_options& o) { o.max_wall_seconds = -1.0; }); }},
        {"rcp_pack3d", "options struct_size too small", RCP_EINVAL, [](Ctx& c) { return pack3d_with(c, [](rcp_pack3d_options& o) { o.struct_size = 8; }); }},
        {"rcp_pack3d", "empty distribution", RCP_EEMPTY, [](Ctx& c) { rcp_pack3d_result r; r.struct_size = sizeof r; return rcp_pack3d(c.empty, nullptr, &r, nullptr, nullptr); }},
        {"rcp_pack3d_many", "k < 1 or threads < 1", RCP_EINVAL, [](Ctx& c) { rcp_pack3d_result r; r.struct_size = sizeof r; return rcp_pack3d_many(c.d, nullptr, 1, 0, &r, nullptr, nullptr); }},
        {"rcp_strerror", "unknown code", RCP_SUCCESS, [](Ctx&) { return rcp_strerror(-12345) && rcp_strerror(99) ? RCP_SUCCESS : RCP_EINVAL; }},
        {"rcp_version", "NULL pointers", RCP_SUCCESS, [](Ctx&) { return rcp_version(nullptr, nullptr, nullptr); }},
    };
}

TEST(BadInput, EveryRowGivesItsStatusAndLosesNothing) {
    for (const Row& r : rows()) {
        Ctx c;
        const double before = c.phi_now();
        ASSERT_GT(before, 0.0);
        const int s = r.call(c);
        EXPECT_EQ(s, r.expected) << r.function << ": " << r.input << " gave " << name(s);
        EXPECT_EQ(c.phi_now(), before) << r.function << ": " << r.input << " changed the distribution";
        EXPECT_EQ(c.phi, kSentinel) << r.function << ": " << r.input << " wrote phi";
        EXPECT_EQ(c.line, kSentinel) << r.function << ": " << r.input;
        EXPECT_EQ(c.lwork, 42) << r.function << ": " << r.input << " wrote lwork";
        for (double x : c.rods) EXPECT_EQ(x, kSentinel) << r.function << ": " << r.input << " wrote rods";
        for (double x : c.left) EXPECT_EQ(x, kSentinel) << r.function << ": " << r.input << " wrote left ends";
        // A component added after the failure works and counts.
        if (s != RCP_SUCCESS && std::strncmp(r.function, "rcp_dist_add", 12) == 0 && r.expected != RCP_ENULL) {
            ASSERT_EQ(rcp_dist_add_mono(c.d, 3.0, 0.2), RCP_SUCCESS);
            EXPECT_NE(c.phi_now(), before) << r.input;
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc > 1 && std::strcmp(argv[1], "--markdown") == 0) {
        std::printf("| function | bad input | status |\n|---|---|---|\n");
        for (const Row& r : rows()) {
            // Functions without a status: what the test checks instead.
            if (std::strcmp(r.function, "rcp_dist_destroy") == 0)
                std::printf("| `%s` | %s | no-op |\n", r.function, r.input);
            else if (std::strcmp(r.function, "rcp_strerror") == 0)
                std::printf("| `%s` | %s | a non-NULL message |\n", r.function, r.input);
            else
                std::printf("| `%s` | %s | `%s` |\n", r.function, r.input, name(r.expected));
        }
        return 0;
    }
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
