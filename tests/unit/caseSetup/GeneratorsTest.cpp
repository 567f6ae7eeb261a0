// SPDX-License-Identifier: GPL-3.0-or-later
// The case-setup generators shapedCharge and eraSandwich (ShapedCharge.hpp, EraSandwich.hpp) and
// the revolution primitive: masses of the generated bodies against the exact areas and volumes of
// the paper's Table I charge and sandwich, the liner inside its cone shell, layers that do not
// overlap, the plate normal at an attack angle, the shared lattice, the defaults, and input errors.

#include "caseSetup/EraSandwich.hpp"
#include "caseSetup/Geometry.hpp"
#include "caseSetup/ParticleGenerator.hpp"
#include "caseSetup/ShapedCharge.hpp"
#include "TestSupport.hpp"

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

using namespace era;
using era::test::errorOf;
using era::test::expectError;
using era::test::parse;

namespace {

constexpr Real pi = std::numbers::pi;

/// Table I of the paper, in metres.
struct TableI {
    Real R = 0.028, L1 = 0.076, h = 0.002, alpha = 30 * pi / 180;
    Real L2 = 0.100, h1 = 0.002, h2 = 0.004, h3 = 0.002;
    Real H() const { return R / std::tan(alpha); }             // outer cone height
    Real innerR() const { return R - h / std::cos(alpha); }    // inner cone base radius
    Real innerH() const { return H() - h / std::sin(alpha); }  // inner cone height
    // 2D planar sections (per unit depth)
    Real linerArea() const { return R * H() - innerR() * innerH(); }
    Real explosiveArea() const { return 2 * R * L1 - R * H(); }
    // 3D volumes (also the r-z ring sums)
    Real linerVolume() const { return pi / 3 * (R * R * H() - innerR() * innerR() * innerH()); }
    Real explosiveVolume() const { return pi * R * R * L1 - pi / 3 * R * R * H(); }
};

const char* const chargeEntries = R"(
            type        shapedCharge;
            diameter    56 [mm];
            length      76 [mm];
            coneAngle   60;
            liner       { thickness 2 [mm]; })";

const char* const sandwichEntries = R"(
            type        eraSandwich;
            length      100 [mm];
            upperPlate  { thickness 2 [mm]; }
            explosive   { thickness 4 [mm]; }
            lowerPlate  { thickness 2 [mm]; })";

/// A caseSetupDict with generators `charge` and `era` (either may be empty to leave it out).
std::string generatorCase(int dim, const std::string& top, const std::string& charge, const std::string& era,
                          const std::string& after = "") {
    std::string text = "dimension " + std::to_string(dim) + ";\n" + top + "\ngenerators\n{\n";
    if (!charge.empty()) text += "    charge\n    {" + charge + "\n    }\n";
    if (!era.empty()) text += "    era\n    {" + era + "\n    }\n";
    return text + "}\n" + after;
}

template <int D>
ParticleStore<D> generate(const std::string& text, std::vector<BodySummary>* summary = nullptr) {
    return generateParticles<D>(parse(text), summary);
}

template <int D>
Real setMass(const ParticleStore<D>& s, const std::string& set) {
    Real m = 0;
    for (Index i = s.set(set).begin; i < s.set(set).end; ++i) m += s.scalar("m")[i];
    return m;
}

void info(const std::string& what, Real got, Real exact) {
    std::cout << "[ info     ] " << what << ": " << got << " vs exact " << exact << " (" << 100 * (got / exact - 1)
              << " %)\n";
}

/// Normal distance of (r, z) in front of the liner's outer cone surface (towards the cavity).
Real frontOfOuterCone(const TableI& t, Real r, Real z) {
    return (z - (t.L1 - t.H()) - r / std::tan(t.alpha)) * std::sin(t.alpha);
}

}  // namespace

// ---- revolution -------------------------------------------------------------------------------

