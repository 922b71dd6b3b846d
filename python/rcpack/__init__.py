# SPDX-License-Identifier: MIT
"""rcpack: the random close packing fraction of polydisperse hard spheres.

A Python interface (ctypes, numpy) to librcpack, the C library that computes
the rod-packing (RP) estimate of Farr & Groot (2009), as applied to lognormal
distributions and their mixtures by Farr (2013). The definition is
docs/algorithm.md of the rcpack sources; the C contract of every call is in
include/rcpack.h.

    >>> import rcpack
    >>> d = rcpack.Distribution().add_lognormal(1.0, 0.3, 0.5).add_mono(2.0, 0.5)
    >>> round(d.phi(16000), 6)                      # phi_RP at N = 16000 rods
    0.702365
    >>> phi, err, n = d.phi_converged(1e-6)         # the N -> infinity limit

    >>> m = rcpack.read_psd("powder.csv")           # a laser-diffraction export
    >>> rcpack.kd_viscosity(0.55, m.phi_converged()[0])
    >>> rcpack.psd_columns("samples.csv")           # a file with several samples
    [3, 4]
    >>> b = rcpack.read_psd("samples.csv", column="Sample B (%)")  # or column=4

    >>> p = rcpack.Distribution().add_lognormal(1.0, 0.3).pack3d(2000)  # 3-D spheres
    >>> p.phi, p.jammed, p.positions.shape                # (2000, 3)

Every refused call raises rcpack.Error (a ValueError) with the library's
status code (.status, negative) and message, and changes nothing.
The library is found through the environment variable RCPACK_LIBRARY (a
path to librcpack.so) when set, else next to this package once installed
(cmake --install), else by the system's loader.
"""
import ctypes
import ctypes.util
import os

import numpy as np

__all__ = ["Distribution", "Error", "NotConverged", "PsdInfo", "PsdOptions", "Packing3D", "Spheres",
           "Pack3dProgress", "Pack3dOptions", "Pack3dResult", "pack", "pack_positions",
           "optimize_shares", "kd_viscosity", "read_psd", "psd_columns", "psd_text_columns", "phi_lognormal_fit",
           "strerror", "version", "GAP_FRACTION", "MAX_RODS", "N_AUTO", "FORMATS", "UNITS", "DECIMAL_MARKS"]


def _load():
    path = os.environ.get("RCPACK_LIBRARY")
    if path:
        return ctypes.CDLL(path)
    here = os.path.dirname(os.path.abspath(__file__))
    try:
        from . import _install  # written by cmake --install
        if os.path.exists(_install.LIBRARY):
            return ctypes.CDLL(_install.LIBRARY)
    except ImportError:
        pass
    for name in ("librcpack.so.0", "librcpack.so"):
        if os.path.exists(os.path.join(here, name)):
            return ctypes.CDLL(os.path.join(here, name))
    found = ctypes.util.find_library("rcpack")
    try:
        return ctypes.CDLL(found or "librcpack.so.0")
    except OSError as e:
        raise ImportError("rcpack: librcpack not found (set RCPACK_LIBRARY to the path of librcpack.so): %s"
                          % e) from None


_lib = _load()

# ---- Constants (include/rcpack.h, section 1) ----------------------------------
GAP_FRACTION = 0.7654   #: f of the RP packing
MAX_RODS = 1 << 40      #: largest number of rods any call accepts
N_AUTO = 0              #: n_max for phi_converged: the library chooses the cap
SUCCESS, ENOTCONV, EN_RANGE, ECANCELLED = 0, -12, -3, -21
#: The formats of a size-distribution file (RCP_PSD_*), by name.
FORMATS = {"auto": 0, "classes": 1, "lower-edges": 2, "upper-edges": 3, "undersize": 4, "oversize": 5, "sample": 6}
#: The units of size (RCP_UNIT_*), by name ("phi": the phi scale, -log2(D / 1 mm)).
UNITS = {None: 0, "none": 0, "nm": 1, "um": 2, "mm": 3, "phi": 4}
#: The decimal marks the reader can be told (None: decided by the text).
DECIMAL_MARKS = {None: 0, ".": ord("."), ",": ord(",")}
#: The text encodings the reader reports (RCP_TEXT_*).
ENCODINGS = {0: "utf-8", 1: "utf-16le", 2: "utf-16be"}
PSD_MESSAGE_SIZE, PSD_NAME_SIZE = 256, 64        # RCPACK_PSD_MESSAGE_SIZE, RCPACK_PSD_NAME_SIZE
PSD_INFO_SIZE_V1, PSD_INFO_SIZE_V2, PSD_INFO_SIZE_V3 = 328, 424, 472  # RCPACK_PSD_INFO_SIZE_V1, _V2, _V3
PSD_OPTIONS_SIZE_V1 = 32                         # RCPACK_PSD_OPTIONS_SIZE_V1
#: The options a refused file names (rcp_psd_info.decide_by: RCP_PSD_DECIDE_*).
PSD_DECIDE_NONE, PSD_DECIDE_FORMAT, PSD_DECIDE_UNIT, PSD_DECIDE_COLUMN, PSD_DECIDE_DECIMAL = 0, 1, 2, 3, 4

_c_int, _c_i64, _c_dbl, _c_p = ctypes.c_int, ctypes.c_int64, ctypes.c_double, ctypes.c_void_p
_P_dbl, _P_i64, _P_int = ctypes.POINTER(_c_dbl), ctypes.POINTER(_c_i64), ctypes.POINTER(_c_int)


