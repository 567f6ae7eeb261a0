// SPDX-License-Identifier: GPL-3.0-or-later
// NeighbourWatch: a particle losing all its neighbours between two searches, and a neighbour count
// exploding, are reported with the particle and the count; ordinary changes are not.
#include "sph/NeighbourWatch.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

using namespace era;

namespace {

/// The counts as check() takes them.
std::vector<Index> counts(const std::vector<Index>& c) { return c; }

}  // namespace

TEST(NeighbourWatch, theFirstSearchSetsTheReferences) {
    NeighbourWatch watch;
    std::vector<std::int64_t> previous(4, 0);
    EXPECT_FALSE(watch.check(counts({0, 8, 8, 4}), previous));  // a lone particle at the start is no loss
    EXPECT_EQ(previous, (std::vector<std::int64_t>{0, 8, 8, 4}));
}

TEST(NeighbourWatch, aParticleThatLosesAllItsNeighboursIsReported) {
    NeighbourWatch watch;
    std::vector<std::int64_t> previous(4, 0);
    watch.check(counts({8, 8, 8, 4}), previous);
    EXPECT_FALSE(watch.check(counts({8, 7, 6, 1}), previous));  // thinning out is not
    EXPECT_FALSE(watch.check(counts({8, 7, 6, 0}), previous));  // nor losing the last of 1
    watch.check(counts({8, 7, 6, 3}), previous);
    const auto found = watch.check(counts({8, 7, 0, 3}), previous);
    ASSERT_TRUE(found);
    EXPECT_EQ(found->particle, 2);
    EXPECT_EQ(found->field, "neighbours");
    EXPECT_EQ(found->value, "0");
    EXPECT_NE(found->detail.find("it had 6 at the previous neighbour search"), std::string::npos) << found->detail;
}

TEST(NeighbourWatch, anExplodingCountIsReported) {
    NeighbourWatch watch({.growthLimit = 10});
    std::vector<std::int64_t> previous(3, 0);
    watch.check(counts({5, 6, 5}), previous);
    EXPECT_FALSE(watch.check(counts({5, 60, 5}), previous));  // 10 x the largest at the start
    const auto found = watch.check(counts({5, 61, 5}), previous);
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

// The counts are those of the pairs within the support, |x_i - x_j| < support * max(h_i, h_j),
// ghosts included, whatever the list's skin: the brute force's count without a skin.
TEST(NeighbourWatch, countsThePairsWithinTheSupportNotTheListedOnes) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<Real> u(0, 1);
    const Index n = 1200, nOwned = 900;
    std::vector<Dim<2>::Vector> x(n);
    std::vector<Real> h(n);
    for (Index i = 0; i < n; ++i) {
        x[i] = {u(rng), u(rng)};
        h[i] = 0.02 * std::pow(8.0, u(rng));  // over a factor 8
    }
    const Real support = 2;
    const auto reference = bruteForceNeighbours<2>(x, h, support, 0, nOwned);
    std::vector<std::vector<Index>> perSkin;
    for (const Real skin : {0.0, 0.1, 0.5}) {
        NeighbourList<2> list({.skinFraction = skin});
        list.build(x, h, support, nOwned);
        std::vector<std::int64_t> previous(nOwned, 0);
        NeighbourWatch watch;
        EXPECT_FALSE(watch.check(list, x, h, support, previous));
        perSkin.push_back(watch.counts());
        const auto listed = static_cast<Index>(list.neighbours().size());
        const Index inSupport = std::accumulate(perSkin.back().begin(), perSkin.back().end(), Index(0));
        if (skin > 0) {
            EXPECT_GT(listed, inSupport) << "skin " << skin << ": the list holds more than the support";
        } else {
            EXPECT_EQ(listed, inSupport);
        }
    }
    ASSERT_EQ(perSkin[0].size(), static_cast<std::size_t>(nOwned));
    std::size_t within = 0;
    for (Index i = 0; i < nOwned; ++i) {
        ASSERT_EQ(perSkin[0][i], static_cast<Index>(reference[i].size())) << "particle " << i;
        within += reference[i].size();
    }
    EXPECT_GT(within, 10u * nOwned);
    EXPECT_EQ(perSkin[1], perSkin[0]);
    EXPECT_EQ(perSkin[2], perSkin[0]);

    // Positions or h that are not the list's are an error.
    NeighbourList<2> list;
    list.build(x, h, support, nOwned);
    NeighbourWatch watch;
    std::vector<std::int64_t> previous(nOwned, 0);
    auto fewer = x;
    fewer.pop_back();
    EXPECT_THROW(watch.check(list, fewer, h, support, previous), Error);
}
