// SPDX-License-Identifier: GPL-3.0-or-later
// Mie-Gruneisen with a linear Us-up Hugoniot: the Hugoniot states of reference-data.md 2.2
// (copper OFHC, Steinberg 1996), the isentropic sound speed, tension, and bad input.

#include "EquationOfStateTestSupport.hpp"
#include "materials/EquationOfState.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace era;
using era::testing::isentropicSoundSpeed;

namespace {
const char* const copper = "equationOfState mieGruneisen; rho0 8930 [kg/m^3]; c0 3940 [m/s]; s 1.489; Gamma0 2.02;";
constexpr Real rho0 = 8930, c0 = 3940, s = 1.489;

std::unique_ptr<EquationOfState> copperEos() { return EquationOfState::New(Dictionary::readString(copper)); }

}  // namespace

// On the Hugoniot of the unshocked state: a shock driven at particle velocity up moves at
// Us = c0 + s up and leaves rho = rho0 Us/(Us - up), p = rho0 Us up, e = up^2/2.
TEST(MieGruneisen, reproducesTheLinearUsUpHugoniot) {
    const auto eos = copperEos();
    for (Real up : {50.0, 500.0, 1000.0, 2000.0}) {
        const Real us = c0 + s * up;
        const Real rho = rho0 * us / (us - up);
        const Real p = rho0 * us * up;  // 500 m/s: 20.9 GPa
        EXPECT_NEAR(eos->pressure(rho, 0.5 * up * up) / p, 1.0, 1e-12) << "up = " << up;
    }
}

TEST(MieGruneisen, referenceStateAndTension) {
    const auto eos = copperEos();
    EXPECT_NEAR(eos->pressure(rho0, 0), 0, 1e-6);
    EXPECT_NEAR(eos->soundSpeed(rho0, 0), c0, 1e-9 * c0);
    // tension: p = rho0 c0^2 mu + Gamma0 rho0 e, continuous with compression at rho0
    const Real rho = 0.99 * rho0, e = 1e4;
    EXPECT_NEAR(eos->pressure(rho, e), rho0 * c0 * c0 * (-0.01) + 2.02 * rho0 * e, 1e-6 * rho0 * c0 * c0 * 0.01);
    const Real below = eos->pressure(rho0 * (1 - 1e-9), 0), above = eos->pressure(rho0 * (1 + 1e-9), 0);
    EXPECT_NEAR((above - below) / (2e-9 * rho0), c0 * c0, 1e-4 * c0 * c0);  // the same slope on both sides
}

TEST(MieGruneisen, soundSpeedIsTheIsentropicDerivative) {
    const auto eos = copperEos();
    for (Real ratio : {0.95, 1.05, 1.3, 1.6})
        for (Real e : {0.0, 1e5, 1e6}) {
            const Real rho = ratio * rho0;
            EXPECT_NEAR(eos->soundSpeed(rho, e) / isentropicSoundSpeed(*eos, rho, e), 1.0, 1e-6)
                << "rho/rho0 = " << ratio << ", e = " << e;
        }
}

TEST(MieGruneisen, stateBeyondTheHugoniotDivergenceStaysFinite) {
    const auto eos = copperEos();
    const Real p = eos->pressure(50 * rho0, 0), c = eos->soundSpeed(50 * rho0, 0);
    EXPECT_TRUE(std::isfinite(p) && p > 1e12);
    EXPECT_TRUE(std::isfinite(c) && c > c0);
    // strongly expanded and cold: a positive sound speed all the same
    EXPECT_GT(eos->soundSpeed(0.1 * rho0, 0), 0);
}

TEST(MieGruneisen, badInputNamesTheEntry) {
    for (const char* bad : {"equationOfState mieGruneisen; rho0 8930; c0 3940; s 0; Gamma0 2;",
                            "equationOfState mieGruneisen; rho0 -1; c0 3940; s 1.5; Gamma0 2;",
                            "equationOfState mieGruneisen; rho0 8930; c0 3940; s 1.5; Gamma0 -1;",
                            "equationOfState mieGruneisen; rho0 8930; s 1.5; Gamma0 2;",
                            "equationOfState mieGruneisen; rho0 8930 [m/s]; c0 3940; s 1.5; Gamma0 2;"}) {
        EXPECT_THROW(EquationOfState::New(Dictionary::readString(bad)), Error) << bad;
    }
    try {
        EquationOfState::New(Dictionary::readString("equationOfState mieGruneisen; rho0 8930; c0 3940; s 0; Gamma0 2;"));
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'s' must be > 0"), std::string::npos) << e.what();
    }
}
