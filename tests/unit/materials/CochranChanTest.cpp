// SPDX-License-Identifier: GPL-3.0-or-later
// Cochran-Chan (the copper of reference-data.md 1.7): the pressure at a few states from the
// formula, the reference curve is an isentrope (p = p_ref where e = e_ref, and de_ref = -p_ref dv),
// the sound speed is the isentropic derivative, and bad input names the entry.

#include "EquationOfStateTestSupport.hpp"
#include "materials/EquationOfState.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace era;
using era::testing::isentropicSoundSpeed;

namespace {
const char* const copper = "equationOfState cochranChan; rho0 8900 [kg/m^3]; A 1.45667e11 [Pa]; B 1.4775e11 [Pa];"
                           "epsilon1 2.994; epsilon2 1.994; Gamma0 2;";
constexpr Real rho0 = 8900, A = 1.45667e11, B = 1.4775e11, e1 = 2.994, e2 = 1.994, G = 2;

Real eRef(Real V) {
    return -A / ((1 - e1) * rho0) * (std::pow(V, 1 - e1) - 1) + B / ((1 - e2) * rho0) * (std::pow(V, 1 - e2) - 1);
}

}  // namespace

TEST(CochranChan, pressureReferenceIsentropeAndSoundSpeed) {
    const auto eos = EquationOfState::New(Dictionary::readString(copper));
    for (const Real V : {0.7, 0.85, 1.0, 1.1}) {
        const Real rho = rho0 / V, pRef = A * std::pow(V, -e1) - B * std::pow(V, -e2);
        for (const Real e : {0.0, 1.2e5, 2e6}) {
            EXPECT_NEAR(eos->pressure(rho, e), pRef + G * rho * (e - eRef(V)), 1e-6 * std::abs(pRef) + 1) << V << " " << e;
            EXPECT_NEAR(eos->soundSpeed(rho, e) / isentropicSoundSpeed(*eos, rho, e), 1, 1e-6) << V << " " << e;
        }
        EXPECT_NEAR(eos->pressure(rho, eRef(V)), pRef, 1e-9 * std::abs(pRef) + 1e-3) << "on the reference curve";
        const Real dV = 1e-6;  // de_ref/dv = -p_ref, v = V / rho0
        EXPECT_NEAR((eRef(V + dV) - eRef(V - dV)) / (2 * dV / rho0), -pRef, 1e-6 * std::abs(A)) << V;
    }
    EXPECT_NEAR(eos->pressure(rho0, 0), A - B, 1e-3) << "p(rho0, 0) = A - B";
}

TEST(CochranChan, badInputNamesTheEntry) {
    const std::string base = "equationOfState cochranChan; rho0 8900; A 1.4e11; B 1.4e11; Gamma0 2; ";
    EXPECT_NO_THROW(EquationOfState::New(Dictionary::readString(base + "epsilon1 3; epsilon2 2;")));
    for (const std::string& bad : {base + "epsilon1 1; epsilon2 2;", base + "epsilon1 -3; epsilon2 2;", base + "epsilon1 3;"})
        EXPECT_THROW(EquationOfState::New(Dictionary::readString(bad)), Error) << bad;
    try {
        EquationOfState::New(Dictionary::readString(base + "epsilon1 1; epsilon2 2;"));
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("epsilon1"), std::string::npos) << e.what();
    }
}
