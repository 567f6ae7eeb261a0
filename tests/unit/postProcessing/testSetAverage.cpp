// SPDX-License-Identifier: GPL-3.0-or-later
// setAverage: mass-weighted averages over one set, file layout, errors.

#include "TestCase.hpp"
#include "postProcessing/SetAverage.hpp"

#include <random>

using namespace era;
using namespace era::testing;

namespace {

/// liner (2 particles, heavy and fast: must not leak into plate's average), then plate (3).
ParticleStore<2> twoSets() {
    ParticleStore<2> store;
    store.addVectorField("x", Dimensions::length());
    store.addVectorField("v", Dimensions::velocity());
    store.addScalarField("rho", Dimensions::density());
    store.addScalarField("m", Dimensions::mass());
    store.addTensorField("S", Dimensions::pressure());
    store.addSet("liner", "copper", 2);
    store.addSet("plate", "steel", 3);
    auto& m = store.scalar("m");
    auto& v = store.vector("v");
    auto& rho = store.scalar("rho");
    m = {100, 100, 1, 2, 3};
    rho = {9000, 9000, 10, 20, 30};
    v[0] = v[1] = Eigen::Vector2d(1000, 1000);
    v[2] = Eigen::Vector2d(1, 0);
    v[3] = Eigen::Vector2d(2, 1);
    v[4] = Eigen::Vector2d(4, -1);
    return store;
}

std::unique_ptr<FunctionObject<2>> make(const std::string& body, const FunctionObjectContext& context) {
    const Dictionary d = parse("plateAverage {" + body + "}");
    return FunctionObject<2>::New("plateAverage", d.subDict("plateAverage"), context);
}

}  // namespace

TEST(SetAverage, MassWeightedVelocityAgainstHandComputation) {
    TempCase c;
    auto store = twoSets();
    auto fo = make("type setAverage; set plate; fields (v rho);", c.context("0", 10));
    fo->step(store, SampleTime{1e-6, 1, false});
    // Second sample: plate moves as a whole at (5, 0.5).
    for (int i = 2; i < 5; ++i) store.vector("v")[i] = Eigen::Vector2d(5, 0.5);
    fo->step(store, SampleTime{2e-6, 2, false});

    const fs::path file = c.root() / "postProcessing" / "plateAverage" / "0" / "setAverage.dat";
    const std::string text = readText(file);
    EXPECT_NE(text.find("\n# Time\tv_x\tv_y\tv_z\trho\tmass\tcount\n"), std::string::npos) << text;
    EXPECT_EQ(text[0], '#');
    const auto rows = dataRows(file, true);
    ASSERT_EQ(rows.size(), 2u);
    ASSERT_EQ(rows[0].size(), 7u);
    // sum(m v)/sum(m) with m = (1 2 3), v = (1 0) (2 1) (4 -1): (17/6, -1/6); rho (10+40+90)/6.
    const double expected0[] = {1e-6, 17.0 / 6, -1.0 / 6, 0, 140.0 / 6, 6, 3};
    for (int k = 0; k < 7; ++k)
        EXPECT_NEAR(std::stod(rows[0][k]), expected0[k], 1e-9 * std::max(1.0, std::abs(expected0[k]))) << k;
    const double expected1[] = {2e-6, 5, 0.5, 0, 140.0 / 6, 6, 3};
    for (int k = 0; k < 7; ++k)
        EXPECT_NEAR(std::stod(rows[1][k]), expected1[k], 1e-9 * std::max(1.0, std::abs(expected1[k]))) << k;
    EXPECT_EQ(rows[0][6], "3");
    EXPECT_EQ(rows[0][3], "0");
}

