// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Points inside the first shape and inside none of the others (ShapeList.hpp); at least two
///   shapes. The removed shapes are tested with their bounding boxes first. Surfaces of the
///   removed shapes are removed with them.
///
/// Usage
///   geometry
///   {
///       type difference;
///       shapes
///       {
///           plate { type box; min (0 0 0); max (10 10 0) [mm]; }
///           hole  { type sphere; centre (5 5 0) [mm]; radius 2 [mm]; }
///       }
///   }

#include "caseSetup/Geometry.hpp"

#include <memory>
#include <vector>

namespace era {

class Difference : public Geometry {
public:
    Difference(const Dictionary& dict, int dim);

    bool inside(const Vector3& p) const override {
        if (!shapes_[0]->inside(p)) return false;
        for (std::size_t k = 1; k < shapes_.size(); ++k)
            if (boxes_[k].contains(p) && shapes_[k]->inside(p)) return false;
        return true;
    }
    BoundingBox bounds() const override { return boxes_[0]; }

private:
    std::vector<std::unique_ptr<Geometry>> shapes_;
    std::vector<BoundingBox> boxes_;
};

}  // namespace era
