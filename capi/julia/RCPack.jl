# SPDX-License-Identifier: MIT
# RCPack.jl - Julia bindings to librcpack through its C ABI (include/rcpack.h).
#
# The library is opened by path or name with dlopen (no header, no build
# step): set ENV["RCPACK_LIB"] to e.g. "/usr/local/lib/librcpack.so.0" before
# loading this file, or have librcpack.so on the loader's search path.
#
#     ENV["RCPACK_LIB"] = "/usr/local/lib/librcpack.so.0"
#     include("RCPack.jl"); using .RCPack
#     d = RCPack.Dist()
#     add_lognormal!(d, 1.0, 0.5, 1.0)
#     phi(d, 16000)                    # 0.707259088814...
#
# Every C function has a wrapper below (one ccall each); a status other than
# RCP_SUCCESS throws RCPackError. Julia is not installable on the project's
# machines, so the CTest test julia_abi_via_ctypes reads the ccall
# signatures and constants of this file, checks them against rcpack.h, and
# calls the library through Python's ctypes with exactly those signatures.
module RCPack

export Dist, RCPackError, add_lognormal!, add_mono!, rods, phi, pack, pack_positions,
       optimize_shares, kd_viscosity,
       phi_converged, component_rods, phi_lognormal_fit

const librcpack = get(ENV, "RCPACK_LIB", "librcpack")

# Constants of include/rcpack.h.
const RCPACK_VERSION_MAJOR = Cint(0)
const RCPACK_VERSION_MINOR = Cint(1)
const RCPACK_VERSION_PATCH = Cint(0)
const RCPACK_GAP_FRACTION = Cdouble(0.7654)
const RCPACK_MAX_RODS = Int64(1099511627776)  # 2^40
const RCPACK_SIGMA_MAX = Cdouble(6.0)
const RCPACK_DIAMETER_RATIO_MAX = Cdouble(1e12)

const RCP_SUCCESS = Cint(0)
const RCP_ENULL = Cint(-1)
const RCP_EINVAL = Cint(-2)
const RCP_EN_RANGE = Cint(-3)
const RCP_ENOMEM = Cint(-4)
const RCP_EEMPTY = Cint(-5)
const RCP_EUNSORTED = Cint(-6)
const RCP_EBADROD = Cint(-7)
const RCP_EZERORODS = Cint(-8)
const RCP_ERANGE = Cint(-9)
const RCP_EINTERNAL = Cint(-10)
const RCP_EUNSUPPORTED = Cint(-11)
const RCP_ENOTCONV = Cint(-12)

const RCPACK_OPT_MAX_COMPONENTS = Cint(64)

"""A failed library call: the C function and its status (`RCP_E*`)."""
struct RCPackError <: Exception
    func::Symbol
    status::Cint
end

Base.showerror(io::IO, e::RCPackError) =
    print(io, "rcpack: ", e.func, ": ", strerror(e.status), " (status ", e.status, ")")

check(func::Symbol, status::Cint) = status == RCP_SUCCESS ? nothing : throw(RCPackError(func, status))

"""A size distribution (a mixture of components); freed by the GC."""
mutable struct Dist
    ptr::Ptr{Cvoid}
    function Dist()
        out = Ref{Ptr{Cvoid}}(C_NULL)
        check(:rcp_dist_create, ccall((:rcp_dist_create, librcpack), Cint, (Ref{Ptr{Cvoid}},), out))
        d = new(out[])
        finalizer(destroy!, d)
        return d
    end
end

Base.unsafe_convert(::Type{Ptr{Cvoid}}, d::Dist) = d.ptr

"""Frees the distribution now (the finalizer does it otherwise); idempotent."""
function destroy!(d::Dist)
    ccall((:rcp_dist_destroy, librcpack), Cvoid, (Ptr{Cvoid},), d.ptr)
    d.ptr = C_NULL
    return nothing
end

"""Adds a lognormal component: d43 > 0, sigma >= 0, volume >= 0."""
function add_lognormal!(d::Dist, d43::Real, sigma::Real, volume::Real)
    check(:rcp_dist_add_lognormal,
          ccall((:rcp_dist_add_lognormal, librcpack), Cint, (Ptr{Cvoid}, Cdouble, Cdouble, Cdouble), d, d43, sigma, volume))
    return d
end

"""Adds a monodisperse component of the given diameter and volume."""
function add_mono!(d::Dist, diameter::Real, volume::Real)
    check(:rcp_dist_add_mono,
          ccall((:rcp_dist_add_mono, librcpack), Cint, (Ptr{Cvoid}, Cdouble, Cdouble), d, diameter, volume))
    return d
end

checked_n(func::Symbol, n::Integer) =
    1 <= n <= RCPACK_MAX_RODS ? Int64(n) : throw(RCPackError(func, RCP_EN_RANGE))

"""The n rods of Eq. 24, non-increasing."""
function rods(d::Dist, n::Integer)
    m = checked_n(:rcp_rods, n)
    out = Vector{Cdouble}(undef, m)
    check(:rcp_rods, ccall((:rcp_rods, librcpack), Cint, (Ptr{Cvoid}, Int64, Ptr{Cdouble}), d, m, out))
    return out
end

"""The packing fraction phi_RP of the distribution with n rods."""
function phi(d::Dist, n::Integer=16000)
    p = Ref{Cdouble}(NaN)
    check(:rcp_phi, ccall((:rcp_phi, librcpack), Cint, (Ptr{Cvoid}, Int64, Ref{Cdouble}), d, Int64(n), p))
    return p[]
end

