// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/TransformedGeometry.hpp"

#include "caseSetup/GeometryInput.hpp"

#include <cmath>
#include <numbers>

namespace era {

BoundingBox RigidTransform::apply(const BoundingBox& b) const {
    BoundingBox out;
    for (int c = 0; c < 8; ++c) {
        const Vector3 corner((c & 1) ? b.max[0] : b.min[0], (c & 2) ? b.max[1] : b.min[1],
                             (c & 4) ? b.max[2] : b.min[2]);
        out.add(apply(corner));
    }
    return out;
}

RigidTransform RigidTransform::read(const Dictionary& dict, int dim) {
    RigidTransform T;
    if (dict.found("rotate")) {
        if (dim == 1)
            throw Error("'rotate' is not available in a 1D case (only 'translate')", dict.where("rotate"));
        const Dictionary& rot = dict.subDict("rotate");
        const Vector3 axis = rot.get<Vector3>("axis");
        const Real norm = axis.norm();
        if (!(norm > 0) || !std::isfinite(norm))
            throw Error(str() << "Rotation 'axis' must be a non-zero vector, found " << vectorString(axis),
                        rot.where("axis"));
        const Vector3 n = axis / norm;
        if (dim == 2 && std::abs(std::abs(n[2]) - 1) > 1e-12)
            throw Error(str() << "In a 2D case the rotation 'axis' must be (0 0 1) or (0 0 -1), found "
                              << vectorString(axis),
                        rot.where("axis"));
        const Real degrees = rot.getScalar("angle", Dimensions::none());
        if (!std::isfinite(degrees)) throw Error("Rotation 'angle' must be finite", rot.where("angle"));
        T.R = Eigen::AngleAxisd(degrees * std::numbers::pi / 180, n).toRotationMatrix();
        if (dim == 2) {  // exactly planar: no round-off leaking into z
            T.R.row(2) = Vector3(0, 0, 1);
            T.R.col(2) = Vector3(0, 0, 1);
        }
    }
    if (dict.found("translate")) T.t = readPoint(dict, "translate", dim);
    return T;
}

TransformedGeometry::TransformedGeometry(std::unique_ptr<Geometry> shape, const RigidTransform& transform)
    : shape_(std::move(shape)), transform_(transform), bounds_(transform_.apply(shape_->bounds())) {}

}  // namespace era
