! SPDX-License-Identifier: MIT
! rcpack.f90 - Fortran 2008 interfaces to librcpack (module rcpack).
!
! GENERATED from include/rcpack.h by capi/fortran/gen_fortran.py: do not edit.
! Regenerate with `python3 capi/fortran/gen_fortran.py`; the CTest test
! fortran_module_up_to_date fails when this file and the header differ.
!
! Every C function of the header, under the same name (bind(C)). Handles
! are type(c_ptr); an int64_t argument by value takes integer(c_int64_t)
! or a default integer (a generic interface, rcp_phi(d, 16000, phi); its
! bind(C) specific is <name>_c64); const double * arguments are arrays rods(*); output
! arguments keep their value when a call returns an error status.
! Each function returning const char * has a helper <name>_f returning
! a Fortran string, e.g. rcp_strerror_f(status).
!
! Compile: gfortran -c rcpack.f90; link your program with -lrcpack.
module rcpack
  use, intrinsic :: iso_c_binding, only: c_int, c_int64_t, c_double, c_ptr, c_char, &
      c_size_t, c_associated, c_f_pointer, c_loc, c_null_ptr, c_funptr, c_null_funptr
  implicit none
  private :: c_strlen

  ! ---- Constants (#define and enum of the header)
  ! ==== 1. Conventions and status (docs/c-api.md, "Conventions") ==========
  !
  !   - every int function returns RCP_SUCCESS (0) or a negative status;
  !   - outputs are written only on success (stated exceptions: the best
  !     estimate of rcp_phi_converged with RCP_ENOTCONV, and rcp_psd_info,
  !     which explains a refusal); a refused call leaves the distribution and
  !     the caller's variables and arrays as they were;
  !   - the caller owns all memory for results; there is no global mutable
  !     state: calls on different objects, and const calls on one object,
  !     may run concurrently from any number of threads;
  !   - no C++ exception crosses this interface.
  integer(c_int), parameter :: RCPACK_VERSION_MAJOR = 0
  integer(c_int), parameter :: RCPACK_VERSION_MINOR = 1
  integer(c_int), parameter :: RCPACK_VERSION_PATCH = 0
  ! Status codes: one per cause, in numeric order.
  integer(c_int), parameter :: RCP_SUCCESS = 0
  integer(c_int), parameter :: RCP_ENULL = -1        ! a required pointer argument is NULL
  integer(c_int), parameter :: RCP_EINVAL = -2       ! a value is NaN, infinite, negative or
                                                     ! otherwise invalid
  integer(c_int), parameter :: RCP_EN_RANGE = -3     ! a number of rods n (or n_max) out of range
  integer(c_int), parameter :: RCP_ENOMEM = -4       ! memory could not be allocated
  integer(c_int), parameter :: RCP_EEMPTY = -5       ! distribution has no component with positive
                                                     ! volume
  integer(c_int), parameter :: RCP_EUNSORTED = -6    ! rods are not in non-increasing order
  integer(c_int), parameter :: RCP_EBADROD = -7      ! a rod is NaN, infinite or negative
  integer(c_int), parameter :: RCP_EZERORODS = -8    ! every rod has length zero: phi is undefined
  integer(c_int), parameter :: RCP_ERANGE = -9       ! input valid but outside the supported range,
                                                     ! or a result not representable as a normal
                                                     ! double
  integer(c_int), parameter :: RCP_EINTERNAL = -10   ! an internal invariant failed; unreachable by
                                                     ! construction: please report it if seen
  integer(c_int), parameter :: RCP_EUNSUPPORTED = -11 ! this build lacks the feature (the optimizer
                                                      ! without GSL)
  integer(c_int), parameter :: RCP_ENOTCONV = -12    ! tolerance not reached within n_max; best
                                                     ! estimate returned
  integer(c_int), parameter :: RCP_EEDGES = -13      ! class edges are not finite, > 0 and strictly
                                                     ! increasing
  integer(c_int), parameter :: RCP_ESHARES = -14     ! volume shares are not finite and >= 0, or do
                                                     ! not sum to 1 within
                                                     ! RCPACK_SHARE_SUM_TOLERANCE
  integer(c_int), parameter :: RCP_ESAMPLE = -15     ! a sample diameter is not finite and > 0, a
                                                     ! weight is not finite and >= 0, or every
                                                     ! weight is 0
  integer(c_int), parameter :: RCP_ECOUNT = -16      ! the number of classes or sample diameters is
                                                     ! < 1 or > RCPACK_MAX_POINTS
  integer(c_int), parameter :: RCP_EWORKSPACE = -17  ! workspace too small: lwork <
                                                     ! rcp_workspace_size(n)
  integer(c_int), parameter :: RCP_EFORMAT = -18     ! a size-distribution text has a malformed row,
                                                     ! column or value: rcp_psd_info names its line
                                                     ! and column
  integer(c_int), parameter :: RCP_EAMBIGUOUS = -19  ! what a size-distribution text holds is not
                                                     ! decided by it: give its format (RCP_PSD_*) or
                                                     ! unit (RCP_UNIT_*)
  integer(c_int), parameter :: RCP_EIO = -20         ! a file could not be opened or read
  integer(c_int), parameter :: RCP_ECANCELLED = -21  ! a progress callback asked the call to stop
  ! Constants and limits.
  real(c_double), parameter :: RCPACK_GAP_FRACTION = 0.7654_c_double
  integer(c_int64_t), parameter :: RCPACK_MAX_RODS = 1099511627776_c_int64_t
  integer(c_int64_t), parameter :: RCPACK_MAX_POINTS = 1099511627776_c_int64_t
  real(c_double), parameter :: RCPACK_SIGMA_MAX = 6.0_c_double
  real(c_double), parameter :: RCPACK_DIAMETER_RATIO_MAX = 1e12_c_double
  real(c_double), parameter :: RCPACK_SHARE_SUM_TOLERANCE = 0.005_c_double
  real(c_double), parameter :: RCPACK_RR_UNIFORMITY_MIN = 1.1_c_double
  real(c_double), parameter :: RCPACK_RR_UNIFORMITY_MAX = 30.0_c_double
  real(c_double), parameter :: RCPACK_POWER_EXPONENT_MAX = 10.0_c_double
  real(c_double), parameter :: RCPACK_GAUSSIAN_MEAN_OVER_SD_MAX = 1000000.0_c_double
  integer(c_int), parameter :: RCPACK_PSD_MESSAGE_SIZE = 256
  integer(c_int), parameter :: RCPACK_PSD_NAME_SIZE = 64
  integer(c_int), parameter :: RCPACK_PSD_INFO_SIZE_V1 = 328
  integer(c_int), parameter :: RCPACK_PSD_INFO_SIZE_V2 = 424
  integer(c_int), parameter :: RCPACK_PSD_INFO_SIZE_V3 = 472
  integer(c_int), parameter :: RCPACK_PSD_OPTIONS_SIZE_V1 = 32
  integer(c_int64_t), parameter :: RCPACK_N_AUTO = 0_c_int64_t
  integer(c_int), parameter :: RCPACK_OPT_MAX_COMPONENTS = 64
  ! Kinds of size-distribution table: the format argument (RCP_PSD_AUTO:
  ! detect it) and rcp_psd_info.kind.
  integer(c_int), parameter :: RCP_PSD_AUTO = 0
  integer(c_int), parameter :: RCP_PSD_CLASSES = 1   ! lower edge, upper edge, value of the class
  integer(c_int), parameter :: RCP_PSD_LOWER_EDGES = 2 ! size, value of the class from it to the
                                                       ! next larger size
  integer(c_int), parameter :: RCP_PSD_UPPER_EDGES = 3 ! size, value of the class from the next
                                                       ! smaller size to it
  integer(c_int), parameter :: RCP_PSD_UNDERSIZE = 4 ! size, cumulative share below it (passing, Q3)
  integer(c_int), parameter :: RCP_PSD_OVERSIZE = 5  ! size, cumulative share above it (retained,
                                                     ! R3)
  integer(c_int), parameter :: RCP_PSD_SAMPLE = 6    ! particle diameters, optionally a number
                                                     ! weight each
  ! Units of size: the unit argument (the unit when the header states none;
  ! RCP_UNIT_NONE: take sizes as they are) and rcp_psd_info.unit. Sizes with
  ! a known unit are converted to micrometres, so that files in different
  ! units mix correctly with each other and with components in micrometres.
  ! RCP_UNIT_PHI is the sedimentologists' phi scale, phi = -log2(D / 1 mm):
  ! a column headed "phi" (or the Greek letter) holds it; D = 1000 * 2^-phi um.
  integer(c_int), parameter :: RCP_UNIT_NONE = 0
  integer(c_int), parameter :: RCP_UNIT_NM = 1
  integer(c_int), parameter :: RCP_UNIT_UM = 2
  integer(c_int), parameter :: RCP_UNIT_MM = 3
  integer(c_int), parameter :: RCP_UNIT_PHI = 4
  ! The text encoding read (rcp_psd_info.encoding): UTF-8 or a single-byte
  ! code page (Latin-1 / Windows-1252: only ASCII and the micro sign matter),
  ! or UTF-16 with a byte-order mark, decoded before reading.
  integer(c_int), parameter :: RCP_TEXT_UTF8 = 0
  integer(c_int), parameter :: RCP_TEXT_UTF16LE = 1
  integer(c_int), parameter :: RCP_TEXT_UTF16BE = 2
  ! The options a refusal names (rcp_psd_info.decide_by).
  integer(c_int), parameter :: RCP_PSD_DECIDE_NONE = 0
  integer(c_int), parameter :: RCP_PSD_DECIDE_FORMAT = 1 ! rcp_psd_options.format (or the format
                                                         ! argument)
  integer(c_int), parameter :: RCP_PSD_DECIDE_UNIT = 2 ! rcp_psd_options.unit
  integer(c_int), parameter :: RCP_PSD_DECIDE_COLUMN = 3 ! rcp_psd_options.column or column_name:
                                                         ! one of the candidates
  integer(c_int), parameter :: RCP_PSD_DECIDE_DECIMAL = 4 ! rcp_psd_options.decimal_mark
  ! ==== 7. 3-D packing (docs/c-api.md, "3-D packing"; docs/pack3d.md) =====
  !
  ! The rod-packing estimate is a model; its error bars (section 5) are
  ! numerical only. To see how far it is from packings of real spheres, the
  ! library packs spheres of the same distribution in 3-D by the method the
  ! paper compares with: Lubachevsky-Stillinger growing hard spheres as
  ! generalised to polydisperse spheres by Kansal, Torquato & Stillinger
  ! (J. Chem. Phys. 117, 8212, 2002), event-driven in a periodic cube. The
  ! protocol and its defaults are written down in docs/pack3d.md.
  ! Deterministic: a seed gives the same bytes on every run and thread
  ! count. Thread-safe (const distribution; no global state).
  integer(c_int), parameter :: RCPACK_PACK3D_SPHERES_DEFAULT = 2000
  integer(c_int), parameter :: RCPACK_PACK3D_FEW_SPHERES = 10
  real(c_double), parameter :: RCPACK_PACK3D_PHI_LIMIT = 0.74_c_double
  real(c_double), parameter :: RCPACK_PACK3D_LARGEST_DIAMETER = 0.48_c_double
  real(c_double), parameter :: RCPACK_PACK3D_PHI_INIT_MAX = 0.5_c_double
  ! Why a packing stopped (rcp_pack3d_result.stop).
  integer(c_int), parameter :: RCP_PACK3D_JAMMED = 0 ! reduced pressure above pressure_max
  integer(c_int), parameter :: RCP_PACK3D_COLLISION_CAP = 1 ! max_collisions reached: not jammed
  integer(c_int), parameter :: RCP_PACK3D_WALL_CAP = 2 ! max_wall_seconds reached: not jammed
  integer(c_int), parameter :: RCP_PACK3D_TIME_CAP = 4 ! max_time reached: not jammed
  ! Warnings (bits of rcp_pack3d_result.warnings and of rcp_spheres).
  integer(c_int), parameter :: RCPACK_PACK3D_WARN_FEW_SPHERES = 1
  integer(c_int), parameter :: RCPACK_PACK3D_WARN_FINITE_SIZE = 2
  integer(c_int), parameter :: RCPACK_PACK3D_WARN_ORDERED = 4
  integer(c_int), parameter :: RCPACK_PACK3D_WARN_NOT_JAMMED = 8
  integer(c_int), parameter :: RCPACK_PACK3D_OPTIONS_SIZE_V1 = 104
  integer(c_int), parameter :: RCPACK_PACK3D_RESULT_SIZE_V1 = 128

  ! ---- Structures (bind(C): the layout of the C struct)
  ! What the reader found. The caller sets struct_size = sizeof(rcp_psd_info)
  ! (fields may be added at the end in later versions; the library writes
  ! only what struct_size holds). Written on every return once struct_size
  ! is valid, failures included: message is then the reason, one line, with
  ! the 1-based line and column (field) of the text where one applies (0
  ! where none does); on success message is empty.
  type, bind(C) :: rcp_psd_info
    integer(c_int64_t) :: struct_size
    integer(c_int) :: kind
    integer(c_int) :: unit
    integer(c_int64_t) :: rows
    integer(c_int64_t) :: line
    integer(c_int) :: column
    integer(c_int) :: reserved
    real(c_double) :: size_min
    real(c_double) :: size_max
    real(c_double) :: value_sum
    real(c_double) :: full_scale
    character(kind=c_char) :: message(RCPACK_PSD_MESSAGE_SIZE)
    integer(c_int64_t) :: lines_after
    integer(c_int) :: value_column
    integer(c_int) :: value_columns
    integer(c_int) :: horizontal
    integer(c_int) :: encoding
    integer(c_int) :: decimal_mark
    integer(c_int) :: thousands_mark
    character(kind=c_char) :: value_name(RCPACK_PSD_NAME_SIZE)
    integer(c_int) :: decide_by
    integer(c_int) :: message_base
    integer(c_int) :: decide_values(8)
    integer(c_int) :: n_decide_values
    integer(c_int) :: reserved2
  end type rcp_psd_info
  ! Options of the reader. A zeroed struct with struct_size set (or a NULL
  ! pointer) is the default: detect the format, no unit assumed, refuse a
  ! text with several candidate value columns, decimal mark from the text.
  ! Versioned like rcp_psd_info (struct_size >= RCPACK_PSD_OPTIONS_SIZE_V1).
  type, bind(C) :: rcp_psd_options
    integer(c_int64_t) :: struct_size
    integer(c_int) :: format
    integer(c_int) :: unit
    integer(c_int) :: column
    integer(c_int) :: decimal_mark
    type(c_ptr) :: column_name
  end type rcp_psd_options
  ! What the progress callback sees, after every pressure window (about N
  ! collisions) of each packing.
  type, bind(C) :: rcp_pack3d_progress
    integer(c_int64_t) :: struct_size
    integer(c_int) :: packing
    integer(c_int) :: phase
    integer(c_int64_t) :: seed               ! uint64_t in C: values >= 2**63 read as negative
    integer(c_int64_t) :: collisions
    real(c_double) :: phi
    real(c_double) :: reduced_pressure
    real(c_double) :: seconds
  end type rcp_pack3d_progress
  ! The protocol. The caller sets struct_size = sizeof(rcp_pack3d_options)
  ! and calls rcp_pack3d_defaults, then changes what it wants.
  type, bind(C) :: rcp_pack3d_options
    integer(c_int64_t) :: struct_size
    integer(c_int64_t) :: spheres
    integer(c_int64_t) :: seed               ! uint64_t in C: values >= 2**63 read as negative
    real(c_double) :: phi_init
    real(c_double) :: growth_rate
    real(c_double) :: pressure_max
    integer(c_int64_t) :: max_collisions
    real(c_double) :: max_time
    real(c_double) :: max_wall_seconds
    real(c_double) :: renorm_interval
    real(c_double) :: skin
    type(c_funptr) :: progress               ! int (*)(void *user, const rcp_pack3d_progress *p):
                                             ! c_funloc of a bind(C) function of interface
                                             ! rcp_pack3d_options_progress, or c_null_funptr
    type(c_ptr) :: user
  end type rcp_pack3d_options
  ! One packing. The caller sets struct_size = sizeof(rcp_pack3d_result).
  type, bind(C) :: rcp_pack3d_result
    integer(c_int64_t) :: struct_size
    integer(c_int64_t) :: seed               ! uint64_t in C: values >= 2**63 read as negative
    real(c_double) :: phi
    real(c_double) :: box
    real(c_double) :: reduced_pressure
    integer(c_int) :: stop
    integer(c_int) :: jammed
    integer(c_int64_t) :: collisions
    integer(c_int64_t) :: collisions_init
    real(c_double) :: time
    real(c_double) :: seconds
    real(c_double) :: contacts
    integer(c_int64_t) :: rattlers
    real(c_double) :: q6
    real(c_double) :: max_overlap
    integer(c_int64_t) :: warnings
    integer(c_int64_t) :: bytes
  end type rcp_pack3d_result

  ! ---- Callbacks: the interface of each function pointer field
  ! <struct>_<field>, for procedure(<struct>_<field>) declarations.
  abstract interface
    function rcp_pack3d_options_progress(user, p) bind(C) result(res)
      import :: c_int, c_ptr, rcp_pack3d_progress
      implicit none
      type(c_ptr), value :: user
      type(rcp_pack3d_progress), intent(in) :: p
      integer(c_int) :: res
    end function rcp_pack3d_options_progress
  end interface

  ! ---- Functions
  interface
    ! A short static message for a status; non-NULL for any int.
    function rcp_strerror(status) bind(C, name="rcp_strerror") result(res)
      import :: c_int, c_ptr
      implicit none
      integer(c_int), value :: status
      type(c_ptr) :: res
    end function rcp_strerror

    ! Create an empty distribution in *out. RCP_ENULL if out is NULL.
    function rcp_dist_create(out) bind(C, name="rcp_dist_create") result(res)
      import :: c_int, c_ptr
      implicit none
      type(c_ptr), intent(out) :: out
      integer(c_int) :: res
    end function rcp_dist_create

    ! Free a distribution. NULL is a no-op.
    subroutine rcp_dist_destroy(d) bind(C, name="rcp_dist_destroy")
      import :: c_ptr
      implicit none
      type(c_ptr), value :: d
    end subroutine rcp_dist_destroy

    ! A lognormal component: volume-weighted mean diameter d43 (> 0, finite),
    ! log-width sigma (>= 0, finite; sigma = sqrt(ln(d43/d32)); at most
    ! RCPACK_SIGMA_MAX). sigma == 0 is exactly a monodisperse component.
    function rcp_dist_add_lognormal(d, d43, sigma, volume) bind(C, &
        name="rcp_dist_add_lognormal") result(res)
      import :: c_double, c_int, c_ptr
      implicit none
      type(c_ptr), value :: d
      real(c_double), value :: d43
      real(c_double), value :: sigma
      real(c_double), value :: volume
      integer(c_int) :: res
    end function rcp_dist_add_lognormal

    ! A monodisperse component; identical to rcp_dist_add_lognormal(d, D, 0, v).
    function rcp_dist_add_mono(d, diameter, volume) bind(C, name="rcp_dist_add_mono") result(res)
      import :: c_double, c_int, c_ptr
      implicit none
      type(c_ptr), value :: d
      real(c_double), value :: diameter
      real(c_double), value :: volume
      integer(c_int) :: res
    end function rcp_dist_add_mono

    ! Gates-Gaudin-Schuhmann / Fuller-Andreasen / Dinger-Funk power law by
    ! volume: the volume fraction passing D is (D^q - dmin^q)/(dmax^q - dmin^q)
    ! for dmin <= D <= dmax (ln(D/dmin)/ln(dmax/dmin) for q = 0). 0 < dmin <
    ! dmax finite, q finite (else RCP_EINVAL); |q| <= RCPACK_POWER_EXPONENT_MAX
    ! and dmax/dmin <= RCPACK_DIAMETER_RATIO_MAX (else RCP_ERANGE). dmin = 0 is
    ! not accepted (for q <= 1 the surface would be infinite).
    function rcp_dist_add_power_law(d, dmin, dmax, q, volume) bind(C, &
        name="rcp_dist_add_power_law") result(res)
      import :: c_double, c_int, c_ptr
      implicit none
      type(c_ptr), value :: d
      real(c_double), value :: dmin
      real(c_double), value :: dmax
      real(c_double), value :: q
      real(c_double), value :: volume
      integer(c_int) :: res
    end function rcp_dist_add_power_law

    ! Rosin-Rammler (RRSB, Weibull) by volume: the volume fraction passing D is
    ! 1 - exp(-(D/d63)^uniformity), d63 > 0. uniformity must be > 1 (else
    ! RCP_EINVAL: the surface is infinite) and within [RCPACK_RR_UNIFORMITY_MIN,
    ! RCPACK_RR_UNIFORMITY_MAX] (else RCP_ERANGE).
    function rcp_dist_add_rosin_rammler(d, d63, uniformity, volume) bind(C, &
        name="rcp_dist_add_rosin_rammler") result(res)
      import :: c_double, c_int, c_ptr
      implicit none
      type(c_ptr), value :: d
      real(c_double), value :: d63
      real(c_double), value :: uniformity
      real(c_double), value :: volume
      integer(c_int) :: res
    end function rcp_dist_add_rosin_rammler

    ! A Gaussian by NUMBER truncated at 0: number density proportional to
    ! exp(-(D - mean)^2 / (2 sd^2)) for D > 0, mean and sd those of the parent
    ! normal. mean finite, sd > 0 finite (else RCP_EINVAL); 0 <= mean <=
    ! RCPACK_GAUSSIAN_MEAN_OVER_SD_MAX sd (else RCP_ERANGE).
    function rcp_dist_add_gaussian(d, mean, sd, volume) bind(C, &
        name="rcp_dist_add_gaussian") result(res)
      import :: c_double, c_int, c_ptr
      implicit none
      type(c_ptr), value :: d
      real(c_double), value :: mean
      real(c_double), value :: sd
      real(c_double), value :: volume
      integer(c_int) :: res
    end function rcp_dist_add_gaussian

    ! Reads the size distribution in text[0..len-1] (bytes; need not be
    ! NUL-terminated) and adds it to d as one component of occluded volume
    ! `volume`, as rcp_dist_add_table or rcp_dist_add_sample would. format:
    ! RCP_PSD_AUTO or the kind the caller asserts; unit: as above. info may be
    ! NULL; else info->struct_size must be at least the size of this version
    ! of the struct (RCP_EINVAL otherwise, nothing written). Statuses:
    ! RCP_ENULL (d or text NULL); RCP_EINVAL (len < 0, a format or unit out of
    ! range, volume invalid, struct_size too small); RCP_EFORMAT;
    ! RCP_EAMBIGUOUS; RCP_ESHARES (the values do not sum to 100 or 1 within
    ! 0.5%: the message gives the sum); the statuses of rcp_dist_add_table and
    ! rcp_dist_add_sample; RCP_ENOMEM. No I/O.
    function rcp_dist_add_psd(d, text, len, format, unit, volume, info) bind(C, &
        name="rcp_dist_add_psd") result(res)
      import :: c_char, c_double, c_int, c_int64_t, c_ptr, rcp_psd_info
      implicit none
      type(c_ptr), value :: d
      character(kind=c_char), intent(in) :: text(*)
      integer(c_int64_t), value :: len
      integer(c_int), value :: format
      integer(c_int), value :: unit
      real(c_double), value :: volume
      type(rcp_psd_info), intent(inout) :: info
      integer(c_int) :: res
    end function rcp_dist_add_psd

    ! rcp_dist_add_psd of the whole file at path (a NUL-terminated name).
    ! Also RCP_EIO when the file cannot be opened or read (the message says
    ! why).
    function rcp_dist_add_psd_file(d, path, format, unit, volume, info) bind(C, &
        name="rcp_dist_add_psd_file") result(res)
      import :: c_char, c_double, c_int, c_ptr, rcp_psd_info
      implicit none
      type(c_ptr), value :: d
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int), value :: format
      integer(c_int), value :: unit
      real(c_double), value :: volume
      type(rcp_psd_info), intent(inout) :: info
      integer(c_int) :: res
    end function rcp_dist_add_psd_file

    ! rcp_dist_add_psd and rcp_dist_add_psd_file with options (opt may be
    ! NULL: the defaults). Also RCP_EINVAL for an option out of range, a
    ! struct_size too small, or both column and column_name given;
    ! RCP_EAMBIGUOUS, with value_columns set and the candidates named in the
    ! message, for several candidate value columns and no column chosen;
    ! RCP_EFORMAT for a chosen column that the table does not have or that
    ! holds sizes.
    function rcp_dist_add_psd_opt(d, text, len, opt, volume, info) bind(C, &
        name="rcp_dist_add_psd_opt") result(res)
      import :: c_char, c_double, c_int, c_int64_t, c_ptr, rcp_psd_info, rcp_psd_options
      implicit none
      type(c_ptr), value :: d
      character(kind=c_char), intent(in) :: text(*)
      integer(c_int64_t), value :: len
      type(rcp_psd_options), intent(in) :: opt
      real(c_double), value :: volume
      type(rcp_psd_info), intent(inout) :: info
      integer(c_int) :: res
    end function rcp_dist_add_psd_opt

    function rcp_dist_add_psd_file_opt(d, path, opt, volume, info) bind(C, &
        name="rcp_dist_add_psd_file_opt") result(res)
      import :: c_char, c_double, c_int, c_ptr, rcp_psd_info, rcp_psd_options
      implicit none
      type(c_ptr), value :: d
      character(kind=c_char), intent(in) :: path(*)
      type(rcp_psd_options), intent(in) :: opt
      real(c_double), value :: volume
      type(rcp_psd_info), intent(inout) :: info
      integer(c_int) :: res
    end function rcp_dist_add_psd_file_opt

    ! The columns that could hold the values of the text (the samples of a
    ! file with several), 1-based as rcp_psd_options.column takes them, in
    ! column order: *count of them, the first min(*count, capacity) written to
    ! columns (capacity 0 and columns NULL: a size query). opt's column and
    ! column_name are ignored. RCP_SUCCESS when the table is read up to the
    ! choice of its value column (a text with one candidate gives 1); else the
    ! reader's refusal, in info. No distribution is changed.
    function rcp_psd_columns(text, len, opt, columns, capacity, count, info) bind(C, &
        name="rcp_psd_columns") result(res)
      import :: c_char, c_int, c_int64_t, rcp_psd_info, rcp_psd_options
      implicit none
      character(kind=c_char), intent(in) :: text(*)
      integer(c_int64_t), value :: len
      type(rcp_psd_options), intent(in) :: opt
      integer(c_int), intent(inout) :: columns(*)
      integer(c_int), value :: capacity
      integer(c_int), intent(inout) :: count
      type(rcp_psd_info), intent(inout) :: info
      integer(c_int) :: res
    end function rcp_psd_columns

    function rcp_psd_file_columns(path, opt, columns, capacity, count, info) bind(C, &
        name="rcp_psd_file_columns") result(res)
      import :: c_char, c_int, rcp_psd_info, rcp_psd_options
      implicit none
      character(kind=c_char), intent(in) :: path(*)
      type(rcp_psd_options), intent(in) :: opt
      integer(c_int), intent(inout) :: columns(*)
      integer(c_int), value :: capacity
      integer(c_int), intent(inout) :: count
      type(rcp_psd_info), intent(inout) :: info
      integer(c_int) :: res
    end function rcp_psd_file_columns

    ! The name of a format ("auto", "classes", "lower-edges", "upper-edges",
    ! "undersize", "oversize", "sample") or unit ("none", "nm", "um", "mm",
    ! "phi"); NULL for a value out of range.
    function rcp_psd_kind_name(kind) bind(C, name="rcp_psd_kind_name") result(res)
      import :: c_int, c_ptr
      implicit none
      integer(c_int), value :: kind
      type(c_ptr) :: res
    end function rcp_psd_kind_name

    function rcp_unit_name(unit) bind(C, name="rcp_unit_name") result(res)
      import :: c_int, c_ptr
      implicit none
      integer(c_int), value :: unit
      type(c_ptr) :: res
    end function rcp_unit_name

    ! The paper's fit of phi_RP for a single lognormal of width sigma, Eq. 27:
    ! 1 - 0.57 e^-s + 0.2135 e^(-0.57 s / 0.2135)
    !   + 0.0019 (cos(2 pi (1 - e^(-0.75 s^0.7 - 0.025 s^4))) - 1).
    ! NaN for sigma NaN or < 0. Fitted by the paper to phi_RP at N = 64,000
    ! over sigma in (0, 3); outside that range it is an extrapolation.
    function rcp_phi_lognormal_fit(sigma) bind(C, name="rcp_phi_lognormal_fit") result(res)
      import :: c_double
      implicit none
      real(c_double), value :: sigma
      real(c_double) :: res
    end function rcp_phi_lognormal_fit

    ! Krieger-Dougherty relative viscosity (Eq. 1 of the paper):
    ! *eta_r = (1 - phi/phi_max)^(-intrinsic_viscosity * phi_max), for
    ! 0 <= phi < phi_max <= 1 and intrinsic_viscosity >= 0 (2.5 for spheres).
    ! RCP_ENULL if eta_r is NULL; RCP_EINVAL for a NaN or infinite value,
    ! phi < 0, phi_max <= 0 or > 1, or intrinsic_viscosity < 0; RCP_ERANGE for
    ! phi >= phi_max (the viscosity diverges there) or a result that overflows.
    function rcp_kd_viscosity(phi, phi_max, intrinsic_viscosity, eta_r) bind(C, &
        name="rcp_kd_viscosity") result(res)
      import :: c_double, c_int
      implicit none
      real(c_double), value :: phi
      real(c_double), value :: phi_max
      real(c_double), value :: intrinsic_viscosity
      real(c_double), intent(inout) :: eta_r
      integer(c_int) :: res
    end function rcp_kd_viscosity

    ! Fill o with the defaults; o->struct_size must be set (else RCP_EINVAL;
    ! RCP_ENULL for NULL). The library writes only what struct_size holds.
    function rcp_pack3d_defaults(o) bind(C, name="rcp_pack3d_defaults") result(res)
      import :: c_int, rcp_pack3d_options
      implicit none
      type(rcp_pack3d_options), intent(inout) :: o
      integer(c_int) :: res
    end function rcp_pack3d_defaults

    ! strlen(3), for the string helpers.
    function c_strlen(s) bind(C, name="strlen") result(n)
      import :: c_ptr, c_size_t
      implicit none
      type(c_ptr), value :: s
      integer(c_size_t) :: n
    end function c_strlen
  end interface

  ! ---- Generic functions: those with int64_t arguments by value (a
  ! specific <name>_int takes default integers, converted exactly) and
  ! those with arguments C accepts as NULL (optional: absent is NULL).
  ! Library version (may differ from the RCPACK_VERSION_* of the header used to
  ! compile the caller). Any pointer may be NULL. Always RCP_SUCCESS.
  interface rcp_version
    module procedure rcp_version_opt
  end interface rcp_version
  private :: rcp_version_opt

  ! A measured size distribution (laser diffraction, sieving): nclasses size
  ! classes [edges[k], edges[k+1]] (edges holds nclasses + 1 values, finite,
  ! > 0, strictly increasing: else RCP_EEDGES) with volume (= mass) fractions
  ! volume_share[k] (finite, >= 0, summing to 1 within
  ! RCPACK_SHARE_SUM_TOLERANCE: else RCP_ESHARES; they are scaled to sum 1).
  ! Inside a class the volume density is uniform in ln D (as laser-
  ! diffraction software assumes): a class [a, b] with share p has
  ! p ln(D/a)/ln(b/a) of its volume below D. Empty classes at either end are
  ! dropped. nclasses < 1 or > RCPACK_MAX_POINTS: RCP_ECOUNT.
  interface rcp_dist_add_table
    function rcp_dist_add_table_c64(d, nclasses, edges, volume_share, volume) bind(C, &
        name="rcp_dist_add_table") result(res)
      import :: c_double, c_int, c_int64_t, c_ptr
      implicit none
      type(c_ptr), value :: d
      integer(c_int64_t), value :: nclasses
      real(c_double), intent(in) :: edges(*)
      real(c_double), intent(in) :: volume_share(*)
      real(c_double), value :: volume
      integer(c_int) :: res
    end function rcp_dist_add_table_c64
    module procedure rcp_dist_add_table_int
  end interface rcp_dist_add_table
  private :: rcp_dist_add_table_int

  ! An empirical set of n particle diameters (image analysis, a DEM run):
  ! diameters[i] finite and > 0, with NUMBER weights weights[i] (finite,
  ! >= 0, not all 0; particle i stands for weights[i] particles), or
  ! weights == NULL: each diameter is one particle (else RCP_ESAMPLE). The
  ! rod CDF is Eq. 30 over the points. n < 1 or > RCPACK_MAX_POINTS:
  ! RCP_ECOUNT. The distribution keeps its own copy.
  interface rcp_dist_add_sample
    module procedure rcp_dist_add_sample_c64, rcp_dist_add_sample_int
  end interface rcp_dist_add_sample
  private :: rcp_dist_add_sample_c64, rcp_dist_add_sample_int

  ! Expected number of rods of each component among n (1 <= n <=
  ! RCPACK_MAX_RODS): n times its share of surface, volume / d32 normalised
  ! over the components, rounded to the nearest integer (halves away from
  ! zero), so the counts may miss n by up to half the number of components.
  ! counts must hold one int64_t per component added, in the order added (0
  ! for a component of zero volume). RCP_ENULL, RCP_EN_RANGE, RCP_EEMPTY.
  interface rcp_component_rods
    function rcp_component_rods_c64(d, n, counts) bind(C, name="rcp_component_rods") result(res)
      import :: c_int, c_int64_t, c_ptr
      implicit none
      type(c_ptr), value :: d
      integer(c_int64_t), value :: n
      integer(c_int64_t), intent(inout) :: counts(*)
      integer(c_int) :: res
    end function rcp_component_rods_c64
    module procedure rcp_component_rods_int
  end interface rcp_component_rods
  private :: rcp_component_rods_int

  ! The n rods of Eq. 24, L_i = F^-1((2n - 2i + 1) / (2n)), i = 1..n, written
  ! to rods[0..n-1] in non-increasing order. rods must hold n doubles.
  ! RCP_ENULL, RCP_EN_RANGE (n < 1 or > RCPACK_MAX_RODS), RCP_EEMPTY,
  ! RCP_ERANGE (a rod not a normal double), RCP_ENOMEM.
  interface rcp_rods
    function rcp_rods_c64(d, n, rods) bind(C, name="rcp_rods") result(res)
      import :: c_double, c_int, c_int64_t, c_ptr
      implicit none
      type(c_ptr), value :: d
      integer(c_int64_t), value :: n
      real(c_double), intent(inout) :: rods(*)
      integer(c_int) :: res
    end function rcp_rods_c64
    module procedure rcp_rods_int
  end interface rcp_rods
  private :: rcp_rods_int

  ! Pack n caller-supplied rods (finite, >= 0, non-increasing, not all zero)
  ! with gap fraction f (>= 0, finite) and return the packing fraction.
  ! RCP_ENULL, RCP_EN_RANGE, RCP_EBADROD, RCP_EUNSORTED, RCP_EZERORODS,
  ! RCP_EINVAL (f), RCP_ERANGE (f so large the line length overflows),
  ! RCP_ENOMEM.
  interface rcp_pack
    function rcp_pack_c64(n, rods, f, phi) bind(C, name="rcp_pack") result(res)
      import :: c_double, c_int, c_int64_t
      implicit none
      integer(c_int64_t), value :: n
      real(c_double), intent(in) :: rods(*)
      real(c_double), value :: f
      real(c_double), intent(inout) :: phi
      integer(c_int) :: res
    end function rcp_pack_c64
    module procedure rcp_pack_int
  end interface rcp_pack
  private :: rcp_pack_int

  ! phi_RP of the distribution with n rods and f = RCPACK_GAP_FRACTION:
  ! bit for bit rcp_pack(n, rcp_rods(d, n), RCPACK_GAP_FRACTION), storing no
  ! rods. Statuses of rcp_rods and rcp_pack. phi at fixed n is biased: see
  ! section 5 for its limit.
  interface rcp_phi
    function rcp_phi_c64(d, n, phi) bind(C, name="rcp_phi") result(res)
      import :: c_double, c_int, c_int64_t, c_ptr
      implicit none
      type(c_ptr), value :: d
      integer(c_int64_t), value :: n
      real(c_double), intent(inout) :: phi
      integer(c_int) :: res
    end function rcp_phi_c64
    module procedure rcp_phi_int
  end interface rcp_phi
  private :: rcp_phi_int

  ! Pack like rcp_pack (same rods, f, validation and statuses, and the same phi
  ! up to rounding) and report where each rod sits on the final periodic line
  ! of length *line_length: rods[i] occupies [left_ends[i], left_ends[i] +
  ! rods[i]], with rods[0] at 0 and every left end in [0, *line_length]. Where
  ! the largest gap is not unique, the rod goes into the left-most one
  ! (docs/algorithm.md section 2). left_ends must hold n doubles and may be rods
  ! itself. RCP_ERANGE if the line length is not a finite double in the rods'
  ! units (rcp_pack, which returns a ratio only, may still succeed).
  interface rcp_pack_positions
    function rcp_pack_positions_c64(n, rods, f, left_ends, line_length, phi) bind(C, &
        name="rcp_pack_positions") result(res)
      import :: c_double, c_int, c_int64_t
      implicit none
      integer(c_int64_t), value :: n
      real(c_double), intent(in) :: rods(*)
      real(c_double), value :: f
      real(c_double), intent(inout) :: left_ends(*)
      real(c_double), intent(inout) :: line_length
      real(c_double), intent(inout) :: phi
      integer(c_int) :: res
    end function rcp_pack_positions_c64
    module procedure rcp_pack_positions_int
  end interface rcp_pack_positions
  private :: rcp_pack_positions_int

  ! lwork = the doubles of workspace either call needs for n rods (n/2 + n/8
  ! + 18, and 262400 more from n = 2^20 on: 5 bytes per rod, plus 2.1 MB for
  ! large n). RCP_ENULL, RCP_EN_RANGE.
  interface rcp_workspace_size
    function rcp_workspace_size_c64(n, lwork) bind(C, name="rcp_workspace_size") result(res)
      import :: c_int, c_int64_t
      implicit none
      integer(c_int64_t), value :: n
      integer(c_int64_t), intent(inout) :: lwork
      integer(c_int) :: res
    end function rcp_workspace_size_c64
    module procedure rcp_workspace_size_int
  end interface rcp_workspace_size
  private :: rcp_workspace_size_int

  ! rcp_pack with a caller-owned workspace: work must hold lwork doubles.
  interface rcp_pack_ws
    function rcp_pack_ws_c64(n, rods, f, phi, work, lwork) bind(C, name="rcp_pack_ws") result(res)
      import :: c_double, c_int, c_int64_t
      implicit none
      integer(c_int64_t), value :: n
      real(c_double), intent(in) :: rods(*)
      real(c_double), value :: f
      real(c_double), intent(inout) :: phi
      real(c_double), intent(inout) :: work(*)
      integer(c_int64_t), value :: lwork
      integer(c_int) :: res
    end function rcp_pack_ws_c64
    module procedure rcp_pack_ws_int
  end interface rcp_pack_ws
  private :: rcp_pack_ws_int

  ! rcp_phi with a caller-owned workspace: work must hold lwork doubles.
  interface rcp_phi_ws
    function rcp_phi_ws_c64(d, n, phi, work, lwork) bind(C, name="rcp_phi_ws") result(res)
      import :: c_double, c_int, c_int64_t, c_ptr
      implicit none
      type(c_ptr), value :: d
      integer(c_int64_t), value :: n
      real(c_double), intent(inout) :: phi
      real(c_double), intent(inout) :: work(*)
      integer(c_int64_t), value :: lwork
      integer(c_int) :: res
    end function rcp_phi_ws_c64
    module procedure rcp_phi_ws_int
  end interface rcp_phi_ws
  private :: rcp_phi_ws_int

  ! The limit with an absolute error estimate: *phi to within *err. Returns
  ! RCP_SUCCESS as soon as *err <= tol, and RCP_ENOTCONV when the next rung
  ! would exceed n_max: then *phi, *err and *n_used still hold the best
  ! estimate (*err is +infinity if no rung with an error bar fits below
  ! n_max; then *phi is phi_N of the top rung, or of n_max rods if not even
  ! N_0 fits). *n_used is the largest N used. n_max = RCPACK_N_AUTO lets the
  ! library choose the cap: rung 12 of the ladder (64 N_0), at least 2^26,
  ! at most the rods whose gap structure fills half the memory this process
  ! may use (physical memory or a smaller cgroup limit) and RCPACK_MAX_RODS.
  ! Statuses (outputs untouched unless RCP_SUCCESS or RCP_ENOTCONV):
  ! RCP_ENULL (any pointer NULL); RCP_EINVAL (tol NaN, infinite or <= 0);
  ! RCP_EN_RANGE (n_max < 0 or > RCPACK_MAX_RODS); RCP_EEMPTY; RCP_ENOMEM.
  interface rcp_phi_converged
    function rcp_phi_converged_c64(d, tol, n_max, phi, err, n_used) bind(C, &
        name="rcp_phi_converged") result(res)
      import :: c_double, c_int, c_int64_t, c_ptr
      implicit none
      type(c_ptr), value :: d
      real(c_double), value :: tol
      integer(c_int64_t), value :: n_max
      real(c_double), intent(inout) :: phi
      real(c_double), intent(inout) :: err
      integer(c_int64_t), intent(inout) :: n_used
      integer(c_int) :: res
    end function rcp_phi_converged_c64
    module procedure rcp_phi_converged_int
  end interface rcp_phi_converged
  private :: rcp_phi_converged_int

  ! The ladder rcp_phi_converged would climb for d with this n_max (or
  ! RCPACK_N_AUTO): *n_start = N_0, *n_first_error = the first rung with an
  ! error bar (it may exceed the cap, and both may exceed RCPACK_MAX_RODS),
  ! *n_cap = the largest N it may use. Any output may be NULL. Cheap (no
  ! rods). RCP_ENULL (d), RCP_EN_RANGE (n_max < 0 or > RCPACK_MAX_RODS),
  ! RCP_EEMPTY.
  interface rcp_phi_converged_plan
    module procedure rcp_phi_converged_plan_c64, rcp_phi_converged_plan_int
  end interface rcp_phi_converged_plan
  private :: rcp_phi_converged_plan_c64, rcp_phi_converged_plan_int

  ! The volume shares that maximise phi_RP (n rods, f = RCPACK_GAP_FRACTION) of
  ! a mixture of k components with fixed sizes: component i is lognormal with
  ! volume-weighted mean diameter d43[i] and log-width sigma[i] (sigma NULL:
  ! all 0, monodisperse), as in rcp_dist_add_lognormal. The shares x are
  ! searched in {x : lower[i] <= x[i] <= upper[i], sum x = 1}; lower NULL means
  ! all 0, upper NULL all 1. shares_out must hold k doubles; on success it
  ! holds the best shares found (each exactly within its bounds, summing to 1
  ! up to rounding) and *phi_out their phi_RP, which rcp_phi of that mixture
  ! reproduces exactly. *evaluations (if not NULL) receives the number of
  ! phi_RP evaluations made, *simplex_size (if not NULL) the size of the final
  ! Nelder-Mead simplex (in parameter units; above 1e-4 where phi is flat
  ! along some direction). Outputs may alias inputs. Deterministic. phi_RP
  ! can have several local maxima in the shares: the global one is likely,
  ! not guaranteed (method: docs/c-api.md).
  ! Statuses: RCP_ENULL (d43, shares_out or phi_out NULL); RCP_EINVAL (k < 1, a
  ! component value as in rcp_dist_add_lognormal, a bound NaN, infinite,
  ! outside [0, 1] or lower > upper, or bounds that admit no shares: sum lower
  ! > 1 or sum upper < 1, beyond k ulps); RCP_ERANGE (k >
  ! RCPACK_OPT_MAX_COMPONENTS, sigma > RCPACK_SIGMA_MAX, or d43 ratios beyond
  ! RCPACK_DIAMETER_RATIO_MAX); RCP_EN_RANGE; RCP_ENOMEM; RCP_EUNSUPPORTED
  ! (library built without GSL: the symbol exists in every build, and returns
  ! this whatever its arguments; so a call with NULL pointers, RCP_ENULL with
  ! GSL, tells whether a build has the optimizer).
  ! Thread-safe; the library's private GSL's error handler is switched off
  ! while any call runs, and a caller's own GSL is never touched.
  interface rcp_optimize_shares
    module procedure rcp_optimize_shares_c64, rcp_optimize_shares_int
  end interface rcp_optimize_shares
  private :: rcp_optimize_shares_c64, rcp_optimize_shares_int

  ! The n sphere diameters a packing of d uses, by deterministic number
  ! quantiles: component i gets its share of n by number, proportional to
  ! volume_i / (its mean D^3 by number), rounded by largest remainders (so
  ! the counts sum to n), and its spheres at the quantiles (j - 1/2) / n_i,
  ! j = 1..n_i, of its number distribution. diameters: n doubles (or NULL),
  ! component by component in the order added, counts[i] of component i,
  ! each component's spheres largest first; counts: one int64_t per
  ! component, in the order added (or NULL); *warnings (or NULL):
  ! RCPACK_PACK3D_WARN_FEW_SPHERES and RCPACK_PACK3D_WARN_FINITE_SIZE;
  ! *n_min (or NULL): an n from which on every n gives every component of
  ! positive volume a sphere and keeps the largest sphere within
  ! RCPACK_PACK3D_LARGEST_DIAMETER of the box side at phi = 1 (so below half
  ! the box at any phi a packing reaches: the minimum-image convention, with
  ! room for the neighbour lists): the least such n, or a little above it
  ! where only a bound of the box is cheap; written on success and on
  ! RCP_EN_RANGE. Statuses:
  ! RCP_ENULL (d), RCP_EN_RANGE (n < 2, n >= 2^31 - 1, or n < *n_min: a
  ! component would get no sphere, or the box could not hold the largest),
  ! RCP_EEMPTY, RCP_ERANGE (a component whose number distribution has no
  ! finite total: Rosin-Rammler with uniformity <= 3; or diameters that are
  ! not normal doubles or span more than RCPACK_DIAMETER_RATIO_MAX, as the
  ! lowest quantiles of Rosin-Rammler with uniformity just above 3 do),
  ! RCP_ENOMEM.
  interface rcp_spheres
    module procedure rcp_spheres_c64, rcp_spheres_int
  end interface rcp_spheres
  private :: rcp_spheres_c64, rcp_spheres_int

  ! Pack o->spheres spheres of d (rcp_spheres) in 3-D (o NULL: the
  ! defaults). r->struct_size must be set. positions (3 N doubles: x, y, z of
  ! each sphere in [0, L)) and radii (N final radii), in the units of the
  ! diameters and in the order of rcp_spheres, may each be NULL. A run
  ! stopped by a cap succeeds with r->stop saying so. Statuses: those of
  ! rcp_spheres; RCP_ENULL (r); RCP_EINVAL (a struct_size too small, an
  ! option out of its range, NaN included); RCP_ECANCELLED (the callback);
  ! RCP_ENOTCONV (the random start could not place a sphere).
  interface rcp_pack3d
    module procedure rcp_pack3d_opt
  end interface rcp_pack3d
  private :: rcp_pack3d_opt

  ! k packings (k >= 1) of d with seeds o->seed, o->seed + 1, ..., on up to
  ! threads threads (>= 1), each giving the bytes rcp_pack3d gives for its
  ! seed. results: k structs, each with struct_size set (all the same);
  ! positions: k * 3 N doubles (packing j at j * 3 N) or NULL; radii: k * N
  ! or NULL. Statuses as rcp_pack3d (the first in seed order; nothing
  ! written unless RCP_SUCCESS); RCP_EINVAL also for k < 1 or threads < 1.
  interface rcp_pack3d_many
    module procedure rcp_pack3d_many_opt
  end interface rcp_pack3d_many
  private :: rcp_pack3d_many_opt

  interface
    function rcp_version_c(major, minor, patch) bind(C, name="rcp_version") result(res)
      import :: c_int, c_ptr
      implicit none
      type(c_ptr), value :: major
      type(c_ptr), value :: minor
      type(c_ptr), value :: patch
      integer(c_int) :: res
    end function rcp_version_c
    function rcp_dist_add_sample_c(d, n, diameters, weights, volume) bind(C, &
        name="rcp_dist_add_sample") result(res)
      import :: c_double, c_int, c_int64_t, c_ptr
      implicit none
      type(c_ptr), value :: d
      integer(c_int64_t), value :: n
      real(c_double), intent(in) :: diameters(*)
      type(c_ptr), value :: weights
      real(c_double), value :: volume
      integer(c_int) :: res
    end function rcp_dist_add_sample_c
    function rcp_phi_converged_plan_c(d, n_max, n_start, n_first_error, n_cap) bind(C, &
        name="rcp_phi_converged_plan") result(res)
      import :: c_int, c_int64_t, c_ptr
      implicit none
      type(c_ptr), value :: d
      integer(c_int64_t), value :: n_max
      type(c_ptr), value :: n_start
      type(c_ptr), value :: n_first_error
      type(c_ptr), value :: n_cap
      integer(c_int) :: res
    end function rcp_phi_converged_plan_c
    function rcp_optimize_shares_c(k, d43, sigma, lower, upper, n, shares_out, phi_out, &
        evaluations, simplex_size) bind(C, name="rcp_optimize_shares") result(res)
      import :: c_double, c_int, c_int64_t, c_ptr
      implicit none
      integer(c_int), value :: k
      real(c_double), intent(in) :: d43(*)
      type(c_ptr), value :: sigma
      type(c_ptr), value :: lower
      type(c_ptr), value :: upper
      integer(c_int64_t), value :: n
      real(c_double), intent(inout) :: shares_out(*)
      real(c_double), intent(inout) :: phi_out
      type(c_ptr), value :: evaluations
      type(c_ptr), value :: simplex_size
      integer(c_int) :: res
    end function rcp_optimize_shares_c
    function rcp_spheres_c(d, n, diameters, counts, warnings, n_min) bind(C, &
        name="rcp_spheres") result(res)
      import :: c_int, c_int64_t, c_ptr
      implicit none
      type(c_ptr), value :: d
      integer(c_int64_t), value :: n
      type(c_ptr), value :: diameters
      type(c_ptr), value :: counts
      type(c_ptr), value :: warnings
      type(c_ptr), value :: n_min
      integer(c_int) :: res
    end function rcp_spheres_c
    function rcp_pack3d_c(d, o, r, positions, radii) bind(C, name="rcp_pack3d") result(res)
      import :: c_int, c_ptr, rcp_pack3d_result
      implicit none
      type(c_ptr), value :: d
      type(c_ptr), value :: o
      type(rcp_pack3d_result), intent(inout) :: r
      type(c_ptr), value :: positions
      type(c_ptr), value :: radii
      integer(c_int) :: res
    end function rcp_pack3d_c
    function rcp_pack3d_many_c(d, o, k, threads, results, positions, radii) bind(C, &
        name="rcp_pack3d_many") result(res)
      import :: c_int, c_ptr, rcp_pack3d_options, rcp_pack3d_result
      implicit none
      type(c_ptr), value :: d
      type(rcp_pack3d_options), intent(in) :: o
      integer(c_int), value :: k
      integer(c_int), value :: threads
      type(rcp_pack3d_result), intent(inout) :: results(*)
      type(c_ptr), value :: positions
      type(c_ptr), value :: radii
      integer(c_int) :: res
    end function rcp_pack3d_many_c
  end interface
  private :: rcp_version_c, rcp_dist_add_sample_c, rcp_phi_converged_plan_c, &
      rcp_optimize_shares_c, rcp_spheres_c, rcp_pack3d_c, rcp_pack3d_many_c