"""Packs caller rods (finite, >= 0, non-increasing, not all zero) with gap fraction f."""
function pack(rods::AbstractVector{<:Real}, f::Real=RCPACK_GAP_FRACTION)
    r = Vector{Cdouble}(rods)
    p = Ref{Cdouble}(NaN)
    check(:rcp_pack, ccall((:rcp_pack, librcpack), Cint, (Int64, Ptr{Cdouble}, Cdouble, Ref{Cdouble}), length(r), r, f, p))
    return p[]
end

"""Packs like `pack` and returns (left_ends, line_length, phi): rods[i] sits on
[left_ends[i], left_ends[i] + rods[i]] of a periodic line of length line_length."""
function pack_positions(rods::AbstractVector{<:Real}, f::Real=RCPACK_GAP_FRACTION)
    r = Vector{Cdouble}(rods)
    left = Vector{Cdouble}(undef, length(r))
    line = Ref{Cdouble}(NaN)
    p = Ref{Cdouble}(NaN)
    check(:rcp_pack_positions,
          ccall((:rcp_pack_positions, librcpack), Cint, (Int64, Ptr{Cdouble}, Cdouble, Ptr{Cdouble}, Ref{Cdouble}, Ref{Cdouble}), length(r), r, f, left, line, p))
    return (left_ends=left, line_length=line[], phi=p[])
end

# ---- Caller-owned workspace (rcp_workspace_size, rcp_pack_ws, rcp_phi_ws) --
export workspace_size, pack_ws, phi_ws

const RCP_EWORKSPACE = Cint(-17)

"""Doubles of workspace that `pack_ws` and `phi_ws` need for n rods."""
function workspace_size(n::Integer)
    l = Ref{Int64}(0)
    check(:rcp_workspace_size, ccall((:rcp_workspace_size, librcpack), Cint, (Int64, Ref{Int64}), Int64(n), l))
    return l[]
end

"""`pack` with a caller-owned workspace (length >= workspace_size(length(rods))):
the library allocates nothing."""
function pack_ws(rods::Vector{Cdouble}, work::Vector{Cdouble}, f::Real=RCPACK_GAP_FRACTION)
    p = Ref{Cdouble}(NaN)
    check(:rcp_pack_ws, ccall((:rcp_pack_ws, librcpack), Cint, (Int64, Ptr{Cdouble}, Cdouble, Ref{Cdouble}, Ptr{Cdouble}, Int64),
                              length(rods), rods, f, p, work, length(work)))
    return p[]
end

"""`phi` with a caller-owned workspace (length >= workspace_size(n)): no
allocation that grows with n."""
function phi_ws(d::Dist, n::Integer, work::Vector{Cdouble})
    p = Ref{Cdouble}(NaN)
    check(:rcp_phi_ws, ccall((:rcp_phi_ws, librcpack), Cint, (Ptr{Cvoid}, Int64, Ref{Cdouble}, Ptr{Cdouble}, Int64),
                             d, Int64(n), p, work, length(work)))
    return p[]
end

# An optional array argument: C_NULL for nothing, else k doubles.
function optional_array(name::Symbol, v, k::Integer)
    v === nothing && return Ptr{Cdouble}(C_NULL)
    length(v) == k || throw(ArgumentError(string(name, " must have ", k, " elements")))
    return Vector{Cdouble}(v)
end

"""The volume shares of components (d43[i], sigma[i]) that maximise phi_RP with
n rods, each share within [lower[i], upper[i]] (defaults 0 and 1). Returns
(shares, phi, evaluations, simplex_size); see rcp_optimize_shares in rcpack.h."""
function optimize_shares(d43::AbstractVector{<:Real}; sigma=nothing, lower=nothing, upper=nothing,
                         n::Integer=16000)
    k = length(d43)
    d = Vector{Cdouble}(d43)
    s = optional_array(:sigma, sigma, k)
    lo = optional_array(:lower, lower, k)
    hi = optional_array(:upper, upper, k)
    shares = Vector{Cdouble}(undef, k)
    p = Ref{Cdouble}(NaN)
    evaluations = Ref{Int64}(0)
    size = Ref{Cdouble}(NaN)
    check(:rcp_optimize_shares,
          ccall((:rcp_optimize_shares, librcpack), Cint, (Cint, Ptr{Cdouble}, Ptr{Cdouble}, Ptr{Cdouble}, Ptr{Cdouble}, Int64, Ptr{Cdouble}, Ref{Cdouble}, Ref{Int64}, Ref{Cdouble}), k, d, s, lo, hi, n, shares, p, evaluations, size))
    return (shares=shares, phi=p[], evaluations=evaluations[], simplex_size=size[])
end

"""Krieger-Dougherty relative viscosity (1 - phi/phi_max)^(-intrinsic_viscosity phi_max)."""
function kd_viscosity(phi::Real, phi_max::Real, intrinsic_viscosity::Real=2.5)
    eta = Ref{Cdouble}(NaN)
    check(:rcp_kd_viscosity,
          ccall((:rcp_kd_viscosity, librcpack), Cint, (Cdouble, Cdouble, Cdouble, Ref{Cdouble}), phi, phi_max, intrinsic_viscosity, eta))
    return eta[]
end

# ---- Component kinds beyond the lognormal ----
export add_table!, add_sample!, add_power_law!, add_rosin_rammler!, add_gaussian!

