// SPDX-License-Identifier: GPL-3.0-or-later
// Programmed burn: the lighting time of every particle is the earliest straight-line arrival from
// point, line and plane detonators; the burn fraction ramps over burnWidth smoothing lengths and
// never falls; it scales the pressure of the explosive sets only; bad input names the entry.
// Held initiation: a flat-ended rod of known width and speed touching a block lights it from the
// contact point exactly when v^2 d >= k, and the log holds the v0 and d it estimated.

#include "materials/EquationOfState.hpp"
#include "physics/Package.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

using namespace era;

namespace {

const char* const materialText =
    "explosive { equationOfState idealGas; gamma 3; detonationVelocity 8000 [m/s]; }"
    "inert { equationOfState idealGas; gamma 1.4; }";

/// Two sets on a 2D lattice of 10 x 10 particles each: `charge` (explosive) in [0, 1)^2 and
/// `liner` (inert) beside it; h = 0.13, e = 4e6, p = 1, rho = 1000, m = rho 0.1^2.
struct BurnCase {
    explicit BurnCase(const std::string& burn, const char* materials = materialText)
        : materialDict(Dictionary::readString(materials, "materialProperties")) {
        store.addVectorField("x", Dimensions::length());
        store.addScalarField("h", Dimensions::length());
        store.addScalarField("e", Dimensions::specificEnergy());
        store.addScalarField("p", Dimensions::pressure());
        store.addScalarField("m", Dimensions::mass());
        store.addScalarField("rho", Dimensions::density());
        PackageContext context;
        context.materials = &materialDict;
        package = Package<2>::New("programmedBurn", Dictionary::readString(burn, "sphProperties"), context);
        package->registerFields(store, evolved);
        store.addSet("charge", "explosive", 100);
        store.addSet("liner", "inert", 100);
        for (Index i = 0; i < 200; ++i) {
            store.vector("x")[i] << 0.1 * (i % 10) + 0.05 + (i >= 100 ? 1.0 : 0.0), 0.1 * ((i % 100) / 10) + 0.05;
            store.scalar("h")[i] = 0.13;
            store.scalar("e")[i] = 4e6;
            store.scalar("rho")[i] = 1000;
            store.scalar("m")[i] = 1000 * 0.1 * 0.1;  // the lattice's spacing 0.1
        }
    }
    void burn(double t) {
        std::fill(store.scalar("p").begin(), store.scalar("p").end(), 1.0);
        package->run(Stage::burn, store, t);
    }
    Dictionary materialDict;
    ParticleStore<2> store;
    EvolvedFields evolved;
    std::unique_ptr<Package<2>> package;
};

std::string message(const std::string& burn, const char* materials = materialText, Real e = 4e6) {
    try {
        BurnCase c(burn, materials);
        std::fill(c.store.scalar("e").begin(), c.store.scalar("e").end(), e);
        c.package->initialise(c.store);
    } catch (const Error& error) {
        return error.what();
    }
    return "";
}

}  // namespace

TEST(ProgrammedBurn, lightingTimeIsTheEarliestStraightArrival) {
    BurnCase c("sets (charge); detonators {"
               "  p { type point; position (0 0 0) [m]; time 1e-6 [s]; }"
               "  l { type line; start (0 1 0) [m]; end (0.5 1 0) [m]; time 2e-5 [s]; }"
               "  q { type plane; point (1 0 0) [m]; normal (-2 0 0); time 5e-5 [s]; } }");
    c.package->initialise(c.store);
    const auto& x = c.store.vector("x");
    const auto& lighting = c.store.scalar("lightingTime");
    const Real D = 8000;
    for (Index i = 0; i < 100; ++i) {
        const Real point = 1e-6 + x[i].norm() / D;
        const Real along = std::clamp<Real>(x[i][0], 0, 0.5);
        const Real line = 2e-5 + std::hypot(x[i][0] - along, x[i][1] - 1) / D;
        const Real plane = 5e-5 + std::abs(1 - x[i][0]) / D;
        EXPECT_NEAR(lighting[i], std::min({point, line, plane}), 1e-18) << i;
    }
    for (Index i = 100; i < 200; ++i) EXPECT_EQ(lighting[i], 0) << "the inert set is not lit";
}

