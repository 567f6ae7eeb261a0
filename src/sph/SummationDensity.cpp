// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `density summation`: rho_i = sum_j m_j W(r_ij, h_i), self included (Monaghan 1992, Annu.
///   Rev. Astron. Astrophys. 30:543, eq. 2.7); in r-z with the areal masses mu_j (Spheral's
///   SPHHydroBaseRZ), accurate up to the axis with its mirror ghosts. In vector lanes
///   (LanePass, LaneDensity.cpp) where the pair context offers them and the kernel has a lane
///   form: one decision a pass; else the scalar pair pass.
///
/// Usage (constant/sphProperties, hydrodynamics)
///   density  summation;

#include "sph/DensityPolicy.hpp"

namespace era {

template <int D>
class SummationDensity final : public SummedDensity<D> {
public:
    explicit SummationDensity(const Dictionary&) {}

    void compute(PairContext<D>& context, const Kernel<D>& kernel, ParticleStore<D>& store) override {
        LanePass<D>* lanes = context.lanes(store);
        if (!lanes || !LanePass<D>::covers(kernel)) return SummedDensity<D>::compute(context, kernel, store);
        const auto& x = context.positions(store);
        const auto& h = context.scalar(store, "h");
        const auto& m = context.pairMasses(store, x, h);
        rhoNew_.resize(store.size());
        lanes->density(kernel, x.data(), h.data(), m.data(), rhoNew_.data());
        store.scalar("rho").swap(rhoNew_);
    }

protected:
    void sum(const PairSpace<D>& space, const Kernel<D>& kernel, const DensityViews& views,
             ParticleStore<D>&) override {
        auto mass = [m = views.m](Index, Index j) { return m[j]; };
        runPairPass(space, kernel, MassSumBody<D, decltype(mass)>{views, kernel, mass});
    }

private:
    std::vector<Real> rhoNew_;
};

ERA_REGISTER_DIMS(DensityPolicy, SummationDensity, "summation")

}  // namespace era