const RCP_EEDGES = Cint(-13)
const RCP_ESHARES = Cint(-14)
const RCP_ESAMPLE = Cint(-15)
const RCP_ECOUNT = Cint(-16)
const RCPACK_MAX_POINTS = Int64(1099511627776)  # 2^40
const RCPACK_SHARE_SUM_TOLERANCE = Cdouble(0.005)
const RCPACK_RR_UNIFORMITY_MIN = Cdouble(1.1)
const RCPACK_RR_UNIFORMITY_MAX = Cdouble(30.0)
const RCPACK_POWER_EXPONENT_MAX = Cdouble(10.0)
const RCPACK_GAUSSIAN_MEAN_OVER_SD_MAX = Cdouble(1e6)

"""Adds a measured size distribution: length(shares) classes between the
increasing `edges` (one more than shares), volume fractions summing to 1
within 0.5%; volume uniform in ln D inside a class (see rcpack.h)."""
function add_table!(d::Dist, edges::AbstractVector{<:Real}, shares::AbstractVector{<:Real}, volume::Real=1.0)
    e = Vector{Cdouble}(edges)
    s = Vector{Cdouble}(shares)
    length(e) == length(s) + 1 || throw(ArgumentError("edges must have length(shares) + 1 elements"))
    check(:rcp_dist_add_table,
          ccall((:rcp_dist_add_table, librcpack), Cint, (Ptr{Cvoid}, Int64, Ptr{Cdouble}, Ptr{Cdouble}, Cdouble), d, length(s), e, s, volume))
    return d
end

"""Adds a sample of diameters; `weights` (number weights) or nothing (each counts once)."""
function add_sample!(d::Dist, diameters::AbstractVector{<:Real}, weights=nothing, volume::Real=1.0)
    D = Vector{Cdouble}(diameters)
    w = optional_array(:weights, weights, length(D))
    GC.@preserve w check(:rcp_dist_add_sample,
          ccall((:rcp_dist_add_sample, librcpack), Cint, (Ptr{Cvoid}, Int64, Ptr{Cdouble}, Ptr{Cdouble}, Cdouble), d, length(D), D, w, volume))
    return d
end

"""Adds a power law by volume, (D^q - dmin^q)/(dmax^q - dmin^q) passing."""
function add_power_law!(d::Dist, dmin::Real, dmax::Real, q::Real, volume::Real=1.0)
    check(:rcp_dist_add_power_law,
          ccall((:rcp_dist_add_power_law, librcpack), Cint, (Ptr{Cvoid}, Cdouble, Cdouble, Cdouble, Cdouble), d, dmin, dmax, q, volume))
    return d
end

"""Adds a Rosin-Rammler (RRSB) component by volume: 1 - exp(-(D/d63)^uniformity) passing."""
function add_rosin_rammler!(d::Dist, d63::Real, uniformity::Real, volume::Real=1.0)
    check(:rcp_dist_add_rosin_rammler,
          ccall((:rcp_dist_add_rosin_rammler, librcpack), Cint, (Ptr{Cvoid}, Cdouble, Cdouble, Cdouble), d, d63, uniformity, volume))
    return d
end

"""Adds a Gaussian by number truncated at 0 (mean, sd of the parent normal)."""
function add_gaussian!(d::Dist, mean::Real, sd::Real, volume::Real=1.0)
    check(:rcp_dist_add_gaussian,
          ccall((:rcp_dist_add_gaussian, librcpack), Cint, (Ptr{Cvoid}, Cdouble, Cdouble, Cdouble), d, mean, sd, volume))
    return d
end

# ---- Error control ----

"""The N -> infinity limit of phi_RP to within `tol`, extrapolated from a ladder
of N up to `n_max` (RCPACK_N_AUTO: the library's automatic cap; rcp_phi_converged
in rcpack.h). Returns (phi, err, n_used,
converged): converged is false when n_max came first (RCP_ENOTCONV); phi and
err are then still the best estimate (err may be Inf). Other statuses throw."""
function phi_converged(d::Dist, tol::Real, n_max::Integer=RCPACK_N_AUTO)
    p, e, nu = Ref{Cdouble}(NaN), Ref{Cdouble}(NaN), Ref{Int64}(0)
    s = ccall((:rcp_phi_converged, librcpack), Cint, (Ptr{Cvoid}, Cdouble, Int64, Ref{Cdouble}, Ref{Cdouble}, Ref{Int64}), d, tol, Int64(n_max), p, e, nu)
    s == RCP_ENOTCONV || check(:rcp_phi_converged, s)
    return (phi=p[], err=e[], n_used=nu[], converged=s == RCP_SUCCESS)
end

const RCPACK_N_AUTO = Int64(0)

"""The ladder of phi_converged for `n_max`: (n_start, n_first_error, n_cap)."""
function phi_converged_plan(d::Dist, n_max::Integer=RCPACK_N_AUTO)
    a, b, c = Ref{Int64}(0), Ref{Int64}(0), Ref{Int64}(0)
    check(:rcp_phi_converged_plan,
          ccall((:rcp_phi_converged_plan, librcpack), Cint, (Ptr{Cvoid}, Int64, Ref{Int64}, Ref{Int64}, Ref{Int64}), d, Int64(n_max), a, b, c))
    return (n_start=a[], n_first_error=b[], n_cap=c[])
end

"""Expected rods of each of the `k` components of `d` (all added, in order)
among n: n times the surface share, rounded (rcp_component_rods)."""
function component_rods(d::Dist, n::Integer, k::Integer)
    counts = Vector{Int64}(undef, k)
    check(:rcp_component_rods,
          ccall((:rcp_component_rods, librcpack), Cint, (Ptr{Cvoid}, Int64, Ptr{Int64}), d, checked_n(:rcp_component_rods, n), counts))
    return counts
end