TEST(Revolution, SolidIn3DAndAxialSectionIn2D) {
    // A cone of base radius 2 at z = 3, apex at z = 1, about the axis through (1 1 1) along x.
    const std::string text = "type revolution; points ((0 1 0) (2 3 0) (0 3 0)); origin (1 1 1); direction (2 0 0);";
    auto g3 = Geometry::New(parse(text), 3);
    const Vector3 o(1, 1, 1);
    EXPECT_TRUE(g3->inside(o + Vector3(2.9, 0.5, 1.5)));   // z 2.9: radius 1.9 allowed, r = 1.58
    EXPECT_FALSE(g3->inside(o + Vector3(2.0, 0.8, 0.8)));  // z 2: radius 1 allowed, r = 1.13
    EXPECT_TRUE(g3->inside(o + Vector3(2.0, 0.7, -0.7)));  // r = 0.99
    EXPECT_FALSE(g3->inside(o + Vector3(3.1, 0, 0)));      // beyond the base
    EXPECT_FALSE(g3->inside(o + Vector3(0.9, 0, 0)));      // behind the apex
    const BoundingBox b = g3->bounds();
    EXPECT_NEAR((b.min - Vector3(2, -1, -1)).norm(), 0, 1e-14);
    EXPECT_NEAR((b.max - Vector3(4, 3, 3)).norm(), 0, 1e-14);

    // 2D: the profile and its mirror image about the axis line (here y = 1 along x).
    auto g2 = Geometry::New(
        parse("type revolution; points ((0 1 0) (2 3 0) (0 3 0)); origin (1 1 0); direction (1 0 0);"), 2);
    EXPECT_TRUE(g2->inside(Vector3(3.9, 1 + 1.8, 0)));
    EXPECT_TRUE(g2->inside(Vector3(3.9, 1 - 1.8, 0)));
    EXPECT_FALSE(g2->inside(Vector3(3.0, 1 - 1.1, 0)));
    EXPECT_NEAR(g2->bounds().min[1], -1, 1e-14);
    EXPECT_NEAR(g2->bounds().max[1], 3, 1e-14);

    // Default axis: y through the origin, as in r-z cases.
    auto gy = Geometry::New(parse("type revolution; points ((1 0 0) (2 0 0) (2 5 0) (1 5 0));"), 3);
    EXPECT_TRUE(gy->inside(Vector3(0, 2.5, 1.5)));
    EXPECT_FALSE(gy->inside(Vector3(0.5, 2.5, 0.5)));  // in the bore
}

TEST(Revolution, Errors) {
    expectError([] { Geometry::New(parse("type revolution; points ((-1 0 0) (2 0 0) (0 3 0));"), 3); }, "points",
                {"r >= 0"});
    expectError([] { Geometry::New(parse("type revolution; points ((0 0 0) (2 0 0) (0 3 0));"), 1); }, "type",
                {"revolution", "1D"});
    expectError(
        [] { Geometry::New(parse("type revolution; points ((0 0 0) (2 0 0) (0 3 0)); direction (0 1 1);"), 2); },
        "direction", {"x-y plane"});
    expectError(
        [] { Geometry::New(parse("type revolution; points ((0 0 0) (2 0 0) (0 3 0)); direction (0 0 0);"), 3); },
        "direction", {"non-zero"});
}

// ---- shapedCharge -----------------------------------------------------------------------------

TEST(ShapedCharge, Planar2DMassesShellAndSymmetry) {
    const TableI t;
    const Real dx = 0.25e-3;
    std::vector<BodySummary> summary;
    auto s = generate<2>(generatorCase(2, "dx 0.25 [mm];", chargeEntries, ""), &summary);
    ASSERT_EQ(s.sets().size(), 2u);
    EXPECT_EQ(s.sets()[0].name, "chargeLiner");
    EXPECT_EQ(s.sets()[0].material, "copperOFHC");
    EXPECT_EQ(s.sets()[1].name, "chargeExplosive");
    EXPECT_EQ(s.sets()[1].material, "compositionB");

    // Masses against the exact sections; bound: the cells of a body differ from it only in the
    // band of half-width delta (half the cell diagonal) about its boundary.
    const Real delta = dx * std::sqrt(2.0) / 2;
    const Real linerPerimeter =
        2 * (t.R / std::sin(t.alpha) + t.innerR() / std::sin(t.alpha) + t.h / std::cos(t.alpha));
    const Real explosivePerimeter = 2 * (t.L1 + t.R) + 2 * t.R / std::sin(t.alpha) + 2 * (t.L1 - t.H());
    const Real linerMass = setMass(s, "chargeLiner"), explosiveMass = setMass(s, "chargeExplosive");
    info("2D liner mass [kg/m]", linerMass, 8930 * t.linerArea());
    info("2D explosive mass [kg/m]", explosiveMass, 1717 * t.explosiveArea());
    EXPECT_NEAR(linerMass, 8930 * t.linerArea(), 8930 * linerPerimeter * 2 * delta);
    EXPECT_NEAR(explosiveMass, 1717 * t.explosiveArea(), 1717 * explosivePerimeter * 2 * delta);
    // Measured at dx = 0.25 mm: +0.052 % (liner), -0.0025 % (explosive); held within 0.2 % and 0.02 %.
    EXPECT_NEAR(linerMass / (8930 * t.linerArea()), 1, 2e-3);
    EXPECT_NEAR(explosiveMass / (1717 * t.explosiveArea()), 1, 2e-4);

    // Defaults of the parts: library densities, the explosive at e = E0/rho0.
    for (Index i = s.set("chargeLiner").begin; i < s.set("chargeLiner").end; ++i) {
        ASSERT_EQ(s.scalar("rho")[i], 8930);
        ASSERT_EQ(s.scalar("e")[i], 0);
    }
    for (Index i = s.set("chargeExplosive").begin; i < s.set("chargeExplosive").end; ++i) {
        ASSERT_EQ(s.scalar("rho")[i], 1717);
        ASSERT_NEAR(s.scalar("e")[i], 8.5e9 / 1717, 1e-6);
    }

    // Every liner particle lies in the cone shell, every explosive particle behind it, within the
    // cylinder; all particles on one lattice (cell corners on the rear-face centre), none twice,
    // and each set mirror-symmetric about the axis.
    const auto& x = s.vector("x");
    std::map<std::pair<long, long>, std::string> cells;
    for (const auto& set : s.sets()) {
        for (Index i = set.begin; i < set.end; ++i) {
            const Real r = std::abs(x[i][0]), z = x[i][1];
            ASSERT_LE(r, t.R);
            ASSERT_GE(z, 0);
            ASSERT_LE(z, t.L1);
            const Real u = frontOfOuterCone(t, r, z);
            if (set.name == "chargeLiner") {
                ASSERT_GE(u, 0) << i;
                ASSERT_LE(u, t.h) << i;
            } else {
                ASSERT_LT(u, 0) << i;
            }
            const Real ci = x[i][0] / dx - 0.5, cj = x[i][1] / dx - 0.5;
            ASSERT_NEAR(ci, std::round(ci), 1e-6);
            ASSERT_NEAR(cj, std::round(cj), 1e-6);
            ASSERT_TRUE(cells.emplace(std::make_pair(std::lround(ci), std::lround(cj)), set.name).second)
                << "two particles in one cell at " << x[i].transpose();
        }
    }
    for (const auto& [cell, set] : cells) {
        const auto mirror = cells.find({-cell.first - 1, cell.second});
        ASSERT_TRUE(mirror != cells.end() && mirror->second == set) << cell.first << " " << cell.second;
    }
    // The explosive's first row is dx/2 in front of the rear face.
    Real zmin = great;
    for (Index i = s.set("chargeExplosive").begin; i < s.set("chargeExplosive").end; ++i)
        zmin = std::min(zmin, x[i][1]);
    EXPECT_NEAR(zmin, dx / 2, 1e-15);

    ASSERT_EQ(summary.size(), 2u);
    EXPECT_NEAR(summary[0].mass, linerMass, 1e-12);
}