class PsdInfo(ctypes.Structure):
    """What the size-distribution reader found (the C struct rcp_psd_info,
    version 3): the fields as in include/rcpack.h (value_name and message
    bytes, message in the C API's words), and format, unit_name,
    column_name, decimal, thousands and encoding_name as Python strings."""
    _fields_ = [("struct_size", _c_i64), ("kind", _c_int), ("unit", _c_int), ("rows", _c_i64), ("line", _c_i64),
                ("column", _c_int), ("reserved", _c_int), ("size_min", _c_dbl), ("size_max", _c_dbl),
                ("value_sum", _c_dbl), ("full_scale", _c_dbl), ("message", ctypes.c_char * PSD_MESSAGE_SIZE),
                # version 2
                ("lines_after", _c_i64), ("value_column", _c_int), ("value_columns", _c_int),
                ("horizontal", _c_int), ("encoding", _c_int), ("decimal_mark", _c_int), ("thousands_mark", _c_int),
                ("value_name", ctypes.c_char * PSD_NAME_SIZE),
                # version 3: the option that would decide a refusal
                ("decide_by", _c_int), ("message_base", _c_int), ("decide_values", _c_int * 8),
                ("n_decide_values", _c_int), ("reserved2", _c_int)]

    @property
    def column_name(self):
        """The value column's header as written ('' where it had none): what
        read_psd's column= takes to choose it again."""
        return self.value_name.decode(errors="replace")

    @property
    def decimal(self):
        """'.' or ',': how the numbers' fractions were written (None: none had one)."""
        return chr(self.decimal_mark) if self.decimal_mark else None

    @property
    def thousands(self):
        """',' or '.': the thousands separator met, else None."""
        return chr(self.thousands_mark) if self.thousands_mark else None

    @property
    def encoding_name(self):
        """The text encoding read: 'utf-8' (or a single-byte code page), 'utf-16le', 'utf-16be'."""
        return ENCODINGS.get(self.encoding, str(self.encoding))

    @property
    def format(self):
        """The kind of table read: 'classes', 'undersize', ... (see FORMATS)."""
        return _lib.rcp_psd_kind_name(self.kind).decode()

    @property
    def unit_name(self):
        """The unit of the sizes: 'nm', 'um', 'mm', or 'none' (taken as they are)."""
        return _lib.rcp_unit_name(self.unit).decode()

    def __repr__(self):
        chosen = ""  # the value column, where one of several was read
        if self.value_columns > 1 and self.value_column > 0:
            chosen = ", column=%d, column_name=%r" % (self.value_column, self.column_name)
        return ("PsdInfo(format=%r, rows=%d, unit=%r, size_min=%g, size_max=%g, value_sum=%g, full_scale=%g%s)"
                % (self.format, self.rows, self.unit_name, self.size_min, self.size_max, self.value_sum,
                   self.full_scale, chosen))


class PsdOptions(ctypes.Structure):
    """Options of the size-distribution reader (the C struct rcp_psd_options)."""
    _fields_ = [("struct_size", _c_i64), ("format", _c_int), ("unit", _c_int), ("column", _c_int),
                ("decimal_mark", _c_int), ("column_name", ctypes.c_char_p)]


# The mirrors must have the header's sizes (a field added to one and not the
# other would shift everything after it).
if ctypes.sizeof(PsdInfo) != PSD_INFO_SIZE_V3 or PsdInfo.lines_after.offset != PSD_INFO_SIZE_V1 \
        or PsdInfo.decide_by.offset != PSD_INFO_SIZE_V2 or ctypes.sizeof(PsdOptions) != PSD_OPTIONS_SIZE_V1:
    raise ImportError("rcpack: the ctypes mirrors of rcp_psd_info (%d bytes) and rcp_psd_options (%d) do not have "
                      "the header's sizes (%d, %d)" % (ctypes.sizeof(PsdInfo), ctypes.sizeof(PsdOptions),
                                                       PSD_INFO_SIZE_V3, PSD_OPTIONS_SIZE_V1))
_P_info, _P_opt = ctypes.POINTER(PsdInfo), ctypes.POINTER(PsdOptions)

# ---- 3-D packing (include/rcpack.h, section 7) --------------------------------
PACK3D_SPHERES_DEFAULT = 2000                     # RCPACK_PACK3D_SPHERES_DEFAULT
PACK3D_OPTIONS_SIZE_V1, PACK3D_RESULT_SIZE_V1 = 104, 128  # RCPACK_PACK3D_OPTIONS_SIZE_V1, _RESULT_SIZE_V1
#: Why a packing stopped (rcp_pack3d_result.stop, RCP_PACK3D_*), by code.
PACK3D_STOPS = {0: "jammed", 1: "collision-cap", 2: "wall-cap", 4: "time-cap"}
#: The warnings of a packing or of spheres() (RCPACK_PACK3D_WARN_*), by bit.
PACK3D_WARNINGS = {1: "few-spheres", 2: "finite-size", 4: "ordered", 8: "not-jammed"}


class Pack3dProgress(ctypes.Structure):
    """What a progress callback of pack3d sees (the C struct
    rcp_pack3d_progress), after every pressure window (about N collisions)
    of each packing: packing (its index in the call, from 0), phase (0: the
    growth to phi_init, 1: the protocol), seed, collisions (of the phase),
    phi, reduced_pressure (of the last window), seconds (wall time of the
    packing). Valid only during the call."""
    _fields_ = [("struct_size", _c_i64), ("packing", _c_int), ("phase", _c_int), ("seed", ctypes.c_uint64),
                ("collisions", _c_i64), ("phi", _c_dbl), ("reduced_pressure", _c_dbl), ("seconds", _c_dbl)]


_PROGRESS = ctypes.CFUNCTYPE(_c_int, _c_p, ctypes.POINTER(Pack3dProgress))


class Pack3dOptions(ctypes.Structure):
    """The protocol of a 3-D packing (the C struct rcp_pack3d_options):
    Distribution.pack3d fills it from the library's defaults and its
    keywords."""
    _fields_ = [("struct_size", _c_i64), ("spheres", _c_i64), ("seed", ctypes.c_uint64), ("phi_init", _c_dbl),
                ("growth_rate", _c_dbl), ("pressure_max", _c_dbl), ("max_collisions", _c_i64), ("max_time", _c_dbl),
                ("max_wall_seconds", _c_dbl), ("renorm_interval", _c_dbl), ("skin", _c_dbl),
                ("progress", _PROGRESS), ("user", _c_p)]