"""The paper's fit Eq. 27 of phi_RP for a single lognormal of width sigma."""
phi_lognormal_fit(sigma::Real) = ccall((:rcp_phi_lognormal_fit, librcpack), Cdouble, (Cdouble,), sigma)

# ---- Size-distribution files ----
export read_psd!, read_psd_text!, psd_columns, psd_text_columns, PsdReadError

const RCP_EFORMAT = Cint(-18)
const RCP_EAMBIGUOUS = Cint(-19)
const RCP_EIO = Cint(-20)
const RCP_PSD_AUTO = Cint(0)
const RCP_PSD_CLASSES = Cint(1)
const RCP_PSD_LOWER_EDGES = Cint(2)
const RCP_PSD_UPPER_EDGES = Cint(3)
const RCP_PSD_UNDERSIZE = Cint(4)
const RCP_PSD_OVERSIZE = Cint(5)
const RCP_PSD_SAMPLE = Cint(6)
const RCP_UNIT_NONE = Cint(0)
const RCP_UNIT_NM = Cint(1)
const RCP_UNIT_UM = Cint(2)
const RCP_UNIT_MM = Cint(3)
const RCP_UNIT_PHI = Cint(4)
const RCP_TEXT_UTF8 = Cint(0)
const RCP_TEXT_UTF16LE = Cint(1)
const RCP_TEXT_UTF16BE = Cint(2)
const RCPACK_PSD_MESSAGE_SIZE = Cint(256)
const RCPACK_PSD_NAME_SIZE = Cint(64)
const RCPACK_PSD_INFO_SIZE_V1 = Cint(328)
const RCPACK_PSD_INFO_SIZE_V2 = Cint(424)
const RCPACK_PSD_INFO_SIZE_V3 = Cint(472)
const RCPACK_PSD_OPTIONS_SIZE_V1 = Cint(32)
const RCP_PSD_DECIDE_NONE = Cint(0)
const RCP_PSD_DECIDE_FORMAT = Cint(1)
const RCP_PSD_DECIDE_UNIT = Cint(2)
const RCP_PSD_DECIDE_COLUMN = Cint(3)
const RCP_PSD_DECIDE_DECIMAL = Cint(4)

# The C struct rcp_psd_info (version 3), field for field (passed by Ref).
mutable struct rcp_psd_info
    struct_size::Int64
    kind::Cint
    unit::Cint
    rows::Int64
    line::Int64
    column::Cint
    reserved::Cint
    size_min::Cdouble
    size_max::Cdouble
    value_sum::Cdouble
    full_scale::Cdouble
    message::NTuple{256,UInt8}
    lines_after::Int64
    value_column::Cint
    value_columns::Cint
    horizontal::Cint
    encoding::Cint
    decimal_mark::Cint
    thousands_mark::Cint
    value_name::NTuple{64,UInt8}
    decide_by::Cint
    message_base::Cint
    decide_values::NTuple{8,Cint}
    n_decide_values::Cint
    reserved2::Cint
end
rcp_psd_info() = rcp_psd_info(Int64(RCPACK_PSD_INFO_SIZE_V3), 0, 0, 0, 0, 0, 0, 0.0, 0.0, 0.0, 0.0,
                              ntuple(_ -> 0x00, 256), 0, 0, 0, 0, 0, 0, 0, ntuple(_ -> 0x00, 64),
                              0, 0, ntuple(_ -> Cint(0), 8), 0, 0)

# The C struct rcp_psd_options, field for field (isbits: passed by Ref).
struct rcp_psd_options
    struct_size::Int64
    format::Cint
    unit::Cint
    column::Cint
    decimal_mark::Cint
    column_name::Ptr{UInt8}
end

"""A size-distribution file refused by the reader: the status, the line and
column of the file (0 where none applies), the library's message (for
RCP_EAMBIGUOUS over the value column: naming the candidates; where a
keyword of read_psd! would decide, ending with it as Julia spells it:
"... Say so with format=RCPack.RCP_PSD_LOWER_EDGES or
format=RCPack.RCP_PSD_UPPER_EDGES") and how many columns could hold the
values (set for that refusal, else 0)."""
struct PsdReadError <: Exception
    status::Cint
    line::Int64
    column::Cint
    message::String
    value_columns::Cint
end

Base.showerror(io::IO, e::PsdReadError) =
    print(io, "rcpack: size-distribution reader: ", e.message, " (status ", e.status, ")")

# A char[N] field: its bytes up to the first NUL.
function c_chars(t::NTuple{N,UInt8}) where {N}
    n = something(findfirst(==(0x00), t), N + 1) - 1
    return String(UInt8[t[i] for i in 1:n])
end

# The constant a caller passes to read_psd!'s format (kind true) or unit for
# value v, named from the library's name of v ("lower-edges":
# RCPack.RCP_PSD_LOWER_EDGES); nothing for a value the library does not name.
function psd_constant(kind::Bool, v::Integer)
    p = kind ? ccall((:rcp_psd_kind_name, librcpack), Cstring, (Cint,), v) :
        ccall((:rcp_unit_name, librcpack), Cstring, (Cint,), v)
    p == C_NULL && return nothing
    return (kind ? "RCPack.RCP_PSD_" : "RCPack.RCP_UNIT_") * uppercase(replace(unsafe_string(p), '-' => '_'))
end

# keyword=a (one value), keyword=a or keyword=b (two), one of keyword=a, b, ... or z (more).
function psd_alternatives(keyword::String, values::Vector{String})
    length(values) == 1 && return keyword * "=" * values[1]
    length(values) == 2 && return keyword * "=" * values[1] * " or " * keyword * "=" * values[2]
    return "one of " * keyword * "=" * join(values, ", ", " or ")
