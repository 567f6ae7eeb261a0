// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   2D axisymmetric (x = (r, z)): the radius every r-z weight divides by, |r| bounded below by
///   h/4 near the axis (Spheral's safeInv(r, h/4)), so that a particle on or near the axis has a
///   finite ring and a finite hoop rate.

#include "core/Types.hpp"

#include <algorithm>
#include <cmath>

namespace era {

template <class Vector>
inline Real axisRadius(const Vector& x, Real h) {
    return std::max<Real>(std::abs(x[0]), 0.25 * h);
}

}  // namespace era