TEST(ShapedCharge, AxisymmetricRingMasses) {
    const TableI t;
    const Real dx = 0.25e-3;
    auto s = generate<2>(generatorCase(2, "dx 0.25 [mm]; geometry axisymmetric;", chargeEntries, ""));
    const Real liner = setMass(s, "chargeLiner"), explosive = setMass(s, "chargeExplosive");
    info("r-z liner mass [kg]", liner, 8930 * t.linerVolume());
    info("r-z explosive mass [kg]", explosive, 1717 * t.explosiveVolume());
    // Bound: the band of half-width delta about the profile, each cell weighted by 2 pi r <= 2 pi R.
    const Real delta = dx * std::sqrt(2.0) / 2;
    const Real linerBand =
        (t.R / std::sin(t.alpha) + t.innerR() / std::sin(t.alpha) + t.h / std::cos(t.alpha)) * 2 * delta;
    EXPECT_NEAR(liner, 8930 * t.linerVolume(), 8930 * 2 * pi * t.R * linerBand);
    // Measured at dx = 0.25 mm: +0.106 % and -0.0064 %; held within 0.3 % and 0.03 %.
    EXPECT_NEAR(liner / (8930 * t.linerVolume()), 1, 3e-3);
    EXPECT_NEAR(explosive / (1717 * t.explosiveVolume()), 1, 3e-4);
    for (const auto& p : s.vector("x")) ASSERT_GT(p[0], 0);
}

