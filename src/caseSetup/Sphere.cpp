// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/Sphere.hpp"

#include "caseSetup/GeometryInput.hpp"

namespace era {

Sphere::Sphere(const Vector3& centre, Real radius, int dim)
    : centre_(truncateToDim(centre, dim)), radius_(radius), radius2_(radius * radius), dim_(dim) {}

Sphere::Sphere(const Dictionary& dict, int dim)
    : Sphere(readPoint(dict, "centre", dim), readPositiveLength(dict, "radius"), dim) {}

BoundingBox Sphere::bounds() const {
    const Vector3 r = truncateToDim(Vector3::Constant(radius_), dim_);
    return {centre_ - r, centre_ + r};
}

}  // namespace era

ERA_REGISTER(era::Geometry::Registry, era::Sphere, "sphere")
