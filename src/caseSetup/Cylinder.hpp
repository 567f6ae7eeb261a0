// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Points within `radius` of the segment point1-point2, between the end planes through the two
///   points (AxisSegment.hpp): a finite cylinder in 3D, the rectangle of half-width r about the
///   segment in 2D, the segment itself in 1D (where `radius` is optional and unused).
///
/// Usage
///   geometry { type cylinder; point1 (0 0 0); point2 (0 0 10) [mm]; radius 5 [mm]; }

#include "caseSetup/AxisSegment.hpp"

namespace era {

class Cylinder : public Geometry {
public:
    Cylinder(const Dictionary& dict, int dim);

    bool inside(const Vector3& p) const override {
        Real d2;
        return axis_.project(p, d2) && d2 <= radius2_;
    }
    BoundingBox bounds() const override { return axis_.bounds(radius_); }

private:
    AxisSegment axis_;
    Real radius_, radius2_;
};

}  // namespace era
