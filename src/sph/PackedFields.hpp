// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The fields the vector-lane bodies read, as one aligned array per component and per
///   factor (structure of arrays), in the packed order of the cluster-pair list
///   (ClusterPairList: the owned particles, padding to a multiple of 4, the ghosts, padding),
///   copied once per evaluation from the ghost-extended views of the pair context: a j-cluster's
///   4 values of a field are one contiguous load (Páll & Hess, Comput. Phys. Commun. 184 (2013)
///   2641, section 3.1: the j-cluster data in the layout of the SIMD registers).
///   Padding entries are dummies far away (x = 1e30), massless, at rest, with h = 1, rho = 1:
///   a lane holding one never passes the distance test, and its arithmetic stays finite.
///   Positions (x, h, m: what the density reads) and the forces' fields (v, rho, 1/rho, c, m/rho,
///   the pressure form's two factors of P_i) are packed separately: the density changes between
///   the two passes. The per-set viscosity coefficients and the solids' fields (S/rho^2 and R as
///   their symmetric components, W(dp), the artificial-stress exponent) are allocated only for
///   the scenes that pack them.

#include "core/Types.hpp"
#include "kernels/Kernel.hpp"
#include "sph/ClusterPairList.hpp"

#include <hwy/aligned_allocator.h>

#include <initializer_list>
#include <span>
#include <vector>

namespace era {

template <int D>
struct PackedFields {
    using Vector = typename Dim<D>::Vector;
    using Tensor = typename Dim<D>::Tensor;
    static constexpr int components = D * (D + 1) / 2;  ///< of a symmetric tensor (symmetricIndex)
    using Array = hwy::AlignedFreeUniquePtr<Real[]>;
    Index packed = 0, allocated = 0;
    Array x[D], h, hInv, m;                      ///< positions, smoothing lengths and their inverses, pair masses
    Real hMin = 0, hMax = 0;                     ///< over the particles and ghosts (uniform h: equal)
    Array v[D], rho, invRho, c, volume;            ///< v, rho, 1/rho, c, m/rho
    Array ownPressure, partnerPressure;            ///< own p/rho^2, partner p/rho (PressureForm)
    Array alpha, beta;                              ///< per-set viscosity coefficients (packViscosity)
    Array stress[components];                       ///< S/rho^2 (packSolid)
    Array artificial[components], wRef, exponent;   ///< R, W(dp), n (packSolid with R)

    /// x, h and m (pair masses) of the owned particles then the ghosts (views with ghosts);
    /// true when a position or an h differs from the last packing's (or there was none).
    bool packPositions(const ClusterPairList& list, const Vector* x, const Real* h, const Real* m);
    /// v, rho, p, c (with ghosts) and the factors of the force body with the pressure form's
    /// shares `own`, `partner`; after packPositions.
    void packForces(const ClusterPairList& list, const Vector* v, const Real* rho, const Real* p, const Real* c,
                    Real own, Real partner);
    /// alpha and beta of each particle's set (`set` with ghosts, the coefficients per set).
    void packViscosity(const ClusterPairList& list, const int* set, const Real* alphaOfSet, const Real* betaOfSet);
    /// S/rho^2 (S with ghosts), and where R is given (with ghosts) R, the exponent of each
    /// particle's set and W(dp) = W((m/rho)^(1/D), h) of `kernel` (SolidStress::referenceKernel);
    /// after packForces (1/rho, m/rho).
    void packSolid(const ClusterPairList& list, const Tensor* S, const Tensor* R, const Kernel<D>& kernel,
                   const int* set, const Real* exponentOfSet);

private:
    bool allocate(Index packed);  ///< true when the arrays were (re)made or resized
    /// The optional arrays `group` at the present size (their capacity `allocated`).
    void fit(std::initializer_list<std::span<Array>> group, Index& allocated);
    Index viscosityAllocated_ = 0, stressAllocated_ = 0, artificialAllocated_ = 0;
};

extern template struct PackedFields<1>;
extern template struct PackedFields<2>;
extern template struct PackedFields<3>;

}  // namespace era
