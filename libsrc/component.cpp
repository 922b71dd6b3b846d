#include "component.hpp"

#include <cmath>

namespace rcpack {

Status validate(const Component& c) {
    if (!std::isfinite(c.d43) || !(c.d43 > 0.0)) return Status::invalid_value;
    if (!std::isfinite(c.sigma) || !(c.sigma >= 0.0)) return Status::invalid_value;
    if (!std::isfinite(c.volume) || !(c.volume >= 0.0)) return Status::invalid_value;
    if (c.sigma > kSigmaMax) return Status::out_of_range;
    return Status::ok;
}

}  // namespace rcpack
