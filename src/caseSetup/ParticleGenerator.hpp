// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Fills the bodies of `system/caseSetupDict` with particle lattices and returns them as
///   particle sets of one store (one set per body, in dictionary order, named after the body,
///   with the body's material word), with the initial fields
///       x (vector, length)  v (vector, velocity)  m (mass)  rho (density)
///       e (specificEnergy)  h (length)  id (label, 0..N-1 over the whole store, in order).
///
///   caseSetupDict:
///       dimension  2;               // 1 | 2 | 3
///       geometry   planar;          // planar | axisymmetric (2D only); default planar
///       dx         0.5 [mm];        // default lattice spacing (> 0); optional if every body has dx
///       hdx        1.3;             // default h / dx (> 0); default 1.3
///       bodies
///       {
///           plate                    // set name
///           {
///               material  steel4340;           // required word
///               geometry  { type box; min (0 0 0) [mm]; max (100 2 0) [mm]; }   // Geometry.hpp
///               transform { ... }    // optional, applied after the geometry's own transform
///               dx        0.25 [mm]; // optional: overrides the default
///               hdx       1.5;       // optional: overrides the default
///               lattice   cartesian; // cartesian | hexagonal (2D only); default cartesian
///               rho       7850 [kg/m^3];       // required, > 0
///               v         (0 -500 0) [m/s];    // default (0 0 0); components beyond D ignored
///               e         0 [J/kg];            // default 0
///               // or totalEnergy 1 [J];          // e = totalEnergy / body mass (2D planar: J/m)
///               radialVelocity { centre (0 0 0); speed -1 [m/s]; }   // optional, added to v:
///                                                  // speed along the unit vector from the centre
///               angularVelocity { centre (0 0 0); omega (0 0 100) [1/s]; }   // optional, added:
///                                                  // omega x (x - centre) (2D: omega along z)
///               velocityProfile                    // optional, added: a speed along `direction`
///               {                                  // interpolated linearly in a table of one
///                   coordinate x;                  // coordinate (constant beyond its ends)
///                   direction  (0 1 0);
///                   table      ((0 0) (0.1 0.5) (0.2 2.85));   // (coordinate [m] speed [m/s])
///               }
///           }
///       }
///
///   Lattice (Lattice.hpp): anchored at the minimum corner of the body's bounding box, first
///   point at min + dx/2 in each direction (cartesian); hexagonal rows are dy = dx sqrt(3)/2 apart,
///   the first at min_y + dy/2, with points at min_x + dx/4 + i dx and min_x + 3dx/4 + i dx on
///   alternate rows. For a transformed geometry the lattice is laid over the bounding box of the
///   untransformed shape and moved with it, so a rotated plate keeps its rows parallel to its
///   faces and has the same particles as the unrotated one. Within a body, particles are ordered
///   x fastest, then y, then z (of that local lattice).
///
///   A lattice point belongs to the first body (in dictionary order) whose shape contains it:
///   a later body's point inside an earlier body is skipped, so bodies never overlap. A body left
///   with no particle is an error naming the body, its bounding box and dx.
///
///   Mass m = rho * (cell volume): dx (1D, per unit area), dx^2 or dx^2 sqrt(3)/2 (2D planar, per
///   unit depth), dx^3 (3D); for axisymmetric 2D, x = (r, z) with r >= 0 and m = rho * (cell
///   area) * 2 pi r (the mass of the whole ring; bodies reaching below r = 0 are an error, checked
///   on the bounding box). h = hdx * dx.
///
///   Generators: a `generators` dictionary (instead of, or as well as, `bodies`) holds named
///   generators, each of which expands into ordinary bodies before anything is filled, so that
///   the rest of the code sees particle sets as from `bodies` (2D planar, 2D axisymmetric, 3D):
///       generators
///       {
///           charge                               // ShapedCharge.hpp: sets chargeLiner,
///           {                                    //   chargeExplosive (, chargeCasing)
///               type        shapedCharge;
///               diameter    56 [mm];             // the paper's Table I
///               length      76 [mm];
///               coneAngle   60;                  // full apex angle, degrees
///               liner       { thickness 2 [mm]; }            // + any body entry: rho, v, dx ...
///               explosive   { }                               // optional
///               casing      { thickness 0 [mm]; }            // optional, 0 = none
///               origin      (0 0 0);  direction (0 1 0);     // rear-face centre, jet direction
///           }
///           era                                  // EraSandwich.hpp: sets eraUpperPlate,
///           {                                    //   eraExplosive, eraLowerPlate
///               type        eraSandwich;
///               length      100 [mm];
///               charge      charge;              // on that charge's axis ...
///               standOff    56 [mm];             // ... this far from its front face
///               attackAngle 90;                  // jet axis to plates, degrees
///               upperPlate  { thickness 2 [mm]; }
///               explosive   { thickness 4 [mm]; }
///               lowerPlate  { thickness 2 [mm]; }
///           }
///       }
///   Materials, densities and the explosives' energy default to library values (copperOFHC,
///   compositionB with e = E0/rho0, steel4340); the generators' headers give every default and
///   its reason.
///   A generator's bodies are filled in its order, and the generators take their place in the
///   dictionary order: when `generators` comes before `bodies` in the file their bodies come
///   first (and win where they overlap a body), otherwise after. Each generated body has a part
///   dictionary in its generator (`liner { ... }`, `upperPlate { ... }`) that takes every entry of
///   a body dictionary except `geometry` and `transform`, which the generator computes: material,
///   dx, hdx, lattice, rho, v, e or totalEnergy, radialVelocity, angularVelocity, velocityProfile.
///   The parts of a generator share one lattice: it is laid in the generator's own frame (its
///   axis, its plates) with cell corners on a fixed point (the charge's rear-face centre, the
///   sandwich's impact point), so parts of the same dx tile without gaps or close pairs, and a
///   charge's lattice is mirror-symmetric about its axis (cartesian lattice).
///   Generated body names must not repeat nor equal the name of a body of `bodies`.

