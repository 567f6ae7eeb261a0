// SPDX-License-Identifier: GPL-3.0-or-later
// ExactNumerics: Brent root finder and adaptive Gauss-Kronrod quadrature used by SedovExact.

#include "core/Error.hpp"
#include "postProcessing/ExactNumerics.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace era;

TEST(SedovNumerics, BrentFindsRootsToTolerance) {
    EXPECT_NEAR(exactBrentRoot([](Real x) { return x * x - 2; }, 0, 2, 1e-15), std::sqrt(2.0), 4e-16);
    EXPECT_NEAR(exactBrentRoot([](Real x) { return std::cos(x) - x; }, 0, 1, 1e-15), 0.7390851332151607, 4e-16);
    // A steep function with the root close to one end.
    EXPECT_NEAR(exactBrentRoot([](Real x) { return std::exp(50 * x) - 1e-10; }, -1, 1, 1e-15), std::log(1e-10) / 50,
                1e-14);
    EXPECT_EQ(exactBrentRoot([](Real x) { return x; }, 0, 1, 1e-15), 0.0);
    EXPECT_THROW(exactBrentRoot([](Real x) { return x * x + 1; }, -1, 1, 1e-15), Error);
}

TEST(SedovNumerics, GaussKronrodIntegratesSmoothAndDecayingFunctions) {
    int n = 0;
    // 15-point Kronrod is exact for polynomials of degree <= 22.
    const Real poly = exactIntegrate([&](Real x) { ++n; return std::pow(x, 22); }, 0, 1, 1e-14);
    EXPECT_NEAR(poly, 1.0 / 23, 1e-15);
    EXPECT_NEAR(exactIntegrate([](Real x) { return std::exp(0.3 * x); }, -150, 0, 1e-12), (1 - std::exp(-45.0)) / 0.3,
                1e-12);
    EXPECT_NEAR(exactIntegrate([](Real x) { return std::sqrt(x); }, 0, 1, 1e-12), 2.0 / 3, 1e-11);
    EXPECT_EQ(exactIntegrate([](Real x) { return x; }, 1, 1, 1e-12), 0.0);
    EXPECT_THROW(exactIntegrate([](Real x) { return 1 / x; }, -1, 1, 1e-12, 0, 50), Error);
}
