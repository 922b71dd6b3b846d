// The pipeline of the RP estimate: distribution -> rod CDF -> rods -> packer
// -> phi (docs/algorithm.md sections 1-2).
#pragma once

#include <cstdint>

#include "distribution.hpp"
#include "status.hpp"

namespace rcpack {

// The n rods of Eq. 24 in the caller's units, non-increasing. out_of_range
// (before anything is written) if rods would leave the normal double range.
Status rods_of(const Distribution& d, std::int64_t n, double* rods) noexcept;

// phi_RP with n rods and gap fraction f. Rods are streamed in batches into
// the packer, never stored. work: as in Packer::init (null: allocate).
Status phi_of(const Distribution& d, std::int64_t n, double f, double& phi, double* work = nullptr) noexcept;

}  // namespace rcpack
