// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/Difference.hpp"

#include "caseSetup/ShapeList.hpp"

namespace era {

Difference::Difference(const Dictionary& dict, int dim) : shapes_(readShapeList(dict, dim, "difference", 2)) {
    for (const auto& s : shapes_) boxes_.push_back(s->bounds());
}

}  // namespace era

ERA_REGISTER(era::Geometry::Registry, era::Difference, "difference")
