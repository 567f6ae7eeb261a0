// SPDX-License-Identifier: GPL-3.0-or-later
#include "physics/Package.hpp"

namespace era {

const std::vector<Stage>& stageOrder() {
    static const std::vector<Stage> order{Stage::neighbours, Stage::density,    Stage::equationOfState, Stage::burn,
                                          Stage::boundaries, Stage::forces,     Stage::constraints};
    return order;
}

std::string stageName(Stage stage) {
    switch (stage) {
        case Stage::neighbours: return "neighbours";
        case Stage::density: return "density";
        case Stage::equationOfState: return "equationOfState";
        case Stage::burn: return "burn";
        case Stage::boundaries: return "boundaries";
        case Stage::forces: return "forces";
        case Stage::constraints: return "constraints";
    }
    return "unknown";
}

template <int D>
std::unique_ptr<Package<D>> Package<D>::New(const std::string& name, const Dictionary& dict,
                                            const PackageContext& context) {
    const std::string type = dict.found("type") ? dict.get<std::string>("type") : name;
    return Registry::create(type, dict.where(dict.found("type") ? "type" : std::string()), name, dict, context);
}

template class Package<1>;
template class Package<2>;
template class Package<3>;

}  // namespace era
