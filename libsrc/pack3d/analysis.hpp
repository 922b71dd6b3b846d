// SPDX-License-Identifier: MIT
// Contact analysis of a packing (positions in a periodic cube, radii), for
// the output of pack() or any other: contacts, rattlers, the mean contact
// number of the non-rattlers, and Steinhardt's bond-orientational order Q6.
//
// Definitions:
//  - The gap of a pair is (|r_ij| - (r_i + r_j)) / (r_i + r_j) (relative to
//    the contact distance); a contact is a pair whose gap is below
//    gap_tolerance (1e-9 suits packings at p = 1e12, where the gaps of
//    contacts are of order 1e-12 and those of other pairs far larger).
//  - Rattlers: spheres with fewer than 4 (d + 1) contacts, removed one
//    after the other with their contacts until every sphere left has 4 or
//    more among those left.
//  - Mean contact number Z: 2 (contacts among non-rattlers) / non-rattlers
//    (about 6 for a jammed packing of frictionless monodisperse spheres).
//  - Q6 = sqrt(4 pi / 13 sum_m |<Y_6m>|^2), <.> the mean over bonds, a bond
//    a pair with |r_ij| < cutoff (r_i + r_j) (cutoff 1 + gap_tolerance: the
//    contacts; about 1.2: near neighbours). 0.5745 for FCC, 0.3536 for
//    simple cubic, near 0 (order bonds^-1/2) for a random packing.
#pragma once

#include <cstdint>

#include "common/status.hpp"

namespace rcpack::pack3d {

struct ContactStats {
    std::int64_t contacts = 0;   // pairs in contact, all spheres
    std::int64_t rattlers = 0;
    double mean_contacts = 0.0;  // Z of the non-rattlers (0 if all rattle)
    double mean_contacts_all = 0.0;  // 2 contacts / n
    double max_overlap = 0.0;    // largest -gap over all pairs (<= 0: no overlap)
};

// positions 3n in the periodic cube of side box; radii n. rattler (n
// entries, or null) is set to 1 for rattlers, 0 for the others.
// null_pointer, n_out_of_range (n < 2), invalid_value (box, a radius or
// gap_tolerance not finite and > 0, a radius above box/4), out_of_memory.
Status contact_stats(std::int64_t n, double box, const double* positions, const double* radii, double gap_tolerance,
                     ContactStats* stats, std::uint8_t* rattler = nullptr) noexcept;

// Global Q6 over the bonds (see above) between spheres not excluded
// (exclude: n entries, non-zero to leave a sphere out, e.g. the rattlers;
// or null). q6 = 0 and bonds = 0 if there is no bond. Statuses as above
// (cutoff not finite and > 0: invalid_value).
Status q6_global(std::int64_t n, double box, const double* positions, const double* radii, double cutoff,
                 const std::uint8_t* exclude, double* q6, std::int64_t* bonds) noexcept;

}  // namespace rcpack::pack3d
