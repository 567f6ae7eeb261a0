// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   The planar gas forces pass in vector lanes: the pair body of ForcesBody<D, false, false,
///   standard, MonaghanGingoldPair<false>> (ForcesPass.hpp has the equations) over the 4 x 4
///   cluster pairs (LaneTile-inl.h; Páll & Hess, Comput. Phys. Commun. 184 (2013) 2641), each
///   pair once within a block. A lane (i, j) within r < support max(h_i, h_j), r > 0:
///     grad_i W_ij = (F(r, h_i) + F(r, h_j))/2 x_ij,  F = (dW/dr)/r (one evaluation for a uniform h)
///     P_i = p_i/rho_i (own/rho_i + partner/rho_j),   P_j likewise    (PressureForm)
///     Pi_ij (v_ij . x_ij < 0) = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij,
///         mu_ij = h_ij v_ij . x_ij / (r^2 + 0.01 h_ij^2)         (Monaghan & Gingold 1983)
///     i:  a -= m_j (P_i + P_j + Pi_ij) grad W,  de += m_j (selfWork P_i + pairWork (P_i + P_j) + Pi_ij/2) v_ij . grad W,
///         drho += V_j v_ij . grad W,  signal = max(signal, -mu_ij)
///     j:  the mirror (a += m_i (...) grad W, its own P_j in the work, V_i).
///   One alpha and one beta for every set (the pass's caller checks). Compiled once per Highway
///   target, chosen at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sph/LaneForces.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "sph/LaneArgs.hpp"
#include "sph/LaneTile-inl.h"