class Pack3dResult(ctypes.Structure):
    """One packing as the library reports it (the C struct rcp_pack3d_result);
    Packing3D carries the same fields as Python values."""
    _fields_ = [("struct_size", _c_i64), ("seed", ctypes.c_uint64), ("phi", _c_dbl), ("box", _c_dbl),
                ("reduced_pressure", _c_dbl), ("stop", _c_int), ("jammed", _c_int), ("collisions", _c_i64),
                ("collisions_init", _c_i64), ("time", _c_dbl), ("seconds", _c_dbl), ("contacts", _c_dbl),
                ("rattlers", _c_i64), ("q6", _c_dbl), ("max_overlap", _c_dbl), ("warnings", _c_i64),
                ("bytes", _c_i64)]


if ctypes.sizeof(Pack3dOptions) != PACK3D_OPTIONS_SIZE_V1 or ctypes.sizeof(Pack3dResult) != PACK3D_RESULT_SIZE_V1:
    raise ImportError("rcpack: the ctypes mirrors of rcp_pack3d_options (%d bytes) and rcp_pack3d_result (%d) do "
                      "not have the header's sizes (%d, %d)" % (ctypes.sizeof(Pack3dOptions),
                                                               ctypes.sizeof(Pack3dResult),
                                                               PACK3D_OPTIONS_SIZE_V1, PACK3D_RESULT_SIZE_V1))
_P_opt3, _P_res3 = ctypes.POINTER(Pack3dOptions), ctypes.POINTER(Pack3dResult)


_SIGNATURES = {
    "rcp_dist_create": (_c_int, [ctypes.POINTER(_c_p)]),
    "rcp_dist_destroy": (None, [_c_p]),
    "rcp_dist_add_lognormal": (_c_int, [_c_p, _c_dbl, _c_dbl, _c_dbl]),
    "rcp_dist_add_mono": (_c_int, [_c_p, _c_dbl, _c_dbl]),
    "rcp_dist_add_table": (_c_int, [_c_p, _c_i64, _P_dbl, _P_dbl, _c_dbl]),
    "rcp_dist_add_sample": (_c_int, [_c_p, _c_i64, _P_dbl, _P_dbl, _c_dbl]),
    "rcp_dist_add_power_law": (_c_int, [_c_p, _c_dbl, _c_dbl, _c_dbl, _c_dbl]),
    "rcp_dist_add_rosin_rammler": (_c_int, [_c_p, _c_dbl, _c_dbl, _c_dbl]),
    "rcp_dist_add_gaussian": (_c_int, [_c_p, _c_dbl, _c_dbl, _c_dbl]),
    "rcp_component_rods": (_c_int, [_c_p, _c_i64, _P_i64]),
    "rcp_dist_add_psd": (_c_int, [_c_p, ctypes.c_char_p, _c_i64, _c_int, _c_int, _c_dbl, ctypes.POINTER(PsdInfo)]),
    "rcp_dist_add_psd_file": (_c_int, [_c_p, ctypes.c_char_p, _c_int, _c_int, _c_dbl, ctypes.POINTER(PsdInfo)]),
    "rcp_dist_add_psd_opt": (_c_int, [_c_p, ctypes.c_char_p, _c_i64, _P_opt, _c_dbl, _P_info]),
    "rcp_dist_add_psd_file_opt": (_c_int, [_c_p, ctypes.c_char_p, _P_opt, _c_dbl, _P_info]),
    "rcp_psd_columns": (_c_int, [ctypes.c_char_p, _c_i64, _P_opt, _P_int, _c_int, _P_int, _P_info]),
    "rcp_psd_file_columns": (_c_int, [ctypes.c_char_p, _P_opt, _P_int, _c_int, _P_int, _P_info]),
    "rcp_psd_kind_name": (ctypes.c_char_p, [_c_int]),
    "rcp_unit_name": (ctypes.c_char_p, [_c_int]),
    "rcp_rods": (_c_int, [_c_p, _c_i64, _P_dbl]),
    "rcp_pack": (_c_int, [_c_i64, _P_dbl, _c_dbl, _P_dbl]),
    "rcp_phi": (_c_int, [_c_p, _c_i64, _P_dbl]),
    "rcp_pack_positions": (_c_int, [_c_i64, _P_dbl, _c_dbl, _P_dbl, _P_dbl, _P_dbl]),
    "rcp_phi_converged": (_c_int, [_c_p, _c_dbl, _c_i64, _P_dbl, _P_dbl, _P_i64]),
    "rcp_phi_converged_plan": (_c_int, [_c_p, _c_i64, _P_i64, _P_i64, _P_i64]),
    "rcp_phi_lognormal_fit": (_c_dbl, [_c_dbl]),
    "rcp_optimize_shares": (_c_int, [_c_int, _P_dbl, _P_dbl, _P_dbl, _P_dbl, _c_i64, _P_dbl, _P_dbl, _P_i64, _P_dbl]),
    "rcp_kd_viscosity": (_c_int, [_c_dbl, _c_dbl, _c_dbl, _P_dbl]),
    "rcp_strerror": (ctypes.c_char_p, [_c_int]),
    "rcp_version": (_c_int, [_P_int, _P_int, _P_int]),
    "rcp_pack3d_defaults": (_c_int, [_P_opt3]),
    "rcp_spheres": (_c_int, [_c_p, _c_i64, _P_dbl, _P_i64, _P_i64, _P_i64]),
    "rcp_pack3d": (_c_int, [_c_p, _P_opt3, _P_res3, _P_dbl, _P_dbl]),
    "rcp_pack3d_many": (_c_int, [_c_p, _P_opt3, _c_int, _c_int, _P_res3, _P_dbl, _P_dbl]),
}
for _name, (_res, _args) in _SIGNATURES.items():
    _f = getattr(_lib, _name)
    _f.restype, _f.argtypes = _res, _args


