// SPDX-License-Identifier: GPL-3.0-or-later
#include "WendlandC2.hpp"

namespace era {

ERA_REGISTER(KernelFunction::Registry, WendlandC2, "wendlandC2")

// In s = q/2: d/dq = 1/2 d/ds.
//   1D: phi = (1-s)^3 (1+3s), phi' = -12 s (1-s)^2,  phi'' = 12 (1-s) (3s - 1)
//   3D: phi = (1-s)^4 (1+4s), phi' = -20 s (1-s)^3,  phi'' = 20 (1-s)^2 (4s - 1)

WendlandC2::WendlandC2() : sigma_(normalisationsFromShape()) {}

Real WendlandC2::shape(Real q, int dim) const {
    const Real s = 0.5 * q, a = 1 - s;
    if (a <= 0) return 0;
    if (dim == 1) return a * a * a * (1 + 3 * s);
    return a * a * a * a * (1 + 4 * s);
}

Real WendlandC2::shapeDerivative(Real q, int dim) const {
    const Real s = 0.5 * q, a = 1 - s;
    if (a <= 0) return 0;
    if (dim == 1) return 0.5 * (-12 * s * a * a);
    return 0.5 * (-20 * s * a * a * a);
}

Real WendlandC2::shapeSecondDerivative(Real q, int dim) const {
    const Real s = 0.5 * q, a = 1 - s;
    if (a <= 0) return 0;
    if (dim == 1) return 0.25 * (12 * a * (3 * s - 1));
    return 0.25 * (20 * a * a * (4 * s - 1));
}

Real WendlandC2::normalisation(int dim) const {
    checkDimension(dim);
    return sigma_[dim - 1];
}

}  // namespace era
