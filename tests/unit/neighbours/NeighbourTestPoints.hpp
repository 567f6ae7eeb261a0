// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Point sets and helpers shared by the neighbours unit tests.
#include "neighbours/NeighbourList.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <type_traits>
#include <vector>

namespace eraTest {

using era::Index;
using era::Real;

template <int D>
using Points = std::vector<typename era::Dim<D>::Vector>;

/// n points uniform in the box [lo, lo + side)^D.
template <int D>
inline Points<D> uniformPoints(Index n, std::mt19937_64& rng, Real side = 1, Real lo = 0) {
    std::uniform_real_distribution<Real> u(lo, lo + side);
    Points<D> x(n);
    for (auto& p : x)
        for (int d = 0; d < D; ++d) p[d] = u(rng);
    return x;
}

/// Volume of the D-ball of radius r.
template <int D>
inline Real ballVolume(Real r) {
    if constexpr (D == 1) return 2 * r;
    if constexpr (D == 2) return std::numbers::pi * r * r;
    return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

/// Cut-off radius holding `neighbours` points on average at number density `density`.
template <int D>
inline Real cutoffFor(Real neighbours, Real density) {
    const Real unit = ballVolume<D>(1);
    return std::pow(neighbours / (density * unit), 1.0 / D);
}

/// The list of particle i as a vector.
template <int D>
inline std::vector<Index> listOf(const era::NeighbourList<D>& list, Index i) {
    const auto& off = list.offsets();
    return {list.neighbours().begin() + off[i], list.neighbours().begin() + off[i + 1]};
}

template <class T>
struct DimOf;
template <int D>
struct DimOf<std::integral_constant<int, D>> {
    static constexpr int value = D;
};

}  // namespace eraTest