TEST(ShapedCharge, Revolved3DAlongAnOffsetAxisWithCasing) {
    const TableI t;
    const Real dx = 0.5e-3, casing = 3e-3;
    const Vector3 origin(0.01, -0.02, 0.005), axis(0, 0, 1);
    const std::string charge =
        std::string(chargeEntries) + "\n origin (10 -20 5) [mm]; direction (0 0 2); casing { thickness 3 [mm]; }";
    auto s = generate<3>(generatorCase(3, "dx 0.5 [mm];", charge, ""));
    ASSERT_EQ(s.sets().size(), 3u);
    EXPECT_EQ(s.sets()[2].name, "chargeCasing");
    EXPECT_EQ(s.sets()[2].material, "steel4340");
    const Real cell = dx * dx * dx;
    const Real liner = s.set("chargeLiner").size() * cell, explosive = s.set("chargeExplosive").size() * cell;
    const Real casingVolume = pi * ((t.R + casing) * (t.R + casing) - t.R * t.R) * t.L1;
    const Real casingGot = s.set("chargeCasing").size() * cell;
    info("3D liner volume [m^3]", liner, t.linerVolume());
    info("3D explosive volume [m^3]", explosive, t.explosiveVolume());
    info("3D casing volume [m^3]", casingGot, casingVolume);
    // Measured at dx = 0.5 mm: +0.024 %, +0.050 %, +0.71 % (a tube 6 dx thick on a cartesian
    // lattice: within its band bound, 2 pi (R + R_c) L1 2 delta, of 58 %); held within 0.2 %,
    // 0.2 % and 1.5 %.
    EXPECT_NEAR(liner / t.linerVolume(), 1, 2e-3);
    EXPECT_NEAR(explosive / t.explosiveVolume(), 1, 2e-3);
    EXPECT_NEAR(casingGot / casingVolume, 1, 1.5e-2);
    EXPECT_NEAR(setMass(s, "chargeCasing"), 7830 * casingGot, 1e-9);

    const auto& x = s.vector("x");
    for (Index i = s.set("chargeLiner").begin; i < s.set("chargeLiner").end; ++i) {
        const Vector3 d = x[i] - origin;
        const Real z = d.dot(axis), r = (d - z * axis).norm();
        const Real u = frontOfOuterCone(t, r, z);
        ASSERT_GE(u, 0);
        ASSERT_LE(u, t.h);
        ASSERT_LE(z, t.L1);
    }
    for (Index i = s.set("chargeCasing").begin; i < s.set("chargeCasing").end; ++i) {
        const Vector3 d = x[i] - origin;
        const Real z = d.dot(axis), r = (d - z * axis).norm();
        ASSERT_GE(r, t.R);
        ASSERT_LE(r, t.R + casing);
        ASSERT_GE(z, 0);
        ASSERT_LE(z, t.L1);
    }
}

TEST(ShapedCharge, TurnedChargeIsTheSameLatticeTurned) {
    // direction (1 0 0) from (10 20) mm: the default charge's particles turned by -90 degrees and moved.
    auto base = generate<2>(generatorCase(2, "dx 0.5 [mm];", chargeEntries, ""));
    auto turned = generate<2>(generatorCase(
        2, "dx 0.5 [mm];", std::string(chargeEntries) + "\n origin (10 20 0) [mm]; direction (1 0 0);", ""));
    ASSERT_EQ(base.size(), turned.size());
    for (Index i = 0; i < base.size(); ++i) {
        const Eigen::Vector2d p = base.vector("x")[i];
        const Eigen::Vector2d expect(0.01 + p[1], 0.02 - p[0]);
        ASSERT_NEAR((turned.vector("x")[i] - expect).norm(), 0, 1e-15);
    }
}

TEST(ShapedCharge, HexagonalPartsShareOneLattice) {
    // Anchored on the rear-face centre two rows at a time, the parts' hexagonal lattices are one:
    // no liner particle is closer than dx to an explosive particle.
    const TableI t;
    for (const Real dx : {1e-3, 0.5e-3, 0.25e-3}) {
        std::ostringstream charge;
        charge << "type shapedCharge; diameter 56 [mm]; length 76 [mm]; coneAngle 60;"
               << " liner { thickness 2 [mm]; lattice hexagonal; } explosive { lattice hexagonal; }";
        std::ostringstream top;
        top << "dx " << dx << ";";
        auto s = generate<2>(generatorCase(2, top.str(), charge.str(), ""));
        const auto& x = s.vector("x");
        const auto& liner = s.set("chargeLiner");
        const auto& explosive = s.set("chargeExplosive");
        if (dx > 0.3e-3) {  // (the N^2 search is slow at the finest spacing)
            Real nearest = great;
            for (Index i = liner.begin; i < liner.end; ++i)
                for (Index j = explosive.begin; j < explosive.end; ++j)
                    nearest = std::min(nearest, (x[i] - x[j]).norm());
            EXPECT_NEAR(nearest, dx, 1e-12);
        }
        const Real area = liner.size() * dx * dx * std::sqrt(3.0) / 2;
        info("2D hexagonal liner area [m^2], dx = " + std::to_string(dx * 1e3) + " mm", area, t.linerArea());
        // The 60 degree cone's surfaces are parallel to rows of the hexagonal lattice, so the
        // error does not average out along them: measured +8.9 %, -2.0 %, -2.7 % at dx = 1, 0.5,
        // 0.25 mm (cartesian at 0.25 mm: +0.05 %). Bound: a band of half-width dy/2 on each of
        // the two surfaces, 2 (dy/2) / h = dx sqrt(3)/2 / h.
        EXPECT_NEAR(area / t.linerArea(), 1, dx * std::sqrt(3.0) / 2 / t.h);
    }
}

