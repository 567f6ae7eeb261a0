// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   A simple polygon in the x-y plane (any orientation), inside by the even-odd rule: a point is
///   inside when a ray in +x crosses the boundary an odd number of times. 2D, or in 3D a prism
///   with `extrude (zmin zmax)` (required in 3D). Not in 1D. The z components of `points` are
///   ignored; the polygon closes itself (repeating the first point is allowed).
///
///   Edges are binned by y so that a test costs a few edges even for polygons of many vertices.
///
/// Usage
///   geometry { type polygon; points ((0 0 0) (10 0 0) (0 5 0)) [mm]; }           // 2D
///   geometry { type polygon; points (...) [mm]; extrude (0 2) [mm]; }              // 3D

#include "caseSetup/Geometry.hpp"

#include <vector>

namespace era {

class Polygon : public Geometry {
public:
    Polygon(const Dictionary& dict, int dim);

    bool inside(const Vector3& p) const override;
    BoundingBox bounds() const override { return bounds_; }

    /// Signed area (positive when counter-clockwise), for tests and checks.
    Real signedArea() const;

private:
    struct Edge {
        Real x0, y0, x1, y1;
    };
    std::vector<Edge> edges_;
    std::vector<std::vector<int>> bins_;  ///< edges overlapping each y band
    Real y0_ = 0, binHeight_ = 1;
    BoundingBox bounds_;
    bool prism_ = false;
    Real zmin_ = 0, zmax_ = 0;
};

}  // namespace era
