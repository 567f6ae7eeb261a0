// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The kernel moment of the lattice as a pair body, each pair once:
///       M_i = sum_j V_j (x_j - x_i) (grad_i W_ij)^T,   V_j = m_j / rho_j,
///   and its correction C_i = M_i^-T (Randles & Libersky 1996; Bonet & Lok 1999), or `unspanned`
///   where |det M_i| <= minDeterminant (too few neighbours to span the space). The corrected
///   divergence (ForcesStage) and the total-Lagrangian reference gradients (TotalLagrangian)
///   take it, each with its own threshold and fallback.

#include "sph/PairGeometry.hpp"

#include <Eigen/LU>

#include <cmath>

namespace era {

template <int D>
struct KernelMomentBody {
    using Tensor = typename Dim<D>::Tensor;
    const Real* mass;
    const Real* rho;
    Tensor* out;
    Real minDeterminant;
    Tensor unspanned;

    struct Sums {
        Tensor moment = Tensor::Zero();
    };
    struct Own {};
    static void merge(Sums& into, const Sums& from) { into.moment += from.moment; }
    Own own(Index) const { return {}; }
    void pair(const PairGeometry<D>& g, Index i, Index j, const Own&, Sums& toI, Sums& toJ) const {
        const Tensor lattice = g.xij * g.gradW.transpose();  // zero at r = 0 (PairGeometry)
        toI.moment -= (mass[j] / rho[j]) * lattice;
        toJ.moment -= (mass[i] / rho[i]) * lattice;
    }
    void finish(Index i, const Own&, const Sums& sums) const {
        out[i] = std::abs(sums.moment.determinant()) > minDeterminant ? Tensor(sums.moment.inverse().transpose())
                                                                      : unspanned;
    }
};

}  // namespace era
