// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Numbers as OpenFOAM's ascii streams print them: C++ general format with `precision`
///   significant digits (`0.005`, `1e-07`, `-1e+300`), vectors as `(x y z)`. Used by the function
///   objects' text output.

#include "core/Types.hpp"

#include <sstream>
#include <string>

namespace era {

inline std::string formatNumber(double value, int precision) {
    std::ostringstream os;
    os.precision(precision);
    os << value;
    return os.str();
}

inline std::string formatVector(const Vector3& v, int precision) {
    std::ostringstream os;
    os.precision(precision);
    os << '(' << v[0] << ' ' << v[1] << ' ' << v[2] << ')';
    return os.str();
}

/// `text` right-aligned in `width` columns (unchanged if longer), as std::setw does.
inline std::string padLeft(const std::string& text, std::size_t width) {
    return text.size() >= width ? text : std::string(width - text.size(), ' ') + text;
}

}  // namespace era
