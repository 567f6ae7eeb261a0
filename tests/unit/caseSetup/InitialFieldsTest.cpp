// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/ParticleGenerator.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace era;

TEST(InitialFields, radialVelocityPointsAwayFromTheCentreWithTheGivenSpeed) {
    const auto dict = Dictionary::readString(
        "dimension 2; dx 0.1; bodies { gas { material gas; rho 1; "
        "geometry { type sphere; centre (0 0 0); radius 1; } "
        "radialVelocity { centre (0 0 0); speed -1 [m/s]; } } }");
    const auto store = generateParticles<2>(dict);
    const auto& x = store.vector("x");
    const auto& v = store.vector("v");
    ASSERT_GT(store.size(), 300);
    for (Index i = 0; i < store.size(); ++i) {
        EXPECT_NEAR(v[i].norm(), 1.0, 1e-14);
        EXPECT_NEAR(v[i].dot(x[i]) / x[i].norm(), -1.0, 1e-14);  // inward, radial
    }
}

TEST(InitialFields, totalEnergyIsSharedByMass) {
    const auto dict = Dictionary::readString(
        "dimension 2; dx 0.01; bodies { hot { material gas; rho 2; totalEnergy 0.5 [J]; "
        "geometry { type box; min (0 0 0); max (0.1 0.1 0); } } }");
    const auto store = generateParticles<2>(dict);
    Real energy = 0;
    for (Index i = 0; i < store.size(); ++i) energy += store.scalar("m")[i] * store.scalar("e")[i];
    EXPECT_NEAR(energy, 0.5, 1e-14);
    const auto both = Dictionary::readString(
        "dimension 2; dx 0.01; bodies { hot { material gas; rho 2; e 1; totalEnergy 0.5; "
        "geometry { type box; min (0 0 0); max (0.1 0.1 0); } } }");
    EXPECT_THROW(generateParticles<2>(both), Error);
}
