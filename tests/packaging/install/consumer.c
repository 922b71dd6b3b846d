/* SPDX-License-Identifier: MIT */
/* An external program built against an installed librcpack, once through
 * pkg-config and once through find_package(rcpack) (test_install.sh), and
 * linked to the target rcpack by a project that adds rcpack as a subproject
 * (tests/packaging/subproject). */
#include <math.h>
#include <stdio.h>

#include <rcpack.h>

int main(void) {
    rcp_dist *d = NULL;
    double phi = 0.0;
    int major = -1;
    if (rcp_dist_create(&d) != RCP_SUCCESS) return 1;
    if (rcp_dist_add_lognormal(d, 1.0, 0.5, 1.0) != RCP_SUCCESS) return 1;
    const int s = rcp_phi(d, 16000, &phi);
    rcp_dist_destroy(d);
    rcp_version(&major, NULL, NULL);
    printf("consumer: phi = %.12f, library %d\n", phi, major);
    /* docs/algorithm.md section 3: sigma = 0.5, N = 16000. */
    return s == RCP_SUCCESS && fabs(phi - 0.707259088814) < 1e-9 && major == RCPACK_VERSION_MAJOR ? 0 : 1;
}
