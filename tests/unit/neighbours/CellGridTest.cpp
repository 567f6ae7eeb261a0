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

// Lattice grids: cells of side a / 2^k on one origin nest exactly (a point's lattice cell at level
// k + m, halved m times, is its cell at level k), and a box of cells, narrow or wide (the hashed
// grid's binary search), holds exactly the particles of its cells.
template <int D>
void latticeCases() {
    using Cell = typename CellGrid<D>::Cell;
    std::mt19937_64 rng(5 + D);
    auto x = uniformPoints<D>(2000, rng, 1.0, 0.3);
    const auto origin = Dim<D>::Vector::Constant(0.1);
    const Real a = 0.13;
    auto lattice = [&](const CellGrid<D>& grid, Index i) {
        Cell c = grid.cellOf(x[i]);
        for (int d = 0; d < D; ++d) c[d] += grid.firstCell()[d];
        return c;
    };
    for (const Real maxCells : {8.0, 0.0}) {
        std::vector<CellGrid<D>> levels(4);
        for (int k = 0; k < 4; ++k) {
            levels[k].buildOnLattice(x, origin, std::ldexp(a, -2 * k), maxCells);
            EXPECT_EQ(levels[k].cellSize(), std::ldexp(a, -2 * k));
            if (maxCells == 0 || k == 0) {
                EXPECT_EQ(levels[k].hashed(), maxCells == 0) << "level " << k;
            }
        }
        for (Index i = 0; i < static_cast<Index>(x.size()); ++i) {
            const Cell c0 = lattice(levels[0], i);
            for (int d = 0; d < D; ++d) ASSERT_EQ(c0[d], static_cast<std::int64_t>(std::floor((x[i][d] - 0.1) / a)));
            for (int k = 1; k < 4; ++k) {
                const Cell ck = lattice(levels[k], i);
                for (int d = 0; d < D; ++d) ASSERT_EQ(ck[d] >> (2 * k), c0[d]) << "particle " << i << " level " << k;
            }
        }
        // Boxes of cells around sample particles, 1 to 40 cells wide, partly outside the grid.
        std::uniform_int_distribution<int> width(0, 20);
        for (int k = 1; k < 4; ++k) {
            const CellGrid<D>& grid = levels[k];
            for (Index i = 0; i < static_cast<Index>(x.size()); i += 97) {
                Cell lo = grid.cellOf(x[i]), hi = lo;
                for (int d = 0; d < D; ++d) lo[d] -= width(rng), hi[d] += width(rng);
                std::vector<Index> got, expected;
                grid.forEachRangeInBox(lo, hi, [&](Index b, Index e) {
                    for (Index q = b; q < e; ++q) got.push_back(grid.order()[q]);
                });
                for (Index j = 0; j < static_cast<Index>(x.size()); ++j) {
                    const Cell c = grid.cellOf(x[j]);
                    bool inside = true;
                    for (int d = 0; d < D; ++d) inside = inside && c[d] >= lo[d] && c[d] <= hi[d];
                    if (inside) expected.push_back(j);
                }
                std::sort(got.begin(), got.end());
                ASSERT_EQ(got, expected) << "level " << k << " particle " << i;
            }
        }
    }
    CellGrid<D> grid;
    EXPECT_THROW(grid.buildOnLattice(x, Dim<D>::Vector::Constant(0.5), a), Error);  // points below the origin
    EXPECT_THROW(grid.buildOnLattice(x, origin, 0.0), Error);
    EXPECT_THROW(grid.buildOnLattice(x, origin, 1e-13), Error);  // past 2^40 cells per side
}

TEST(CellGrid, latticeLevelsNestAndBoxesHoldExactlyTheirCells1D) { latticeCases<1>(); }
TEST(CellGrid, latticeLevelsNestAndBoxesHoldExactlyTheirCells2D) { latticeCases<2>(); }
TEST(CellGrid, latticeLevelsNestAndBoxesHoldExactlyTheirCells3D) { latticeCases<3>(); }

}  // namespace
