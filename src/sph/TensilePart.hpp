// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The tensile part of a symmetric D x D tensor, T(sigma) = sum over the principal values
///   sigma_a > 0 of sigma_a P_a, P_a the projector on the principal direction of sigma_a: what
///   Monaghan's artificial stress (2000, J. Comput. Phys. 159:290) takes of the stress,
///   R = -epsilon T(sigma) / rho^2.
///
///   Closed form, no iteration. 2D: the principal values m +- sqrt(d^2 + b^2) (m, d the mean and
///   half difference of the diagonal, b the shear) and, with one value of each sign, the
///   projector by Sylvester's formula (Horn & Johnson 2013, Matrix Analysis, 2nd ed., 6.1),
///   P_+ = (sigma - sigma_- I) / (sigma_+ - sigma_-); its denominator spans zero, so T is exact
///   to round-off of |sigma| even when the values nearly coincide. T = sigma when every value is
///   positive, 0 when none is. 3D: tensilePart3 below.

#include "core/Types.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace era {

inline Dim<3>::Tensor tensilePart3(const Dim<3>::Tensor& sigma);

template <int D>
typename Dim<D>::Tensor tensilePart(const typename Dim<D>::Tensor& sigma) {
    using Tensor = typename Dim<D>::Tensor;
    if constexpr (D == 1) {
        return sigma(0, 0) > 0 ? sigma : Tensor::Zero();
    } else if constexpr (D == 2) {
        const Real mean = 0.5 * (sigma(0, 0) + sigma(1, 1));
        const Real half = 0.5 * (sigma(0, 0) - sigma(1, 1));
        const Real radius2 = half * half + sigma(1, 0) * sigma(1, 0);
        // the signs of mean +- radius without the root: both of the sign of the mean when radius < |mean|
        if (radius2 < mean * mean) return mean > 0 ? sigma : Tensor::Zero();
        if (mean <= 0 && radius2 == mean * mean) return Tensor::Zero();
        const Real radius = std::sqrt(radius2);
        const Real large = mean + radius, small = mean - radius;
        if (small > 0) return sigma;
        if (!(large > 0)) return Tensor::Zero();
        // one positive value: large P_large, P_large = (sigma - small I) / (large - small)
        Tensor t = sigma;
        t.diagonal().array() -= small;
        return (large / (2 * radius)) * t;
    } else {
        return tensilePart3(sigma);
    }
}

/// 3D: the principal direction u of the value farthest from the other two (closed-form values
/// of the shifted tensor, Eigen's computeDirect; u the largest cross product of two rows of
/// sigma - sigma_u I, Kopp 2008, Int. J. Mod. Phys. C 19:523), its value by the Rayleigh quotient
/// u.sigma.u, and the other two as in 2D in the plane normal to u. The closed-form values alone
/// lose half the digits of two that nearly coincide (the cubic's double root); u, well separated,
/// does not, and neither does the 2D closed form. Where Gershgorin's discs, or the closed-form
/// values with a margin, decide the signs (all positive: sigma; none: 0), nothing more is formed.
inline Dim<3>::Tensor tensilePart3(const Dim<3>::Tensor& sigma) {
    using Tensor = Dim<3>::Tensor;
    using Vector = Dim<3>::Vector;
    // Gershgorin's discs (every principal value is within sum_(j != i) |sigma_ij| of a sigma_ii):
    // a compressed (or wholly tensile) particle is decided without the roots
    Real upper = -great, lower = great;
    for (int i = 0; i < 3; ++i) {
        const Real radius = std::abs(sigma(i, (i + 1) % 3)) + std::abs(sigma(i, (i + 2) % 3));
        upper = std::max(upper, sigma(i, i) + radius);
        lower = std::min(lower, sigma(i, i) - radius);
    }
    if (upper <= 0) return Tensor::Zero();
    if (lower > 0) return sigma;
    const Real mean = sigma.trace() / 3;
    Tensor shifted = sigma;
    shifted.diagonal().array() -= mean;
    const Real scale = shifted.cwiseAbs().maxCoeff();
    if (!(scale > 0)) return mean > 0 ? sigma : Tensor::Zero();  // isotropic
    Eigen::SelfAdjointEigenSolver<Tensor> solver;
    solver.computeDirect(shifted, Eigen::EigenvaluesOnly);
    const auto& l = solver.eigenvalues();  // ascending
    // the closed-form values are good to ~sqrt(round-off) x scale: decide there when they can
    const Real margin = 1e-6 * scale;
    if (l[0] + mean > margin) return sigma;
    if (l[2] + mean < -margin) return Tensor::Zero();
    const Real isolated = l[2] - l[1] > l[1] - l[0] ? l[2] : l[0];
    Tensor a = shifted;
    a.diagonal().array() -= isolated;
    const Vector c[3] = {a.row(0).cross(a.row(1)), a.row(0).cross(a.row(2)), a.row(1).cross(a.row(2))};
    const Real n[3] = {c[0].squaredNorm(), c[1].squaredNorm(), c[2].squaredNorm()};
    const int k = n[0] >= n[1] && n[0] >= n[2] ? 0 : n[1] >= n[2] ? 1 : 2;
    if (!(n[k] > 0)) return sigma.trace() > 0 ? sigma : Tensor::Zero();  // not reached for a finite tensor
    const Vector u = c[k] / std::sqrt(n[k]);
    // an orthonormal basis (v, w) of the plane normal to u
    // the axis most nearly normal to u
    const Vector m = u.cwiseAbs();
    const Vector axis = m[0] < m[1] ? (m[0] < m[2] ? Vector::UnitX() : Vector::UnitZ())
                                    : (m[1] < m[2] ? Vector::UnitY() : Vector::UnitZ());
    const Vector v = u.cross(axis).normalized();
    const Vector w = u.cross(v);
    const Vector sv = sigma * v, sw = sigma * w;
    Dim<2>::Tensor plane;
    plane(0, 0) = v.dot(sv);
    plane(1, 1) = w.dot(sw);
    plane(0, 1) = plane(1, 0) = w.dot(sv);
    const Dim<2>::Tensor t = tensilePart<2>(plane);
    Eigen::Matrix<Real, 3, 2> q;
    q.col(0) = v;
    q.col(1) = w;
    Tensor out = q * t * q.transpose();
    const Real along = u.dot(sigma * u);
    if (along > 0) out += along * (u * u.transpose());
    return out;
}

}  // namespace era
