// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   An exact solution as the `exactError` function object sees it: a one-dimensional profile of
///   (rho, u, p, e) in one coordinate and time, chosen by the keyword `solution` through the
///   `exactSolution` registry:
///
///     riemann   RiemannExact; coordinate x along the tube axis, u the axial velocity
///     sedov     SedovExact;   coordinate r >= 0 (radius), u the radial velocity
///     noh       NohExact;     coordinate r >= 0, u the radial velocity (negative = inward)
///
///   Each reads its own entries from the function object's dictionary, with units and range
///   checks; errors name the entry.
///
/// Usage
///   riemann:  left { rho 1; u 0; p 1; } right { rho 0.125; u 0; p 0.1; } gamma 1.4; x0 0.5;
///             (gamma may instead be given inside left/right, for two different gases)
///   sedov:    geometry cylindrical; gamma 1.4; energy 1; rho0 1;
///             (energy in J, J/m or J/m^2 for spherical, cylindrical, planar; planar energy is
///             that of one half-space x > x0, see SedovExact)
///   noh:      geometry spherical; gamma 1.6666667; rho0 1; u0 1;

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "postProcessing/ExactState.hpp"

#include <memory>
#include <optional>
#include <string>

namespace era {

class ExactSolution {
public:
    using Registry = era::Registry<ExactSolution, const Dictionary&>;
    static const char* familyName() { return "exactSolution"; }

    /// The exact values at a shock front (radial solutions).
    struct ShockFront {
        Real radius = 0;         ///< exact shock radius
        Real densityAhead = 0;   ///< density just outside the shock (the undisturbed inflow)
        Real densityBehind = 0;  ///< density just inside the shock
    };

    virtual ~ExactSolution() = default;

    /// Build the solution named by the dictionary's `solution` entry (Error listing the valid
    /// words if unknown).
    static std::unique_ptr<ExactSolution> New(const Dictionary& dict);

    /// The state at `coordinate` (axial x, or radius r >= 0) and time t (t <= 0: the initial state).
    virtual ExactState at(Real coordinate, Real t) const = 0;
    /// gamma of the gas at that point (used to form p = (gamma-1) rho e from particles).
    virtual Real gamma(Real coordinate, Real t) const = 0;
    /// True for radial solutions (sedov, noh), false for an axial one (riemann).
    virtual bool radial() const = 0;
    /// 1 planar, 2 cylindrical, 3 spherical (riemann: 1).
    virtual int geometry() const = 0;
    /// The shock at time t, for solutions with a single shock from the centre.
    virtual std::optional<ShockFront> shock(Real /*t*/) const { return std::nullopt; }
    /// One line for the header of output files, e.g. "sedov spherical gamma 1.4 energy 1 rho0 1".
    virtual std::string describe() const = 0;
};

/// The words of `geometry`: planar 1, cylindrical 2, spherical 3 (Error listing them).
int readExactGeometry(const Dictionary& dict);

}  // namespace era
