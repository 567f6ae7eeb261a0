// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Small readers shared by the geometry primitives: points and lengths with units, lists of
///   vectors or scalars with one optional unit for the whole list, and range checks whose errors
///   name the entry (`.../geometry/radius`) with its file and line.
///
///   Coordinates are 3-vectors; components beyond the case dimension are set to zero, so a 2D
///   shape written with `(x y 1)` is the same as `(x y 0)`.

#include "core/Dictionary.hpp"
#include "core/Types.hpp"
#include "core/Units.hpp"

#include <string>
#include <vector>

namespace era {

/// "(1 2 3)" with the first `dim` components (all three by default).
std::string vectorString(const Vector3& v, int dim = 3);

/// Zero the components of `v` beyond `dim`.
Vector3 truncateToDim(Vector3 v, int dim);

/// A point with an optional length unit, truncated to `dim` components.
Vector3 readPoint(const Dictionary& dict, const std::string& key, int dim);

/// A length that must be > 0 (`radius`).
Real readPositiveLength(const Dictionary& dict, const std::string& key);

/// A length that must be >= 0 (`innerRadius`).
Real readNonNegativeLength(const Dictionary& dict, const std::string& key);

/// `key ((x y z) (x y z) ...) [unit];` - the unit may stand before or after the list.
std::vector<Vector3> readVectorListWithUnit(const Dictionary& dict, const std::string& key, const Dimensions& dims);

/// `key (a b ...) [unit];` - the unit may stand before or after the list.
std::vector<Real> readScalarListWithUnit(const Dictionary& dict, const std::string& key, const Dimensions& dims);

/// Error at the `type` entry: "<type> is not available in a <dim>D case (...)".
[[noreturn]] void unavailableInDimension(const Dictionary& dict, const std::string& type, int dim,
                                         const std::string& availability);

}  // namespace era
