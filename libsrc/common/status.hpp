// SPDX-License-Identifier: MIT
// Status codes of the kernels. The C API maps them 1:1 onto RCP_* (checked
// there at compile time); the kernels never include the public header.
#pragma once

namespace rcpack {

enum class Status : int {
    ok = 0,
    null_pointer = -1,
    invalid_value = -2,
    n_out_of_range = -3,
    out_of_memory = -4,
    empty_distribution = -5,
    unsorted_rods = -6,
    bad_rod = -7,
    zero_rods = -8,
    out_of_range = -9,
    internal_error = -10,
    unsupported = -11,  // feature not in this build (the optimizer without GSL)
    not_converged = -12,  // rcp_phi_converged: tolerance not reached within n_max
    bad_edges = -13,   // class edges not finite, > 0 and strictly increasing
    bad_shares = -14,  // volume shares not finite and >= 0, or not summing to 1 within 0.5%
    bad_sample = -15,  // a sample diameter not finite and > 0, or a weight not finite and >= 0, or all 0
    bad_count = -16,   // number of classes or of sample diameters < 1 (or > 2^40)
    bad_workspace = -17,  // caller workspace too small
    bad_format = -18,  // a size-distribution text: a malformed row, column or value
    ambiguous = -19,   // a size-distribution text whose meaning the text does not decide
    io_error = -20,    // a file could not be opened or read
    cancelled = -21,   // a progress callback asked the call to stop
};

// The last (most negative) status: capi/status.cpp checks that the public
// header has every one.
constexpr int kLastStatus = static_cast<int>(Status::cancelled);

}  // namespace rcpack
