// What the component kinds of shape.hpp share inside libsrc: argument
// checks and the exception guard of their make_* functions.
#pragma once

#include <cmath>
#include <new>

#include "common/status.hpp"

namespace rcpack::shape_detail {

inline bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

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
