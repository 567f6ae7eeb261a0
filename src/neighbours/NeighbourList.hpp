// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Verlet neighbour lists with a skin, built on a cell-linked grid (CellGrid), stored as one
///   CSR array. Pair (i, j), i != j, is listed when
///       |x_i - x_j| < support * max(h_i, h_j) + skin,   skin = skinFraction * support * max h,
///   for every owned particle i < nOwned among all particles (ghosts follow the owned ones: they
///   get no list of their own but appear as neighbours). Each list is in increasing j order, so
///   the result does not depend on the thread count. The grid cell is the largest cut-off,
///   support * max h + skin: with h varying by a factor F the small-h particles test ~F^D more
///   candidates than they need (a multi-level grid would fix that; not needed so far).
///
///   Build: O(N) parallel binning (CellGrid: radix sort by cell, dense or hashed cells), then,
///   in parallel over occupied cells, the candidates of the 3^D adjacent cells are gathered once
///   per cell and merged into index order; each particle of the cell keeps those that pass a
///   branch-free distance test, so its list comes out sorted. Lists go to per-thread scratch
///   and are copied into the CSR array after one prefix sum (32-bit indices in both). The scratch is
///   kept for the next build (no page faults on rebuild; ~4 bytes a pair, releaseScratch()).
///   Measured on this project's 2-core machine (NeighbourBenchmarkTest, 2D, 25 neighbours,
///   10^6 particles, cores otherwise idle): 0.23 s on one thread, 0.15 s on two when the
///   particles are spatially sorted; 0.34 s / 0.21 s in random order.

///   Reuse (Verlet 1967): between builds each particle moves by at most dmax and h grows by at
///   most dh; every pair with |x_i - x_j| < support * max(h_i, h_j) now was listed at the build
///   if 2 dmax + support * dh <= skin. needsRebuild() tests exactly that; with fixed h it is
///   "some particle moved more than skin/2".
///
///   spatialOrder() sorts particles along a Hilbert curve of cells (Skilling 2004) so that
///   particles close in space are close in memory (ParticleStore::permute applies it).
///
/// Usage
///   NeighbourList<2> list({.skinFraction = 0.1});
///   if (list.needsRebuild(x, h)) list.build(x, h, kernel.support(), nOwned);
///   forEachNeighbour(list, [&](Index i, Index j) { rho[i] += m[j] * W(x[i] - x[j], h[i]); });
///
/// References
///   L. Verlet, Phys. Rev. 159 (1967) 98 (neighbour lists with a skin);
///   Hockney & Eastwood, Computer Simulation Using Particles (1988) (linked cells);
///   J. Skilling, AIP Conf. Proc. 707 (2004) 381 (Hilbert curve).

#include "core/Types.hpp"
#include "neighbours/CellGrid.hpp"
#include "neighbours/ScratchBuffer.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace era {

namespace detail {
/// A particle as the neighbour search reads it, in grid order: one cache stream.
template <int D>
struct NeighbourCandidate {
    typename Dim<D>::Vector x;
    Real sh;  ///< support * h
    Index j;  ///< particle index
};
}  // namespace detail

/// A neighbour's index in the CSR lists: 32 bits, so a pair costs 4 bytes of list and of
/// memory traffic in the pair loops (a build refuses more than 2^32 - 1 particles).
using NeighbourIndex = std::uint32_t;

template <int D>
class NeighbourList {
public:
    using Vector = typename Dim<D>::Vector;
    struct Settings {
        Real skinFraction = 0.1;        ///< skin = skinFraction * support * max h at build (>= 0)
        Real maxCellsPerParticle = 8;   ///< dense grid up to this many cells per particle, else hashed
    };

    NeighbourList() = default;
    explicit NeighbourList(Settings s);

    /// Full neighbour lists (both directions; i itself excluded) of every particle i < nOwned among
    /// all particles [0, x.size()) (ghost particles, if any, follow the owned ones). Pair (i, j)
    /// is listed when |x_i - x_j| < support * max(h_i, h_j) + skin. Built with a cell-linked grid
    /// (cell size = support * max h + skin), in parallel with OpenMP, neighbours of each i in
    /// increasing j order (deterministic, thread-count independent).
    void build(const std::vector<Vector>& x, const std::vector<Real>& h, Real support, Index nOwned);
    /// True when some particle moved more than skin/2 since the last build, or some h grew so that
    /// support*h exceeds the cut-off margin, or the particle count changed; true before any build.
    /// Precisely: true unless 2 max|x - x_build| + support * max(h - h_build, 0) <= skin.
    bool needsRebuild(const std::vector<Vector>& x, const std::vector<Real>& h) const;

    /// CSR: neighbours of i are neighbours()[offsets()[i] .. offsets()[i+1]).
    const std::vector<Index>& offsets() const { return offsets_; }
    const std::vector<NeighbourIndex>& neighbours() const { return neighbours_; }
    Index nOwned() const { return nOwned_; }
    Index nParticles() const { return static_cast<Index>(h0_.size()); }  ///< owned + ghosts at build
    double meanNeighbours() const;
    std::size_t builds() const { return builds_; }  ///< number of builds so far
    std::size_t bytes() const;                      ///< memory held (lists, grid, saved state, scratch)
    /// Of bytes(): the search scratch kept for the next build (~4 bytes a pair + ~48 a particle;
    /// the grid's sort scratch, 24 bytes a particle, is counted in bytes() only).
    std::size_t scratchBytes() const;
    /// Free the search and grid scratch (the next build allocates it again, with page faults).
    void releaseScratch();

