// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Cell-linked grid: bins N points into cubic cells of side >= minCellSize over their bounding
///   box, so that every point closer than minCellSize to a point of cell c lies in one of the 3^D
///   cells adjacent to c. Build is O(N) and parallel: integer cell coordinates, a linear cell key,
///   a stable radix sort of (key, particle) pairs, then
///     - dense grid (cells <= maxCellsPerParticle * N): a CSR array of cell starts over all
///       cells, filled in parallel from the sorted keys (with at most one cell a particle, the
///       sort is one counting sort, per-thread histograms, which gives the cell starts too); the 3^(D-1) rows of adjacent cells are
///       each one contiguous run of the sorted particles;
///     - hashed grid (more cells than that, e.g. a compact cloud plus far outliers): only the
///       occupied cells, found through an open-addressing hash table keyed by the cell's
///       integer coordinates. Past 2^62 cells the linear key would overflow: the particles are
///       then sorted by their coordinates (one radix sort per direction) instead.
///   Particles in a cell keep increasing index order. The cell side is enlarged by a relative
///   16 * eps * (cells per side + 2) (roundingMargin) so that rounding in the cell coordinates can
///   never put two points closer than minCellSize into non-adjacent cells; it is enlarged further
///   only past 2^40 cells per side, where positions no longer resolve the cells.
///
///   buildOnLattice bins onto a given lattice instead: cells [o + c a, o + (c + 1) a) of a given
///   origin o and side a, c >= 0 the lattice coordinates, the grid holding the cells from
///   firstCell() on that its points occupy. Lattices of sides a / 2^k on one origin nest
///   exactly (the cell coordinates of a point at level k are those at level k + 1 halved, in
///   floating point too: scaling by 2^k is exact): the levels of NeighbourList.
///   forEachRangeInBox gives the particles of any box of cells, one range per row of cells
///   (cost: one look-up per row, dense, or per cell, hashed); occupiedIndex finds a cell's index
///   among the occupied ones.
///
/// Usage
///   CellGrid<2> grid;
///   grid.build(x, rc, 8.0);
///   grid.forEachAdjacentRange(grid.cellOf(x[i]), [&](Index b, Index e) {
///       for (Index k = b; k < e; ++k) use(grid.order()[k]);   // sorted position k
///   });
///
/// References
///   Hockney & Eastwood, Computer Simulation Using Particles (1988), section 8-4 (linked cells).

#include "core/Types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace era {

/// Loops over fewer items than this run serially: a parallel region costs more than it saves,
/// the more so on a loaded machine.
inline constexpr Index parallelMinimum = 8192;

template <int D>
class CellGrid {
public:
    using Vector = typename Dim<D>::Vector;
    using Cell = std::array<std::int64_t, D>;

    /// Bin the points x (finite, checked) into cells of side >= minCellSize (> 0).
    void build(const std::vector<Vector>& x, Real minCellSize, Real maxCellsPerParticle = 8);
    /// Bin the points x (finite, checked, each >= origin in every direction) into the cells of the
    /// lattice of side cellSize on origin, taken as given (the caller adds roundingMargin); at
    /// most 2^40 cells per side between the points.
    void buildOnLattice(const std::vector<Vector>& x, const Vector& origin, Real cellSize,
                        Real maxCellsPerParticle = 8);
    /// The relative enlargement of a cell that keeps two points closer than its side in adjacent
    /// cells despite rounding, for a grid of that many cells per side: 16 eps (cells + 2).
    static Real roundingMargin(Real cellsPerSide) {
        return 16 * std::numeric_limits<Real>::epsilon() * (cellsPerSide + 2);
    }

    Index size() const { return static_cast<Index>(order_.size()); }
    Real cellSize() const { return cellSize_; }
    bool hashed() const { return hashed_; }
    const Cell& cellsPerDirection() const { return n_; }
    /// Lattice coordinates of the grid's cell (0, ..., 0): cell c is lattice cell firstCell() + c.
    const Cell& firstCell() const { return first_; }
    Index occupiedCells() const { return occupied_; }

    /// Particle indices in cell order (stable: increasing index within a cell).
    const std::vector<Index>& order() const { return order_; }
    /// The occupied cells as runs of the sorted particles: cell c holds sorted positions
    /// [cellBegins()[c], cellBegins()[c+1]); occupiedCells() + 1 entries.
    const std::vector<Index>& cellBegins() const { return cellBegin_; }

    /// Cell holding a point (clamped into the grid); the same arithmetic as used for binning.
    Cell cellOf(const Vector& p) const {
        Cell c;
        for (int d = 0; d < D; ++d) {
            const Real q = std::floor((p[d] - lo_[d]) * invCellSize_) - static_cast<Real>(first_[d]);
            c[d] = static_cast<std::int64_t>(std::clamp<Real>(q, 0, static_cast<Real>(n_[d] - 1)));
        }
        return c;
    }

    /// Call f(begin, end) for ranges [begin, end) of the sorted particles that together hold
    /// exactly the particles of the (up to) 3^D cells adjacent to c, including c.
    template <class F>
    void forEachAdjacentRange(const Cell& c, F&& f) const {
        Cell lo = c, hi = c;
        for (int d = 0; d < D; ++d) --lo[d], ++hi[d];
        forEachRangeInBox(lo, hi, f);
    }
    /// Call f(begin, end) for ranges [begin, end) of the sorted particles that together hold
    /// exactly the particles of the cells c with lo <= c <= hi (grid coordinates, any values:
    /// clipped to the grid), one range per row of cells along direction 0.
    template <class F>
    void forEachRangeInBox(Cell lo, Cell hi, F&& f) const;
    /// Index of cell c (grid coordinates) among the occupied cells (its particles: sorted
    /// positions cellBegins()[k] .. cellBegins()[k + 1]), or -1 when c is empty or outside the grid.
    Index occupiedIndex(const Cell& c) const;

