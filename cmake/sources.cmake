# The sources of each target, listed once, by concept (the sections of
# include/rcpack.h), for the main build and the fuzz build (tests/fuzz).
# Paths are relative to the top of the checkout; RCPACK_TOP must be set.

# libsrc/: the kernels (no I/O, no public header), in the order of the data
# flow: distributions -> rod CDF -> rods -> packer -> phi -> limit.
set(RCPACK_KERNEL_SOURCES
  # distributions: components and their rod CDFs, the kinds beyond the
  # lognormal, size-distribution texts
  libsrc/component.cpp
  libsrc/distribution.cpp
  libsrc/lognormal_rod_cdf.cpp
  libsrc/rod_cdf.cpp
  libsrc/shape.cpp
  libsrc/shape_classes.cpp
  libsrc/shape_sample.cpp
  libsrc/shape_rosin_rammler.cpp
  libsrc/shape_gaussian.cpp
  libsrc/special.cpp
  libsrc/psd_text.cpp
  # rods: quantile inversion
  libsrc/quantile.cpp
  libsrc/mono_quantile.cpp
  libsrc/quantile_table.cpp
  libsrc/rod_generator.cpp
  libsrc/rod_plan.cpp
  # packing: the packer and its gap structure, positions, the pipeline
  libsrc/packer.cpp
  libsrc/packer_positions.cpp
  libsrc/rod_packing.cpp
  # the limit N -> infinity
  libsrc/convergence.cpp
  # viscosity (the optimizer, which needs GSL, is below)
  libsrc/viscosity.cpp)
# The composition optimizer (GSL).
set(RCPACK_DESIGN_SOURCES libsrc/design.cpp)
# capi/: the extern "C" layer, one file per section of the header.
set(RCPACK_CAPI_SOURCES
  capi/status.cpp
  capi/distributions.cpp
  capi/psd_files.cpp
  capi/packing.cpp
  capi/workspace.cpp
  capi/limit.cpp
  capi/design.cpp)
# cli/: the argument parser (a library of its own: unit-tested and fuzzed)
# and the commands.
set(RCPACK_CLI_PARSER_SOURCES cli/cli_args.c cli/cli_text.c)
set(RCPACK_CLI_SOURCES cli/main.c cli/cli_common.c cli/cmd_design.c cli/cmd_batch.c cli/batch_jobs.c
  cli/batch_rows.c)

# Absolute paths: list(TRANSFORM ... PREPEND).
foreach(var RCPACK_KERNEL_SOURCES RCPACK_DESIGN_SOURCES RCPACK_CAPI_SOURCES RCPACK_CLI_PARSER_SOURCES
            RCPACK_CLI_SOURCES)
  list(TRANSFORM ${var} PREPEND "${RCPACK_TOP}/")
endforeach()
