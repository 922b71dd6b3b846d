// SPDX-License-Identifier: MIT
#include "distribution/distribution.hpp"

#include <algorithm>
#include <new>
#include <utility>

namespace rcpack {

Status Distribution::add(const Component& given) noexcept {
    Component c = given;
    const Status s = validate(c);
    if (s != Status::ok) return s;
    const Shape& k = *c.shape;
    for (const Component& o : components_) {
        // Two lognormals: the ratio of their d43. Other kinds: of the extreme sizes.
        const double ratio = std::max(k.size_hi(), o.shape->size_hi()) / std::min(k.size_lo(), o.shape->size_lo());
        if (!(ratio <= kDiameterRatioMax)) return Status::out_of_range;
    }
    try {
        components_.push_back(std::move(c));  // strong guarantee: unchanged on failure
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    return Status::ok;
}

}  // namespace rcpack
