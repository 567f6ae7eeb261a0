// SPDX-License-Identifier: GPL-3.0-or-later
// caseSetupDict/remap: the particles of a stored 2D case made into a set of a 3D, planar or r-z
// case, with mass, momentum and the stress invariants kept (caseSetup/CaseRemap.hpp).

#include "caseSetup/CaseRemap.hpp"
#include "io/ParticleFieldIO.hpp"
#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

namespace {

using namespace era;
using era::test::expectError;
using era::test::parse;
namespace fs = std::filesystem;
constexpr Real pi = std::numbers::pi;

/// The fields eraCaseSetup writes for every particle (ParticleGenerator.hpp).
template <int D>
void addInitialFields(ParticleStore<D>& store) {
    store.addVectorField("x", Dimensions::length());
    store.addVectorField("v", Dimensions::velocity());
    store.addScalarField("m", Dimensions::mass());
    store.addScalarField("rho", Dimensions::density());
    store.addScalarField("e", Dimensions::specificEnergy());
    store.addScalarField("h", Dimensions::length());
    store.addLabelField("id");
}

/// J2 of a D x D deviatoric stress with the out-of-plane normal component -(trace).
template <class T>
Real secondInvariant(const T& S) {
    Eigen::Matrix3d full = Eigen::Matrix3d::Zero();
    full.topLeftCorner(S.rows(), S.cols()) = S;
    if (S.rows() == 2) full(2, 2) = -(S(0, 0) + S(1, 1));
    return 0.5 * (full.array() * full.array()).sum();
}

/// A source case on disk: system/controlDict and one time directory holding the set `liner`
/// (and `products`), 2D planar or axisymmetric.
class SourceCase {
public:
    SourceCase(bool axisymmetric, const std::vector<Eigen::Vector2d>& points, Real cellArea)
        : root_(fs::temp_directory_path() / ("eraRemapTest_" + std::to_string(::getpid()) + "_" +
                                             std::to_string(counter_++))) {
        fs::create_directories(root_ / "system");
        std::ofstream(root_ / "system" / "controlDict") << "FoamFile { version 2.0; format ascii; class dictionary; "
                                                          "object controlDict; }\n";
        ParticleStore<2> store;
        addInitialFields(store);
        store.addScalarField("epsP", Dimensions::none());
        store.addTensorField("S", Dimensions::pressure());
        store.addSet("liner", "copper", static_cast<Index>(points.size()));
        store.addSet("products", "compB", 1);
        for (Index i = 0; i < store.size(); ++i) {
            const Eigen::Vector2d p = i < static_cast<Index>(points.size()) ? points[i] : Eigen::Vector2d(0.05, 0.05);
            store.vector("x")[i] = p;
            store.vector("v")[i] = Eigen::Vector2d(100, 1000 + i);
            store.scalar("rho")[i] = 8930;
            store.scalar("m")[i] = 8930 * cellArea * (axisymmetric ? 2 * pi * p[0] : 1);
            store.scalar("e")[i] = 1e4;
            store.scalar("h")[i] = 7.5e-4;
            store.label("id")[i] = i;
            store.scalar("epsP")[i] = 0.5 + i;
            Eigen::Matrix2d S;
            S << 2e8, 5e7, 5e7, -5e7;  // hoop -(2e8 - 5e7) = -1.5e8
            store.tensor("S")[i] = S;
        }
        FieldWriteOptions options;
        options.location = "2e-05";
        fs::create_directories(root_ / "2e-05");
        writeParticleFields(root_ / "2e-05", store, options, axisymmetric ? "axisymmetric" : "planar");
    }
    ~SourceCase() { fs::remove_all(root_); }
    const fs::path& root() const { return root_; }

private:
    static inline int counter_ = 0;
    fs::path root_;
};

std::string remapDict(int dimension, const std::string& geometry, const std::string& entries) {
    return "dimension " + std::to_string(dimension) + "; " + geometry + " hdx 1.5; remap { jet { sourceCase \"SRC\"; " +
           entries + " } }";
}

template <int D>
ParticleStore<D> remap(const SourceCase& source, const std::string& text, bool axisymmetric = false,
                       std::vector<RemapSummary>* summary = nullptr) {
    std::string t = text;
    t.replace(t.find("SRC"), 3, source.root().string());
    const Dictionary dict = parse(t);
    ParticleStore<D> store;
    addInitialFields(store);
    remapParticles<D>(dict, fs::temp_directory_path(), axisymmetric, store, summary);
    return store;
}

TEST(Remap, CellSideIsContinuousAcrossTheAxisRule) {
    const Real r = 1e-3, l = 2 * r;
    const Real V = 2 * pi * r * l * l;  // the ring rule's volume at l = 2 r
    EXPECT_NEAR(remapCellSide(V, r, true), l, 1e-12);
    EXPECT_NEAR(remapCellSide(V * 1.0001, r, true), l, 1e-3 * l);
    // On the axis: a disc of radius l/2 and thickness l.
    EXPECT_NEAR(remapCellSide(pi * 0.25e-6 * 1e-3, 0, true), 1e-3, 1e-12);
    EXPECT_DOUBLE_EQ(remapCellSide(4e-6, 0.3, false), 2e-3);
}

TEST(Remap, RingRevolvedInto3DKeepsMassMomentumAndStress) {
    const Real dx = 5e-4, r = 5e-3;
    const SourceCase source(true, {Eigen::Vector2d(r, 0.1)}, dx * dx);
    std::vector<RemapSummary> summary;
    const auto store = remap<3>(source, remapDict(3, "", "time 2e-5; set liner; direction (0 0 1);"), false, &summary);
    const int n = static_cast<int>(std::lround(2 * pi * r / dx));
    ASSERT_EQ(store.size(), n);
    ASSERT_EQ(summary.size(), 1u);
    EXPECT_EQ(summary[0].sourceParticles, 1);
    EXPECT_NEAR(summary[0].mass, summary[0].sourceMass, 1e-15 * summary[0].sourceMass);
    const Real ringMass = 8930 * dx * dx * 2 * pi * r;
    Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
    for (Index i = 0; i < store.size(); ++i) {
        const Eigen::Vector3d x = store.vector("x")[i], v = store.vector("v")[i];
        EXPECT_NEAR(std::hypot(x[0], x[1]), r, 1e-15);
        EXPECT_DOUBLE_EQ(x[2], 0.1);
        EXPECT_DOUBLE_EQ(store.scalar("m")[i], ringMass / n);
        // The velocity is radial 100 and axial 1000.
        EXPECT_NEAR(v.dot(Eigen::Vector3d(x[0], x[1], 0) / r), 100, 1e-9);
        EXPECT_DOUBLE_EQ(v[2], 1000);
        momentum += store.scalar("m")[i] * v;
        // The stress in the particle's (e_r, e_theta, e_z) frame is the source's.
        const Eigen::Matrix3d S = store.tensor("S")[i];
        const Eigen::Vector3d er(x[0] / r, x[1] / r, 0), ez(0, 0, 1), et = ez.cross(er);
        EXPECT_NEAR(er.dot(S * er), 2e8, 1);
        EXPECT_NEAR(er.dot(S * ez), 5e7, 1);
        EXPECT_NEAR(ez.dot(S * ez), -5e7, 1);
        EXPECT_NEAR(et.dot(S * et), -1.5e8, 1);
        EXPECT_NEAR(S.trace(), 0, 1e-6);
        EXPECT_DOUBLE_EQ(store.scalar("epsP")[i], 0.5);
        EXPECT_DOUBLE_EQ(store.scalar("e")[i], 1e4);
        EXPECT_NEAR(store.scalar("h")[i], 1.5 * std::cbrt(ringMass / n / 8930), 1e-15);
    }
    EXPECT_NEAR(momentum[2], ringMass * 1000, 1e-12 * ringMass * 1000);
    EXPECT_NEAR(momentum.head<2>().norm(), 0, 1e-12 * ringMass * 100);
}

TEST(Remap, CellAcrossTheAxisBecomesOneParticleOnIt) {
    // A ring of radius 0.1 mm with the area of 1 mm^2: its cell reaches across the axis.
    const SourceCase source(true, {Eigen::Vector2d(1e-4, 0.1)}, 1e-6);
    const auto store = remap<3>(source, remapDict(3, "", "time 2e-5; set liner;"));
    ASSERT_EQ(store.size(), 1);
    EXPECT_DOUBLE_EQ(store.vector("x")[0][0], 0);
    EXPECT_DOUBLE_EQ(store.vector("x")[0][2], 0);
    EXPECT_DOUBLE_EQ(store.scalar("m")[0], 8930 * 1e-6 * 2 * pi * 1e-4);
    EXPECT_DOUBLE_EQ(store.vector("v")[0][0], 0);  // no radial velocity on the axis
}

TEST(Remap, MeridianSectionMirroredIntoPlanar) {
    const Real dx = 5e-4;
    const SourceCase source(true, {Eigen::Vector2d(2e-3, 0.1), Eigen::Vector2d(3e-3, 0.1)}, dx * dx);
    const auto store = remap<2>(source, remapDict(2, "", "time 2e-5; set liner; origin (0 0.01 0);"));
    ASSERT_EQ(store.size(), 4);
    Real mass = 0;
    for (Index i = 0; i < store.size(); ++i) {
        const Eigen::Vector2d x = store.vector("x")[i], v = store.vector("v")[i];
        const Eigen::Matrix2d S = store.tensor("S")[i];
        EXPECT_NEAR(x[1], 0.11, 1e-15);
        EXPECT_NEAR(v[0], x[0] > 0 ? 100 : -100, 1e-12);
        EXPECT_NEAR(S(0, 1), x[0] > 0 ? 5e7 : -5e7, 1e-6);
        EXPECT_NEAR(secondInvariant(S), secondInvariant(Eigen::Matrix2d{{2e8, 5e7}, {5e7, -5e7}}), 1);
        EXPECT_NEAR(store.scalar("m")[i], 8930 * dx * dx, 1e-15);
        mass += store.scalar("m")[i];
    }
    EXPECT_NEAR(mass, 4 * 8930 * dx * dx, 1e-14);  // per unit depth: the section twice
}

TEST(Remap, PlanarTurnedOntoANewAxisWithSelection) {
    const Real dx = 5e-4;
    const SourceCase source(false, {Eigen::Vector2d(0, 0.1), Eigen::Vector2d(0, 0.2)}, dx * dx);
    const auto store = remap<2>(source, remapDict(2, "", "time latestTime; set liner; direction (1 0 0); "
                                                         "region { type box; min (-1 0.15 0); max (1 1 0); }"));
    ASSERT_EQ(store.size(), 1);  // the particle at y = 0.2 only
    // The source's y becomes +x, its x becomes -y (the frame's x = y cross z).
    EXPECT_NEAR(store.vector("x")[0][0], 0.2, 1e-15);
    EXPECT_NEAR(store.vector("x")[0][1], 0, 1e-15);
    EXPECT_NEAR(store.vector("v")[0][0], 1001, 1e-9);
    EXPECT_NEAR(store.vector("v")[0][1], -100, 1e-9);
    EXPECT_DOUBLE_EQ(store.scalar("m")[0], 8930 * dx * dx);
    EXPECT_NEAR(store.scalar("h")[0], 1.5 * dx, 1e-15);
    EXPECT_NEAR(secondInvariant(store.tensor("S")[0]), secondInvariant(Eigen::Matrix2d{{2e8, 5e7}, {5e7, -5e7}}), 1);
    EXPECT_DOUBLE_EQ(store.scalar("epsP")[0], 1.5);
}

TEST(Remap, AxisymmetricKeepsRingsAndMinimumSpeedSelects) {
    const SourceCase source(true, {Eigen::Vector2d(2e-3, 0.1), Eigen::Vector2d(3e-3, 0.1)}, 2.5e-7);
    const auto store = remap<2>(source, remapDict(2, "geometry axisymmetric;",
                                                  "time 2e-5; set liner; minimumSpeed 1005.5; fields (epsP);"),
                                true);
    ASSERT_EQ(store.size(), 1);  // only the second particle moves at more than 1005.5 m/s
    EXPECT_DOUBLE_EQ(store.vector("x")[0][0], 3e-3);
    EXPECT_DOUBLE_EQ(store.scalar("m")[0], 8930 * 2.5e-7 * 2 * pi * 3e-3);
    EXPECT_NEAR(store.scalar("h")[0], 1.5 * 5e-4, 1e-15);
}

TEST(Remap, ErrorsNameTheEntryAndTheChoices) {
    const SourceCase rz(true, {Eigen::Vector2d(2e-3, 0.1)}, 2.5e-7);
    const SourceCase planar(false, {Eigen::Vector2d(2e-3, 0.1)}, 2.5e-7);
    expectError([&] { remap<3>(rz, remapDict(3, "", "time 2e-5; set slug;")); }, "remap/jet/set",
                {"no set 'slug'", "liner", "products"});
    expectError([&] { remap<3>(rz, remapDict(3, "", "time 1e-5; set liner;")); }, "remap/jet/time",
                {"no time 1e-05", "2e-05", "latestTime"});
    expectError([&] { remap<3>(planar, remapDict(3, "", "time 2e-5; set liner;")); }, "remap/jet/sourceCase",
                {"2D planar", "planar case only"});
    expectError([&] { remap<3>(rz, remapDict(3, "", "time 2e-5; set liner; minimumSpeed 1e5;")); }, "remap/jet",
                {"selects no particle"});
    expectError([&] { remap<3>(rz, remapDict(3, "", "time 2e-5; set liner; fields (T);")); }, "remap/jet/fields",
                {"no scalar field 'T'", "epsP"});
    expectError([&] { remap<3>(rz, "dimension 3; remap { jet { sourceCase \"SRC/none\"; time 2e-5; set liner; } }"); },
                "remap/jet/sourceCase", {"does not exist"});
}

}  // namespace
