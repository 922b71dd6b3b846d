// SPDX-License-Identifier: MIT
// Slow, simple, independent reference for the rod-packing (RP) estimate.
//
// Written from docs/algorithm.md and the paper
// (Farr 2013, Eqs. 24-26, 30-37) only; it shares no code with libsrc/.
// Header-only; needs Boost.Math + Boost.Multiprecision headers (no Boost libraries
// to link) and, if ref_rods(..., threads > 1) is used, std::thread.
//
// Real type
// ---------
// rcref::Real = boost::multiprecision::cpp_bin_float_quad: a 113-bit significand
// (34 significant decimal digits, eps = 1.9e-34) with a 15-bit exponent (range
// 1e-4931 .. 1e+4932). Chosen over cpp_bin_float_50 because Boost.Math has dedicated
// 113-bit rational approximations for erfc: 5 us per call instead of 77 us (generic
// continued-fraction path), which makes ref_rods(n = 16000) a matter of seconds per
// thousand rods instead of minutes. long double (64 bits, 19 digits) was rejected: the
// Q form below can lose up to ~14 digits at sigma = 1e-12, which would leave ~5.
//
// Where quad alone is not enough (the cancellation in the upper-tail form, see Q
// below) the affected term is recomputed in cpp_bin_float_50 and, if still needed,
// cpp_bin_float_100; every returned F and Q therefore carries >= 27 correct
// significant digits (minus the intrinsic conditioning of Phic in its argument,
// ~ log10(t^2) digits, which the rods inherit from L itself and do not suffer from).
//
// Range: within the supported inputs (d43 1e-9..1e9, sigma 0..5, ratios 1e6,
// volumes down to 1e-12, n <= 1e9) lengths, weights, L/D0 and L^2/mu2 stay well inside
// 1e-400 .. 1e+400, so no scaling is needed in quad (ln(L/D0) is formed as log(L/D0),
// never as a difference of two large logs). Normal-tail terms can be as small as the
// exponent range allows; below ~1e-4931 (argument > ~150) they become 0, which is
// exact to far below any target (targets are >= 1/(2n) >= 5e-10).
//
// Functions
// ---------
//   F(c, L)   rod CDF, Eq. 25, as a sum of non-negative terms (no cancellation):
//             lognormal: Phi(t - 2s) + (L^2/mu2) Phic(t), t = ln(L/D0)/s,
//                        D0 = d43 e^{-7s^2/2}, mu2 = D0^2 e^{2s^2};
//             mono (s == 0): (L/D)^2 for L < D, else 1.
//             Component weights: v_i / d32_i = v_i e^{s^2} / d43, normalized.
//   Q(c, L)   1 - F, per component directly:
//             lognormal: Phic(t - 2s) - (L^2/mu2) Phic(t)  [guarded, see below]
//             mono: (D - L)(D + L)/D^2 for L < D, else 0   [no cancellation]
//             Guard: with T1 = Phic(t - 2s), the computed difference q has relative
//             error <~ eps * T1 * max(1, t^2) / q (for t > 0 both terms carry ~eps t^2
//             from the rounding of their arguments). If q <= 1e-6 * T1 * max(1, t^2)
//             (fewer than ~27 digits left in quad; happens for s <~ 1e-6 near and above
//             the median, and for s <~ 1e-3 far in the tail) the component is recomputed
//             in cpp_bin_float_50 (eps 1e-50: the loss at s = 1e-12, t <= 1e3 is at most
//             ~15 digits, leaving >= 35); if there q <= 1e-18 * T1 * max(1, t^2), once
//             more in cpp_bin_float_100. Measured against an all-cpp_bin_float_100
//             evaluation over t in [-20, 20]: F relative error <= 1.2e-32 and guarded Q
//             <= 3.9e-28 for every sigma in {1e-12 .. 5} (unguarded quad Q: 4e-19 at
//             sigma = 1e-12).
//   ref_rod(c, n, i)  i-th rod (1-based) of Eq. 24. If 2i - 1 <= n (upper half, long
//             rods) solve Q(L) = (2i-1)/(2n), else F(L) = (2n-2i+1)/(2n); both targets
//             are exact integers in Real divided once (correctly rounded). Bracketed
//             bisection: bracket on u = ln L by expanding doubling steps, bisect on u
//             until the bracket is < 2^-10 wide, then bisect on L until the two ends are
//             adjacent Reals (~125 F or Q evaluations). The end with the smaller
//             residual is correctly rounded to double. Throws std::invalid_argument on
//             bad inputs, std::runtime_error if a result is not a finite normal double.
//   ref_rods(c, n[, threads])  all n rods (descending); intended for small n.
//   ref_pack(rods, f)  docs/algorithm.md section 2 in long double with a
//             std::priority_queue<long double> of gap sizes; the rod sum and the line
//             length (L1 (1 + f) plus every widening L (1 + 2f) - g) are
//             Neumaier-compensated long double sums. Returns phi = sum(rods) / length.
//             Memory ~16 bytes per rod (the heap ends with n gaps).
//   ref_phi(c, n)  ref_pack(ref_rods(c, n)).
//
// Validation (throwaway drivers, not part of the test suite):
//   - ref_rod_real vs the same bisection run entirely in cpp_bin_float_100
//     (ref_rod_real_t<Real100>): max relative difference 1.4e-32 over 608 rods
//     (single lognormal sigma 0..5 with d43 1e-9, 1, 1e9; mixtures with ratio 1e6,
//     volume shares 1e-12, sigma 0..3; n in {1, 2, 3, 16000, 1e9}, i at both ends and
//     the median).
//   - phi(N = 16000) for sigma = 0, 0.5, 1: 0.643485469176955, 0.707259088813773,
//     0.801351148959695 (docs/algorithm.md section 3: ...177, ...814, ...960; |diff| <= 3.1e-13).
//   - N = 1: phi = 1/(1 + f) to all long double digits; mono rods equal the
//     correctly rounded D * sqrt(target) exactly (d 1e-9..1e9, n up to 1e9).
//   - Cost (one core): ~2.3 ms per lognormal rod (~125 evaluations, 2 erfc each),
//     0.08 ms per mono rod, ~20 ms for sigma <~ 1e-6 upper-half rods (guard);
//     ref_rods(n = 16000) ~ 37 s single-thread for sigma = 0.5.
#pragma once

