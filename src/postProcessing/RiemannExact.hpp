// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Exact solution of the Riemann problem of gas dynamics for two ideal gases, p = (gamma-1) rho e,
///   with gamma_L and gamma_R allowed to differ (a contact between two gases), after Toro,
///   Riemann Solvers and Numerical Methods for Fluid Dynamics, 3rd ed., ch. 4:
///
///     - the star pressure p* solves f_L(p) + f_R(p) + (u_R - u_L) = 0 (Toro eq. 4.5), with
///       f_K the shock branch (eq. 4.6, Rankine-Hugoniot) for p > p_K and the rarefaction branch
///       (eq. 4.7, isentropic) for p <= p_K, each with its own gamma_K;
///     - Newton iteration (Toro 4.3.2) started from the adaptive guess of Toro 4.3.2 / 9.5.1:
///       PVRS (eq. 4.47) when it lies between p_L and p_R and p_max/p_min < 2, else the
///       two-rarefaction value (eq. 4.46, with the mean gamma when they differ) below p_min or the
///       two-shock value (eq. 4.48) above it. Each step is kept inside a bracket [lo, hi] with
///       f(lo) < 0 < f(hi) (a bisection replaces a step that leaves it), so the iteration always
///       converges; it stops when |dp| <= 1e-15 p;
///     - u* = (u_L + u_R + f_R(p*) - f_L(p*)) / 2 (eq. 4.9), star densities from eqs. 4.50/4.53
///       (shock) or the isentrope (4.23/4.60);
///     - the solution sampled at xi = (x - x0)/t (Toro 4.5, fig. 4.14).
///
///   Vacuum: if the pressure-positivity condition (Toro eq. 4.40 generalised to two gammas)
///       2 c_L/(gamma_L-1) + 2 c_R/(gamma_R-1) > u_R - u_L
///   fails, the two rarefactions separate and a vacuum opens; that is an Error, as are initial
///   states with rho <= 0 or p < 0. (p = 0 is allowed: a cold gas, e.g. colliding slabs.)
///
/// Usage
///   RiemannExact sod({1, 0, 1}, {0.125, 0, 0.1}, 1.4);
///   Real ps = sod.pStar();                               // 0.30313017805
///   ExactState s = sod.sample((x - 0.5) / t);            // rho, u, p, e
///
/// References
///   E. F. Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics, Springer 2009, ch. 4.
///   Star states and wave speeds checked against ExactPack (lanl/ExactPack,
///   exactpack/tests/test_riemann.py) and reference-data.md section 1.1.

#include "postProcessing/ExactState.hpp"

namespace era {

/// Primitive state of one side: density, velocity, pressure.
struct GasState {
    Real rho = 0;
    Real u = 0;
    Real p = 0;
};

class RiemannExact {
public:
    /// Speeds of the waves: for a shock head == tail == the shock speed.
    struct WaveSpeeds {
        Real leftHead = 0, leftTail = 0;    ///< 1-wave (left-facing)
        Real contact = 0;                   ///< u*
        Real rightTail = 0, rightHead = 0;  ///< 3-wave (right-facing)
    };

    RiemannExact(const GasState& left, const GasState& right, Real gammaLeft, Real gammaRight);
    RiemannExact(const GasState& left, const GasState& right, Real gamma) : RiemannExact(left, right, gamma, gamma) {}

    Real pStar() const { return pStar_; }
    Real uStar() const { return uStar_; }
    Real rhoStarLeft() const { return rhoStarL_; }
    Real rhoStarRight() const { return rhoStarR_; }
    Real eStarLeft() const { return pStar_ / ((gL_ - 1) * rhoStarL_); }
    Real eStarRight() const { return pStar_ / ((gR_ - 1) * rhoStarR_); }
    Real cStarLeft() const;
    Real cStarRight() const;
    bool leftShock() const { return pStar_ > left_.p; }    ///< else a rarefaction
    bool rightShock() const { return pStar_ > right_.p; }
    WaveSpeeds waveSpeeds() const;
    int iterations() const { return iterations_; }         ///< Newton/bisection steps taken

    /// The self-similar solution at xi = (x - x0)/t.
    ExactState sample(Real xi) const;
    /// The solution at x and time t for a diaphragm at x0; at t <= 0 the initial states
    /// (x < x0 left, x >= x0 right).
    ExactState at(Real x, Real t, Real x0) const;
    /// The gamma of the gas at xi (left of the contact: gamma_L).
    Real gammaAt(Real xi) const { return xi < uStar_ ? gL_ : gR_; }

    const GasState& left() const { return left_; }
    const GasState& right() const { return right_; }
    Real gammaLeft() const { return gL_; }
    Real gammaRight() const { return gR_; }

private:
    GasState left_, right_;
    Real gL_, gR_, cL_, cR_;
    Real pStar_ = 0, uStar_ = 0, rhoStarL_ = 0, rhoStarR_ = 0;
    int iterations_ = 0;

    /// f_K(p) and its derivative for one side (Toro eqs. 4.6, 4.7, 4.37).
    static void pressureFunction(Real p, const GasState& s, Real gamma, Real c, Real& f, Real& df);
    Real startingGuess() const;
    ExactState state(Real rho, Real u, Real p, Real gamma) const;
};

}  // namespace era
