// SPDX-License-Identifier: GPL-3.0-or-later
// JWL detonation products and the Chapman-Jouguet state (reference-data.md section 3): every
// shipped explosive's D and P_CJ recomputed from its constants, its CJ particle velocity and
// density against the derived values of reference-data.md, the sonic condition c = D - u at the
// CJ point (a check of the sound speed), the gamma-law Mader set (section 1.5), the isentropic
// sound speed, and bad input.

#include "materials/ChapmanJouguet.hpp"
#include "EquationOfStateTestSupport.hpp"
#include "materials/EquationOfState.hpp"
#include "materials/MaterialLibrary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <vector>

using namespace era;
using era::testing::isentropicSoundSpeed;

namespace {

struct ShippedExplosives : ::testing::Test {
    void SetUp() override { setenv("ERA_DIR", ERA_SOURCE_DIR, 1); }
};
}  // namespace

// reference-data.md section 3: "Derived CJ states (VERIFIED-CALC)", u_CJ and rho_CJ, 4 digits.
TEST_F(ShippedExplosives, everyShippedExplosiveReproducesItsChapmanJouguetState) {
    const std::map<std::string, std::pair<Real, Real>> derived = {
        {"compositionB", {2153, 2351}}, {"tnt", {1859, 2228}}, {"petn", {2281, 2441}},
        {"c4", {2135, 2165}},           {"pbx9404", {2285, 2485}}};
    int explosives = 0;
    for (const auto& name : libraryMaterials()) {
        Dictionary materials = Dictionary::readString("m { material " + name + "; }", "constant/materialProperties");
        resolveMaterialLibrary(materials);
        const Dictionary& m = materials.subDict("m");
        if (m.get<std::string>("equationOfState") != "jwl") continue;
        ++explosives;
        const auto eos = EquationOfState::New(m);
        const Real rho0 = m.getScalar("rho0", Dimensions::density());
        const Real q = m.getScalar("E0", Dimensions::pressure()) / rho0;
        const ChapmanJouguetState cj = chapmanJouguet(*eos, rho0, q);
        const Real D = m.getScalar("detonationVelocity", Dimensions::velocity());
        const Real P = m.getScalar("cjPressure", Dimensions::pressure());
        // the tabulated D and P_CJ have 3-4 digits; the CJ state differs from them by 0.026 % at
        // most (PETN: P_CJ 33.509 GPa against 33.5; reference-data.md: 33.51)
        EXPECT_NEAR(cj.D / D, 1, 3e-4) << name << ": D " << cj.D;
        EXPECT_NEAR(cj.p / P, 1, 3e-4) << name << ": P_CJ " << cj.p;
        ASSERT_EQ(derived.count(name), 1u) << name << " has no derived CJ state in this test";
        EXPECT_NEAR(cj.u, derived.at(name).first, 0.5) << name;
        EXPECT_NEAR(cj.rho, derived.at(name).second, 0.5) << name;
        // at the CJ point the flow is sonic: the equation of state's c there is D - u
        EXPECT_NEAR(eos->soundSpeed(cj.rho, cj.e) / cj.c, 1, 1e-5) << name;
    }
    EXPECT_EQ(explosives, 5);
}

// reference-data.md 1.5, the Mader problem: gamma = 3, rho0 = 1.875 g/cc, D = 0.8 cm/us:
// q = D^2/(2 (gamma^2 - 1)) = 4e6 J/kg, P_CJ = rho0 D^2/(gamma + 1) = 30 GPa, rho_CJ = 2.5 g/cc,
// u_CJ = D/4, c_CJ = 3D/4.
TEST(ChapmanJouguet, gammaLawMaderSet) {
    const auto eos = EquationOfState::New(Dictionary::readString("equationOfState idealGas; gamma 3;"));
    const ChapmanJouguetState cj = chapmanJouguet(*eos, 1875, 4e6);
    EXPECT_NEAR(cj.D, 8000, 1e-6 * 8000);
    EXPECT_NEAR(cj.p, 30e9, 1e-6 * 30e9);
    EXPECT_NEAR(cj.rho, 2500, 1e-6 * 2500);
    EXPECT_NEAR(cj.u, 2000, 1e-5 * 2000);
    EXPECT_NEAR(cj.c, 6000, 1e-5 * 6000);
    EXPECT_NEAR(eos->soundSpeed(cj.rho, cj.e), 6000, 1e-5 * 6000);
}

// p = f(V) + omega rho e at a few states; c is the isentropic derivative, in compression, at
// rho0 and expanded.
TEST_F(ShippedExplosives, jwlPressureAndSoundSpeed) {
    Dictionary materials = Dictionary::readString("m { material compositionB; }", "constant/materialProperties");
    resolveMaterialLibrary(materials);
    const auto eos = EquationOfState::New(materials.subDict("m"));
    const Real rho0 = 1717, A = 524.2e9, B = 7.678e9, R1 = 4.2, R2 = 1.1, w = 0.34;
    for (const Real V : {0.7, 1.0, 2.0, 7.0}) {
        for (const Real e : {1e6, 4.95e6}) {
            const Real rho = rho0 / V;
            const Real p = A * (1 - w / (R1 * V)) * std::exp(-R1 * V) + B * (1 - w / (R2 * V)) * std::exp(-R2 * V) +
                           w * rho * e;
            EXPECT_NEAR(eos->pressure(rho, e) / p, 1, 1e-14) << V;
            EXPECT_NEAR(eos->soundSpeed(rho, e) / isentropicSoundSpeed(*eos, rho, e), 1, 1e-6) << V << " " << e;
        }
    }
}

TEST(JonesWilkinsLee, badInputNamesTheEntry) {
    const std::string good = "equationOfState jwl; rho0 1717; R1 4.2; R2 1.1; omega 0.34; E0 8.5e9; B 7.678e9;";
    EXPECT_NO_THROW(EquationOfState::New(Dictionary::readString(good + " A 524.2e9;")));
    for (const std::string& bad : std::vector<std::string>{good + " A -1;", good,
                                                          "equationOfState jwl; rho0 1717; A 5e11; B 7e9; R1 4.2; R2 1.1; omega 0;"}) {
        EXPECT_THROW(EquationOfState::New(Dictionary::readString(bad)), Error) << bad;
    }
    // an unreacted explosive's set: negative B, no E0
    EXPECT_NO_THROW(EquationOfState::New(
        Dictionary::readString("equationOfState jwl; rho0 1717; A 7.8e13; B -5.031e9; R1 11.3; R2 1.13; omega 0.89;")));
    try {
        EquationOfState::New(Dictionary::readString(good + " A -1;"));
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'A' must be > 0"), std::string::npos) << e.what();
    }
}
