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
///   The forms with lanes (the callers decide, once a pass, outside the loop):
///     density  `summation` (MassSumBody with m_j), planar 2D and 3D
///     forces   planar 2D and 3D gas, standard divergence, Monaghan-Gingold without the Balsara
///              switch and with one alpha and one beta for every set, either PressureForm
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

#include <string>
#include <vector>

namespace era {

template <int D>
class LanePass {
public:
    using Vector = typename Dim<D>::Vector;

    /// The outputs of the forces pass (owned particles): added to, but vsig, which is set.
    struct ForcesOutputs {
        Vector* a = nullptr;
        Real* dedt = nullptr;
        Real* vsig = nullptr;
        Real* drhodt = nullptr;          ///< null: no density rate
        const Real* rateMask = nullptr;  ///< the rate where mask != 0 (null: everywhere)
    };
    /// The forces pass's model constants.
    struct ForcesModel {
        Real own = 1, partner = 0, selfWork = 1, pairWork = 0;  ///< PressureForm
        Real alpha = 1, beta = 2;                               ///< Monaghan-Gingold, every set
    };

    /// The cluster pairs of `list` (nOwned particles, nAll with the ghosts), when it was rebuilt
    /// since the last call.
    void refresh(const NeighbourList<D>& list, Index nOwned, Index nAll);
    const ClusterPairList& clusterPairs() const { return list_; }

    /// The kernel has a lane form in this dimension.
    static bool covers(const Kernel<D>& kernel) { return laneKernelOf(kernel).form != LaneKernelForm::none; }

    /// rho_i = m_i W(0, h_i) + sum_j m_j W(r, h_i) into out (owned); x, h, m with the ghosts.
    void density(const Kernel<D>& kernel, const Vector* x, const Real* h, const Real* m, Real* out);
    /// The planar gas forces (LaneForces.cpp); fields with the ghosts, m the pair masses.
    void forces(const Kernel<D>& kernel, const Vector* x, const Real* h, const Real* m, const Vector* v,
                const Real* rho, const Real* p, const Real* c, const ForcesModel& model, const ForcesOutputs& out);

    /// The instruction set the dispatch chose (Highway's name: "AVX3", "AVX2", ...).
    static std::string target() { return laneTarget(); }

private:
    LaneSetup prepare(const Kernel<D>& kernel, const Vector* x, const Real* h, const Real* m);
    LaneFields views() const;

    std::size_t builtAt_ = 0;  ///< the particle list's build count the cluster list is of
    bool pruned_ = false;      ///< the prune holds for the packed positions and h
    ClusterPairList list_;
    PackedFields<D> packed_;
    std::vector<Real> received_[D + 3];
};

extern template class LanePass<1>;  // never covers a kernel: the pair context offers it from 2D
extern template class LanePass<2>;
extern template class LanePass<3>;

}  // namespace era
