// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Fills the bodies of `system/caseSetupDict` with particle lattices and returns them as
///   particle sets of one store, with the initial fields x v m rho e h id.
///
///   caseSetupDict:
///       dimension  2;               // 1 | 2 | 3
///       geometry   planar;          // 2D only: planar | axisymmetric (mass per radian x 2 pi r)
///       dx         0.5 [mm];        // default lattice spacing
///       hdx        1.3;             // default h / dx
///       bodies
///       {
///           plate                    // set name
///           {
///               material  steel4340;
///               geometry  { type box; min (0 0 0) [mm]; max (100 2 0) [mm]; }
///               transform { ... }    // optional, see Geometry.hpp
///               dx        0.25 [mm]; // optional: overrides the default
///               lattice   cartesian; // cartesian | hexagonal (2D) ; default cartesian
///               rho       7850 [kg/m^3];
///               v         (0 -500 0) [m/s];    // default (0 0 0)
///               e         0 [J/kg];            // default 0
///           }
///       }
///
///   Lattice points are at origin + (k + 1/2) dx in each direction, over the body's bounding
///   box; a point belongs to the first body (in dictionary order) that contains it, so later
///   bodies never overlap earlier ones. Mass m = rho * (cell volume): dx, dx^2 (planar, per unit
///   depth), dx^3, and for axisymmetric 2D rho * dx^2 * 2 pi r. h = hdx * dx.

#include "core/Dictionary.hpp"
#include "particles/ParticleStore.hpp"

#include <string>
#include <vector>

namespace era {

struct BodySummary {
    std::string name;
    std::string material;
    Index particles = 0;
    Real mass = 0;
    Real dx = 0;
};

/// `dimension` entry of a caseSetupDict (1, 2 or 3), checked.
int caseDimension(const Dictionary& caseSetupDict);

/// Build all bodies. Errors name the body's entry path; an empty body (no lattice point inside)
/// is an error naming the body and its bounding box.
template <int D>
ParticleStore<D> generateParticles(const Dictionary& caseSetupDict, std::vector<BodySummary>* summary = nullptr);

}  // namespace era