TEST(ProgrammedBurn, fractionRampsNeverFallsAndScalesOnlyTheExplosive) {
    BurnCase c("sets (charge); burnWidth 2; detonators { p { type point; position (0 0 0) [m]; } }");
    c.package->initialise(c.store);
    const auto& lighting = c.store.scalar("lightingTime");
    const auto& fraction = c.store.scalar("burnFraction");
    const auto& p = c.store.scalar("p");
    const Real D = 8000, width = 2 * 0.13;
    const Real t = 0.5 / D;
    c.burn(t);
    int partial = 0;
    for (Index i = 0; i < 100; ++i) {
        const Real expected = std::clamp<Real>((t - lighting[i]) * D / width, 0, 1);
        EXPECT_NEAR(fraction[i], expected, 1e-12);
        EXPECT_NEAR(p[i], expected, 1e-12) << "p = F p_products";
        partial += expected > 0 && expected < 1;
    }
    EXPECT_GT(partial, 0);
    for (Index i = 100; i < 200; ++i) EXPECT_EQ(p[i], 1) << "the inert set keeps its pressure";
    const std::vector<Real> before = fraction;
    c.burn(0.1 * t);  // an earlier time (a predictor stage): F never falls
    for (Index i = 0; i < 100; ++i) EXPECT_EQ(fraction[i], before[i]);
    c.burn(10 * t);
    for (Index i = 0; i < 100; ++i) EXPECT_EQ(p[i], 1) << "burnt through";
}

// With an `unreacted` equation of state, p = F p_products + (1 - F) p_unreacted(rho, e - E0/rho0 +
// e_ref), e_ref the zero-pressure energy at rho0: the charge at rest has p = 0 before the front
// (F = 0) and the mixture within the ramp; c is the unreacted one before the burn.
TEST(ProgrammedBurn, unreactedExplosiveHasItsOwnStateBeforeTheBurn) {
    // unreacted: a JWL of the unreacted form (large A, negative B; its cold pressure at rho0 is
    // 0.55 GPa, so e_ref = -6.1e5 J/kg)
    const char* materials =
        "explosive { equationOfState idealGas; gamma 3; detonationVelocity 8000 [m/s]; rho0 1000; E0 4e9;"
        "  unreacted { equationOfState jwl; rho0 1000; A 7.8e13; B -5.031e9; R1 11.3; R2 1.13; omega 0.89; } }"
        "inert { equationOfState idealGas; gamma 1.4; }";
    BurnCase c("sets (charge); burnWidth 2; detonators { p { type point; position (0 0 0) [m]; } }", materials);
    auto& rho = c.store.addScalarField("rho", Dimensions::density());
    auto& cs = c.store.addScalarField("cs", Dimensions::velocity());
    std::fill(rho.begin(), rho.end(), 1100);
    std::fill(cs.begin(), cs.end(), 1.0);
    c.package->initialise(c.store);
    const auto unreacted = EquationOfState::New(Dictionary::readString(
        "equationOfState jwl; rho0 1000; A 7.8e13; B -5.031e9; R1 11.3; R2 1.13; omega 0.89;", "materialProperties"));
    // the zero-pressure energy at rest: p_unreacted(1000, e_ref) = 0
    const Real eRef = -unreacted->pressure(1000, 0) / (unreacted->pressure(1000, 1) - unreacted->pressure(1000, 0));
    const Real shift = eRef - 4e9 / 1000;
    const Real D = 8000, t = 0.5 / D;
    c.burn(t);
    const auto& fraction = c.store.scalar("burnFraction");
    const auto& p = c.store.scalar("p");
    int unlit = 0, partial = 0;
    for (Index i = 0; i < 100; ++i) {
        const Real F = fraction[i], pu = unreacted->pressure(1100, 4e6 + shift);
        EXPECT_NEAR(p[i], F * 1.0 + (1 - F) * pu, 1e-9 * std::abs(pu)) << i;
        if (F == 0) {
            EXPECT_EQ(cs[i], unreacted->soundSpeed(1100, 4e6 + shift));
            ++unlit;
        }
        partial += F > 0 && F < 1;
    }
    EXPECT_GT(unlit, 0);
    EXPECT_GT(partial, 0);
    EXPECT_GT(std::abs(eRef), 1e5) << "the unreacted JWL's cold pressure at rho0 is not 0";
    EXPECT_NEAR(unreacted->pressure(1000, eRef), 0, 1e-6) << "e_ref is the state at rest";
}

