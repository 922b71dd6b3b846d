// SPDX-License-Identifier: MIT
// White-box test of the order-maintenance list behind rcp_pack_positions
// (libsrc/packing/packer_positions.hpp): after any sequence of insertions the labels
// increase strictly along the list, and the list order is the order of a
// plain reference sequence. The insertion patterns force relabelling (62
// halvings exhaust the label space) to the left and right of the insertion.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "packing/packer_positions.hpp"

namespace {

using rcpack::OrderList;
using Index = OrderList::Index;

// where(i, seq) picks the index after which i is inserted.
template <class Where>
void run_pattern(Index n, Where where) {
    OrderList list(n);
    std::vector<Index> seq = {0};  // the reference order
    std::vector<std::uint64_t> first_label(static_cast<std::size_t>(n));
    bool relabelled = false;
    for (Index i = 1; i < n; ++i) {
        const Index a = where(i, seq);
        list.insert_after(a, i);
        seq.insert(std::find(seq.begin(), seq.end(), a) + 1, i);
        first_label[static_cast<std::size_t>(i)] = list.label(i);
        if (i % 997 == 0 || i == n - 1) {
            Index p = 0, k = 0;
            ASSERT_EQ(list.prev(0), OrderList::kNone);
            for (; p != OrderList::kNone; p = list.next(p), ++k) {
                ASSERT_LT(k, static_cast<Index>(seq.size()));
                ASSERT_EQ(p, seq[static_cast<std::size_t>(k)]) << "after " << i << " insertions";
                const Index q = list.next(p);
                if (q != OrderList::kNone) {
                    ASSERT_LT(list.label(p), list.label(q)) << "after " << i << " insertions";
                    ASSERT_EQ(list.prev(q), p);
                }
                if (p != 0 && list.label(p) != first_label[static_cast<std::size_t>(p)]) relabelled = true;
            }
            ASSERT_EQ(k, i + 1);
        }
    }
    EXPECT_TRUE(relabelled) << "pattern never relabelled: the test does not reach that code";
}

TEST(OrderList, AlwaysAfterHead) {
    run_pattern(20000, [](Index, const std::vector<Index>&) { return Index(0); });
}

TEST(OrderList, AlwaysAfterTheNewest) {
    run_pattern(20000, [](Index i, const std::vector<Index>&) { return i - 1; });
}

// After a fixed rod in the middle: relabelling must move rods on both sides.
TEST(OrderList, AlwaysAfterAMiddleRod) {
    run_pattern(20000, [](Index i, const std::vector<Index>&) { return i <= 100 ? i - 1 : Index(50); });
}

TEST(OrderList, AlternatingAndRandom) {
    std::mt19937_64 rng(7);
    run_pattern(20000, [&](Index i, const std::vector<Index>& seq) {
        if (i % 3 == 0) return seq[seq.size() / 2];
        if (i % 3 == 1) return i - 1;
        return seq[std::uniform_int_distribution<std::size_t>(0, seq.size() - 1)(rng)];
    });
}

}  // namespace
