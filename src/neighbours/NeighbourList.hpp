// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Verlet neighbour lists with a skin per pair, built on nested cell-linked grids (CellGrid),
///   stored as one CSR array. Pair (i, j), i != j, is listed when
///       |x_i - x_j| < (1 + f) * support * max(h_i, h_j),   f = skinFraction,
///   i.e. within the pair's support radius plus its own skin, skin_ij = f * support * max(h_i, h_j)
///   (h at the build), for every owned particle i < nOwned among all particles (ghosts follow
///   the owned ones: they get no list of their own but appear as neighbours). Each list is in
///   increasing j order, so the result does not depend on the thread count.
///
///   Grid levels (a nested grid, as Spheral's NestedGridNeighbor; Owen et al. 1998): level k
///   has cells of side a_0 / 2^k on one origin, a_0 the largest reach (1 + f) support max h
///   (with CellGrid's rounding margin); a particle lives on the finest level whose cell holds its
///   reach, so a level's reaches lie within a factor 2 (at most 16 levels: h over a factor 2^15).
///   The particles of a cell of level a take their candidates from every occupied level b: for
///   b <= a (larger h) the 3^D cells of level b around the cell's parent, for b > a (smaller h) the
///   occupied level-b cells inside the cell's 3^D neighbourhood, which each such cell pushes to
///   the cells around its ancestors before the search (so that no empty fine cell is visited);
///   the pair's reach is at most the larger level's cell, so no pair is missed, and a small-h
///   particle never tests the candidates of a large-h particle's whole cut-off (with h over a
///   factor F, one grid of the largest cut-off made it test ~F^D times too many). With h within a
///   factor 2 there is one level, the grid of the single cut-off.
///
///   Build: O(N) parallel binning per level (CellGrid: one counting sort by cell, or a radix
///   sort, dense or hashed cells), then, in parallel over the occupied cells of all levels, the
///   candidates' indices are gathered once per cell and put in increasing order (already so when
///   the particle order follows the cells, else through a bitmap when they span few indices, as
///   in a lattice or a spatially sorted order, else by a merge of the cells' runs), their
///   positions and h copied into columns; each particle of the cell then keeps those that pass
///   the distance test, a vector of candidates at a time (CandidateLanes, the scalar arithmetic
///   without fused multiply-adds), so its list comes out sorted, and counts those within the
///   support for the neighbour watch. Lists go to per-thread scratch and are copied into the
///   CSR array after one prefix sum (32-bit indices in both). The scratch is kept for the next
///   build, with room for lists that grow (page faults cost more than the search;
///   releaseScratch()).
///
///   Reuse (Verlet 1967), per particle: let d_i = |x_i - x_i(build)| and g_i = max(h_i - h_i(build), 0).
///   A pair (i, j) not listed had r_build >= (1 + f) s M, M = max of the two h at the build; now
///   r >= r_build - d_i - d_j and s max(h_i, h_j) <= s M + s max(g_i, g_j), so it is still outside
///   the support s max(h_i, h_j) if d_i + d_j + s max(g_i, g_j) <= f s M. That holds for every pair when
///       2 (d_i + s g_i) <= f s h_i(build)   for every particle i,
///   since then the left side is at most (d_i + s g_i) + (d_j + s g_j) <= f s (h_i + h_j)(build) / 2
///   <= f s M. needsRebuild() tests exactly that: each particle may move, and grow its support,
///   by half its own skin (with fixed h: "some particle moved more than half its skin"). A caller
///   that changes h after the check and before using the list (a variable h updated from the
///   density) must check again.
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
///   J. M. Owen, J. V. Villumsen, P. R. Shapiro, H. Martel, ApJS 116 (1998) 155 (nested grids of
///   cells by smoothing length, Spheral's NestedGridNeighbor);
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

/// A neighbour's index in the CSR lists: 32 bits, so a pair costs 4 bytes of list and of
/// memory traffic in the pair loops (a build refuses more than 2^32 - 1 particles).
using NeighbourIndex = std::uint32_t;

struct CandidateColumns;