// With rho0 and cjPressure (gamma = rho0 D^2 / P_CJ - 1 = 3, V_CJ = 3/4), a particle within one
// burn width ahead of the front burns by its compression, F = (1 - rho0/rho) / (1 - V_CJ); one
// farther ahead does not, however compressed.
TEST(ProgrammedBurn, compressionBurnsNearTheFrontOnly) {
    const char* materials = "explosive { equationOfState idealGas; gamma 3; detonationVelocity 8000 [m/s]; rho0 1875;"
                            " cjPressure 30 [GPa]; } inert { equationOfState idealGas; gamma 1.4; }";
    BurnCase c("sets (charge); burnWidth 2; detonators { q { type plane; point (0 0 0) [m]; normal (1 0 0); } }",
               materials);
    auto& rho = c.store.addScalarField("rho", Dimensions::density());
    std::fill(rho.begin(), rho.end(), 1875 * 1.1);  // compressed by 10 %: F = (1 - 1/1.1) / (1/4)
    c.package->initialise(c.store);
    const Real D = 8000, width = 2 * 0.13;
    const Real t = 0.3 / D;  // the front at x = 0.3; the compression burn reaches x < 0.3 + width
    c.burn(t);
    const auto& x = c.store.vector("x");
    const auto& fraction = c.store.scalar("burnFraction");
    int compressed = 0;
    for (Index i = 0; i < 100; ++i) {
        const Real ramp = (t - x[i][0] / D) * D / width;
        const Real expected = ramp > -1 ? std::max<Real>(std::clamp<Real>(ramp, 0, 1), (1 - 1 / 1.1) / 0.25) : 0;
        EXPECT_NEAR(fraction[i], expected, 1e-12) << x[i][0];
        compressed += ramp > -1 && ramp < 0;
    }
    EXPECT_GT(compressed, 0);
}

TEST(ProgrammedBurn, badInputNamesTheEntry) {
    const std::string det = "detonators { p { type point; position (0 0 0) [m]; } }";
    EXPECT_EQ(message("sets (charge); " + det), "");
    EXPECT_NE(message("sets (core); " + det).find("particle set 'core' does not exist"), std::string::npos);
    EXPECT_NE(message("sets (liner); " + det).find("has no detonationVelocity"), std::string::npos);
    EXPECT_NE(message("sets (charge);").find("needs a 'detonators' dictionary"), std::string::npos);
    EXPECT_NE(message("sets (charge); detonators { p { type sphere; position (0 0 0); } }").find("sphere"),
              std::string::npos);
    EXPECT_NE(message("sets (charge); detonators { p { type point; position (0 0 1) [m]; } }").find("2D space"),
              std::string::npos);
    EXPECT_NE(message("sets (charge); detonators { l { type line; start (0 0 0); end (0 0 0); } }").find("start != end"),
              std::string::npos);
    EXPECT_NE(message("sets (charge); burnWidth 0; " + det).find("burnWidth must be > 0"), std::string::npos);
    EXPECT_NE(message("sets (charge); " + det, materialText, 0).find("give the body `e`"), std::string::npos);
}

namespace {

using Vec = Dim<2>::Vector;

/// A block `charge` of 10 x 10 particles in [0, 1]^2 (spacing 0.1, h 0.13) and a rod `jet` of
/// 3 x 4 particles 0.3 wide above it, its lowest row 0.1 above the block's top row, moving down
/// at `speed`; m = rho dx^2, rho = 1.
struct HeldCase {
    HeldCase(Real speed, const std::filesystem::path& output)
        : materialDict(Dictionary::readString(materialText, "materialProperties")) {
        for (const char* f : {"h", "e", "p", "m", "rho"}) store.addScalarField(f, Dimensions::none());
        store.addVectorField("x", Dimensions::length());
        store.addVectorField("v", Dimensions::velocity());
        PackageContext context;
        context.materials = &materialDict;
        context.postProcessing = output.string();
        context.startTime = "0";
        package = Package<2>::New("burn",
                                  Dictionary::readString("type programmedBurn; sets (charge); initiation { type held; projectiles (jet); "
                                                         "k 3.5e4 [m^3/s^2]; }",
                                                         "sphProperties"),
                                  context);
        package->registerFields(store, evolved);
        store.addSet("charge", "explosive", 100);
        store.addSet("jet", "inert", 12);
        for (Index i = 0; i < 112; ++i) {
            if (i < 100) store.vector("x")[i] << 0.1 * (i % 10) + 0.05, 0.1 * (i / 10) + 0.05;
            else store.vector("x")[i] << 0.35 + 0.1 * ((i - 100) % 3), 1.05 + 0.1 * ((i - 100) / 3);
            store.vector("v")[i] = i < 100 ? Vec(0, 0) : Vec(0, -speed);
            store.scalar("h")[i] = 0.13;
            store.scalar("e")[i] = 4e6;
            store.scalar("m")[i] = 0.01;
            store.scalar("rho")[i] = 1;
        }
        package->initialise(store);
    }
    Dictionary materialDict;
    ParticleStore<2> store;
    EvolvedFields evolved;
    std::unique_ptr<Package<2>> package;
};

std::vector<std::vector<double>> heldRows(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        rows.emplace_back(std::istream_iterator<double>(words), std::istream_iterator<double>());
    }
    return rows;
}

}  // namespace

