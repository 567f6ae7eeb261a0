// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The Monaghan & Gingold (1983, J. Comput. Phys. 52:374) artificial viscosity as an inline
///   pair function: for an approaching pair (v_ij . x_ij < 0),
///       mu_ij = h_ij v_ij . x_ij / (r^2 + 0.01 h_ij^2),
///       Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij        (pair means of h, c, rho),
///   alpha, beta the pair means of the two materials', optionally times the pair mean of the
///   Balsara (1995, J. Comput. Phys. 121:357) switch f_i (Limited true). The pair's signal for
///   the time step is -mu_ij; particle i's signal speed is c_i + 1.2 (alpha_i c_i + beta_i
///   max_j -mu_ij) (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543). One division gives
///   both mu_ij and 1/rho_ij.

#include "core/Types.hpp"

#include <algorithm>

namespace era {

template <bool Limited>
struct MonaghanGingoldPair {
    const Real* alpha;    ///< per set
    const Real* beta;     ///< per set
    const Real* c;        ///< sound speeds, with ghosts
    const Real* rho;      ///< densities, with ghosts
    const int* set;       ///< set index, with ghosts
    const Real* limiter;  ///< the Balsara switch, with ghosts (Limited only)

    struct Own {
        Real alpha, beta;
    };
    Own own(Index i) const { return {alpha[set[i]], beta[set[i]]}; }

    /// Pi_ij of an approaching pair at squared distance r2; signal takes the pair's -mu_ij.
    [[gnu::always_inline]] Real operator()(Index i, Index j, const Own& self, Real r2, Real hij, Real vdotx,
                                           Real& signal) const {
        const Real distance = r2 + 0.01 * hij * hij, rhoSum = rho[i] + rho[j];
        const Real inverse = 1 / (distance * rhoSum);
        const Real muij = hij * vdotx * rhoSum * inverse;
        const Real alphaIJ = 0.5 * (self.alpha + alpha[set[j]]);
        const Real betaIJ = 0.5 * (self.beta + beta[set[j]]);
        signal = std::max(signal, -muij);
        const Real Pi = (-alphaIJ * 0.5 * (c[i] + c[j]) * muij + betaIJ * muij * muij) * 2 * distance * inverse;
        if constexpr (Limited) return Pi * (0.5 * (limiter[i] + limiter[j]));
        else return Pi;
    }

    /// The signal speed of particle i for the time step, from the largest signal of its pairs.
    Real signalSpeed(Index i, const Own& self, Real signal) const {
        return c[i] + 1.2 * (self.alpha * c[i] + self.beta * signal);
    }
};

}  // namespace era