TEST(ShapedCharge, PartOverridesAndDefaultsOnlyForTheDefaultMaterial) {
    const std::string charge = R"(
        type shapedCharge; diameter 56 [mm]; length 76 [mm]; coneAngle 60;
        liner     { thickness 2 [mm]; material copper; rho 8960 [kg/m^3]; dx 0.25 [mm]; v (0 10 0); }
        explosive { material tnt; rho 1630; e 4.294 [MJ/kg]; hdx 1.5; })";
    auto s = generate<2>(generatorCase(2, "dx 0.5 [mm];", charge, ""));
    EXPECT_EQ(s.set("chargeLiner").material, "copper");
    EXPECT_EQ(s.set("chargeExplosive").material, "tnt");
    const Index l = s.set("chargeLiner").begin, e = s.set("chargeExplosive").begin;
    EXPECT_EQ(s.scalar("rho")[l], 8960);
    EXPECT_NEAR(s.scalar("h")[l], 1.3 * 0.25e-3, 1e-15);
    EXPECT_EQ(s.vector("v")[l], Eigen::Vector2d(0, 10));
    EXPECT_EQ(s.scalar("rho")[e], 1630);
    EXPECT_NEAR(s.scalar("e")[e], 4.294e6, 1e-6);
    EXPECT_NEAR(s.scalar("h")[e], 1.5 * 0.5e-3, 1e-15);

    // Another material needs its density; another explosive its energy.
    expectError(
        [] {
            generate<2>(generatorCase(2, "dx 0.5 [mm];", R"(
        type shapedCharge; diameter 56 [mm]; length 76 [mm]; coneAngle 60;
        liner { thickness 2 [mm]; material copper; })",
                                      ""));
        },
        "generators/charge/liner/material", {"copper", "rho", "copperOFHC"});
    expectError(
        [] {
            generate<2>(generatorCase(2, "dx 0.5 [mm];", R"(
        type shapedCharge; diameter 56 [mm]; length 76 [mm]; coneAngle 60;
        liner { thickness 2 [mm]; } explosive { material tnt; rho 1630; })",
                                      ""));
        },
        "generators/charge/explosive/material", {"tnt", "E0/rho0", "totalEnergy"});
}

TEST(ShapedCharge, EveryEntryIsReadAndTyposAreReported) {
    Dictionary dict = parse(
        generatorCase(2, "dx 0.5 [mm];",
                      std::string(chargeEntries) + "\n explosive { rho 1717; } casing { thickness 0; material steel; }",
                      sandwichEntries + std::string("\n charge charge;")));
    generateParticles<2>(dict);
    EXPECT_TRUE(dict.unusedEntries().empty()) << dict.unusedEntries().front().entryPath;

    Dictionary typo =
        parse(generatorCase(2, "dx 0.5 [mm];", std::string(chargeEntries) + "\n explosive { rhoo 1717; }", ""));
    generateParticles<2>(typo);
    const auto unused = typo.unusedEntries();
    ASSERT_EQ(unused.size(), 1u);
    EXPECT_TRUE(era::test::endsWith(unused[0].entryPath, "generators/charge/explosive/rhoo")) << unused[0].entryPath;
}

TEST(ShapedCharge, InputErrors) {
    auto charge2D = [](const std::string& entries) {
        return [entries] { generate<2>(generatorCase(2, "dx 0.5 [mm];", entries, "")); };
    };
    const std::string ok =
        "type shapedCharge; diameter 56 [mm]; length 76 [mm]; coneAngle 60; liner { thickness 2 [mm]; }";
    auto with = [&](const std::string& from, const std::string& to) {
        std::string s = ok;
        s.replace(s.find(from), from.size(), to);
        return s;
    };
    expectError(charge2D(with("diameter 56", "diameter -56")), "generators/charge/diameter", {"> 0"});
    expectError(charge2D(with("length 76", "length 0")), "generators/charge/length", {"> 0"});
    expectError(charge2D(with("coneAngle 60", "coneAngle 0")), "generators/charge/coneAngle", {"0 < coneAngle < 180"});
    expectError(charge2D(with("coneAngle 60", "coneAngle 180")), "generators/charge/coneAngle",
                {"0 < coneAngle < 180"});
    // H = 28 mm / tan(15 degrees) = 104.5 mm > 76 mm: the minimum angle is 2 atan(28/76) = 40.45 degrees.
    expectError(charge2D(with("coneAngle 60", "coneAngle 30")), "generators/charge/coneAngle", {"40.4", "tall"});
    expectError(charge2D(with("thickness 2", "thickness 0")), "generators/charge/liner/thickness", {"> 0"});
    // R cos(30 degrees) = 24.25 mm
    expectError(charge2D(with("thickness 2", "thickness 24.3")), "generators/charge/liner/thickness",
                {"0.0242", "cavity"});
    expectError(charge2D(with(" liner { thickness 2 [mm]; }", "")), "generators/charge", {"liner"});
    expectError(charge2D(ok + " casing { thickness -1 [mm]; }"), "generators/charge/casing/thickness", {">= 0"});
    expectError(charge2D(ok + " explosive 3;"), "generators/charge/explosive", {"part dictionary"});
    expectError(
        charge2D(with("thickness 2 [mm];", "thickness 2 [mm]; geometry { type box; min (0 0 0); max (1 1 0); }")),
        "generators/charge/liner/geometry", {"computes the geometry", "chargeLiner"});
    expectError(charge2D(ok + " direction (0 1 1);"), "generators/charge/direction", {"x-y plane"});
    expectError(
        [&] { generate<2>(generatorCase(2, "dx 0.5 [mm]; geometry axisymmetric;", ok + " origin (1 0 0) [mm];", "")); },
        "generators/charge/origin", {"r = 0"});
    expectError(
        [&] { generate<2>(generatorCase(2, "dx 0.5 [mm]; geometry axisymmetric;", ok + " direction (1 0 0);", "")); },
        "generators/charge/direction", {"(0 1 0)", "(0 -1 0)"});
    expectError(charge2D(with("shapedCharge", "shapeCharge")), "generators/charge/type",
                {"shapeCharge", "shapedCharge", "eraSandwich"});
    expectError([&] { generate<1>(generatorCase(1, "dx 0.5 [mm];", ok, "")); }, "generators", {"2D or 3D"});
    expectError([&] { generate<2>("dimension 2; dx 0.001; generators { charge 1; }"); }, "generators/charge",
                {"generator dictionary"});
    expectError([&] { generate<2>("dimension 2; dx 0.001; generators { }"); }, "generators", {"empty"});
    expectError([&] { generate<2>("dimension 2; dx 0.001;"); }, "", {"bodies", "generators"});
    // The error names the file and line of the entry.
    const auto e = errorOf(charge2D(with("coneAngle 60", "coneAngle 0")));
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->where().file, "caseSetupDict");
    EXPECT_EQ(e->where().line, 6);
}

