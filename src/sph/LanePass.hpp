// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The vector-lane pair pass: the forms of the pair pass that have a version in SIMD lanes
///   (Highway, run-time dispatch: one build uses AVX-512 where the processor has it), over the
///   cluster pairs of the GROMACS NBNXM scheme (Páll & Hess, Comput. Phys. Commun. 184 (2013)
///   2641): ClusterPairList (derived from the particle list at each of its builds), the prune
///   at each evaluation (LanePrune.cpp: again only when a position or an h changed since the
///   last), the packed fields copied at each pass (PackedFields), the
///   bodies (LaneDensity.cpp, LaneForces.cpp) with the kernel in lanes (LaneKernel.hpp).
///   Each pair once within blocks of clusterBlockSize particles, the blocks in parallel
///   (OpenMP, outside the per-target code): the order of every sum is a function of the
///   particle count alone, so the results do not depend on the thread count. They differ from
///   the scalar pass (runPairPass, the reference) by rounding only: the blocks are rounded to
///   whole clusters and the lanes sum in another order, and the kernel is its polynomial, not
///   the table.
///
///   The forms with lanes (the callers decide, once a pass, outside the loop; ForcesStage::
///   lanesCover for the forces):
///     density  `summation` (MassSumBody with m_j), planar 2D and 3D
///     forces   planar 2D and 3D, standard divergence, Monaghan-Gingold without the Balsara
///              switch (per-set alpha and beta packed per particle where they differ), either
///              PressureForm: the gas (LaneForces.cpp) and the solids (LaneSolidForces.cpp:
///              the deviatoric stress, the artificial stress with integer exponents 1 to 8, the
///              velocity gradient, whose stress rate SolidStress::rates forms after the lanes)
///   with a kernel that has a lane form (wendlandC2, cubicSpline), a uniform or a varying h (a
///   varying h takes two kernel evaluations a lane, for the pair means). Everything else, and
///   `vectorLanes off` in the hydrodynamics dictionary, runs the scalar pair pass.
///
/// Usage
///   if (LanePass<2>* lanes = context.lanes(store); lanes && lanes->covers(kernel))
///       lanes->density(kernel, x.data(), h.data(), m.data(), rhoNew.data());

#include "kernels/Kernel.hpp"
#include "sph/ClusterPairList.hpp"
#include "sph/LaneArgs.hpp"
#include "sph/LaneKernel.hpp"
#include "sph/PackedFields.hpp"

#include <span>
#include <string>
#include <vector>

namespace era {

template <int D>
struct ForcesViews;

template <int D>
class LanePass {
public:
    using Vector = typename Dim<D>::Vector;

    /// The Monaghan-Gingold coefficients of each set.
    struct Viscosity {
        std::span<const Real> alpha, beta;
    };

    /// The cluster pairs of `list` (nOwned particles, nAll with the ghosts), when it was rebuilt
    /// since the last call.
    void refresh(const NeighbourList<D>& list, Index nOwned, Index nAll);
    const ClusterPairList& clusterPairs() const { return list_; }

    /// The kernel has a lane form in this dimension.
    static bool covers(const Kernel<D>& kernel) { return laneKernelOf(kernel).form != LaneKernelForm::none; }

    /// rho_i = m_i W(0, h_i) + sum_j m_j W(r, h_i) into out (owned); x, h, m with the ghosts.
    void density(const Kernel<D>& kernel, const Vector* x, const Real* h, const Real* m, Real* out);
    /// The planar forces of `views` (its form: gas or solid, standard divergence; views.lanes is
    /// this pass) with the viscosity's coefficients: dv/dt, de/dt, drho/dt added to, vsig set,
    /// and for solids dS/dt and the strain rate from the velocity gradient (SolidStress::rates).
    void forces(const Kernel<D>& kernel, const ForcesViews<D>& views, const Viscosity& viscosity);

    /// The solids' velocity gradient L_i of the last forces pass (owned particle i; the sums
    /// the block left in the j-shares), and all of them.
    typename Dim<D>::Tensor velocityGradient(Index i) const;
    std::vector<typename Dim<D>::Tensor> velocityGradients() const;

    /// The instruction set the dispatch chose (Highway's name: "AVX3", "AVX2", ...).
    static std::string target() { return laneTarget(); }

private:
    LaneSetup prepare(const Kernel<D>& kernel, const Vector* x, const Real* h, const Real* m);
    LaneFields laneFields() const;

    std::size_t builtAt_ = 0;  ///< the particle list's revision the cluster list is of
    bool pruned_ = false;      ///< the prune holds for the packed positions and h
    ClusterPairList list_;
    PackedFields<D> packed_;
    std::vector<Real> received_[LaneForcesArgs::maxSums];
};

extern template class LanePass<1>;  // never covers a kernel: the pair context offers it from 2D
extern template class LanePass<2>;
extern template class LanePass<3>;

}  // namespace era
