// SPDX-License-Identifier: GPL-3.0-or-later
// probes: nearest-particle values, OpenFOAM v1912 file layout, Not Found probes, field errors.

#include "TestCase.hpp"
#include "postProcessing/Probes.hpp"

#include <random>

using namespace era;
using namespace era::testing;

namespace {

/// 3x3 particles at (0.1 i, 0.1 j), k = i + 3 j, rho = 1000 + k, v = (k, -2k), h = 0.1, m = 1.
struct Grid {
    ParticleStore<2> store;
    Grid() {
        store.addVectorField("x", Dimensions::length());
        store.addVectorField("v", Dimensions::velocity());
        store.addScalarField("rho", Dimensions::density());
        store.addScalarField("h", Dimensions::length());
        store.addScalarField("m", Dimensions::mass());
        store.addTensorField("S", Dimensions::pressure());
        store.addSet("block", "steel", 9);
        auto& x = store.vector("x");
        auto& v = store.vector("v");
        auto& rho = store.scalar("rho");
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) {
                const int k = i + 3 * j;
                x[k] = Eigen::Vector2d(0.1 * i, 0.1 * j);
                v[k] = Eigen::Vector2d(k, -2.0 * k);
                rho[k] = 1000 + k;
                store.scalar("h")[k] = 0.1;
                store.scalar("m")[k] = 1;
            }
    }
};

std::unique_ptr<FunctionObject<2>> make(const std::string& name, const std::string& body,
                                        const FunctionObjectContext& context) {
    const Dictionary d = parse(name + " {" + body + "}");
    return FunctionObject<2>::New(name, d.subDict(name), context);
}

}  // namespace

TEST(Probes, NearestParticleMatchesSerialSearchAndBreaksTiesToLowestIndex) {
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Eigen::Vector2d> x(50000);  // above the size at which the search goes parallel
    for (auto& p : x) p = Eigen::Vector2d(u(gen), u(gen));
    for (int probe = 0; probe < 20; ++probe) {
        const Eigen::Vector2d p(u(gen) * 1.2 - 0.1, u(gen) * 1.2 - 0.1);
        Index best = 0;
        for (Index i = 1; i < Index(x.size()); ++i)
            if ((x[i] - p).squaredNorm() < (x[best] - p).squaredNorm()) best = i;
        const NearestParticle np = nearestParticle<2>(x, p);
        EXPECT_EQ(np.index, best);
        EXPECT_DOUBLE_EQ(np.distance, (x[best] - p).norm());
    }
    const Eigen::Vector2d p(0.5, 0.5);
    x[40001] = p;
    x[12] = p;
    x[30000] = p;
    EXPECT_EQ(nearestParticle<2>(x, p).index, 12);
    EXPECT_EQ(nearestParticle<2>(x, p).distance, 0.0);
    EXPECT_EQ(nearestParticle<2>(std::vector<Eigen::Vector2d>{}, p).index, -1);
}

TEST(Probes, ScalarAndVectorValuesOfTheNearestParticle) {
    TempCase c;
    Grid g;
    // (0.12 0.21) -> particle (0.1 0.2) = k 7; (0.19 0.02) -> (0.2 0) = k 2; z is ignored in 2D.
    auto fo = make("gauges", "type probes; fields (rho v); probeLocations ((0.12 0.21 0) (0.19 0.02 0.3));",
                   c.context("0", 8));
    fo->step(g.store, SampleTime{0.001, 1, false});
    const fs::path dir = c.root() / "postProcessing" / "gauges" / "0";
    const auto rho = dataRows(dir / "rho");
    ASSERT_EQ(rho.size(), 1u);
    ASSERT_EQ(rho[0].size(), 3u);
    EXPECT_DOUBLE_EQ(std::stod(rho[0][0]), 0.001);
    EXPECT_DOUBLE_EQ(std::stod(rho[0][1]), 1007);
    EXPECT_DOUBLE_EQ(std::stod(rho[0][2]), 1002);
    const std::string v = readText(dir / "v");
    EXPECT_NE(v.find("(7 -14 0)"), std::string::npos) << v;
    EXPECT_NE(v.find("(2 -4 0)"), std::string::npos) << v;
    EXPECT_EQ(v.find("Not Found"), std::string::npos) << v;
}

