// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   What the vector-lane block functions (LaneDensity.cpp, LaneForces.cpp, LanePrune.cpp, one
///   Highway build per instruction set, chosen at run time) read and write: plain pointers into
///   the packed fields (PackedFields) and the store's outputs, no Eigen, no OpenMP (the pair
///   pass's thread loop over blocks stays outside the per-target code).

#include "core/Types.hpp"
#include "sph/ClusterPairList.hpp"
#include "sph/LaneKernel.hpp"

namespace era {

/// The packed fields as pointers (entries [0, list.packed)).
struct LaneFields {
    const Real* x[3] = {};
    const Real* h = nullptr;
    const Real* hInv = nullptr;
    const Real* m = nullptr;
    const Real* v[3] = {};
    const Real* rho = nullptr;
    const Real* pOverRho = nullptr;
    const Real* invRho = nullptr;
    const Real* c = nullptr;
    const Real* volume = nullptr;
};

/// One pass's constants: the kernel form, and for a uniform h its inverse (else per lane).
struct LaneSetup {
    int dim = 2;
    LaneKernel kernel;
    bool uniformH = false;
    Real h = 0, hInv = 0;  ///< the uniform h
};

/// The density pass: rho_i = m_i W(0, h_i) + sum_j m_j W(r, h_i) (MassSumBody with m_j).
struct LaneDensityArgs {
    const ClusterPairList* list = nullptr;
    LaneFields f;
    LaneSetup s;
    Real w0 = 0;                     ///< W(0, 1) of the table: the self term is m_i (w0 h_i^-D)
    Real* received = nullptr;        ///< j's shares, list.ownedPadded entries (each block its own range)
    Real* out = nullptr;             ///< the new density of the owned particles
};

/// The planar gas forces pass (ForcesBody<D, false, false, standard, MonaghanGingoldPair<false>>).
struct LaneForcesArgs {
    const ClusterPairList* list = nullptr;
    LaneFields f;
    LaneSetup s;
    Real own = 1, partner = 0, selfWork = 1, pairWork = 0;  ///< PressureForm
    Real alpha = 1, beta = 2;                               ///< Monaghan-Gingold, one for every set
    Real* received[3 + 3] = {};   ///< j's shares: a (dim components), de, drho, max -mu
    Real* a = nullptr;            ///< dv/dt (dim components a particle), added to
    Real* dedt = nullptr;         ///< added to
    Real* vsig = nullptr;         ///< set
    Real* drhodt = nullptr;       ///< added to (null: no rate)
    const Real* rateMask = nullptr;
};

/// The prune: the j-clusters of I with a pair within the support at the packed positions.
struct LanePruneArgs {
    ClusterPairList* list = nullptr;
    LaneFields f;
    LaneSetup s;
};

/// The block functions (dispatched to the best instruction set the processor has).
void laneDensityBlock(const LaneDensityArgs& args, Index begin, Index end);
void laneForcesBlock(const LaneForcesArgs& args, Index begin, Index end);
void lanePruneRange(const LanePruneArgs& args, Index iBegin, Index iEnd);
/// The Highway target the dispatch chose ("AVX3", "AVX2", "SSE4", "EMU128" ...).
const char* laneTarget();

}  // namespace era