end

# Julia's spelling of the keyword of read_psd! that would decide a refusal
# (rcp_psd_info version 3: decide_by, decide_values); nothing where none
# would, or where the library names a value this file does not know.
function psd_spelling(info::rcp_psd_info)
    n = clamp(Int(info.n_decide_values), 0, 8)
    values = Int[info.decide_values[i] for i in 1:n]
    by = info.decide_by
    if by == RCP_PSD_DECIDE_FORMAT || by == RCP_PSD_DECIDE_UNIT
        names = [psd_constant(by == RCP_PSD_DECIDE_FORMAT, v) for v in values]
        (isempty(names) || any(isnothing, names)) && return nothing
        return psd_alternatives(by == RCP_PSD_DECIDE_FORMAT ? "format" : "unit", String[x for x in names])
    elseif by == RCP_PSD_DECIDE_COLUMN
        return "column=NAME or column=INDEX"
    elseif by == RCP_PSD_DECIDE_DECIMAL
        (isempty(values) || any(v -> !(v in (Int('.'), Int(','))), values)) && return nothing
        return psd_alternatives("decimal", String["'" * Char(v) * "'" for v in values])
    end
    return nothing
end

# A refusal's message in Julia's words: the library's first message_base
# bytes (its own words, ending with those that take the option: "Say so",
# "say which", "choose one"), " with " and Julia's spelling of the option;
# the library's message whole where no option would decide.
function psd_message(info::rcp_psd_info)
    whole = c_chars(info.message)
    spelled = psd_spelling(info)
    base = Int(info.message_base)
    (spelled === nothing || !(0 < base <= ncodeunits(whole))) && return whole
    return String(codeunits(whole)[1:base]) * " with " * spelled
end
psd_mark(c::Integer) = c == 0 ? nothing : Char(c)
const TEXT_ENCODINGS = ("utf-8", "utf-16le", "utf-16be")

# The C options for the keywords: column an Integer (1-based) or the
# column's header as written (a String); decimal nothing, '.' or ','.
# Calls f(Ref(options)) with the header's bytes kept alive.
function with_psd_options(f, format::Integer, unit::Integer, column, decimal)
    number, name = Cint(0), UInt8[]
    if column isa Integer
        column >= 1 || throw(ArgumentError("column must be >= 1 (1-based), got $column"))
        number = Cint(column)
    elseif column isa AbstractString
        s = String(column)
        occursin('\0', s) && throw(ArgumentError("column name contains a NUL character"))
        name = [Vector{UInt8}(codeunits(s)); 0x00]
    elseif column !== nothing
        throw(ArgumentError("column must be nothing, an Integer or an AbstractString"))
    end
    mark = decimal === nothing ? Cint(0) :
           decimal in ('.', ',') ? Cint(decimal) : throw(ArgumentError("decimal must be nothing, '.' or ','"))
    return GC.@preserve name begin  # the block's value: f's (no return inside the preserved block)
        opt = rcp_psd_options(Int64(RCPACK_PSD_OPTIONS_SIZE_V1), Cint(format), Cint(unit), number, mark,
                              isempty(name) ? Ptr{UInt8}(C_NULL) : pointer(name))
        f(Ref(opt))
    end
end

# Calls f(info) (a ccall of the reader), throws PsdReadError on a refusal,
# else returns what was read.
function psd_call(f)
    info = rcp_psd_info()
    s = f(info)
    s == RCP_SUCCESS || throw(PsdReadError(s, info.line, info.column, psd_message(info), info.value_columns))
    kind = unsafe_string(ccall((:rcp_psd_kind_name, librcpack), Cstring, (Cint,), info.kind))
    u = unsafe_string(ccall((:rcp_unit_name, librcpack), Cstring, (Cint,), info.unit))
    enc = 0 <= info.encoding < length(TEXT_ENCODINGS) ? TEXT_ENCODINGS[info.encoding + 1] : string(info.encoding)
    return (kind=kind, rows=info.rows, unit=u, size_min=info.size_min, size_max=info.size_max,
            value_sum=info.value_sum, full_scale=info.full_scale, lines_after=info.lines_after,
            value_column=Int(info.value_column), value_columns=Int(info.value_columns),
            value_name=c_chars(info.value_name), horizontal=info.horizontal != 0, encoding=enc,
            decimal_mark=psd_mark(info.decimal_mark), thousands_mark=psd_mark(info.thousands_mark))
end

"""Reads the size distribution in the file at `path` (the export of a laser-
diffraction, sieve or image-analysis program) with the library's reader and
adds it to `d` as one component of `volume`. `format` and `unit` decide what
the file does not (RCP_PSD_*, RCP_UNIT_*); `column` chooses the value column
of a file with several samples (1-based, or its header as written, e.g.
"Sample B (%)"; see `psd_columns`), `decimal` ('.' or ',') how its numbers'
fractions are written. Returns what was read (kind, rows, size range in
micrometres, unit, sum of values before normalisation, the value column's
number and header, how many columns could have held values, ...); throws
PsdReadError naming the line and column of a refused file, or the candidate
columns where several could hold the values and none was chosen."""
function read_psd!(d::Dist, path::AbstractString; volume::Real=1.0, format::Integer=RCP_PSD_AUTO,
                   unit::Integer=RCP_UNIT_NONE, column::Union{Nothing,Integer,AbstractString}=nothing,
                   decimal::Union{Nothing,AbstractChar}=nothing)
    if column === nothing && decimal === nothing  # the defaults: the version-1 entry point
        return psd_call(info -> ccall((:rcp_dist_add_psd_file, librcpack), Cint, (Ptr{Cvoid}, Cstring, Cint, Cint, Cdouble, Ref{rcp_psd_info}), d, path, Cint(format), Cint(unit), volume, info))
    end
    return with_psd_options(format, unit, column, decimal) do opt
        psd_call(info -> ccall((:rcp_dist_add_psd_file_opt, librcpack), Cint, (Ptr{Cvoid}, Cstring, Ref{rcp_psd_options}, Cdouble, Ref{rcp_psd_info}), d, path, opt, volume, info))
    end
