// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared by the equation-of-state tests: the isentropic sound speed from central differences.

#include "materials/EquationOfState.hpp"

#include <cmath>

namespace era::testing {

/// c^2 = dp/drho|_s from central differences along the isentrope de = p/rho^2 drho.
inline Real isentropicSoundSpeed(const EquationOfState& eos, Real rho, Real e) {
    const Real d = 1e-6 * rho;
    const Real p = eos.pressure(rho, e);
    const Real de = p / (rho * rho) * d;
    return std::sqrt((eos.pressure(rho + d, e + de) - eos.pressure(rho - d, e - de)) / (2 * d));
}

}  // namespace era::testing