    const Settings& settings() const { return settings_; }
    Real skin() const { return skin_; }             ///< of the last build
    Real support() const { return support_; }       ///< of the last build
    Real cellSize() const { return grid_.cellSize(); }  ///< of the last build (for spatialOrder)
    bool hashedGrid() const { return grid_.hashed(); }  ///< the last build used the hashed grid

    /// Permutation (new[k] = old[perm[k]]) that orders the particles of each range [begin, end)
    /// by grid cell along a Hilbert curve of cells of size cellSize (increasing old index within
    /// a cell; coarser cells if a range spans more than 2^(63/D) cells per side); ranges must not
    /// overlap, particles outside all ranges keep their place; deterministic. For
    /// ParticleStore::permute (which requires each particle set to map onto itself).
    static std::vector<Index> spatialOrder(const std::vector<Vector>& x,
                                           const std::vector<std::pair<Index, Index>>& ranges, Real cellSize);

private:
    Settings settings_;
    Index nOwned_ = 0;
    Real support_ = 0;
    Real skin_ = 0;
    bool built_ = false;
    std::size_t builds_ = 0;
    std::vector<Index> offsets_ = std::vector<Index>(1, 0);
    std::vector<NeighbourIndex> neighbours_;
    std::vector<Vector> x0_;   ///< positions at the last build
    std::vector<Real> h0_;     ///< smoothing lengths at the last build
    // Search scratch, kept between builds (freed by releaseScratch).
    std::vector<detail::NeighbourCandidate<D>> sorted_;            ///< particles in grid order
    std::vector<std::uint64_t> listStart_;                 ///< where each list sits in the scratch
    CellGrid<D> grid_;
    std::vector<ScratchBuffer<NeighbourIndex>> scratch_;   ///< per thread
};

extern template class NeighbourList<1>;
extern template class NeighbourList<2>;
extern template class NeighbourList<3>;

/// O(N^2) reference for the tests: the same criterion, sorted neighbour lists.
template <int D>
std::vector<std::vector<Index>> bruteForceNeighbours(const std::vector<typename Dim<D>::Vector>& x,
                                                     const std::vector<Real>& h, Real support, Real skin,
                                                     Index nOwned);

/// The pair loop: calls body(i, j) for every listed pair with i < nOwned, parallel over i
/// (gather form: body may write only to particle i's accumulators).
template <int D, class Body>
inline void forEachNeighbour(const NeighbourList<D>& list, Body&& body) {
    const Index n = list.nOwned();
    const Index* offsets = list.offsets().data();
    const NeighbourIndex* neighbours = list.neighbours().data();
#pragma omp parallel for schedule(dynamic, 128) if (list.neighbours().size() >= std::size_t(parallelMinimum))
    for (Index i = 0; i < n; ++i)
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) body(i, neighbours[k]);
}

/// Particles per block of the pairs-once loops (visitPairsOnce): a function of the particle
/// count alone, so that the order of every sum, and the results, do not depend on the thread
/// count. Blocks of a few thousand spatially sorted particles keep the pairs across blocks,
/// computed from each side, to a block's perimeter (estimated at about a tenth of the pairs in
/// 2D at 4096 particles a block: a Hilbert run of some 370 cells of 11 particles).
template <int D>
inline Index pairBlockSize(Index n) {
    const Index preferred = D == 3 ? 16384 : 4096;
    return std::clamp<Index>(n / 16, 256, preferred);
}

/// The pairs-once loop over particle i's list, for i in the block [blockBegin, blockEnd) of one
/// thread (which then writes only to its block's particles): calls pair.template operator()<true>(j)
/// for the neighbours j > i of the block, whose pair is computed once and acts on both, and
/// operator()<false>(j) for the neighbours outside the block (ghosts among them), whose pair is
/// computed from each side for its own particle; the block's neighbours j < i are skipped (their
/// visit took the pair). A list is sorted by index, so the three are stretches of it.
template <int D, class Pair>
[[gnu::always_inline]] inline void visitPairsOnce(const NeighbourList<D>& list, Index i, Index blockBegin, Index blockEnd, Pair&& pair) {
    const NeighbourIndex* first = list.neighbours().data() + list.offsets()[i];
    const NeighbourIndex* last = list.neighbours().data() + list.offsets()[i + 1];
    const NeighbourIndex* blockFirst = std::lower_bound(first, last, static_cast<NeighbourIndex>(blockBegin));
    const NeighbourIndex* later = std::upper_bound(blockFirst, last, static_cast<NeighbourIndex>(i));
    const NeighbourIndex* blockLast = std::lower_bound(later, last, static_cast<NeighbourIndex>(blockEnd));
    for (const NeighbourIndex* k = first; k < blockFirst; ++k) pair.template operator()<false>(*k);
    for (const NeighbourIndex* k = later; k < blockLast; ++k) pair.template operator()<true>(*k);
    for (const NeighbourIndex* k = blockLast; k < last; ++k) pair.template operator()<false>(*k);
}

}  // namespace era
