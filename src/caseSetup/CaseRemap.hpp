// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   `remap` entries of system/caseSetupDict: particles of another case, at one of its stored
///   times, become a particle set of this case's initial state, so that a later stage of a
///   problem (a jet striking armour) starts from an earlier stage computed in a cheaper geometry
///   (the jet formed in 2D axisymmetric coordinates). Each entry makes one set, named after the
///   entry, appended after the bodies and generators:
///
///       remap
///       {
///           jet                                  // the new set's name
///           {
///               sourceCase  "../jetFormation";   // relative to this case
///               time        15e-6;               // a stored time of the source, or latestTime
///               set         chargeLiner;         // the source set
///               material    copper;              // default: the source set's material
///               region      { type box; min (0 0.08 0); max (0.01 0.2 0); }   // optional: source
///                                                // coordinates, any geometry of Geometry.hpp
///               minimumSpeed 2000 [m/s];         // optional: only particles at least this fast
///               origin      (0 0 0) [mm];        // where the source's axis origin goes
///               direction   (0 1 0);             // where the source's axis (its y) points
///               outOfPlane  (0 0 1);             // 3D: the frame's z axis (generatorFrame)
///               hdx         1.5;                 // h = hdx (m / rho)^(1/D); default the case's hdx
///               fields      (epsP);              // scalar fields carried (default: epsP and
///           }                                    // damage where the source has them)
///       }
///
///   Every particle carries x, v, m, rho, e, h, and its deviatoric stress S where the source has
///   one, turned with it; the rates and derived fields are recomputed by the first evaluation.
///   The time of the remapped state is the new case's 0: the log says which source time it is.
///
///   Maps (source geometry -> this case), with the source particle's volume V = m / rho (r-z:
///   the whole ring's) and its side l, the side of the square cross-section whose ring of
///   radius r has volume V: V = 2 pi r l^2 when that gives l <= 2 r, else (a cell across the
///   axis) V = pi (r + l/2)^2 l, the disc of radius r + l/2:
///     axisymmetric -> 3D: revolved about the axis. A ring of radius r >= l/2 becomes
///         n = max(1, round(2 pi r / l)) particles of mass m / n at the angles
///         2 pi (k + f) / n (f = frac(0.618.. id): rings do not line up); a cell across the axis
///         becomes one particle on it. Total mass and axial momentum are those of the source.
///     axisymmetric -> 2D planar: the meridian section, mirrored: a particle at (r, z) becomes
///         two, at (+-r, z), each of mass rho l^2 per unit depth (a cell across the axis: one at
///         x = 0 of mass rho l 2 (r + l/2)).
///     axisymmetric -> axisymmetric, planar -> planar: moved along (and, planar, turned to)
///         the new axis; masses kept.
///   The stress: S_rr, S_rz, S_zz and the hoop S_thth = -(S_rr + S_zz) of r-z turned into the
///   revolved frame; mirrored particles get -S_rz. Its invariants are those of the source.
///   Remapped particles are not tested against the bodies: keep them apart in the dictionary.
///
///   Checks (errors name the file, line and entry): the source case and time exist (the error
///   lists the stored times), the set exists (lists the sets), the source is 2D, a planar source
///   goes to a planar case only, the selection is not empty, the carried fields are scalar fields
///   of the source (lists them).

#include "core/Dictionary.hpp"
#include "particles/ParticleStore.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace era {

struct RemapSummary {
    std::string name;          ///< the new set
    std::string source;        ///< "<sourceCase>/<time>/<set>"
    std::string material;
    Index sourceParticles = 0;  ///< selected in the source
    Index particles = 0;        ///< made here
    Real sourceMass = 0;        ///< of the selected source particles (r-z: whole rings)
    Real mass = 0;              ///< made here (2D planar: per unit depth)
};

/// Append the sets of `caseSetupDict/remap` (if any) to `store`; `caseDir` resolves relative
/// source paths; `axisymmetric` is this case's geometry (2D).
template <int D>
void remapParticles(const Dictionary& caseSetupDict, const std::filesystem::path& caseDir, bool axisymmetric,
                    ParticleStore<D>& store, std::vector<RemapSummary>* summary = nullptr);

extern template void remapParticles<2>(const Dictionary&, const std::filesystem::path&, bool, ParticleStore<2>&,
                                       std::vector<RemapSummary>*);
extern template void remapParticles<3>(const Dictionary&, const std::filesystem::path&, bool, ParticleStore<3>&,
                                       std::vector<RemapSummary>*);

/// The side l of a source particle's square cross-section (see above): planar l = sqrt(V);
/// axisymmetric from V = 2 pi r l^2 (l <= 2 r) or V = pi (r + l/2)^2 l (l > 2 r).
Real remapCellSide(Real volume, Real radius, bool axisymmetric);

}  // namespace era
