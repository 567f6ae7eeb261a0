// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The cluster-pair list of the vector-lane pair pass (the NBNXM scheme of GROMACS: Páll &
///   Hess, Comput. Phys. Commun. 184 (2013) 2641, section 3): consecutive particles of the
///   spatially sorted store form clusters of 4; i-cluster I holds the owned particles
///   [4I, 4I + 4), and a j-cluster J the packed particles [4J, 4J + 4) (PackedFields: the owned
///   ones padded to a multiple of 4, then the ghosts, so a cluster never mixes the two; ghosts
///   are j-clusters only). Cluster pair (I, J) is listed when a particle of I lists a particle
///   of J in the particle neighbour list (|x_i - x_j| < support max(h_i, h_j) + skin,
///   NeighbourList), so the list is derived from that list at each of its builds, without a
///   second grid search:
///       J(I) = sorted unique { packed(j) / 4 : j in list(i), i in I }.
///   Each list is in increasing J, the result a function of the particle list alone (not of
///   the thread count). It is valid while the particle list is (the distance test in the lanes
///   uses the present positions; the list only says which tiles can hold a pair).
///
///   The prune (Páll & Hess's dynamic pruning, section 3.3): of I's built entries, those that
///   still hold a pair within the support at the present positions are copied, in order, to
///   the front of I's stretch of `kept`, which ends at `ends[I]` (LanePrune.cpp), once per
///   evaluation; the visits read `kept`.
///
///   Memory: 8 bytes a cluster pair (built and kept), against the particle list's 4 a pair.

#include "core/Types.hpp"
#include "neighbours/NeighbourList.hpp"

#include <cstdint>
#include <vector>

namespace era {

struct ClusterPairList {
    static constexpr int size = 4;  ///< particles per cluster (i and j)
    Index nOwned = 0;               ///< owned particles
    Index nAll = 0;                 ///< owned particles and ghosts
    Index ownedPadded = 0;          ///< where the ghosts start in the packed order (a multiple of 4)
    Index packed = 0;               ///< packed particles: owned, padding, ghosts, padding
    Index nI = 0;                   ///< i-clusters
    std::vector<Index> offsets;     ///< I's j-clusters are j[offsets[I] .. offsets[I+1]) (built)
    std::vector<std::uint32_t> j;   ///< increasing within each I; the prune reorders none
    std::vector<Index> ends;        ///< the pruned ends (ends[I] <= offsets[I+1]); the built ends before a prune
    std::vector<std::uint32_t> kept;  ///< the pruned j-clusters (same offsets as j)

    /// The packed index of particle or ghost k of the neighbour list.
    Index packedIndex(Index k) const { return k < nOwned ? k : k - nOwned + ownedPadded; }
    Index begin(Index I) const { return offsets[I]; }
    Index end(Index I) const { return ends[I]; }
};

/// The cluster pairs of `list` over its nOwned particles and its ghosts (the class description);
/// OpenMP parallel over i-clusters. The pruned view starts as the whole list.
template <int D>
void deriveClusterPairs(const NeighbourList<D>& list, Index nOwned, Index nAll, ClusterPairList& out);

/// Particles per block of the vector-lane pairs-once loops: pairBlockSize, a multiple of 4 so
/// that no cluster straddles two blocks (a function of the particle count alone).
template <int D>
inline Index clusterBlockSize(Index n) {
    return std::max<Index>(ClusterPairList::size, pairBlockSize<D>(n) / ClusterPairList::size * ClusterPairList::size);
}

}  // namespace era
