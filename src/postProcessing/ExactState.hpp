// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The state an exact solution returns at one point: density, velocity (along the tube axis for
///   a Riemann problem, radial for Sedov and Noh), pressure and specific internal energy, in the
///   units of the inputs (SI in eraSPH).

#include "core/Types.hpp"

namespace era {

struct ExactState {
    Real rho = 0;  ///< density
    Real u = 0;    ///< velocity (axial or radial component)
    Real p = 0;    ///< pressure
    Real e = 0;    ///< specific internal energy p / ((gamma - 1) rho)
};

}  // namespace era
