// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/Box.hpp"

#include "caseSetup/GeometryInput.hpp"

namespace era {

Box::Box(const Vector3& min, const Vector3& max, int dim)
    : min_(truncateToDim(min, dim)), max_(truncateToDim(max, dim)), dim_(dim) {}

Box::Box(const Dictionary& dict, int dim) : Box(readPoint(dict, "min", dim), readPoint(dict, "max", dim), dim) {
    for (int k = 0; k < dim_; ++k)
        if (!(min_[k] < max_[k]))
            throw Error(str() << "Box 'max' must exceed 'min' in each of the first " << dim_
                              << " components: min " << vectorString(min_, dim_) << ", max "
                              << vectorString(max_, dim_) << " m",
                        dict.where("max"));
}

}  // namespace era

ERA_REGISTER(era::Geometry::Registry, era::Box, "box")
