// SPDX-License-Identifier: MIT
// extern "C" layer of rcp_spheres (section 7 of rcpack.h, 3-D packing): the
// arguments and what is written when; the kernel is
// libsrc/spheres/sphere_diameters.cpp.
#include "capi_util.hpp"  // rcpack.h (exported), code(), guarded()

#include <algorithm>
#include <cstdint>
#include <vector>

#include "dist_handle.hpp"  // struct rcp_dist
#include "spheres/sphere_diameters.hpp"

extern "C" {

int rcp_spheres(const rcp_dist* d, int64_t n, double* diameters, int64_t* counts, int64_t* warnings,
                int64_t* n_min) {
    if (!d) return RCP_ENULL;
    return rcpack_capi::guarded([&] {
        // The counts go through a copy, so that nothing but *n_min is
        // written unless the call succeeds (the kernel writes the diameters
        // only after every check has passed).
        std::vector<std::int64_t> c(counts ? d->dist.components().size() : 0);
        rcpack::SphereReport report;
        const rcpack::Status s =
            rcpack::sphere_diameters(d->dist, n, diameters, counts ? c.data() : nullptr, &report);
        if (s == rcpack::Status::ok || s == rcpack::Status::n_out_of_range)
            if (n_min) *n_min = report.n_min;
        if (s != rcpack::Status::ok) return s;
        if (counts) std::copy(c.begin(), c.end(), counts);
        if (warnings)
            *warnings = (report.few_spheres ? RCPACK_PACK3D_WARN_FEW_SPHERES : 0) |
                        (report.finite_size ? RCPACK_PACK3D_WARN_FINITE_SIZE : 0);
        return s;
    });
}

}  // extern "C"