#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/erf.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>

#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <queue>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <vector>

namespace rcref {

namespace mp = boost::multiprecision;

using Real = mp::cpp_bin_float_quad;     // 113-bit significand, 34 digits
using Real50 = mp::cpp_bin_float_50;     // guard level 1
using Real100 = mp::cpp_bin_float_100;   // guard level 2

struct Comp {
    double d43, sigma, volume;
};

namespace detail {

inline void check_comps(const std::vector<Comp>& c) {
    if (c.empty()) throw std::invalid_argument("rcref: no components");
    bool any = false;
    for (const Comp& k : c) {
        if (!(std::isfinite(k.d43) && k.d43 > 0.0)) throw std::invalid_argument("rcref: d43 must be finite and > 0");
        if (!(std::isfinite(k.sigma) && k.sigma >= 0.0)) throw std::invalid_argument("rcref: sigma must be finite and >= 0");
        if (!(std::isfinite(k.volume) && k.volume >= 0.0)) throw std::invalid_argument("rcref: volume must be finite and >= 0");
        if (k.volume > 0.0) any = true;
    }
    if (!any) throw std::invalid_argument("rcref: total volume is 0");
}

// Standard normal upper tail Phic(x) = erfc(x / sqrt 2) / 2 and Phi(x) = Phic(-x).
template <class T>
T Phic(const T& x) {
    return boost::math::erfc(T(x * boost::math::constants::one_div_root_two<T>())) / 2;
}
template <class T>
T Phi(const T& x) {
    return Phic<T>(T(-x));
}

// Normalized surface weights w_i = (v_i / d32_i) / sum_j (v_j / d32_j), d32 = d43 e^{-s^2}.
template <class T>
std::vector<T> weights(const std::vector<Comp>& c) {
    std::vector<T> w(c.size());
    T sum = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
        T s = c[k].sigma;
        w[k] = T(c[k].volume) * exp(T(s * s)) / T(c[k].d43);
        sum += w[k];
    }
    for (T& x : w) x /= sum;
    return w;
}

// Per-component constants in type T: number median D0 = d43 e^{-7 s^2 / 2}
// (Eq. 12/32) and e2 = e^{-2 s^2} = D0^2 / mu2.
template <class T>
struct KConst {
    T D0, e2;
    explicit KConst(const Comp& k) {
        T s = k.sigma;
        D0 = T(k.d43) * exp(T(-T(7) * s * s / 2));
        e2 = exp(T(-2 * s * s));
    }
};

// Lognormal pieces at L for one component: t = ln(L/D0)/s and r = L^2/mu2, in type T.
template <class T>
void lognormal_t_r(const Comp& k, const KConst<T>& kc, const T& L, T& t, T& r) {
    T s = k.sigma;
    T y = L / kc.D0;
    t = log(y) / s;  // ln(L/D0) with absolute error ~ eps (not eps * |ln L|)
    r = y * y * kc.e2;
}

template <class T>
T F_one(const Comp& k, const KConst<T>& kc, const T& L) {
    if (k.sigma == 0.0) {
        T D = k.d43;
        if (L < D) {
            T q = L / D;
            return q * q;
        }
        return T(1);
    }
    T t, r;
    lognormal_t_r(k, kc, L, t, r);
    T s = k.sigma;
    T a = Phi<T>(T(t - 2 * s));
    T b = Phic<T>(t);
    if (b != 0) b *= r;
    return a + b;
}

template <class T>
struct next_precision {
    using type = void;
};
template <>
struct next_precision<Real> {
    using type = Real50;
};
template <>
struct next_precision<Real50> {
    using type = Real100;
};

template <class T>
T Q_one(const Comp& k, const KConst<T>& kc, const T& L) {
    if (k.sigma == 0.0) {
        T D = k.d43;
        if (L < D) return (D - L) * (D + L) / (D * D);
        return T(0);
    }
    T t, r;
    lognormal_t_r(k, kc, L, t, r);
    T s = k.sigma;
    T a = Phic<T>(T(t - 2 * s));  // the larger term
    if (a == 0) return T(0);      // true value < a, below the exponent range
    T b = Phic<T>(t);
    if (b != 0) b *= r;
    T q = a - b;
    // Cancellation guard: the relative error of q is ~ eps * (1 + t^2) * a / q
    // (for t > 0, a and b each carry ~ eps * t^2 from the rounding of their arguments).
    using Next = typename next_precision<T>::type;
    if constexpr (!std::is_void<Next>::value) {
        const T lim = std::is_same<T, Real>::value ? T(1e-6) : T(1e-18);
        if (!(q > lim * a * (t > 0 ? T(1 + t * t) : T(1)))) return static_cast<T>(Q_one<Next>(k, KConst<Next>(k), Next(L)));
    }
    return q > 0 ? q : T(0);
}

// Per-distribution constants in type T: surface weights and component constants.
template <class T>
struct Prep {
    std::vector<T> w;
    std::vector<KConst<T>> kc;
    explicit Prep(const std::vector<Comp>& c) : w(weights<T>(c)) {
        for (const Comp& k : c) kc.emplace_back(k);
    }
};

template <class T>
T F_mix(const std::vector<Comp>& c, const Prep<T>& p, const T& L) {
    T sum = 0;
    for (std::size_t k = 0; k < c.size(); ++k)
        if (p.w[k] != 0) sum += p.w[k] * F_one<T>(c[k], p.kc[k], L);
    return sum;
}
template <class T>
T Q_mix(const std::vector<Comp>& c, const Prep<T>& p, const T& L) {
    T sum = 0;
    for (std::size_t k = 0; k < c.size(); ++k)
        if (p.w[k] != 0) sum += p.w[k] * Q_one<T>(c[k], p.kc[k], L);
    return sum;
}

// Correct rounding of a Real to double (does not rely on the conversion's rounding mode).
inline double to_double_nearest(const Real& x) {
    double d = static_cast<double>(x);
    double best = d;
    Real err = abs(Real(d) - x);
    for (double cand : {std::nextafter(d, -std::numeric_limits<double>::infinity()),
                        std::nextafter(d, std::numeric_limits<double>::infinity())}) {
        Real e = abs(Real(cand) - x);
        if (e < err) {
            err = e;
            best = cand;
        }
    }
    return best;
}

}  // namespace detail

