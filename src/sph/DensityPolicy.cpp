// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/DensityPolicy.hpp"

namespace era {

template <int D>
std::unique_ptr<DensityPolicy<D>> DensityPolicy<D>::New(const Dictionary& dict) {
    const std::string word = dict.getOrDefault<std::string>("density", "summation");
    auto policy = Registry::create(word, dict.where(dict.found("density") ? "density" : std::string()), dict);
    policy->keyword_ = word;
    return policy;
}

template <int D>
void SummedDensity<D>::compute(PairContext<D>& context, const Kernel<D>& kernel, ParticleStore<D>& store) {
    const PairSpace<D> space = context.space(store);
    const auto& x = context.positions(store);
    const auto& h = context.scalar(store, "h");
    const DensityViews views{context.pairMasses(store, x, h).data(), context.scalar(store, "rho").data(),
                             context.setIndex(store).data(), h.data(), nullptr};
    rhoNew_.resize(store.size());
    DensityViews out = views;
    out.out = rhoNew_.data();
    sum(space, kernel, out, store);
    store.scalar("rho").swap(rhoNew_);
}

template class DensityPolicy<1>;
template class DensityPolicy<2>;
template class DensityPolicy<3>;
template class SummedDensity<1>;
template class SummedDensity<2>;
template class SummedDensity<3>;

}  // namespace era
