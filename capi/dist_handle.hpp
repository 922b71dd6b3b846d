// The one definition of the opaque handle rcp_dist of include/rcpack.h: a
// mixture of components (libsrc/distribution.hpp). Every capi file that
// looks inside a handle includes this.
#pragma once

#include "distribution.hpp"

struct rcp_dist {
    rcpack::Distribution dist;
};