namespace detail {
/// One thread's scratch of the neighbour search, kept between builds (no page faults on rebuild).
struct SearchScratch {
    ScratchBuffer<NeighbourIndex> lists;                ///< the thread's lists, one after another
    ScratchBuffer<NeighbourIndex> candidates, merging;  ///< a cell's candidate indices
    ScratchBuffer<Real> x[3], h;                        ///< a cell's candidates, in columns
    std::vector<std::uint64_t> bitmap;                  ///< zero between uses
    std::vector<std::size_t> runs;
    std::vector<std::pair<Index, Index>> ranges;        ///< a cell's candidates as ranges of the grid order
};
}  // namespace detail

template <int D>
class NeighbourList {
public:
    using Vector = typename Dim<D>::Vector;
    struct Settings {
        Real skinFraction = 0.1;        ///< skin of pair (i, j) = skinFraction * support * max(h_i, h_j) (>= 0)
        Real maxCellsPerParticle = 8;   ///< dense grid up to this many cells per particle, else hashed
    };
    /// Grid levels at most (level k: cells of 2^-k the largest cut-off).
    static constexpr int maxLevels = 16;

    NeighbourList() = default;
    explicit NeighbourList(Settings s);

    /// Full neighbour lists (both directions; i itself excluded) of every particle i < nOwned among
    /// all particles [0, x.size()) (ghost particles, if any, follow the owned ones). Pair (i, j)
    /// is listed when |x_i - x_j| < (1 + skinFraction) * support * max(h_i, h_j). Built on nested
    /// cell-linked grids, in parallel with OpenMP, neighbours of each i in increasing j order
    /// (deterministic, thread-count independent).
    void build(const std::vector<Vector>& x, const std::vector<Real>& h, Real support, Index nOwned);
    /// True unless every particle i satisfies 2 (|x_i - x_i(build)| + support * max(h_i - h_i(build), 0))
    /// <= skinFraction * support * h_i(build) (then every pair within support * max(h_i, h_j) now
    /// was listed: the header's derivation); true when the particle count changed, a value is
    /// not finite, or before any build.
    bool needsRebuild(const std::vector<Vector>& x, const std::vector<Real>& h) const;

    /// Drop the particles flagged in `removed` (one flag per particle of the last build, the
    /// store's removal: the others keep their order) from the lists, the others renumbered:
    /// every pair of two remaining particles stays listed, with the same reuse criterion, so the
    /// list serves until needsRebuild() says otherwise, where a rebuild would cost a search. A
    /// list with ghosts (their lists follow the owned particles) is marked for a rebuild instead.
    void removeParticles(const std::vector<char>& removed);
    /// Changes with every build and every removal: a list derived from this one (the lanes'
    /// cluster pairs) is current while revision() is the one it was derived at.
    std::size_t revision() const { return revision_; }

    /// CSR: neighbours of i are neighbours()[offsets()[i] .. offsets()[i+1]).
    const std::vector<Index>& offsets() const { return offsets_; }
    const std::vector<NeighbourIndex>& neighbours() const { return neighbours_; }
    Index nOwned() const { return nOwned_; }
    Index nParticles() const { return static_cast<Index>(h0_.size()); }  ///< owned + ghosts at build
    double meanNeighbours() const;
    std::size_t builds() const { return builds_; }  ///< number of builds so far
    std::size_t bytes() const;                      ///< memory held (lists, grid, saved state, scratch)
    /// Of bytes(): the search scratch kept for the next build (~4 to 6 bytes a pair + ~20 a particle;
    /// the grid's sort scratch, 24 bytes a particle, is counted in bytes() only).
    std::size_t scratchBytes() const;
    /// Free the search and grid scratch (the next build allocates it again, with page faults).
    void releaseScratch();

    const Settings& settings() const { return settings_; }
    Real support() const { return support_; }       ///< of the last build
    /// (1 + skinFraction) * support of the last build: pair (i, j) listed within reachFactor() * max(h_i, h_j).
    Real reachFactor() const { return reachFactor_; }
    /// Cell side of the coarsest level of the last build, the largest cut-off (for spatialOrder).
    Real cellSize() const { return cellSize_; }
    int levels() const { return levelCount_; }  ///< occupied grid levels of the last build
    bool hashedGrid() const;  ///< some level of the last build used the hashed grid
    /// Candidates the last build tested (distance tests), over the owned particles: the search's
    /// work; listed pairs / distanceTests() is its yield.
    std::size_t distanceTests() const { return distanceTests_; }
    /// Of each owned particle's listed neighbours at the last build, those within the support,
    /// |x_i - x_j| < support * max(h_i, h_j) (NeighbourWatch's counts, found by the search).
    const std::vector<Index>& supportCounts() const { return supportCounts_; }

