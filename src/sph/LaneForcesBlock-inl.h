// SPDX-License-Identifier: GPL-3.0-or-later
// The block loop of a forces body in lanes (LaneForces.cpp, LaneSolidForces.cpp), compiled once
// per Highway target: each i-cluster's pruned list visited pairs-once (LaneTile-inl.h), the
// i-side sums kept for the whole list and reduced once, the j-side sums of each tile added to
// the block's `received`, and each owned particle's rates written from both. A Body has
//   dim, sums (the number of sums a side: a (dim), de, drho, the largest signal, then its own),
//   Side, template <class Load> Side load(args, load), template <bool Both> void
//   pair(args, i, j, VF* toI, VF* toJ).
// The finish: dv/dt, de/dt and (rateMask) drho/dt added to, the signal speed
// c_i + 1.2 (alpha_i c_i + beta_i max_j -mu_ij) set, and the sums past the signal (the
// solids' velocity gradient) stored over i's received shares (no tile adds to i after its
// finish: the clusters of a block are visited in increasing order, and a tile adds j-shares
// only to the j-clusters above its i-cluster).
#if defined(ERA_SPH_LANE_FORCES_BLOCK_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef ERA_SPH_LANE_FORCES_BLOCK_INL_H_
#undef ERA_SPH_LANE_FORCES_BLOCK_INL_H_
#else
#define ERA_SPH_LANE_FORCES_BLOCK_INL_H_
#endif

#include "sph/LaneArgs.hpp"
#include "sph/LaneTile-inl.h"

#include <hwy/highway.h>

#include <algorithm>

HWY_BEFORE_NAMESPACE();
namespace era {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// The positions of a side's sums.
template <int Dim>
struct SumIndex {
    static constexpr int de = Dim, drho = Dim + 1, signal = Dim + 2, extra = Dim + 3;
};

template <class Body>
struct ForcesVisitor {
    using T = Tile;
    static constexpr int Q = Body::sums;
    const LaneForcesArgs& a;
    typename Body::Side si[T::K];
    VF acc[T::K][Q];

    HWY_INLINE void start(Index I) {
        const DF d;
        for (size_t k = 0; k < T::K; ++k) {
            si[k] = Body::load(a, [&](const Real* p) { return T::loadI(p + 4 * I, k); });
            for (int q = 0; q < Q; ++q) acc[k][q] = hn::Zero(d);
        }
    }

    // Self needs no mask: the diagonal has r = 0, which the bodies exclude (as ForcesBody)
    template <bool Both, bool Self>
    HWY_INLINE void tile(Index J) {
        const DF d;
        const Index j0 = 4 * J;
        typename Body::Side sj[T::G];
        VF accJ[T::G][Q];
        for (size_t g = 0; g < T::G; ++g) {
            sj[g] = Body::load(a, [&](const Real* p) { return T::loadJ(p + j0, g); });
            for (int q = 0; q < Q; ++q) accJ[g][q] = hn::Zero(d);
        }
        for (size_t k = 0; k < T::K; ++k)
            Body::template pair<Both>(a, si[k], sj[T::group(k)], acc[k], accJ[T::group(k)]);
        if constexpr (Both) {
            VF v[T::G];
            for (int q = 0; q < Q; ++q) {
                for (size_t g = 0; g < T::G; ++g) v[g] = accJ[g][q];
                if (q == SumIndex<Body::dim>::signal) T::maxJ(a.received[q] + j0, v);
                else T::addJ(a.received[q] + j0, v);
            }
        }
    }
};

template <class Body>
void forcesBlock(const LaneForcesArgs& a, Index begin, Index end) {
    using T = Tile;
    constexpr int Dim = Body::dim, Q = Body::sums;
    using S = SumIndex<Dim>;
    const ClusterPairList& L = *a.list;
    const Index zeroEnd = (end + 3) / 4 * 4;
    for (int q = 0; q < Q; ++q) std::fill(a.received[q] + begin, a.received[q] + zeroEnd, 0.0);
    ForcesVisitor<Body> visit{a};
    for (Index I = begin / 4; I < (end + 3) / 4; ++I) {
        visit.start(I);
        visitClusterPairs(L, I, begin, end, visit);
        VF v[T::K];
        double sums[Q][4];
        for (int q = 0; q < Q; ++q) {
            for (size_t k = 0; k < T::K; ++k) v[k] = visit.acc[k][q];
            if (q == S::signal) T::maxI(v, sums[q]);
            else T::sumI(v, sums[q]);
        }
        for (Index m = 0; m < 4 && 4 * I + m < end; ++m) {
            const Index i = 4 * I + m;
            for (int c = 0; c < Dim; ++c) a.a[Dim * i + c] += sums[c][m] + a.received[c][i];
            a.dedt[i] += sums[S::de][m] + a.received[S::de][i];
            if (a.drhodt && !(a.rateMask && a.rateMask[i] == 0))
                a.drhodt[i] += a.f.rho[i] * (sums[S::drho][m] + a.received[S::drho][i]);
            const Real signal = std::max(sums[S::signal][m], a.received[S::signal][i]);
            const Real alpha = a.f.alpha ? a.f.alpha[i] : a.alpha, beta = a.f.beta ? a.f.beta[i] : a.beta;
            a.vsig[i] = a.f.c[i] + 1.2 * (alpha * a.f.c[i] + beta * signal);
            for (int q = S::extra; q < Q; ++q) a.received[q][i] += sums[q][m];
        }
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace era
HWY_AFTER_NAMESPACE();

#endif  // ERA_SPH_LANE_FORCES_BLOCK_INL_H_
