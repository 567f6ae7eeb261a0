// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Axis-aligned box: min_k <= x_k <= max_k for the first D components (all dimensions).
///
/// Usage
///   geometry { type box; min (0 0 0) [mm]; max (100 2 0) [mm]; }

#include "caseSetup/Geometry.hpp"

namespace era {

class Box : public Geometry {
public:
    Box(const Dictionary& dict, int dim);
    Box(const Vector3& min, const Vector3& max, int dim);

    bool inside(const Vector3& p) const override {
        for (int k = 0; k < dim_; ++k)
            if (p[k] < min_[k] || p[k] > max_[k]) return false;
        return true;
    }
    BoundingBox bounds() const override { return {min_, max_}; }

private:
    Vector3 min_, max_;
    int dim_;
};

}  // namespace era
