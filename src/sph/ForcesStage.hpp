// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The forces stage of the hydrodynamics: gathers what the forces pass reads (the fields with
///   their ghosts' values from the PairContext, the r-z weights, the solids' stress, artificial
///   stress and kernel corrections) into ForcesViews, and runs the pass with the scene's
///   viscosity model (ForcesPass.hpp has the equations). The per-particle arrays it derives
///   (1/(2 pi r), v_r/r, W(dp), C_i) are kept between steps, allocated only for the forms that
///   use them.
///
///   Kernel corrections (`stressDivergence corrected`): C_i = M_i^-T,
///   M_i = sum_j V_j (x_j - x_i) (grad_i W_ij)^T (Randles & Libersky 1996, Comput. Methods Appl.
///   Mech. Engrg. 139:375; Bonet & Lok 1999, ibid. 180:97): sum_j V_j (f_j - f_i) (C_i grad_i W_ij)^T
///   is exact for a linear f; the identity where M is near singular (|det M| <= 1/4: few
///   neighbours). A ghost carries its source's through its image map (a mirror's R C R^T).

#include "sph/ArtificialViscosity.hpp"
#include "sph/DensityPolicy.hpp"
#include "sph/ForcesPass.hpp"
#include "sph/PairContext.hpp"
#include "sph/SolidStress.hpp"

#include <vector>

namespace era {

template <int D>
class ForcesStage {
public:
    using Vector = typename Dim<D>::Vector;
    using Tensor = typename Dim<D>::Tensor;

    /// The forms of the scene (chosen once from the dictionaries).
    struct Options {
        PressureForm form;
        StressDivergence divergence = StressDivergence::standard;
        bool interpolatedHoop = false;
    };

    explicit ForcesStage(Options options) : options_(options) {}
    const Options& options() const { return options_; }

    /// Whether the forces pass runs in vector lanes (LanePass): the lanes are on in the pair
    /// context (planar, 2D or 3D, not `vectorLanes off`), the kernel and the viscosity model have
    /// a lane form, the divergence is standard, and every artificial-stress exponent is an
    /// integer of 0 to 8. The one place that decides (the log's line asks it too).
    bool lanesCover(const PairContext<D>& context, const Kernel<D>& kernel, const ArtificialViscosity<D>& viscosity,
                    const SolidStress<D>* solid) const;

    /// dv/dt, de/dt, the signal speed, and where they apply the density rate and the stress rate.
    void run(PairContext<D>& context, const Kernel<D>& kernel, ParticleStore<D>& store, ArtificialViscosity<D>& viscosity,
             const DensityPolicy<D>& density, const SolidStress<D>* solid);

private:
    Options options_;
    std::vector<Real> arealOwned_, arealAll_, hoopOwned_, hoopAll_, wRefOwned_, wRefAll_;
    std::vector<Tensor> correctionOwned_, correctionAll_;
};

extern template class ForcesStage<1>;
extern template class ForcesStage<2>;
extern template class ForcesStage<3>;

}  // namespace era
