# SPDX-License-Identifier: MIT
# The sources of each target, listed once, by concept (the sections of
# include/rcpack.h), for the main build and the fuzz build (tests/fuzz).
# Paths are relative to the top of the checkout; RCPACK_TOP must be set.

# libsrc/: the kernels (no I/O, no public header), by folder in the order
# of its layers (libsrc/README.md): each uses only those above it here.
set(RCPACK_KERNEL_SOURCES
  # common: special functions
  libsrc/common/special.cpp
  # distribution: components and their kinds
  libsrc/distribution/component.cpp
  libsrc/distribution/distribution.cpp
  libsrc/distribution/shape.cpp
  libsrc/distribution/shape_lognormal.cpp
  libsrc/distribution/shape_classes.cpp
  libsrc/distribution/shape_sample.cpp
  libsrc/distribution/shape_rosin_rammler.cpp
  libsrc/distribution/shape_gaussian.cpp
  # psd: size-distribution texts
  libsrc/psd/psd_text.cpp
  # spheres: the sphere diameters of a 3-D packing (number quantiles)
  libsrc/spheres/sphere_diameters.cpp
  # rods: the rod CDF and its quantiles
  libsrc/rods/rod_cdf.cpp
  libsrc/rods/quantile.cpp
  libsrc/rods/mono_quantile.cpp
  libsrc/rods/quantile_table.cpp
  libsrc/rods/rod_generator.cpp
  libsrc/rods/rod_plan.cpp
  # packing: the packer and its gap structure, positions, the pipeline
  libsrc/packing/packer.cpp
  libsrc/packing/packer_positions.cpp
  libsrc/packing/rod_packing.cpp
  # limit: N -> infinity
  libsrc/limit/convergence.cpp
  # design: viscosity (the optimizer, which needs GSL, is below)
  libsrc/design/viscosity.cpp
  # pack3d: the 3-D reference packer (event-driven Lubachevsky-Stillinger, KTS)
  libsrc/pack3d/grid.cpp
  libsrc/pack3d/neighbours.cpp
  libsrc/pack3d/edmd.cpp
  libsrc/pack3d/packer3d.cpp
  libsrc/pack3d/analysis.cpp)
# The composition optimizer (GSL).
set(RCPACK_DESIGN_SOURCES libsrc/design/design.cpp)
# capi/: the extern "C" layer, one file per section of the header.
set(RCPACK_CAPI_SOURCES
  capi/status.cpp
  capi/distributions.cpp
  capi/psd_files.cpp
  capi/packing.cpp
  capi/workspace.cpp
  capi/limit.cpp
  capi/pack3d.cpp
  capi/spheres.cpp
  capi/design.cpp)
# cli/: the arguments (a library of its own, no I/O: unit-tested and
# fuzzed): messages, values, the command and option tables and their take
# functions, the usage; then the commands, one a file, and what they share
# (the output writer, the progress line, JSON, distributions, phi and the
# optimizer), and rcpack batch's input, rows, pool and output.
set(RCPACK_CLI_PARSER_SOURCES cli/cli_text.c cli/cli_values.c cli/cli_psd_words.c cli/cli_args.c
  cli/cli_options.c cli/cli_batch_args.c cli/cli_usage.c)
set(RCPACK_CLI_SOURCES cli/main.c cli/cmd_phi.c cli/cmd_viscosity.c cli/cmd_optimize.c cli/cmd_batch.c
  cli/cmd_pack3d.c
  cli/cli_output.c cli/cli_progress.c cli/cli_json.c cli/cli_dist.c cli/cli_compute.c
  cli/cli_xyz.c cli/cli_png.c
  cli/batch_jobs.c cli/batch_rows.c cli/batch_pool.c cli/batch_output.c)

# Absolute paths: list(TRANSFORM ... PREPEND).
foreach(var RCPACK_KERNEL_SOURCES RCPACK_DESIGN_SOURCES RCPACK_CAPI_SOURCES RCPACK_CLI_PARSER_SOURCES
            RCPACK_CLI_SOURCES)
  list(TRANSFORM ${var} PREPEND "${RCPACK_TOP}/")
endforeach()