TEST(SetAverage, LargeSetMatchesDirectSumAcrossBlocks) {
    ParticleStore<3> store;
    store.addScalarField("m", Dimensions::mass());
    store.addVectorField("v", Dimensions::velocity());
    store.addSet("a", "x", 7);
    store.addSet("big", "y", 10007);  // several summation blocks, the last one partial
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(0.5, 2);
    long double sm = 0, sv[3] = {0, 0, 0};
    const ParticleSet& set = store.set("big");
    for (Index i = 0; i < store.size(); ++i) {
        store.scalar("m")[i] = u(gen);
        store.vector("v")[i] = Eigen::Vector3d(u(gen), -u(gen), 10 * u(gen));
        if (i < set.begin) continue;
        sm += store.scalar("m")[i];
        for (int d = 0; d < 3; ++d) sv[d] += (long double)store.scalar("m")[i] * store.vector("v")[i][d];
    }
    const auto avg = SetAverage<3>::average(store, set, {"v"});
    ASSERT_EQ(avg.size(), 5u);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(avg[d], double(sv[d] / sm), 1e-12 * std::abs(double(sv[d] / sm)));
    EXPECT_NEAR(avg[3], double(sm), 1e-12 * double(sm));
    EXPECT_EQ(avg[4], 10007);
}

TEST(SetAverage, EmptySetWritesNan) {
    ParticleStore<2> store;
    store.addScalarField("m", Dimensions::mass());
    store.addScalarField("rho", Dimensions::density());
    store.addSet("gone", "x", 0);
    const auto avg = SetAverage<2>::average(store, store.set("gone"), {"rho"});
    ASSERT_EQ(avg.size(), 3u);
    EXPECT_TRUE(std::isnan(avg[0]));
    EXPECT_EQ(avg[1], 0);
    EXPECT_EQ(avg[2], 0);
}

TEST(SetAverage, UnknownSetIsAnErrorListingTheSets) {
    TempCase c;
    auto store = twoSets();
    auto fo = make("type setAverage; set plat; fields (v);", c.context());
    try {
        fo->step(store, SampleTime{0, 1, false});
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        const std::string m = e.message();
        EXPECT_NE(m.find("'plat'"), std::string::npos) << m;
        EXPECT_NE(m.find("liner"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'plate'"), std::string::npos) << m;
        EXPECT_NE(e.where().entryPath.find("set"), std::string::npos) << e.where().entryPath;
    }
    EXPECT_FALSE(fs::exists(c.root() / "postProcessing"));
}

TEST(SetAverage, UnknownOrTensorFieldAndMissingMassAreErrors) {
    TempCase c;
    auto store = twoSets();
    auto unknown = make("type setAverage; set plate; fields (U);", c.context());
    try {
        unknown->step(store, SampleTime{0, 1, false});
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("'U'"), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("rho"), std::string::npos) << e.message();
    }
    auto tensor = make("type setAverage; set plate; fields (S);", c.context());
    EXPECT_THROW(tensor->step(store, SampleTime{0, 1, false}), Error);

    ParticleStore<2> noMass;
    noMass.addVectorField("v", Dimensions::velocity());
    noMass.addSet("plate", "steel", 1);
    auto fo = make("type setAverage; set plate; fields (v);", c.context());
    EXPECT_THROW(fo->step(noMass, SampleTime{0, 1, false}), Error);
}

TEST(SetAverage, RegionAveragesTheParticlesInsideTheBoxOnly) {
    ParticleStore<2> store;
    store.addVectorField("x", Dimensions::length());
    store.addScalarField("m", Dimensions::mass());
    store.addVectorField("v", Dimensions::velocity());
    store.addSet("plate", "steel", 10);
    for (Index i = 0; i < 10; ++i) {  // x = 0 .. 0.9, v_y = 100 i, m = 1 + i
        store.vector("x")[i] = Eigen::Vector2d(0.1 * i, 0);
        store.vector("v")[i] = Eigen::Vector2d(0, 100.0 * i);
        store.scalar("m")[i] = 1 + i;
    }
    const BoundingBox3 region{Vector3(0.25, -1, 0), Vector3(0.55, 1, 0)};  // particles 3, 4, 5
    const auto avg = SetAverage<2>::average(store, store.set("plate"), {"v"}, &region);
    ASSERT_EQ(avg.size(), 4u);
    EXPECT_NEAR(avg[1], (4 * 300.0 + 5 * 400.0 + 6 * 500.0) / 15, 1e-12);
    EXPECT_DOUBLE_EQ(avg[2], 15);
    EXPECT_DOUBLE_EQ(avg[3], 3);
    const Dictionary bad = parse("p { type setAverage; set plate; fields (v); region { min (0 0 0); max (1 0 0); } }");
    TempCase c;
    EXPECT_THROW(FunctionObject<2>::New("p", bad.subDict("p"), c.context()), Error) << "min < max in y too";
}
