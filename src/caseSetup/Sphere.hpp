// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   |x - centre| <= radius over the first D components: a ball in 3D, a disc in 2D, the segment
///   [c - r, c + r] in 1D.
///
/// Usage
///   geometry { type sphere; centre (0 0 0); radius 5 [mm]; }

#include "caseSetup/Geometry.hpp"

namespace era {

class Sphere : public Geometry {
public:
    Sphere(const Dictionary& dict, int dim);
    Sphere(const Vector3& centre, Real radius, int dim);

    bool inside(const Vector3& p) const override {
        Real r2 = 0;
        for (int k = 0; k < dim_; ++k) r2 += (p[k] - centre_[k]) * (p[k] - centre_[k]);
        return r2 <= radius2_;
    }
    BoundingBox bounds() const override;

private:
    Vector3 centre_;
    Real radius_, radius2_;
    int dim_;
};

}  // namespace era
