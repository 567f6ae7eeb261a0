// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The kernels that have a form in vector lanes: the shape as its polynomial pieces, evaluated
///   in every lane (no table: a table lookup in lanes is six gathers a vector, slower than the
///   scalar path on this machine), with the normalisation sigma_D of the tabulated Kernel<D>:
///     wendlandC2 (2D, 3D)  f(q) = (1 - q/2)^4 (1 + 2q),           f'(q)/q = -5 (1 - q/2)^3
///     cubicSpline          f(q) = 1 - 3/2 q^2 + 3/4 q^3 (q < 1),  f'(q)/q = -3 + 9/4 q
///                          f(q) = 1/4 (2 - q)^3     (1 <= q < 2), f'(q)/q = -3/4 (2 - q)^2 / q
///   both zero for q >= 2, so that W = sigma_D h^-D f(q) and (dW/dr)/r = sigma_D h^-(D+2) f'(q)/q,
///   the factor of x_ij in grad_i W, without a division by r (Wendland C2 in closed form; the
///   cubic spline's outer piece divides by q). The table of Kernel<D> is exact to rounding for
///   both (their pieces are polynomials of degree <= 5), so the two paths agree to rounding.
///   Every other kernel (quinticSpline, wendlandC4, and Wendland C2 in 1D, whose shape differs)
///   has no lane form: its scenes take the scalar pair pass.
///
/// References
///   H. Wendland, Adv. Comput. Math. 4 (1995) 389; W. Dehnen, H. Aly, MNRAS 425 (2012) 1068;
///   J.J. Monaghan, J.C. Lattanzio, A&A 149 (1985) 135.

#include "kernels/Kernel.hpp"

#include <memory>

namespace era {

enum class LaneKernelForm : int { none = 0, wendlandC2 = 1, cubicSpline = 2 };

/// A kernel's lane form and its normalisation in dimension D.
struct LaneKernel {
    LaneKernelForm form = LaneKernelForm::none;
    Real sigma = 0;    ///< sigma_D
    Real support = 0;  ///< kappa (2 for both forms)
};

/// The lane form of `kernel` (form none where it has none).
template <int D>
LaneKernel laneKernelOf(const Kernel<D>& kernel) {
    LaneKernel k;
    if (D == 1) return k;
    if (kernel.name() == "wendlandC2") k.form = LaneKernelForm::wendlandC2;
    else if (kernel.name() == "cubicSpline") k.form = LaneKernelForm::cubicSpline;
    else return k;
    k.sigma = KernelFunction::New(kernel.name())->normalisation(D);
    k.support = kernel.support();
    return k;
}

}  // namespace era
