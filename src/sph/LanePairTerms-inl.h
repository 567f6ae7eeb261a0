// SPDX-License-Identifier: GPL-3.0-or-later
// The terms the forces bodies in lanes share (LaneForces.cpp, LaneSolidForces.cpp), compiled
// once per Highway target: one side's gas fields, the pair geometry with the pair-mean kernel
// gradient, the Monaghan-Gingold viscosity and the pressure form's terms (ForcesPass.hpp and
// MonaghanGingold.hpp have the equations). A lane (i, j) is inside when 0 < r < support
// max(h_i, h_j); outside it the gradient, Pi_ij and the signal are zero.
#if defined(ERA_SPH_LANE_PAIR_TERMS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef ERA_SPH_LANE_PAIR_TERMS_INL_H_
#undef ERA_SPH_LANE_PAIR_TERMS_INL_H_
#else
#define ERA_SPH_LANE_PAIR_TERMS_INL_H_
#endif

#include "sph/LaneArgs.hpp"
#include "sph/LaneKernel-inl.h"

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace era {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// One side's gas fields in lanes (alpha, beta: the per-set viscosity coefficients, PerSet only).
template <int Dim>
struct GasSide {
    VF x[Dim], v[Dim], h, hInv, m, rho, ownPressure, partnerPressure, invRho, c, volume, alpha, beta;
};

/// Side s from the packed fields through load(const Real*) -> VF (an i or a j cluster's lanes).
template <int Dim, bool Uniform, bool PerSet, class Load>
HWY_INLINE void loadGas(const LaneForcesArgs& a, Load&& load, GasSide<Dim>& s) {
    const DF d;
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
    s.ownPressure = load(a.f.ownPressure);
    s.partnerPressure = load(a.f.partnerPressure);
    s.invRho = load(a.f.invRho);
    s.c = load(a.f.c);
    s.volume = load(a.f.volume);
    if constexpr (PerSet) {
        s.alpha = load(a.f.alpha);
        s.beta = load(a.f.beta);
    }
}

/// The geometry of the lanes (i, j): x_ij, v_ij, grad_i W_ij = (F(r, h_i) + F(r, h_j))/2 x_ij
/// (one evaluation for a uniform h; zero outside), v_ij . x_ij and v_ij . grad_i W_ij.
template <int Dim>
struct PairLanes {
    hn::Mask<DF> inside;
    VF dx[Dim], dv[Dim], g[Dim];
    VF r2, r, vdotx, work;
};

template <LaneKernelForm Form, int Dim, bool Uniform>
HWY_INLINE PairLanes<Dim> pairGeometry(const LaneForcesArgs& a, const GasSide<Dim>& i, const GasSide<Dim>& j) {
    const DF d;
    const VF zero = hn::Zero(d);
    PairLanes<Dim> p;
    p.r2 = zero;
    for (int c = 0; c < Dim; ++c) {
        p.dx[c] = hn::Sub(i.x[c], j.x[c]);
        p.r2 = hn::MulAdd(p.dx[c], p.dx[c], p.r2);
    }
    const VF support = hn::Set(d, a.s.kernel.support);
    const VF reach = Uniform ? hn::Mul(support, i.h) : hn::Mul(support, hn::Max(i.h, j.h));
    p.inside = hn::And(hn::Lt(p.r2, hn::Mul(reach, reach)), hn::Gt(p.r2, zero));
    p.r = hn::Sqrt(p.r2);
    const double sigma = a.s.kernel.sigma;
    VF F = laneF<Form, Dim>(p.r, i.hInv, sigma);
    if constexpr (!Uniform) F = hn::Mul(hn::Set(d, 0.5), hn::Add(F, laneF<Form, Dim>(p.r, j.hInv, sigma)));
    F = hn::IfThenElseZero(p.inside, F);
    p.vdotx = p.work = zero;
    for (int c = 0; c < Dim; ++c) {
        p.g[c] = hn::Mul(F, p.dx[c]);
        p.dv[c] = hn::Sub(i.v[c], j.v[c]);
        p.vdotx = hn::MulAdd(p.dv[c], p.dx[c], p.vdotx);
        p.work = hn::MulAdd(p.dv[c], p.g[c], p.work);
    }
    return p;
}

/// W_ij = (W(r, h_i) + W(r, h_j))/2 (one evaluation for a uniform h).
template <LaneKernelForm Form, int Dim, bool Uniform>
HWY_INLINE VF pairKernel(const LaneForcesArgs& a, const PairLanes<Dim>& p, const GasSide<Dim>& i,
                         const GasSide<Dim>& j) {
    const DF d;
    const double sigma = a.s.kernel.sigma;
    const VF W = laneW<Form, Dim>(p.r, i.hInv, sigma);
    if constexpr (Uniform) return W;
    else return hn::Mul(hn::Set(d, 0.5), hn::Add(W, laneW<Form, Dim>(p.r, j.hInv, sigma)));
}

/// Pi_ij and the pair's signal -mu_ij of an approaching pair (zero elsewhere; MonaghanGingold.hpp):
///   mu_ij = h_ij v_ij . x_ij / (r^2 + 0.01 h_ij^2),  Pi_ij = (-alpha_ij c_ij mu_ij + beta_ij mu_ij^2) / rho_ij,
/// alpha_ij, beta_ij the pair means of the sides' (PerSet) or the uniform ones. One division
/// gives mu_ij and 1/rho_ij; with Fused it also gives `reciprocal` = 1/`also`.
struct ViscousLanes {
    VF Pi, signal, reciprocal;
};

template <int Dim, bool Uniform, bool PerSet, bool Fused = false>
HWY_INLINE ViscousLanes viscousLanes(const LaneForcesArgs& a, const PairLanes<Dim>& p, const GasSide<Dim>& i,
                                     const GasSide<Dim>& j, VF also = VF()) {
    const DF d;
    const VF zero = hn::Zero(d);
    ViscousLanes out;
    const VF hij = Uniform ? i.h : hn::Mul(hn::Set(d, 0.5), hn::Add(i.h, j.h));
    const auto approaching = hn::And(p.inside, hn::Lt(p.vdotx, zero));
    const VF distance = hn::MulAdd(hn::Mul(hn::Set(d, 0.01), hij), hij, p.r2);
    const VF rhoSum = hn::Add(i.rho, j.rho);
    VF inverse;  // 1 / (distance rhoSum)
    if constexpr (Fused) {
        const VF denominator = hn::Mul(distance, rhoSum);
        const VF both = hn::Div(hn::Set(d, 1.0), hn::Mul(denominator, also));
        inverse = hn::Mul(both, also);
        out.reciprocal = hn::Mul(both, denominator);
    } else {
        inverse = hn::Div(hn::Set(d, 1.0), hn::Mul(distance, rhoSum));
    }
    const VF muij = hn::Mul(hn::Mul(hn::Mul(hij, p.vdotx), rhoSum), inverse);
    // -alpha_ij c_ij = -(alpha_i + alpha_j)/2 (c_i + c_j)/2
    const VF alphaTerm = PerSet ? hn::Mul(hn::Set(d, -0.25), hn::Add(i.alpha, j.alpha)) : hn::Set(d, -0.5 * a.alpha);
    const VF betaIJ = PerSet ? hn::Mul(hn::Set(d, 0.5), hn::Add(i.beta, j.beta)) : hn::Set(d, a.beta);
    const VF linear = hn::Mul(hn::Mul(alphaTerm, hn::Add(i.c, j.c)), muij);
    out.Pi = hn::IfThenElseZero(approaching, hn::Mul(hn::MulAdd(hn::Mul(betaIJ, muij), muij, linear),
                                                     hn::Mul(hn::Mul(hn::Set(d, 2.0), distance), inverse)));
    out.signal = hn::IfThenElseZero(approaching, hn::Neg(muij));
    return out;
}

/// The pressure form's terms P_i = p_i/rho_i (own/rho_i + partner/rho_j) and P_j (PressureForm),
/// from the packed own p/rho^2 and partner p/rho.
struct PressureLanes {
    VF termI, termJ;
};

template <int Dim>
HWY_INLINE PressureLanes pressureLanes(const GasSide<Dim>& i, const GasSide<Dim>& j) {
    return {hn::MulAdd(i.partnerPressure, j.invRho, i.ownPressure),
            hn::MulAdd(j.partnerPressure, i.invRho, j.ownPressure)};
}

}  // namespace HWY_NAMESPACE
}  // namespace era
HWY_AFTER_NAMESPACE();

#endif  // ERA_SPH_LANE_PAIR_TERMS_INL_H_
