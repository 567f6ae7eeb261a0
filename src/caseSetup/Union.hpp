// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Points inside any of the shapes (ShapeList.hpp). Each shape's bounding box is checked
///   before its inside test.
///
/// Usage
///   geometry
///   {
///       type union;
///       shapes
///       {
///           shank { type cylinder; point1 (0 0 0); point2 (0 0 20) [mm]; radius 3 [mm]; }
///           head  { type sphere; centre (0 0 20) [mm]; radius 5 [mm]; }
///       }
///   }

#include "caseSetup/Geometry.hpp"

#include <memory>
#include <vector>

namespace era {

class Union : public Geometry {
public:
    Union(const Dictionary& dict, int dim);

    bool inside(const Vector3& p) const override {
        for (std::size_t k = 0; k < shapes_.size(); ++k)
            if (boxes_[k].contains(p) && shapes_[k]->inside(p)) return true;
        return false;
    }
    BoundingBox bounds() const override { return bounds_; }

private:
    std::vector<std::unique_ptr<Geometry>> shapes_;
    std::vector<BoundingBox> boxes_;
    BoundingBox bounds_;
};

}  // namespace era
