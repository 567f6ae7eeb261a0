// SPDX-License-Identifier: GPL-3.0-or-later
#include "HydroTestCase.hpp"
#include "sph/GhostParticles.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace era;

namespace {
Dictionary boundaries(const std::string& text) { return Dictionary::readString(text, "boundariesTest"); }

/// A cartesian lattice of spacing dx filling [0, nx dx) x [0, ny dx), cell centres.
std::vector<Dim<2>::Vector> lattice(int nx, int ny, Real dx) {
    std::vector<Dim<2>::Vector> x;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) x.emplace_back((i + 0.5) * dx, (j + 0.5) * dx);
    return x;
}

/// Densities by summation of a uniform gas filling the lattice, with the given boundaries.
std::vector<Real> latticeDensity(const std::string& boundaryText, int nx, int ny, Real dx) {
    const auto x = lattice(nx, ny, dx);
    era::testing::HydroTestCase<2> c("kernel quinticSpline;", boundaryText, "", static_cast<Index>(x.size()));
    c.store.vector("x") = x;
    for (auto& m : c.store.scalar("m")) m = dx * dx;
    for (auto& h : c.store.scalar("h")) h = 1.3 * dx;
    for (auto& r : c.store.scalar("rho")) r = 1;
    c.run({Stage::neighbours, Stage::density});
    return c.store.scalar("rho");
}
}  // namespace

TEST(MirrorBoundary, imagesPositionAndVelocityAcrossThePlane) {
    const auto b = GhostBoundary<2>::New("w", boundaries("type symmetryPlane; point (1 0 0); normal (1 1 0);"));
    std::vector<ImageMap<2>> images;
    const Dim<2>::Vector x(0.5, 0.3);  // 0.2 / sqrt(2) inside
    b->images(x, 0.1, images);
    EXPECT_TRUE(images.empty());
    b->images(x, 0.2, images);
    ASSERT_EQ(images.size(), 1u);
    const Dim<2>::Vector image = images[0].mapPosition(x);
    EXPECT_NEAR((image - Dim<2>::Vector(0.7, 0.5)).norm(), 0, 1e-15);
    const Dim<2>::Vector v = images[0].mapVelocity(Dim<2>::Vector(1, 0));
    EXPECT_NEAR((v - Dim<2>::Vector(0, -1)).norm(), 0, 1e-15);  // normal part reversed, tangential kept
}

TEST(MirrorBoundary, noSlipWallReversesTheWholeVelocity) {
    const auto b = GhostBoundary<1>::New("w", boundaries("type wall; slip no; point (0 0 0); normal (-1 0 0);"));
    std::vector<ImageMap<1>> images;
    b->images(Dim<1>::Vector(0.05), 0.1, images);
    ASSERT_EQ(images.size(), 1u);
    EXPECT_DOUBLE_EQ(images[0].mapPosition(Dim<1>::Vector(0.05))[0], -0.05);
    EXPECT_DOUBLE_EQ(images[0].mapVelocity(Dim<1>::Vector(2))[0], -2);
    const auto slip = GhostBoundary<2>::New("w", boundaries("type wall; point (0 0 0); normal (-1 0 0);"));
    std::vector<ImageMap<2>> images2;
    slip->images(Dim<2>::Vector(0.05, 0), 0.1, images2);
    ASSERT_EQ(images2.size(), 1u);
    EXPECT_NEAR((images2[0].mapVelocity(Dim<2>::Vector(2, 3)) - Dim<2>::Vector(-2, 3)).norm(), 0, 1e-15);
}

TEST(MirrorBoundary, reflectsAParticleThatCrossed) {
    const auto b = GhostBoundary<2>::New("w", boundaries("type wall; point (0 0 0); normal (-1 0 0);"));
    Dim<2>::Vector x(-0.01, 0.5), v(-3, 1);
    EXPECT_TRUE(b->enforce(x, v));
    EXPECT_NEAR((x - Dim<2>::Vector(0.01, 0.5)).norm(), 0, 1e-15);
    EXPECT_NEAR((v - Dim<2>::Vector(3, 1)).norm(), 0, 1e-15);
    EXPECT_FALSE(b->enforce(x, v));
}