// Rod CDF (Eq. 25) and its complement, in Real. L > 0 (L <= 0 gives F = 0, Q = 1).
inline Real F(const std::vector<Comp>& c, const Real& L) {
    detail::check_comps(c);
    if (!(L > 0)) return Real(0);
    return detail::F_mix<Real>(c, detail::Prep<Real>(c), L);
}
inline Real Q(const std::vector<Comp>& c, const Real& L) {
    detail::check_comps(c);
    if (!(L > 0)) return Real(1);
    return detail::Q_mix<Real>(c, detail::Prep<Real>(c), L);
}

namespace detail {
// The i-th rod (1-based, i = 1 the longest) of Eq. 24 in type T: bracketed bisection,
// the result is within one ulp (of T) of the root.
template <class T>
T solve_rod(const std::vector<Comp>& c, std::int64_t n, std::int64_t i) {
    check_comps(c);
    if (n < 1) throw std::invalid_argument("rcref: n must be >= 1");
    if (i < 1 || i > n) throw std::invalid_argument("rcref: i must be in 1..n");
    const Prep<T> p(c);
    const bool upper = (2 * i - 1) <= n;  // long rods: solve the upper tail
    const T target = upper ? T(2 * i - 1) / T(2 * n) : T(2 * n - 2 * i + 1) / T(2 * n);

    // g(L) increasing in L, root at the rod.
    auto g = [&](const T& L) -> T {
        return upper ? T(target - Q_mix<T>(c, p, L)) : T(F_mix<T>(c, p, L) - target);
    };

    // Bracket on u = ln L, starting from the component diameters.
    T ulo = log(T(c[0].d43)), uhi = ulo;
    for (const Comp& k : c) {
        T u = log(T(k.d43));
        if (u < ulo) ulo = u;
        if (u > uhi) uhi = u;
    }
    T Llo = exp(ulo), Lhi = exp(uhi);
    T glo = g(Llo), ghi = g(Lhi);
    T step = 1;
    for (int it = 0; !(glo < 0); ++it) {
        if (it > 30) throw std::runtime_error("rcref: cannot bracket rod from below");
        uhi = ulo; Lhi = Llo; ghi = glo;
        ulo -= step; step *= 2;
        Llo = exp(ulo); glo = g(Llo);
    }
    step = 1;
    for (int it = 0; !(ghi > 0); ++it) {
        if (it > 30) throw std::runtime_error("rcref: cannot bracket rod from above");
        ulo = uhi; Llo = Lhi; glo = ghi;
        uhi += step; step *= 2;
        Lhi = exp(uhi); ghi = g(Lhi);
    }
    // Stage 1: bisection on ln L down to a bracket narrower than 2^-10 (relative ~1e-3).
    const T ustop = ldexp(T(1), -10);
    while (uhi - ulo > ustop) {
        T um = (ulo + uhi) / 2;
        T Lm = exp(um);
        T gm = g(Lm);
        if (gm == 0) return Lm;
        if (gm < 0) { ulo = um; Llo = Lm; glo = gm; }
        else { uhi = um; Lhi = Lm; ghi = gm; }
    }
    // Stage 2: bisection on L until the ends are adjacent values of T (full precision).
    for (int it = 0; it < 400; ++it) {
        T Lm = (Llo + Lhi) / 2;
        if (!(Lm > Llo && Lm < Lhi)) break;
        T gm = g(Lm);
        if (gm == 0) return Lm;
        if (gm < 0) { Llo = Lm; glo = gm; }
        else { Lhi = Lm; ghi = gm; }
    }
    return (-glo <= ghi) ? Llo : Lhi;
}
}  // namespace detail

