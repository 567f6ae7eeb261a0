// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/Union.hpp"

#include "caseSetup/ShapeList.hpp"

namespace era {

Union::Union(const Dictionary& dict, int dim) : shapes_(readShapeList(dict, dim, "union", 1)) {
    for (const auto& s : shapes_) {
        boxes_.push_back(s->bounds());
        bounds_.add(boxes_.back());
    }
}

}  // namespace era

ERA_REGISTER(era::Geometry::Registry, era::Union, "union")
