// SPDX-License-Identifier: GPL-3.0-or-later
// The material library: `material NAME;` pulls etc/materials/NAME under the case's own entries,
// which override (sub-dictionaries entry by entry); an unknown name lists the library; every
// shipped material builds its equation of state, and every metal its strength model.

#include "materials/EquationOfState.hpp"
#include "materials/FailureModel.hpp"
#include "materials/MaterialLibrary.hpp"
#include "materials/StrengthModel.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace era;

namespace {
struct ShippedEtc : ::testing::Test {
    void SetUp() override { setenv("ERA_DIR", ERA_SOURCE_DIR, 1); }
};
}  // namespace

TEST_F(ShippedEtc, caseEntriesOverrideTheLibrary) {
    Dictionary materials = Dictionary::readString(
        "liner { material copperOFHC; c0 3950 [m/s]; johnsonCook { A 95 [MPa]; } }  air { equationOfState idealGas; gamma 1.4; }",
        "constant/materialProperties");
    resolveMaterialLibrary(materials);
    const Dictionary& liner = materials.subDict("liner");
    EXPECT_EQ(liner.get<std::string>("equationOfState"), "mieGruneisen");
    EXPECT_DOUBLE_EQ(liner.getScalar("c0", Dimensions::velocity()), 3950);
    EXPECT_DOUBLE_EQ(liner.getScalar("rho0", Dimensions::density()), 8930);
    EXPECT_DOUBLE_EQ(liner.subDict("johnsonCook").getScalar("A", Dimensions::pressure()), 95e6);
    EXPECT_DOUBLE_EQ(liner.subDict("johnsonCook").getScalar("B", Dimensions::pressure()), 292e6);
    // the library's location is kept for its values, the case's for the overrides
    EXPECT_NE(liner.where("rho0").file.find("copperOFHC"), std::string::npos);
    EXPECT_EQ(liner.where("c0").file.find("copperOFHC"), std::string::npos);
    EXPECT_EQ(materials.subDict("air").get<std::string>("equationOfState"), "idealGas");
}

TEST_F(ShippedEtc, unknownNameListsTheLibrary) {
    Dictionary materials = Dictionary::readString("plate { material steelX; }", "constant/materialProperties");
    try {
        resolveMaterialLibrary(materials);
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("steelX"), std::string::npos);
        EXPECT_NE(what.find("steel4340"), std::string::npos);
        EXPECT_NE(what.find("copperOFHC"), std::string::npos);
    }
}

TEST_F(ShippedEtc, everyShippedMaterialBuildsItsModels) {
    const auto names = libraryMaterials();
    ASSERT_GE(names.size(), 4u);
    for (const auto& name : names) {
        Dictionary materials = Dictionary::readString("m { material " + name + "; }", "constant/materialProperties");
        resolveMaterialLibrary(materials);
        const Dictionary& m = materials.subDict("m");
        const auto eos = EquationOfState::New(m);
        if (eos->type() == "jwl") continue;  // explosives: JonesWilkinsLeeTest.cpp
        const Real rho0 = m.getScalar("rho0", Dimensions::density());
        EXPECT_NEAR(eos->pressure(rho0, 0), 0, 1e-6) << name;
        EXPECT_GT(eos->soundSpeed(rho0, 0), 3000) << name;
        const auto strength = StrengthModel::New(m);
        EXPECT_TRUE(strength->hasStrength()) << name;
        EXPECT_GT(strength->shearModulus(), 40e9) << name;
        EXPECT_GT(strength->yieldStress(0, 1, 0, rho0, 0), 50e6) << name;
        EXPECT_NO_THROW(FailureModel::New(m)) << name;
    }
}

// The annotated dictionary of etc/caseDicts reads and builds every model it shows.
TEST_F(ShippedEtc, annotatedMaterialPropertiesBuild) {
    Dictionary materials =
        Dictionary::readFile(std::string(ERA_SOURCE_DIR) + "/etc/caseDicts/annotated/materialProperties");
    resolveMaterialLibrary(materials);
    const Dictionary& m = materials.subDict("exampleSolid");
    EXPECT_EQ(EquationOfState::New(m)->type(), "mieGruneisen");
    EXPECT_EQ(StrengthModel::New(m)->type(), "johnsonCook");
    EXPECT_EQ(FailureModel::New(m)->type(), "johnsonCook");
}

// The library's copper carries both strength sets; a case selects Steinberg-Guinan by one word.
TEST_F(ShippedEtc, copperSelectsSteinbergGuinanByOneWord) {
    Dictionary materials = Dictionary::readString("liner { material copperOFHC; strength steinbergGuinan; }");
    resolveMaterialLibrary(materials);
    const auto sg = StrengthModel::New(materials.subDict("liner"));
    EXPECT_EQ(sg->type(), "steinbergGuinan");
    EXPECT_NEAR(sg->yieldStress(0, 1, 0, 8930, 0), 0.12e9, 1e-3);
}
