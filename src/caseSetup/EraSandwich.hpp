// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   `eraSandwich` generator (caseSetupDict/generators, ParticleGenerator.hpp): the explosive
///   reactive armour of the ERA paper (seeds/000_6ad062307049b964.txt, Fig. 1 and Table I: L2
///   100 mm, h1 2 mm, h2 4 mm, h3 2 mm), three layers stacked along the plate normal:
///       <name>UpperPlate   thickness h1, struck first by the jet
///       <name>Explosive    thickness h2
///       <name>LowerPlate   thickness h3
///   each `length` (L2) long; in 3D also `width` across (default: `length`, a square tile, since
///   the paper's model is planar and has no width); in an r-z case discs of radius L2/2.
///
///   Placement. The jet axis is a charge's (`charge <generator>`: its axis, from its front face,
///   the liner base) or given (`origin`, `direction`, default (0 0 0) and (0 1 0)). The impact
///   point P is `standOff` along the axis from the charge's front face (or from `origin`): there
///   the axis meets the upper plate's outer face, and the sandwich is centred on it. In the
///   sandwich's frame y runs along the jet direction d into the plates (upper plate 0 <= y <= h1,
///   explosive h1 <= y <= h1 + h2, lower plate to h1 + h2 + h3), z is the out-of-plane axis
///   (2D: (0 0 1); 3D: `tiltAxis`, default (0 0 1), or (1 0 0) for a jet along z, made normal to
///   d), x = y cross z along the plates. For attackAngle a (the angle between the jet axis and the plates, 90 = normal
///   attack) the layers are turned about z through P by phi = 90 - a (counter-clockwise about
///   z): the upper plate's outer normal, facing the charge, is
///       n = R_z(phi) (-d)          (for d = (0 1 0): n = (sin phi, -cos phi, 0)),
///   and the plates run along t = R_z(phi) x. An r-z case takes only a = 90 (the plates must stay
///   discs about the axis).
///
///   The three layers share one lattice in the sandwich's frame with cell corners on P: rows
///   parallel to the plates, the first dx/2 inside the outer face, so layers whose thicknesses
///   are multiples of dx tile exactly; columns are mirror-symmetric about the jet axis.
///
///   Checks (errors name the file, line and entry): length, width and each thickness > 0;
///   0 < attackAngle <= 90 (only 90 in an r-z case); standOff >= 0; `charge` names a
///   shapedCharge generator and then excludes `origin` and `direction`; tiltAxis (3D only) not
///   parallel to the axis; with a charge, the turned plate must not reach into it:
///   standOff >= min(R_c, L2/2 cos(phi)) tan(phi), R_c the charge's outer radius.
///
///   Defaults for what the paper leaves open (ParticleGenerator.hpp, steel4340Defaults ...):
///     attackAngle  90: the paper's base case ("the penetration angle ... is set as 90 degrees").
///     standOff     with a charge, one charge diameter D; without, 0 (P = origin). Neither the
///                  paper nor reference-data.md gives a stand-off, so this is an engineering
///                  choice: short, to keep the domain (and the run) small, yet the jet, which
///                  forms from the apex H = 48.5 mm behind the front face (Table I), has a
///                  further diameter to stretch before it strikes. A study sets its own.
///     plates       steel4340, rho 7830 kg/m^3: the steel of reference-data.md section 4's
///                  verified Gurney regression (4340 plates driven by Comp B, Uintah decks), so
///                  the plate velocities meet a verified Gurney number.
///     explosive    compositionB, rho 1717 kg/m^3, e = E0/rho0 = 4.9505e6 J/kg: no public JWL set of
///                  an ERA sheet explosive was found (etc/materials/README.md); Comp B has the
///                  verified JWL set (ref 3), sqrt(2E) = 2.70 km/s (ref 4) and Held K about 29 (ref 5).
///     width        3D only: `length`.
///   rho (and e for the explosive) default only while a layer keeps its default material.
///
/// Usage (system/caseSetupDict)
///   generators
///   {
///       charge { type shapedCharge; ... }        // ShapedCharge.hpp
///       era
///       {
///           type         eraSandwich;
///           length       100 [mm];               // L2
///           attackAngle  90;                     // degrees (default 90)
///           charge       charge;                 // the jet axis of generator 'charge'
///           standOff     56 [mm];                // from its front face (default: its diameter)
///           // or, without a charge:  origin (0 132 0) [mm];  direction (0 1 0);
///           // 3D:  width 100 [mm];  tiltAxis (0 0 1);
///           upperPlate   { thickness 2 [mm]; }   // h1; steel4340, rho 7830
///           explosive    { thickness 4 [mm]; }   // h2; compositionB, rho 1717, e
///           lowerPlate   { thickness 2 [mm]; }   // h3; steel4340, rho 7830
///       }
///   }
///   Each layer dictionary also takes the entries of a body (material, rho, e, v, dx, ...).
///
/// References
///   Held (1968) and reference-data.md section 5 (initiation of the sandwich by the jet);
///   section 4 (the asymmetric Gurney sandwich: flyer h1, back plate h3, charge h2).

#include "caseSetup/ParticleGenerator.hpp"

#include <string>
#include <vector>

namespace era {

class EraSandwich : public BodyGenerator {
public:
    EraSandwich(const std::string& name, const Dictionary& dict, const GeneratorContext& context);

    std::vector<GeneratedBody> bodies() const override;

    Real length() const { return length_; }                     ///< L2
    Real width() const { return width_; }                       ///< 3D only (else 0)
    Real upperPlateThickness() const { return thickness_[0]; }  ///< h1
    Real explosiveThickness() const { return thickness_[1]; }   ///< h2
    Real lowerPlateThickness() const { return thickness_[2]; }  ///< h3
    Real attackAngle() const { return attackAngle_; }           ///< degrees
    Real standOff() const { return standOff_; }
    const Vector3& direction() const { return direction_; }  ///< the jet's, unit
    Vector3 impactPoint() const { return frame_.t; }         ///< P
    /// Outward unit normal of the upper plate's outer face (towards the charge).
    Vector3 plateNormal() const { return -frame_.R.col(1); }
    /// Unit vector along the plates in the plane of the attack angle.
    Vector3 plateTangent() const { return frame_.R.col(0); }
    /// The map from the sandwich's frame (y into the plates, outer face y = 0) to the world.
    const RigidTransform& frame() const { return frame_; }

private:
    std::string name_;
    const Dictionary& dict_;
    GeneratorContext context_;
    Real length_ = 0, width_ = 0, attackAngle_ = 90, standOff_ = 0;
    Real thickness_[3] = {0, 0, 0};
    Vector3 direction_ = Vector3(0, 1, 0);
    RigidTransform frame_;

    static const char* const layerKeys[3];
    GeneratedBody layer(int k) const;
};

}  // namespace era
