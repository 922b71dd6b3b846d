// SPDX-License-Identifier: MIT
#include "distribution/component.hpp"

#include <cmath>
#include <utility>

namespace rcpack {

Status validate(Component& c) noexcept {
    if (!std::isfinite(c.volume) || !(c.volume >= 0.0)) return Status::invalid_value;
    if (c.shape) return Status::ok;
    return make_lognormal(c.d43, c.sigma, c.shape);
}

Component shape_component(ShapePtr shape, double volume) {
    const double d43 = shape->d43(), sigma = shape->log_width();
    return Component{d43, sigma, volume, std::move(shape)};
}

}  // namespace rcpack
