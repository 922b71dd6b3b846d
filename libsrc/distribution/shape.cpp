// The shared part of every component kind of shape.hpp: the bracket
// searches of the smooth kinds. Each kind is a file of its own:
// shape_classes.cpp (tables and power laws), shape_sample.cpp,
// shape_rosin_rammler.cpp, shape_gaussian.cpp.
#include "distribution/shape.hpp"

namespace rcpack {

// ---- Bracket searches shared by the smooth shapes --------------------------

double Shape::lower_bound(double p) const {
    double L = ref_;
    for (int i = 0; i < 4000 && !(eval(L, false).value <= 0.5 * p); ++i) L *= 0.0625;
    return L;
}

double Shape::upper_bound(double q) const {
    double L = ref_;
    for (int i = 0; i < 4000 && !(eval(L, true).value <= 0.5 * q); ++i) L *= 4.0;
    return L;
}

}  // namespace rcpack
