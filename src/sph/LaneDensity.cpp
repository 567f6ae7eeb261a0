// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `density summation` in vector lanes: rho_i = m_i W(0, h_i) + sum_j m_j W(r_ij, h_i)
///   (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543, eq. 2.7), the MassSumBody of the
///   scalar pass with mass(i, j) = m_j, over the 4 x 4 cluster pairs (LaneTile-inl.h; Páll &
///   Hess, Comput. Phys. Commun. 184 (2013) 2641), each pair once within a block: i's share
///   m_j W(r, h_i), j's m_i W(r, h_j), each zero past its own support. A uniform h (one
///   decision a pass) evaluates the kernel once a lane, a varying h twice. Compiled once per
///   Highway target (foreach_target), chosen at run time (HWY_DYNAMIC_DISPATCH).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sph/LaneDensity.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "sph/LaneArgs.hpp"
#include "sph/LaneTile-inl.h"

HWY_BEFORE_NAMESPACE();
namespace era {
namespace HWY_NAMESPACE {

template <LaneKernelForm Form, int Dim, bool Uniform>
struct DensityVisitor {
    using T = Tile;
    const LaneDensityArgs& a;
    VF xi[T::K][Dim], hInvI[T::K], mi[T::K], acc[T::K];

    HWY_INLINE void start(Index I) {
        const DF d;
        for (size_t k = 0; k < T::K; ++k) {
            for (int c = 0; c < Dim; ++c) xi[k][c] = T::loadI(a.f.x[c] + 4 * I, k);
            hInvI[k] = Uniform ? hn::Set(d, a.s.hInv) : T::loadI(a.f.hInv + 4 * I, k);
            mi[k] = T::loadI(a.f.m + 4 * I, k);
            acc[k] = hn::Zero(d);
        }
    }

    template <bool Both, bool Self>
    HWY_INLINE void tile(Index J) {
        const DF d;
        const Index j0 = 4 * J;
        VF xj[T::G][Dim], hInvJ[T::G], mj[T::G], accJ[T::G];
        for (size_t g = 0; g < T::G; ++g) {
            for (int c = 0; c < Dim; ++c) xj[g][c] = T::loadJ(a.f.x[c] + j0, g);
            if constexpr (!Uniform) hInvJ[g] = T::loadJ(a.f.hInv + j0, g);
            mj[g] = T::loadJ(a.f.m + j0, g);
            accJ[g] = hn::Zero(d);
        }
        const double sigma = a.s.kernel.sigma;
        for (size_t k = 0; k < T::K; ++k) {
            const size_t g = T::group(k);
            const VF dx = hn::Sub(xi[k][0], xj[g][0]);
            VF r2 = hn::Mul(dx, dx);
            for (int c = 1; c < Dim; ++c) {
                const VF dc = hn::Sub(xi[k][c], xj[g][c]);
                r2 = hn::MulAdd(dc, dc, r2);
            }
            // each side's kernel is zero past its own support: the lane needs no reach test
            // but for padding (far away: its shape is zero too) and the diagonal of I's own tile
            const VF r = hn::Sqrt(r2);
            VF wI = laneW<Form, Dim>(r, hInvI[k], sigma);
            if constexpr (Self) wI = hn::IfThenZeroElse(T::selfLanes(k), wI);
            acc[k] = hn::MulAdd(mj[g], wI, acc[k]);
            if constexpr (Both) {
                const VF wJ = Uniform ? wI : laneW<Form, Dim>(r, hInvJ[g], sigma);
                accJ[g] = hn::MulAdd(mi[k], wJ, accJ[g]);
            }
        }
        if constexpr (Both) T::addJ(a.received + j0, accJ);
    }
};

template <LaneKernelForm Form, int Dim, bool Uniform>
void densityBlock(const LaneDensityArgs& a, Index begin, Index end) {
    const ClusterPairList& L = *a.list;
    const Index zeroEnd = (end + 3) / 4 * 4;
    std::fill(a.received + begin, a.received + zeroEnd, 0.0);
    DensityVisitor<Form, Dim, Uniform> visit{a};
    for (Index I = begin / 4; I < (end + 3) / 4; ++I) {
        visit.start(I);
        visitClusterPairs(L, I, begin, end, visit);
        double s[4];
        Tile::sumI(visit.acc, s);
        for (Index m = 0; m < 4 && 4 * I + m < end; ++m) {
            const Index i = 4 * I + m;
            const Real hInv = a.f.hInv[i];
            Real hInvD = hInv * hInv;  // as Kernel::W0: w0 (1/h)^D
            if constexpr (Dim == 3) hInvD *= hInv;
            a.out[i] = a.f.m[i] * (a.w0 * hInvD) + (s[m] + a.received[i]);
        }
    }
}

template <int Dim, bool Uniform>
void densityForm(const LaneDensityArgs& a, Index begin, Index end) {
    if (a.s.kernel.form == LaneKernelForm::wendlandC2) densityBlock<LaneKernelForm::wendlandC2, Dim, Uniform>(a, begin, end);
    else densityBlock<LaneKernelForm::cubicSpline, Dim, Uniform>(a, begin, end);
}

void LaneDensityEntry(const LaneDensityArgs& a, Index begin, Index end) {
    if (a.s.dim == 2) {
        if (a.s.uniformH) densityForm<2, true>(a, begin, end);
        else densityForm<2, false>(a, begin, end);
    } else {
        if (a.s.uniformH) densityForm<3, true>(a, begin, end);
        else densityForm<3, false>(a, begin, end);
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace era
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace era {
HWY_EXPORT(LaneDensityEntry);
void laneDensityBlock(const LaneDensityArgs& args, Index begin, Index end) {
    HWY_DYNAMIC_DISPATCH(LaneDensityEntry)(args, begin, end);
}
}  // namespace era
#endif
