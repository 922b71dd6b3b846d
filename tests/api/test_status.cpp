// SPDX-License-Identifier: MIT
// Every status code is produced; a rejected call changes nothing: neither the
// distribution (its phi before and after) nor the caller's outputs.
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>

#include "test_util.hpp"

namespace {
const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();
constexpr double sentinel = 42.0;

TEST(Status, NullPointers) {
    EXPECT_EQ(rcp_dist_create(nullptr), RCP_ENULL);
    EXPECT_EQ(rcp_dist_add_lognormal(nullptr, 1, 0.5, 1), RCP_ENULL);
    EXPECT_EQ(rcp_dist_add_mono(nullptr, 1, 1), RCP_ENULL);
    DistPtr d = make_dist({{1.0, 0.5, 1.0}});
    double rods[4] = {1, 1, 1, 1};
    double phi = sentinel;
    EXPECT_EQ(rcp_rods(nullptr, 4, rods), RCP_ENULL);
    EXPECT_EQ(rcp_rods(d.get(), 4, nullptr), RCP_ENULL);
    EXPECT_EQ(rcp_pack(4, nullptr, 0.7, &phi), RCP_ENULL);
    EXPECT_EQ(rcp_pack(4, rods, 0.7, nullptr), RCP_ENULL);
    EXPECT_EQ(rcp_phi(nullptr, 4, &phi), RCP_ENULL);
    EXPECT_EQ(rcp_phi(d.get(), 4, nullptr), RCP_ENULL);
    EXPECT_EQ(phi, sentinel);
    rcp_dist_destroy(nullptr);  // a no-op
}

TEST(Status, InvalidComponentValuesChangeNothing) {
    DistPtr d = make_dist({{1.0, 0.5, 1.0}, {3.0, 0.0, 0.4}});
    const double before = phi_of(d.get(), 777);
    const std::vector<double> rods_before = rods_of(d.get(), 777);
    const double bad_d43[] = {0.0, -1.0, nan, inf, -inf};
    const double bad_sigma[] = {-1e-300, -1.0, nan, inf};
    const double bad_volume[] = {-1.0, -1e-300, nan, inf};
    for (double x : bad_d43) {
        EXPECT_EQ(rcp_dist_add_lognormal(d.get(), x, 0.5, 1.0), RCP_EINVAL) << x;
        EXPECT_EQ(rcp_dist_add_mono(d.get(), x, 1.0), RCP_EINVAL) << x;
    }
    for (double x : bad_sigma) EXPECT_EQ(rcp_dist_add_lognormal(d.get(), 1.0, x, 1.0), RCP_EINVAL) << x;
    for (double x : bad_volume) {
        EXPECT_EQ(rcp_dist_add_lognormal(d.get(), 1.0, 0.5, x), RCP_EINVAL) << x;
        EXPECT_EQ(rcp_dist_add_mono(d.get(), 1.0, x), RCP_EINVAL) << x;
    }
    // Outside the supported range: valid numbers, but rejected with RCP_ERANGE.
    EXPECT_EQ(rcp_dist_add_lognormal(d.get(), 1.0, RCPACK_SIGMA_MAX * 1.01, 1.0), RCP_ERANGE);
    EXPECT_EQ(rcp_dist_add_mono(d.get(), 3.0 * RCPACK_DIAMETER_RATIO_MAX * 1.01, 1.0), RCP_ERANGE);
    EXPECT_EQ(rcp_dist_add_mono(d.get(), 1.0 / (RCPACK_DIAMETER_RATIO_MAX * 1.01), 1.0), RCP_ERANGE);
    EXPECT_EQ(phi_of(d.get(), 777), before);
    EXPECT_EQ(rods_of(d.get(), 777), rods_before);
    // A component added after failures works as usual.
    EXPECT_EQ(rcp_dist_add_lognormal(d.get(), 2.0, 0.1, 0.3), RCP_SUCCESS);
    EXPECT_NE(phi_of(d.get(), 777), before);
}

TEST(Status, NOutOfRange) {
    DistPtr d = make_dist({{1.0, 0.5, 1.0}});
    double rods[2] = {1.0, 0.5};
    double phi = sentinel;
    for (std::int64_t n : {std::int64_t(0), std::int64_t(-1), std::numeric_limits<std::int64_t>::min(),
                           RCPACK_MAX_RODS + 1, std::numeric_limits<std::int64_t>::max()}) {
        EXPECT_EQ(rcp_rods(d.get(), n, rods), RCP_EN_RANGE) << n;
        EXPECT_EQ(rcp_pack(n, rods, 0.7, &phi), RCP_EN_RANGE) << n;
        EXPECT_EQ(rcp_phi(d.get(), n, &phi), RCP_EN_RANGE) << n;
    }
    EXPECT_EQ(phi, sentinel);
    EXPECT_EQ(rods[0], 1.0);
    EXPECT_EQ(rods[1], 0.5);
}

TEST(Status, OutOfMemoryIsAStatusNotACrash) {
    DistPtr d = make_dist({{1.0, 0.5, 1.0}});
    double phi = sentinel;
    // The gaps of 2^40 rods need 8 TiB.
    EXPECT_EQ(rcp_phi(d.get(), RCPACK_MAX_RODS, &phi), RCP_ENOMEM);
    EXPECT_EQ(phi, sentinel);
}

TEST(Status, EmptyDistribution) {
    DistPtr d = make_dist({});
    double phi = sentinel;
    double rods[3] = {sentinel, sentinel, sentinel};
    EXPECT_EQ(rcp_phi(d.get(), 3, &phi), RCP_EEMPTY);
    EXPECT_EQ(rcp_rods(d.get(), 3, rods), RCP_EEMPTY);
    ASSERT_EQ(rcp_dist_add_lognormal(d.get(), 1.0, 0.5, 0.0), RCP_SUCCESS);  // zero volume only
    EXPECT_EQ(rcp_phi(d.get(), 3, &phi), RCP_EEMPTY);
    EXPECT_EQ(phi, sentinel);
    for (double r : rods) EXPECT_EQ(r, sentinel);
}

TEST(Status, BadRods) {
    double phi = sentinel;
    const double unsorted[] = {1.0, 0.5, 0.6};
    EXPECT_EQ(rcp_pack(3, unsorted, 0.7, &phi), RCP_EUNSORTED);
    for (double x : {nan, inf, -inf, -1.0, -0.0 - 1e-300}) {
        const double rods[] = {1.0, x, 0.0};
        EXPECT_EQ(rcp_pack(3, rods, 0.7, &phi), RCP_EBADROD) << x;
        const double first[] = {x};
        EXPECT_EQ(rcp_pack(1, first, 0.7, &phi), RCP_EBADROD) << x;
    }
    const double zeros[] = {0.0, 0.0};
    EXPECT_EQ(rcp_pack(2, zeros, 0.7, &phi), RCP_EZERORODS);
    const double ok[] = {1.0, 0.5};
    for (double fbad : {nan, inf, -inf, -0.1})
        EXPECT_EQ(rcp_pack(2, ok, fbad, &phi), RCP_EINVAL) << fbad;
    EXPECT_EQ(phi, sentinel);
}

// A valid distribution whose rods would not fit in a double: rcp_rods refuses
// before writing, while phi (scale-free) is still computed. With N = 1e5 the
// longest rod of a lognormal (d43, 1.47) is about 19 d43 (Eq. 24 at 1 - 1/2N).
TEST(Status, RodsOutsideDoubleRange) {
    const std::int64_t n = 100000;
    std::vector<double> rods(n, sentinel);
    DistPtr big = make_dist({{1.5e307, 1.47, 1.0}});
    EXPECT_EQ(rcp_rods(big.get(), n, rods.data()), RCP_ERANGE);
    for (double r : rods) ASSERT_EQ(r, sentinel);
    DistPtr fits = make_dist({{1e305, 1.47, 1.0}});
    EXPECT_EQ(rcp_rods(fits.get(), n, rods.data()), RCP_SUCCESS);
    EXPECT_GT(rods[0], 15 * 1e305);
    DistPtr unit = make_dist({{1.0, 1.47, 1.0}});
    EXPECT_NEAR(phi_of(big.get(), n), phi_of(unit.get(), n), 1e-13);

    // Rods below the normal range (about 1e-300 exp(-47) for sigma = 6).
    double four[4] = {sentinel, sentinel, sentinel, sentinel};
    DistPtr tiny = make_dist({{1e-300, RCPACK_SIGMA_MAX, 1.0}});
    EXPECT_EQ(rcp_rods(tiny.get(), 4, four), RCP_ERANGE);
    for (double r : four) EXPECT_EQ(r, sentinel);
    DistPtr unit6 = make_dist({{1.0, RCPACK_SIGMA_MAX, 1.0}});
    EXPECT_NEAR(phi_of(tiny.get(), 4), phi_of(unit6.get(), 4), 1e-14);
}

TEST(Status, EveryCodeHasADistinctMessage) {
    const int codes[] = {RCP_SUCCESS, RCP_ENULL, RCP_EINVAL, RCP_EN_RANGE, RCP_ENOMEM, RCP_EEMPTY,
                         RCP_EUNSORTED, RCP_EBADROD, RCP_EZERORODS, RCP_ERANGE, RCP_EINTERNAL,
                         RCP_EUNSUPPORTED};
    std::set<std::string> seen;
    for (int c : codes) {
        ASSERT_NE(rcp_strerror(c), nullptr);
        EXPECT_TRUE(seen.insert(rcp_strerror(c)).second) << c;
    }
    for (int c : {1, -99, -1000, 12345, std::numeric_limits<int>::min()}) {
        ASSERT_NE(rcp_strerror(c), nullptr);
        EXPECT_EQ(seen.count(rcp_strerror(c)), 0u) << c;
    }
}

TEST(Status, Version) {
    int a = -1, b = -1, c = -1;
    EXPECT_EQ(rcp_version(&a, &b, &c), RCP_SUCCESS);
    EXPECT_EQ(a, RCPACK_VERSION_MAJOR);
    EXPECT_EQ(b, RCPACK_VERSION_MINOR);
    EXPECT_EQ(c, RCPACK_VERSION_PATCH);
    EXPECT_EQ(rcp_version(nullptr, nullptr, nullptr), RCP_SUCCESS);
}

}  // namespace
