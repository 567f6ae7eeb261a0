// SPDX-License-Identifier: GPL-3.0-or-later
#include "QuinticSpline.hpp"

namespace era {

ERA_REGISTER(KernelFunction::Registry, QuinticSpline, "quinticSpline")

namespace {
/// max(a, 0)^n
template <int n>
Real positivePower(Real a) {
    if (a <= 0) return 0;
    Real p = 1;
    for (int i = 0; i < n; ++i) p *= a;
    return p;
}
}  // namespace

QuinticSpline::QuinticSpline() : sigma_(normalisationsFromShape()) {}

Real QuinticSpline::shape(Real q) const {
    return positivePower<5>(3 - q) - 6 * positivePower<5>(2 - q) + 15 * positivePower<5>(1 - q);
}

Real QuinticSpline::shapeDerivative(Real q) const {
    return -5 * (positivePower<4>(3 - q) - 6 * positivePower<4>(2 - q) + 15 * positivePower<4>(1 - q));
}

Real QuinticSpline::shapeSecondDerivative(Real q, int) const {
    return 20 * (positivePower<3>(3 - q) - 6 * positivePower<3>(2 - q) + 15 * positivePower<3>(1 - q));
}

Real QuinticSpline::normalisation(int dim) const {
    checkDimension(dim);
    return sigma_[dim - 1];
}

}  // namespace era