class Error(ValueError):
    """A call the library refused: .status (negative, an RCP_E* code of
    include/rcpack.h), .function and the library's message. Nothing was
    changed by the call. A refused size-distribution file also gives .info,
    the reader's PsdInfo (line, column; value_columns where several columns
    could hold the values and none was chosen, the message naming them);
    where an argument would decide what the file does not, the message ends
    with it as read_psd takes it: '... Say so with format="lower-edges" or
    format="upper-edges"' (info.message keeps the C API's words)."""

    def __init__(self, function, status, message=None, info=None):
        self.function, self.status, self.info = function, status, info
        self.message = message or strerror(status)
        super().__init__("%s: %s (status %d)" % (function, self.message, status))


class NotConverged(Error):
    """phi_converged did not reach its tolerance within n_max rods. The best
    estimate is still there: .phi, .err (inf without an error bar), .n_used."""

    def __init__(self, phi, err, n_used, tol, n_max):
        self.phi, self.err, self.n_used = phi, err, n_used
        super().__init__("rcp_phi_converged", ENOTCONV,
                         "tolerance %g not reached with N up to %d (error estimate %.2g; best estimate %.8f)"
                         % (tol, n_max, err, phi))


def _check(function, status):
    if status != SUCCESS:
        raise Error(function, status)


def _doubles(name, values, n=None):
    """A C-contiguous float64 copy of an array-like (checked: 1-D, length n)."""
    a = np.ascontiguousarray(np.asarray(values, dtype=np.float64))
    if a.ndim != 1:
        raise ValueError("%s: expected a 1-D array of numbers, got shape %s" % (name, a.shape))
    if n is not None and a.size != n:
        raise ValueError("%s: expected %d values, got %d" % (name, n, a.size))
    return a


def _ptr(a, ctype=_c_dbl):
    return a.ctypes.data_as(ctypes.POINTER(ctype)) if a is not None else None


def _n(name, n, what="rods"):
    if isinstance(n, float) and n.is_integer():
        n = int(n)
    if not isinstance(n, (int, np.integer)) or isinstance(n, bool):
        raise TypeError("%s: the number of %s must be an integer, got %r" % (name, what, n))
    return int(n)


