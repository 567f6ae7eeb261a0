// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The `shapes` entry of union and difference, in either of two forms, taken in order:
///     - a sub-dictionary of named shapes:
///           shapes { outer { type sphere; ... } hole { type box; ... } }
///     - an OpenFOAM list of dictionaries:
///           shapes ( { type sphere; ... } { type box; ... } );
///       The reader keeps such a list as tokens (macros already expanded); each `{ ... }` group is
///       read again by the Dictionary reader, with its tokens on their original lines so errors
///       name the right file and line, and placed under the entry path `.../shapes/<index>`
///       (`.../shapes/1/radius`). Keywords of these shapes that nothing reads are reported here
///       (Dictionary::reportUnused), since the case-wide report does not see inside a list.
///   Each shape is built with Geometry::New, so it may be a composite or carry its own transform.

#include "caseSetup/Geometry.hpp"

#include <memory>
#include <vector>

namespace era {

/// Read `shapes`; error when it is missing, holds something that is not a shape dictionary, or
/// has fewer than `minCount` shapes.
std::vector<std::unique_ptr<Geometry>> readShapeList(const Dictionary& dict, int dim, const std::string& type,
                                                     std::size_t minCount);

}  // namespace era
