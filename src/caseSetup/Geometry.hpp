// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Geometry primitives that eraCaseSetup fills with particles, chosen by `type` through the
///   `geometry` registry: box, cylinder, sphere, annulus, polygon, revolution, and the composites
///   union, difference and intersection. Each answers "is this point inside?" and gives a bounding box; coordinates are
///   3-vectors whose components beyond the case dimension are 0 (points read from a dictionary
///   are truncated that way, so `(x y 1)` in a 2D case is `(x y 0)`). Points on the surface count
///   as inside (polygon edges excepted: the even-odd rule decides there).
///
///   An optional `transform` sub-dictionary inside the geometry dictionary rotates the shape about
///   the origin and then translates it (TransformedGeometry.hpp). The angle is a plain number in
///   degrees (there is no `[deg]` unit); in 2D the axis must be (0 0 1) or (0 0 -1), in 1D only
///   `translate` is available.
///
///   Lengths accept units: `radius 5 [mm];`, `min (0 0 0) [mm];`.
///
/// Usage (the `geometry` block of a body of system/caseSetupDict)
///   geometry
///   {
///       type      box;                 // box cylinder sphere annulus polygon revolution union ...
///       min       (0 0 0) [mm];
///       max       (100 2 0) [mm];
///       transform { rotate { axis (0 0 1); angle 30; } translate (0 5 0) [mm]; }
///   }
///
///   Per type (D = case dimension):
///     box        { min (..); max (..); }                     all D, min < max in D components
///     cylinder   { point1 (..); point2 (..); radius r; }     3D finite cylinder, 2D rectangle of
///                                                            half-width r about the segment, 1D
///                                                            the segment (radius optional in 1D)
///     sphere     { centre (..); radius r; }                  3D ball, 2D disc, 1D segment
///     annulus    { point1; point2; innerRadius; outerRadius; }   3D tube
///                { centre; innerRadius; outerRadius; }           2D ring (not 1D)
///     polygon    { points ((x y 0) ...); }                   2D, even-odd rule, >= 3 points;
///                { points (...); extrude (zmin zmax); }      3D prism (not 1D)
///     revolution { points ((r z 0) ...); origin; direction; }   a (r, z) profile, r >= 0, turned
///                                                            about the axis: 3D solid, 2D its
///                                                            axial section (Revolution.hpp)
///     union      { shapes { a {type ..;} b {type ..;} } }    inside any
///     difference { shapes { a {type ..;} b {..} c {..} } }   inside a and none of the others
///     intersection { shapes { a {type ..;} b {..} } }        inside all
///   The shapes of union, difference and intersection are a sub-dictionary of named shapes (in order); the
///   OpenFOAM list form `shapes ( {type ..;} {type ..;} );` is accepted too (ShapeList.hpp).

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
    void add(const BoundingBox& b) {
        min = min.cwiseMin(b.min);
        max = max.cwiseMax(b.max);
    }
    bool empty() const { return (min.array() > max.array()).any(); }
    /// Inclusive test on all three components (the unused ones are 0 for both box and point).
    bool contains(const Vector3& p) const { return (p.array() >= min.array()).all() && (p.array() <= max.array()).all(); }
};

class Geometry {
public:
    using Registry = era::Registry<Geometry, const Dictionary&, int>;
    static const char* familyName() { return "geometry"; }

    virtual ~Geometry() = default;
    /// Build from a dictionary with a `type` entry, for a case of dimension `dim`; wraps the shape
    /// in a TransformedGeometry when the dictionary has a `transform` sub-dictionary.
    static std::unique_ptr<Geometry> New(const Dictionary& dict, int dim);

    virtual bool inside(const Vector3& p) const = 0;
    virtual BoundingBox bounds() const = 0;
};

}  // namespace era
