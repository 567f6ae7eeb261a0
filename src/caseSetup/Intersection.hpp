// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Points inside every one of the shapes (ShapeList.hpp); at least two shapes. The bounding box
///   is the intersection of theirs. Typical use: the part of a shape on one side of a plane, such
///   as a sphere's half r >= 0 in a 2D axisymmetric case.
///
/// Usage
///   geometry
///   {
///       type intersection;
///       shapes
///       {
///           ball     { type sphere; centre (0 0 0); radius 1; }
///           positive { type box; min (0 -1 0); max (1 1 0); }    // r >= 0
///       }
///   }

#include "caseSetup/Geometry.hpp"

#include <memory>
#include <vector>

namespace era {

class Intersection : public Geometry {
public:
    Intersection(const Dictionary& dict, int dim);

    bool inside(const Vector3& p) const override {
        if (!bounds_.contains(p)) return false;
        for (const auto& s : shapes_)
            if (!s->inside(p)) return false;
        return true;
    }
    BoundingBox bounds() const override { return bounds_; }

private:
    std::vector<std::unique_ptr<Geometry>> shapes_;
    BoundingBox bounds_;
};

}  // namespace era