end

"""As read_psd!, for the text of a file already in memory."""
function read_psd_text!(d::Dist, text::AbstractString; volume::Real=1.0, format::Integer=RCP_PSD_AUTO,
                        unit::Integer=RCP_UNIT_NONE, column::Union{Nothing,Integer,AbstractString}=nothing,
                        decimal::Union{Nothing,AbstractChar}=nothing)
    bytes = Vector{UInt8}(codeunits(text))
    if column === nothing && decimal === nothing
        return psd_call(info -> ccall((:rcp_dist_add_psd, librcpack), Cint, (Ptr{Cvoid}, Ptr{UInt8}, Int64, Cint, Cint, Cdouble, Ref{rcp_psd_info}), d, bytes, Int64(length(bytes)), Cint(format), Cint(unit), volume, info))
    end
    return with_psd_options(format, unit, column, decimal) do opt
        psd_call(info -> ccall((:rcp_dist_add_psd_opt, librcpack), Cint, (Ptr{Cvoid}, Ptr{UInt8}, Int64, Ref{rcp_psd_options}, Cdouble, Ref{rcp_psd_info}), d, bytes, Int64(length(bytes)), opt, volume, info))
    end
end

# The candidate value columns through f(opt, columns, capacity, count, info):
# a first call with room for 16, a second with room for all if more.
function psd_columns_call(f, format, unit, decimal)
    return with_psd_options(format, unit, nothing, decimal) do opt
        capacity = 16
        while true
            columns = Vector{Cint}(undef, capacity)
            count = Ref{Cint}(0)
            info = rcp_psd_info()
            s = f(opt, columns, Cint(capacity), count, info)
            s == RCP_SUCCESS || throw(PsdReadError(s, info.line, info.column, psd_message(info), info.value_columns))
            count[] <= capacity && return Int.(columns[1:count[]])
            capacity = Int(count[])
        end
    end
end

"""The columns of the file at `path` that could hold its values (the samples
of a file with several), 1-based in column order, as `read_psd!`'s `column`
takes them; one entry for a file with a single candidate. Throws
PsdReadError where the reader refuses the table before that choice."""
psd_columns(path::AbstractString; format::Integer=RCP_PSD_AUTO, unit::Integer=RCP_UNIT_NONE,
            decimal::Union{Nothing,AbstractChar}=nothing) =
    psd_columns_call(format, unit, decimal) do opt, columns, capacity, count, info
        ccall((:rcp_psd_file_columns, librcpack), Cint, (Cstring, Ref{rcp_psd_options}, Ptr{Cint}, Cint, Ref{Cint}, Ref{rcp_psd_info}), path, opt, columns, capacity, count, info)
    end

"""As psd_columns, for the text of a file already in memory."""
function psd_text_columns(text::AbstractString; format::Integer=RCP_PSD_AUTO, unit::Integer=RCP_UNIT_NONE,
                          decimal::Union{Nothing,AbstractChar}=nothing)
    bytes = Vector{UInt8}(codeunits(text))
    return psd_columns_call(format, unit, decimal) do opt, columns, capacity, count, info
        ccall((:rcp_psd_columns, librcpack), Cint, (Ptr{UInt8}, Int64, Ref{rcp_psd_options}, Ptr{Cint}, Cint, Ref{Cint}, Ref{rcp_psd_info}), bytes, Int64(length(bytes)), opt, columns, capacity, count, info)
    end
end

# ---- 3-D packing (section 7 of rcpack.h) ----
export spheres, pack3d, pack3d_many, Pack3dCancelled

const RCP_ECANCELLED = Cint(-21)
const RCPACK_PACK3D_SPHERES_DEFAULT = Cint(2000)
const RCPACK_PACK3D_FEW_SPHERES = Cint(10)
const RCPACK_PACK3D_PHI_LIMIT = Cdouble(0.74)
const RCPACK_PACK3D_LARGEST_DIAMETER = Cdouble(0.48)
const RCPACK_PACK3D_PHI_INIT_MAX = Cdouble(0.5)
const RCP_PACK3D_JAMMED = Cint(0)
const RCP_PACK3D_COLLISION_CAP = Cint(1)
const RCP_PACK3D_WALL_CAP = Cint(2)
const RCP_PACK3D_TIME_CAP = Cint(4)
const RCPACK_PACK3D_WARN_FEW_SPHERES = Cint(1)
const RCPACK_PACK3D_WARN_FINITE_SIZE = Cint(2)
const RCPACK_PACK3D_WARN_ORDERED = Cint(4)
const RCPACK_PACK3D_WARN_NOT_JAMMED = Cint(8)
const RCPACK_PACK3D_OPTIONS_SIZE_V1 = Cint(104)
const RCPACK_PACK3D_RESULT_SIZE_V1 = Cint(128)

# The C struct rcp_pack3d_progress, field for field: what the progress
# callback sees (seed is the C uint64_t).
struct rcp_pack3d_progress
    struct_size::Int64
    packing::Cint
    phase::Cint
    seed::UInt64
    collisions::Int64
    phi::Cdouble
    reduced_pressure::Cdouble
    seconds::Cdouble
