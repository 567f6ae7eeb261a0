// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   What the vector-lane block functions (LaneDensity.cpp, LaneForces.cpp, LaneSolidForces.cpp,
///   LanePrune.cpp, one Highway build per instruction set, chosen at run time) read and write:
///   plain pointers into the packed fields (PackedFields) and the store's outputs, no Eigen, no
///   OpenMP (the pair pass's thread loop over blocks stays outside the per-target code).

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
    const Real* ownPressure = nullptr;      ///< own p/rho^2: P_i = ownPressure_i + partnerPressure_i / rho_j
    const Real* partnerPressure = nullptr;  ///< partner p/rho (PressureForm)
    const Real* invRho = nullptr;
    const Real* c = nullptr;
    const Real* volume = nullptr;
    /// Per-set viscosity coefficients per particle (null: the uniform ones of LaneForcesArgs).
    const Real* alpha = nullptr;
    const Real* beta = nullptr;
    /// Solids: S/rho^2 and the artificial stress R as their symmetric components (symmetricIndex),
    /// W(dp) and the artificial-stress exponent n (0 where the material has none).
    const Real* stress[6] = {};
    const Real* artificial[6] = {};
    const Real* wRef = nullptr;
    const Real* exponent = nullptr;
};

/// The position of component (a, b) of a symmetric Dim x Dim tensor among its Dim (Dim + 1)/2
/// packed components, row by row of the upper triangle (2D: xx, xy, yy; 3D: xx, xy, xz, yy, yz, zz).
constexpr int symmetricIndex(int dim, int a, int b) {
    if (a > b) return symmetricIndex(dim, b, a);
    return a * dim - a * (a - 1) / 2 + (b - a);
}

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

/// What a forces body in lanes has on top of the gas form.
enum class LaneMaterial : int {
    gas = 0,         ///< pressure only (S of every particle zero)
    solid = 1,       ///< the deviatoric stress and the velocity gradient
    artificial = 2,  ///< the solid with Monaghan's artificial stress
};

/// The planar forces pass (ForcesBody<D, false, Solid, standard, MonaghanGingoldPair<false>>).
struct LaneForcesArgs {
    static constexpr int maxSums = 3 + 3 + 9;  ///< a, de, drho, max -mu, and the 3D gradV
    const ClusterPairList* list = nullptr;
    LaneFields f;
    LaneSetup s;
    LaneMaterial material = LaneMaterial::gas;
    Real selfWork = 1, pairWork = 0;  ///< PressureForm: ownWork - otherWork, otherWork (P_i: packed)
    Real alpha = 1, beta = 2;     ///< Monaghan-Gingold where one for every set (f.alpha null)
    Real* received[maxSums] = {};  ///< j's shares: a (dim components), de, drho, max -mu, L
    Real* a = nullptr;            ///< dv/dt (dim components a particle), added to
    Real* dedt = nullptr;         ///< added to
    Real* vsig = nullptr;         ///< set
    Real* drhodt = nullptr;       ///< added to (null: no rate)
    const Real* rateMask = nullptr;
    // Solids: L_i = sum_j V_j (v_j - v_i) (grad_i W_ij)^T, component (r, c) left in
    // received[dim + 3 + r + dim c][i] (the j-shares of i are in by i's finish)
};

/// The prune: the j-clusters of I with a pair within the support at the packed positions.
struct LanePruneArgs {
    ClusterPairList* list = nullptr;
    LaneFields f;
    LaneSetup s;
};

/// The block functions (dispatched to the best instruction set the processor has).
void laneDensityBlock(const LaneDensityArgs& args, Index begin, Index end);
void laneForcesBlock(const LaneForcesArgs& args, Index begin, Index end);  ///< material gas
void laneSolidForcesBlock(const LaneForcesArgs& args, Index begin, Index end);  ///< solid, artificial
void lanePruneRange(const LanePruneArgs& args, Index iBegin, Index iEnd);
/// The Highway target the dispatch chose ("AVX3", "AVX2", "SSE4", "EMU128" ...).
const char* laneTarget();

}  // namespace era
