// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   The planar gas forces pass in vector lanes: the pair body of ForcesBody<D, false, false,
///   standard, MonaghanGingoldPair<false>> (ForcesPass.hpp has the equations) over the 4 x 4
///   cluster pairs (LaneTile-inl.h; Páll & Hess, Comput. Phys. Commun. 184 (2013) 2641), each
///   pair once within a block (LaneForcesBlock-inl.h). A lane (i, j) within r < support
///   max(h_i, h_j), r > 0 (LanePairTerms-inl.h):
///     grad_i W_ij = (F(r, h_i) + F(r, h_j))/2 x_ij,  F = (dW/dr)/r (one evaluation for a uniform h)
///     P_i = p_i/rho_i (own/rho_i + partner/rho_j),   P_j likewise    (PressureForm)
///     Pi_ij (v_ij . x_ij < 0) = (-alpha_ij c_ij mu_ij + beta_ij mu_ij^2) / rho_ij,
///         mu_ij = h_ij v_ij . x_ij / (r^2 + 0.01 h_ij^2)         (Monaghan & Gingold 1983)
///     i:  a -= m_j (P_i + P_j + Pi_ij) grad W,  de += m_j (selfWork P_i + pairWork (P_i + P_j) + Pi_ij/2) v_ij . grad W,
///         drho += V_j v_ij . grad W,  signal = max(signal, -mu_ij)
///     j:  the mirror (a += m_i (...) grad W, its own P_j in the work, V_i).
///   alpha_ij, beta_ij the means of the sides' (per-set coefficients, packed per particle) or
///   the one pair for every set. Compiled once per Highway target, chosen at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sph/LaneForces.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "sph/LaneArgs.hpp"
#include "sph/LaneForcesBlock-inl.h"
#include "sph/LanePairTerms-inl.h"

HWY_BEFORE_NAMESPACE();
namespace era {
namespace HWY_NAMESPACE {

/// The gas pair body (the file's description).
template <LaneKernelForm Form, int Dim, bool Uniform, bool PerSet>
struct GasForces {
    static constexpr int dim = Dim, sums = Dim + 3;
    using Side = GasSide<Dim>;
    using S = SumIndex<Dim>;

    template <class Load>
    static HWY_INLINE Side load(const LaneForcesArgs& a, Load&& load) {
        Side s;
        loadGas<Dim, Uniform, PerSet>(a, load, s);
        return s;
    }

    template <bool Both>
    static HWY_INLINE void pair(const LaneForcesArgs& a, const Side& i, const Side& j, VF* toI, VF* toJ) {
        const DF d;
        const PairLanes<Dim> p = pairGeometry<Form, Dim, Uniform>(a, i, j);
        const ViscousLanes viscous = viscousLanes<Dim, Uniform, PerSet>(a, p, i, j);
        const PressureLanes t = pressureLanes(i, j);
        const VF sum = hn::Add(t.termI, t.termJ);
        const VF scale = hn::Add(sum, viscous.Pi);
        const VF shared = hn::MulAdd(hn::Set(d, a.pairWork), sum, hn::Mul(hn::Set(d, 0.5), viscous.Pi));
        const VF selfWork = hn::Set(d, a.selfWork);
        const VF forceI = hn::Mul(j.m, scale);
        for (int c = 0; c < Dim; ++c) toI[c] = hn::NegMulAdd(forceI, p.g[c], toI[c]);
        toI[S::de] = hn::MulAdd(hn::Mul(j.m, hn::MulAdd(selfWork, t.termI, shared)), p.work, toI[S::de]);
        toI[S::drho] = hn::MulAdd(j.volume, p.work, toI[S::drho]);
        toI[S::signal] = hn::Max(toI[S::signal], viscous.signal);
        if constexpr (Both) {
            const VF forceJ = hn::Mul(i.m, scale);
            for (int c = 0; c < Dim; ++c) toJ[c] = hn::MulAdd(forceJ, p.g[c], toJ[c]);
            toJ[S::de] = hn::MulAdd(hn::Mul(i.m, hn::MulAdd(selfWork, t.termJ, shared)), p.work, toJ[S::de]);
            toJ[S::drho] = hn::MulAdd(i.volume, p.work, toJ[S::drho]);
            toJ[S::signal] = hn::Max(toJ[S::signal], viscous.signal);
        }
    }
};

template <int Dim, bool Uniform, bool PerSet>
void forcesForm(const LaneForcesArgs& a, Index begin, Index end) {
    using enum LaneKernelForm;
    if (a.s.kernel.form == wendlandC2) forcesBlock<GasForces<wendlandC2, Dim, Uniform, PerSet>>(a, begin, end);
    else forcesBlock<GasForces<cubicSpline, Dim, Uniform, PerSet>>(a, begin, end);
}

template <int Dim>
void forcesDim(const LaneForcesArgs& a, Index begin, Index end) {
    const bool perSet = a.f.alpha != nullptr;
    if (a.s.uniformH) {
        if (perSet) forcesForm<Dim, true, true>(a, begin, end);
        else forcesForm<Dim, true, false>(a, begin, end);
    } else {
        if (perSet) forcesForm<Dim, false, true>(a, begin, end);
        else forcesForm<Dim, false, false>(a, begin, end);
    }
}

void LaneForcesEntry(const LaneForcesArgs& a, Index begin, Index end) {
    if (a.s.dim == 2) forcesDim<2>(a, begin, end);
    else forcesDim<3>(a, begin, end);
}

}  // namespace HWY_NAMESPACE
}  // namespace era
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace era {
HWY_EXPORT(LaneForcesEntry);
void laneForcesBlock(const LaneForcesArgs& args, Index begin, Index end) {
    HWY_DYNAMIC_DISPATCH(LaneForcesEntry)(args, begin, end);
}
}  // namespace era
#endif