class Distribution:
    """A size distribution: a mixture of components (rcp_dist). The add_*
    methods return the distribution, so that calls chain; each component's
    `volume` (>= 0) weights it against the others (only ratios matter)."""

    def __init__(self):
        h = _c_p()
        _check("rcp_dist_create", _lib.rcp_dist_create(ctypes.byref(h)))
        self._h = h
        self._components = 0
        self.psd_info = []  #: a PsdInfo for each size-distribution file added, in order

    def __del__(self, _destroy=_lib.rcp_dist_destroy):  # bound now: module globals may be gone at exit
        h, self._h = getattr(self, "_h", None), None
        if h:
            _destroy(h)

    def __len__(self):
        """The number of components added."""
        return self._components

    def _add(self, function, status):
        _check(function, status)
        self._components += 1
        return self

    def add_lognormal(self, d43, sigma, volume=1.0):
        """A lognormal component: volume-weighted mean diameter d43 > 0,
        log-width sigma >= 0 (sigma^2 = ln(d43/d32); 0: monodisperse)."""
        return self._add("rcp_dist_add_lognormal", _lib.rcp_dist_add_lognormal(self._h, d43, sigma, volume))

    def add_mono(self, d, volume=1.0):
        """A monodisperse component of diameter d > 0."""
        return self._add("rcp_dist_add_mono", _lib.rcp_dist_add_mono(self._h, d, volume))

    def add_table(self, edges, volume_share, volume=1.0):
        """Measured size classes [edges[k], edges[k+1]] (len(edges) =
        len(volume_share) + 1, increasing) with volume fractions summing to 1
        within 0.5%; inside a class the volume is uniform in ln D."""
        s = _doubles("volume_share", volume_share)
        e = _doubles("edges", edges, s.size + 1)
        return self._add("rcp_dist_add_table",
                         _lib.rcp_dist_add_table(self._h, s.size, _ptr(e), _ptr(s), volume))

    def add_sample(self, diameters, weights=None, volume=1.0):
        """A set of particle diameters, with number weights (None: one
        particle each)."""
        d = _doubles("diameters", diameters)
        w = None if weights is None else _doubles("weights", weights, d.size)
        return self._add("rcp_dist_add_sample",
                         _lib.rcp_dist_add_sample(self._h, d.size, _ptr(d), _ptr(w), volume))

    def add_power_law(self, dmin, dmax, q, volume=1.0):
        """A power law by volume: (D^q - dmin^q)/(dmax^q - dmin^q) passes D."""
        return self._add("rcp_dist_add_power_law", _lib.rcp_dist_add_power_law(self._h, dmin, dmax, q, volume))

    def add_rosin_rammler(self, d63, uniformity, volume=1.0):
        """Rosin-Rammler by volume: 1 - exp(-(D/d63)^uniformity) passes D."""
        return self._add("rcp_dist_add_rosin_rammler",
                         _lib.rcp_dist_add_rosin_rammler(self._h, d63, uniformity, volume))

    def add_gaussian(self, mean, sd, volume=1.0):
        """A Gaussian by number truncated at 0 (mean, sd of the parent normal)."""
        return self._add("rcp_dist_add_gaussian", _lib.rcp_dist_add_gaussian(self._h, mean, sd, volume))

    def _add_psd(self, function, call):
        info = _psd_call(function, call)
        self.psd_info.append(info)
        return self._add(function, SUCCESS)

    def add_psd_file(self, path, volume=1.0, format="auto", unit=None, column=None, decimal=None):
        """A measured size distribution from the file at path (the export of a
        laser-diffraction, sieve or image-analysis program), read by the
        library's reader; format and unit decide what the file does not (see
        FORMATS, UNITS). column chooses the value column of a file with
        several samples: its number (1-based, as psd_columns lists them) or
        its header as written (str or bytes, e.g. "Sample B (%)"); without
        it such a file is refused, the error naming the candidates. decimal
        ('.' or ',') says how the numbers' fractions are written (None: the
        text decides). What was read: self.psd_info[-1]."""
        opt = _options(format, unit, column, decimal)
        p = os.fsencode(path)
        return self._add_psd("rcp_dist_add_psd_file_opt",
                             lambda info: _lib.rcp_dist_add_psd_file_opt(self._h, p, ctypes.byref(opt), volume, info))

    def add_psd_text(self, text, volume=1.0, format="auto", unit=None, column=None, decimal=None):
        """As add_psd_file, for the file's text (str or bytes) in memory."""
        opt = _options(format, unit, column, decimal)
        b = text.encode() if isinstance(text, str) else bytes(text)
        return self._add_psd("rcp_dist_add_psd_opt",
                             lambda info: _lib.rcp_dist_add_psd_opt(self._h, b, len(b), ctypes.byref(opt), volume,
                                                                    info))

    def phi(self, n):
        """phi_RP with n rods (f = GAP_FRACTION), as the paper reports it.
        Biased at finite n: phi_converged gives the limit."""
        out = _c_dbl()
        _check("rcp_phi", _lib.rcp_phi(self._h, _n("phi", n), ctypes.byref(out)))
        return out.value

    def phi_converged(self, tol=1e-4, n_max=None):
        """The N -> infinity limit of phi_RP to an absolute error tol: returns
        (phi, err, n_used). n_max: the largest N allowed (None: the library
        chooses, N_AUTO). Raises NotConverged (with the best estimate) if tol
        is not reached."""
        nm = N_AUTO if n_max is None else _n("phi_converged", n_max)
        p, e, nu = _c_dbl(), _c_dbl(), _c_i64()
        s = _lib.rcp_phi_converged(self._h, tol, nm, ctypes.byref(p), ctypes.byref(e), ctypes.byref(nu))
        if s == ENOTCONV:
            cap = _c_i64()
            _lib.rcp_phi_converged_plan(self._h, nm, None, None, ctypes.byref(cap))
            raise NotConverged(p.value, e.value, nu.value, tol, cap.value)
        _check("rcp_phi_converged", s)
        return p.value, e.value, nu.value

    def rods(self, n):
        """The n rods of Eq. 24, longest first: a float64 array of shape (n,)."""
        n = _n("rods", n)
        if not 1 <= n <= MAX_RODS:
            raise Error("rcp_rods", -3)
        out = np.empty(n, dtype=np.float64)
        _check("rcp_rods", _lib.rcp_rods(self._h, n, _ptr(out)))
        return out

    def spheres(self, n):
        """The n sphere diameters a 3-D packing of this distribution uses
        (rcp_spheres: deterministic number quantiles of each component, the
        component counts by largest remainders): a Spheres with diameters,
        counts, warnings and n_min. An n below n_min raises Error
        (RCP_EN_RANGE) with the error's n_min set."""
        n = _n("spheres", n, "spheres")
        if n >= 2**31:  # refused by the library too; not allocated here
            raise Error("rcp_spheres", EN_RANGE, "n = %d: expected 2 <= n < 2**31" % n)
        diameters = np.empty(max(n, 1), dtype=np.float64)
        counts = np.zeros(max(self._components, 1), dtype=np.int64)
        bits, n_min = _c_i64(0), _c_i64(-1)
        s = _lib.rcp_spheres(self._h, n, _ptr(diameters), _ptr(counts, _c_i64), ctypes.byref(bits),
                             ctypes.byref(n_min))
        if s == EN_RANGE and n_min.value > n:
            e = Error("rcp_spheres", s, "%d spheres are too few for this distribution: it needs at least %d"
                      % (n, n_min.value))
            e.n_min = n_min.value
            raise e
        _check("rcp_spheres", s)
        return Spheres(diameters[:n], counts[: self._components], bits.value, n_min.value)

    def pack3d(self, spheres=PACK3D_SPHERES_DEFAULT, packings=None, seed=1, phi_init=None, growth_rate=None,
               threads=1, positions=True, progress=None, pressure_max=None, max_collisions=None, max_time=None,
               max_wall_seconds=None, renorm_interval=None, skin=None):
        """Packs spheres spheres of this distribution (Distribution.spheres)
        in 3-D by the Lubachevsky-Stillinger / Kansal-Torquato-Stillinger
        method in a periodic cube (rcp_pack3d; the protocol is that of
        docs/pack3d.md): returns a Packing3D.

        packings=None gives one packing (seed), its positions of shape
        (N, 3) and its fields scalars; packings=K (an int >= 1) gives K
        packings of seeds seed, seed + 1, ..., run on up to threads threads,
        positions of shape (K, N, 3), each field an array of K; packing k
        is the same bytes as packings=None with seed + k. positions=False
        leaves the positions out (None). The keywords phi_init,
        growth_rate, pressure_max, max_collisions, max_time,
        max_wall_seconds, renorm_interval and skin set the fields of
        rcp_pack3d_options (None: the library's default). A run stopped by
        a cap is returned, its stop saying so and jammed False.

        progress: None, or a callable taking a Pack3dProgress, called after
        every pressure window of each packing (from the packing's thread,
        concurrently when several run); a true result stops every packing
        and pack3d raises Error with status RCP_ECANCELLED (-21); an
        exception it raises stops them too and is raised by pack3d."""
        settings = {"phi_init": phi_init, "growth_rate": growth_rate, "pressure_max": pressure_max,
                    "max_collisions": max_collisions, "max_time": max_time, "max_wall_seconds": max_wall_seconds,
                    "renorm_interval": renorm_interval, "skin": skin}
        o = _pack3d_options(spheres, seed, settings)
        errors = []
        if progress is not None:
            if not callable(progress):
                raise TypeError("pack3d: progress must be callable or None, got %r" % (progress,))
            o.progress = _progress_callback(progress, errors)  # kept alive by o during the call
        n = o.spheres
        if packings is None:
            k, function = 1, "rcp_pack3d"
        else:
            k, function = _n("pack3d", packings, "packings"), "rcp_pack3d_many"
            threads = _n("pack3d", threads, "threads")
            if not -2**31 <= k < 2**31 or not -2**31 <= threads < 2**31:  # a C int; the library checks >= 1
                raise Error(function, -2, "packings = %d, threads = %d: expected 1 to 2**31 - 1" % (k, threads))
        if n >= 2**31:  # refused by the library too (rcp_spheres); not allocated here
            raise Error(function, EN_RANGE, "spheres = %d: expected 2 <= spheres < 2**31" % n)
        rows, cols = max(k, 1), max(n, 1)  # what a refused call is given (k < 1 or n < 2: refused)
        pos = np.empty((rows, cols, 3), dtype=np.float64) if positions else None
        radii = np.empty((rows, cols), dtype=np.float64)
        results = (Pack3dResult * rows)()
        for r in results:
            r.struct_size = ctypes.sizeof(Pack3dResult)
        if packings is None:
            s = _lib.rcp_pack3d(self._h, ctypes.byref(o), results, _ptr(pos), _ptr(radii))
        else:
            s = _lib.rcp_pack3d_many(self._h, ctypes.byref(o), k, threads, results, _ptr(pos), _ptr(radii))
        if errors:
            raise errors[0]
        _check(function, s)
        if packings is None:
            return Packing3D(list(results), None if pos is None else pos[0], radii[0], True)
        return Packing3D(list(results), pos, radii, False)

    def component_rods(self, n):
        """The rods each component expects among n (n times its share of
        surface, rounded): an int64 array, one per component in order."""
        out = np.zeros(max(self._components, 1), dtype=np.int64)
        _check("rcp_component_rods", _lib.rcp_component_rods(self._h, _n("component_rods", n), _ptr(out, _c_i64)))
        return out[: self._components]


