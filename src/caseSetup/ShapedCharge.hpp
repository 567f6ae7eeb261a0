// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   `shapedCharge` generator (caseSetupDict/generators, ParticleGenerator.hpp): a cylindrical
///   charge with a conical liner, the charge of the ERA paper (seeds/000_6ad062307049b964.txt,
///   Fig. 1 and Table I: D 56 mm, L1 76 mm, h 2 mm, theta 60 degrees). It makes the bodies
///       <name>Liner       the cone shell (copper)
///       <name>Explosive   the cylinder behind and around the cone
///       <name>Casing      a tube around the explosive (only with casing { thickness > 0 })
///   in this order (the first claims a lattice point on a shared surface).
///
///   In the charge's frame, z along the axis from the rear face (z = 0, the detonator end) to the
///   front face (z = L1), r the distance from the axis, R = D/2, alpha = theta/2:
///     liner      the outer (explosive-side) cone surface has its base circle of radius R on the
///                front face and its apex on the axis at z_o = L1 - H, H = R / tan(alpha) (the
///                cone's height follows from D and theta); the inner surface is the same cone
///                offset by h normal to it, apex at z_i = z_o + h / sin(alpha), base radius
///                R - h / cos(alpha). Profile (r, z): (0, z_o) (R, L1) (R - h/cos(alpha), L1) (0, z_i).
///                The apex points at the rear (the detonator), the base is open at the front
///                face, and the cavity in front of the inner surface is left empty.
///     explosive  the cylinder r <= R, 0 <= z <= L1 behind the outer cone surface:
///                (0, 0) (R, 0) (R, L1) (0, z_o). Its head (the explosive behind the apex) is
///                L1 - H long.
///     casing     R <= r <= R + t, 0 <= z <= L1: the side wall only (the rear face is bare,
///                the detonator side; the front face open).
///   3D: these profiles revolved about the axis (geometry `revolution`). 2D planar: their
///   sections through the axis (the paper's planar model: a wedge liner in a slab charge).
///   2D axisymmetric: the profiles themselves in x = (r, z) (geometry `polygon`).
///
///   Placement: the frame's origin is the centre of the rear face (`origin`), its axis points
///   from the rear face to the front face, the way the jet goes (`direction`). Default: origin
///   (0 0 0) and direction (0 1 0), the +y axis in every case: in an r-z case y is the axis, so
///   one dictionary gives the planar, the axisymmetric and the 3D charge, and a 3D case revolved
///   from an r-z result keeps its coordinates. The front face (the liner base) is then at
///   y = L1. The detonator is not a body: programmedBurn's detonators (constant/sphProperties)
///   light the charge; the paper's charge is initiated at the rear, so give a point detonator at
///   `origin` (a plane detonator on the rear face for a plane wave).
///
///   The parts share one lattice laid in the charge's frame with cell corners on `origin`: rows
///   start dx/2 in front of the rear face and the (cartesian) lattice is mirror-symmetric about
///   the axis, so the liner collapses symmetrically.
///
///   Checks (errors name the file, line and entry): diameter, length, liner thickness > 0;
///   0 < coneAngle < 180; the cone fits in the charge, H <= L1, that is
///   coneAngle >= 2 atan(D / (2 L1)) (40.5 degrees for Table I); the liner leaves a cavity,
///   h < R cos(alpha) (24.2 mm for Table I); casing thickness >= 0; in 2D the direction lies in
///   the x-y plane; in an r-z case origin (0 z 0) and direction (0 +-1 0).
///
///   Defaults for what the paper leaves open (ParticleGenerator.hpp, copperOFHCDefaults ...):
///     liner material  copperOFHC, rho 8930 kg/m^3: the paper's jet is copper (its Held constant
///                     k = 35 is for a copper jet); copperOFHC is the library copper (ref 2.2).
///     explosive fill  compositionB, rho 1717 kg/m^3, e = E0/rho0 = 4.9505e6 J/kg: the paper names
///                     no fill; Comp B is the library explosive with a verified JWL set (ref 3) and
///                     the verified Gurney constant sqrt(2E) = 2.70 km/s (ref 4), and its Held
///                     constant (about 29, ref 5) is near the paper's k = 35.
///     casing          none: Fig. 1 and Table I show no casing; with `casing { thickness t; }` it
///                     defaults to steel4340 (rho 7830 kg/m^3), the library steel of ref 2.1.
///   rho (and e for the explosive) default only while a part keeps its default material; a part
///   of another material gives `rho`, and an explosive of another material `e` (its E0/rho0) or
///   `totalEnergy`.
///
/// Usage (system/caseSetupDict)
///   generators
///   {
///       charge
///       {
///           type        shapedCharge;
///           diameter    56 [mm];          // D
///           length      76 [mm];          // L1
///           coneAngle   60;               // theta, the full apex angle, degrees
///           origin      (0 0 0) [mm];     // rear-face centre (default (0 0 0))
///           direction   (0 1 0);          // rear -> front, the jet's way (default (0 1 0))
///           liner       { thickness 2 [mm]; }               // h; material copperOFHC, rho 8930
///           explosive   { }                                  // optional: compositionB, rho 1717, e
///           casing      { thickness 0 [mm]; }               // optional: 0 = none; steel4340
///       }
///   }
///   Each part dictionary also takes the entries of a body (material, rho, e, v, dx, hdx,
///   lattice, ...), e.g. liner { thickness 2 [mm]; material copper; rho 8930 [kg/m^3]; dx 0.25 [mm]; }.
///
/// References
///   Birkhoff, MacDougall, Pugh and Taylor (1948), J. Appl. Phys. 19:563 (the conical liner and
///   its collapse; reference-data.md section 6 for the jet-velocity estimate of this charge).

#include "caseSetup/ParticleGenerator.hpp"

#include <string>
#include <vector>

namespace era {

class ShapedCharge : public BodyGenerator {
public:
    ShapedCharge(const std::string& name, const Dictionary& dict, const GeneratorContext& context);

    std::vector<GeneratedBody> bodies() const override;

    Real radius() const { return radius_; }                    ///< R = D/2
    Real length() const { return length_; }                    ///< L1
    Real linerThickness() const { return linerThickness_; }    ///< h, normal to the cone
    Real halfAngle() const { return halfAngle_; }              ///< alpha = theta/2 [rad]
    Real coneHeight() const { return coneHeight_; }            ///< H = R / tan(alpha)
    Real casingThickness() const { return casingThickness_; }  ///< 0: no casing
    Real outerRadius() const { return radius_ + casingThickness_; }
    const Vector3& origin() const { return origin_; }                       ///< rear-face centre
    const Vector3& direction() const { return direction_; }                 ///< unit, rear -> front
    Vector3 frontCentre() const { return origin_ + length_ * direction_; }  ///< the liner base's centre

    /// (r z 0) profiles in the charge's frame (z from the rear face along the axis).
    std::vector<Vector3> linerProfile() const;
    std::vector<Vector3> explosiveProfile() const;
    std::vector<Vector3> casingProfile() const;

private:
    std::string name_;
    const Dictionary& dict_;
    GeneratorContext context_;
    Real radius_ = 0, length_ = 0, linerThickness_ = 0, halfAngle_ = 0, coneHeight_ = 0, casingThickness_ = 0;
    Vector3 origin_ = Vector3::Zero(), direction_ = Vector3(0, 1, 0);

    /// The profile as a world shape: revolved (3D), its axial section (2D planar), itself (r-z).
    std::unique_ptr<Geometry> shape(const std::vector<Vector3>& profile) const;
};

}  // namespace era
