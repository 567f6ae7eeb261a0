// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Geometry primitives that eraCaseSetup fills with particles, chosen by `type` through the
///   `geometry` registry: box, cylinder, sphere, annulus, polygon (and the composites union and
///   difference). Each answers "is this point inside?" and gives a bounding box; coordinates are
///   3-vectors (the unused components of 1D/2D cases are 0). An optional `transform` rotates and
///   translates the shape (applied in that order).
///
/// Usage (inside a body of system/caseSetupDict)
///   geometry  { type box; min (0 0 0) [mm]; max (100 2 0) [mm]; }
///   transform { rotate { axis (0 0 1); angle 30 [deg]; } translate (0 5 0) [mm]; }

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "core/Types.hpp"

#include <memory>
#include <string>

namespace era {

struct BoundingBox {
    Vector3 min = Vector3::Constant(great);
    Vector3 max = Vector3::Constant(-great);
    void add(const Vector3& p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
};

class Geometry {
public:
    using Registry = era::Registry<Geometry, const Dictionary&, int>;
    static const char* familyName() { return "geometry"; }

    virtual ~Geometry() = default;
    /// Build from a dictionary with a `type` entry, for a case of dimension `dim`.
    static std::unique_ptr<Geometry> New(const Dictionary& dict, int dim);

    virtual bool inside(const Vector3& p) const = 0;
    virtual BoundingBox bounds() const = 0;
};

}  // namespace era
