// SPDX-License-Identifier: GPL-3.0-or-later
#include "WendlandC4.hpp"

namespace era {

ERA_REGISTER(KernelFunction::Registry, WendlandC4, "wendlandC4")

// In s = q/2: d/dq = 1/2 d/ds.
//   1D: phi = (1-s)^5 (1 + 5s + 8s^2),     phi' = -14 s (1-s)^4 (1 + 4s),
//       phi'' = -14 (1-s)^3 (1 + 3s - 24 s^2)
//   3D: phi = (1-s)^6 (1 + 6s + 35/3 s^2), phi' = -56/3 s (1-s)^5 (1 + 5s),
//       phi'' = -56/3 (1-s)^4 (1 + 4s - 35 s^2)

WendlandC4::WendlandC4() : sigma_(normalisationsFromShape()) {}

Real WendlandC4::shape(Real q, int dim) const {
    const Real s = 0.5 * q, a = 1 - s;
    if (a <= 0) return 0;
    const Real a2 = a * a, a4 = a2 * a2;
    if (dim == 1) return a4 * a * (1 + s * (5 + 8 * s));
    return a4 * a2 * (1 + s * (6 + 35.0 / 3.0 * s));
}

Real WendlandC4::shapeDerivative(Real q, int dim) const {
    const Real s = 0.5 * q, a = 1 - s;
    if (a <= 0) return 0;
    const Real a2 = a * a, a4 = a2 * a2;
    if (dim == 1) return 0.5 * (-14 * s * a4 * (1 + 4 * s));
    return 0.5 * (-56.0 / 3.0 * s * a4 * a * (1 + 5 * s));
}

Real WendlandC4::shapeSecondDerivative(Real q, int dim) const {
    const Real s = 0.5 * q, a = 1 - s;
    if (a <= 0) return 0;
    const Real a2 = a * a;
    if (dim == 1) return 0.25 * (-14 * a2 * a * (1 + s * (3 - 24 * s)));
    return 0.25 * (-56.0 / 3.0 * a2 * a2 * (1 + s * (4 - 35 * s)));
}

Real WendlandC4::normalisation(int dim) const {
    checkDimension(dim);
    return sigma_[dim - 1];
}

}  // namespace era
