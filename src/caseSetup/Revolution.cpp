// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/Revolution.hpp"

#include "caseSetup/AxisSegment.hpp"
#include "caseSetup/GeometryInput.hpp"

#include <cmath>

namespace era {

namespace {

/// The profile is read in the plane: refuse 1D before Polygon's own (2D-or-3D) message.
const Dictionary& notIn1D(const Dictionary& dict, int dim) {
    if (dim == 1) unavailableInDimension(dict, "revolution", dim, "2D, as the section through the axis, or 3D");
    return dict;
}

}  // namespace

Revolution::Revolution(const Dictionary& dict, int dim)
    : profile_(notIn1D(dict, dim), 2),
      origin_(dict.found("origin") ? readPoint(dict, "origin", dim) : Vector3::Zero()),
      axis_(dict.getVectorOrDefault("direction", Dimensions::none(), Vector3(0, 1, 0))) {
    if (dim == 2 && axis_[2] != 0)
        throw Error(
            str() << "In a 2D case the axis 'direction' must lie in the x-y plane, found " << vectorString(axis_),
            dict.where("direction"));
    const Real norm = axis_.norm();
    if (!(norm > 0) || !std::isfinite(norm))
        throw Error(str() << "'direction' must be a non-zero vector, found " << vectorString(axis_),
                    dict.where("direction"));
    axis_ /= norm;

    const BoundingBox section = profile_.bounds();  // (r, z) box of the profile
    if (section.min[0] < 0)
        throw Error(str() << "The profile of a revolution lies in the half plane r >= 0 (points (r z 0)); "
                          << "it reaches r = " << section.min[0] << " m",
                    dict.where("points"));
    // The solid lies within radius r_max of the axis between z_min and z_max.
    const AxisSegment axis(origin_ + section.min[1] * axis_, origin_ + section.max[1] * axis_, dim);
    bounds_ = axis.bounds(section.max[0]);
}

}  // namespace era

ERA_REGISTER(era::Geometry::Registry, era::Revolution, "revolution")