HWY_BEFORE_NAMESPACE();
namespace era {
namespace HWY_NAMESPACE {

/// One side's fields in lanes.
template <int Dim>
struct SideLanes {
    VF x[Dim], v[Dim], h, hInv, m, rho, pOverRho, invRho, c, volume;
};

/// One side's sums in lanes.
template <int Dim>
struct SideSums {
    VF a[Dim], de, drho, mu;
};

template <int Dim>
HWY_INLINE SideSums<Dim> zeroSums() {
    const DF d;
    SideSums<Dim> s;
    for (int c = 0; c < Dim; ++c) s.a[c] = hn::Zero(d);
    s.de = s.drho = s.mu = hn::Zero(d);
    return s;
}

template <int Dim, bool Uniform, class Load>
HWY_INLINE SideLanes<Dim> loadSide(const LaneForcesArgs& a, Load&& load) {
    const DF d;
    SideLanes<Dim> s;
    for (int c = 0; c < Dim; ++c) {
        s.x[c] = load(a.f.x[c]);
        s.v[c] = load(a.f.v[c]);
    }
    if constexpr (Uniform) {
        s.h = hn::Set(d, a.s.h);
        s.hInv = hn::Set(d, a.s.hInv);
    } else {
        s.h = load(a.f.h);
        s.hInv = load(a.f.hInv);
    }
    s.m = load(a.f.m);
    s.rho = load(a.f.rho);
    s.pOverRho = load(a.f.pOverRho);
    s.invRho = load(a.f.invRho);
    s.c = load(a.f.c);
    s.volume = load(a.f.volume);
    return s;
}

/// The pair of lanes (i, j): both sides' shares.
template <LaneKernelForm Form, int Dim, bool Uniform, bool Both>
HWY_INLINE void pairLanes(const LaneForcesArgs& a, const SideLanes<Dim>& i, const SideLanes<Dim>& j, SideSums<Dim>& toI,
                          SideSums<Dim>& toJ) {
    const DF d;
    const VF zero = hn::Zero(d);
    VF dx[Dim];
    VF r2 = zero;
    for (int c = 0; c < Dim; ++c) {
        dx[c] = hn::Sub(i.x[c], j.x[c]);
        r2 = hn::MulAdd(dx[c], dx[c], r2);
    }
    const VF support = hn::Set(d, a.s.kernel.support);
    const VF reach = Uniform ? hn::Mul(support, i.h) : hn::Mul(support, hn::Max(i.h, j.h));
    const auto inside = hn::And(hn::Lt(r2, hn::Mul(reach, reach)), hn::Gt(r2, zero));
    const VF r = hn::Sqrt(r2);
    const double sigma = a.s.kernel.sigma;
    VF F = laneF<Form, Dim>(r, i.hInv, sigma);
    if constexpr (!Uniform) F = hn::Mul(hn::Set(d, 0.5), hn::Add(F, laneF<Form, Dim>(r, j.hInv, sigma)));
    F = hn::IfThenElseZero(inside, F);
    VF g[Dim];
    VF vdotx = zero, work = zero;
    for (int c = 0; c < Dim; ++c) {
        g[c] = hn::Mul(F, dx[c]);
        const VF dv = hn::Sub(i.v[c], j.v[c]);
        vdotx = hn::MulAdd(dv, dx[c], vdotx);
        work = hn::MulAdd(dv, g[c], work);
    }
    // the viscosity: one division gives mu_ij and 1/rho_ij (= 2 distance inverse)
    const VF hij = Uniform ? i.h : hn::Mul(hn::Set(d, 0.5), hn::Add(i.h, j.h));
    const auto approaching = hn::And(inside, hn::Lt(vdotx, zero));
    const VF distance = hn::MulAdd(hn::Mul(hn::Set(d, 0.01), hij), hij, r2);
    const VF rhoSum = hn::Add(i.rho, j.rho);
    const VF inverse = hn::Div(hn::Set(d, 1.0), hn::Mul(distance, rhoSum));
    const VF muij = hn::Mul(hn::Mul(hn::Mul(hij, vdotx), rhoSum), inverse);
    const VF linear = hn::Mul(hn::Mul(hn::Set(d, -0.5 * a.alpha), hn::Add(i.c, j.c)), muij);
    const VF Pi = hn::IfThenElseZero(approaching, hn::Mul(hn::MulAdd(hn::Mul(hn::Set(d, a.beta), muij), muij, linear),
                                                          hn::Mul(hn::Mul(hn::Set(d, 2.0), distance), inverse)));
    const VF signal = hn::IfThenElseZero(approaching, hn::Neg(muij));
    // the pressure form's terms
    const VF own = hn::Set(d, a.own), partner = hn::Set(d, a.partner);
    const VF termI = hn::Mul(i.pOverRho, hn::MulAdd(own, i.invRho, hn::Mul(partner, j.invRho)));
    const VF termJ = hn::Mul(j.pOverRho, hn::MulAdd(own, j.invRho, hn::Mul(partner, i.invRho)));
    const VF sum = hn::Add(termI, termJ);
    const VF scale = hn::Add(sum, Pi);
    const VF shared = hn::MulAdd(hn::Set(d, a.pairWork), sum, hn::Mul(hn::Set(d, 0.5), Pi));
    const VF selfWork = hn::Set(d, a.selfWork);
    const VF forceI = hn::Mul(j.m, scale);
    for (int c = 0; c < Dim; ++c) toI.a[c] = hn::NegMulAdd(forceI, g[c], toI.a[c]);
    toI.de = hn::MulAdd(hn::Mul(j.m, hn::MulAdd(selfWork, termI, shared)), work, toI.de);
    toI.drho = hn::MulAdd(j.volume, work, toI.drho);
    toI.mu = hn::Max(toI.mu, signal);
    if constexpr (Both) {
        const VF forceJ = hn::Mul(i.m, scale);
        for (int c = 0; c < Dim; ++c) toJ.a[c] = hn::MulAdd(forceJ, g[c], toJ.a[c]);
        toJ.de = hn::MulAdd(hn::Mul(i.m, hn::MulAdd(selfWork, termJ, shared)), work, toJ.de);
        toJ.drho = hn::MulAdd(i.volume, work, toJ.drho);
        toJ.mu = hn::Max(toJ.mu, signal);
    }
}

template <LaneKernelForm Form, int Dim, bool Uniform>
struct ForcesVisitor {
    using T = Tile;
    const LaneForcesArgs& a;
    SideLanes<Dim> si[T::K];
    SideSums<Dim> acc[T::K];

    HWY_INLINE void start(Index I) {
        for (size_t k = 0; k < T::K; ++k) {
            si[k] = loadSide<Dim, Uniform>(a, [&](const Real* p) { return T::loadI(p + 4 * I, k); });
            acc[k] = zeroSums<Dim>();
        }
    }

