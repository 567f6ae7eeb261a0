// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The Wendland C4 kernel (keyword `wendlandC4`), support kappa = 2 in the h convention used
///   here (q = r/h, s = q/2 = r/H with H = 2h the support radius of Dehnen & Aly):
///
///       1D:      f(q) = (1 - s)^5 (1 + 5 s + 8 s^2)          (Wendland phi_{1,2})
///       2D, 3D:  f(q) = (1 - s)^6 (1 + 6 s + 35/3 s^2)       (Wendland phi_{3,2})
///
///   The shape depends on the dimension: shape(q) / shapeDerivative(q) are the 2D/3D form,
///   shape(q, 1) the 1D one. sigma_D = C_D / 2^D with Dehnen & Aly's C = 3/2 (1D), 9/pi (2D),
///   495/(32 pi) (3D), i.e. 3/4, 9/(4 pi), 495/(256 pi); computed from the normalisation
///   integral. C4 at the support, no interior knots.
///
/// Usage
///   kernel wendlandC4;
///
/// References
///   H. Wendland, Adv. Comput. Math. 4 (1995) 389;
///   W. Dehnen, H. Aly, MNRAS 425 (2012) 1068, Table 1.

#include "kernels/KernelFunction.hpp"

namespace era {

class WendlandC4 final : public KernelFunction {
public:
    WendlandC4();

    std::string name() const override { return "wendlandC4"; }
    Real support() const override { return 2; }
    Real shape(Real q) const override { return shape(q, 3); }
    Real shapeDerivative(Real q) const override { return shapeDerivative(q, 3); }
    Real shape(Real q, int dim) const override;
    Real shapeDerivative(Real q, int dim) const override;
    Real shapeSecondDerivative(Real q, int dim) const override;
    Real normalisation(int dim) const override;

private:
    std::array<Real, 3> sigma_;
};

}  // namespace era