TEST(ShapedCharge, BodiesAndGeneratorsInFileOrderWithUniqueNames) {
    const std::string block =
        "bodies { block { material m; rho 1; geometry { type box; min (-0.01 0.08 0); max (0.01 0.09 0); } } }\n";
    auto first = generate<2>(generatorCase(2, "dx 0.5 [mm];", chargeEntries, "", block));
    EXPECT_EQ(first.sets()[0].name, "chargeLiner");
    EXPECT_EQ(first.sets()[2].name, "block");
    auto before =
        generate<2>("dimension 2; dx 0.5 [mm];\n" + block + "generators { charge {" + chargeEntries + "\n} }");
    EXPECT_EQ(before.sets()[0].name, "block");
    EXPECT_EQ(before.sets()[1].name, "chargeLiner");
    EXPECT_EQ(before.size(), first.size());

    const std::string clash =
        "bodies { chargeLiner { material m; rho 1; geometry { type box; min (-0.01 0.08 0); max (0.01 0.09 0); } } }\n";
    expectError([&] { generate<2>(generatorCase(2, "dx 0.5 [mm];", chargeEntries, "", clash)); },
                "generators/charge/liner", {"chargeLiner", "bodies/chargeLiner"});
}

// ---- eraSandwich ------------------------------------------------------------------------------

TEST(EraSandwich, NormalAttackOnTheChargeAxis2D) {
    const TableI t;
    const Real dx = 0.25e-3;
    auto s = generate<2>(generatorCase(2, "dx 0.25 [mm];", chargeEntries,
                                       std::string(sandwichEntries) + "\n charge charge; standOff 30 [mm];"));
    ASSERT_EQ(s.sets().size(), 5u);
    const char* names[3] = {"eraUpperPlate", "eraExplosive", "eraLowerPlate"};
    const Real rho[3] = {7830, 1717, 7830}, thick[3] = {t.h1, t.h2, t.h3};
    Real y0 = t.L1 + 0.030;  // the upper plate's outer face: the front face plus the stand-off
    for (int k = 0; k < 3; ++k) {
        const auto& set = s.set(names[k]);
        EXPECT_EQ(s.sets()[2 + k].name, names[k]);
        EXPECT_EQ(set.material, k == 1 ? "compositionB" : "steel4340");
        // Whole cells: the count and the mass are exact.
        EXPECT_EQ(set.size(), std::lround(t.L2 / dx) * std::lround(thick[k] / dx)) << names[k];
        EXPECT_NEAR(setMass(s, names[k]), rho[k] * t.L2 * thick[k], 1e-9 * rho[k] * t.L2 * thick[k]);
        for (Index i = set.begin; i < set.end; ++i) {
            const auto& p = s.vector("x")[i];
            ASSERT_GT(p[1], y0);
            ASSERT_LT(p[1], y0 + thick[k]);
            ASSERT_LT(std::abs(p[0]), t.L2 / 2);
        }
        y0 += thick[k];
    }
    EXPECT_NEAR(s.scalar("e")[s.set("eraExplosive").begin], 8.5e9 / 1717, 1e-6);
}

