// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   The per-evaluation prune of the cluster-pair list (Páll & Hess, Comput. Phys. Commun. 184
///   (2013) 2641, section 3.3, dynamic pruning): of i-cluster I's listed j-clusters (within the
///   cut-off and skin at the last build) keep, in order, those with a pair of particles closer
///   than the reach support max(h_i, h_j) at the packed positions now: the same test the lanes
///   make, so that no pair within the support is lost and the tiles without one are not visited.
///   A tile with a pair at r = 0 (I's own; a particle and its mirror image) is kept. Compiled once
///   per Highway target, chosen at run time; also the name of the chosen target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sph/LanePrune.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>
#include <hwy/targets.h>

#include "sph/LaneArgs.hpp"
#include "sph/LaneTile-inl.h"

HWY_BEFORE_NAMESPACE();
namespace era {
namespace HWY_NAMESPACE {

template <int Dim, bool Uniform>
void pruneRange(const LanePruneArgs& a, Index iBegin, Index iEnd) {
    using T = Tile;
    const DF d;
    ClusterPairList& L = *a.list;
    const VF support = hn::Set(d, a.s.kernel.support);
    const VF uniformReach = hn::Set(d, a.s.kernel.support * a.s.h);
    for (Index I = iBegin; I < iEnd; ++I) {
        VF xi[T::K][Dim], hi[T::K];
        for (size_t k = 0; k < T::K; ++k) {
            for (int c = 0; c < Dim; ++c) xi[k][c] = T::loadI(a.f.x[c] + 4 * I, k);
            if constexpr (!Uniform) hi[k] = T::loadI(a.f.h + 4 * I, k);
        }
        Index out = L.offsets[I];
        for (Index e = L.offsets[I]; e < L.offsets[I + 1]; ++e) {
            const Index J = L.j[e], j0 = 4 * J;
            VF xj[T::G][Dim], hj[T::G];
            for (size_t g = 0; g < T::G; ++g) {
                for (int c = 0; c < Dim; ++c) xj[g][c] = T::loadJ(a.f.x[c] + j0, g);
                if constexpr (!Uniform) hj[g] = T::loadJ(a.f.h + j0, g);
            }
            auto any = hn::FirstN(d, 0);
            for (size_t k = 0; k < T::K; ++k) {
                const size_t g = T::group(k);
                VF r2 = hn::Zero(d);
                for (int c = 0; c < Dim; ++c) {
                    const VF dc = hn::Sub(xi[k][c], xj[g][c]);
                    r2 = hn::MulAdd(dc, dc, r2);
                }
                const VF reach = Uniform ? uniformReach : hn::Mul(support, hn::Max(hi[k], hj[g]));
                any = hn::Or(any, hn::Lt(r2, hn::Mul(reach, reach)));
            }
            L.kept[out] = static_cast<std::uint32_t>(J);
            out += !hn::AllFalse(d, any);
        }
        L.ends[I] = out;
    }
}

void LanePruneEntry(const LanePruneArgs& a, Index iBegin, Index iEnd) {
    if (a.s.dim == 2) {
        if (a.s.uniformH) pruneRange<2, true>(a, iBegin, iEnd);
        else pruneRange<2, false>(a, iBegin, iEnd);
    } else {
        if (a.s.uniformH) pruneRange<3, true>(a, iBegin, iEnd);
        else pruneRange<3, false>(a, iBegin, iEnd);
    }
}

const char* LaneTargetEntry() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace era
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace era {
HWY_EXPORT(LanePruneEntry);
HWY_EXPORT(LaneTargetEntry);
void lanePruneRange(const LanePruneArgs& args, Index iBegin, Index iEnd) {
    HWY_DYNAMIC_DISPATCH(LanePruneEntry)(args, iBegin, iEnd);
}
const char* laneTarget() { return HWY_DYNAMIC_DISPATCH(LaneTargetEntry)(); }
}  // namespace era
#endif
