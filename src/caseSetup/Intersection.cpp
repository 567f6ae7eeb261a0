// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/Intersection.hpp"

#include "caseSetup/ShapeList.hpp"

namespace era {

Intersection::Intersection(const Dictionary& dict, int dim) : shapes_(readShapeList(dict, dim, "intersection", 2)) {
    bounds_ = shapes_[0]->bounds();
    for (const auto& s : shapes_) {
        const BoundingBox b = s->bounds();
        bounds_.min = bounds_.min.cwiseMax(b.min);
        bounds_.max = bounds_.max.cwiseMin(b.max);
    }
}

}  // namespace era

ERA_REGISTER(era::Geometry::Registry, era::Intersection, "intersection")
