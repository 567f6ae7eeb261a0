// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   innerRadius <= distance <= outerRadius: in 3D the distance to the segment point1-point2
///   between its end planes (a tube), in 2D the distance to `centre` (a ring). Not in 1D.
///   innerRadius may be 0 (then a cylinder or a disc); innerRadius < outerRadius.
///
/// Usage
///   geometry { type annulus; point1 (0 0 0); point2 (0 0 50) [mm];      // 3D
///              innerRadius 10 [mm]; outerRadius 12 [mm]; }
///   geometry { type annulus; centre (0 0 0); innerRadius 10 [mm]; outerRadius 12 [mm]; }  // 2D

#include "caseSetup/AxisSegment.hpp"

#include <optional>

namespace era {

class Annulus : public Geometry {
public:
    Annulus(const Dictionary& dict, int dim);

    bool inside(const Vector3& p) const override {
        Real d2 = 0;
        if (axis_) {
            if (!axis_->project(p, d2)) return false;
        } else {
            d2 = (p[0] - centre_[0]) * (p[0] - centre_[0]) + (p[1] - centre_[1]) * (p[1] - centre_[1]);
        }
        return d2 >= inner2_ && d2 <= outer2_;
    }
    BoundingBox bounds() const override;

private:
    std::optional<AxisSegment> axis_;  ///< 3D
    Vector3 centre_ = Vector3::Zero(); ///< 2D
    Real inner_, outer_, inner2_, outer2_;
};

}  // namespace era