#include "caseSetup/Geometry.hpp"
#include "caseSetup/TransformedGeometry.hpp"
#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "particles/ParticleStore.hpp"

#include <memory>
#include <optional>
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
/// is an error naming the body and its bounding box. Error if `dimension` is not D.
template <int D>
ParticleStore<D> generateParticles(const Dictionary& caseSetupDict, std::vector<BodySummary>* summary = nullptr);

extern template ParticleStore<1> generateParticles<1>(const Dictionary&, std::vector<BodySummary>*);
extern template ParticleStore<2> generateParticles<2>(const Dictionary&, std::vector<BodySummary>*);
extern template ParticleStore<3> generateParticles<3>(const Dictionary&, std::vector<BodySummary>*);

// ---- generators ---------------------------------------------------------------------------------

/// A body made by a generator: a body dictionary's entries (read from `properties`) with the
/// geometry, the material word and the defaults that the generator supplies.
struct GeneratedBody {
    std::string name;                          ///< particle-set name, e.g. chargeLiner
    std::string material;                      ///< material word (the part's, or its default)
    const Dictionary* properties = nullptr;    ///< the part's dictionary: dx, rho, e, v, ...
    std::unique_ptr<Dictionary> ownProperties; ///< an empty stand-in when the part has none
    std::optional<Real> rho;                   ///< used when `properties` has no `rho`
    std::optional<Real> e;                     ///< used when it has neither `e` nor `totalEnergy`
    std::unique_ptr<Geometry> shape;           ///< TransformedGeometry(shape in the generator's frame, frame)
    Vector3 latticeOrigin = Vector3::Zero();   ///< a lattice cell corner, in the generator's frame
};

/// What every generator of a case shares.
struct GeneratorContext {
    int dim = 2;
    bool axisymmetric = false;
    const Dictionary* generators = nullptr;  ///< the `generators` dictionary (others may be referred to)
};

/// The material a part takes when it names none, and that material's library density (and
/// initial specific energy, for an explosive), used only when the part's material is that word.
struct PartDefaults {
    std::string material;
    Real rho = 0;
    Real e = 0;
    bool explosive = false;  ///< another explosive material needs `e` (E0/rho0) or `totalEnergy`
};

/// The library materials the generators default to, with rho0 and (explosive) e = E0/rho0 of
/// etc/materials (which cites reference-data.md): copperOFHC rho0 8930 kg/m^3 (ref 2.2, Steinberg);
/// compositionB rho0 1717 kg/m^3, E0 8.5 GPa (ref 3), e = 8.5e9/1717 = 4.9505e6 J/kg; steel4340
/// rho0 7830 kg/m^3 (ref 2.1). If the library changes, these must follow.
PartDefaults copperOFHCDefaults();
PartDefaults compositionBDefaults();
PartDefaults steel4340Defaults();

/// Base of the generators of caseSetupDict/generators (run-time selection by `type`).
class BodyGenerator {
public:
    using Registry = era::Registry<BodyGenerator, const std::string&, const Dictionary&, const GeneratorContext&>;
    static const char* familyName() { return "bodyGenerator"; }

    virtual ~BodyGenerator() = default;
    /// Read and check generator `name` (its dictionary `dict`, with a `type` entry).
    static std::unique_ptr<BodyGenerator> New(const std::string& name, const Dictionary& dict,
                                              const GeneratorContext& context);

    /// The bodies, in the order in which they claim lattice points (the first wins on overlap).
    virtual std::vector<GeneratedBody> bodies() const = 0;

protected:
    /// The part dictionary `key` of a generator (optional unless `required`; an empty stand-in
    /// located at the generator when absent), with its material word and the defaults resolved.
    /// Error if it holds `geometry` or `transform`, or if it is an explosive of another material
    /// than the default without `e` or `totalEnergy`.
    static GeneratedBody part(const Dictionary& dict, const std::string& key, const std::string& bodyName,
                              const PartDefaults& defaults, bool required);
};

/// The map x -> R x + t from a generator's frame to the world: t = `origin`, the frame's y axis is
/// `direction` (unit), its z axis `outOfPlane` made normal to `direction` (3D; a zero vector
/// chooses (0 0 1), or (1 0 0) when `direction` is near z; the caller checks a given one is not
/// parallel to `direction`), in 2D (0 0 1); x = y cross z. In an axisymmetric case `direction`
/// is (0 +-1 0) and x stays the radius: R is the identity or the reflection y -> -y.
RigidTransform generatorFrame(const Vector3& origin, const Vector3& direction, const Vector3& outOfPlane,
                              const GeneratorContext& context);

/// `origin` (default (0 0 0)) and `direction` (default (0 1 0), made unit) of a generator's axis,
/// checked: non-zero; in 2D in the x-y plane; in an axisymmetric case on the axis r = 0 and
/// along +-y.
void readGeneratorAxis(const Dictionary& dict, const GeneratorContext& context, Vector3& origin, Vector3& direction);

/// A dimensionless entry in an interval: lo < v < hi, or lo < v <= hi with `closedAbove`;
/// the error names the entry and the range (`unit` after the numbers, e.g. " degrees").
Real readInRange(const Dictionary& dict, const std::string& key, Real lo, Real hi, bool closedAbove,
                 const std::string& unit);

}  // namespace era
