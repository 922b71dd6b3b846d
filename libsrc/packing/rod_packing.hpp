// SPDX-License-Identifier: MIT
// The pipeline of the RP estimate: distribution -> rod CDF -> rods -> packer
// -> phi (docs/algorithm.md sections 1-2).
#pragma once

#include <cstdint>

#include "distribution/distribution.hpp"
#include "common/status.hpp"

namespace rcpack {

class PlanCache;

// The n rods of Eq. 24 in the caller's units, non-increasing. out_of_range
// (before anything is written) if rods would leave the normal double range.
// cache: d's kept plans (rod_plan.hpp), or null.
Status rods_of(const Distribution& d, std::int64_t n, double* rods, PlanCache* cache = nullptr) noexcept;

// phi_RP with n rods and gap fraction f. Rods are streamed in batches into
// the packer, never stored. work: as in Packer::init (null: allocate);
// cache: as for rods_of.
Status phi_of(const Distribution& d, std::int64_t n, double f, double& phi, double* work = nullptr,
              PlanCache* cache = nullptr) noexcept;

}  // namespace rcpack
