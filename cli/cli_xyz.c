/* SPDX-License-Identifier: MIT */
/* A packing in extended XYZ (see cli_xyz.h). */
#include "cli_xyz.h"

#include <inttypes.h>

#include "cli_common.h" /* pack3d_stop_name */

void xyz_first_line(int64_t n, char *buf, size_t size) { snprintf(buf, size, "%" PRId64 "\n", n); }

void xyz_write_body(FILE *out, int64_t n, const double *positions, const double *radii, const int *species,
                    const struct xyz_packing *p) {
    const rcp_pack3d_result *r = p->result;
    const rcp_pack3d_options *o = p->protocol;
    const double L = r->box;
    /* The cube's three edge vectors, one after another (ASE's order). */
    fprintf(out, "Lattice=\"%.17g 0.0 0.0 0.0 %.17g 0.0 0.0 0.0 %.17g\" Properties=species:S:1:pos:R:3:radius:R:1 "
                 "pbc=\"T T T\"",
            L, L, L);
    fprintf(out, " phi=%.17g spheres=%" PRId64 " seed=%" PRIu64 " phi_init=%.17g growth_rate=%.17g", r->phi, n,
            r->seed, o->phi_init, o->growth_rate);
    fprintf(out, " pressure_max=%.17g renorm_interval=%.17g skin=%.17g max_collisions=%" PRId64
                 " max_time=%.17g max_wall_seconds=%.17g",
            o->pressure_max, o->renorm_interval, o->skin, p->max_collisions, o->max_time, o->max_wall_seconds);
    fprintf(out, " reduced_pressure=%.17g collisions=%" PRId64 " collisions_init=%" PRId64 " time=%.17g", r->reduced_pressure,
            r->collisions, r->collisions_init, r->time);
    fprintf(out, " contacts=%.17g rattlers=%" PRId64 " q6=%.17g max_overlap=%.17g jammed=%s stop=%s species=component\n",
            r->contacts, r->rattlers, r->q6, r->max_overlap, r->jammed ? "T" : "F", pack3d_stop_name(r->stop));
    for (int64_t i = 0; i < n; ++i) {
        fprintf(out, "C%d %.17g %.17g %.17g %.17g\n", species[i], positions[3 * i], positions[3 * i + 1],
                positions[3 * i + 2], radii[i]);
    }
}
