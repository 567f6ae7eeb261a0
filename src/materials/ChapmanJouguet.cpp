// SPDX-License-Identifier: GPL-3.0-or-later
#include "materials/ChapmanJouguet.hpp"

#include <cmath>

namespace era {

namespace {

/// The products' Hugoniot pressure at relative volume V: the root of
/// p - P(rho, q + p (1 - V) / (2 rho0)) by secant steps (one for an equation of state linear in e).
Real hugoniotPressure(const EquationOfState& eos, Real rho0, Real q, Real V) {
    const Real rho = rho0 / V, work = (1 - V) / (2 * rho0);
    auto residual = [&](Real p) { return p - eos.pressure(rho, q + p * work); };
    Real p0 = eos.pressure(rho, q), p1 = 1.01 * p0 + 1;
    Real r0 = residual(p0), r1 = residual(p1);
    for (int k = 0; k < 60 && r1 != 0 && r1 != r0; ++k) {
        const Real p2 = p1 - r1 * (p1 - p0) / (r1 - r0);
        p0 = p1, r0 = r1;
        p1 = p2, r1 = residual(p1);
        if (std::abs(p1 - p0) <= 1e-15 * std::abs(p1)) break;
    }
    return p1;
}

}  // namespace

ChapmanJouguetState chapmanJouguet(const EquationOfState& products, Real rho0, Real q) {
    auto D2 = [&](Real V) { return hugoniotPressure(products, rho0, q, V) / (rho0 * (1 - V)); };
    // golden-section search for the least D^2 over 0.3 < V < 0.99 (the CJ volume of condensed
    // explosives is 0.7-0.8; gamma-law: gamma/(gamma + 1))
    const Real g = (std::sqrt(5.0) - 1) / 2;
    Real a = 0.3, b = 0.99;
    Real x1 = b - g * (b - a), x2 = a + g * (b - a);
    Real f1 = D2(x1), f2 = D2(x2);
    while (b - a > 1e-12) {
        if (f1 < f2) {
            b = x2, x2 = x1, f2 = f1;
            x1 = b - g * (b - a), f1 = D2(x1);
        } else {
            a = x1, x1 = x2, f1 = f2;
            x2 = a + g * (b - a), f2 = D2(x2);
        }
    }
    const Real V = (a + b) / 2;
    ChapmanJouguetState cj;
    cj.p = hugoniotPressure(products, rho0, q, V);
    cj.D = std::sqrt(cj.p / (rho0 * (1 - V)));
    cj.rho = rho0 / V;
    cj.u = cj.D * (1 - V);
    cj.c = cj.D - cj.u;
    cj.e = q + cj.p * (1 - V) / (2 * rho0);
    return cj;
}

}  // namespace era
