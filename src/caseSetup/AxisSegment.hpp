// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The segment point1 -> point2 used as the axis of cylinders and tubes, over the first D
///   components. For a point p: t = (p - p1).a / |a|^2 (a = p2 - p1) and the squared distance
///   to the axis line d^2 = |p - p1 - t a|^2; p is within radius r of the segment's slab when
///   0 <= t <= 1 and d^2 <= r^2. In 1D d is always 0, in 2D the region is a rectangle.

#include "caseSetup/Geometry.hpp"

namespace era {

class AxisSegment {
public:
    /// Reads point1 and point2 (length units); error at point2 if they coincide.
    AxisSegment(const Dictionary& dict, int dim);
    AxisSegment(const Vector3& p1, const Vector3& p2, int dim);

    /// True when 0 <= t <= 1; then `dist2` is the squared distance to the axis.
    bool project(const Vector3& p, Real& dist2) const {
        Vector3 d;
        Real t = 0;
        for (int k = 0; k < dim_; ++k) {
            d[k] = p[k] - p1_[k];
            t += d[k] * a_[k];
        }
        t *= invLength2_;
        if (t < 0 || t > 1) return false;
        dist2 = 0;
        for (int k = 0; k < dim_; ++k) {
            const Real e = d[k] - t * a_[k];
            dist2 += e * e;
        }
        return true;
    }

    /// Bounds of all points within `radius` of the axis over the segment: along each axis k the
    /// end discs reach r sqrt(1 - ahat_k^2) beyond the end points.
    BoundingBox bounds(Real radius) const;

private:
    Vector3 p1_, p2_, a_;
    Real invLength2_;
    int dim_;
};

}  // namespace era
