// SPDX-License-Identifier: MIT
// Free flight of growing spheres in a periodic cube: the time until two
// spheres touch, and until a sphere leaves its bounding sphere (the
// neighbour-list event). Both solve a quadratic in the elapsed time tau in
// the forms that do not cancel (Donev, Torquato & Stillinger, J. Comput.
// Phys. 202, 737 (2005)).
#pragma once

#include <cmath>
#include <limits>

namespace rcpack::pack3d {

constexpr double kNever = std::numeric_limits<double>::infinity();

// d reduced to the nearest periodic image, for a box of side L (inv_l = 1/L),
// for |d| < 2^62 L: rounding half away from zero by a truncating conversion
// (cheaper than floor without SSE4.1).
inline double min_image(double d, double L, double inv_l) {
    const double q = d * inv_l;
    return d - L * static_cast<double>(static_cast<long long>(q + std::copysign(0.5, q)));
}

// x into [0, L).
inline double wrap(double x, double L, double inv_l) {
    x -= L * std::floor(x * inv_l);
    if (x >= L) x -= L;
    if (x < 0.0) x = 0.0;
    return x;
}

// Two spheres: relative position r (of j from i), relative velocity v, contact
// distance sigma now, growing at sigma_dot >= 0. With A = v.v - sigma_dot^2,
// B = r.v - sigma sigma_dot, C = r.r - sigma^2 they touch when
// A tau^2 + 2 B tau + C = 0. B < 0: closing (in the frame of the growing
// contact distance), first root C / (sqrt(D) - B), or now if C <= 0 (touching
// or overlapping by rounding). B >= 0: opening, and back only if the contact
// distance outgrows the relative speed (A < 0), at the far root
// (B + sqrt(D)) / -A (which, just after a collision, C = 0, is 2B/-A).
inline double pair_time_abc(double A, double B, double C) {
    if (B < 0.0) {
        if (C <= 0.0) return 0.0;
        const double D = B * B - A * C;
        if (D < 0.0) return kNever;
        return C / (std::sqrt(D) - B);
    }
    if (A >= 0.0) return kNever;
    const double D = B * B - A * C;
    if (D <= 0.0) return 0.0;  // overlapping and cannot get apart: collide now
    return (B + std::sqrt(D)) / -A;
}
inline double pair_time(double rr, double rv, double vv, double sigma, double sigma_dot) {
    const double B = rv - sigma * sigma_dot;
    const double A = vv - sigma_dot * sigma_dot;
    const double C = rr - sigma * sigma;
    return pair_time_abc(A, B, C);
}

// min_image for |d| < 1.5 L (two coordinates in [0, L) moved apart by less
// than L/2): two comparisons instead of a rounding, selecting (no branches:
// a pair across the box's faces is common enough to mispredict).
inline double near_image(double d, double L) {
    const double h = 0.5 * L;
    const double up = d > h ? L : 0.0;
    const double down = d < -h ? L : 0.0;
    return d - up + down;
}

// pair_time, or kNever when it is certainly no less than bound: for a
// closing pair with A >= 0, sqrt(D) <= -B, so tau >= C / (-2B), and the
// square root and the division are skipped when C >= -2B bound (most
// closing neighbours, once an early event is known); an opening pair comes
// back only if A < 0. The test is one branch, its parts combined without
// branches (| and & of bools): which neighbours pass is close to random, and
// one mispredicted branch per neighbour costs less than three. The _abc
// forms take the coefficients A, B, C (as computed here) instead.
inline double pair_time_below_abc(double A, double B, double C, double bound) {
    const bool may = (A < 0.0) | ((B < 0.0) & (C < -2.0 * B * bound));
    return may ? pair_time_abc(A, B, C) : kNever;
}
inline double pair_time_below(double rr, double rv, double vv, double sigma, double sigma_dot, double bound) {
    const double B = rv - sigma * sigma_dot;
    const double A = vv - sigma_dot * sigma_dot;
    const double C = rr - sigma * sigma;
    return pair_time_below_abc(A, B, C, bound);
}

// pair_time without branches (selects instead, one division and one
// square root always): the same value, faster where the branches of
// pair_time would go either way at random (closing and opening neighbours
// of a caged sphere).
inline double pair_time_select(double rr, double rv, double vv, double sigma, double sigma_dot) {
    const double B = rv - sigma * sigma_dot;
    const double A = vv - sigma_dot * sigma_dot;
    const double C = rr - sigma * sigma;
    const double D = B * B - A * C;
    const double sq = std::sqrt(D > 0.0 ? D : 0.0);
    const bool closing = B < 0.0;
    const double num = closing ? C : B + sq;
    const double den = closing ? sq - B : -A;
    const double tau = num / den;
    const bool now = closing ? C <= 0.0 : D <= 0.0;
    const bool never = closing ? D < 0.0 : A >= 0.0;
    return never && !(closing && now) ? kNever : (now ? 0.0 : tau);
}

// A sphere at offset d from the centre of its bounding sphere, velocity v,
// with room R0 = (bounding radius - sphere radius) now, its radius growing
// at r_dot: the time until the sphere touches the bounding sphere from
// inside, |d + v tau| = R0 - r_dot tau. 0 if it is already there.
inline double escape_time(double dd, double dv, double vv, double room, double r_dot) {
    if (room <= 0.0) return 0.0;
    const double C = dd - room * room;
    if (C >= 0.0) return 0.0;
    const double A = vv - r_dot * r_dot;
    const double B = dv + room * r_dot;
    double D = B * B - A * C;
    if (D < 0.0) D = 0.0;
    // B > 0: -C / (B + sqrt(D)); else (sqrt(D) - B) / A, never if A <= 0 (at
    // rest, not growing). Selected, not branched: the sign of B is random.
    const double sq = std::sqrt(D);
    const bool out = B > 0.0;
    const double tau = (out ? -C : sq - B) / (out ? B + sq : A);
    return out || A > 0.0 ? tau : kNever;
}

}  // namespace rcpack::pack3d
