// SPDX-License-Identifier: GPL-3.0-or-later
// spatialOrder, the Hilbert curve and the radix sort behind it.
#include "NeighbourTestPoints.hpp"
#include "core/Error.hpp"
#include "neighbours/HilbertCurve.hpp"
#include "neighbours/NeighbourList.hpp"
#include "neighbours/RadixSort.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>

using namespace era;
using namespace eraTest;

namespace {

template <int D>
void expectHilbertCurveVisitsEveryCellThroughFaceNeighbours(int bits) {
    const std::uint64_t side = std::uint64_t(1) << bits;
    const std::uint64_t cells = std::uint64_t(1) << (D * bits);
    std::vector<typename HilbertCurve<D>::Cell> byIndex(cells);
    std::vector<char> seen(cells, 0);
    for (std::uint64_t c = 0; c < cells; ++c) {
        typename HilbertCurve<D>::Cell cell;
        std::uint64_t code = c;
        for (int d = 0; d < D; ++d) {
            cell[d] = code % side;
            code /= side;
        }
        const std::uint64_t key = HilbertCurve<D>::index(cell, bits);
        ASSERT_LT(key, cells);
        ASSERT_FALSE(seen[key]) << "index " << key << " given twice";
        seen[key] = 1;
        byIndex[key] = cell;
    }
    for (std::uint64_t k = 1; k < cells; ++k) {
        std::uint64_t manhattan = 0;
        for (int d = 0; d < D; ++d)
            manhattan += byIndex[k][d] > byIndex[k - 1][d] ? byIndex[k][d] - byIndex[k - 1][d]
                                                           : byIndex[k - 1][d] - byIndex[k][d];
        ASSERT_EQ(manhattan, 1u) << "Hilbert indices " << k - 1 << " and " << k << " are not face neighbours";
    }
}

TEST(HilbertCurve, isABijectionWhoseConsecutiveCellsShareAFace) {
    expectHilbertCurveVisitsEveryCellThroughFaceNeighbours<2>(1);
    expectHilbertCurveVisitsEveryCellThroughFaceNeighbours<2>(5);
    expectHilbertCurveVisitsEveryCellThroughFaceNeighbours<3>(1);
    expectHilbertCurveVisitsEveryCellThroughFaceNeighbours<3>(4);
    EXPECT_EQ(HilbertCurve<1>::index({12345}, 20), 12345u);
    // The largest orders stay inside 63 bits.
    EXPECT_LT(HilbertCurve<2>::index({(1ull << 31) - 1, 0}, 31), 1ull << 62);
    EXPECT_LT(HilbertCurve<3>::index({(1ull << 21) - 1, (1ull << 21) - 1, 5}, 21), 1ull << 63);
}

TEST(RadixSort, equalsAStableSortForAnyThreadCount) {
    std::mt19937_64 rng(5);
    const int before = omp_get_max_threads();
    for (int bits : {1, 11, 20, 37, 64}) {
        const std::size_t n = 50000;
        std::vector<std::uint64_t> keys(n);
        const std::uint64_t mask = bits == 64 ? ~0ull : (1ull << bits) - 1;
        // Few distinct keys for small bit counts: stability is visible.
        for (auto& k : keys) k = rng() & mask;
        std::vector<Index> order(n);
        std::iota(order.begin(), order.end(), Index(0));
        std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return keys[a] < keys[b]; });
        for (int threads : {1, 2, 3}) {
            omp_set_num_threads(threads);
            auto k = keys;
            std::vector<Index> v(n);
            std::iota(v.begin(), v.end(), Index(0));
            std::vector<std::uint64_t> ks;
            std::vector<Index> vs;
            radixSortPairs(k, v, bits, ks, vs);
            ASSERT_EQ(v, order) << bits << " bits, " << threads << " threads";
            for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(k[i], keys[order[i]]);
        }
    }
    omp_set_num_threads(before);
    std::vector<std::uint64_t> k{3}, ks;
    std::vector<Index> v{0, 1}, vs;
    EXPECT_THROW(radixSortPairs(k, v, 4, ks, vs), Error);
}

