// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The M4 cubic B-spline kernel (keyword `cubicSpline`), support kappa = 2:
///
///       f(q) = 1 - 3/2 q^2 + 3/4 q^3     0 <= q < 1
///              1/4 (2 - q)^3             1 <= q < 2
///
///   sigma_D = 2/3, 10/(7 pi), 1/pi for D = 1, 2, 3 (computed from the normalisation integral).
///   C2 everywhere; knot at q = 1.
///
/// Usage
///   kernel cubicSpline;
///
/// References
///   J.J. Monaghan, J.C. Lattanzio, A&A 149 (1985) 135, eq. (21);
///   J.J. Monaghan, Rep. Prog. Phys. 68 (2005) 1703, eq. (2.6).

#include "kernels/KernelFunction.hpp"

namespace era {

class CubicSpline final : public KernelFunction {
public:
    CubicSpline();
    using KernelFunction::shape;
    using KernelFunction::shapeDerivative;

    std::string name() const override { return "cubicSpline"; }
    Real support() const override { return 2; }
    Real shape(Real q) const override;
    Real shapeDerivative(Real q) const override;
    Real shapeSecondDerivative(Real q, int dim) const override;
    Real normalisation(int dim) const override;
    std::vector<Real> knots() const override { return {1}; }

private:
    std::array<Real, 3> sigma_;
};

}  // namespace era
