// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `density continuity`: the density evolves by the continuity equation,
///       drho_i/dt = rho_i sum_j V_j v_ij . grad_i W_ij,   V_j = m_j / rho_j,
///   volume-weighted, so that a light particle is not driven by its heavy neighbours' masses
///   (Monaghan 2005, Rep. Prog. Phys. 68:1703, section 4; in r-z with -rho_i v_r,i / r_i, the hoop
///   part of div v). The forces pass sums the rate with the momentum; the density stage has
///   nothing to do.
///
/// Usage (constant/sphProperties, hydrodynamics)
///   density  continuity;

#include "sph/DensityPolicy.hpp"

namespace era {

template <int D>
class ContinuityDensity final : public DensityPolicy<D> {
public:
    explicit ContinuityDensity(const Dictionary&) {}
    bool evolvesDensity() const override { return true; }
    void compute(PairContext<D>&, const Kernel<D>&, ParticleStore<D>&) override {}
};

ERA_REGISTER_DIMS(DensityPolicy, ContinuityDensity, "continuity")

}  // namespace era