contains

  ! rcp_version with optional major, minor, patch.
  function rcp_version_opt(major, minor, patch) result(res)
    implicit none
    integer(c_int), intent(inout), optional, target :: major
    integer(c_int), intent(inout), optional, target :: minor
    integer(c_int), intent(inout), optional, target :: patch
    integer(c_int) :: res
    type(c_ptr) :: p_major
    type(c_ptr) :: p_minor
    type(c_ptr) :: p_patch
    p_major = c_null_ptr
    if (present(major)) p_major = c_loc(major)
    p_minor = c_null_ptr
    if (present(minor)) p_minor = c_loc(minor)
    p_patch = c_null_ptr
    if (present(patch)) p_patch = c_loc(patch)
    res = rcp_version_c(p_major, p_minor, p_patch)
  end function rcp_version_opt

  ! rcp_dist_add_table with default-integer nclasses.
  function rcp_dist_add_table_int(d, nclasses, edges, volume_share, volume) result(res)
    implicit none
    type(c_ptr), value :: d
    integer, intent(in) :: nclasses
    real(c_double), intent(in) :: edges(*)
    real(c_double), intent(in) :: volume_share(*)
    real(c_double), value :: volume
    integer(c_int) :: res
    res = rcp_dist_add_table_c64(d, int(nclasses, c_int64_t), edges, volume_share, volume)
  end function rcp_dist_add_table_int

  ! rcp_dist_add_sample with optional weights.
  function rcp_dist_add_sample_c64(d, n, diameters, weights, volume) result(res)
    implicit none
    type(c_ptr), value :: d
    integer(c_int64_t), value :: n
    real(c_double), intent(in) :: diameters(*)
    real(c_double), intent(in), optional, target :: weights(*)
    real(c_double), value :: volume
    integer(c_int) :: res
    type(c_ptr) :: p_weights
    p_weights = c_null_ptr
    if (present(weights)) p_weights = c_loc(weights(1))
    res = rcp_dist_add_sample_c(d, n, diameters, p_weights, volume)
  end function rcp_dist_add_sample_c64

  ! rcp_dist_add_sample with default-integer n; optional weights.
  function rcp_dist_add_sample_int(d, n, diameters, weights, volume) result(res)
    implicit none
    type(c_ptr), value :: d
    integer, intent(in) :: n
    real(c_double), intent(in) :: diameters(*)
    real(c_double), intent(in), optional, target :: weights(*)
    real(c_double), value :: volume
    integer(c_int) :: res
    type(c_ptr) :: p_weights
    p_weights = c_null_ptr
    if (present(weights)) p_weights = c_loc(weights(1))
    res = rcp_dist_add_sample_c(d, int(n, c_int64_t), diameters, p_weights, volume)
  end function rcp_dist_add_sample_int

  ! rcp_component_rods with default-integer n.
  function rcp_component_rods_int(d, n, counts) result(res)
    implicit none
    type(c_ptr), value :: d
    integer, intent(in) :: n
    integer(c_int64_t), intent(inout) :: counts(*)
    integer(c_int) :: res
    res = rcp_component_rods_c64(d, int(n, c_int64_t), counts)
  end function rcp_component_rods_int

  ! rcp_rods with default-integer n.
  function rcp_rods_int(d, n, rods) result(res)
    implicit none
    type(c_ptr), value :: d
    integer, intent(in) :: n
    real(c_double), intent(inout) :: rods(*)
    integer(c_int) :: res
    res = rcp_rods_c64(d, int(n, c_int64_t), rods)
  end function rcp_rods_int

  ! rcp_pack with default-integer n.
  function rcp_pack_int(n, rods, f, phi) result(res)
    implicit none
    integer, intent(in) :: n
    real(c_double), intent(in) :: rods(*)
    real(c_double), value :: f
    real(c_double), intent(inout) :: phi
    integer(c_int) :: res
    res = rcp_pack_c64(int(n, c_int64_t), rods, f, phi)
  end function rcp_pack_int

  ! rcp_phi with default-integer n.
  function rcp_phi_int(d, n, phi) result(res)
    implicit none
    type(c_ptr), value :: d
    integer, intent(in) :: n
    real(c_double), intent(inout) :: phi
    integer(c_int) :: res
    res = rcp_phi_c64(d, int(n, c_int64_t), phi)
  end function rcp_phi_int

  ! rcp_pack_positions with default-integer n.
  function rcp_pack_positions_int(n, rods, f, left_ends, line_length, phi) result(res)
    implicit none
    integer, intent(in) :: n
    real(c_double), intent(in) :: rods(*)
    real(c_double), value :: f
    real(c_double), intent(inout) :: left_ends(*)
    real(c_double), intent(inout) :: line_length
    real(c_double), intent(inout) :: phi
    integer(c_int) :: res
    res = rcp_pack_positions_c64(int(n, c_int64_t), rods, f, left_ends, line_length, phi)
  end function rcp_pack_positions_int

  ! rcp_workspace_size with default-integer n.
  function rcp_workspace_size_int(n, lwork) result(res)
    implicit none
    integer, intent(in) :: n
    integer(c_int64_t), intent(inout) :: lwork
    integer(c_int) :: res
    res = rcp_workspace_size_c64(int(n, c_int64_t), lwork)
  end function rcp_workspace_size_int

  ! rcp_pack_ws with default-integer lwork, n.
  function rcp_pack_ws_int(n, rods, f, phi, work, lwork) result(res)
    implicit none
    integer, intent(in) :: n
    real(c_double), intent(in) :: rods(*)
    real(c_double), value :: f
    real(c_double), intent(inout) :: phi
    real(c_double), intent(inout) :: work(*)
    integer, intent(in) :: lwork
    integer(c_int) :: res
    res = rcp_pack_ws_c64(int(n, c_int64_t), rods, f, phi, work, int(lwork, c_int64_t))
  end function rcp_pack_ws_int

  ! rcp_phi_ws with default-integer lwork, n.
  function rcp_phi_ws_int(d, n, phi, work, lwork) result(res)
    implicit none
    type(c_ptr), value :: d
    integer, intent(in) :: n
    real(c_double), intent(inout) :: phi
    real(c_double), intent(inout) :: work(*)
    integer, intent(in) :: lwork
    integer(c_int) :: res
    res = rcp_phi_ws_c64(d, int(n, c_int64_t), phi, work, int(lwork, c_int64_t))
  end function rcp_phi_ws_int

  ! rcp_phi_converged with default-integer n_max.
  function rcp_phi_converged_int(d, tol, n_max, phi, err, n_used) result(res)
    implicit none
    type(c_ptr), value :: d
    real(c_double), value :: tol
    integer, intent(in) :: n_max
    real(c_double), intent(inout) :: phi
    real(c_double), intent(inout) :: err
    integer(c_int64_t), intent(inout) :: n_used
    integer(c_int) :: res
    res = rcp_phi_converged_c64(d, tol, int(n_max, c_int64_t), phi, err, n_used)
  end function rcp_phi_converged_int

  ! rcp_phi_converged_plan with optional n_start, n_first_error, n_cap.
  function rcp_phi_converged_plan_c64(d, n_max, n_start, n_first_error, n_cap) result(res)
    implicit none
    type(c_ptr), value :: d
    integer(c_int64_t), value :: n_max
    integer(c_int64_t), intent(inout), optional, target :: n_start
    integer(c_int64_t), intent(inout), optional, target :: n_first_error
    integer(c_int64_t), intent(inout), optional, target :: n_cap
    integer(c_int) :: res
    type(c_ptr) :: p_n_start
    type(c_ptr) :: p_n_first_error
    type(c_ptr) :: p_n_cap
    p_n_start = c_null_ptr
    if (present(n_start)) p_n_start = c_loc(n_start)
    p_n_first_error = c_null_ptr
    if (present(n_first_error)) p_n_first_error = c_loc(n_first_error)
    p_n_cap = c_null_ptr
    if (present(n_cap)) p_n_cap = c_loc(n_cap)
    res = rcp_phi_converged_plan_c(d, n_max, p_n_start, p_n_first_error, p_n_cap)
  end function rcp_phi_converged_plan_c64

  ! rcp_phi_converged_plan with default-integer n_max; optional n_start, n_first_error, n_cap.
  function rcp_phi_converged_plan_int(d, n_max, n_start, n_first_error, n_cap) result(res)
    implicit none
    type(c_ptr), value :: d
    integer, intent(in) :: n_max
    integer(c_int64_t), intent(inout), optional, target :: n_start
    integer(c_int64_t), intent(inout), optional, target :: n_first_error
    integer(c_int64_t), intent(inout), optional, target :: n_cap
    integer(c_int) :: res
    type(c_ptr) :: p_n_start
    type(c_ptr) :: p_n_first_error
    type(c_ptr) :: p_n_cap
    p_n_start = c_null_ptr
    if (present(n_start)) p_n_start = c_loc(n_start)
    p_n_first_error = c_null_ptr
    if (present(n_first_error)) p_n_first_error = c_loc(n_first_error)
    p_n_cap = c_null_ptr
    if (present(n_cap)) p_n_cap = c_loc(n_cap)
    res = rcp_phi_converged_plan_c(d, int(n_max, c_int64_t), p_n_start, p_n_first_error, p_n_cap)
  end function rcp_phi_converged_plan_int

  ! rcp_optimize_shares with optional sigma, lower, upper, evaluations, simplex_size.
  function rcp_optimize_shares_c64(k, d43, sigma, lower, upper, n, shares_out, phi_out, &
      evaluations, simplex_size) result(res)
    implicit none
    integer(c_int), value :: k
    real(c_double), intent(in) :: d43(*)
    real(c_double), intent(in), optional, target :: sigma(*)
    real(c_double), intent(in), optional, target :: lower(*)
    real(c_double), intent(in), optional, target :: upper(*)
    integer(c_int64_t), value :: n
    real(c_double), intent(inout) :: shares_out(*)
    real(c_double), intent(inout) :: phi_out
    integer(c_int64_t), intent(inout), optional, target :: evaluations
    real(c_double), intent(inout), optional, target :: simplex_size
    integer(c_int) :: res
    type(c_ptr) :: p_sigma
    type(c_ptr) :: p_lower
    type(c_ptr) :: p_upper
    type(c_ptr) :: p_evaluations
    type(c_ptr) :: p_simplex_size
    p_sigma = c_null_ptr
    if (present(sigma)) p_sigma = c_loc(sigma(1))
    p_lower = c_null_ptr
    if (present(lower)) p_lower = c_loc(lower(1))
    p_upper = c_null_ptr
    if (present(upper)) p_upper = c_loc(upper(1))
    p_evaluations = c_null_ptr
    if (present(evaluations)) p_evaluations = c_loc(evaluations)
    p_simplex_size = c_null_ptr
    if (present(simplex_size)) p_simplex_size = c_loc(simplex_size)
    res = rcp_optimize_shares_c(k, d43, p_sigma, p_lower, p_upper, n, shares_out, phi_out, &
        p_evaluations, p_simplex_size)
  end function rcp_optimize_shares_c64

  ! rcp_optimize_shares with default-integer n; optional sigma, lower, upper, evaluations, simplex_size.
  function rcp_optimize_shares_int(k, d43, sigma, lower, upper, n, shares_out, phi_out, &
      evaluations, simplex_size) result(res)
    implicit none
    integer(c_int), value :: k
    real(c_double), intent(in) :: d43(*)
    real(c_double), intent(in), optional, target :: sigma(*)
    real(c_double), intent(in), optional, target :: lower(*)
    real(c_double), intent(in), optional, target :: upper(*)
    integer, intent(in) :: n
    real(c_double), intent(inout) :: shares_out(*)
    real(c_double), intent(inout) :: phi_out
    integer(c_int64_t), intent(inout), optional, target :: evaluations
    real(c_double), intent(inout), optional, target :: simplex_size
    integer(c_int) :: res
    type(c_ptr) :: p_sigma
    type(c_ptr) :: p_lower
    type(c_ptr) :: p_upper
    type(c_ptr) :: p_evaluations
    type(c_ptr) :: p_simplex_size
    p_sigma = c_null_ptr
    if (present(sigma)) p_sigma = c_loc(sigma(1))
    p_lower = c_null_ptr
    if (present(lower)) p_lower = c_loc(lower(1))
    p_upper = c_null_ptr
    if (present(upper)) p_upper = c_loc(upper(1))
    p_evaluations = c_null_ptr
    if (present(evaluations)) p_evaluations = c_loc(evaluations)
    p_simplex_size = c_null_ptr
    if (present(simplex_size)) p_simplex_size = c_loc(simplex_size)
    res = rcp_optimize_shares_c(k, d43, p_sigma, p_lower, p_upper, int(n, c_int64_t), shares_out, &
        phi_out, p_evaluations, p_simplex_size)
  end function rcp_optimize_shares_int

  ! rcp_spheres with optional diameters, counts, warnings, n_min.
  function rcp_spheres_c64(d, n, diameters, counts, warnings, n_min) result(res)
    implicit none
    type(c_ptr), value :: d
    integer(c_int64_t), value :: n
    real(c_double), intent(inout), optional, target :: diameters(*)
    integer(c_int64_t), intent(inout), optional, target :: counts(*)
    integer(c_int64_t), intent(inout), optional, target :: warnings
    integer(c_int64_t), intent(inout), optional, target :: n_min
    integer(c_int) :: res
    type(c_ptr) :: p_diameters
    type(c_ptr) :: p_counts
    type(c_ptr) :: p_warnings
    type(c_ptr) :: p_n_min
    p_diameters = c_null_ptr
    if (present(diameters)) p_diameters = c_loc(diameters(1))
    p_counts = c_null_ptr
    if (present(counts)) p_counts = c_loc(counts(1))
    p_warnings = c_null_ptr
    if (present(warnings)) p_warnings = c_loc(warnings)
    p_n_min = c_null_ptr
    if (present(n_min)) p_n_min = c_loc(n_min)
    res = rcp_spheres_c(d, n, p_diameters, p_counts, p_warnings, p_n_min)
  end function rcp_spheres_c64

  ! rcp_spheres with default-integer n; optional diameters, counts, warnings, n_min.
  function rcp_spheres_int(d, n, diameters, counts, warnings, n_min) result(res)
    implicit none
    type(c_ptr), value :: d
    integer, intent(in) :: n
    real(c_double), intent(inout), optional, target :: diameters(*)
    integer(c_int64_t), intent(inout), optional, target :: counts(*)
    integer(c_int64_t), intent(inout), optional, target :: warnings
    integer(c_int64_t), intent(inout), optional, target :: n_min
    integer(c_int) :: res
    type(c_ptr) :: p_diameters
    type(c_ptr) :: p_counts
    type(c_ptr) :: p_warnings
    type(c_ptr) :: p_n_min
    p_diameters = c_null_ptr
    if (present(diameters)) p_diameters = c_loc(diameters(1))
    p_counts = c_null_ptr
    if (present(counts)) p_counts = c_loc(counts(1))
    p_warnings = c_null_ptr
    if (present(warnings)) p_warnings = c_loc(warnings)
    p_n_min = c_null_ptr
    if (present(n_min)) p_n_min = c_loc(n_min)
    res = rcp_spheres_c(d, int(n, c_int64_t), p_diameters, p_counts, p_warnings, p_n_min)
  end function rcp_spheres_int

  ! rcp_pack3d with optional o, positions, radii.
  function rcp_pack3d_opt(d, o, r, positions, radii) result(res)
    implicit none
    type(c_ptr), value :: d
    type(rcp_pack3d_options), intent(in), optional, target :: o
    type(rcp_pack3d_result), intent(inout) :: r
    real(c_double), intent(inout), optional, target :: positions(*)
    real(c_double), intent(inout), optional, target :: radii(*)
    integer(c_int) :: res
    type(c_ptr) :: p_o
    type(c_ptr) :: p_positions
    type(c_ptr) :: p_radii
    p_o = c_null_ptr
    if (present(o)) p_o = c_loc(o)
    p_positions = c_null_ptr
    if (present(positions)) p_positions = c_loc(positions(1))
    p_radii = c_null_ptr
    if (present(radii)) p_radii = c_loc(radii(1))
    res = rcp_pack3d_c(d, p_o, r, p_positions, p_radii)
  end function rcp_pack3d_opt

  ! rcp_pack3d_many with optional positions, radii.
  function rcp_pack3d_many_opt(d, o, k, threads, results, positions, radii) result(res)
    implicit none
    type(c_ptr), value :: d
    type(rcp_pack3d_options), intent(in) :: o
    integer(c_int), value :: k
    integer(c_int), value :: threads
    type(rcp_pack3d_result), intent(inout) :: results(*)
    real(c_double), intent(inout), optional, target :: positions(*)
    real(c_double), intent(inout), optional, target :: radii(*)
    integer(c_int) :: res
    type(c_ptr) :: p_positions
    type(c_ptr) :: p_radii
    p_positions = c_null_ptr
    if (present(positions)) p_positions = c_loc(positions(1))
    p_radii = c_null_ptr
    if (present(radii)) p_radii = c_loc(radii(1))
    res = rcp_pack3d_many_c(d, o, k, threads, results, p_positions, p_radii)
  end function rcp_pack3d_many_opt

  ! rcp_strerror as a Fortran string ('' for a NULL result).
  function rcp_strerror_f(status) result(str)
    implicit none
    integer(c_int), value :: status
    character(len=:), allocatable :: str
    type(c_ptr) :: p
    character(kind=c_char), pointer :: chars(:)
    integer(c_size_t) :: length, i
    p = rcp_strerror(status)
    if (.not. c_associated(p)) then
      str = ''
      return
    end if
    length = c_strlen(p)
    call c_f_pointer(p, chars, [length])
    allocate(character(len=length) :: str)
    do i = 1, length
      str(i:i) = chars(i)
    end do
  end function rcp_strerror_f

  ! rcp_psd_kind_name as a Fortran string ('' for a NULL result).
  function rcp_psd_kind_name_f(kind) result(str)
    implicit none
    integer(c_int), value :: kind
    character(len=:), allocatable :: str
    type(c_ptr) :: p
    character(kind=c_char), pointer :: chars(:)
    integer(c_size_t) :: length, i
    p = rcp_psd_kind_name(kind)
    if (.not. c_associated(p)) then
      str = ''
      return
    end if
    length = c_strlen(p)
    call c_f_pointer(p, chars, [length])
    allocate(character(len=length) :: str)
    do i = 1, length
      str(i:i) = chars(i)
    end do
  end function rcp_psd_kind_name_f

  ! rcp_unit_name as a Fortran string ('' for a NULL result).
  function rcp_unit_name_f(unit) result(str)
    implicit none
    integer(c_int), value :: unit
    character(len=:), allocatable :: str
    type(c_ptr) :: p
    character(kind=c_char), pointer :: chars(:)
    integer(c_size_t) :: length, i
    p = rcp_unit_name(unit)
    if (.not. c_associated(p)) then
      str = ''
      return
    end if
    length = c_strlen(p)
    call c_f_pointer(p, chars, [length])
    allocate(character(len=length) :: str)
    do i = 1, length
      str(i:i) = chars(i)
    end do
  end function rcp_unit_name_f

end module rcpack