end

# The C struct rcp_pack3d_options, field for field (isbits: passed by Ref);
# progress is the C function pointer, user its first argument.
struct rcp_pack3d_options
    struct_size::Int64
    spheres::Int64
    seed::UInt64
    phi_init::Cdouble
    growth_rate::Cdouble
    pressure_max::Cdouble
    max_collisions::Int64
    max_time::Cdouble
    max_wall_seconds::Cdouble
    renorm_interval::Cdouble
    skin::Cdouble
    progress::Ptr{Cvoid}
    user::Ptr{Cvoid}
end

# The C struct rcp_pack3d_result, field for field (isbits: a Vector of them
# is the C array rcp_pack3d_many writes).
struct rcp_pack3d_result
    struct_size::Int64
    seed::UInt64
    phi::Cdouble
    box::Cdouble
    reduced_pressure::Cdouble
    stop::Cint
    jammed::Cint
    collisions::Int64
    collisions_init::Int64
    time::Cdouble
    seconds::Cdouble
    contacts::Cdouble
    rattlers::Int64
    q6::Cdouble
    max_overlap::Cdouble
    warnings::Int64
    bytes::Int64
end
rcp_pack3d_result() = rcp_pack3d_result(Int64(RCPACK_PACK3D_RESULT_SIZE_V1), 0, NaN, NaN, NaN, 0, 0, 0, 0, NaN,
                                        NaN, NaN, 0, NaN, NaN, 0, 0)

const PACK3D_STOPS = Dict(RCP_PACK3D_JAMMED => "jammed", RCP_PACK3D_COLLISION_CAP => "collision-cap",
                          RCP_PACK3D_WALL_CAP => "wall-cap", RCP_PACK3D_TIME_CAP => "time-cap")
const PACK3D_WARNINGS = ((RCPACK_PACK3D_WARN_FEW_SPHERES, "few-spheres"), (RCPACK_PACK3D_WARN_FINITE_SIZE, "finite-size"),
                         (RCPACK_PACK3D_WARN_ORDERED, "ordered"), (RCPACK_PACK3D_WARN_NOT_JAMMED, "not-jammed"))
warning_names(bits::Integer) = String[name for (bit, name) in PACK3D_WARNINGS if bits & bit != 0]

"""The spheres a 3-D packing of `d` (with `k` components, all added, in
order) uses with n spheres (rcp_spheres): (diameters, component by component,
each largest first; counts, one per component; warnings, names; n_min, an n
from which on the distribution can be packed: the least, or a little above). An n below n_min throws RCPackError(RCP_EN_RANGE)."""
function spheres(d::Dist, n::Integer, k::Integer)
    2 <= n < 2^31 || throw(RCPackError(:rcp_spheres, RCP_EN_RANGE))
    diameters = Vector{Cdouble}(undef, n)
    counts = Vector{Int64}(undef, max(k, 1))
    bits, n_min = Ref{Int64}(0), Ref{Int64}(0)
    check(:rcp_spheres, ccall((:rcp_spheres, librcpack), Cint, (Ptr{Cvoid}, Int64, Ptr{Cdouble}, Ptr{Int64}, Ref{Int64}, Ref{Int64}), d, Int64(n), diameters, counts, bits, n_min))
    return (diameters=diameters, counts=counts[1:k], warnings=warning_names(bits[]), n_min=n_min[])
end

# The progress callback's C side: user points to the caller's
# Any[function, nothing] (kept alive by it), the function is called with
# the rcp_pack3d_progress; true stops the call. An exception stops it too,
# kept in the second slot for the caller to throw (none may cross C).
function progress_trampoline(user::Ptr{Cvoid}, p::Ptr{rcp_pack3d_progress})::Cint
    state = unsafe_pointer_to_objref(user)::Vector{Any}
    state[2] === nothing || return Cint(1)
    try
        return state[1](unsafe_load(p)) === true ? Cint(1) : Cint(0)
    catch e
        state[2] = e
        return Cint(1)
    end
end

"""Thrown when a progress callback stopped a packing (RCP_ECANCELLED)."""
struct Pack3dCancelled <: Exception end

# The options: the library's defaults, then each keyword that is not nothing.
function pack3d_options(spheres::Integer, seed::Integer, progress_ptr::Ptr{Cvoid}, user::Ptr{Cvoid}; kw...)
    o = Ref(rcp_pack3d_options(Int64(RCPACK_PACK3D_OPTIONS_SIZE_V1), 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, C_NULL, C_NULL))
    check(:rcp_pack3d_defaults, ccall((:rcp_pack3d_defaults, librcpack), Cint, (Ref{rcp_pack3d_options},), o))
    v = o[]
    get_or(name, default) = (x = get(kw, name, nothing); x === nothing ? default : x)
    o[] = rcp_pack3d_options(v.struct_size, Int64(spheres), UInt64(seed), get_or(:phi_init, v.phi_init),
                             get_or(:growth_rate, v.growth_rate), get_or(:pressure_max, v.pressure_max),
                             Int64(get_or(:max_collisions, v.max_collisions)), get_or(:max_time, v.max_time),
                             get_or(:max_wall_seconds, v.max_wall_seconds),
                             get_or(:renorm_interval, v.renorm_interval), get_or(:skin, v.skin), progress_ptr, user)
    return o
end