TEST(Probes, FileLayoutReproducesOpenFoamV1912Example) {
    // case-workflow.md 2.6: the p file of a v1912 run, probe 2 outside the domain.
    TempCase c;
    ParticleStore<2> store;
    store.addVectorField("x", Dimensions::length());
    store.addScalarField("h", Dimensions::length());
    store.addScalarField("p", Dimensions::pressure());
    store.addVectorField("U", Dimensions::velocity());
    store.addSet("fluid", "water", 2);
    store.vector("x")[0] = Eigen::Vector2d(0.05, 0.05);
    store.vector("x")[1] = Eigen::Vector2d(0.02, 0.08);
    store.scalar("h") = {0.01, 0.01};
    auto fo = make("gauges",
                   "type probes; fields (p U);"
                   "probeLocations ((0.05 0.05 0.005) (0.02 0.08 0.005) (5 5 5));",
                   c.context("0", 6));
    store.scalar("p") = {0.645768, -0.376323};
    store.vector("U")[0] = Eigen::Vector2d(-0.0541835, 0.00366887);
    store.vector("U")[1] = Eigen::Vector2d(-0.0768514, 0.105966);
    fo->step(store, SampleTime{0.005, 1, false});
    store.scalar("p") = {-0.0216972, -0.628099};
    fo->step(store, SampleTime{0.01, 2, false});

    const fs::path dir = c.root() / "postProcessing" / "gauges" / "0";
    EXPECT_EQ(readText(dir / "p"),
              "# Probe 0 (0.05 0.05 0.005)\n"
              "# Probe 1 (0.02 0.08 0.005)\n"
              "# Probe 2 (5 5 5)  # Not Found\n"
              "#       Probe             0             1             2\n"
              "#        Time\n"
              "        0.005      0.645768     -0.376323       -1e+300\n"
              "         0.01    -0.0216972     -0.628099       -1e+300\n");
    // The vector row of the same section (its two probes), then the Not Found probe.
    const std::string U = readText(dir / "U");
    EXPECT_NE(U.find("\n        0.005             (-0.0541835 0.00366887 0)             (-0.0768514 0.105966 0)"
                     "             (-1e+300 -1e+300 -1e+300)\n"),
              std::string::npos)
        << U;
}

TEST(Probes, ExactTextOfTwoProbesThreeRowsWithNotFoundProbe) {
    TempCase c;
    Grid g;
    auto fo = make("gauges", "type probes; fields (rho v); probeLocations ((0.12 0.21 0) (5 5 5));",
                   c.context("0", 6));
    const int warningsBefore = warningCount();
    const double times[] = {0.005, 0.01, 0.015};
    for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 9; ++k) {
            g.store.scalar("rho")[k] = 1000 + k + 0.25 * r;
            g.store.vector("v")[k] = Eigen::Vector2d(k + r, -2.0 * k);
        }
        // In the last row particle 8 moves next to probe 0 and becomes its nearest particle.
        if (r == 2) g.store.vector("x")[8] = Eigen::Vector2d(0.125, 0.205);
        fo->step(g.store, SampleTime{times[r], r + 1, false});
    }
    EXPECT_EQ(warningCount() - warningsBefore, 1) << "one warning for the Not Found probe, at the first sample";

    const fs::path dir = c.root() / "postProcessing" / "gauges" / "0";
    const std::string header =
        "# Probe 0 (0.12 0.21 0)\n"
        "# Probe 1 (5 5 5)  # Not Found\n"
        "#       Probe             0             1\n"
        "#        Time\n";
    EXPECT_EQ(readText(dir / "rho"), header +
                                         "        0.005          1007       -1e+300\n"
                                         "         0.01       1007.25       -1e+300\n"
                                         "        0.015        1008.5       -1e+300\n");
    EXPECT_EQ(readText(dir / "v"), header +
                                       "        0.005             (7 -14 0)             (-1e+300 -1e+300 -1e+300)\n"
                                       "         0.01             (8 -14 0)             (-1e+300 -1e+300 -1e+300)\n"
                                       "        0.015             (10 -16 0)             (-1e+300 -1e+300 -1e+300)\n");
}