TEST(EraSandwich, AttackAngleTurnsThePlateNormal) {
    const TableI t;
    for (const Real angle : {90.0, 80.0, 70.0, 60.0, 45.0}) {
        std::ostringstream era;
        era << sandwichEntries << "\n charge charge; attackAngle " << angle << ";";
        const Dictionary dict = parse(generatorCase(2, "dx 0.5 [mm];", chargeEntries, era.str()));
        const GeneratorContext context{2, false, &dict.subDict("generators")};
        const EraSandwich sandwich("era", dict.subDict("generators").subDict("era"), context);
        const Real phi = (90 - angle) * pi / 180;
        // The outer normal faces the charge, turned counter-clockwise by 90 - attackAngle.
        EXPECT_NEAR((sandwich.plateNormal() - Vector3(std::sin(phi), -std::cos(phi), 0)).norm(), 0, 1e-15) << angle;
        // The angle between the jet axis and the plates is the attack angle.
        EXPECT_NEAR(std::acos(std::abs(sandwich.plateTangent().dot(Vector3(0, 1, 0)))) * 180 / pi, angle, 1e-9);
        EXPECT_NEAR(std::asin(std::abs(sandwich.plateNormal().dot(Vector3(0, 1, 0)))) * 180 / pi, angle, 1e-9);
        // Default stand-off: one charge diameter from the front face.
        EXPECT_NEAR((sandwich.impactPoint() - Vector3(0, t.L1 + 2 * t.R, 0)).norm(), 0, 1e-15);

        auto s = generate<2>(generatorCase(2, "dx 0.5 [mm];", chargeEntries, era.str()));
        const Vector3 P = sandwich.impactPoint(), n = sandwich.plateNormal(), tangent = sandwich.plateTangent();
        const char* names[3] = {"eraUpperPlate", "eraExplosive", "eraLowerPlate"};
        const Real lo[3] = {0, t.h1, t.h1 + t.h2}, thick[3] = {t.h1, t.h2, t.h3};
        for (int k = 0; k < 3; ++k) {
            const auto& set = s.set(names[k]);
            // The turned layer has the particles of the untilted one: the count is exact.
            EXPECT_EQ(set.size(), std::lround(t.L2 / 0.5e-3) * std::lround(thick[k] / 0.5e-3));
            for (Index i = set.begin; i < set.end; ++i) {
                const Vector3 d = toVector3<2>(s.vector("x")[i]) - P;
                const Real depth = -d.dot(n);
                ASSERT_GT(depth, lo[k]) << angle << " " << names[k];
                ASSERT_LT(depth, lo[k] + thick[k]) << angle << " " << names[k];
                ASSERT_LT(std::abs(d.dot(tangent)), t.L2 / 2);
            }
        }
        // The layers do not overlap: no two particles of the sandwich closer than dx.
        const auto& x = s.vector("x");
        const Index begin = s.set("eraUpperPlate").begin, end = s.set("eraLowerPlate").end;
        Real nearest = great;
        for (Index i = begin; i < end; ++i)
            for (Index j = i + 1; j < end; ++j)
                if (std::abs(x[i][1] - x[j][1]) < 1e-3) nearest = std::min(nearest, (x[i] - x[j]).norm());
        EXPECT_NEAR(nearest, 0.5e-3, 1e-12) << angle;
    }
}

