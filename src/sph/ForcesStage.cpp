// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/ForcesStage.hpp"

#include "sph/KernelMoment.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace era {

template <int D>
bool ForcesStage<D>::lanesCover(const PairContext<D>& context, const Kernel<D>& kernel,
                                const ArtificialViscosity<D>& viscosity, const SolidStress<D>* solid) const {
    const StressDivergence divergence =
        solid || options_.divergence == StressDivergence::correctedDivergence ? options_.divergence
                                                                             : StressDivergence::standard;
    auto laneExponent = [](Real n) { return n == std::floor(n) && n >= 0 && n <= 8; };
    return context.lanesEnabled() && LanePass<D>::covers(kernel) && viscosity.hasLanes() &&
           divergence == StressDivergence::standard &&
           (!solid || std::ranges::all_of(solid->artificialStressExponent(), laneExponent));
}

template <int D>
void ForcesStage<D>::run(PairContext<D>& context, const Kernel<D>& kernel, ParticleStore<D>& store,
                         ArtificialViscosity<D>& viscosity, const DensityPolicy<D>& density,
                         const SolidStress<D>* solid) {
    const Index n = store.size();
    viscosity.prepare(context, kernel, store);
    const PairSpace<D> space = context.space(store);
    const auto& x = context.positions(store);
    const auto& h = context.scalar(store, "h");
    const auto& v = context.velocities(store);
    const auto& mu = context.pairMasses(store, x, h);
    const auto& rho = context.scalar(store, "rho");
    ForcesViews<D> views;
    views.rz = context.axisymmetric();
    views.solid = solid != nullptr;
    // a gas has no velocity gradient to correct, but its pressure may act through C grad W
    views.divergence = solid || options_.divergence == StressDivergence::correctedDivergence
                           ? options_.divergence
                           : StressDivergence::standard;
    views.interpolatedHoop = options_.interpolatedHoop;
    views.form = options_.form;
    views.kernel = &kernel;
    views.x = x.data();
    views.v = v.data();
    views.h = h.data();
    views.mu = mu.data();
    views.rho = rho.data();
    views.c = context.scalar(store, "cs").data();
    views.p = context.scalar(store, "p").data();
    views.set = context.setIndex(store).data();
    if (views.rz) {
        views.ring = context.ringMasses(store, x, h, mu).data();
        const Index all = static_cast<Index>(x.size());
        arealAll_.resize(all);
        hoopAll_.resize(all);
#pragma omp parallel for schedule(static)
        for (Index j = 0; j < all; ++j) {
            const Real r = axisRadius(x[j], h[j]);
            arealAll_[j] = 1 / (2 * std::numbers::pi * r);
            hoopAll_[j] = v[j][0] / std::copysign(r, x[j][0]);  // a mirror image has its source's v_r/r
        }
        views.toAreal = arealAll_.data();
        views.hoopOf = hoopAll_.data();
    }
    const bool lanes = lanesCover(context, kernel, viscosity, solid);
    if (solid) {
        views.strength = solid;
        views.S = context.tensor(store, "S").data();
        views.exponent = solid->artificialStressExponent().data();
        if (solid->artificialStress()) {
            views.R = context.tensor(store, "artificialStress").data();
            if (!lanes) {  // the lanes form W(dp) as they pack
                solid->referenceKernel(store, mu, kernel, wRefOwned_);
                views.wRef = context.extend(wRefOwned_, wRefAll_, n).data();
            }
        }
        views.dSdt = store.tensor("dSdt").data();
        views.epsDot = store.scalar("epsDot").data();
    }
    if (views.divergence == StressDivergence::correctedDivergence) {
        correctionOwned_.resize(n);
        runPairPass(space, kernel,
                    KernelMomentBody<D>{mu.data(), rho.data(), correctionOwned_.data(), 0.25, Tensor::Identity()});
        views.correction = context.extendTensors(correctionOwned_, correctionAll_, n).data();
    }
    views.a = store.vector("dvdt").data();
    views.dedt = store.scalar("dedt").data();
    views.vsig = store.scalar("vsig").data();
    if (density.evolvesDensity()) {
        views.drhodt = store.scalar("drhodt").data();
        views.rateMask = density.rateMask(store);
    }
    if (lanes) views.lanes = context.lanes(store);
    viscosity.forces(space, kernel, views);
}

template class ForcesStage<1>;
template class ForcesStage<2>;
template class ForcesStage<3>;

}  // namespace era
