// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/ClusterPairList.hpp"

#include <algorithm>

namespace era {

namespace {

/// The sorted unique j-clusters of particles [first, last)'s lists, each list sorted by index
/// and the packed index monotone in it: a merge of their runs, appended to `out`.
template <class Packed>
void mergeClusters(const Index* offsets, const NeighbourIndex* neighbours, Index first, Index last, Packed&& clusterOf,
                   std::vector<std::uint32_t>& out) {
    constexpr int C = ClusterPairList::size;
    const NeighbourIndex* at[C];
    const NeighbourIndex* end[C];
    int lists = 0;
    for (Index i = first; i < last; ++i, ++lists) {
        at[lists] = neighbours + offsets[i];
        end[lists] = neighbours + offsets[i + 1];
    }
    std::uint32_t previous = ~std::uint32_t(0);
    for (;;) {
        // the smallest head's cluster; each list advanced past every entry of that cluster
        std::uint32_t least = ~std::uint32_t(0);
        for (int l = 0; l < lists; ++l)
            if (at[l] < end[l]) least = std::min(least, clusterOf(*at[l]));
        if (least == ~std::uint32_t(0)) break;
        for (int l = 0; l < lists; ++l)
            while (at[l] < end[l] && clusterOf(*at[l]) == least) ++at[l];
        if (least != previous) out.push_back(least);
        previous = least;
    }
}

}  // namespace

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
    const Index owned = nOwned, padded = L.ownedPadded;
    auto clusterOf = [=](NeighbourIndex j) {
        const Index k = static_cast<Index>(j);
        return static_cast<std::uint32_t>((k < owned ? k : k - owned + padded) / C);
    };
    // each thread merges a contiguous range of i-clusters into its own buffer (the ranges fixed
    // by the cluster count: the list is the same on any thread count), then one prefix sum
    // places the buffers
    constexpr Index chunk = 1024;
    const Index chunks = (L.nI + chunk - 1) / chunk;
    std::vector<std::vector<std::uint32_t>> found(static_cast<std::size_t>(chunks));
#pragma omp parallel for schedule(dynamic, 4)
    for (Index b = 0; b < chunks; ++b) {
        auto& out = found[b];
        out.clear();
        for (Index I = b * chunk; I < std::min(L.nI, (b + 1) * chunk); ++I) {
            const std::size_t before = out.size();
            mergeClusters(offsets, neighbours, C * I, std::min(nOwned, C * I + C), clusterOf, out);
            L.offsets[I + 1] = static_cast<Index>(out.size() - before);
        }
    }
    for (Index I = 0; I < L.nI; ++I) L.offsets[I + 1] += L.offsets[I];
    L.j.resize(L.offsets.back());
    L.kept.resize(L.offsets.back());
    L.ends.assign(L.offsets.begin() + 1, L.offsets.end());
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < chunks; ++b) {
        std::copy(found[b].begin(), found[b].end(), L.j.begin() + L.offsets[b * chunk]);
        std::copy(found[b].begin(), found[b].end(), L.kept.begin() + L.offsets[b * chunk]);
    }
}

template void deriveClusterPairs<1>(const NeighbourList<1>&, Index, Index, ClusterPairList&);
template void deriveClusterPairs<2>(const NeighbourList<2>&, Index, Index, ClusterPairList&);
template void deriveClusterPairs<3>(const NeighbourList<3>&, Index, Index, ClusterPairList&);

}  // namespace era