def _warning_names(bits):
    """The names of the RCPACK_PACK3D_WARN_* bits set in bits, in bit order
    (an unknown bit as "bit <value>")."""
    names = [PACK3D_WARNINGS[b] for b in sorted(PACK3D_WARNINGS) if bits & b]
    rest = bits & ~sum(PACK3D_WARNINGS)
    return names + ["bit %d" % (1 << i) for i in range(63) if rest >> i & 1]


class Spheres:
    """The spheres a 3-D packing of a distribution uses (Distribution.spheres):
    diameters (float64, shape (n,), component by component in the order
    added, each component's largest first), counts (int64, one per
    component in the order added), warnings (names: "few-spheres",
    "finite-size"; warning_bits the RCPACK_PACK3D_WARN_* bits) and n_min
    (an n from which on the distribution can be packed: the least, or a
    little above it)."""

    def __init__(self, diameters, counts, bits, n_min):
        self.diameters, self.counts, self.warning_bits, self.n_min = diameters, counts, bits, n_min
        self.warnings = _warning_names(bits)

    def __repr__(self):
        return "Spheres(n=%d, counts=%s, n_min=%d, warnings=%r)" % (self.diameters.size, list(self.counts),
                                                                   self.n_min, self.warnings)


class Packing3D:
    """One or several 3-D packings (Distribution.pack3d).

    One packing (packings=None): phi, box (the side L of the periodic cube,
    in the units of the diameters), seed, reduced_pressure (PV/NkT of the
    last window), stop ("jammed", "collision-cap", "wall-cap" or "time-cap";
    stop_code the RCP_PACK3D_* value), jammed (bool: stop == "jammed"),
    collisions (of the protocol), collisions_init (of the growth to
    phi_init), time, seconds (wall time), contacts (mean contact number of
    the non-rattlers), rattlers, q6, max_overlap, warnings (names:
    "few-spheres", "finite-size", "ordered", "not-jammed"; warning_bits the
    bits), bytes; positions, float64 of shape (N, 3), each sphere's centre
    in [0, box) (None with positions=False), and radii, float64 of shape
    (N,), in the order of Distribution.spheres.

    K packings (packings=K, even 1): each field a numpy array of shape (K,)
    (stop and warnings lists of K), positions of shape (K, N, 3), radii of
    shape (K, N); len() is K and [k] gives packing k as one packing."""

    _NUMBERS = (("seed", np.uint64), ("phi", np.float64), ("box", np.float64), ("reduced_pressure", np.float64),
                ("stop_code", np.int64), ("jammed", bool), ("collisions", np.int64),
                ("collisions_init", np.int64), ("time", np.float64), ("seconds", np.float64),
                ("contacts", np.float64), ("rattlers", np.int64), ("q6", np.float64), ("max_overlap", np.float64),
                ("warning_bits", np.int64), ("bytes", np.int64))

    def __init__(self, results, positions, radii, single):
        self._single = single
        values = [{"seed": r.seed, "phi": r.phi, "box": r.box, "reduced_pressure": r.reduced_pressure,
                   "stop_code": r.stop, "jammed": bool(r.jammed), "collisions": r.collisions,
                   "collisions_init": r.collisions_init, "time": r.time, "seconds": r.seconds,
                   "contacts": r.contacts, "rattlers": r.rattlers, "q6": r.q6, "max_overlap": r.max_overlap,
                   "warning_bits": r.warnings, "bytes": r.bytes} for r in results]
        if single:
            for k, v in values[0].items():
                setattr(self, k, v)
            self.stop = PACK3D_STOPS.get(self.stop_code, "stop %d" % self.stop_code)
            self.warnings = _warning_names(self.warning_bits)
        else:
            for k, dtype in self._NUMBERS:
                setattr(self, k, np.array([v[k] for v in values], dtype=dtype))
            self.stop = [PACK3D_STOPS.get(v["stop_code"], "stop %d" % v["stop_code"]) for v in values]
            self.warnings = [_warning_names(v["warning_bits"]) for v in values]
        self.positions, self.radii = positions, radii
        self._results = results

    def __len__(self):
        if self._single:
            raise TypeError("one packing (pack3d with packings=None) has no len()")
        return len(self._results)

    def __getitem__(self, k):
        """Packing k of several, as one packing (its arrays views of these)."""
        if self._single:
            raise TypeError("one packing (pack3d with packings=None) cannot be indexed")
        k = range(len(self._results))[k]  # IndexError past the end; negative k from the end
        return Packing3D([self._results[k]], None if self.positions is None else self.positions[k], self.radii[k],
                         True)

    def __repr__(self):
        if self._single:
            return ("Packing3D(phi=%.6f, spheres=%d, stop=%r, collisions=%d, contacts=%.3f, rattlers=%d, q6=%.3f, "
                    "warnings=%r)" % (self.phi, self.radii.size, self.stop, self.collisions, self.contacts,
                                      self.rattlers, self.q6, self.warnings))
        return "Packing3D(packings=%d, spheres=%d, phi=%s)" % (len(self._results), self.radii.shape[1],
                                                            np.array2string(self.phi, precision=6))