TEST(PeriodicBoundary, imagesAndWrapsAcrossBothPlanes) {
    const auto b = GhostBoundary<2>::New("p", boundaries("type periodic; origin (0 0 0); period (0 2 0);"));
    std::vector<ImageMap<2>> images;
    const Dim<2>::Vector low(0.3, 0.05), high(0.3, 1.9), middle(0.3, 1);
    b->images(middle, 0.2, images);
    EXPECT_TRUE(images.empty());
    b->images(low, 0.2, images);
    b->images(high, 0.2, images);
    ASSERT_EQ(images.size(), 2u);
    EXPECT_NEAR((images[0].mapPosition(low) - Dim<2>::Vector(0.3, 2.05)).norm(), 0, 1e-15);
    EXPECT_NEAR((images[1].mapPosition(high) - Dim<2>::Vector(0.3, -0.1)).norm(), 0, 1e-15);
    Dim<2>::Vector x(0.3, 4.5), v(1, 1);
    EXPECT_TRUE(b->enforce(x, v));
    EXPECT_NEAR((x - Dim<2>::Vector(0.3, 0.5)).norm(), 0, 1e-15);
    x = {0.3, -0.5};
    EXPECT_TRUE(b->enforce(x, v));
    EXPECT_NEAR((x - Dim<2>::Vector(0.3, 1.5)).norm(), 0, 1e-15);
}

TEST(GhostBoundary, badInputNamesTheEntryAndTheChoices) {
    try {
        GhostBoundary<2>::New("w", boundaries("type wal; point (0 0 0); normal (1 0 0);"));
        FAIL();
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("did you mean 'wall'"), std::string::npos) << what;
        EXPECT_NE(what.find("symmetryPlane"), std::string::npos) << what;
    }
    // a normal out of the plane of a 2D case
    EXPECT_THROW(GhostBoundary<2>::New("w", boundaries("type wall; point (0 0 0); normal (0 0 1);")), Error);
    EXPECT_THROW(GhostBoundary<3>::New("w", boundaries("type wall; point (0 0 0); normal (0 0 0);")), Error);
    EXPECT_THROW(GhostBoundary<2>::New("p", boundaries("type periodic; origin (0 0 0); period (0 0 1);")), Error);
}

// Two walls meeting at a corner: the ghosts of each, and the corner's images of images.
TEST(GhostParticles, cornerOfTwoWallsHasImagesOfImages) {
    const Dictionary dict = boundaries(
        "left { type wall; point (0 0 0); normal (-1 0 0); } bottom { type wall; point (0 0 0); normal (0 -1 0); }");
    GhostParticles<2> ghosts(&dict);
    const auto x = lattice(10, 10, 0.1);  // 100 particles in the unit square
    ghosts.build(x, 100, 0.25);           // within 0.25 of a wall: 2 columns / rows
    // left wall: 2 columns x 10 = 20; bottom wall: 2 rows x 10 = 20 images of owned + 2 x 2 corner
    EXPECT_EQ(ghosts.size(), 44);
    std::vector<Dim<2>::Vector> all;
    ghosts.extendPositions(x, 100, all);
    int corner = 0;
    for (Index g = 100; g < static_cast<Index>(all.size()); ++g) {
        EXPECT_TRUE(all[g][0] < 0 || all[g][1] < 0);  // every ghost lies outside the domain
        if (all[g][0] < 0 && all[g][1] < 0) ++corner;
    }
    EXPECT_EQ(corner, 4);
}

TEST(GhostParticles, periodicReachLongerThanThePeriodIsAnError) {
    const Dictionary dict = boundaries("tube { type periodic; origin (0 0 0); period (0 0.1 0); }");
    GhostParticles<2> ghosts(&dict);
    EXPECT_THROW(ghosts.build(lattice(4, 4, 0.025), 16, 0.2), Error);
}

// A uniform lattice in a doubly periodic box: every particle sees the same neighbourhood, so
// the summation density is the same everywhere, equal to the lattice sum of the kernel.
TEST(GhostParticles, periodicBoxGivesUniformSummationDensity) {
    const auto rho = latticeDensity(
        "x { type periodic; origin (0 0 0); period (1 0 0); } y { type periodic; origin (0 0 0); period (0 1 0); }",
        20, 20, 0.05);
    for (Real r : rho) EXPECT_NEAR(r, rho[0], 1e-12);
    EXPECT_NEAR(rho[0], 1.0, 2e-3);  // the quintic spline's lattice sum at h = 1.3 dx
}

// Mirror walls on all four sides of a cell-centred lattice: the images fill the missing half of
// the kernel, so the particles next to the walls get the interior density.
TEST(GhostParticles, mirrorWallsRestoreTheInteriorDensityAtTheWall) {
    const auto free = latticeDensity("", 20, 20, 0.05);
    const auto walls = latticeDensity(
        "left { type wall; point (0 0 0); normal (-1 0 0); } right { type wall; point (1 0 0); normal (1 0 0); } "
        "bottom { type wall; point (0 0 0); normal (0 -1 0); } top { type wall; point (0 1 0); normal (0 1 0); }",
        20, 20, 0.05);
    const Real interior = walls[10 * 20 + 10];
    EXPECT_LT(free[0], 0.6 * interior);  // the free lattice's corner particle, dx/2 from both edges, has half
    for (Real r : walls) EXPECT_NEAR(r, interior, 1e-12);
}
