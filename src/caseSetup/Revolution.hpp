// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   A solid of revolution: a profile polygon in the half plane (r, z), r >= 0, turned about the
///   axis through `origin` along `direction`. A point p is inside when (r, z) is inside the
///   profile (Polygon.hpp, even-odd rule), with
///       z = (p - origin) . a,    r = |p - origin - z a|,    a = direction / |direction|.
///   3D: the solid (a cone shell, a cylinder with a conical cavity, a tube ...). 2D: the profile
///   and its mirror image about the axis line, that is the section of the solid through its axis
///   (the planar model of a shaped charge). Not in 1D. In a 2D axisymmetric case, where x = (r, z)
///   already, use the profile itself as a `polygon` (its mirror image would lie at r < 0).
///
///   The profile's points are written (r z 0); the z component of the point (the third number) is
///   ignored as in `polygon`. Every point must have r >= 0; an edge along r = 0 closes the solid
///   on its axis.
///
/// Usage
///   geometry
///   {
///       type      revolution;
///       points    ((0 0 0) (28 0 0) (28 76 0) (0 27.5 0)) [mm];   // (r z 0), r >= 0
///       origin    (0 0 0) [mm];         // default (0 0 0)
///       direction (0 1 0);              // default (0 1 0), the y axis (as the axis of r-z cases)
///   }

#include "caseSetup/Polygon.hpp"

namespace era {

class Revolution : public Geometry {
public:
    Revolution(const Dictionary& dict, int dim);

    bool inside(const Vector3& p) const override {
        const Vector3 d = p - origin_;
        const Real z = d.dot(axis_);
        const Real r = (d - z * axis_).norm();
        return profile_.inside(Vector3(r, z, 0));
    }
    BoundingBox bounds() const override { return bounds_; }

    /// The profile in (r, z) (its signed area is the section's half area in 2D).
    const Polygon& profile() const { return profile_; }

private:
    Polygon profile_;
    Vector3 origin_;
    Vector3 axis_;
    BoundingBox bounds_;
};

}  // namespace era
