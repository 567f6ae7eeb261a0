// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The Chapman-Jouguet state of a detonation (reference-data.md section 3): the products'
///   Hugoniot from the unreacted state at rest (rho0, p = 0, specific energy q),
///     e = q + p (1/rho0 - 1/rho) / 2,
///   solved for p at each relative volume V = rho0/rho; the Rayleigh line D^2 = p / (rho0 (1 - V));
///   and the CJ point, where D^2 is least over V (the Rayleigh line touches the Hugoniot). There
///   the flow behind the front is sonic: u = D (1 - V), c = D - u. Any equation of state:
///   q = E0/rho0 for JWL (its E0 per initial volume), D^2 / (2 (gamma^2 - 1)) for a gamma-law
///   gas. Used to check a material's detonationVelocity and cjPressure against its constants.

#include "core/Types.hpp"
#include "materials/EquationOfState.hpp"

namespace era {

struct ChapmanJouguetState {
    Real D = 0;    ///< detonation velocity
    Real p = 0;    ///< CJ pressure
    Real rho = 0;  ///< CJ density
    Real u = 0;    ///< particle velocity behind the front
    Real c = 0;    ///< sound speed behind the front, D - u
    Real e = 0;    ///< specific internal energy there
};

/// The CJ state of `products` detonating from rest at density rho0 with specific energy q.
ChapmanJouguetState chapmanJouguet(const EquationOfState& products, Real rho0, Real q);

}  // namespace era
