// SPDX-License-Identifier: GPL-3.0-or-later
#include "CubicSpline.hpp"

namespace era {

ERA_REGISTER(KernelFunction::Registry, CubicSpline, "cubicSpline")

CubicSpline::CubicSpline() : sigma_(normalisationsFromShape()) {}

Real CubicSpline::shape(Real q) const {
    if (q < 1) return 1 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2) {
        const Real a = 2 - q;
        return 0.25 * a * a * a;
    }
    return 0;
}

Real CubicSpline::shapeDerivative(Real q) const {
    if (q < 1) return q * (-3 + 2.25 * q);
    if (q < 2) {
        const Real a = 2 - q;
        return -0.75 * a * a;
    }
    return 0;
}

Real CubicSpline::shapeSecondDerivative(Real q, int) const {
    if (q < 1) return -3 + 4.5 * q;
    if (q < 2) return 1.5 * (2 - q);
    return 0;
}

Real CubicSpline::normalisation(int dim) const {
    checkDimension(dim);
    return sigma_[dim - 1];
}

}  // namespace era
