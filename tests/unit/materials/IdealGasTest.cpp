// SPDX-License-Identifier: GPL-3.0-or-later
#include "materials/EquationOfState.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace era;

TEST(IdealGas, pressureAndSoundSpeedMatchTheDefinitionAndAFiniteDifference) {
    const auto eos = EquationOfState::New(Dictionary::readString("equationOfState idealGas; gamma 1.4;"));
    const Real rho = 0.125, e = 2.0;  // Sod right state: p = 0.1
    EXPECT_NEAR(eos->pressure(rho, e), 0.1, 1e-15);
    // c^2 = (dp/drho)_s = dp/drho + p/rho^2 dp/de
    const Real d = 1e-6;
    const Real dpdrho = (eos->pressure(rho * (1 + d), e) - eos->pressure(rho * (1 - d), e)) / (2 * rho * d);
    const Real dpde = (eos->pressure(rho, e * (1 + d)) - eos->pressure(rho, e * (1 - d))) / (2 * e * d);
    const Real p = eos->pressure(rho, e);
    EXPECT_NEAR(eos->soundSpeed(rho, e), std::sqrt(dpdrho + p / (rho * rho) * dpde), 1e-8);
    EXPECT_NEAR(eos->soundSpeed(rho, e), std::sqrt(1.4 * 0.1 / 0.125), 1e-14);

    std::vector<Real> r{1, 0.125, 2}, en{2.5, 2.0, -1}, pp(3), cc(3);
    eos->compute(0, 3, r.data(), en.data(), pp.data(), cc.data());
    EXPECT_DOUBLE_EQ(pp[0], 1.0);
    EXPECT_DOUBLE_EQ(pp[1], 0.1);
    EXPECT_EQ(pp[2], 0.0);  // negative energy: no tension in a gas
    EXPECT_EQ(cc[2], 0.0);
}

TEST(IdealGas, badGammaAndUnknownModelAreErrors) {
    EXPECT_THROW(EquationOfState::New(Dictionary::readString("equationOfState idealGas; gamma 1;")), Error);
    try {
        EquationOfState::New(Dictionary::readString("equationOfState idealGs; gamma 1.4;"));
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("idealGas"), std::string::npos);
    }
}
