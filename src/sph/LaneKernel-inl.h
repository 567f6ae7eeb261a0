// SPDX-License-Identifier: GPL-3.0-or-later
// The kernel shapes in vector lanes (LaneKernel.hpp has the formulas), compiled once per
// Highway target: included by the per-target translation units after hwy/highway.h.
#if defined(ERA_SPH_LANE_KERNEL_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef ERA_SPH_LANE_KERNEL_INL_H_
#undef ERA_SPH_LANE_KERNEL_INL_H_
#else
#define ERA_SPH_LANE_KERNEL_INL_H_
#endif

#include "sph/LaneKernel.hpp"

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace era {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<double>;
using VF = hn::Vec<DF>;

/// f(q), zero for q >= 2.
template <LaneKernelForm Form>
HWY_INLINE VF laneShape(VF q) {
    const DF d;
    const auto within = hn::Lt(q, hn::Set(d, 2.0));
    if constexpr (Form == LaneKernelForm::wendlandC2) {
        const VF a = hn::NegMulAdd(hn::Set(d, 0.5), q, hn::Set(d, 1.0));  // 1 - q/2
        const VF a2 = hn::Mul(a, a);
        return hn::IfThenElseZero(within, hn::Mul(hn::Mul(a2, a2), hn::MulAdd(hn::Set(d, 2.0), q, hn::Set(d, 1.0))));
    } else {
        const VF q2 = hn::Mul(q, q);
        // 1 - 3/2 q^2 + 3/4 q^3 = 1 + q^2 (3/4 q - 3/2)
        const VF inner = hn::MulAdd(q2, hn::MulAdd(hn::Set(d, 0.75), q, hn::Set(d, -1.5)), hn::Set(d, 1.0));
        const VF b = hn::Sub(hn::Set(d, 2.0), q);
        const VF outer = hn::Mul(hn::Set(d, 0.25), hn::Mul(hn::Mul(b, b), b));
        return hn::IfThenElseZero(within, hn::IfThenElse(hn::Lt(q, hn::Set(d, 1.0)), inner, outer));
    }
}

/// f'(q)/q, zero for q >= 2 (finite at q = 0).
template <LaneKernelForm Form>
HWY_INLINE VF laneShapeGradient(VF q) {
    const DF d;
    const auto within = hn::Lt(q, hn::Set(d, 2.0));
    if constexpr (Form == LaneKernelForm::wendlandC2) {
        const VF a = hn::NegMulAdd(hn::Set(d, 0.5), q, hn::Set(d, 1.0));
        return hn::IfThenElseZero(within, hn::Mul(hn::Set(d, -5.0), hn::Mul(hn::Mul(a, a), a)));
    } else {
        const auto innerPiece = hn::Lt(q, hn::Set(d, 1.0));
        const VF inner = hn::MulAdd(hn::Set(d, 2.25), q, hn::Set(d, -3.0));
        const VF b = hn::Sub(hn::Set(d, 2.0), q);
        // the division only where q >= 1 (elsewhere by 1: no infinity in a discarded lane)
        const VF safeQ = hn::IfThenElse(innerPiece, hn::Set(d, 1.0), q);
        const VF outer = hn::Div(hn::Mul(hn::Set(d, -0.75), hn::Mul(b, b)), safeQ);
        return hn::IfThenElseZero(within, hn::IfThenElse(innerPiece, inner, outer));
    }
}

/// h^-P for P = 1 .. 5 from hInv.
template <int P>
HWY_INLINE VF lanePower(VF x) {
    if constexpr (P == 1) return x;
    else if constexpr (P == 2) return hn::Mul(x, x);
    else if constexpr (P == 3) return hn::Mul(hn::Mul(x, x), x);
    else if constexpr (P == 4) return hn::Mul(hn::Mul(x, x), hn::Mul(x, x));
    else return hn::Mul(hn::Mul(hn::Mul(x, x), hn::Mul(x, x)), x);
}

/// W(r, h) = sigma h^-D f(r/h) from 1/h.
template <LaneKernelForm Form, int Dim>
HWY_INLINE VF laneW(VF r, VF hInv, double sigma) {
    const DF d;
    return hn::Mul(hn::Mul(hn::Set(d, sigma), lanePower<Dim>(hInv)), laneShape<Form>(hn::Mul(r, hInv)));
}

/// (dW/dr)/r = sigma h^-(D+2) f'(q)/q from 1/h.
template <LaneKernelForm Form, int Dim>
HWY_INLINE VF laneF(VF r, VF hInv, double sigma) {
    const DF d;
    return hn::Mul(hn::Mul(hn::Set(d, sigma), lanePower<Dim + 2>(hInv)), laneShapeGradient<Form>(hn::Mul(r, hInv)));
}

}  // namespace HWY_NAMESPACE
}  // namespace era
HWY_AFTER_NAMESPACE();

#endif  // ERA_SPH_LANE_KERNEL_INL_H_
