// SPDX-License-Identifier: MIT
// A size distribution: an ordered list of components (Eq. 14). Adding is
// all-or-nothing: a rejected component leaves the distribution unchanged.
#pragma once

#include <vector>

#include "distribution/component.hpp"
#include "common/status.hpp"

namespace rcpack {

class Distribution {
public:
    // Validates c (validate: gives a component stated by d43 and sigma its
    // lognormal kind), and that its d43 (its sizes, for the kinds other than
    // the lognormal) is within kDiameterRatioMax of every component already
    // present; may report out_of_memory. Every component kept has its kind.
    Status add(const Component& c) noexcept;

    const std::vector<Component>& components() const { return components_; }

private:
    std::vector<Component> components_;
};

}  // namespace rcpack
