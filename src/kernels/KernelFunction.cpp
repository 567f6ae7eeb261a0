// SPDX-License-Identifier: GPL-3.0-or-later
#include "KernelFunction.hpp"

#include <cmath>
#include <numbers>
#include <utility>

namespace era {

namespace {

/// Nodes and weights of n-point Gauss-Legendre quadrature on [-1, 1] (Newton on P_n).
std::vector<std::pair<Real, Real>> gaussLegendre(int n) {
    std::vector<std::pair<Real, Real>> rule(n);
    for (int i = 0; i < n; ++i) {
        Real x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        Real dp = 1;
        for (int iter = 0; iter < 100; ++iter) {
            Real p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const Real p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1);
            const Real dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-16) break;
        }
        rule[i] = {x, 2 / ((1 - x * x) * dp * dp)};
    }
    return rule;
}

}  // namespace

std::unique_ptr<KernelFunction> KernelFunction::New(const std::string& name, const SourceLocation& where) {
    return Registry::create(name, where);
}

void KernelFunction::checkDimension(int dim) const {
    if (dim < 1 || dim > 3)
        throw Error(str() << "Kernel '" << name() << "' has no normalisation for dimension " << dim
                          << "\nValid dimensions are 3(1 2 3)");
}

std::array<Real, 3> KernelFunction::normalisationsFromShape() const {
    static const auto rule = gaussLegendre(10);
    std::vector<Real> edges{0};
    for (Real k : knots()) edges.push_back(k);
    edges.push_back(support());

    std::array<Real, 3> sigma{};
    for (int dim = 1; dim <= 3; ++dim) {
        Real integral = 0;
        for (std::size_t p = 0; p + 1 < edges.size(); ++p) {
            const Real a = edges[p], b = edges[p + 1];
            const Real mid = (a + b) / 2, half = (b - a) / 2;
            for (const auto& [x, w] : rule) {
                const Real q = mid + half * x;
                integral += half * w * std::pow(q, dim - 1) * shape(q, dim);
            }
        }
        const Real surface = dim == 1 ? 2 : dim == 2 ? 2 * std::numbers::pi : 4 * std::numbers::pi;
        sigma[dim - 1] = 1 / (surface * integral);
    }
    return sigma;
}

}  // namespace era
