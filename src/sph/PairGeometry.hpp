// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   What every pair body reads of a pair (i, j): the separation x_ij = x_i - x_j, r^2 and r,
///   the kernel at each side's smoothing length and the pair means
///       W_ij = (W(r, h_i) + W(r, h_j)) / 2,   dW_ij/dr likewise,   grad_i W_ij = dW_ij/dr x_ij / r,
///   computed once by the pair pass (one table lookup where h_i = h_j) and shared by the fused
///   bodies. The side values Wi, dWi (h_i) and Wj, dWj (h_j) serve the gather forms (a summed
///   density takes W(r, h_i) on i's side and W(r, h_j) on j's); each is zero past its own support.
///   A pair is evaluated when r < support max(h_i, h_j); at r = 0 the gradient is zero.

#include "core/Types.hpp"
#include "kernels/Kernel.hpp"

namespace era {

template <int D>
struct PairGeometry {
    using Vector = typename Dim<D>::Vector;

    Vector xij;         ///< x_i - x_j
    Real r2 = 0, r = 0;
    Real Wi = 0, dWi = 0;   ///< W and dW/dr at h_i
    Real Wj = 0, dWj = 0;   ///< W and dW/dr at h_j
    Real W = 0, dWdr = 0;   ///< the pair means
    Vector gradW;       ///< grad_i W_ij of the mean: dWdr x_ij / r (zero at r = 0)

    /// Fill in the geometry of (i, j); false (nothing filled in but xij, r2) when the pair is
    /// out of reach. hInvI = 1/h_i, divided once per particle.
    [[gnu::always_inline]] bool evaluate(const Kernel<D>& kernel, Real support, const Vector& xi, const Vector& xj,
                                         Real hi, Real hInvI, Real hj) {
        xij = xi - xj;
        r2 = xij.squaredNorm();
        const Real reach = support * std::max(hi, hj);
        if (r2 >= reach * reach) return false;
        r = std::sqrt(r2);
        kernel.evaluateInverse(r, hInvI, Wi, dWi);
        if (hj == hi) {
            Wj = W = Wi;
            dWj = dWdr = dWi;
        } else {
            kernel.evaluate(r, hj, Wj, dWj);
            W = 0.5 * (Wi + Wj);
            dWdr = 0.5 * (dWi + dWj);
        }
        gradW = r2 > 0 ? Vector((dWdr / r) * xij) : Vector(Vector::Zero());
        return true;
    }
};

}  // namespace era
