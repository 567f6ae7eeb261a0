// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The M6 quintic B-spline kernel (keyword `quinticSpline`), support kappa = 3:
///
///       f(q) = (3 - q)^5 - 6 (2 - q)^5 + 15 (1 - q)^5,   each term only where its base is > 0
///
///   sigma_D = 1/120, 7/(478 pi), 1/(120 pi) for D = 1, 2, 3 (computed from the normalisation
///   integral). C4 everywhere; knots at q = 1 and q = 2.
///
/// Usage
///   kernel quinticSpline;
///
/// References
///   J.P. Morris, PhD thesis, Monash University (1996);
///   J.P. Morris, P.J. Fox, Y. Zhu, J. Comput. Phys. 136 (1997) 214, eq. (15).

#include "kernels/KernelFunction.hpp"

namespace era {

class QuinticSpline final : public KernelFunction {
public:
    QuinticSpline();
    using KernelFunction::shape;
    using KernelFunction::shapeDerivative;

    std::string name() const override { return "quinticSpline"; }
    Real support() const override { return 3; }
    Real shape(Real q) const override;
    Real shapeDerivative(Real q) const override;
    Real shapeSecondDerivative(Real q, int dim) const override;
    Real normalisation(int dim) const override;
    std::vector<Real> knots() const override { return {1, 2}; }

private:
    std::array<Real, 3> sigma_;
};

}  // namespace era