// ref_rod_real: the rod in Real. ref_rod_real_t<T>: the same solver in another type
// (e.g. Real100, for checking this reference; slow: ~0.3 s per rod).
template <class T>
T ref_rod_real_t(const std::vector<Comp>& c, std::int64_t n, std::int64_t i) {
    return detail::solve_rod<T>(c, n, i);
}
inline Real ref_rod_real(const std::vector<Comp>& c, std::int64_t n, std::int64_t i) {
    return detail::solve_rod<Real>(c, n, i);
}

// The rod correctly rounded to double.
inline double ref_rod(const std::vector<Comp>& c, std::int64_t n, std::int64_t i) {
    Real L = ref_rod_real(c, n, i);
    double d = detail::to_double_nearest(L);
    if (!std::isfinite(d) || !(d >= std::numeric_limits<double>::min()))
        throw std::runtime_error("rcref: rod outside the normal double range");
    return d;
}

// All n rods, longest first. threads > 1 splits the indices (results do not depend on it).
inline std::vector<double> ref_rods(const std::vector<Comp>& c, std::int64_t n, unsigned threads = 1) {
    detail::check_comps(c);
    if (n < 1) throw std::invalid_argument("rcref: n must be >= 1");
    std::vector<double> rods(static_cast<std::size_t>(n));
    if (threads <= 1) {
        for (std::int64_t i = 1; i <= n; ++i) rods[static_cast<std::size_t>(i - 1)] = ref_rod(c, n, i);
        return rods;
    }
    std::vector<std::exception_ptr> errs(threads);
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            try {
                for (std::int64_t i = 1 + t; i <= n; i += threads) rods[static_cast<std::size_t>(i - 1)] = ref_rod(c, n, i);
            } catch (...) {
                errs[t] = std::current_exception();
            }
        });
    for (auto& th : pool) th.join();
    for (auto& e : errs)
        if (e) std::rethrow_exception(e);
    return rods;
}

