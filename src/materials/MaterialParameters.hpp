// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Reading a material constant with its sign checked, for the models of src/materials: the
///   error names the entry and the value ("'c0' must be > 0, not -1").

#include "core/Dictionary.hpp"

#include <cmath>

namespace era {

/// A finite scalar `key` > 0.
inline Real positiveParameter(const Dictionary& dict, const std::string& key, const Dimensions& dims) {
    const Real v = dict.getScalar(key, dims);
    if (!(v > 0) || !std::isfinite(v)) throw Error(str() << "'" << key << "' must be > 0, not " << v, dict.where(key));
    return v;
}

/// A finite scalar `key` >= 0.
inline Real nonNegativeParameter(const Dictionary& dict, const std::string& key, const Dimensions& dims) {
    const Real v = dict.getScalar(key, dims);
    if (!(v >= 0) || !std::isfinite(v)) throw Error(str() << "'" << key << "' must be >= 0, not " << v, dict.where(key));
    return v;
}

/// A finite scalar `key` of either sign.
inline Real finiteParameter(const Dictionary& dict, const std::string& key, const Dimensions& dims) {
    const Real v = dict.getScalar(key, dims);
    if (!std::isfinite(v)) throw Error(str() << "'" << key << "' must be a finite number, not " << v, dict.where(key));
    return v;
}

}  // namespace era
