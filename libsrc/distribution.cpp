#include "distribution.hpp"

#include <new>

namespace rcpack {

Status Distribution::add(const Component& c) noexcept {
    const Status s = validate(c);
    if (s != Status::ok) return s;
    for (const Component& o : components_) {
        const double ratio = c.d43 > o.d43 ? c.d43 / o.d43 : o.d43 / c.d43;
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
