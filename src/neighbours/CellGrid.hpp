// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Cell-linked grid: bins N points into cubic cells of side >= minCellSize over their bounding
///   box, so that every point closer than minCellSize to a point of cell c lies in one of the 3^D
///   cells adjacent to c. Build is O(N) and parallel: integer cell coordinates, a linear cell key,
///   a stable radix sort of (key, particle) pairs, then
///     - dense grid (cells <= maxCellsPerParticle * N): a CSR array of cell starts over all
///       cells, filled in parallel from the sorted keys; the 3^(D-1) rows of adjacent cells are
///       each one contiguous run of the sorted particles;
///     - hashed grid (more cells than that, e.g. a compact cloud plus far outliers): only the
///       occupied cells, found through an open-addressing hash table keyed by the cell key.
///   Particles in a cell keep increasing index order. The cell side is enlarged by a relative
///   16 * eps * (cells per side + 2) so that rounding in the cell coordinates can never put two
///   points closer than minCellSize into non-adjacent cells; it is enlarged further only if the
///   grid would exceed 2^62 cells (the cell key is a 64-bit integer).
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

    Index size() const { return static_cast<Index>(order_.size()); }
    Real cellSize() const { return cellSize_; }
    bool hashed() const { return hashed_; }
    const Cell& cells() const { return n_; }    ///< cells per direction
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
            const auto q = static_cast<std::int64_t>(std::floor((p[d] - lo_[d]) * invCellSize_));
            c[d] = std::clamp<std::int64_t>(q, 0, n_[d] - 1);
        }
        return c;
    }

    /// Call f(begin, end) for ranges [begin, end) of the sorted particles that together hold
    /// exactly the particles of the (up to) 3^D cells adjacent to c, including c.
    template <class F>
    void forEachAdjacentRange(const Cell& c, F&& f) const;

    std::size_t bytes() const;

private:
    static constexpr std::uint64_t emptyKey = ~std::uint64_t(0);
    struct Slot {
        std::uint64_t key = emptyKey;
        Index begin = 0;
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
    const Slot* find(std::uint64_t key) const {
        for (std::uint64_t s = mix(key) & mask_;; s = (s + 1) & mask_) {
            const Slot& slot = table_[s];
            if (slot.key == key) return &slot;
            if (slot.key == emptyKey) return nullptr;
        }
    }

    Vector lo_ = Vector::Zero();
    Real cellSize_ = 0;
    Real invCellSize_ = 0;
    Cell n_{};
    bool hashed_ = false;
    Index occupied_ = 0;

    std::vector<Index> order_;
    std::vector<Index> cellBegin_;  ///< occupied cells: first sorted position, then n
    std::vector<Index> cellStart_;  ///< dense: nCells + 1 entries
    std::vector<Slot> table_;       ///< hashed: power-of-two open-addressing table
    std::uint64_t mask_ = 0;
    std::vector<std::uint64_t> keys_, keyScratch_;
    std::vector<Index> orderScratch_;
};

template <int D>
template <class F>
void CellGrid<D>::forEachAdjacentRange(const Cell& c, F&& f) const {
    if (order_.empty()) return;
    const std::int64_t x0 = std::max<std::int64_t>(c[0] - 1, 0);
    const std::int64_t x1 = std::min<std::int64_t>(c[0] + 1, n_[0] - 1);
    constexpr int rows = D == 1 ? 1 : (D == 2 ? 3 : 9);
    for (int r = 0; r < rows; ++r) {
        // Row offset in directions 1..D-1, each in {-1, 0, 1}.
        std::uint64_t rowKey = 0;
        std::uint64_t stride = static_cast<std::uint64_t>(n_[0]);
        bool inside = true;
        int code = r;
        for (int d = 1; d < D; ++d) {
            const std::int64_t cd = c[d] + (code % 3) - 1;
            code /= 3;
            if (cd < 0 || cd >= n_[d]) {
                inside = false;
                break;
            }
            rowKey += static_cast<std::uint64_t>(cd) * stride;
            stride *= static_cast<std::uint64_t>(n_[d]);
        }
        if (!inside) continue;
        if (!hashed_) {
            const Index b = cellStart_[rowKey + x0];
            const Index e = cellStart_[rowKey + x1 + 1];
            if (b < e) f(b, e);
        } else {
            // Occupied cells of consecutive keys are consecutive runs: merge them into one range.
            Index b = 0, e = -1;
            for (std::int64_t cx = x0; cx <= x1; ++cx) {
                if (const Slot* s = find(rowKey + static_cast<std::uint64_t>(cx))) {
                    if (e < 0) b = s->begin;
                    e = s->end;
                }
            }
            if (e > b) f(b, e);
        }
    }
}

extern template class CellGrid<1>;
extern template class CellGrid<2>;
extern template class CellGrid<3>;

}  // namespace era
