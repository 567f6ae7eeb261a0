// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/ArtificialViscosity.hpp"

namespace era {

template <int D>
std::unique_ptr<ArtificialViscosity<D>> ArtificialViscosity<D>::New(const Dictionary& dict) {
    const std::string word = dict.getOrDefault<std::string>("viscosity", "monaghanGingold");
    auto model = Registry::create(word, dict.where(dict.found("viscosity") ? "viscosity" : std::string()), dict);
    model->keyword_ = word;
    return model;
}

std::vector<Real> viscosityCoefficient(const std::vector<std::string>& materials, const Dictionary& materialDicts,
                                       const std::string& name, Real fallback) {
    std::vector<Real> values;
    for (const auto& material : materials) {
        Real value = fallback;
        if (const Dictionary* m = materialDicts.findDict(material))
            if (const Dictionary* viscosity = m->findDict("viscosity"))
            {
                value = viscosity->getScalarOrDefault(name, Dimensions::none(), fallback);
                if (!(value >= 0))
                    throw Error(str() << "viscosity " << name << " of material '" << material
                                      << "' must not be negative, not " << value,
                                viscosity->where(name));
            }
        values.push_back(value);
    }
    return values;
}

template class ArtificialViscosity<1>;
template class ArtificialViscosity<2>;
template class ArtificialViscosity<3>;

}  // namespace era
