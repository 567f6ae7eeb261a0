// SPDX-License-Identifier: GPL-3.0-or-later
// NeighbourWatch: a particle losing all its neighbours between two searches, and a neighbour count
// exploding, are reported with the particle and the count; ordinary changes are not.
#include "sph/NeighbourWatch.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

using namespace era;

namespace {

/// CSR offsets of the counts.
std::vector<Index> offsetsOf(const std::vector<Index>& counts) {
    std::vector<Index> offsets{0};
    for (Index c : counts) offsets.push_back(offsets.back() + c);
    return offsets;
}

}  // namespace

TEST(NeighbourWatch, theFirstSearchSetsTheReferences) {
    NeighbourWatch watch;
    std::vector<std::int64_t> previous(4, 0);
    EXPECT_FALSE(watch.check(offsetsOf({0, 8, 8, 4}), previous));  // a lone particle at the start is no loss
    EXPECT_EQ(previous, (std::vector<std::int64_t>{0, 8, 8, 4}));
}

TEST(NeighbourWatch, aParticleThatLosesAllItsNeighboursIsReported) {
    NeighbourWatch watch;
    std::vector<std::int64_t> previous(4, 0);
    watch.check(offsetsOf({8, 8, 8, 4}), previous);
    EXPECT_FALSE(watch.check(offsetsOf({8, 7, 6, 1}), previous));  // thinning out is not
    EXPECT_FALSE(watch.check(offsetsOf({8, 7, 6, 0}), previous));  // nor losing the last of 1
    watch.check(offsetsOf({8, 7, 6, 3}), previous);
    const auto found = watch.check(offsetsOf({8, 7, 0, 3}), previous);
    ASSERT_TRUE(found);
    EXPECT_EQ(found->particle, 2);
    EXPECT_EQ(found->field, "neighbours");
    EXPECT_EQ(found->value, "0");
    EXPECT_NE(found->detail.find("it had 6 at the previous neighbour search"), std::string::npos) << found->detail;
}

TEST(NeighbourWatch, anExplodingCountIsReported) {
    NeighbourWatch watch({.growthLimit = 10});
    std::vector<std::int64_t> previous(3, 0);
    watch.check(offsetsOf({5, 6, 5}), previous);
    EXPECT_FALSE(watch.check(offsetsOf({5, 60, 5}), previous));  // 10 x the largest at the start
    const auto found = watch.check(offsetsOf({5, 61, 5}), previous);
    ASSERT_TRUE(found);
    EXPECT_EQ(found->particle, 1);
    EXPECT_EQ(found->value, "61");
    EXPECT_NE(found->what.find("exploded"), std::string::npos);
    EXPECT_NE(found->detail.find("more than 10 x the largest count at the start, 6"), std::string::npos) << found->detail;
}

TEST(NeighbourWatch, theGrowthLimitMustExceedOne) {
    EXPECT_THROW(NeighbourWatch({.growthLimit = 1}), Error);
    EXPECT_NO_THROW(NeighbourWatch({.growthLimit = 1.5}));
}
