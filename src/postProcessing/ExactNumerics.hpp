// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Two numerical tools of the exact solutions: a bracketing root finder (Brent's method:
///   inverse quadratic interpolation safeguarded by bisection) and adaptive Gauss-Kronrod
///   (7-15 point) quadrature. Both are used by SedovExact; they are small, dependency free and
///   tested on their own.
///
/// Usage
///   Real x = exactBrentRoot([](Real x) { return x * x - 2; }, 0, 2, 1e-15);
///   Real I = exactIntegrate([](Real x) { return std::exp(x); }, 0, 1, 1e-13);
///
/// References
///   R. P. Brent, Algorithms for Minimization without Derivatives, Prentice-Hall 1973, ch. 4.
///   R. Piessens et al., QUADPACK, Springer 1983 (qk15 nodes and weights).

#include "core/Types.hpp"

#include <functional>

namespace era {

/// Root of f in [a, b], where f(a) and f(b) have opposite signs (or one is zero); Error
/// otherwise. Stops when the bracket is narrower than 2*(4 eps |x| + xtol).
Real exactBrentRoot(const std::function<Real(Real)>& f, Real a, Real b, Real xtol, int maxIterations = 200);

/// Integral of f over [a, b] by adaptive 7-15 Gauss-Kronrod quadrature: intervals are bisected
/// until the Kronrod-Gauss difference summed over all intervals is below
/// max(absTol, relTol |I|). Error if that is not reached in maxIntervals intervals, or if the
/// integrand is not finite at a node.
Real exactIntegrate(const std::function<Real(Real)>& f, Real a, Real b, Real relTol, Real absTol = 0,
                    int maxIntervals = 2000);

}  // namespace era