    // Self needs no mask: the diagonal has r = 0, which the body excludes (as ForcesBody)
    template <bool Both, bool Self>
    HWY_INLINE void tile(Index J) {
        const Index j0 = 4 * J;
        SideLanes<Dim> sj[T::G];
        SideSums<Dim> accJ[T::G];
        for (size_t g = 0; g < T::G; ++g) {
            sj[g] = loadSide<Dim, Uniform>(a, [&](const Real* p) { return T::loadJ(p + j0, g); });
            accJ[g] = zeroSums<Dim>();
        }
        for (size_t k = 0; k < T::K; ++k)
            pairLanes<Form, Dim, Uniform, Both>(a, si[k], sj[T::group(k)], acc[k], accJ[T::group(k)]);
        if constexpr (Both) {
            VF v[T::G];
            for (int c = 0; c < Dim; ++c) {
                for (size_t g = 0; g < T::G; ++g) v[g] = accJ[g].a[c];
                T::addJ(a.received[c] + j0, v);
            }
            for (size_t g = 0; g < T::G; ++g) v[g] = accJ[g].de;
            T::addJ(a.received[Dim] + j0, v);
            for (size_t g = 0; g < T::G; ++g) v[g] = accJ[g].drho;
            T::addJ(a.received[Dim + 1] + j0, v);
            for (size_t g = 0; g < T::G; ++g) v[g] = accJ[g].mu;
            T::maxJ(a.received[Dim + 2] + j0, v);
        }
    }
};

template <LaneKernelForm Form, int Dim, bool Uniform>
void forcesBlock(const LaneForcesArgs& a, Index begin, Index end) {
    using T = Tile;
    const ClusterPairList& L = *a.list;
    const Index zeroEnd = (end + 3) / 4 * 4;
    for (int q = 0; q < Dim + 3; ++q) std::fill(a.received[q] + begin, a.received[q] + zeroEnd, 0.0);
    ForcesVisitor<Form, Dim, Uniform> visit{a};
    for (Index I = begin / 4; I < (end + 3) / 4; ++I) {
        visit.start(I);
        visitClusterPairs(L, I, begin, end, visit);
        VF v[T::K];
        double sums[Dim + 3][4];
        for (int c = 0; c < Dim; ++c) {
            for (size_t k = 0; k < T::K; ++k) v[k] = visit.acc[k].a[c];
            T::sumI(v, sums[c]);
        }
        for (size_t k = 0; k < T::K; ++k) v[k] = visit.acc[k].de;
        T::sumI(v, sums[Dim]);
        for (size_t k = 0; k < T::K; ++k) v[k] = visit.acc[k].drho;
        T::sumI(v, sums[Dim + 1]);
        for (size_t k = 0; k < T::K; ++k) v[k] = visit.acc[k].mu;
        T::maxI(v, sums[Dim + 2]);
        for (Index m = 0; m < 4 && 4 * I + m < end; ++m) {
            const Index i = 4 * I + m;
            for (int c = 0; c < Dim; ++c) a.a[Dim * i + c] += sums[c][m] + a.received[c][i];
            a.dedt[i] += sums[Dim][m] + a.received[Dim][i];
            if (a.drhodt && !(a.rateMask && a.rateMask[i] == 0))
                a.drhodt[i] += a.f.rho[i] * (sums[Dim + 1][m] + a.received[Dim + 1][i]);
            const Real signal = std::max(sums[Dim + 2][m], a.received[Dim + 2][i]);
            a.vsig[i] = a.f.c[i] + 1.2 * (a.alpha * a.f.c[i] + a.beta * signal);
        }
    }
}

template <int Dim, bool Uniform>
void forcesForm(const LaneForcesArgs& a, Index begin, Index end) {
    if (a.s.kernel.form == LaneKernelForm::wendlandC2) forcesBlock<LaneKernelForm::wendlandC2, Dim, Uniform>(a, begin, end);
    else forcesBlock<LaneKernelForm::cubicSpline, Dim, Uniform>(a, begin, end);
}

void LaneForcesEntry(const LaneForcesArgs& a, Index begin, Index end) {
    if (a.s.dim == 2) {
        if (a.s.uniformH) forcesForm<2, true>(a, begin, end);
        else forcesForm<2, false>(a, begin, end);
    } else {
        if (a.s.uniformH) forcesForm<3, true>(a, begin, end);
        else forcesForm<3, false>(a, begin, end);
    }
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
