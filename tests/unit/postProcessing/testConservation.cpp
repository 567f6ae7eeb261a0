// SPDX-License-Identifier: GPL-3.0-or-later
// conservation: totals of mass, momentum and energy against hand computation, file layout.

#include "TestCase.hpp"
#include "postProcessing/Conservation.hpp"

using namespace era;
using namespace era::testing;

namespace {
ParticleStore<2> threeParticles() {
    ParticleStore<2> store;
    store.addVectorField("x", Dimensions::length());
    store.addVectorField("v", Dimensions::velocity());
    store.addScalarField("m", Dimensions::mass());
    store.addScalarField("e", Dimensions::specificEnergy());
    store.addSet("a", "gas", 1);
    store.addSet("b", "gas", 2);
    store.scalar("m") = {1, 2, 3};
    store.scalar("e") = {10, 20, 30};
    store.vector("v")[0] = Eigen::Vector2d(1, 0);
    store.vector("v")[1] = Eigen::Vector2d(2, 1);
    store.vector("v")[2] = Eigen::Vector2d(-4, 1);
    return store;
}
}  // namespace

TEST(Conservation, totalsAgainstHandComputation) {
    const auto t = Conservation<2>::totals(threeParticles());
    ASSERT_EQ(t.size(), 5u);
    EXPECT_DOUBLE_EQ(t[0], 6);                          // mass
    EXPECT_DOUBLE_EQ(t[1], 1 + 4 - 12);                 // momentum x
    EXPECT_DOUBLE_EQ(t[2], 0 + 2 + 3);                  // momentum y
    EXPECT_DOUBLE_EQ(t[3], 0.5 * (1 + 2 * 5 + 3 * 17)); // kinetic
    EXPECT_DOUBLE_EQ(t[4], 10 + 40 + 90);               // internal
}

TEST(Conservation, writesRowsWithTheRelativeEnergyChange) {
    TempCase c;
    auto store = threeParticles();
    const Dictionary d = parse("totals { type conservation; }");
    auto fo = FunctionObject<2>::New("totals", d.subDict("totals"), c.context("0", 10));
    fo->step(store, SampleTime{0, 0, false});
    for (auto& e : store.scalar("e")) e *= 2;  // internal 140 -> 280, kinetic 31
    fo->step(store, SampleTime{1, 1, false});
    const fs::path file = c.root() / "postProcessing" / "totals" / "0" / "conservation.dat";
    const std::string text = readText(file);
    EXPECT_NE(text.find("# Time\tmass\tmomentum_x\tmomentum_y\tmomentum_z\tkinetic\tinternal\ttotalEnergy\tdE/E0\n"),
              std::string::npos)
        << text;
    const auto rows = dataRows(file, true);
    ASSERT_EQ(rows.size(), 2u);
    ASSERT_EQ(rows[1].size(), 9u);
    EXPECT_DOUBLE_EQ(std::stod(rows[0][8]), 0);
    EXPECT_NEAR(std::stod(rows[1][7]), 311, 1e-9);
    EXPECT_NEAR(std::stod(rows[1][8]), 140.0 / 171.0, 1e-9);
}
