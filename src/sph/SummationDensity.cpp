// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `density summation`: rho_i = sum_j m_j W(r_ij, h_i), self included (Monaghan 1992, Annu.
///   Rev. Astron. Astrophys. 30:543, eq. 2.7); in r-z with the areal masses mu_j (Spheral's
///   SPHHydroBaseRZ), accurate up to the axis with its mirror ghosts.
///
/// Usage (constant/sphProperties, hydrodynamics)
///   density  summation;

#include "sph/DensityPolicy.hpp"

namespace era {

template <int D>
class SummationDensity final : public SummedDensity<D> {
public:
    explicit SummationDensity(const Dictionary&) {}

protected:
    void sum(const PairSpace<D>& space, const Kernel<D>& kernel, const DensityViews& views,
             ParticleStore<D>&) override {
        auto mass = [m = views.m](Index, Index j) { return m[j]; };
        runPairPass(space, kernel, MassSumBody<D, decltype(mass)>{views, kernel, mass});
    }
};

ERA_REGISTER_DIMS(DensityPolicy, SummationDensity, "summation")

}  // namespace era
