// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   `formulation totalLagrangian` of the hydrodynamics (Bonet & Lok 1999; Vignjevic et al.
///   2006, Comput. Methods Appl. Mech. Engrg. 195:3022; LAMMPS' smd/tlsph): the pair sums run
///   over the neighbours of the reference configuration X (the fields xRef, rhoRef: the state at
///   the start, kept for a restart), with the reference kernel gradient corrected,
///   g_i(j) = C0_i grad_X W(X_i - X_j):
///     F_i = sum_j V0_j (x_j - x_i) g_i(j)^T,  dF_i/dt = sum_j V0_j (v_j - v_i) g_i(j)^T,
///     rho_i = rhoRef_i / det F_i,  grad v_i = dF_i/dt F_i^-1 (the stress rate's),
///     dv_i/dt = sum_j (V0_i V0_j / m_i) (P_i C0_i + P_j C0_j) grad_X W_ij,  P = J sigma F^-T,
///     de_i/dt = P_i : dF_i/dt / rhoRef_i   (exactly the work of the pair forces),
///   V0 = m/rhoRef, with the Monaghan-Gingold viscosity (MonaghanGingold.hpp) of the current
///   positions over the same pairs, and hourglass control (Ganzenmueller 2015, Comput. Methods
///   Appl. Mech. Engrg. 286:87): the corrected gradient does not see a pair's separation x_ij
///   differing from the F_i X_ij, F_j X_ij it predicts (the zero-energy modes), so the pair takes
///     f_ij = (alpha/2) V0_i V0_j W0_ij M_ij / r0^2 ((F_i + F_j) X_ij - 2 x_ij) . x^_ij  x^_ij,
///   M = rhoRef c^2, alpha = `hourglassControl` (default 1), whose work leaves e.
///   The reference kernel never sees the current spacing, so there is no tensile instability (no
///   artificial stress), but the body keeps its reference neighbours: one body (or bodies bonded
///   at set-up), no contact, no boundaries, planar, constant h; not for flow or failure. Its
///   reference list is not the pair context's: the pair pass runs its bodies over that list with
///   the reference positions as the geometry (each pair once, the reference gradient shared).

#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourList.hpp"
#include "particles/ParticleStore.hpp"
#include "sph/PairPass.hpp"
#include "sph/SolidStress.hpp"

#include <vector>

namespace era {

template <int D>
class TotalLagrangian {
public:
    using Vector = typename Dim<D>::Vector;
    using Tensor = typename Dim<D>::Tensor;

    TotalLagrangian(const Kernel<D>& kernel, const SolidStress<D>* solid, Real hourglass)
        : kernel_(kernel), solid_(solid), hourglass_(hourglass) {}

    void registerFields(ParticleStore<D>& store) const;
    /// The reference configuration (the state at the start, unless xRef and rhoRef were read:
    /// a restart), its neighbours and corrections C0_i; the materials' viscosity coefficients.
    void initialise(ParticleStore<D>& store, const Dictionary& materials);
    /// F_i and rho_i = rhoRef_i / det F_i; a particle whose F is inverted stops the run.
    void deformationGradients(ParticleStore<D>& store);
    /// dv/dt, de/dt, the stress rate and the signal speed.
    void forces(ParticleStore<D>& store);

private:
    /// The reference positions and their list: the space of every pass.
    PairSpace<D> referenceSpace(const ParticleStore<D>& store) const;

    Kernel<D> kernel_;
    const SolidStress<D>* solid_;
    Real hourglass_;
    std::vector<Real> alpha_, beta_;
    std::vector<int> set_;
    NeighbourList<D> referenceList_{{.skinFraction = 0}};
    std::vector<Tensor> referenceCorrection_, deformation_, piolaCorrected_;
};

extern template class TotalLagrangian<1>;
extern template class TotalLagrangian<2>;
extern template class TotalLagrangian<3>;

}  // namespace era
