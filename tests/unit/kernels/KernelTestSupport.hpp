// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers shared by the kernel tests: the kernel names, a loop over D = 1, 2, 3, analytic W and
// radial quadrature.
#include "kernels/Kernel.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

namespace era::test {

inline const std::vector<std::string>& kernelNames() {
    static const std::vector<std::string> names{"cubicSpline", "quinticSpline", "wendlandC2", "wendlandC4"};
    return names;
}

/// body(std::integral_constant<int, D>{}) for D = 1, 2, 3.
template <class Body>
void forEachDim(Body&& body) {
    body(std::integral_constant<int, 1>{});
    body(std::integral_constant<int, 2>{});
    body(std::integral_constant<int, 3>{});
}

/// Surface of the unit sphere in D dimensions: 2, 2 pi, 4 pi.
inline Real unitSphereSurface(int dim) {
    return dim == 1 ? 2 : dim == 2 ? 2 * std::numbers::pi : 4 * std::numbers::pi;
}

/// The analytic W and dW/dr.
inline Real analyticW(const KernelFunction& f, int dim, Real r, Real h) {
    return f.normalisation(dim) / std::pow(h, dim) * f.shape(r / h, dim);
}
inline Real analyticDWdr(const KernelFunction& f, int dim, Real r, Real h) {
    return f.normalisation(dim) / std::pow(h, dim + 1) * f.shapeDerivative(r / h, dim);
}

/// Composite Simpson rule for int_a^b g(x) dx on n (even) panels.
template <class G>
Real simpson(G&& g, Real a, Real b, int n) {
    const Real dx = (b - a) / n;
    Real sum = g(a) + g(b);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * g(a + i * dx);
    return sum * dx / 3;
}

}  // namespace era::test