template <int D>
Real meanStep(const Points<D>& x, const std::vector<Index>& perm, Index b, Index e) {
    Real sum = 0;
    for (Index k = b + 1; k < e; ++k) sum += (x[perm[k]] - x[perm[k - 1]]).norm();
    return sum / static_cast<Real>(e - b - 1);
}

template <int D>
void expectSpatialOrderIsALocalPermutationOfEachRange(Real maxStepInSpacings) {
    std::mt19937_64 rng(90 + D);
    const Index n = 4000;
    const auto x = uniformPoints<D>(n, rng);
    const std::vector<std::pair<Index, Index>> ranges{{2000, 3800}, {0, 1500}, {1500, 1500}};
    const Real spacing = std::pow(1.0 / n, 1.0 / D);
    const auto perm = NeighbourList<D>::spatialOrder(x, ranges, spacing);

    ASSERT_EQ(perm.size(), static_cast<std::size_t>(n));
    auto sorted = perm;
    std::sort(sorted.begin(), sorted.end());
    std::vector<Index> identity(n);
    std::iota(identity.begin(), identity.end(), Index(0));
    EXPECT_EQ(sorted, identity) << "not a permutation";
    for (Index k = 0; k < n; ++k) {
        const bool inFirst = k < 1500, inSecond = k >= 2000 && k < 3800;
        if (inFirst) EXPECT_TRUE(perm[k] >= 0 && perm[k] < 1500) << k;
        else if (inSecond) EXPECT_TRUE(perm[k] >= 2000 && perm[k] < 3800) << k;
        else EXPECT_EQ(perm[k], k) << "particle outside every range moved";
    }
    for (auto [b, e] : {std::pair<Index, Index>{0, 1500}, {2000, 3800}}) {
        const Real before = meanStep<D>(x, identity, b, e);
        const Real after = meanStep<D>(x, perm, b, e);
        const Real rangeSpacing = std::pow(1.0 / static_cast<Real>(e - b), 1.0 / D);  // of this range
        std::printf("[ spatialOrder %dD ] range [%ld, %ld): mean distance between consecutive particles "
                    "%.4f -> %.4f (mean spacing %.4f)\n",
                    D, static_cast<long>(b), static_cast<long>(e), before, after, rangeSpacing);
        EXPECT_GT(before, 0.3);  // random order: a fair fraction of the box
        EXPECT_LT(after, maxStepInSpacings * rangeSpacing);
    }
    // A particle set of one or no particle, and the error cases.
    EXPECT_EQ(NeighbourList<D>::spatialOrder(x, {}, spacing), identity);
    EXPECT_THROW(NeighbourList<D>::spatialOrder(x, {{0, 10}, {5, 20}}, spacing), Error);
    EXPECT_THROW(NeighbourList<D>::spatialOrder(x, {{0, n + 1}}, spacing), Error);
    EXPECT_THROW(NeighbourList<D>::spatialOrder(x, {{0, n}}, 0.0), Error);
}

TEST(SpatialOrder, mapsEachRangeOntoItselfAndMakesConsecutiveParticlesClose1D) {
    expectSpatialOrderIsALocalPermutationOfEachRange<1>(1.5);
}
TEST(SpatialOrder, mapsEachRangeOntoItselfAndMakesConsecutiveParticlesClose2D) {
    expectSpatialOrderIsALocalPermutationOfEachRange<2>(1.5);
}
TEST(SpatialOrder, mapsEachRangeOntoItselfAndMakesConsecutiveParticlesClose3D) {
    expectSpatialOrderIsALocalPermutationOfEachRange<3>(1.5);
}

TEST(SpatialOrder, widelySpreadRangeStillSortsWithCoarserCells) {
    // Cells far smaller than the range: more than 2^21 per side in 3D; cells are coarsened.
    std::mt19937_64 rng(7);
    auto x = uniformPoints<3>(2000, rng);
    x[0].setConstant(1e9);
    const auto perm = NeighbourList<3>::spatialOrder(x, {{0, 2000}}, 1e-6);
    auto sorted = perm;
    std::sort(sorted.begin(), sorted.end());
    for (Index k = 0; k < 2000; ++k) ASSERT_EQ(sorted[k], k);
}

}  // namespace
