// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   The planar solid forces pass in vector lanes: the pair body of ForcesBody<D, false, true,
///   standard, MonaghanGingoldPair<false>> (ForcesPass.hpp has the equations; Libersky &
///   Petschek 1991, Gray, Monaghan & Swift 2001) over the 4 x 4 cluster pairs, each pair once
///   within a block (LaneForcesBlock-inl.h), with the gas terms of LanePairTerms-inl.h. With
///   T_i = S_i/rho_i^2 + f_ij^n R_i (R, f_ij = W_ij / ((W(dp_i) + W(dp_j))/2), n = max(n_i, n_j):
///   Monaghan 2000, J. Comput. Phys. 159:290; the term is absent where n = 0) and
///   g = grad_i W_ij, a lane (i, j) adds
///     i:  a  += m_j ((T_i + T_j) g - (P_i + P_j + Pi_ij) g)
///         de += m_j (selfWork (P_i v.g - v.T_i g) + pairWork ((P_i + P_j) v.g - v.(T_i + T_j) g) + Pi_ij/2 v.g)
///         drho += V_j v.g,  gradV -= V_j v_ij g^T,  signal = max(signal, -mu_ij)
///     j:  the mirror (a -= m_i (...), its own P_j and T_j in the work, V_i),
///   v = v_ij, selfWork and pairWork the PressureForm's (ownWork - otherWork, otherWork). S and R
///   are symmetric: their Dim (Dim + 1)/2 components are packed (symmetricIndex). A set without
///   strength (a gas among solids) has S = 0, R = 0, n = 0. The velocity gradient goes to
///   args.gradV, from which the caller forms the stress rate (SolidStress::rates) outside the
///   lanes. Compiled once per Highway target, chosen at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sph/LaneSolidForces.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "sph/LaneArgs.hpp"
#include "sph/LaneForcesBlock-inl.h"
#include "sph/LanePairTerms-inl.h"

HWY_BEFORE_NAMESPACE();
namespace era {
namespace HWY_NAMESPACE {

/// f^n for the integer exponents n = 0 .. 8 of each lane, 0 where n = 0 (powerOf's
/// multiplications: f^n as the product of f, f^2, f^4, f^8 by the bits of n).
HWY_INLINE VF lanePowerOf(VF f, VF n) {
    const DF d;
    const hn::RebindToSigned<DF> di;
    const auto bits = hn::ConvertTo(di, n);
    const VF one = hn::Set(d, 1.0);
    auto factor = [&](int bit, VF power) {
        return hn::IfThenElse(hn::RebindMask(d, hn::TestBit(bits, hn::Set(di, bit))), power, one);
    };
    const VF f2 = hn::Mul(f, f), f4 = hn::Mul(f2, f2);
    const VF low = hn::Mul(factor(1, f), factor(2, f2)), high = hn::Mul(factor(4, f4), factor(8, hn::Mul(f4, f4)));
    const VF product = hn::Mul(low, high);
    return hn::IfThenElseZero(hn::Gt(n, hn::Zero(d)), product);
}

/// The solid pair body (the file's description); Artificial: with the artificial stress.
template <LaneKernelForm Form, int Dim, bool Uniform, bool PerSet, bool Artificial>
struct SolidForces {
    static constexpr int dim = Dim, components = Dim * (Dim + 1) / 2, sums = Dim + 3 + Dim * Dim;
    using S = SumIndex<Dim>;
    struct Side {
        GasSide<Dim> gas;
        VF stress[components];      ///< S/rho^2
        VF artificial[components];  ///< R (Artificial)
        VF wRef, exponent;          ///< W(dp), n (Artificial)
    };

    template <class Load>
    static HWY_INLINE Side load(const LaneForcesArgs& a, Load&& load) {
        Side s;
        loadGas<Dim, Uniform, PerSet>(a, load, s.gas);
        for (int c = 0; c < components; ++c) s.stress[c] = load(a.f.stress[c]);
        if constexpr (Artificial) {
            for (int c = 0; c < components; ++c) s.artificial[c] = load(a.f.artificial[c]);
            s.wRef = load(a.f.wRef);
            s.exponent = load(a.f.exponent);
        }
        return s;
    }

