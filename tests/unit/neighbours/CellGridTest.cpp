// SPDX-License-Identifier: GPL-3.0-or-later
// CellGrid: binning and adjacent-cell ranges, dense and hashed, against a direct cell comparison.
#include "NeighbourTestPoints.hpp"
#include "core/Error.hpp"
#include "neighbours/CellGrid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace era;
using namespace eraTest;

namespace {

template <int D>
void expectAdjacentRangesHoldExactlyTheAdjacentCells(const Points<D>& x, Real cellSize, Real maxCellsPerParticle,
                                                     bool hashed) {
    CellGrid<D> grid;
    grid.build(x, cellSize, maxCellsPerParticle);
    const Index n = static_cast<Index>(x.size());
    ASSERT_EQ(grid.hashed(), hashed);
    EXPECT_GE(grid.cellSize(), cellSize);
    EXPECT_LT(grid.cellSize(), cellSize * (1 + 1e-6));  // the rounding margin only

    // order() is a permutation, cells are runs of equal cell, increasing index inside a run.
    auto sorted = grid.order();
    std::sort(sorted.begin(), sorted.end());
    for (Index k = 0; k < n; ++k) ASSERT_EQ(sorted[k], k);
    const auto& begins = grid.cellBegins();
    ASSERT_EQ(static_cast<Index>(begins.size()), grid.occupiedCells() + 1);
    EXPECT_EQ(begins.front(), 0);
    EXPECT_EQ(begins.back(), n);
    std::vector<typename CellGrid<D>::Cell> cellOfParticle(n);
    for (Index i = 0; i < n; ++i) cellOfParticle[i] = grid.cellOf(x[i]);
    for (Index c = 0; c < grid.occupiedCells(); ++c)
        for (Index k = begins[c] + 1; k < begins[c + 1]; ++k) {
            ASSERT_EQ(cellOfParticle[grid.order()[k]], cellOfParticle[grid.order()[begins[c]]]);
            ASSERT_LT(grid.order()[k - 1], grid.order()[k]);
        }

    // For a sample of particles: the ranges hold exactly the particles within one cell per direction.
    for (Index i = 0; i < n; i += 7) {
        const auto ci = cellOfParticle[i];
        std::vector<Index> got;
        grid.forEachAdjacentRange(ci, [&](Index b, Index e) {
            for (Index k = b; k < e; ++k) got.push_back(grid.order()[k]);
        });
        std::sort(got.begin(), got.end());
        std::vector<Index> expected;
        for (Index j = 0; j < n; ++j) {
            bool adjacent = true;
            for (int d = 0; d < D; ++d) adjacent = adjacent && std::abs(cellOfParticle[j][d] - ci[d]) <= 1;
            if (adjacent) expected.push_back(j);
        }
        ASSERT_EQ(got, expected) << "particle " << i;
    }
}

template <int D>
void gridCases() {
    std::mt19937_64 rng(3 + D);
    auto x = uniformPoints<D>(3000, rng);
    expectAdjacentRangesHoldExactlyTheAdjacentCells<D>(x, 0.05, 8, false);
    expectAdjacentRangesHoldExactlyTheAdjacentCells<D>(x, 0.05, 0, true);
    expectAdjacentRangesHoldExactlyTheAdjacentCells<D>(x, 3.0, 8, false);  // one cell for all
    x[10].setConstant(-1e6);  // far outliers: the dense grid would be far too large
    x[20].setConstant(1e6);
    expectAdjacentRangesHoldExactlyTheAdjacentCells<D>(x, 0.05, 8, true);
}

TEST(CellGrid, adjacentRangesHoldExactlyTheAdjacentCells1D) { gridCases<1>(); }
TEST(CellGrid, adjacentRangesHoldExactlyTheAdjacentCells2D) { gridCases<2>(); }
TEST(CellGrid, adjacentRangesHoldExactlyTheAdjacentCells3D) { gridCases<3>(); }

TEST(CellGrid, hugeBoxToCellRatioSortsByCoordinatesAndEnlargesCellsOnlyPast2To40PerSide) {
    // 3D, 1e9 cells per side: 1e27 cells, past the 64-bit linear key; cells keep their size.
    Points<3> x{Dim<3>::Vector::Zero(), Dim<3>::Vector::Constant(1e9), Dim<3>::Vector::Constant(0.5),
                Dim<3>::Vector::Constant(1e9 - 0.5), Dim<3>::Vector::Constant(3.5)};
    CellGrid<3> grid;
    grid.build(x, 1.0);
    EXPECT_TRUE(grid.hashed());
    EXPECT_LT(grid.cellSize(), 1 + 1e-5);  // rounding margin 16 eps * 1e9
    EXPECT_EQ(grid.occupiedCells(), 4);
    auto near = [&](Index i) {
        std::vector<Index> got;
        grid.forEachAdjacentRange(grid.cellOf(x[i]), [&](Index b, Index e) {
            for (Index k = b; k < e; ++k) got.push_back(grid.order()[k]);
        });
        std::sort(got.begin(), got.end());
        return got;
    };
    EXPECT_EQ(near(0), (std::vector<Index>{0, 2}));
    EXPECT_EQ(near(1), (std::vector<Index>{1, 3}));
    EXPECT_EQ(near(4), std::vector<Index>{4});
    // 2e12 cells per side: more than positions can resolve; the cell is enlarged.
    x[1].setConstant(2e12);
    grid.build(x, 1.0);
    EXPECT_GT(grid.cellSize(), 1.0);
    EXPECT_EQ(near(0), (std::vector<Index>{0, 2, 4}));
    EXPECT_THROW(grid.build(x, 0.0), Error);
    x[1][2] = std::nan("");
    EXPECT_THROW(grid.build(x, 1.0), Error);
}

}  // namespace