def _pack3d_options(spheres, seed, settings):
    """The rcp_pack3d_options of pack3d's keywords: the library's defaults,
    then each keyword that is not None (the library checks the values)."""
    o = Pack3dOptions(struct_size=ctypes.sizeof(Pack3dOptions))
    _check("rcp_pack3d_defaults", _lib.rcp_pack3d_defaults(ctypes.byref(o)))
    o.spheres = _n("pack3d", spheres, "spheres")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed < 2**64:
        raise ValueError("pack3d: seed must be an integer in [0, 2**64), got %r" % (seed,))
    o.seed = int(seed)
    for name, value in settings.items():
        if value is not None:
            setattr(o, name, int(value) if name == "max_collisions" else float(value))
    return o


def _progress_callback(progress, errors):
    """A C progress callback calling progress(Pack3dProgress): a true result
    stops the call (RCP_ECANCELLED); an exception it raises stops it too
    and is kept in errors, to be raised by pack3d instead."""
    def call(user, p):
        if errors:
            return 1
        try:
            return 1 if progress(p.contents) else 0
        except BaseException as e:  # noqa: B902  (re-raised by pack3d after the C call)
            errors.append(e)
            return 1
    return _PROGRESS(call)


def _options(format, unit, column=None, decimal=None):
    """The PsdOptions of the keyword arguments (checked)."""
    if format not in FORMATS:
        raise ValueError("format %r: expected one of %s" % (format, ", ".join(FORMATS)))
    if unit not in UNITS:
        raise ValueError("unit %r: expected one of nm, um, mm, phi or None" % (unit,))
    if decimal not in DECIMAL_MARKS:
        raise ValueError("decimal %r: expected '.', ',' or None" % (decimal,))
    opt = PsdOptions(struct_size=ctypes.sizeof(PsdOptions), format=FORMATS[format], unit=UNITS[unit],
                     decimal_mark=DECIMAL_MARKS[decimal])
    if isinstance(column, (str, bytes)):
        name = column.encode() if isinstance(column, str) else column
        if b"\0" in name or not name.strip():
            raise ValueError("column %r: expected a column's header (not empty, no NUL)" % (column,))
        opt.column_name = name  # ctypes keeps the bytes alive with opt
    elif isinstance(column, (int, np.integer)) and not isinstance(column, bool):
        if not 1 <= column < 2**31:
            raise ValueError("column %r: expected a column number from 1 (as psd_columns lists them)" % (column,))
        opt.column = int(column)
    elif column is not None:
        raise TypeError("column: expected an int (1-based), a str (the column's header) or None, got %r"
                        % (column,))
    return opt


def _alternatives(keyword, values):
    """keyword="a" (one value), keyword="a" or keyword="b" (two), one of
    keyword="a", "b", ... or "z" (more)."""
    if len(values) == 1:
        return "%s=%s" % (keyword, values[0])
    if len(values) == 2:
        return "%s=%s or %s=%s" % (keyword, values[0], keyword, values[1])
    return "one of %s=%s or %s" % (keyword, ", ".join(values[:-1]), values[-1])


def _python_spelling(info):
    """This package's spelling of the option that would decide a refusal
    (rcp_psd_info version 3: decide_by, decide_values), as read_psd's
    keywords take it; None where none would, or where the library names a
    value this package does not know (the library's message is then kept)."""
    values = list(info.decide_values[:max(0, min(info.n_decide_values, 8))])
    if info.decide_by in (PSD_DECIDE_FORMAT, PSD_DECIDE_UNIT):
        name = _lib.rcp_psd_kind_name if info.decide_by == PSD_DECIDE_FORMAT else _lib.rcp_unit_name
        names = [name(v) for v in values]
        if not names or None in names:
            return None
        return _alternatives("format" if info.decide_by == PSD_DECIDE_FORMAT else "unit",
                             ['"%s"' % n.decode() for n in names])
    if info.decide_by == PSD_DECIDE_COLUMN:
        return "column=NAME or column=INDEX"
    if info.decide_by == PSD_DECIDE_DECIMAL:
        if not values or any(v not in (ord("."), ord(",")) for v in values):
            return None
        return _alternatives("decimal", ['"%s"' % chr(v) for v in values])
    return None


