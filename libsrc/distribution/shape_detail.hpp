// What the component kinds of shape.hpp share inside libsrc: argument
// checks, the exception guard of their make_* functions, and the Eval of a
// kind that gives no derivatives in ln L.
#pragma once

#include <cmath>
#include <limits>
#include <new>

#include "common/status.hpp"
#include "distribution/shape.hpp"

namespace rcpack::shape_detail {

inline bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

// Value and density (each already times the weight) with the interval
// (lo, hi) where F is analytic; d2x and d3x NaN: not given.
inline Shape::Eval without_derivatives(double value, double density, double lo = 0.0, double hi = HUGE_VAL) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    return {value, density, nan, nan, lo, hi};
}

// Runs f, turning an escaping exception into a status (the make_* functions
// are noexcept).
template <class F>
Status guard(F&& f) noexcept {
    try {
        return f();
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    } catch (...) {
        return Status::internal_error;
    }
}

}  // namespace rcpack::shape_detail
