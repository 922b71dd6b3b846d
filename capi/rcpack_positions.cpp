// extern "C" layer of rcp_pack_positions: argument checks and status codes;
// the kernel is libsrc/packer_positions.cpp.
#include "capi_util.hpp"

#include "packer_positions.hpp"

using rcpack_capi::guarded;

extern "C" int rcp_pack_positions(int64_t n, const double* rods, double f, double* left_ends,
                                  double* line_length, double* phi) {
    if (!rods || !left_ends || !line_length || !phi) return RCP_ENULL;
    if (n < 1 || n > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    return guarded([&] { return rcpack::pack_positions(n, rods, f, left_ends, *line_length, *phi); });
}
