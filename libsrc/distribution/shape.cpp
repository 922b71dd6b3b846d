// SPDX-License-Identifier: MIT
// The shared part of every component kind of shape.hpp: the bracket
// searches of the smooth kinds, the surface weight from d32, the number per
// volume from mu3, the log-width from d43 and d32. Each kind is a file of its own: shape_lognormal.cpp
// (lognormal and monodisperse), shape_classes.cpp (tables and power laws),
// shape_sample.cpp, shape_rosin_rammler.cpp, shape_gaussian.cpp.
#include "distribution/shape.hpp"

#include <algorithm>
#include <cmath>

namespace rcpack {

// ---- Bracket searches shared by the smooth shapes --------------------------

double Shape::lower_bound(double p) const {
    double L = ref_;
    for (int i = 0; i < 4000 && !(eval(L, false, 1.0).value <= 0.5 * p); ++i) L *= 0.0625;
    return L;
}

double Shape::upper_bound(double q) const {
    double L = ref_;
    for (int i = 0; i < 4000 && !(eval(L, true, 1.0).value <= 0.5 * q); ++i) L *= 4.0;
    return L;
}

// ---- What the kinds without closed forms of their own share ----------------

long double Shape::value_ld(double, bool) const { return std::nanl(""); }

double Shape::log_surface_weight(double v, int e) const { return std::log(v) - std::log(std::ldexp(d32_, -e)); }

long double Shape::surface_weight_ld(double v, int e) const {
    return v / static_cast<long double>(std::ldexp(d32_, -e));
}

double Shape::log_number_per_volume(double v, int e) const {
    if (!number_finite()) return HUGE_VAL;
    // ln(mu3 in units of 2^e) = ln(mu3 in units of 2^exp2()) + 3 (exp2() - e) ln 2.
    return std::log(v) - (log_mu3_ + 3.0 * (exp2_ - e) * 0.69314718055994530942);
}

double Shape::log_width() const { return std::sqrt(std::max(0.0, std::log(d43_ / d32_))); }

}  // namespace rcpack
