// SPDX-License-Identifier: MIT
// extern "C" layer of section 4 of rcpack.h, the caller's workspace:
// rcp_workspace_size, rcp_pack_ws, rcp_phi_ws. The kernels are those of
// rcp_pack and rcp_phi, given the caller's memory for the gap structure.
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include "dist_handle.hpp"  // struct rcp_dist
#include "packing/packer.hpp"
#include "packing/rod_packing.hpp"

using rcpack_capi::guarded;

extern "C" {

int rcp_workspace_size(int64_t n, int64_t* lwork) {
    if (!lwork) return RCP_ENULL;
    if (n < 1 || n > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    *lwork = rcpack::Packer::workspace_doubles(n);
    return RCP_SUCCESS;
}

// The workspace checks of rcp_pack_ws and rcp_phi_ws, in the order of the
// header: pointers, n, then lwork.
static int check_workspace(int64_t n, const double* work, int64_t lwork) {
    if (!work) return RCP_ENULL;
    if (n < 1 || n > RCPACK_MAX_RODS) return RCP_EN_RANGE;
    if (lwork < rcpack::Packer::workspace_doubles(n)) return RCP_EWORKSPACE;
    return RCP_SUCCESS;
}

int rcp_pack_ws(int64_t n, const double* rods, double f, double* phi, double* work, int64_t lwork) {
    if (!rods || !phi) return RCP_ENULL;
    if (const int s = check_workspace(n, work, lwork); s != RCP_SUCCESS) return s;
    return guarded([&] { return rcpack::pack_rods(n, rods, f, *phi, work); });
}

int rcp_phi_ws(const rcp_dist* d, int64_t n, double* phi, double* work, int64_t lwork) {
    if (!d || !phi) return RCP_ENULL;
    if (const int s = check_workspace(n, work, lwork); s != RCP_SUCCESS) return s;
    return guarded([&] { return rcpack::phi_of(d->dist, n, RCPACK_GAP_FRACTION, *phi, work, &d->plans); });
}

}  // extern "C"
