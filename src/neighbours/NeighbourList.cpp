// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbours/NeighbourList.hpp"

#include "core/Error.hpp"
#include "neighbours/HilbertCurve.hpp"
#include "neighbours/RadixSort.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <span>

#include <omp.h>

namespace era {

namespace {

/// Sort candidates by particle index. They arrive as ascending runs (each cell's particles are
/// in increasing index order), so a bottom-up merge of the runs is cheaper than a general sort.
/// Returns the sorted array: a.data() or b.data().
template <class Candidate>
const Candidate* mergeRunsByIndex(ScratchBuffer<Candidate>& a, ScratchBuffer<Candidate>& b,
                                  std::vector<std::size_t>& runs) {
    const std::size_t m = a.size();
    runs.clear();
    runs.push_back(0);
    for (std::size_t q = 1; q < m; ++q)
        if (a.data()[q].j < a.data()[q - 1].j) runs.push_back(q);
    runs.push_back(m);
    b.resize(m);
    Candidate* from = a.data();
    Candidate* to = b.data();
    while (runs.size() > 2) {
        std::size_t kept = 0;
        for (std::size_t r = 0; r + 1 < runs.size(); r += 2) {
            const std::size_t lo = runs[r], mid = runs[r + 1];
            const std::size_t hi = r + 2 < runs.size() ? runs[r + 2] : mid;
            std::size_t p = lo, q = mid, o = lo;
            while (p < mid && q < hi) {
                const bool left = from[p].j < from[q].j;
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
        std::swap(from, to);
    }
    return from;
}

/// The neighbour search proper, cell by cell over the occupied cells of every level. The
/// particles of one cell share their candidates (the cells of every level that can hold a
/// neighbour, NeighbourList.hpp): they are gathered once into a per-thread buffer and sorted by
/// index once, then each particle of the cell keeps the candidates that pass the distance test
/// (one branch-free pass), so its list comes out in increasing j order with no per-particle sort.
/// Cells are handed out dynamically (clustered particles make uneven work). Each thread appends
/// its lists to its own buffer (entries of type J: 32-bit when the indices fit) and notes where
/// each list starts; then the counts are summed into the CSR offsets and every list is copied
/// into place, in parallel over i. Threads meet at two barriers only (no ordered hand-over),
/// which matters when the cores are shared.
template <int D, class J, class Levels>
void findNeighbours(const Levels& levels, const std::vector<Index>& pushedStart,
                    const std::vector<std::pair<Index, Index>>& pushed,
                    const std::vector<detail::NeighbourCandidate<D>>& sorted, Index nOwned,
                    std::vector<Index>& offsets, std::vector<NeighbourIndex>& neighbours,
                    std::vector<ScratchBuffer<J>>& buffers, std::vector<std::uint64_t>& listStart,
                    std::size_t& distanceTests) {
    using Vector = typename Dim<D>::Vector;
    using Candidate = detail::NeighbourCandidate<D>;
    using Cell = typename CellGrid<D>::Cell;
    constexpr int threadShift = 48;  // listStart = thread << 48 | start in that thread's buffer
    const int nLevels = static_cast<int>(levels.size());
    const Index nCells = nLevels == 0 ? 0 : levels.back().firstCell + levels.back().grid.occupiedCells();
    const Candidate* all = sorted.data();
    listStart.resize(static_cast<std::size_t>(nOwned));
    std::size_t tests = 0;

#pragma omp parallel reduction(+ : tests) if (static_cast<Index>(sorted.size()) >= parallelMinimum && nOwned > 0)
    {
#pragma omp single
        {
            if (buffers.size() < static_cast<std::size_t>(omp_get_num_threads()))
                buffers.resize(static_cast<std::size_t>(omp_get_num_threads()));
        }
        const int t = omp_get_thread_num();
        ScratchBuffer<J>& buffer = buffers[t];
        buffer.clear();
        ScratchBuffer<Candidate> near, merged;  // the candidates of the current cell
        std::vector<std::size_t> runs;
        std::vector<std::pair<Index, Index>> ranges;
#pragma omp for schedule(dynamic, 16)
        for (Index c = 0; c < nCells; ++c) {
            int a = nLevels - 1;
            while (levels[a].firstCell > c) --a;
            const auto& la = levels[a];
            const Index* cellBegin = la.grid.cellBegins().data();
            const Index kb0 = la.start + cellBegin[c - la.firstCell], ke0 = la.start + cellBegin[c - la.firstCell + 1];
            Index ownedHere = 0;
            for (Index k = kb0; k < ke0; ++k) ownedHere += all[k].j < nOwned;
            if (ownedHere == 0) continue;  // ghosts only: no lists here

            // Candidates: the 3^D cells around the cell's parent on its own and every coarser
            // level, and the cells of the finer levels pushed to it (pushedRanges): ranges of
            // the sorted particles.
            Cell g = la.grid.cellOf(all[kb0].x);
            for (int d = 0; d < D; ++d) g[d] += la.grid.firstCell()[d];
            ranges.clear();
            std::size_t m = 0;
            auto gather = [&](Index kb, Index ke) {
                ranges.emplace_back(kb, ke);
                m += static_cast<std::size_t>(ke - kb);
            };
            for (int b = 0; b <= a; ++b) {
                const auto& lb = levels[b];
                Cell lo, hi;
                for (int d = 0; d < D; ++d) {
                    const std::int64_t parent = (g[d] >> (la.k - lb.k)) - lb.grid.firstCell()[d];
                    lo[d] = parent - 1;
                    hi[d] = parent + 1;
                }
                lb.grid.forEachRangeInBox(lo, hi, [&](Index kb, Index ke) { gather(lb.start + kb, lb.start + ke); });
            }
            for (Index q = pushedStart[c]; q < pushedStart[c + 1]; ++q) gather(pushed[q].first, pushed[q].second);
            // A cell of several owned particles copies its candidates and sorts them by index once
            // (each kept list then comes out sorted); one of one or two (the small cells of fine
            // levels) reads them in place and sorts each kept list.
            const bool merge = ownedHere > 2;
            const Candidate* cand = nullptr;
            if (merge) {
                near.resize(m);
                Candidate* to = near.data();
                for (const auto& [kb, ke] : ranges) to = std::copy(all + kb, all + ke, to);
                cand = mergeRunsByIndex(near, merged, runs);
            }

            for (Index k = kb0; k < ke0; ++k) {
                const Index i = all[k].j;
                if (i >= nOwned) continue;
                const Vector xi = all[k].x;
                const Real reachI = all[k].reach;
                const std::size_t start = buffer.size();
                buffer.resize(start + m);
                tests += m;
                J* out = buffer.data() + start;
                std::size_t count = 0;
                auto keep = [&](const Candidate* first, const Candidate* last) {
                    for (const Candidate* q = first; q < last; ++q) {
                        // Branch-free: always store the candidate, keep it if it passes.
                        const Real rc = std::max(reachI, q->reach);
                        const Real r2 = (q->x - xi).squaredNorm();
                        out[count] = static_cast<J>(q->j);
                        count += static_cast<std::size_t>((r2 < rc * rc) & (q->j != i));
                    }
                };
                if (merge) {
                    keep(cand, cand + m);
                } else {
                    for (const auto& [kb, ke] : ranges) keep(all + kb, all + ke);
                    std::sort(out, out + count);
                }
                buffer.resize(start + count);
                offsets[i + 1] = static_cast<Index>(count);
                listStart[i] = (static_cast<std::uint64_t>(t) << threadShift) | start;
            }
        }  // implicit barrier
#pragma omp single
        {
            for (Index i = 0; i < nOwned; ++i) offsets[i + 1] += offsets[i];
            neighbours.resize(static_cast<std::size_t>(offsets[nOwned]));
        }  // implicit barrier
#pragma omp for schedule(static)
        for (Index i = 0; i < nOwned; ++i) {
            const std::uint64_t where = listStart[i];
            const J* from = buffers[where >> threadShift].data() + (where & ((std::uint64_t(1) << threadShift) - 1));
            std::copy(from, from + (offsets[i + 1] - offsets[i]), neighbours.begin() + offsets[i]);
        }
    }
    distanceTests = tests;
}

constexpr Real maxCellsPerSide = 1099511627776.0;  // 2^40, as CellGrid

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
        sorted_.resize(n);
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
            detail::NeighbourCandidate<D>* out = sorted_.data() + begin;
#pragma omp parallel for schedule(static) if (count >= parallelMinimum)
            for (Index q = 0; q < count; ++q) {
                const Index i = member ? member[order[q]] : order[q];
                out[q] = {x[i], reachFactor_ * h[i], i};
            }
        }

        pushRanges(cells);
        findNeighbours<D, NeighbourIndex>(std::span<const Level>(levels_.data(), levelCount_), pushedStart_, pushed_,
                                          sorted_, nOwned, offsets_, neighbours_, scratch_, listStart_,
                                          distanceTests_);
    }
    x0_.assign(x.begin(), x.end());
    h0_.assign(h.begin(), h.end());
    built_ = true;
    ++builds_;
}

template <int D>
void NeighbourList<D>::pushRanges(Index cells) {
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
                Cell g = lb.grid.cellOf(sorted_[kb].x);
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
    std::size_t bytes = sorted_.capacity() * sizeof(detail::NeighbourCandidate<D>) +
                        listStart_.capacity() * sizeof(std::uint64_t) + levelOf_.capacity() +
                        members_.capacity() * sizeof(Index) + levelX_.capacity() * sizeof(Vector) +
                        pushedStart_.capacity() * sizeof(Index) + pushed_.capacity() * sizeof(pushed_[0]);
    for (const auto& b : scratch_) bytes += b.capacity() * sizeof(NeighbourIndex);
    return bytes;
}

template <int D>
void NeighbourList<D>::releaseScratch() {
    std::vector<detail::NeighbourCandidate<D>>().swap(sorted_);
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
