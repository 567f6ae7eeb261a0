// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbours/NeighbourList.hpp"

#include "core/Error.hpp"
#include "neighbours/CandidateLanes.hpp"
#include "neighbours/HilbertCurve.hpp"
#include "neighbours/RadixSort.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <span>

#include <omp.h>

namespace era {

namespace {

/// Sort the indices of a[0 .. size) (ascending runs) by a bottom-up merge of the runs, with b as
/// the second buffer; the result is left in a (the buffers swapped as needed).
void mergeRuns(ScratchBuffer<NeighbourIndex>& a, ScratchBuffer<NeighbourIndex>& b, std::vector<std::size_t>& runs) {
    const std::size_t m = a.size();
    runs.clear();
    runs.push_back(0);
    for (std::size_t q = 1; q < m; ++q)
        if (a.data()[q] < a.data()[q - 1]) runs.push_back(q);
    runs.push_back(m);
    b.resize(m);
    while (runs.size() > 2) {
        const NeighbourIndex* from = a.data();
        NeighbourIndex* to = b.data();
        std::size_t kept = 0;
        for (std::size_t r = 0; r + 1 < runs.size(); r += 2) {
            const std::size_t lo = runs[r], mid = runs[r + 1];
            const std::size_t hi = r + 2 < runs.size() ? runs[r + 2] : mid;
            std::size_t p = lo, q = mid, o = lo;
            while (p < mid && q < hi) {
                const bool left = from[p] < from[q];
                to[o++] = left ? from[p] : from[q];
                p += left;
                q += !left;
            }
            o = std::copy(from + p, from + mid, to + o) - to;
            std::copy(from + q, from + hi, to + o);
            runs[kept++] = lo;
        }
        runs[kept++] = m;
        runs.resize(kept);
        std::swap(a, b);
    }
}

/// The candidates of a cell, ranges of the grid order's indices: their extremes and whether
/// they come in increasing order as they are.
struct CandidateSpan {
    NeighbourIndex lo = 0, hi = 0;
    bool ascending = true;
};

CandidateSpan spanOf(const std::vector<std::pair<Index, Index>>& ranges, const NeighbourIndex* index) {
    CandidateSpan span{std::numeric_limits<NeighbourIndex>::max(), 0, true};
    NeighbourIndex last = 0;
    bool first = true;
    for (const auto& [kb, ke] : ranges)
        for (Index k = kb; k < ke; ++k) {
            const NeighbourIndex j = index[k];
            span.ascending &= first || j > last;
            first = false;
            last = j;
            span.lo = std::min(span.lo, j);
            span.hi = std::max(span.hi, j);
        }
    return span;
}

/// The distinct indices of the ranges, all in [lo, lo + 64 words), in increasing order into j,
/// through a bitmap of zeros (left zero).
void bitmapSort(const std::vector<std::pair<Index, Index>>& ranges, const NeighbourIndex* index, NeighbourIndex lo,
                std::size_t words, std::vector<std::uint64_t>& bitmap, NeighbourIndex* j) {
    if (bitmap.size() < words) bitmap.resize(words, 0);
    std::uint64_t* bits = bitmap.data();
    for (const auto& [kb, ke] : ranges)
        for (Index k = kb; k < ke; ++k) {
            const NeighbourIndex q = index[k] - lo;
            bits[q >> 6] |= std::uint64_t(1) << (q & 63);
        }
    std::size_t out = 0;
    for (std::size_t w = 0; w < words; ++w) {
        std::uint64_t word = bits[w];
        if (word == 0) continue;
        bits[w] = 0;
        const NeighbourIndex base = lo + static_cast<NeighbourIndex>(64 * w);
        for (; word != 0; word &= word - 1) j[out++] = base + static_cast<NeighbourIndex>(std::countr_zero(word));
    }
}

/// A cell's candidates (the ranges of the grid order, m indices, distinct, one ascending run a
/// grid cell) into s.candidates in increasing index order: copied when they already are, through
/// a bitmap when they span few indices (a lattice, a spatially sorted order), else merged.
void sortedCandidates(const std::vector<std::pair<Index, Index>>& ranges, const NeighbourIndex* index, std::size_t m,
                      detail::SearchScratch& s) {
    s.candidates.resize(m);
    const CandidateSpan span = spanOf(ranges, index);
    const std::size_t words = (span.hi - span.lo) / 64 + 1;
    if (!span.ascending && words <= 4 * m + 64) {
        bitmapSort(ranges, index, span.lo, words, s.bitmap, s.candidates.data());
        return;
    }
    NeighbourIndex* to = s.candidates.data();
    for (const auto& [kb, ke] : ranges) to = std::copy(index + kb, index + ke, to);
    if (!span.ascending) mergeRuns(s.candidates, s.merging, s.runs);
}

constexpr Real maxCellsPerSide = 1099511627776.0;  // 2^40, as CellGrid
constexpr int threadShift = 48;  // listStart_ = thread << 48 | start in that thread's lists
constexpr std::uint64_t startMask = (std::uint64_t(1) << threadShift) - 1;

}  // namespace

template <int D>
NeighbourList<D>::NeighbourList(Settings s) : settings_(s) {
    if (!(s.skinFraction >= 0) || !std::isfinite(s.skinFraction))
        throw Error(str() << "NeighbourList: skinFraction = " << s.skinFraction << " must be >= 0 and finite");
    if (!(s.maxCellsPerParticle >= 0))
        throw Error(str() << "NeighbourList: maxCellsPerParticle = " << s.maxCellsPerParticle << " must be >= 0");
}

template <int D>
void NeighbourList<D>::build(const std::vector<Vector>& x, const std::vector<Real>& h, Real support, Index nOwned) {
    const Index n = static_cast<Index>(x.size());
    if (static_cast<Index>(h.size()) != n)
        throw Error(str() << "NeighbourList::build: " << h.size() << " smoothing lengths h for " << n << " particles");
    if (nOwned < 0 || nOwned > n)
        throw Error(str() << "NeighbourList::build: nOwned = " << nOwned << " outside [0, " << n << "]");
    if (!(support > 0) || !std::isfinite(support))
        throw Error(str() << "NeighbourList::build: kernel support " << support << " must be positive and finite");
    if (static_cast<std::uint64_t>(n) > std::numeric_limits<NeighbourIndex>::max())
        throw Error(str() << "NeighbourList::build: " << n << " particles: the neighbour indices hold at most "
                          << std::numeric_limits<NeighbourIndex>::max());

    // The extremes of h and the bounding box (exact: independent of the thread count).
    Real hMax = 0, hMin = std::numeric_limits<Real>::infinity();
    Index bad = n, badX = n;
    Vector lo = Vector::Constant(std::numeric_limits<Real>::infinity()), hi = -lo;
#pragma omp parallel if (n >= parallelMinimum)
    {
        Vector tlo = lo, thi = hi;
#pragma omp for schedule(static) reduction(max : hMax) reduction(min : hMin, bad, badX) nowait
        for (Index i = 0; i < n; ++i) {
            if (h[i] > 0 && std::isfinite(h[i])) {
                hMax = std::max(hMax, h[i]);
                hMin = std::min(hMin, h[i]);
            } else {
                bad = std::min(bad, i);
            }
            if (x[i].allFinite()) {
                tlo = tlo.cwiseMin(x[i]);
                thi = thi.cwiseMax(x[i]);
            } else {
                badX = std::min(badX, i);
            }
        }
#pragma omp critical(eraNeighbourListBox)
        {
            lo = lo.cwiseMin(tlo);
            hi = hi.cwiseMax(thi);
        }
    }
    if (bad < n)
        throw Error(str() << "NeighbourList::build: h of particle " << bad << " is " << h[bad]
                          << "; smoothing lengths must be positive and finite");
    if (badX < n) {
        str s;
        s << "NeighbourList::build: position of particle " << badX << " is not finite (";
        for (int d = 0; d < D; ++d) s << (d ? " " : "") << x[badX][d];
        throw Error(s << ")");
    }

    built_ = false;
    nOwned_ = nOwned;
    support_ = support;
    reachFactor_ = (1 + settings_.skinFraction) * support;
    offsets_.assign(static_cast<std::size_t>(nOwned) + 1, 0);
    levelCount_ = 0;
    distanceTests_ = 0;
    supportCounts_.assign(static_cast<std::size_t>(nOwned), 0);
    if (n == 0) {
        neighbours_.clear();
        cellSize_ = reachFactor_;
    } else {
        // Level 0: cells of the largest reach, enlarged by the rounding margin (and past 2^40
        // cells per side, as CellGrid); level k: 2^-k of that, used while its margin holds,
        // down to the smallest reach.
        const Real extent = (hi - lo).maxCoeff();
        auto cellsPerSide = [&](Real a) { return std::floor(extent / a) + 1; };
        const Real reachMax = reachFactor_ * hMax, reachMin = reachFactor_ * hMin;
        Real a0 = reachMax * (1 + CellGrid<D>::roundingMargin(cellsPerSide(reachMax)));
        if (const Real nMax = cellsPerSide(a0); nMax > maxCellsPerSide) a0 *= 1.01 * nMax / maxCellsPerSide;
        cellSize_ = a0;
        std::array<Real, maxLevels> fits{};  // level k holds the reaches <= fits[k]
        int finest = 0;
        for (int k = 1; k < maxLevels; ++k) {
            const Real a = std::ldexp(a0, -k), cells = cellsPerSide(a);
            fits[k] = a / (1 + CellGrid<D>::roundingMargin(cells));
            if (cells > maxCellsPerSide || fits[k] < reachMin) break;
            finest = k;
        }
        auto levelOf = [&](Real reach) {
            int k = std::clamp(static_cast<int>(std::floor(std::log2(a0 / reach))), 0, finest);
            while (k > 0 && reach > fits[k]) --k;
            while (k < finest && reach <= fits[k + 1]) ++k;
            return k;
        };

        // The particles of each level in increasing index order (a counting sort).
        std::array<Index, maxLevels + 1> levelStart{};
        if (finest > 0) {
            levelOf_.resize(n);
#pragma omp parallel for schedule(static) if (n >= parallelMinimum)
            for (Index i = 0; i < n; ++i) levelOf_[i] = static_cast<unsigned char>(levelOf(reachFactor_ * h[i]));
            for (Index i = 0; i < n; ++i) ++levelStart[levelOf_[i] + 1];
            for (int k = 0; k < maxLevels; ++k) levelStart[k + 1] += levelStart[k];
            members_.resize(n);
            std::array<Index, maxLevels> at{};
            std::copy(levelStart.begin(), levelStart.end() - 1, at.begin());
            for (Index i = 0; i < n; ++i) members_[at[levelOf_[i]]++] = i;
        } else {
            std::fill(levelStart.begin() + 1, levelStart.end(), n);
        }

        // One grid per occupied level, on the lattice of its cell size; the particles, level by
        // level in grid order, in one stream of candidates.
        sortedIndex_.resize(n);
        Index cells = 0;
        for (int k = 0; k <= finest; ++k) {
            const Index begin = levelStart[k], count = levelStart[k + 1] - begin;
            if (count == 0) continue;
            if (levelCount_ == static_cast<int>(levels_.size())) levels_.emplace_back();
            Level& level = levels_[levelCount_++];  // grids reused: their scratch stays paged in
            level.k = k;
            level.start = begin;
            level.firstCell = cells;
            const Index* member = finest > 0 ? members_.data() + begin : nullptr;
            if (member) {
                levelX_.resize(count);
#pragma omp parallel for schedule(static) if (count >= parallelMinimum)
                for (Index q = 0; q < count; ++q) levelX_[q] = x[member[q]];
            }
            level.grid.buildOnLattice(member ? levelX_ : x, lo, std::ldexp(a0, -k), settings_.maxCellsPerParticle);
            cells += level.grid.occupiedCells();
            const Index* order = level.grid.order().data();
            NeighbourIndex* out = sortedIndex_.data() + begin;
#pragma omp parallel for schedule(static) if (count >= parallelMinimum)
            for (Index q = 0; q < count; ++q)
                out[q] = static_cast<NeighbourIndex>(member ? member[order[q]] : order[q]);
        }

        pushRanges(x, cells);
        findNeighbours(x, h);
    }
    saveBuildState(x, h);
    built_ = true;
    ++builds_;
    ++revision_;
}

template <int D>
void NeighbourList<D>::saveBuildState(const std::vector<Vector>& x, const std::vector<Real>& h) {
    const Index n = static_cast<Index>(x.size());
    x0_.resize(x.size());
    h0_.resize(h.size());
#pragma omp parallel for schedule(static) if (n >= parallelMinimum)
    for (Index i = 0; i < n; ++i) {
        x0_[i] = x[i];
        h0_[i] = h[i];
    }
}

template <int D>
void NeighbourList<D>::pushRanges(const std::vector<Vector>& x, Index cells) {
    using Cell = typename CellGrid<D>::Cell;
    pushedStart_.assign(static_cast<std::size_t>(cells) + 1, 0);
    pushed_.clear();
    if (levelCount_ < 2) return;
    // Each occupied cell of a level, for every coarser level, to the occupied cells there around
    // its ancestor (their 3^D neighbourhoods hold it): counted, then placed (serial, so the
    // order is fixed).
    auto forEachPush = [&](auto&& push) {
        for (int b = 1; b < levelCount_; ++b) {
            const Level& lb = levels_[b];
            const Index* cellBegin = lb.grid.cellBegins().data();
            for (Index f = 0; f < lb.grid.occupiedCells(); ++f) {
                const Index kb = lb.start + cellBegin[f], ke = lb.start + cellBegin[f + 1];
                Cell g = lb.grid.cellOf(x[sortedIndex_[kb]]);
                for (int d = 0; d < D; ++d) g[d] += lb.grid.firstCell()[d];
                for (int a = 0; a < b; ++a) {
                    const Level& la = levels_[a];
                    Cell centre;
                    for (int d = 0; d < D; ++d) centre[d] = (g[d] >> (lb.k - la.k)) - la.grid.firstCell()[d];
                    for (int o = 0; o < (D == 1 ? 3 : D == 2 ? 9 : 27); ++o) {
                        Cell cell = centre;
                        for (int d = 0, code = o; d < D; ++d, code /= 3) cell[d] += code % 3 - 1;
                        const Index index = la.grid.occupiedIndex(cell);
                        if (index >= 0) push(la.firstCell + index, kb, ke);
                    }
                }
            }
        }
    };
    forEachPush([&](Index c, Index, Index) { ++pushedStart_[c + 1]; });
    for (Index c = 0; c < cells; ++c) pushedStart_[c + 1] += pushedStart_[c];
    pushed_.resize(static_cast<std::size_t>(pushedStart_[cells]));
    std::vector<Index> at(pushedStart_.begin(), pushedStart_.end() - 1);
    forEachPush([&](Index c, Index kb, Index ke) { pushed_[at[c]++] = {kb, ke}; });
}

template <int D>
void NeighbourList<D>::findNeighbours(const std::vector<Vector>& x, const std::vector<Real>& h) {
    const Level& last = levels_[levelCount_ - 1];
    const Index cells = last.firstCell + last.grid.occupiedCells();
    listStart_.resize(static_cast<std::size_t>(nOwned_));
    supportCounts_.resize(static_cast<std::size_t>(nOwned_));
    std::size_t tests = 0;
    // Cells handed out dynamically (clustered particles make uneven work), each thread's lists
    // in its own scratch; then the counts summed into the offsets and the lists copied into
    // place. Two barriers, no ordered hand-over (which matters when the cores are shared).
#pragma omp parallel reduction(+ : tests) if (static_cast<Index>(x.size()) >= parallelMinimum && nOwned_ > 0)
    {
#pragma omp single
        {
            if (scratch_.size() < static_cast<std::size_t>(omp_get_num_threads()))
                scratch_.resize(static_cast<std::size_t>(omp_get_num_threads()));
        }
        const int t = omp_get_thread_num();
        detail::SearchScratch& scratch = scratch_[t];
        // room for an eighth more than the last build's lists, else half more: lists that grow
        // between builds (compression) seldom reallocate (page faults cost more than the search)
        const std::size_t last = scratch.lists.size();
        scratch.lists.clearAndReserve(scratch.lists.capacity() < last + last / 8 ? last + last / 2 : 0);
#pragma omp for schedule(dynamic, 16)
        for (Index c = 0; c < cells; ++c) tests += searchCell(c, x, h, scratch, t);
#pragma omp single
        {
            for (Index i = 0; i < nOwned_; ++i) offsets_[i + 1] += offsets_[i];
            const auto pairs = static_cast<std::size_t>(offsets_[nOwned_]);
            if (pairs > neighbours_.capacity()) neighbours_.reserve(pairs + pairs / 2);
            neighbours_.resize(pairs);
        }
#pragma omp for schedule(static)
        for (Index i = 0; i < nOwned_; ++i) {
            const std::uint64_t where = listStart_[i];
            const NeighbourIndex* from = scratch_[where >> threadShift].lists.data() + (where & startMask);
            std::copy(from, from + (offsets_[i + 1] - offsets_[i]), neighbours_.begin() + offsets_[i]);
        }
    }
    distanceTests_ = tests;
}

template <int D>
std::size_t NeighbourList<D>::searchCell(Index c, const std::vector<Vector>& x, const std::vector<Real>& h,
                                         detail::SearchScratch& scratch, int thread) {
    using Cell = typename CellGrid<D>::Cell;
    int a = levelCount_ - 1;
    while (levels_[a].firstCell > c) --a;
    const Level& la = levels_[a];
    const Index* cellBegin = la.grid.cellBegins().data();
    const Index kb0 = la.start + cellBegin[c - la.firstCell], ke0 = la.start + cellBegin[c - la.firstCell + 1];
    const NeighbourIndex* index = sortedIndex_.data();
    if (std::none_of(index + kb0, index + ke0, [&](NeighbourIndex i) { return static_cast<Index>(i) < nOwned_; }))
        return 0;  // ghosts only: no lists here

    // Candidates: the 3^D cells around the cell's parent on its own and every coarser level, and
    // the cells of the finer levels pushed to it (pushRanges): ranges of the grid order.
    Cell g = la.grid.cellOf(x[index[kb0]]);
    for (int d = 0; d < D; ++d) g[d] += la.grid.firstCell()[d];
    auto& ranges = scratch.ranges;
    ranges.clear();
    std::size_t m = 0;
    auto gather = [&](Index kb, Index ke) {
        ranges.emplace_back(kb, ke);
        m += static_cast<std::size_t>(ke - kb);
    };
    for (int b = 0; b <= a; ++b) {
        const Level& lb = levels_[b];
        Cell lo, hi;
        for (int d = 0; d < D; ++d) {
            const std::int64_t parent = (g[d] >> (la.k - lb.k)) - lb.grid.firstCell()[d];
            lo[d] = parent - 1;
            hi[d] = parent + 1;
        }
        lb.grid.forEachRangeInBox(lo, hi, [&](Index kb, Index ke) { gather(lb.start + kb, lb.start + ke); });
    }
    for (Index q = pushedStart_[c]; q < pushedStart_[c + 1]; ++q) gather(pushed_[q].first, pushed_[q].second);

    // In increasing index order (so is each list then), in columns padded with lanes that pass
    // no test.
    sortedCandidates(ranges, index, m, scratch);
    const std::size_t padded = (m + candidateLanePadding - 1) / candidateLanePadding * candidateLanePadding;
    scratch.candidates.resize(padded);
    for (int d = 0; d < D; ++d) scratch.x[d].resize(padded);
    scratch.h.resize(padded);
    const NeighbourIndex* j = scratch.candidates.data();
    Real hLo = h[j[0]], hHi = hLo;
    for (std::size_t q = 0; q < m; ++q) {
        for (int d = 0; d < D; ++d) scratch.x[d].data()[q] = x[j[q]][d];
        const Real hj = h[j[q]];
        scratch.h.data()[q] = hj;
        hLo = std::min(hLo, hj);
        hHi = std::max(hHi, hj);
    }
    for (std::size_t q = m; q < padded; ++q) {
        for (int d = 0; d < D; ++d) scratch.x[d].data()[q] = std::numeric_limits<Real>::infinity();
        scratch.h.data()[q] = 0;
        scratch.candidates.data()[q] = 0;
    }
    CandidateColumns columns;
    for (int d = 0; d < D; ++d) columns.x[d] = scratch.x[d].data();
    columns.h = scratch.h.data();
    columns.j = scratch.candidates.data();
    columns.count = padded;
    columns.uniformH = hLo == hHi;

    std::size_t tests = 0;
    for (Index k = kb0; k < ke0; ++k) {
        const Index i = index[k];
        if (i >= nOwned_) continue;
        listNeighbours(i, x[i], h[i], columns, scratch, thread);
        tests += m;
    }
    return tests;
}

template <int D>
void NeighbourList<D>::listNeighbours(Index i, const Vector& xi, Real hi, const CandidateColumns& c,
                                      detail::SearchScratch& scratch, int thread) {
    const std::size_t start = scratch.lists.size();
    scratch.lists.resize(start + c.count + candidateLanePadding);
    const KeptCandidates kept = keepCandidates(D, c, xi.data(), hi, static_cast<NeighbourIndex>(i), reachFactor_,
                                               support_, scratch.lists.data() + start);
    scratch.lists.resize(start + kept.listed);
    offsets_[i + 1] = static_cast<Index>(kept.listed);
    supportCounts_[i] = static_cast<Index>(kept.withinSupport);
    listStart_[i] = (static_cast<std::uint64_t>(thread) << threadShift) | start;
}

template <int D>
void NeighbourList<D>::removeParticles(const std::vector<char>& removed) {
    const Index n = nParticles();
    ++revision_;
    if (!built_ || static_cast<Index>(removed.size()) != n || nOwned_ != n) {
        built_ = false;
        return;
    }
    // the new index of each remaining particle (an increasing map: each list stays sorted)
    std::vector<NeighbourIndex> renumbered(static_cast<std::size_t>(n));
    Index kept = 0;
    for (Index i = 0; i < n; ++i) renumbered[i] = static_cast<NeighbourIndex>(removed[i] ? n : kept++);
    std::vector<Index> offsets(static_cast<std::size_t>(kept) + 1, 0);
#pragma omp parallel for schedule(static) if (n >= parallelMinimum)
    for (Index i = 0; i < n; ++i) {
        if (removed[i]) continue;
        Index count = 0;
        for (Index k = offsets_[i]; k < offsets_[i + 1]; ++k) count += removed[neighbours_[k]] ? 0 : 1;
        offsets[renumbered[i] + 1] = count;
    }
    for (Index i = 0; i < kept; ++i) offsets[i + 1] += offsets[i];
    std::vector<NeighbourIndex> neighbours(static_cast<std::size_t>(offsets[kept]));
#pragma omp parallel for schedule(static) if (n >= parallelMinimum)
    for (Index i = 0; i < n; ++i) {
        if (removed[i]) continue;
        Index at = offsets[renumbered[i]];
        for (Index k = offsets_[i]; k < offsets_[i + 1]; ++k)
            if (!removed[neighbours_[k]]) neighbours[at++] = renumbered[neighbours_[k]];
    }
    auto compact = [&](auto& values) {
        Index at = 0;
        for (Index i = 0; i < n; ++i)
            if (!removed[i]) values[at++] = values[i];
        values.resize(static_cast<std::size_t>(kept));
    };
    compact(x0_);
    compact(h0_);
    if (static_cast<Index>(supportCounts_.size()) == n) compact(supportCounts_);  // as at the build
    offsets_ = std::move(offsets);
    neighbours_ = std::move(neighbours);
    nOwned_ = kept;
}

template <int D>
bool NeighbourList<D>::needsRebuild(const std::vector<Vector>& x, const std::vector<Real>& h) const {
    if (!built_ || x.size() != x0_.size() || h.size() != h0_.size()) return true;
    const Index n = static_cast<Index>(x.size());
    const Real skinFactor = settings_.skinFraction * support_;
    bool bad = false, over = false;
#pragma omp parallel for schedule(static) reduction(|| : bad, over) if (n >= parallelMinimum)
    for (Index i = 0; i < n; ++i) {
        const Real d2 = (x[i] - x0_[i]).squaredNorm();
        const Real dh = h[i] - h0_[i];
        bad = bad || !std::isfinite(d2) || !std::isfinite(dh);
        // 2 (d + s max(dh, 0)) > f s h0, without the square root: 2 d > budget.
        const Real budget = skinFactor * h0_[i] - 2 * support_ * std::max<Real>(dh, 0);
        over = over || budget < 0 || 4 * d2 > budget * budget;
    }
    return bad || over;
}

template <int D>
bool NeighbourList<D>::hashedGrid() const {
    return std::any_of(levels_.begin(), levels_.begin() + levelCount_, [](const Level& l) { return l.grid.hashed(); });
}

template <int D>
std::size_t NeighbourList<D>::scratchBytes() const {
    std::size_t bytes = sortedIndex_.capacity() * sizeof(NeighbourIndex) +
                        listStart_.capacity() * sizeof(std::uint64_t) + levelOf_.capacity() +
                        members_.capacity() * sizeof(Index) + levelX_.capacity() * sizeof(Vector) +
                        pushedStart_.capacity() * sizeof(Index) + pushed_.capacity() * sizeof(pushed_[0]);
    for (const auto& s : scratch_) {
        bytes += (s.lists.capacity() + s.candidates.capacity() + s.merging.capacity()) * sizeof(NeighbourIndex) +
                 s.h.capacity() * sizeof(Real) + s.bitmap.capacity() * sizeof(std::uint64_t) +
                 s.runs.capacity() * sizeof(std::size_t) + s.ranges.capacity() * sizeof(s.ranges[0]);
        for (const auto& column : s.x) bytes += column.capacity() * sizeof(Real);
    }
    return bytes;
}

template <int D>
void NeighbourList<D>::releaseScratch() {
    std::vector<NeighbourIndex>().swap(sortedIndex_);
    std::vector<std::uint64_t>().swap(listStart_);
    std::vector<unsigned char>().swap(levelOf_);
    std::vector<Index>().swap(members_);
    std::vector<Vector>().swap(levelX_);
    std::vector<Index>().swap(pushedStart_);
    std::vector<std::pair<Index, Index>>().swap(pushed_);
    scratch_.clear();
    levels_.resize(static_cast<std::size_t>(levelCount_));  // the unused grids whole
    for (auto& level : levels_) level.grid.releaseScratch();
}

template <int D>
double NeighbourList<D>::meanNeighbours() const {
    return nOwned_ > 0 ? static_cast<double>(neighbours_.size()) / static_cast<double>(nOwned_) : 0.0;
}

template <int D>
std::size_t NeighbourList<D>::bytes() const {
    return offsets_.capacity() * sizeof(Index) + neighbours_.capacity() * sizeof(NeighbourIndex) +
           x0_.capacity() * sizeof(Vector) +
           h0_.capacity() * sizeof(Real) + scratchBytes() +
           std::accumulate(levels_.begin(), levels_.end(), std::size_t(0),
                           [](std::size_t b, const Level& l) { return b + l.grid.bytes(); });
}

template <int D>
std::vector<Index> NeighbourList<D>::spatialOrder(const std::vector<Vector>& x,
                                                  const std::vector<std::pair<Index, Index>>& ranges,
                                                  Real cellSize) {
    const Index n = static_cast<Index>(x.size());
    if (!(cellSize > 0) || !std::isfinite(cellSize))
        throw Error(str() << "NeighbourList::spatialOrder: cell size " << cellSize << " must be positive and finite");
    std::vector<std::pair<Index, Index>> sorted = ranges;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t r = 0; r < sorted.size(); ++r) {
        const auto [b, e] = sorted[r];
        if (b < 0 || b > e || e > n)
            throw Error(str() << "NeighbourList::spatialOrder: range [" << b << ", " << e << ") is not inside [0, "
                              << n << ")");
        if (r > 0 && b < sorted[r - 1].second)
            throw Error(str() << "NeighbourList::spatialOrder: ranges [" << sorted[r - 1].first << ", "
                              << sorted[r - 1].second << ") and [" << b << ", " << e << ") overlap");
    }