def _psd_message(info):
    """The reader's message for a refused file, in this package's words: the
    library's first message_base bytes (its own words, ending with those that
    take the option: "Say so", "say which", "choose one") and " with " and
    the keyword that would decide, e.g. format="lower-edges" or
    format="upper-edges". Where no option would decide, the library's
    message whole."""
    whole = info.message  # the bytes before the first NUL
    spelled = _python_spelling(info)
    if spelled is None or not 0 < info.message_base <= len(whole):
        return whole.decode(errors="replace")
    return whole[:info.message_base].decode(errors="replace") + " with " + spelled


def _psd_call(function, call):
    """call(pointer to a fresh PsdInfo) -> status; raises Error with the
    reader's message (in this package's words, _psd_message) and info on a
    refusal, else returns the PsdInfo."""
    info = PsdInfo()
    info.struct_size = ctypes.sizeof(PsdInfo)
    s = call(ctypes.byref(info))
    if s != SUCCESS:
        raise Error(function, s, _psd_message(info) or None, info)
    return info


def read_psd(path, volume=1.0, format="auto", unit=None, column=None, decimal=None):
    """A Distribution of the one measured size distribution in the file at
    path, read by the library's reader (the same one the command line uses).
    column (a number from psd_columns, or the column's header as written)
    chooses the sample of a file with several; decimal ('.' or ',') the
    decimal mark where the text does not decide it. What was read: the
    result's psd_info[0]."""
    return Distribution().add_psd_file(path, volume, format, unit, column, decimal)


def _columns(function, call):
    capacity = 16
    while True:
        out, count = (_c_int * capacity)(), _c_int(0)
        _psd_call(function, lambda info: call(out, capacity, ctypes.byref(count), info))
        if count.value <= capacity:
            return list(out[:count.value])
        capacity = count.value


def psd_columns(path, format="auto", unit=None, decimal=None):
    """The columns of the file at path that could hold its values (the samples
    of a file with several), 1-based in column order: what read_psd's column=
    takes. One entry for a file with a single candidate. Raises Error where
    the reader refuses the table before that choice."""
    opt = _options(format, unit, None, decimal)
    p = os.fsencode(path)
    return _columns("rcp_psd_file_columns",
                    lambda out, cap, count, info: _lib.rcp_psd_file_columns(p, ctypes.byref(opt), out, cap, count,
                                                                            info))


def psd_text_columns(text, format="auto", unit=None, decimal=None):
    """As psd_columns, for a file's text (str or bytes) in memory."""
    opt = _options(format, unit, None, decimal)
    b = text.encode() if isinstance(text, str) else bytes(text)
    return _columns("rcp_psd_columns",
                    lambda out, cap, count, info: _lib.rcp_psd_columns(b, len(b), ctypes.byref(opt), out, cap, count,
                                                                       info))


def pack(rods, f=GAP_FRACTION):
    """phi of caller-supplied rods (finite, >= 0, non-increasing, not all 0)."""
    r = _doubles("rods", rods)
    out = _c_dbl()
    _check("rcp_pack", _lib.rcp_pack(r.size, _ptr(r), f, ctypes.byref(out)))
    return out.value


def pack_positions(rods, f=GAP_FRACTION):
    """Pack like pack() and say where each rod sits on the periodic line:
    returns (left_ends, line_length, phi), left_ends an array like rods."""
    r = _doubles("rods", rods)
    left = np.empty_like(r)
    line, phi = _c_dbl(), _c_dbl()
    _check("rcp_pack_positions",
           _lib.rcp_pack_positions(r.size, _ptr(r), f, _ptr(left), ctypes.byref(line), ctypes.byref(phi)))
    return left, line.value, phi.value


def optimize_shares(d43, sigma=None, lower=None, upper=None, n=16000):
    """The volume shares that maximise phi_RP of components of fixed sizes
    (lognormal d43[i], sigma[i]; sigma None: monodisperse), within bounds.
    Returns (shares, phi, evaluations, simplex_size)."""
    d = _doubles("d43", d43)
    k = d.size
    s = None if sigma is None else _doubles("sigma", sigma, k)
    lo = None if lower is None else _doubles("lower", lower, k)
    hi = None if upper is None else _doubles("upper", upper, k)
    shares = np.empty(k, dtype=np.float64)
    phi, ev, size = _c_dbl(), _c_i64(), _c_dbl()
    _check("rcp_optimize_shares",
           _lib.rcp_optimize_shares(k, _ptr(d), _ptr(s), _ptr(lo), _ptr(hi), _n("optimize_shares", n), _ptr(shares),
                                    ctypes.byref(phi), ctypes.byref(ev), ctypes.byref(size)))
    return shares, phi.value, ev.value, size.value


def kd_viscosity(phi, phi_max, intrinsic_viscosity=2.5):
    """Krieger-Dougherty relative viscosity (1 - phi/phi_max)^(-[eta] phi_max)."""
    out = _c_dbl()
    _check("rcp_kd_viscosity", _lib.rcp_kd_viscosity(phi, phi_max, intrinsic_viscosity, ctypes.byref(out)))
    return out.value


def phi_lognormal_fit(sigma):
    """The paper's fit (Eq. 27) of phi_RP for one lognormal of width sigma."""
    return _lib.rcp_phi_lognormal_fit(sigma)


def strerror(status):
    """The library's message for a status code."""
    return _lib.rcp_strerror(status).decode()


def version():
    """The library's version, (major, minor, patch)."""
    a, b, c = _c_int(), _c_int(), _c_int()
    _lib.rcp_version(ctypes.byref(a), ctypes.byref(b), ctypes.byref(c))
    return a.value, b.value, c.value
