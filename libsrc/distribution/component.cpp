#include "distribution/component.hpp"

#include <algorithm>
#include <cmath>

namespace rcpack {

Status validate(const Component& c) {
    if (!std::isfinite(c.volume) || !(c.volume >= 0.0)) return Status::invalid_value;
    if (c.shape) return Status::ok;
    if (!std::isfinite(c.d43) || !(c.d43 > 0.0)) return Status::invalid_value;
    if (!std::isfinite(c.sigma) || !(c.sigma >= 0.0)) return Status::invalid_value;
    if (c.sigma > kSigmaMax) return Status::out_of_range;
    return Status::ok;
}

Component shape_component(ShapePtr shape, double volume) {
    const double d43 = shape->d43(), d32 = shape->d32();
    const double sigma = std::sqrt(std::max(0.0, std::log(d43 / d32)));
    return Component{d43, sigma, volume, std::move(shape)};
}

}  // namespace rcpack