    template <bool Both>
    static HWY_INLINE void pair(const LaneForcesArgs& a, const Side& I, const Side& J, VF* toI, VF* toJ) {
        const DF d;
        const GasSide<Dim>&i = I.gas, &j = J.gas;
        const PairLanes<Dim> p = pairGeometry<Form, Dim, Uniform>(a, i, j);
        // T_i, T_j: each side's stress over rho^2 (symmetric components)
        VF Ti[components], Tj[components];
        ViscousLanes viscous;
        if constexpr (Artificial) {
            viscous = viscousLanes<Dim, Uniform, PerSet, true>(a, p, i, j, hn::Add(I.wRef, J.wRef));
            const VF W = pairKernel<Form, Dim, Uniform>(a, p, i, j);
            const VF f = hn::Mul(hn::Mul(hn::Set(d, 2.0), W), viscous.reciprocal);  // W / mean W(dp)
            const VF fn = lanePowerOf(f, hn::Max(I.exponent, J.exponent));
            for (int c = 0; c < components; ++c) {
                Ti[c] = hn::MulAdd(fn, I.artificial[c], I.stress[c]);
                Tj[c] = hn::MulAdd(fn, J.artificial[c], J.stress[c]);
            }
        } else {
            viscous = viscousLanes<Dim, Uniform, PerSet>(a, p, i, j);
            for (int c = 0; c < components; ++c) {
                Ti[c] = I.stress[c];
                Tj[c] = J.stress[c];
            }
        }
        // the stress forces T g of each side and their work v_ij . T g
        VF forceI[Dim], forceJ[Dim];
        VF workI = hn::Zero(d), workJ = hn::Zero(d);
        for (int r = 0; r < Dim; ++r) {
            forceI[r] = hn::Mul(Ti[symmetricIndex(Dim, r, 0)], p.g[0]);
            forceJ[r] = hn::Mul(Tj[symmetricIndex(Dim, r, 0)], p.g[0]);
            for (int c = 1; c < Dim; ++c) {
                forceI[r] = hn::MulAdd(Ti[symmetricIndex(Dim, r, c)], p.g[c], forceI[r]);
                forceJ[r] = hn::MulAdd(Tj[symmetricIndex(Dim, r, c)], p.g[c], forceJ[r]);
            }
            workI = hn::MulAdd(p.dv[r], forceI[r], workI);
            workJ = hn::MulAdd(p.dv[r], forceJ[r], workJ);
        }
        const PressureLanes t = pressureLanes(i, j);
        const VF sum = hn::Add(t.termI, t.termJ);
        const VF scale = hn::Add(sum, viscous.Pi);
        // the pair's force on i per unit m_j: (T_i + T_j) g - (P_i + P_j + Pi_ij) g
        VF force[Dim];
        for (int c = 0; c < Dim; ++c) force[c] = hn::NegMulAdd(scale, p.g[c], hn::Add(forceI[c], forceJ[c]));
        const VF selfWork = hn::Set(d, a.selfWork);
        const VF shared = hn::MulAdd(hn::Set(d, a.pairWork), hn::MulSub(sum, p.work, hn::Add(workI, workJ)),
                                     hn::Mul(hn::Mul(hn::Set(d, 0.5), viscous.Pi), p.work));
        for (int c = 0; c < Dim; ++c) toI[c] = hn::MulAdd(j.m, force[c], toI[c]);
        toI[S::de] = hn::MulAdd(j.m, hn::MulAdd(selfWork, hn::MulSub(t.termI, p.work, workI), shared), toI[S::de]);
        toI[S::drho] = hn::MulAdd(j.volume, p.work, toI[S::drho]);
        toI[S::signal] = hn::Max(toI[S::signal], viscous.signal);
        if constexpr (Both) {
            for (int c = 0; c < Dim; ++c) toJ[c] = hn::NegMulAdd(i.m, force[c], toJ[c]);
            toJ[S::de] = hn::MulAdd(i.m, hn::MulAdd(selfWork, hn::MulSub(t.termJ, p.work, workJ), shared), toJ[S::de]);
            toJ[S::drho] = hn::MulAdd(i.volume, p.work, toJ[S::drho]);
            toJ[S::signal] = hn::Max(toJ[S::signal], viscous.signal);
        }
        // gradV_i -= V_j v_ij g^T, gradV_j -= V_i v_ij g^T (column-major: (r, c) at r + Dim c)
        for (int c = 0; c < Dim; ++c)
            for (int r = 0; r < Dim; ++r) {
                const VF term = hn::Mul(p.dv[r], p.g[c]);
                const int q = S::extra + r + Dim * c;
                toI[q] = hn::NegMulAdd(j.volume, term, toI[q]);
                if constexpr (Both) toJ[q] = hn::NegMulAdd(i.volume, term, toJ[q]);
            }
    }
};

template <int Dim, bool Uniform, bool PerSet, bool Artificial>
void solidForm(const LaneForcesArgs& a, Index begin, Index end) {
    using enum LaneKernelForm;
    if (a.s.kernel.form == wendlandC2)
        forcesBlock<SolidForces<wendlandC2, Dim, Uniform, PerSet, Artificial>>(a, begin, end);
    else
        forcesBlock<SolidForces<cubicSpline, Dim, Uniform, PerSet, Artificial>>(a, begin, end);
}

template <int Dim, bool Uniform, bool PerSet>
void solidStress(const LaneForcesArgs& a, Index begin, Index end) {
    if (a.material == LaneMaterial::artificial) solidForm<Dim, Uniform, PerSet, true>(a, begin, end);
    else solidForm<Dim, Uniform, PerSet, false>(a, begin, end);
}

template <int Dim>
void solidDim(const LaneForcesArgs& a, Index begin, Index end) {
    const bool perSet = a.f.alpha != nullptr;
    if (a.s.uniformH) {
        if (perSet) solidStress<Dim, true, true>(a, begin, end);
        else solidStress<Dim, true, false>(a, begin, end);
    } else {
        if (perSet) solidStress<Dim, false, true>(a, begin, end);
        else solidStress<Dim, false, false>(a, begin, end);
    }
}

void LaneSolidForcesEntry(const LaneForcesArgs& a, Index begin, Index end) {
    if (a.s.dim == 2) solidDim<2>(a, begin, end);
    else solidDim<3>(a, begin, end);
}

}  // namespace HWY_NAMESPACE
}  // namespace era
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace era {
HWY_EXPORT(LaneSolidForcesEntry);
void laneSolidForcesBlock(const LaneForcesArgs& args, Index begin, Index end) {
    HWY_DYNAMIC_DISPATCH(LaneSolidForcesEntry)(args, begin, end);
}
}  // namespace era
#endif