    std::size_t bytes() const;
    /// Free the sort scratch (cell keys and radix buffers, 24 bytes a particle) until the next build.
    void releaseScratch();

private:
    struct Slot {
        Cell cell{};
        Index begin = -1;  ///< -1: empty slot
        Index end = 0;
    };
    static std::uint64_t mix(std::uint64_t k) {  // splitmix64 finaliser
        k ^= k >> 30;
        k *= 0xbf58476d1ce4e5b9ULL;
        k ^= k >> 27;
        k *= 0x94d049bb133111ebULL;
        k ^= k >> 31;
        return k;
    }
    static std::uint64_t hash(const Cell& c) {
        std::uint64_t h = 0;
        for (int d = 0; d < D; ++d) h = mix(h ^ static_cast<std::uint64_t>(c[d]));
        return h;
    }
    std::uint64_t linearKey(const Cell& c) const {
        std::uint64_t key = 0, stride = 1;
        for (int d = 0; d < D; ++d) {
            key += static_cast<std::uint64_t>(c[d]) * stride;
            stride *= static_cast<std::uint64_t>(n_[d]);
        }
        return key;
    }
    /// The particles of the cells row[0] in [x0, x1] of one row: one range (empty: b >= e).
    std::pair<Index, Index> rowRange(Cell row, std::int64_t x0, std::int64_t x1) const;
    /// Dense grids of at most one cell a particle: order_ and cellStart_ by a stable counting
    /// sort of the cell keys (keys_), and the occupied cells from cellStart_.
    void countingSortByCell(std::uint64_t nCells);
    void bin(const std::vector<Vector>& x, const Vector& lo, const Vector& hi, const Vector& origin, Real cellSize,
             Real maxCellsPerParticle);
    const Slot* find(const Cell& c) const {
        for (std::uint64_t s = hash(c) & mask_;; s = (s + 1) & mask_) {
            const Slot& slot = table_[s];
            if (slot.begin < 0) return nullptr;
            if (slot.cell == c) return &slot;
        }
    }

    Vector lo_ = Vector::Zero();
    Real cellSize_ = 0;
    Real invCellSize_ = 0;
    Cell n_{};
    Cell first_{};  ///< lattice coordinates of cell 0
    bool hashed_ = false;
    bool wide_ = false;  ///< more than 2^62 cells: sorted by coordinates, not by a linear key
    Index occupied_ = 0;

    std::vector<Index> order_;
    std::vector<Index> cellBegin_;  ///< occupied cells: first sorted position, then n
    std::vector<Index> cellStart_;  ///< dense: nCells + 1 entries
    std::vector<Slot> table_;       ///< hashed: power-of-two open-addressing table
    std::uint64_t mask_ = 0;
    std::vector<std::uint64_t> keys_, keyScratch_;
    std::vector<Index> orderScratch_;
    std::vector<Index> histogram_;  ///< counting sort: per thread, per cell
    std::vector<Cell> cells_;  ///< wide grids only, during the build
};

template <int D>
inline std::pair<Index, Index> CellGrid<D>::rowRange(Cell row, std::int64_t x0, std::int64_t x1) const {
    if (!hashed_) {
        row[0] = 0;
        const std::uint64_t rowKey = linearKey(row);
        return {cellStart_[rowKey + x0], cellStart_[rowKey + x1 + 1]};
    }
    // Occupied cells of one row are consecutive runs (cells sorted with direction 0 fastest):
    // one range.
    Index b = 0, e = -1;
    for (std::int64_t cx = x0; cx <= x1; ++cx) {
        row[0] = cx;
        if (const Slot* s = find(row)) {
            if (e < 0) b = s->begin;
            e = s->end;
        }
    }
    return {b, e};
}

template <int D>
inline Index CellGrid<D>::occupiedIndex(const Cell& c) const {
    for (int d = 0; d < D; ++d)
        if (c[d] < 0 || c[d] >= n_[d] || order_.empty()) return -1;
    Index begin;
    if (!hashed_) {
        const std::uint64_t key = linearKey(c);
        begin = cellStart_[key];
        if (cellStart_[key + 1] == begin) return -1;
    } else {
        const Slot* s = find(c);
        if (!s) return -1;
        begin = s->begin;
    }
    return std::lower_bound(cellBegin_.begin(), cellBegin_.end() - 1, begin) - cellBegin_.begin();
}

template <int D>
template <class F>
void CellGrid<D>::forEachRangeInBox(Cell lo, Cell hi, F&& f) const {
    if (order_.empty()) return;
    for (int d = 0; d < D; ++d) {
        lo[d] = std::max<std::int64_t>(lo[d], 0);
        hi[d] = std::min<std::int64_t>(hi[d], n_[d] - 1);
        if (lo[d] > hi[d]) return;
    }
    Cell row = lo;
    for (;;) {
        const auto [b, e] = rowRange(row, lo[0], hi[0]);
        if (b < e) f(b, e);
        // Next row: directions 1 .. D-1 as the digits of a counter.
        int d = 1;
        for (; d < D; ++d) {
            if (row[d] < hi[d]) {
                ++row[d];
                break;
            }
            row[d] = lo[d];
        }
        if (d >= D) return;
    }
}

extern template class CellGrid<1>;
extern template class CellGrid<2>;
extern template class CellGrid<3>;

}  // namespace era
