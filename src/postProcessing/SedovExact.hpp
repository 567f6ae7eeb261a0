// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The Sedov-Taylor-von Neumann point blast in a cold uniform ideal gas (rho0, p0 = 0,
///   w = 0 density exponent) for planar, cylindrical and spherical symmetry (j = 1, 2, 3), in the
///   closed parametric form of Kamm & Timmes (LA-UR-07-2849, eqs. 29-47; ExactPack's
///   sedov_funcs_standard):
///
///       R(t) = (E t^2 / (alpha rho0))^(1/(j+2)),   r = lambda R,
///       u = u2 f(lambda),  rho = rho2 g(lambda),  p = p2 h(lambda),
///       u2 = 2 Rdot/(gamma+1),  rho2 = rho0 (gamma+1)/(gamma-1),  p2 = 2 rho0 Rdot^2/(gamma+1),
///       Rdot = 2 R/((j+2) t)   (strong-shock Rankine-Hugoniot at the front).
///
///   lambda, f, g, h are products of powers of x1..x4, linear functions of the similarity
///   variable V in [V0, V2] = [2/((j+2) gamma), 4/((j+2)(gamma+1))]. Near the centre V -> V0 and
///   x2 = b (c V - 1) -> 0 faster than any double can resolve (lambda ~ x2^0.1), so the solution is
///   parametrised here by q = ln x2 in (-inf, 0] instead of V: no cancellation at any radius, and
///   lambda(q) is inverted by Brent's method on ln lambda. The energy integral
///
///       E = alpha rho0 R^(j+2)/t^2,
///       alpha = S_j 8/((j+2)^2 (gamma^2-1)) Int_0^1 (g f^2 + h) lambda^(j-1) dlambda,
///
///   with S_j = 1, 2 pi, 4 pi (ExactPack/Kamm convention: planar energy is per unit area of ONE
///   half-space x > 0; a full symmetric slab holds 2E), is integrated over q by adaptive
///   Gauss-Kronrod quadrature to an estimated relative 1e-12 (the Kronrod-Gauss difference,
///   which overestimates the error of the 15-point rule; the integrand decays exponentially in q).
///
///   Supported range (documented restriction): any gamma > 1 for j = 1, 2 and 1 < gamma < 7 for
///   j = 3. For j = 3 and gamma >= 7 the solution has a vacuum core (Kamm & Timmes' "vacuum" and
///   "singular" cases), which is rejected with an Error. gamma = 2 is the special singular case
///   omega3 = j(2 - gamma) = 0 of Kamm & Timmes (their eqs. 23-25, exponential form); it is used
///   when |gamma - 2| < 1e-8. Just beside gamma = 2 the general exponents grow like 1/(2 - gamma)
///   and the relative accuracy falls to about 1e-16/|2 - gamma| (1e-10 at gamma = 2 +- 1e-6).
///
///   Verification (tests/unit/postProcessing/testSedovExact.cpp): alpha against reference-data.md
///   1.2 in all geometries for gamma 1.4 and 5/3; f, g, h against Kamm & Timmes tables 1-3; the
///   residuals of the mass, momentum and entropy equations by finite differences (< 1e-7 of the
///   terms); swept-mass conservation to 1e-9. Kamm & Timmes' table 4 planar value J2 = 0.175834
///   (alpha 0.538548) is not reproduced: this solution gives J2 = 0.175912, alpha = 0.538743, as
///   does ExactPack's double-precision solver (reference-data.md: 0.5387); J1 and the cylindrical
///   and spherical values agree with the table.
///
///   At the centre rho -> 0 and p -> p2 h(0) > 0, so e = p/((gamma-1) rho) grows without bound;
///   at r = 0 exactly rho = 0, u = 0 and e = +inf. Outside the shock the gas is at rest at rho0,
///   p = e = 0. At t <= 0 the state is rho0 at rest everywhere (R = 0).
///
/// Usage
///   SedovExact blast(3, 1.4);                 // spherical, gamma 1.4
///   Real a = blast.alpha();                   // 0.85107
///   Real R = blast.shockRadius(E, rho0, t);
///   ExactState s = blast.state(r, t, E, rho0);
///
/// References
///   J. R. Kamm, F. X. Timmes, On efficient generation of numerically robust Sedov solutions,
///   LA-UR-07-2849 (2007). L. I. Sedov, Similarity and Dimensional Methods in Mechanics (1959).
///   Checked against Kamm & Timmes tables 1-4 (ExactPack exactpack/tests/test_sedov.py) and
///   reference-data.md section 1.2.

#include "postProcessing/ExactState.hpp"

namespace era {

class SedovExact {
public:
    /// The similarity functions at one lambda = r/R: f = u/u2, g = rho/rho2, h = p/p2, and V.
    struct Similarity {
        Real lambda = 0, V = 0, f = 0, g = 0, h = 0;
    };

    /// geometry j = 1 (planar), 2 (cylindrical), 3 (spherical); Error outside the supported range.
    SedovExact(int geometry, Real gamma);

    int geometry() const { return j_; }
    Real gamma() const { return gamma_; }
    /// E = alpha rho0 R^(j+2) / t^2.
    Real alpha() const { return alpha_; }
    /// xi0 = alpha^(-1/(j+2)): R = xi0 (E t^2/rho0)^(1/(j+2)).
    Real xi0() const;

    Real shockRadius(Real energy, Real rho0, Real t) const;
    Real shockSpeed(Real energy, Real rho0, Real t) const;  ///< dR/dt = 2R/((j+2) t)
    Real postShockDensity(Real rho0) const { return rho0 * (gamma_ + 1) / (gamma_ - 1); }

    /// f, g, h at lambda in [0, 1] (Error outside).
    Similarity similarity(Real lambda) const;
    /// The state at radius r >= 0 and time t.
    ExactState state(Real r, Real t, Real energy, Real rho0) const;
    Real rho(Real r, Real t, Real energy, Real rho0) const { return state(r, t, energy, rho0).rho; }
    Real u(Real r, Real t, Real energy, Real rho0) const { return state(r, t, energy, rho0).u; }
    Real p(Real r, Real t, Real energy, Real rho0) const { return state(r, t, energy, rho0).p; }

    /// The two energy integrals of Kamm & Timmes (their J1 = eval1, J2 = eval2; eqs. 56-57):
    /// alpha = J1/2 + J2/(gamma-1) (planar), (j-1) pi (J1 + 2 J2/(gamma-1)) otherwise.
    Real energyIntegral1() const { return J1_; }
    Real energyIntegral2() const { return J2_; }

private:
    int j_;
    Real gamma_;
    bool special_ = false;  ///< gamma == 2: Kamm & Timmes' omega3 singular form
    // Kamm & Timmes eqs. 33-37 and 42-47 (w = 0).
    Real a_, b_, c_, d_, e_, a0_, a1_, a2_, a3_, a4_, a5_;
    Real alpha_ = 0, J1_ = 0, J2_ = 0;
    Real lnLambdaCentre_ = 0;  ///< ln lambda + a2 q as q -> -inf (the centre asymptote)

    struct Logs {
        Real lnLambda, dlnLambda, V, lnF, lnG, lnH;
    };
    Logs evaluate(Real q) const;  ///< everything at q = ln x2
    Real solveQ(Real lnLambda) const;
};

}  // namespace era
