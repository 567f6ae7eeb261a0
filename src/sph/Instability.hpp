// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   A state from which a run cannot go on: what is wrong, the field and its value, and the
///   particle to blame (store index; -1 when none). The solver adds the time, the step, the
///   particle's set, index, id and position and the last good write, writes the state of the
///   step for ParaView, and stops (Solver::stopUnstable).
///
/// Usage
///   return Instability{"Negative density", "rho", i, "-3.2"};   // "Negative density rho = -3.2"

#include "core/Types.hpp"

#include <string>

namespace era {

struct Instability {
    std::string what;     ///< e.g. "Non-finite", "Negative density"
    std::string field;    ///< the field whose value shows it
    Index particle = -1;  ///< the particle (store index), -1 if none
    std::string value;    ///< the field's value there, as printed
    std::string detail;   ///< a further line of explanation (optional)
};

}  // namespace era