pack3d_fields(r::rcp_pack3d_result) =
    (phi=r.phi, box=r.box, seed=r.seed, reduced_pressure=r.reduced_pressure,
     stop=get(PACK3D_STOPS, r.stop, string("stop ", r.stop)), jammed=r.jammed != 0, collisions=r.collisions,
     collisions_init=r.collisions_init, time=r.time, seconds=r.seconds, contacts=r.contacts,
     rattlers=r.rattlers, q6=r.q6, max_overlap=r.max_overlap, warnings=warning_names(r.warnings), bytes=r.bytes)

"""k packings of `spheres` spheres of `d` in 3-D (rcp_pack3d_many; the
protocol of docs/pack3d.md) with seeds seed, seed + 1, ..., on up to
`threads` threads: a vector of k named tuples (phi, box, seed, stop,
jammed, collisions, contacts, rattlers, q6, warnings, ...; positions a
3 x N matrix of centres in [0, box), radii N). Packing j is what `pack3d`
gives for seed + j - 1. Keywords phi_init, growth_rate, pressure_max,
max_collisions, max_time, max_wall_seconds, renorm_interval, skin: the
fields of rcp_pack3d_options (nothing: the library's default).
`progress` (a function of an rcp_pack3d_progress returning true to stop;
then Pack3dCancelled is thrown) only with threads = 1: the library calls it
from the threads running the packings, and a Julia function may be called
only from the thread running Julia."""
function pack3d_many(d::Dist, k::Integer; spheres::Integer=RCPACK_PACK3D_SPHERES_DEFAULT, seed::Integer=1,
                     threads::Integer=1, positions::Bool=true, progress=nothing, kw...)
    2 <= spheres < 2^31 || throw(RCPackError(:rcp_pack3d_many, RCP_EN_RANGE))
    1 <= k < 2^31 && 1 <= threads < 2^31 || throw(RCPackError(:rcp_pack3d_many, RCP_EINVAL))
    progress === nothing || threads == 1 ||
        throw(ArgumentError("progress is offered with threads = 1 only (a Julia function called from a library thread)"))
    cb = progress === nothing ? C_NULL : @cfunction(progress_trampoline, Cint, (Ptr{Cvoid}, Ptr{rcp_pack3d_progress}))
    results = [rcp_pack3d_result() for _ in 1:k]
    pos = positions ? Array{Cdouble}(undef, 3, spheres, k) : nothing
    radii = Matrix{Cdouble}(undef, spheres, k)
    state = Any[progress, nothing]
    s = GC.@preserve state begin
        user = progress === nothing ? C_NULL : pointer_from_objref(state)
        o = pack3d_options(spheres, seed, cb, user; kw...)
        ccall((:rcp_pack3d_many, librcpack), Cint, (Ptr{Cvoid}, Ref{rcp_pack3d_options}, Cint, Cint, Ptr{rcp_pack3d_result}, Ptr{Cdouble}, Ptr{Cdouble}), d, o, Cint(k), Cint(threads), results, pos === nothing ? Ptr{Cdouble}(C_NULL) : pos, radii)
    end
    state[2] === nothing || throw(state[2])
    s == RCP_ECANCELLED && throw(Pack3dCancelled())
    check(:rcp_pack3d_many, s)
    return [merge(pack3d_fields(results[j]), (positions=pos === nothing ? nothing : pos[:, :, j], radii=radii[:, j]))
            for j in 1:k]
end

"""One packing of `spheres` spheres of `d` in 3-D (rcp_pack3d): a named
tuple as those of `pack3d_many` (positions 3 x N). A packing stopped by a
cap is returned, its stop saying so and jammed false. `progress`: as for
`pack3d_many` (the packing runs on the calling thread)."""
function pack3d(d::Dist; spheres::Integer=RCPACK_PACK3D_SPHERES_DEFAULT, seed::Integer=1, positions::Bool=true,
                progress=nothing, kw...)
    2 <= spheres < 2^31 || throw(RCPackError(:rcp_pack3d, RCP_EN_RANGE))
    cb = progress === nothing ? C_NULL : @cfunction(progress_trampoline, Cint, (Ptr{Cvoid}, Ptr{rcp_pack3d_progress}))
    r = Ref(rcp_pack3d_result())
    pos = positions ? Matrix{Cdouble}(undef, 3, spheres) : nothing
    radii = Vector{Cdouble}(undef, spheres)
    state = Any[progress, nothing]
    s = GC.@preserve state begin
        user = progress === nothing ? C_NULL : pointer_from_objref(state)
        o = pack3d_options(spheres, seed, cb, user; kw...)
        ccall((:rcp_pack3d, librcpack), Cint, (Ptr{Cvoid}, Ref{rcp_pack3d_options}, Ref{rcp_pack3d_result}, Ptr{Cdouble}, Ptr{Cdouble}), d, o, r, pos === nothing ? Ptr{Cdouble}(C_NULL) : pos, radii)
    end
    state[2] === nothing || throw(state[2])
    s == RCP_ECANCELLED && throw(Pack3dCancelled())
    check(:rcp_pack3d, s)
    return merge(pack3d_fields(r[]), (positions=pos, radii=radii))
end

"""The library's message for a status."""
strerror(status::Integer) =
    unsafe_string(ccall((:rcp_strerror, librcpack), Cstring, (Cint,), status))

"""The library's version (may differ from the constants above)."""
function version()
    a, b, c = Ref{Cint}(0), Ref{Cint}(0), Ref{Cint}(0)
    check(:rcp_version, ccall((:rcp_version, librcpack), Cint, (Ref{Cint}, Ref{Cint}, Ref{Cint}), a, b, c))
    return VersionNumber(a[], b[], c[])
end

end # module RCPack
