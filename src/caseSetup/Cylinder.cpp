// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/Cylinder.hpp"

#include "caseSetup/GeometryInput.hpp"

namespace era {

Cylinder::Cylinder(const Dictionary& dict, int dim)
    : axis_(dict, dim),
      radius_(dim > 1 || dict.found("radius") ? readPositiveLength(dict, "radius") : 0),
      radius2_(radius_ * radius_) {
    if (dim == 1) radius_ = radius2_ = 0;  // the segment: distance to the axis is always 0
}

}  // namespace era

ERA_REGISTER(era::Geometry::Registry, era::Cylinder, "cylinder")
