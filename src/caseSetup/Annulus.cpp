// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/Annulus.hpp"

#include "caseSetup/GeometryInput.hpp"

namespace era {

Annulus::Annulus(const Dictionary& dict, int dim) {
    if (dim == 1) unavailableInDimension(dict, "annulus", dim, "2D ring with centre, 3D tube with point1 point2");
    if (dim == 3)
        axis_.emplace(dict, dim);
    else
        centre_ = readPoint(dict, "centre", dim);
    inner_ = readNonNegativeLength(dict, "innerRadius");
    outer_ = readPositiveLength(dict, "outerRadius");
    if (!(inner_ < outer_))
        throw Error(str() << "Annulus 'innerRadius' (" << inner_ << " m) must be smaller than 'outerRadius' ("
                          << outer_ << " m)",
                    dict.where("innerRadius"));
    inner2_ = inner_ * inner_;
    outer2_ = outer_ * outer_;
}

BoundingBox Annulus::bounds() const {
    if (axis_) return axis_->bounds(outer_);
    const Vector3 r(outer_, outer_, 0);
    return {centre_ - r, centre_ + r};
}

}  // namespace era

ERA_REGISTER(era::Geometry::Registry, era::Annulus, "annulus")
