// SPDX-License-Identifier: MIT
// extern "C" layer of section 3 of rcpack.h, rods and packing: rcp_rods,
// rcp_pack, rcp_phi, rcp_pack_positions. Argument checks and status codes;
// the kernels are libsrc/packing/rod_packing.cpp (the pipeline), libsrc/packing/packer.cpp
// and libsrc/packing/packer_positions.cpp.
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include "dist_handle.hpp"  // struct rcp_dist
#include "packing/packer.hpp"
#include "packing/packer_positions.hpp"
#include "packing/rod_packing.hpp"

using rcpack_capi::guarded;

extern "C" {

int rcp_rods(const rcp_dist* d, int64_t n, double* rods) {
    if (!d || !rods) return RCP_ENULL;
    return guarded([&] { return rcpack::rods_of(d->dist, n, rods, &d->plans); });
}

int rcp_pack(int64_t n, const double* rods, double f, double* phi) {
    if (!rods || !phi) return RCP_ENULL;
    if (n < 1 || n > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    return guarded([&] { return rcpack::pack_rods(n, rods, f, *phi); });
}

int rcp_phi(const rcp_dist* d, int64_t n, double* phi) {
    if (!d || !phi) return RCP_ENULL;
    return guarded([&] { return rcpack::phi_of(d->dist, n, RCPACK_GAP_FRACTION, *phi, nullptr, &d->plans); });
}

int rcp_pack_positions(int64_t n, const double* rods, double f, double* left_ends,
                                  double* line_length, double* phi) {
    if (!rods || !left_ends || !line_length || !phi) return RCP_ENULL;
    if (n < 1 || n > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    return guarded([&] { return rcpack::pack_positions(n, rods, f, left_ends, *line_length, *phi); });
}

}  // extern "C"
