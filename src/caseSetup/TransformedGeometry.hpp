// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   A shape moved rigidly: x_world = R x_local + t, with R a rotation about the origin by
///   `angle` degrees about `axis` (right-hand rule, Rodrigues' formula via Eigen::AngleAxis) and t
///   the translation. A world point is inside when R^T (p - t) is inside the wrapped shape; the
///   bounds are those of the eight rotated corners of the wrapped shape's box (conservative for
///   rotations that are not multiples of 90 degrees).
///
///   2D: the axis must be +-(0 0 1). 1D: only `translate`. Both entries are optional.
///
/// Usage (inside a geometry dictionary, or at body level in caseSetupDict)
///   transform
///   {
///       rotate    { axis (0 0 1); angle 30; }   // degrees, a plain number
///       translate (0 5 0) [mm];
///   }

#include "caseSetup/Geometry.hpp"

#include <Eigen/Geometry>
#include <memory>

namespace era {

/// x -> R x + t
struct RigidTransform {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Vector3 t = Vector3::Zero();

    Vector3 apply(const Vector3& x) const { return R * x + t; }
    Vector3 inverse(const Vector3& x) const { return R.transpose() * (x - t); }
    /// (this o inner)(x) = this(inner(x))
    RigidTransform after(const RigidTransform& inner) const { return {R * inner.R, R * inner.t + t}; }
    BoundingBox apply(const BoundingBox& b) const;

    /// Read a `transform` dictionary for a case of dimension `dim`.
    static RigidTransform read(const Dictionary& dict, int dim);
};

class TransformedGeometry : public Geometry {
public:
    TransformedGeometry(std::unique_ptr<Geometry> shape, const RigidTransform& transform);

    bool inside(const Vector3& p) const override { return shape_->inside(transform_.inverse(p)); }
    BoundingBox bounds() const override { return bounds_; }

    const Geometry& shape() const { return *shape_; }
    const RigidTransform& transform() const { return transform_; }

private:
    std::unique_ptr<Geometry> shape_;
    RigidTransform transform_;
    BoundingBox bounds_;
};

}  // namespace era