    std::vector<Index> perm(n);
    std::iota(perm.begin(), perm.end(), Index(0));
    std::vector<std::uint64_t> keys, keyScratch;
    std::vector<Index> values, valueScratch;
    for (const auto& [b, e] : sorted) {
        const Index m = e - b;
        if (m < 2) continue;
        Vector lo = x[b], hi = x[b];
        for (Index i = b; i < e; ++i) {
            if (!x[i].allFinite())
                throw Error(str() << "NeighbourList::spatialOrder: position of particle " << i << " is not finite");
            lo = lo.cwiseMin(x[i]);
            hi = hi.cwiseMax(x[i]);
        }
        // Cells per side must fit the curve's order: coarser cells for a very wide range.
        constexpr int maxBits = HilbertCurve<D>::maxBits;
        const Real maxCoord = std::ldexp(1.0, maxBits) - 1;
        Real cs = cellSize;
        const Real extent = (hi - lo).maxCoeff();
        if (extent / cs > maxCoord) cs = extent / maxCoord * (1 + 1e-12);
        const Real inv = 1 / cs;
        const auto top = static_cast<std::uint64_t>(std::min(maxCoord, std::floor(extent * inv)));
        const int bits = std::max(1, bitWidth(top));

        keys.resize(m);
        values.resize(m);
#pragma omp parallel for schedule(static) if (m >= parallelMinimum)
        for (Index k = 0; k < m; ++k) {
            typename HilbertCurve<D>::Cell c;
            for (int d = 0; d < D; ++d)
                c[d] = std::min<std::uint64_t>(
                    static_cast<std::uint64_t>(std::floor((x[b + k][d] - lo[d]) * inv)), top);
            keys[k] = HilbertCurve<D>::index(c, bits);
            values[k] = b + k;
        }
        radixSortPairs(keys, values, D * bits, keyScratch, valueScratch);
        std::copy(values.begin(), values.end(), perm.begin() + b);
    }
    return perm;
}

template class NeighbourList<1>;
template class NeighbourList<2>;
template class NeighbourList<3>;

}  // namespace era
