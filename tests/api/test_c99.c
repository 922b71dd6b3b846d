/* SPDX-License-Identifier: MIT */
/* A C99 program using only the public header and the shared library. */
#include <stdio.h>
#include <math.h>

#include "rcpack.h"

static int failures = 0;
#define CHECK(cond) do { if (!(cond)) { printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond); ++failures; } } while (0)

int main(void) {
    rcp_dist *d = NULL;
    double phi = 0.0, rods[3];
    int major, minor, patch;

    CHECK(rcp_dist_create(&d) == RCP_SUCCESS);
    CHECK(rcp_dist_add_lognormal(d, 1.0, 0.5, 1.0) == RCP_SUCCESS);
    CHECK(rcp_phi(d, 16000, &phi) == RCP_SUCCESS);
    CHECK(fabs(phi - 0.707259088814) < 1e-9);
    CHECK(rcp_rods(d, 3, rods) == RCP_SUCCESS);
    CHECK(rods[0] >= rods[1] && rods[1] >= rods[2]);
    CHECK(rcp_pack(3, rods, RCPACK_GAP_FRACTION, &phi) == RCP_SUCCESS);
    CHECK(fabs(phi - 0.682907153798129) < 1e-12);
    CHECK(rcp_dist_add_mono(d, -1.0, 1.0) == RCP_EINVAL);
    CHECK(rcp_strerror(RCP_EINVAL) != NULL);
    CHECK(rcp_version(&major, &minor, &patch) == RCP_SUCCESS && major == RCPACK_VERSION_MAJOR);
    rcp_dist_destroy(d);
    printf("phi(sigma=0.5, N=3) = %.15f, library %d.%d.%d\n", phi, major, minor, patch);
    return failures == 0 ? 0 : 1;
}
