// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbours/NeighbourList.hpp"

#include "core/Error.hpp"
#include "neighbours/HilbertCurve.hpp"
#include "neighbours/RadixSort.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <omp.h>

namespace era {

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

    Real hMax = 0;
    Index bad = n;
#pragma omp parallel for schedule(static) reduction(max : hMax) reduction(min : bad)
    for (Index i = 0; i < n; ++i) {
        if (h[i] > 0 && std::isfinite(h[i]))
            hMax = std::max(hMax, h[i]);
        else
            bad = std::min(bad, i);
    }
    if (bad < n)
        throw Error(str() << "NeighbourList::build: h of particle " << bad << " is " << h[bad]
                          << "; smoothing lengths must be positive and finite");

    built_ = false;
    nOwned_ = nOwned;
    support_ = support;
    skin_ = settings_.skinFraction * support * hMax;
    offsets_.assign(static_cast<std::size_t>(nOwned) + 1, 0);
    neighbours_.clear();
    if (n > 0) {
        grid_.build(x, support * hMax + skin_, settings_.maxCellsPerParticle);

        const Index* order = grid_.order().data();
        shSorted_.resize(n);
        Real* sh = shSorted_.data();
#pragma omp parallel for schedule(static)
        for (Index k = 0; k < n; ++k) sh[k] = support * h[order[k]];

        const Vector* xs = grid_.sortedX().data();
        const Real skin = skin_;
        constexpr Index block = 256;
        const Index nBlocks = (nOwned + block - 1) / block;
#pragma omp parallel
        {
            std::vector<Index> local(block * 64);  // one block's lists, back to back
            std::vector<Index> count(block);
            // Blocks are handed out dynamically (clustered particles are uneven work) and appended
            // in block order, so the CSR array is built in one pass.
#pragma omp for ordered schedule(dynamic, 1)
            for (Index b = 0; b < nBlocks; ++b) {
                const Index i0 = b * block;
                const Index i1 = std::min(nOwned, i0 + block);
                Index used = 0;
                for (Index i = i0; i < i1; ++i) {
                    const Vector xi = x[i];
                    const Real shi = support * h[i];
                    const Index start = used;
                    grid_.forEachAdjacentRange(grid_.cellOf(xi), [&](Index kb, Index ke) {
                        if (used + (ke - kb) > static_cast<Index>(local.size()))
                            local.resize(std::max<std::size_t>(2 * local.size(), used + (ke - kb)));
                        Index* out = local.data();
                        for (Index k = kb; k < ke; ++k) {
                            // Branch-free: always store the candidate, keep it if it passes.
                            const Real rc = std::max(shi, sh[k]) + skin;
                            const Real r2 = (xs[k] - xi).squaredNorm();
                            const Index j = order[k];
                            out[used] = j;
                            used += static_cast<Index>((r2 < rc * rc) & (j != i));
                        }
                    });
                    std::sort(local.begin() + start, local.begin() + used);
                    count[i - i0] = used - start;
                }
#pragma omp ordered
                {
                    neighbours_.insert(neighbours_.end(), local.begin(), local.begin() + used);
                    for (Index i = i0; i < i1; ++i) offsets_[i + 1] = offsets_[i] + count[i - i0];
                }
            }
        }
    }
    x0_.assign(x.begin(), x.end());
    h0_.assign(h.begin(), h.end());
    built_ = true;
    ++builds_;
}

template <int D>
bool NeighbourList<D>::needsRebuild(const std::vector<Vector>& x, const std::vector<Real>& h) const {
    if (!built_ || x.size() != x0_.size() || h.size() != h0_.size()) return true;
    const Index n = static_cast<Index>(x.size());
    Real d2Max = 0, dhMax = 0;
    bool bad = false;
#pragma omp parallel for schedule(static) reduction(max : d2Max, dhMax) reduction(|| : bad)
    for (Index i = 0; i < n; ++i) {
        const Real d2 = (x[i] - x0_[i]).squaredNorm();
        const Real dh = h[i] - h0_[i];
        bad = bad || !std::isfinite(d2) || !std::isfinite(dh);
        d2Max = std::max(d2Max, d2);
        dhMax = std::max(dhMax, dh);
    }
    return bad || 2 * std::sqrt(d2Max) + support_ * dhMax > skin_;
}

template <int D>
double NeighbourList<D>::meanNeighbours() const {
    return nOwned_ > 0 ? static_cast<double>(neighbours_.size()) / static_cast<double>(nOwned_) : 0.0;
}

template <int D>
std::size_t NeighbourList<D>::bytes() const {
    return (offsets_.capacity() + neighbours_.capacity()) * sizeof(Index) + x0_.capacity() * sizeof(Vector) +
           (h0_.capacity() + shSorted_.capacity()) * sizeof(Real) + grid_.bytes();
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
#pragma omp parallel for schedule(static)
        for (Index k = 0; k < m; ++k) {
            typename HilbertCurve<D>::Cell c;
            for (int d = 0; d < D; ++d)
                c[d] = std::min<std::uint64_t>(static_cast<std::uint64_t>(std::floor((x[b + k][d] - lo[d]) * inv)), top);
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
