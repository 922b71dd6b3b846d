/* SPDX-License-Identifier: MIT */
/* rcpack pack3d --config (cli_xyz.c): a packing in extended XYZ, the
 * format of ASE, OVITO and QUIP: line 1 the number of spheres, line 2 the
 * periodic cube (Lattice, pbc), the columns (Properties) and the packing's
 * numbers and protocol as key=value pairs, then one sphere a line. Every
 * number is "%.17g", so that it reads back as the double written. */
#ifndef RCPACK_CLI_XYZ_H
#define RCPACK_CLI_XYZ_H

#include <stdint.h>
#include <stdio.h>

#include "rcpack.h"

/* What line 2 says of a packing besides its box. */
struct xyz_packing {
    const rcp_pack3d_result *result;     /* phi, box, the run's numbers */
    const rcp_pack3d_options *protocol;  /* as run */
    int64_t max_collisions;              /* the collision cap in force (0 in the options: 100000 N) */
};

/* Line 1 of the file ("N\n") into buf (at least 24 bytes): the output
 * writer's first line, written when the file is opened. */
void xyz_first_line(int64_t n, char *buf, size_t size);

/* Lines 2 to n + 2 of the file: the comment line, then each sphere in
 * the order of rcp_spheres (component by component): its species (component
 * species[i], from 1, as C<species[i]>), x y z (in [0, L)) and final
 * radius. */
void xyz_write_body(FILE *out, int64_t n, const double *positions, const double *radii, const int *species,
                    const struct xyz_packing *p);

#endif
