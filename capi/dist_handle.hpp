// SPDX-License-Identifier: MIT
// The one definition of the opaque handle rcp_dist of include/rcpack.h: a
// mixture of components (libsrc/distribution/distribution.hpp) and the rod plans it keeps
// between calls (libsrc/rods/rod_plan.hpp), dropped whenever a component is
// added. Every capi file that looks inside a handle includes this.
#pragma once

#include "distribution/distribution.hpp"
#include "rods/rod_plan.hpp"

struct rcp_dist {
    rcpack::Distribution dist;
    mutable rcpack::PlanCache plans;  // const handles may be shared by threads: guarded inside

    // Every change of dist goes through here.
    rcpack::Status add(const rcpack::Component& c) noexcept {
        const rcpack::Status s = dist.add(c);
        if (s == rcpack::Status::ok) plans.clear();
        return s;
    }
};
