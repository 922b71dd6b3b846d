#include "distribution/distribution.hpp"

#include <algorithm>
#include <new>

namespace rcpack {

Status Distribution::add(const Component& c) noexcept {
    const Status s = validate(c);
    if (s != Status::ok) return s;
    for (const Component& o : components_) {
        // Two lognormals: the ratio of their d43. Shapes: of the extreme sizes.
        const double ratio = std::max(c.size_hi(), o.size_hi()) / std::min(c.size_lo(), o.size_lo());
        if (!(ratio <= kDiameterRatioMax)) return Status::out_of_range;
    }
    try {
        components_.push_back(c);  // strong guarantee: unchanged on failure
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    return Status::ok;
}

}  // namespace rcpack
