// Rod generation by quantile inversion (Eq. 24): L_i = F^-1((2n-2i+1)/(2n)),
// produced one at a time, longest first, so that a consumer (the packer)
// needs no array of all rods. Targets in the upper half are solved in
// upper-tail form Q(L) = (2i-1)/(2n) (ALGORITHM.md section 1).
#pragma once

#include <cstdint>

#include "rod_cdf.hpp"
#include "status.hpp"

namespace rcpack {

class RodGenerator {
public:
    // cdf must outlive the generator. 1 <= n <= kMaxRods.
    RodGenerator(const RodCdf& cdf, std::int64_t n);

    // Writes the next rod (in units of cdf.scale()) to L. Rods come out
    // non-increasing. Status::internal_error if the bracketed solver fails.
    Status next(double& L);

    std::int64_t produced() const { return i_; }

    // One quantile: the L in (0, hi] with Q(L) = target (upper) or F(L) =
    // target (!upper), solved by halving down from hi to a bracket, then
    // TOMS 748 until the bracket is one or two ulps wide. floor bounds the
    // search below (F(floor) <= target).
    static Status quantile(const RodCdf& cdf, bool upper, double target, double hi, double floor,
                           double& L);

private:
    const RodCdf& cdf_;
    std::int64_t n_;
    std::int64_t i_ = 0;   // rods produced so far
    double prev_;          // last rod (upper bracket for the next)
    double floor_;         // L with F(L) <= 1/(2n): lower bracket limit
};

constexpr std::int64_t kMaxRods = std::int64_t(1) << 40;

}  // namespace rcpack
