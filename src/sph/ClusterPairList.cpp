// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/ClusterPairList.hpp"

#include <algorithm>

namespace era {

template <int D>
void deriveClusterPairs(const NeighbourList<D>& list, Index nOwned, Index nAll, ClusterPairList& L) {
    constexpr Index C = ClusterPairList::size;
    L.nOwned = nOwned;
    L.nAll = nAll;
    L.ownedPadded = (nOwned + C - 1) / C * C;
    L.packed = L.ownedPadded + (nAll - nOwned + C - 1) / C * C;
    L.nI = L.ownedPadded / C;
    L.offsets.assign(L.nI + 1, 0);
    const Index* offsets = list.offsets().data();
    const NeighbourIndex* neighbours = list.neighbours().data();
    // counted, then filled: two passes over the i-clusters (each sorts I's j-clusters)
#pragma omp parallel
    {
        std::vector<std::uint32_t> found;
#pragma omp for schedule(static)
        for (Index I = 0; I < L.nI; ++I) {
            found.clear();
            for (Index i = C * I; i < std::min(nOwned, C * I + C); ++i)
                for (Index k = offsets[i]; k < offsets[i + 1]; ++k)
                    found.push_back(static_cast<std::uint32_t>(L.packedIndex(neighbours[k]) / C));
            std::sort(found.begin(), found.end());
            L.offsets[I + 1] = std::unique(found.begin(), found.end()) - found.begin();
        }
#pragma omp single
        {
            for (Index I = 0; I < L.nI; ++I) L.offsets[I + 1] += L.offsets[I];
            L.j.resize(L.offsets.back());
            L.kept.resize(L.offsets.back());
            L.ends.assign(L.offsets.begin() + 1, L.offsets.end());
        }
#pragma omp for schedule(static)
        for (Index I = 0; I < L.nI; ++I) {
            found.clear();
            for (Index i = C * I; i < std::min(nOwned, C * I + C); ++i)
                for (Index k = offsets[i]; k < offsets[i + 1]; ++k)
                    found.push_back(static_cast<std::uint32_t>(L.packedIndex(neighbours[k]) / C));
            std::sort(found.begin(), found.end());
            std::unique(found.begin(), found.end());
            std::copy(found.begin(), found.begin() + (L.offsets[I + 1] - L.offsets[I]), L.j.begin() + L.offsets[I]);
            std::copy(found.begin(), found.begin() + (L.offsets[I + 1] - L.offsets[I]), L.kept.begin() + L.offsets[I]);
        }
    }
}

template void deriveClusterPairs<1>(const NeighbourList<1>&, Index, Index, ClusterPairList&);
template void deriveClusterPairs<2>(const NeighbourList<2>&, Index, Index, ClusterPairList&);
template void deriveClusterPairs<3>(const NeighbourList<3>&, Index, Index, ClusterPairList&);

}  // namespace era