    /// Permutation (new[k] = old[perm[k]]) that orders the particles of each range [begin, end)
    /// by grid cell along a Hilbert curve of cells of size cellSize (increasing old index within
    /// a cell; coarser cells if a range spans more than 2^(63/D) cells per side); ranges must not
    /// overlap, particles outside all ranges keep their place; deterministic. For
    /// ParticleStore::permute (which requires each particle set to map onto itself).
    static std::vector<Index> spatialOrder(const std::vector<Vector>& x,
                                           const std::vector<std::pair<Index, Index>>& ranges, Real cellSize);

private:
    /// x0_ and h0_: the positions and h of the build, for needsRebuild.
    void saveBuildState(const std::vector<Vector>& x, const std::vector<Real>& h);
    /// Fill pushedStart_ and pushed_ for the levels of the build (cells: their occupied cells).
    void pushRanges(const std::vector<Vector>& x, Index cells);
    /// The lists of the owned particles from the levels' grids (sortedIndex_ filled).
    void findNeighbours(const std::vector<Vector>& x, const std::vector<Real>& h);
    /// Particle i's list from its cell's candidates (columns c): appended to the thread's lists.
    /// The lists of the owned particles of cell c (numbered over all levels, sortedIndex_ filled),
    /// appended to the thread's scratch; returns the distance tests.
    std::size_t searchCell(Index c, const std::vector<Vector>& x, const std::vector<Real>& h,
                           detail::SearchScratch& scratch, int thread);
    /// Particle i's list from its cell's candidates c, appended to the thread's lists.
    void listNeighbours(Index i, const Vector& xi, Real hi, const CandidateColumns& c, detail::SearchScratch& scratch,
                        int thread);

    Settings settings_;
    Index nOwned_ = 0;
    Real support_ = 0;
    Real reachFactor_ = 0;
    Real cellSize_ = 0;
    bool built_ = false;
    std::size_t builds_ = 0;
    std::size_t revision_ = 0;
    std::size_t distanceTests_ = 0;
    std::vector<Index> offsets_ = std::vector<Index>(1, 0);
    std::vector<Index> supportCounts_;
    std::vector<NeighbourIndex> neighbours_;
    std::vector<Vector> x0_;   ///< positions at the last build
    std::vector<Real> h0_;     ///< smoothing lengths at the last build
    /// An occupied grid level of the last build.
    struct Level {
        int k = 0;           ///< cells of 2^-k the coarsest
        Index start = 0;     ///< its particles' first position in sorted_
        Index firstCell = 0; ///< its first cell in the numbering of all levels' occupied cells
        CellGrid<D> grid;
    };
    // Search scratch, kept between builds (freed by releaseScratch).
    std::vector<NeighbourIndex> sortedIndex_;              ///< particles, level by level in grid order
    std::vector<std::uint64_t> listStart_;                 ///< where each list sits in the scratch
    std::vector<Level> levels_;                            ///< the first levelCount_ in use (the rest kept for reuse)
    int levelCount_ = 0;
    std::vector<unsigned char> levelOf_;                   ///< of each particle (several levels only)
    std::vector<Index> members_;                           ///< particles by level, increasing index
    std::vector<Vector> levelX_;                           ///< one level's positions, for its grid
    /// The particles of finer levels a cell takes as candidates: ranges of sorted_, those of
    /// cell c (numbered over all levels) at pushedStart_[c] .. pushedStart_[c + 1].
    std::vector<Index> pushedStart_;
    std::vector<std::pair<Index, Index>> pushed_;
    std::vector<detail::SearchScratch> scratch_;           ///< per thread
};

extern template class NeighbourList<1>;
extern template class NeighbourList<2>;
extern template class NeighbourList<3>;

/// O(N^2) reference for the tests: the same criterion, |x_i - x_j| < (1 + skinFraction) support
/// max(h_i, h_j) (skinFraction 0: the pairs within the support), sorted neighbour lists.
template <int D>
std::vector<std::vector<Index>> bruteForceNeighbours(const std::vector<typename Dim<D>::Vector>& x,
                                                     const std::vector<Real>& h, Real support, Real skinFraction,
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
