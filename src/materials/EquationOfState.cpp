// SPDX-License-Identifier: GPL-3.0-or-later
#include "materials/EquationOfState.hpp"

namespace era {

std::unique_ptr<EquationOfState> EquationOfState::New(const Dictionary& material) {
    const std::string type = material.get<std::string>("equationOfState");
    return Registry::create(type, material.where("equationOfState"), material);
}

}  // namespace era
