// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `density ownMassSummation`: rho_i = sum_j m*_j W(r_ij, h_i), self included, with
///   m*_j = m_j for a neighbour of i's own set and m_i across sets (Spheral's
///   computeSPHSumMassDensity, the sum over the node lists with the own node's mass across
///   materials): an interface sees its neighbour material as its own matter at its own
///   spacing, so neither side's density is smeared by the other's mass.
///
/// Usage (constant/sphProperties, hydrodynamics)
///   density  ownMassSummation;
///
/// References
///   J.M. Owen, Spheral, src/SPH/computeSPHSumMassDensity.cc.

#include "sph/DensityPolicy.hpp"

namespace era {

template <int D>
class OwnMassSummationDensity final : public SummedDensity<D> {
public:
    explicit OwnMassSummationDensity(const Dictionary&) {}

protected:
    void sum(const PairSpace<D>& space, const Kernel<D>& kernel, const DensityViews& views,
             ParticleStore<D>&) override {
        // m*_j: the neighbour's own mass within i's set, i's mass across sets
        auto mass = [m = views.m, set = views.set](Index i, Index j) { return set[i] == set[j] ? m[j] : m[i]; };
        runPairPass(space, kernel, MassSumBody<D, decltype(mass)>{views, kernel, mass});
    }
};

ERA_REGISTER_DIMS(DensityPolicy, OwnMassSummationDensity, "ownMassSummation")

}  // namespace era