TEST(EraSandwich, AxisymmetricDiscsAndA3DTiltedTile) {
    const TableI t;
    const Real dx = 0.5e-3;
    {
        auto s = generate<2>(generatorCase(2, "dx 0.5 [mm]; geometry axisymmetric;", chargeEntries,
                                           std::string(sandwichEntries) + "\n charge charge;"));
        const Real thick[3] = {t.h1, t.h2, t.h3}, rho[3] = {7830, 1717, 7830};
        const char* names[3] = {"eraUpperPlate", "eraExplosive", "eraLowerPlate"};
        for (int k = 0; k < 3; ++k) {
            // Rings over whole cells from the axis: the midpoint sum of r is exact.
            const Real exact = rho[k] * pi * t.L2 * t.L2 / 4 * thick[k];
            EXPECT_NEAR(setMass(s, names[k]), exact, 1e-12 * exact) << names[k];
        }
        // Along -y from y = 0: the upper plate's outer face at y = -standOff (no charge).
        auto down =
            generate<2>(generatorCase(2, "dx 0.5 [mm]; geometry axisymmetric;", "",
                                      std::string(sandwichEntries) + "\n direction (0 -1 0); standOff 10 [mm];"));
        for (Index i = down.set("eraUpperPlate").begin; i < down.set("eraUpperPlate").end; ++i) {
            ASSERT_LT(down.vector("x")[i][1], -0.010);
            ASSERT_GT(down.vector("x")[i][1], -0.012);
            ASSERT_GT(down.vector("x")[i][0], 0);
        }
    }
    {
        // 3D: a jet along +z, plates turned about x by 90 - 60 degrees.
        const std::string era = std::string(sandwichEntries) +
                                "\n length 20 [mm]; width 10 [mm]; origin (0 0 0); direction (0 0 1); tiltAxis (1 0 0);"
                                " attackAngle 60; standOff 5 [mm];";
        std::string text = generatorCase(3, "dx 0.5 [mm];", "", era);
        text.replace(text.find("length      100 [mm];"), 21, "");
        const Dictionary dict = parse(text);
        const GeneratorContext context{3, false, &dict.subDict("generators")};
        const EraSandwich sandwich("era", dict.subDict("generators").subDict("era"), context);
        const Real phi = 30 * pi / 180;
        // Frame: y = (0 0 1), z = (1 0 0), x = y cross z = (0 1 0); n = R_z(phi) applied to -y.
        EXPECT_NEAR((sandwich.plateNormal() - Vector3(0, std::sin(phi), -std::cos(phi))).norm(), 0, 1e-15);
        auto s = generate<3>(text);
        const Real thick[3] = {t.h1, t.h2, t.h3};
        const char* names[3] = {"eraUpperPlate", "eraExplosive", "eraLowerPlate"};
        Real lo = 0;
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(s.set(names[k]).size(), 40 * 20 * std::lround(thick[k] / dx));
            for (Index i = s.set(names[k]).begin; i < s.set(names[k]).end; ++i) {
                const Vector3 d = s.vector("x")[i] - Vector3(0, 0, 0.005);
                ASSERT_GT(-d.dot(sandwich.plateNormal()), lo);
                ASSERT_LT(-d.dot(sandwich.plateNormal()), lo + thick[k]);
                ASSERT_LT(std::abs(d[0]), 0.005);
            }
            lo += thick[k];
        }
    }
}

TEST(EraSandwich, InputErrors) {
    auto run = [](int dim, const std::string& top, const std::string& era, bool withCharge = true) {
        return [=] {
            const std::string text = generatorCase(dim, top, withCharge ? chargeEntries : "", era);
            if (dim == 3)
                generate<3>(text);
            else
                generate<2>(text);
        };
    };
    const std::string ok = sandwichEntries;
    auto with = [&](const std::string& from, const std::string& to) {
        std::string s = ok;
        s.replace(s.find(from), from.size(), to);
        return s;
    };
    const std::string top = "dx 1 [mm];";
    expectError(run(2, top, with("length      100", "length -1")), "generators/era/length", {"> 0"});
    expectError(run(2, top, with("upperPlate  { thickness 2", "upperPlate  { thickness 0")),
                "generators/era/upperPlate/thickness", {"> 0"});
    expectError(run(2, top, with("explosive   { thickness 4", "explosive   { thickness -4")),
                "generators/era/explosive/thickness", {"> 0"});
    expectError(run(2, top, with("lowerPlate  { thickness 2 [mm]; }", "")), "generators/era", {"lowerPlate"});
    expectError(run(2, top, ok + " attackAngle 0;"), "generators/era/attackAngle", {"0 < attackAngle <= 90"});
    expectError(run(2, top, ok + " attackAngle 95;"), "generators/era/attackAngle", {"0 < attackAngle <= 90"});
    expectError(run(2, top + " geometry axisymmetric;", ok + " attackAngle 80;"), "generators/era/attackAngle",
                {"axisymmetric", "90"});
    expectError(run(2, top, ok + " standOff -1 [mm];", false), "generators/era/standOff", {">= 0"});
    expectError(run(2, top, ok + " charge gun;"), "generators/era/charge", {"gun", "shapedCharge", "charge"});
    expectError(run(2, top, ok + " charge charge; origin (0 0 0);"), "generators/era/origin", {"either"});
    // Turned by 45 degrees, the plate's near edge reaches min(28, 50 cos 45) tan 45 = 28 mm back.
    expectError(run(2, top, ok + " charge charge; attackAngle 45; standOff 20 [mm];"), "generators/era/standOff",
                {"0.028", "standOff"});
    EXPECT_FALSE(errorOf(run(2, top, ok + " charge charge; attackAngle 45; standOff 28 [mm];")).has_value());
    expectError(run(2, top, ok + " tiltAxis (0 0 1);", false), "generators/era/tiltAxis", {"3D"});
    expectError(run(2, top, ok + " width 10 [mm];", false), "generators/era/width", {"3D"});
    expectError(run(3, "dx 2 [mm];", ok + " tiltAxis (0 2 0);", false), "generators/era/tiltAxis", {"parallel"});
    expectError(
        run(2, top,
            with("explosive   { thickness 4 [mm]; }", "explosive { thickness 4 [mm]; material pbx; rho 1840; }")),
        "generators/era/explosive/material", {"pbx", "E0/rho0"});
}
