// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbours/CellGrid.hpp"

#include "core/Error.hpp"
#include "neighbours/RadixSort.hpp"

#include <limits>

#include <omp.h>

namespace era {

template <int D>
void CellGrid<D>::build(const std::vector<Vector>& x, Real minCellSize, Real maxCellsPerParticle) {
    const Index n = static_cast<Index>(x.size());
    if (!(minCellSize > 0) || !std::isfinite(minCellSize))
        throw Error(str() << "CellGrid: cell size " << minCellSize << " must be positive and finite");

    order_.resize(n);
    keys_.resize(n);
    occupied_ = 0;
    cellBegin_.assign(1, 0);
    cellStart_.clear();
    table_.clear();
    if (n == 0) {
        n_.fill(1);
        lo_.setZero();
        cellSize_ = minCellSize;
        invCellSize_ = 1 / minCellSize;
        hashed_ = false;
        return;
    }

    // Bounding box (exact min/max: independent of the thread count), and a finiteness check.
    Vector lo = Vector::Constant(std::numeric_limits<Real>::infinity());
    Vector hi = -lo;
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

    // Cells per side for a given cell size, in floating point (may exceed any integer).
    auto cellsPerSide = [&](Real cs, std::array<Real, D>& nd) {
        const Real inv = 1 / cs;
        Real total = 1;
        for (int d = 0; d < D; ++d) {
            nd[d] = std::floor((hi[d] - lo[d]) * inv) + 1;
            total *= nd[d];
        }
        return total;
    };
    std::array<Real, D> nd;
    cellsPerSide(minCellSize, nd);
    const Real nMax = *std::max_element(nd.begin(), nd.end());
    // Rounding margin: cell coordinates carry a relative error of a few eps, i.e. up to
    // ~3 eps * nMax cells; two points closer than minCellSize must still be in adjacent cells.
    Real cs = minCellSize * (1 + 16 * std::numeric_limits<Real>::epsilon() * (nMax + 2));
    constexpr Real maxCells = 4.611686018427387904e18;  // 2^62: the linear key stays in 64 bits
    for (Real total = cellsPerSide(cs, nd); total >= maxCells; total = cellsPerSide(cs, nd))
        cs *= 1.01 * std::pow(total / (0.25 * maxCells), 1.0 / D);

    lo_ = lo;
    cellSize_ = cs;
    invCellSize_ = 1 / cs;
    std::uint64_t nCells = 1;
    for (int d = 0; d < D; ++d) {
        // Same arithmetic as cellOf, so that no coordinate exceeds n_d - 1.
        n_[d] = static_cast<std::int64_t>(std::floor((hi[d] - lo[d]) * invCellSize_)) + 1;
        nCells *= static_cast<std::uint64_t>(n_[d]);
    }
    hashed_ = static_cast<Real>(nCells) > maxCellsPerParticle * static_cast<Real>(n);

    // Linear cell keys, then a stable sort of the particles by key.
#pragma omp parallel for schedule(static) if (n >= parallelMinimum)
    for (Index i = 0; i < n; ++i) {
        const Cell c = cellOf(x[i]);
        std::uint64_t key = 0, stride = 1;
        for (int d = 0; d < D; ++d) {
            key += static_cast<std::uint64_t>(c[d]) * stride;
            stride *= static_cast<std::uint64_t>(n_[d]);
        }
        keys_[i] = key;
        order_[i] = i;
    }
    radixSortPairs(keys_, order_, bitWidth(nCells - 1), keyScratch_, orderScratch_);

    const std::uint64_t* keys = keys_.data();

    // Runs of equal keys = occupied cells: count per thread block, prefix, fill (parallel).
    {
        std::vector<Index> blockCount;
#pragma omp parallel if (n >= parallelMinimum)
        {
            const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#pragma omp single
            blockCount.assign(static_cast<std::size_t>(nt) + 1, 0);
            const Index lo = n * t / nt, hi = n * (t + 1) / nt;
            Index count = 0;
            for (Index k = lo; k < hi; ++k) count += (k == 0 || keys[k] != keys[k - 1]);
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
                if (k == 0 || keys[k] != keys[k - 1]) cellBegin_[at++] = k;
        }
        occupied_ = static_cast<Index>(cellBegin_.size()) - 1;
    }

    if (!hashed_) {
        // cellStart[c] = first sorted position with key >= c, for c = 0 .. nCells.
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
        // Occupied cells only, in a table at most half full.
        std::uint64_t capacity = 16;
        while (capacity < 2 * static_cast<std::uint64_t>(occupied_)) capacity <<= 1;
        table_.assign(capacity, Slot{});
        mask_ = capacity - 1;
        for (Index c = 0; c < occupied_; ++c) {
            const std::uint64_t key = keys[cellBegin_[c]];
            std::uint64_t s = mix(key) & mask_;
            while (table_[s].key != emptyKey) s = (s + 1) & mask_;
            table_[s] = Slot{key, cellBegin_[c], cellBegin_[c + 1]};
        }
    }
}

template <int D>
std::size_t CellGrid<D>::bytes() const {
    return order_.capacity() * sizeof(Index) +
           (cellStart_.capacity() + cellBegin_.capacity()) * sizeof(Index) + table_.capacity() * sizeof(Slot) +
           (keys_.capacity() + keyScratch_.capacity()) * sizeof(std::uint64_t) +
           orderScratch_.capacity() * sizeof(Index);
}

template class CellGrid<1>;
template class CellGrid<2>;
template class CellGrid<3>;

}  // namespace era
