// SPDX-License-Identifier: GPL-3.0-or-later
#include "physics/Integrator.hpp"

namespace era {

template <int D>
std::unique_ptr<Integrator<D>> Integrator<D>::New(const Dictionary& sphSchemes) {
    const std::string type = sphSchemes.getOrDefault<std::string>("integrator", "leapfrog");
    return Registry::create(type, sphSchemes.where("integrator"), sphSchemes);
}

template <int D>
void Integrator<D>::registerFields(ParticleStore<D>& store, EvolvedFields& /*evolved*/) {
    store.addVectorField("x", Dimensions::length(), true, "position");
    store.addVectorField("v", Dimensions::velocity(), true, "velocity");
    store.addVectorField("dvdt", Dimensions::acceleration(), true, "acceleration");
}

template class Integrator<1>;
template class Integrator<2>;
template class Integrator<3>;

}  // namespace era
