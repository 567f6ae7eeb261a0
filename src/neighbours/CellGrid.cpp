// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbours/CellGrid.hpp"

#include "core/Error.hpp"
#include "neighbours/RadixSort.hpp"

#include <limits>
#include <utility>

#include <omp.h>

namespace era {

namespace {

/// Bounding box of the points, exact (independent of the thread count); throws on a
/// non-finite position.
template <int D>
void boundingBox(const std::vector<typename Dim<D>::Vector>& x, typename Dim<D>::Vector& lo,
                 typename Dim<D>::Vector& hi) {
    using Vector = typename Dim<D>::Vector;
    const Index n = static_cast<Index>(x.size());
    lo = Vector::Constant(std::numeric_limits<Real>::infinity());
    hi = -lo;
    Index bad = -1;
#pragma omp parallel if (n >= parallelMinimum)
    {
        Vector tlo = lo, thi = hi;
        Index tbad = -1;
#pragma omp for schedule(static) nowait
        for (Index i = 0; i < n; ++i) {
            if (!x[i].allFinite()) {
                if (tbad < 0) tbad = i;
                continue;
            }
            tlo = tlo.cwiseMin(x[i]);
            thi = thi.cwiseMax(x[i]);
        }
#pragma omp critical(eraCellGridBox)
        {
            lo = lo.cwiseMin(tlo);
            hi = hi.cwiseMax(thi);
            if (tbad >= 0 && (bad < 0 || tbad < bad)) bad = tbad;
        }
    }
    if (bad >= 0) {
        str s;
        s << "CellGrid: position of particle " << bad << " is not finite (";
        for (int d = 0; d < D; ++d) s << (d ? " " : "") << x[bad][d];
        throw Error(s << ")");
    }
}

constexpr Real maxPerSide = 1099511627776.0;  // 2^40 cells per side

}  // namespace

template <int D>
void CellGrid<D>::build(const std::vector<Vector>& x, Real minCellSize, Real maxCellsPerParticle) {
    const Index n = static_cast<Index>(x.size());
    if (!(minCellSize > 0) || !std::isfinite(minCellSize))
        throw Error(str() << "CellGrid: cell size " << minCellSize << " must be positive and finite");
    if (n == 0) {
        bin(x, Vector::Zero(), Vector::Zero(), Vector::Zero(), minCellSize, maxCellsPerParticle);
        return;
    }
    Vector lo, hi;
    boundingBox<D>(x, lo, hi);

    // Cells per side for a given cell size, in floating point (may exceed any integer).
    auto cellsPerSide = [&](Real cs) {
        const Real inv = 1 / cs;
        Real nMax = 1;
        for (int d = 0; d < D; ++d) nMax = std::max(nMax, std::floor((hi[d] - lo[d]) * inv) + 1);
        return nMax;
    };
    // Rounding margin: cell coordinates carry a relative error of a few eps, i.e. up to
    // ~3 eps * nMax cells; two points closer than minCellSize must still be in adjacent cells.
    Real cs = minCellSize * (1 + roundingMargin(cellsPerSide(minCellSize)));
    // Integer cell coordinates: at most 2^40 cells per side (beyond that the positions cannot
    // resolve the cells anyway); only then is the cell enlarged.
    if (const Real nMax = cellsPerSide(cs); nMax > maxPerSide) cs *= 1.01 * nMax / maxPerSide;
    bin(x, lo, hi, lo, cs, maxCellsPerParticle);
}

template <int D>
void CellGrid<D>::buildOnLattice(const std::vector<Vector>& x, const Vector& origin, Real cellSize,
                                 Real maxCellsPerParticle) {
    if (!(cellSize > 0) || !std::isfinite(cellSize))
        throw Error(str() << "CellGrid: cell size " << cellSize << " must be positive and finite");
    if (!origin.allFinite()) throw Error("CellGrid: the lattice origin is not finite");
    if (x.empty()) {
        bin(x, origin, origin, origin, cellSize, maxCellsPerParticle);
        return;
    }
    Vector lo, hi;
    boundingBox<D>(x, lo, hi);
    const Real inv = 1 / cellSize;
    for (int d = 0; d < D; ++d) {
        if (lo[d] < origin[d])
            throw Error(str() << "CellGrid: a point lies below the lattice origin in direction " << d << " ("
                              << lo[d] << " < " << origin[d] << ")");
        if (std::floor((hi[d] - origin[d]) * inv) - std::floor((lo[d] - origin[d]) * inv) + 1 > maxPerSide)
            throw Error(str() << "CellGrid: more than 2^40 lattice cells of side " << cellSize
                              << " per side between the points in direction " << d);
    }
    bin(x, lo, hi, origin, cellSize, maxCellsPerParticle);
}

template <int D>
void CellGrid<D>::bin(const std::vector<Vector>& x, const Vector& boxLo, const Vector& boxHi, const Vector& origin,
                      Real cs, Real maxCellsPerParticle) {
    const Index n = static_cast<Index>(x.size());
    order_.resize(n);
    keys_.resize(n);
    occupied_ = 0;
    cellBegin_.assign(1, 0);
    cellStart_.clear();
    table_.clear();
    wide_ = false;
    lo_ = origin;
    cellSize_ = cs;
    invCellSize_ = 1 / cs;
    first_.fill(0);
    if (n == 0) {
        n_.fill(1);
        hashed_ = false;
        return;
    }

    // The cells between the points, the same arithmetic as cellOf: no coordinate exceeds n_d - 1.
    Real cellsTotal = 1;
    for (int d = 0; d < D; ++d) {
        const Real first = std::floor((boxLo[d] - lo_[d]) * invCellSize_);
        first_[d] = static_cast<std::int64_t>(first);
        n_[d] = static_cast<std::int64_t>(std::floor((boxHi[d] - lo_[d]) * invCellSize_) - first) + 1;
        cellsTotal *= static_cast<Real>(n_[d]);
    }
    constexpr Real maxLinear = 4.611686018427387904e18;  // 2^62: the linear cell key fits 64 bits
    wide_ = cellsTotal >= maxLinear;
    hashed_ = wide_ || cellsTotal > maxCellsPerParticle * static_cast<Real>(n);

    // Stable sort of the particles by cell: by the linear key c0 + n0 (c1 + n1 c2) when it fits
    // 64 bits, otherwise (wide grid) by the coordinates, least significant first.
    std::uint64_t* keys = keys_.data();
    if (!wide_) {
        std::uint64_t nCells = 1;
        for (int d = 0; d < D; ++d) nCells *= static_cast<std::uint64_t>(n_[d]);
#pragma omp parallel for schedule(static) if (n >= parallelMinimum)
        for (Index i = 0; i < n; ++i) {
            keys_[i] = linearKey(cellOf(x[i]));
            order_[i] = i;
        }
        if (!hashed_ && nCells <= static_cast<std::uint64_t>(n)) {
            countingSortByCell(nCells);
            return;
        }
        radixSortPairs(keys_, order_, bitWidth(nCells - 1), keyScratch_, orderScratch_);
        keys = keys_.data();
    } else {
        cells_.resize(n);
#pragma omp parallel for schedule(static) if (n >= parallelMinimum)
        for (Index i = 0; i < n; ++i) {
            cells_[i] = cellOf(x[i]);
            order_[i] = i;
        }
        for (int d = 0; d < D; ++d) {
#pragma omp parallel for schedule(static) if (n >= parallelMinimum)
            for (Index k = 0; k < n; ++k) keys_[k] = static_cast<std::uint64_t>(cells_[order_[k]][d]);
            radixSortPairs(keys_, order_, bitWidth(static_cast<std::uint64_t>(n_[d] - 1)), keyScratch_,
                           orderScratch_);
        }
        keys = nullptr;
    }
    // Sorted positions k-1 and k in different cells.
    auto newCell = [&](Index k) {
        if (k == 0) return true;
        if (keys) return keys[k] != keys[k - 1];
        return cells_[order_[k]] != cells_[order_[k - 1]];
    };

    // Runs of equal cells = occupied cells: count per thread block, prefix, fill (parallel).
    {
        std::vector<Index> blockCount;
#pragma omp parallel if (n >= parallelMinimum)
        {
            const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#pragma omp single
            blockCount.assign(static_cast<std::size_t>(nt) + 1, 0);
            const Index lo = n * t / nt, hi = n * (t + 1) / nt;
            Index count = 0;
            for (Index k = lo; k < hi; ++k) count += newCell(k);
            blockCount[t + 1] = count;
#pragma omp barrier
#pragma omp single
            {
                for (int s = 0; s < nt; ++s) blockCount[s + 1] += blockCount[s];
                cellBegin_.resize(static_cast<std::size_t>(blockCount[nt]) + 1);
                cellBegin_.back() = n;
            }
            Index at = blockCount[t];
            for (Index k = lo; k < hi; ++k)
                if (newCell(k)) cellBegin_[at++] = k;
        }
        occupied_ = static_cast<Index>(cellBegin_.size()) - 1;
    }

    if (!hashed_) {
        // cellStart[c] = first sorted position with key >= c, for c = 0 .. nCells.
        std::uint64_t nCells = 1;
        for (int d = 0; d < D; ++d) nCells *= static_cast<std::uint64_t>(n_[d]);
        cellStart_.resize(nCells + 1);
        Index* start = cellStart_.data();
#pragma omp parallel if (n >= parallelMinimum)
        {
#pragma omp for schedule(static) nowait
            for (Index k = 0; k < n; ++k) {
                const std::uint64_t first = k == 0 ? 0 : keys[k - 1] + 1;
                for (std::uint64_t c = first; c <= keys[k]; ++c) start[c] = k;
            }
#pragma omp for schedule(static)
            for (std::uint64_t c = keys[n - 1] + 1; c <= nCells; ++c) start[c] = n;
        }
    } else {
        // Occupied cells only, keyed by their coordinates, in a table at most half full.
        std::uint64_t capacity = 16;
        while (capacity < 2 * static_cast<std::uint64_t>(occupied_)) capacity <<= 1;
        table_.assign(capacity, Slot{});
        mask_ = capacity - 1;
        for (Index c = 0; c < occupied_; ++c) {
            const Cell cell = cellOf(x[order_[cellBegin_[c]]]);
            std::uint64_t s = hash(cell) & mask_;
            while (table_[s].begin >= 0) s = (s + 1) & mask_;
            table_[s] = Slot{cell, cellBegin_[c], cellBegin_[c + 1]};
        }
    }
    if (wide_) cells_ = {};
}

template <int D>
void CellGrid<D>::countingSortByCell(std::uint64_t nCells) {
    const Index n = static_cast<Index>(order_.size());
    cellStart_.resize(nCells + 1);
    Index* start = cellStart_.data();
    const std::uint64_t* keys = keys_.data();
    Index* order = order_.data();
#pragma omp parallel if (n >= parallelMinimum)
    {
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#pragma omp single
        histogram_.assign(static_cast<std::size_t>(nt) * nCells, 0);
        Index* count = histogram_.data() + static_cast<std::size_t>(t) * nCells;
        const Index lo = n * t / nt, hi = n * (t + 1) / nt;
        for (Index i = lo; i < hi; ++i) ++count[keys[i]];
#pragma omp barrier
#pragma omp single
        {
            // exclusive prefix over (cell, thread): each cell's particles by thread block, so by index
            Index running = 0;
            for (std::uint64_t c = 0; c < nCells; ++c) {
                start[c] = running;
                for (int s = 0; s < nt; ++s) {
                    Index& at = histogram_[static_cast<std::size_t>(s) * nCells + c];
                    const Index size = at;
                    at = running;
                    running += size;
                }
            }
            start[nCells] = running;
        }
        for (Index i = lo; i < hi; ++i) order[count[keys[i]]++] = i;
    }
    cellBegin_.clear();
    for (std::uint64_t c = 0; c < nCells; ++c)
        if (start[c + 1] > start[c]) cellBegin_.push_back(start[c]);
    occupied_ = static_cast<Index>(cellBegin_.size());
    cellBegin_.push_back(n);
}

template <int D>
std::size_t CellGrid<D>::bytes() const {
    return order_.capacity() * sizeof(Index) +
           (cellStart_.capacity() + cellBegin_.capacity()) * sizeof(Index) + table_.capacity() * sizeof(Slot) +
           (keys_.capacity() + keyScratch_.capacity()) * sizeof(std::uint64_t) +
           (orderScratch_.capacity() + histogram_.capacity()) * sizeof(Index);
}

template <int D>
void CellGrid<D>::releaseScratch() {
    std::vector<std::uint64_t>().swap(keys_);
    std::vector<std::uint64_t>().swap(keyScratch_);
    std::vector<Index>().swap(orderScratch_);
    std::vector<Index>().swap(histogram_);
}

template class CellGrid<1>;
template class CellGrid<2>;
template class CellGrid<3>;

}  // namespace era
