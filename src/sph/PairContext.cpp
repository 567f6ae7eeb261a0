// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/PairContext.hpp"

#include <algorithm>

namespace era {

template <int D>
PairContext<D>::PairContext(Settings settings, const Dictionary* boundaries, bool axisymmetric, Real support)
    : settings_(settings),
      axisymmetric_(axisymmetric),
      support_(support),
      list_(typename NeighbourList<D>::Settings{.skinFraction = settings.skinFraction}),
      watch_({.growthLimit = settings.growthLimit}),
      ghosts_(boundaries) {
    if (axisymmetric_) {
        Dictionary axis;
        axis.set("type", std::string("symmetryPlane"));
        axis.set("point", Vector3(Vector3::Zero()));
        axis.set("normal", Vector3(-1, 0, 0));
        ghosts_.add(GhostBoundary<D>::New("axis", axis));
    }
}

template <int D>
void PairContext<D>::beginStep(ParticleStore<D>& store, long long stepIndex) {
    const bool moved = ghosts_.active() && ghosts_.enforce(store.vector("x"), store.vector("v")) > 0;
    const bool resort = settings_.resortInterval > 0 && stepIndex % settings_.resortInterval == 0;
    if (resort) {
        const auto& x = store.vector("x");
        const auto& h = store.scalar("h");
        std::vector<std::pair<Index, Index>> ranges;
        for (const auto& s : store.sets()) ranges.emplace_back(s.begin, s.end);
        const Real hMax = h.empty() ? 1 : *std::max_element(h.begin(), h.end());
        store.permute(NeighbourList<D>::spatialOrder(x, ranges, support_ * hMax));
    }
    if (moved || resort) buildNeighbours(store);
}

template <int D>
void PairContext<D>::refreshNeighbours(ParticleStore<D>& store) {
    if (list_.needsRebuild(positions(store), scalar(store, "h"))) buildNeighbours(store);
}

template <int D>
void PairContext<D>::buildNeighbours(ParticleStore<D>& store) {
    const Index n = store.size();
    const auto& h = store.scalar("h");
    if (ghosts_.active()) {
        const Real hMax = n > 0 ? *std::max_element(h.begin(), h.begin() + n) : 0;
        const Real reach = support_ * hMax * (1 + list_.settings().skinFraction);
        ghosts_.build(store.vector("x"), n, reach);
    }
    const auto& x = positions(store);
    const auto& hs = scalar(store, "h");
    list_.build(x, hs, support_, n);
    if (!instability_ && store.has("neighbours"))
        instability_ = watch_.check(list_.supportCounts(), store.label("neighbours"));  // counted by the search
}

template <int D>
const std::vector<typename Dim<D>::Vector>& PairContext<D>::positions(const ParticleStore<D>& store) {
    if (!ghosts_.active()) return store.vector("x");
    ghosts_.extendPositions(store.vector("x"), store.size(), xAll_);
    return xAll_;
}

template <int D>
const std::vector<typename Dim<D>::Vector>& PairContext<D>::velocities(const ParticleStore<D>& store) {
    if (!ghosts_.active()) return store.vector("v");
    ghosts_.extendVelocities(store.vector("v"), store.size(), vAll_);
    return vAll_;
}

template <int D>
const std::vector<int>& PairContext<D>::setIndex(const ParticleStore<D>& store) {
    const Index n = store.size();
    if (static_cast<Index>(setOwned_.size()) != n) {
        setOwned_.assign(n, 0);
        for (std::size_t k = 0; k < store.sets().size(); ++k)
            for (Index i = store.sets()[k].begin; i < store.sets()[k].end; ++i) setOwned_[i] = static_cast<int>(k);
    }
    return extend(setOwned_, setAll_, n);
}

template <int D>
const std::vector<Real>& PairContext<D>::pairMasses(const ParticleStore<D>& store, const std::vector<Vector>& x,
                                                    const std::vector<Real>& h) {
    const Index n = store.size();
    const auto& m = store.scalar("m");
    if (!axisymmetric_) return extend(m, scalarScratch_["m"], n);
    muOwned_.resize(n);
#pragma omp parallel for schedule(static)
    for (Index j = 0; j < n; ++j) muOwned_[j] = m[j] / (2 * std::numbers::pi * axisRadius(x[j], h[j]));
    return extend(muOwned_, muAll_, n);
}

template <int D>
const std::vector<Real>& PairContext<D>::ringMasses(const ParticleStore<D>& store, const std::vector<Vector>& x,
                                                    const std::vector<Real>& h, const std::vector<Real>& mu) {
    const Index n = store.size();
    const auto& ring = extend(store.scalar("m"), ringAll_, n);
    if (!ghosts_.active()) return ring;
    for (Index g = n; g < static_cast<Index>(x.size()); ++g)
        ringAll_[g] = 2 * std::numbers::pi * axisRadius(x[g], h[g]) * mu[g];
    return ringAll_;
}

template <int D>
const std::vector<Real>& PairContext<D>::arealFactors(const ParticleStore<D>& store) {
    const auto& x = store.vector("x");
    const auto& h = store.scalar("h");
    const Index n = store.size();
    arealFactor_.resize(n);
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) arealFactor_[i] = 1 / (2 * std::numbers::pi * axisRadius(x[i], h[i]));
    return arealFactor_;
}

template <int D>
std::string PairContext<D>::summary(const ParticleStore<D>& store, Real support) const {
    const Index n = std::min<Index>(store.size(), static_cast<Index>(list_.offsets().size()) - 1);
    if (n <= 0) return {};
    const auto& offsets = list_.offsets();
    const auto& neighbours = list_.neighbours();
    const auto& all = ghosts_.active() ? xAll_ : store.vector("x");  // with the ghosts of the last refresh
    const auto hFound = scalarScratch_.find("h");
    const auto& hs = ghosts_.active() && hFound != scalarScratch_.end() ? hFound->second : store.scalar("h");
    long long within = 0, largest = 0;
    for (Index i = 0; i < n; ++i) {
        long long count = 0;
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbours[k];
            if (j < static_cast<Index>(std::min(all.size(), hs.size())) &&
                (all[i] - all[j]).norm() < support * std::max(hs[i], hs[j]))
                ++count;
        }
        within += count;
        largest = std::max(largest, count);
    }
    return str() << "Neighbours: mean " << static_cast<double>(within) / n << " within the support ("
                 << static_cast<double>(offsets[n] - offsets[0]) / n << " in the list with its skin), largest "
                 << largest << "; the list built " << list_.builds() << " times";
}

template class PairContext<1>;
template class PairContext<2>;
template class PairContext<3>;

}  // namespace era
