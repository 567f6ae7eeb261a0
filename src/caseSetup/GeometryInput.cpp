// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/GeometryInput.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <optional>

namespace era {

std::string vectorString(const Vector3& v, int dim) {
    str s;
    s << "(";
    for (int k = 0; k < dim; ++k) s << (k ? " " : "") << v[k];
    s << ")";
    return s;
}

Vector3 truncateToDim(Vector3 v, int dim) {
    for (int k = dim; k < 3; ++k) v[k] = 0;
    return v;
}

Vector3 readPoint(const Dictionary& dict, const std::string& key, int dim) {
    return truncateToDim(dict.getVector(key, Dimensions::length()), dim);
}

Real readPositiveLength(const Dictionary& dict, const std::string& key) {
    const Real r = dict.getScalar(key, Dimensions::length());
    if (!(r > 0) || !std::isfinite(r))
        throw Error(str() << "'" << key << "' must be > 0, found " << r << " m", dict.where(key));
    return r;
}

Real readNonNegativeLength(const Dictionary& dict, const std::string& key) {
    const Real r = dict.getScalar(key, Dimensions::length());
    if (!(r >= 0) || !std::isfinite(r))
        throw Error(str() << "'" << key << "' must be >= 0, found " << r << " m", dict.where(key));
    return r;
}

namespace {

/// Read a unit if the stream is at one, check its dimensions, and return its factor (1 if none).
Real unitFactor(TokenStream& ts, const Dictionary& dict, const std::string& key, const Dimensions& dims,
                bool& seen) {
    if (ts.atEnd()) return 1;
    const std::optional<Unit> unit = ts.readUnitIfPresent();
    if (!unit) return 1;
    if (seen) throw Error(str() << "'" << key << "' has two units", dict.where(key));
    seen = true;
    if (unit->dims != dims)
        throw Error(str() << "Wrong unit [" << unit->text << "] for '" << key << "': expected dimensions "
                          << dims.toString() << ", found " << unit->dims.toString(),
                    dict.where(key));
    return unit->factor;
}

}  // namespace

std::vector<Vector3> readVectorListWithUnit(const Dictionary& dict, const std::string& key, const Dimensions& dims) {
    TokenStream ts = dict.stream(key);
    bool seen = false;
    Real factor = unitFactor(ts, dict, key, dims, seen);
    std::vector<Vector3> values = ts.readVectorList();
    factor *= unitFactor(ts, dict, key, dims, seen);
    ts.checkEnd();
    for (auto& v : values) v *= factor;
    return values;
}

std::vector<Real> readScalarListWithUnit(const Dictionary& dict, const std::string& key, const Dimensions& dims) {
    TokenStream ts = dict.stream(key);
    bool seen = false;
    Real factor = unitFactor(ts, dict, key, dims, seen);
    std::vector<Real> values = ts.readScalarList();
    factor *= unitFactor(ts, dict, key, dims, seen);
    ts.checkEnd();
    for (auto& v : values) v *= factor;
    return values;
}

void unavailableInDimension(const Dictionary& dict, const std::string& type, int dim,
                            const std::string& availability) {
    throw Error(str() << "Geometry type '" << type << "' is not available in a " << dim << "D case ("
                      << availability << ")",
                dict.where("type"));
}

}  // namespace era
