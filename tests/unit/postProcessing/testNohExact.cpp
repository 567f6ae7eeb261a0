// SPDX-License-Identifier: GPL-3.0-or-later
// NohExact: reference-data.md 1.3 values (ExactPack test_noh.py), Rankine-Hugoniot across the
// shock and mass conservation of the inflow.

#include "core/Error.hpp"
#include "postProcessing/NohExact.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace era;

TEST(NohExact, ReferenceValuesForGammaFiveThirds) {
    const double g = 5.0 / 3.0;
    const double rho2[] = {4, 16, 64}, p2[] = {4.0 / 3, 16.0 / 3, 64.0 / 3};
    for (int j = 1; j <= 3; ++j) {
        const NohExact n(j, g, 1, 1);
        EXPECT_NEAR(n.shockRadius(0.6), 0.2, 1e-15);  // r_s = t/3
        EXPECT_NEAR(n.postShockDensity(), rho2[j - 1], 1e-12);
        EXPECT_NEAR(n.postShockPressure(), p2[j - 1], 1e-12);
        const ExactState in = n.state(0.1, 0.6);
        EXPECT_NEAR(in.rho, rho2[j - 1], 1e-12);
        EXPECT_NEAR(in.p, p2[j - 1], 1e-12);
        EXPECT_EQ(in.u, 0.0);
        EXPECT_NEAR(in.e, 0.5, 1e-15);
    }
    // Pre-shock density at r = 0.3, t = 0.6: 9 (spherical), 3 (cylindrical), 1 (planar).
    EXPECT_NEAR(NohExact(3, g, 1, 1).state(0.3, 0.6).rho, 9.0, 1e-12);
    EXPECT_NEAR(NohExact(2, g, 1, 1).state(0.3, 0.6).rho, 3.0, 1e-12);
    EXPECT_NEAR(NohExact(1, g, 1, 1).state(0.3, 0.6).rho, 1.0, 1e-15);
    const ExactState out = NohExact(3, g, 1, 1).state(0.3, 0.6);
    EXPECT_EQ(out.u, -1.0);
    EXPECT_EQ(out.p, 0.0);
    EXPECT_EQ(out.e, 0.0);
}

TEST(NohExact, ShockSatisfiesRankineHugoniot) {
    for (int j = 1; j <= 3; ++j)
        for (double g : {1.4, 5.0 / 3.0, 3.0}) {
            const double rho0 = 2.5, u0 = 3, t = 0.8;
            const NohExact n(j, g, rho0, u0);
            const double D = n.shockSpeed(), rs = n.shockRadius(t);
            const ExactState a = n.state(rs * (1 + 1e-12), t), b = n.state(rs * (1 - 1e-12), t);
            EXPECT_NEAR(a.rho, n.densityAheadOfShock(t), 1e-9 * a.rho);
            const double ma = a.rho * (a.u - D), mb = b.rho * (b.u - D);
            EXPECT_NEAR(ma, mb, 1e-9 * std::abs(ma)) << j << " " << g;
            EXPECT_NEAR(ma * (a.u - D) + a.p, mb * (b.u - D) + b.p, 1e-9 * std::abs(ma * a.u)) << j << " " << g;
            const double ha = a.e + a.p / a.rho + 0.5 * (a.u - D) * (a.u - D);
            const double hb = b.e + b.p / b.rho + 0.5 * (b.u - D) * (b.u - D);
            EXPECT_NEAR(ha, hb, 1e-9 * ha) << j << " " << g;
            EXPECT_NEAR(b.p, (g - 1) * b.rho * b.e, 1e-12 * b.p);
        }
}

TEST(NohExact, InflowConservesMass) {
    // rho_t + r^(1-j) (r^(j-1) rho u)_r = 0 outside the shock, with u = -u0.
    for (int j = 1; j <= 3; ++j) {
        const NohExact n(j, 1.4, 1.3, 2);
        const double r = 1.1, t = 0.4, h = 1e-5;
        auto flux = [&](double rr) { return std::pow(rr, j - 1) * n.preShockDensity(rr, t) * -2.0; };
        const double rho_t = (n.preShockDensity(r, t + h) - n.preShockDensity(r, t - h)) / (2 * h);
        const double div = (flux(r + h) - flux(r - h)) / (2 * h) / std::pow(r, j - 1);
        EXPECT_NEAR(rho_t + div, 0, 1e-8) << j;
    }
}

TEST(NohExact, InitialStateAndErrors) {
    const NohExact n(2, 1.4, 1.5, 2);
    EXPECT_EQ(n.shockRadius(0), 0.0);
    EXPECT_EQ(n.state(0.5, 0).rho, 1.5);
    EXPECT_EQ(n.state(0.5, 0).u, -2.0);
    EXPECT_EQ(n.densityAheadOfShock(0), 1.5);
    EXPECT_THROW(NohExact(2, 1.0, 1, 1), Error);
    EXPECT_THROW(NohExact(2, 1.4, 0, 1), Error);
    EXPECT_THROW(NohExact(2, 1.4, 1, 0), Error);
    EXPECT_THROW(NohExact(4, 1.4, 1, 1), Error);
    EXPECT_THROW(n.state(-1, 1), Error);
}