namespace detail {
// Neumaier (improved Kahan) compensated sum in long double.
struct NeumaierLD {
    long double s = 0.0L, comp = 0.0L;
    void add(long double x) {
        long double t = s + x;
        if (std::fabs(s) >= std::fabs(x)) comp += (s - t) + x;
        else comp += (x - t) + s;
        s = t;
    }
    long double value() const { return s + comp; }
};
}  // namespace detail

// docs/algorithm.md section 2: rods (non-increasing, > 0) placed longest first into the
// largest gap of a periodic line; gap >= f * shorter rod. Returns phi.
inline long double ref_pack(const std::vector<double>& rods, long double f = 0.7654L) {
    if (rods.empty()) throw std::invalid_argument("rcref: no rods");
    if (!(f >= 0)) throw std::invalid_argument("rcref: f must be >= 0");
    for (std::size_t k = 0; k < rods.size(); ++k) {
        if (!(std::isfinite(rods[k]) && rods[k] > 0.0)) throw std::invalid_argument("rcref: rods must be finite and > 0");
        if (k > 0 && rods[k] > rods[k - 1]) throw std::invalid_argument("rcref: rods must be non-increasing");
    }
    std::priority_queue<long double> gaps;
    detail::NeumaierLD rodsum, line;
    const long double L1 = rods[0];
    rodsum.add(L1);
    line.add(L1 * (1.0L + f));
    gaps.push(f * L1);
    for (std::size_t k = 1; k < rods.size(); ++k) {
        const long double L = rods[k];
        rodsum.add(L);
        const long double g = gaps.top();
        gaps.pop();
        const long double need = L * (1.0L + 2.0L * f);
        if (g >= need) {
            gaps.push(f * L);
            gaps.push(g - L - f * L);
        } else {
            line.add(need - g);
            gaps.push(f * L);
            gaps.push(f * L);
        }
    }
    return rodsum.value() / line.value();
}

// Convenience: phi of the n reference rods.
inline long double ref_phi(const std::vector<Comp>& c, std::int64_t n, unsigned threads = 1, long double f = 0.7654L) {
    return ref_pack(ref_rods(c, n, threads), f);
}

}  // namespace rcref
