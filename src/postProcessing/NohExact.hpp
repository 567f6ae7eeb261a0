// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The Noh implosion: cold ideal gas (rho0, p0 = e0 = 0) flowing radially inward at speed u0
///   onto the centre (planar: onto a wall), for j = 1, 2, 3 (planar, cylindrical, spherical).
///   A shock leaves the centre at constant speed D = (gamma-1) u0/2; in closed form (Noh 1987):
///
///       r_s(t) = (gamma-1) u0 t / 2
///       r <  r_s:  rho = rho0 ((gamma+1)/(gamma-1))^j,  u = 0,  e = u0^2/2,  p = (gamma-1) rho e
///       r >= r_s:  rho = rho0 (1 + u0 t/r)^(j-1),        u = -u0, p = e = 0
///
///   (for gamma = 5/3: r_s = t/3, post-shock density 4, 16, 64 and pressure 4/3, 16/3, 64/3).
///   Velocities are radial components (negative = inward). At t <= 0 the state is rho0, -u0.
///
/// Usage
///   NohExact noh(3, 5.0 / 3.0, 1.0, 1.0);   // spherical, gamma, rho0, u0
///   Real rs = noh.shockRadius(0.6);          // 0.2
///   ExactState s = noh.state(0.3, 0.6);      // rho = 9 (pre-shock)
///
/// References
///   W. F. Noh, Errors for calculations of strong shocks using an artificial viscosity and an
///   artificial heat flux, J. Comput. Phys. 72 (1987) 78-120. ExactPack
///   exactpack/solvers/noh/__init__.py; reference-data.md section 1.3.

#include "postProcessing/ExactState.hpp"

namespace era {

class NohExact {
public:
    /// geometry j = 1, 2, 3; gamma > 1; rho0 > 0; u0 > 0 the inflow speed. Error otherwise.
    NohExact(int geometry, Real gamma, Real rho0, Real u0);

    int geometry() const { return j_; }
    Real gamma() const { return gamma_; }
    Real rho0() const { return rho0_; }
    Real u0() const { return u0_; }

    Real shockSpeed() const { return 0.5 * (gamma_ - 1) * u0_; }
    Real shockRadius(Real t) const { return t > 0 ? shockSpeed() * t : 0; }
    Real postShockDensity() const;
    Real postShockEnergy() const { return 0.5 * u0_ * u0_; }
    Real postShockPressure() const { return (gamma_ - 1) * postShockDensity() * postShockEnergy(); }
    /// rho0 (1 + u0 t/r)^(j-1): the density of the inflowing gas at r (outside the shock).
    Real preShockDensity(Real r, Real t) const;
    /// The inflow density just ahead of the shock, rho0 ((gamma+1)/(gamma-1))^(j-1) for t > 0.
    Real densityAheadOfShock(Real t) const;

    ExactState state(Real r, Real t) const;

private:
    int j_;
    Real gamma_, rho0_, u0_;
};

}  // namespace era
