// SPDX-License-Identifier: GPL-3.0-or-later
#include "materials/StrengthModel.hpp"

#include <cmath>

namespace era {

std::unique_ptr<StrengthModel> StrengthModel::New(const Dictionary& material) {
    const std::string type = material.getOrDefault<std::string>("strength", "none");
    return Registry::create(type, material.where("strength"), material);
}

void StrengthModel::shearModulus(Index begin, Index end, const Real*, const Real*, const Real*, Real* g) const {
    const Real g0 = shearModulus();
    forEachParticle(begin, end, [&](Index i) { g[i] = g0; });
}

Real StrengthModel::readShearModulus(const Dictionary& material) {
    const Real g = material.getScalar("shearModulus", Dimensions::pressure());
    if (!(g > 0) || !std::isfinite(g))
        throw Error(str() << "shearModulus must be > 0, not " << g, material.where("shearModulus"));
    return g;
}

}  // namespace era
