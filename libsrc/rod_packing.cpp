#include "rod_packing.hpp"

#include <cfloat>
#include <cmath>

#include "packer.hpp"
#include "rod_cdf.hpp"
#include "rod_generator.hpp"

namespace rcpack {

namespace {
Status check_n(std::int64_t n) {
    return n >= 1 && n <= kMaxRods ? Status::ok : Status::n_out_of_range;
}
}  // namespace

Status rods_of(const Distribution& d, std::int64_t n, double* rods) noexcept {
    if (const Status s = check_n(n); s != Status::ok) return s;
    RodCdf cdf;
    if (const Status s = RodCdf::build(d, cdf); s != Status::ok) return s;
    // The longest and shortest rods decide whether all fit in the caller's
    // units (rods are monotone); check before writing anything.
    const double q = 0.5 / static_cast<double>(n);
    const double ub = cdf.upper_bound(q), lb = cdf.lower_bound(q);
    double top, bottom;
    if (const Status s = RodGenerator::quantile(cdf, true, q, ub, lb, top); s != Status::ok) return s;
    if (const Status s = RodGenerator::quantile(cdf, n == 1, n == 1 ? 0.5 : q, ub, lb, bottom);
        s != Status::ok)
        return s;
    if (!(top * cdf.scale() <= DBL_MAX) || !(bottom * cdf.scale() >= DBL_MIN)) return Status::out_of_range;
    RodGenerator gen(cdf, n);
    for (std::int64_t i = 0; i < n; ++i) {
        double L;
        if (const Status s = gen.next(L); s != Status::ok) return s;
        rods[i] = L * cdf.scale();
    }
    return Status::ok;
}

Status phi_of(const Distribution& d, std::int64_t n, double f, double& phi) noexcept {
    if (const Status s = check_n(n); s != Status::ok) return s;
    if (!std::isfinite(f) || !(f >= 0.0)) return Status::invalid_value;
    RodCdf cdf;
    if (const Status s = RodCdf::build(d, cdf); s != Status::ok) return s;
    Packer packer(f);
    if (const Status s = packer.reserve(n); s != Status::ok) return s;
    RodGenerator gen(cdf, n);
    for (std::int64_t i = 0; i < n; ++i) {
        double L;
        if (const Status s = gen.next(L); s != Status::ok) return s;
        packer.add(L);
    }
    const double p = packer.phi();
    if (!(p > 0.0 && p <= 1.0)) return Status::internal_error;
    phi = p;
    return Status::ok;
}

}  // namespace rcpack