// v0^2 d = 400^2 x 0.3 = 4.8e4 >= 3.5e4 lights the block from the contact point, the mean of the
// block's particles within the contact range (2 h) of the rod; 300 m/s (2.7e4) does not, and
// leaves it unlit.
TEST(ProgrammedBurn, heldCriterionLightsAtTheContactExactlyWhenItHolds) {
    const auto output = std::filesystem::temp_directory_path() / "eraHeldTest";
    for (const Real speed : {400.0, 300.0}) {
        std::filesystem::remove_all(output);
        HeldCase c(speed, output);
        const auto& lighting = c.store.scalar("lightingTime");
        for (Index i = 0; i < 100; ++i) EXPECT_EQ(lighting[i], 1e30) << "no detonator: unlit";
        const double t = 1e-6;
        const auto& x = c.store.vector("x");
        Vec contact = Vec::Zero();
        int touched = 0;
        for (Index i = 0; i < 100; ++i) {
            bool near = false;
            for (Index j = 100; j < 112; ++j) near = near || (x[i] - x[j]).norm() < 0.26;
            if (near) contact += x[i], ++touched;
        }
        contact /= touched;
        c.package->run(Stage::burn, c.store, t);
        const auto rows = heldRows(output / "burn" / "0" / "held.dat");
        ASSERT_EQ(rows.size(), 1u);
        const auto& row = rows[0];  // t, x, y, z, v0, d, v0^2 d, k, initiated
        EXPECT_DOUBLE_EQ(row[0], t);
        EXPECT_NEAR(row[1], 0.45, 1e-12) << "symmetric about the rod";
        EXPECT_NEAR(row[2], contact[1], 1e-9) << "(the log has 10 digits)";
        EXPECT_NEAR(row[4], speed, 1e-9) << "v0";
        EXPECT_NEAR(row[5], 0.3, 1e-12) << "d: the rod's width";
        EXPECT_NEAR(row[6], speed * speed * 0.3, 1e-6);
        EXPECT_EQ(row[7], 3.5e4);
        const bool holds = speed * speed * 0.3 >= 3.5e4;
        EXPECT_EQ(row[8], holds ? 1 : 0);
        for (Index i = 0; i < 100; ++i) {
            const Real expected = holds ? t + (x[i] - contact).norm() / 8000 : 1e30;
            EXPECT_NEAR(lighting[i], expected, 1e-15 * std::max<Real>(1, expected)) << i;
        }
        c.package->run(Stage::burn, c.store, t);  // the same time (a second stage): no second test
        EXPECT_EQ(heldRows(output / "burn" / "0" / "held.dat").size(), 1u);
    }
    std::filesystem::remove_all(output);
}

TEST(ProgrammedBurn, heldInputErrors) {
    EXPECT_NE(message("sets (charge); initiation { type held; projectiles (rod); k 35 [mm^3/us^2]; }")
                  .find("projectile set 'rod' does not exist"),
              std::string::npos);
    EXPECT_NE(message("sets (charge); initiation { type held; projectiles (liner); k 0; }").find("k must be > 0"),
              std::string::npos);
    EXPECT_NE(message("sets (charge); initiation { type held; projectiles (liner); k 35 [m/s]; }").find("k"),
              std::string::npos);
    EXPECT_NE(message("sets (charge); initiation { type lee; projectiles (liner); k 35; }").find("held"),
              std::string::npos);
    EXPECT_EQ(message("sets (charge); initiation { type held; projectiles (liner); k 35 [mm^3/us^2]; }"), "");
    EXPECT_NE(message("sets (charge); initiation { type held; projectiles (liner); covers (plate); k 35 [mm^3/us^2]; }")
                  .find("cover set 'plate' does not exist"),
              std::string::npos);
}