TEST(Probes, MaxDistanceAndUnitOfProbeLocations) {
    TempCase c;
    Grid g;
    // [mm]: probe 0 at (0.1 0.1) exactly on particle 4; probe 1 at (0.15 0.1), 0.05 from particles
    // 4 and 5 (tie -> 4), beyond maxDistance 40 mm; probe 2 at (0.12 0.1), 0.02 from 4.
    auto fo = make("gauges",
                   "type probes; fields (rho); probeLocations ((100 100 0) (150 100 0) (120 100 0)) [mm];"
                   "maxDistance 40 [mm];",
                   c.context("0"));
    fo->step(g.store, SampleTime{1, 1, false});
    const fs::path file = c.root() / "postProcessing" / "gauges" / "0" / "rho";
    const std::string text = readText(file);
    EXPECT_NE(text.find("# Probe 0 (0.1 0.1 0)\n"), std::string::npos) << text;
    EXPECT_NE(text.find("# Probe 1 (0.15 0.1 0)  # Not Found\n"), std::string::npos) << text;
    EXPECT_NE(text.find("# Probe 2 (0.12 0.1 0)\n"), std::string::npos) << text;
    const auto rows = dataRows(file);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"1", "1004", "-1e+300", "1004"}));
}

TEST(Probes, UnknownFieldIsAnErrorListingTheStoreFields) {
    TempCase c;
    Grid g;
    auto fo = make("gauges", "type probes; fields (rho rhoo); probeLocations ((0 0 0));", c.context());
    try {
        fo->step(g.store, SampleTime{0.1, 1, false});
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        const std::string m = e.message();
        EXPECT_NE(m.find("'rhoo'"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'rho'"), std::string::npos) << m;
        for (const char* f : {"x", "v", "rho", "h", "m"}) EXPECT_NE(m.find(f), std::string::npos) << f << ": " << m;
        EXPECT_NE(e.where().entryPath.find("fields"), std::string::npos) << e.where().entryPath;
    }
    // Nothing was written.
    EXPECT_FALSE(fs::exists(c.root() / "postProcessing" / "gauges"));

    auto tensor = make("gauges", "type probes; fields (S); probeLocations ((0 0 0));", c.context());
    try {
        tensor->step(g.store, SampleTime{0.1, 1, false});
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("tensor"), std::string::npos) << e.message();
    }
}

TEST(Probes, BadSettingsAreErrors) {
    TempCase c;
    EXPECT_THROW(make("g", "type probes; fields (rho); probeLocations ((0 0 0)) [s];", c.context()), Error);
    EXPECT_THROW(make("g", "type probes; fields (rho); probeLocations ();", c.context()), Error);
    EXPECT_THROW(make("g", "type probes; fields (); probeLocations ((0 0 0));", c.context()), Error);
    EXPECT_THROW(make("g", "type probes; fields (rho); probeLocations ((0 0 0)); interpolation cell;", c.context()),
                 Error);
    EXPECT_THROW(make("g", "type probes; fields (rho); probeLocations ((0 0 0)); maxDistance -1;", c.context()),
                 Error);
    // Without h the default maxDistance (2 h) cannot be formed.
    ParticleStore<2> store;
    store.addVectorField("x", Dimensions::length());
    store.addScalarField("rho", Dimensions::density());
    store.addSet("s", "m", 1);
    auto fo = make("g", "type probes; fields (rho); probeLocations ((0 0 0));", c.context());
    EXPECT_THROW(fo->step(store, SampleTime{0, 1, false}), Error);
    auto ok = make("g", "type probes; fields (rho); probeLocations ((0 0 0)); maxDistance 1;", c.context());
    EXPECT_NO_THROW(ok->step(store, SampleTime{0, 1, false}));
}
