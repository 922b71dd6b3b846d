/* SPDX-License-Identifier: MIT */
/* Built only without GSL: rcp_optimize_shares is exported but reports
 * RCP_EUNSUPPORTED and writes nothing; rcp_kd_viscosity still works. */
#include <stdio.h>

#include "rcpack.h"

int main(void) {
    const double d43[2] = {1.0, 2.0};
    double x[2] = {42.0, 42.0}, phi = 42.0, eta = 0.0;
    int fails = 0;
    if (rcp_optimize_shares(2, d43, NULL, NULL, NULL, 100, x, &phi, NULL, NULL) != RCP_EUNSUPPORTED) ++fails;
    /* The probe of rcpack --version: RCP_EUNSUPPORTED whatever the arguments. */
    if (rcp_optimize_shares(0, NULL, NULL, NULL, NULL, 0, NULL, NULL, NULL, NULL) != RCP_EUNSUPPORTED) ++fails;
    if (x[0] != 42.0 || x[1] != 42.0 || phi != 42.0) ++fails;
    if (rcp_kd_viscosity(0.32, 0.64, 2.5, &eta) != RCP_SUCCESS || !(eta > 3.03 && eta < 3.04)) ++fails;
    printf("%s\n", fails ? "FAILED" : "ok");
    return fails ? 1 : 0;
}
