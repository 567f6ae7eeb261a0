// SPDX-License-Identifier: GPL-3.0-or-later
// Inside/outside tests of every geometry primitive in every dimension it supports, composites,
// transforms, bounds and input errors.

#include "caseSetup/Geometry.hpp"
#include "caseSetup/Polygon.hpp"
#include <Eigen/Geometry>
#include "TestSupport.hpp"

#include <cmath>
#include <numbers>

using namespace era;
using era::test::expectError;
using era::test::parse;

namespace {

constexpr Real eps = 1e-9;  // "just inside / just outside" offset [m]

std::unique_ptr<Geometry> shape(const std::string& text, int dim) { return Geometry::New(parse(text), dim); }

Vector3 V(Real x, Real y = 0, Real z = 0) { return Vector3(x, y, z); }

}  // namespace

// ---- box ---------------------------------------------------------------------------------------

TEST(Box, FacesIn3D) {
    auto g = shape("type box; min (0 -1 2); max (1 2 5);", 3);
    const Vector3 c = V(0.5, 0.5, 3.5);
    EXPECT_TRUE(g->inside(c));
    const Vector3 lo = V(0, -1, 2), hi = V(1, 2, 5);
    for (int k = 0; k < 3; ++k) {
        Vector3 p = c;
        p[k] = lo[k] + eps;
        EXPECT_TRUE(g->inside(p)) << "face min " << k;
        p[k] = lo[k] - eps;
        EXPECT_FALSE(g->inside(p)) << "face min " << k;
        p[k] = hi[k] - eps;
        EXPECT_TRUE(g->inside(p)) << "face max " << k;
        p[k] = hi[k] + eps;
        EXPECT_FALSE(g->inside(p)) << "face max " << k;
    }
    const BoundingBox b = g->bounds();
    EXPECT_EQ(b.min, lo);
    EXPECT_EQ(b.max, hi);
}

TEST(Box, TwoAndOneDimensionsIgnoreUnusedComponents) {
    // max z = min z is fine in 2D; a z offset in the point is ignored.
    auto g2 = shape("type box; min (0 0 0); max (1 2 0);", 2);
    EXPECT_TRUE(g2->inside(V(1 - eps, 2 - eps, 7)));
    EXPECT_FALSE(g2->inside(V(1 + eps, 1)));
    EXPECT_FALSE(g2->inside(V(0.5, -eps)));
    EXPECT_EQ(g2->bounds().max, V(1, 2, 0));
    auto g1 = shape("type box; min (-1 0 0); max (3 0 0);", 1);
    EXPECT_TRUE(g1->inside(V(-1 + eps, 5, 5)));
    EXPECT_FALSE(g1->inside(V(3 + eps)));
}

TEST(Box, MinMustBeBelowMax) {
    expectError([] { shape("type box; min (0 0 0); max (1 0 1);", 3); }, "max", {"min", "max"});
    expectError([] { shape("type box; min (0 0 0); max (-1 1 0);", 2); }, "max", {"max"});
}

// ---- sphere ------------------------------------------------------------------------------------

TEST(Sphere, BallDiscSegment) {
    const Real r = 2;
    auto g3 = shape("type sphere; centre (1 2 3); radius 2;", 3);
    const Vector3 c = V(1, 2, 3);
    const Vector3 dir = V(1, -2, 2).normalized();
    EXPECT_TRUE(g3->inside(c + (r - eps) * dir));
    EXPECT_FALSE(g3->inside(c + (r + eps) * dir));
    EXPECT_FALSE(g3->inside(c + V(0, 0, r + eps)));

    auto g2 = shape("type sphere; centre (1 2 0); radius 2;", 2);
    const Real a = 0.3;
    EXPECT_TRUE(g2->inside(V(1 + (r - eps) * std::cos(a), 2 + (r - eps) * std::sin(a), 9)));
    EXPECT_FALSE(g2->inside(V(1 + (r + eps) * std::cos(a), 2 + (r + eps) * std::sin(a))));

    auto g1 = shape("type sphere; centre (1 0 0); radius 2;", 1);
    EXPECT_TRUE(g1->inside(V(-1 + eps)));
    EXPECT_FALSE(g1->inside(V(-1 - eps)));
    EXPECT_TRUE(g1->inside(V(3 - eps)));
    EXPECT_FALSE(g1->inside(V(3 + eps)));
    EXPECT_EQ(g1->bounds().min, V(-1));
    EXPECT_EQ(g1->bounds().max, V(3));
}

TEST(Sphere, RadiusMustBePositive) {
    expectError([] { shape("type sphere; centre (0 0 0); radius -1;", 3); }, "radius", {"radius", "> 0"});
    expectError([] { shape("type sphere; centre (0 0 0); radius 0;", 2); }, "radius", {"radius"});
}

TEST(Sphere, UnitsAreApplied) {
    auto mm = shape("type sphere; centre (10 0 0) [mm]; radius 5 [mm];", 3);
    EXPECT_TRUE(mm->inside(V(0.015 - eps)));
    EXPECT_FALSE(mm->inside(V(0.015 + eps)));
    EXPECT_NEAR(mm->bounds().min[0], 0.005, 1e-15);
}

// ---- cylinder ----------------------------------------------------------------------------------

TEST(Cylinder, Finite3DAlongOblique) {
    auto g = shape("type cylinder; point1 (1 1 1); point2 (3 2 3); radius 0.5;", 3);
    const Vector3 p1 = V(1, 1, 1), p2 = V(3, 2, 3);
    const Vector3 a = (p2 - p1).normalized();
    const Vector3 n = a.unitOrthogonal();
    const Vector3 mid = (p1 + p2) / 2;
    EXPECT_TRUE(g->inside(mid + (0.5 - eps) * n));
    EXPECT_FALSE(g->inside(mid + (0.5 + eps) * n));
    EXPECT_TRUE(g->inside(p1 + eps * a + 0.4 * n));   // just inside the first end cap
    EXPECT_FALSE(g->inside(p1 - eps * a + 0.4 * n));  // just outside it
    EXPECT_TRUE(g->inside(p2 - eps * a));
    EXPECT_FALSE(g->inside(p2 + eps * a));
    // Bounds of the end discs: r sqrt(1 - ahat_k^2) beyond the end points.
    const BoundingBox b = g->bounds();
    for (int k = 0; k < 3; ++k) {
        const Real reach = 0.5 * std::sqrt(1 - a[k] * a[k]);
        EXPECT_NEAR(b.min[k], std::min(p1[k], p2[k]) - reach, 1e-14);
        EXPECT_NEAR(b.max[k], std::max(p1[k], p2[k]) + reach, 1e-14);
    }
}

TEST(Cylinder, RectangleIn2DAndSegmentIn1D) {
    // Rectangle of half-width 1 about the segment (0 0)-(4 4).
    auto g = shape("type cylinder; point1 (0 0 0); point2 (4 4 0); radius 1;", 2);
    const Vector3 a = V(1, 1).normalized(), n = V(-1, 1).normalized();
    EXPECT_TRUE(g->inside(V(2, 2) + (1 - eps) * n));
    EXPECT_FALSE(g->inside(V(2, 2) + (1 + eps) * n));
    EXPECT_TRUE(g->inside(V(0, 0) + eps * a + 0.9 * n));   // corner region: a rectangle, not a capsule
    EXPECT_FALSE(g->inside(V(0, 0) - eps * a + 0.1 * n));
    EXPECT_NEAR(g->bounds().min[0], -std::sqrt(0.5), 1e-14);
    EXPECT_NEAR(g->bounds().max[1], 4 + std::sqrt(0.5), 1e-14);

    auto g1 = shape("type cylinder; point1 (2 0 0); point2 (-1 0 0);", 1);  // radius optional in 1D
    EXPECT_TRUE(g1->inside(V(-1 + eps)));
    EXPECT_FALSE(g1->inside(V(-1 - eps)));
    EXPECT_TRUE(g1->inside(V(2 - eps)));
    EXPECT_FALSE(g1->inside(V(2 + eps)));
}

TEST(Cylinder, AxisMustHaveLength) {
    expectError([] { shape("type cylinder; point1 (1 1 0); point2 (1 1 0); radius 1;", 3); }, "point2",
                {"zero length"});
    // In 2D only x and y count: points differing only in z coincide.
    expectError([] { shape("type cylinder; point1 (1 1 0); point2 (1 1 5); radius 1;", 2); }, "point2",
                {"coincide"});
    expectError([] { shape("type cylinder; point1 (0 0 0); point2 (1 0 0); radius -2;", 3); }, "radius",
                {"radius"});
}

// ---- annulus -----------------------------------------------------------------------------------

TEST(Annulus, TubeIn3D) {
    auto g = shape("type annulus; point1 (0 0 0); point2 (0 0 5); innerRadius 1; outerRadius 2;", 3);
    EXPECT_TRUE(g->inside(V(1 + eps, 0, 2)));
    EXPECT_FALSE(g->inside(V(1 - eps, 0, 2)));
    EXPECT_TRUE(g->inside(V(0, -(2 - eps), 2)));
    EXPECT_FALSE(g->inside(V(0, -(2 + eps), 2)));
    EXPECT_FALSE(g->inside(V(1.5, 0, -eps)));
    EXPECT_TRUE(g->inside(V(1.5, 0, 5 - eps)));
    EXPECT_FALSE(g->inside(V(0, 0, 2)));  // the bore
}

TEST(Annulus, RingIn2DAndNotIn1D) {
    auto g = shape("type annulus; centre (1 1 0); innerRadius 1; outerRadius 2;", 2);
    const Vector3 d = V(0.6, 0.8);
    EXPECT_TRUE(g->inside(V(1, 1) + (1 + eps) * d));
    EXPECT_FALSE(g->inside(V(1, 1) + (1 - eps) * d));
    EXPECT_TRUE(g->inside(V(1, 1) + (2 - eps) * d));
    EXPECT_FALSE(g->inside(V(1, 1) + (2 + eps) * d));
    EXPECT_EQ(g->bounds().min, V(-1, -1));

    expectError([] { shape("type annulus; centre (0 0 0); innerRadius 1; outerRadius 2;", 1); }, "type",
                {"annulus", "1D"});
    expectError([] { shape("type annulus; centre (0 0 0); innerRadius 2; outerRadius 2;", 2); }, "innerRadius",
                {"innerRadius", "outerRadius"});
    expectError([] { shape("type annulus; centre (0 0 0); innerRadius -1; outerRadius 2;", 2); }, "innerRadius",
                {">= 0"});
}

// ---- polygon -----------------------------------------------------------------------------------

TEST(Polygon, ConcaveEitherOrientation) {
    // An L: the notch (1..2, 1..2) is outside.
    const std::string ccw = "type polygon; points ((0 0 0) (2 0 0) (2 1 0) (1 1 0) (1 2 0) (0 2 0));";
    const std::string cw = "type polygon; points ((0 2 0) (1 2 0) (1 1 0) (2 1 0) (2 0 0) (0 0 0));";
    for (const auto& text : {ccw, cw}) {
        auto g = shape(text, 2);
        EXPECT_TRUE(g->inside(V(0.5, 1.5)));
        EXPECT_TRUE(g->inside(V(1.5, 0.5)));
        EXPECT_FALSE(g->inside(V(1.5, 1.5)));           // notch
        EXPECT_TRUE(g->inside(V(1 - eps, 1.5)));        // just left of the notch edge
        EXPECT_FALSE(g->inside(V(1 + eps, 1.5)));
        EXPECT_TRUE(g->inside(V(1.5, 1 - eps)));        // just below it
        EXPECT_FALSE(g->inside(V(1.5, 1 + eps)));
        EXPECT_FALSE(g->inside(V(-eps, 0.5)));
        EXPECT_FALSE(g->inside(V(0.5, 2 + eps)));
        EXPECT_NEAR(std::abs(dynamic_cast<const Polygon&>(*g).signedArea()), 3, 1e-14);
    }
    EXPECT_GT(dynamic_cast<const Polygon&>(*shape(ccw, 2)).signedArea(), 0);
    EXPECT_LT(dynamic_cast<const Polygon&>(*shape(cw, 2)).signedArea(), 0);
}

TEST(Polygon, ManyVerticesMatchesDisc) {
    // A 720-gon inscribed in the unit circle: inside the circle of radius cos(pi/720) and
    // outside radius 1 (exercises the y bins).
    std::string pts;
    const int n = 720;
    for (int i = 0; i < n; ++i) {
        const Real a = 2 * std::numbers::pi * i / n;
        pts += "(" + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0) ";
    }
    auto g = shape("type polygon; points (" + pts + ");", 2);
    const Real rin = std::cos(std::numbers::pi / n) - 1e-5;  // std::to_string rounds to 1e-6
    for (int k = 0; k < 1000; ++k) {
        const Real a = 0.00731 * k * 2 * std::numbers::pi;
        EXPECT_TRUE(g->inside(V(rin * std::cos(a), rin * std::sin(a))));
        EXPECT_FALSE(g->inside(V((1 + 1e-5) * std::cos(a), (1 + 1e-5) * std::sin(a))));
    }
}

TEST(Polygon, PrismIn3DAndErrors) {
    auto g = shape("type polygon; points ((0 0 0) (4 0 0) (0 3 0)) [mm]; extrude (1 2) [mm];", 3);
    EXPECT_TRUE(g->inside(V(0.001, 0.001, 0.001 + eps)));
    EXPECT_FALSE(g->inside(V(0.001, 0.001, 0.001 - eps)));
    EXPECT_FALSE(g->inside(V(0.001, 0.001, 0.002 + eps)));
    EXPECT_FALSE(g->inside(V(0.0021, 0.0015, 0.0015)));  // beyond the hypotenuse 3x + 4y = 12 mm
    EXPECT_TRUE(g->inside(V(0.0019, 0.0015, 0.0015)));
    EXPECT_NEAR(g->bounds().max[2], 0.002, 1e-15);

    expectError([] { shape("type polygon; points ((0 0 0) (1 0 0) (0 1 0));", 1); }, "type", {"polygon", "1D"});
    expectError([] { shape("type polygon; points ((0 0 0) (1 0 0));", 2); }, "points", {"at least 3"});
    expectError([] { shape("type polygon; points ((0 0 0) (1 0 0) (2 0 0));", 2); }, "points", {"zero area"});
    expectError([] { shape("type polygon; points ((0 0 0) (1 0 0) (0 1 0)); extrude (2 1);", 3); }, "extrude",
                {"zmin < zmax"});
    expectError([] { shape("type polygon; points ((0 0 0) (1 0 0) (0 1 0));", 3); }, "", {"extrude"});
}

// ---- union and difference ----------------------------------------------------------------------

TEST(Composite, UnionAndDifference) {
    auto u = shape(R"(type union;
        shapes { a { type box; min (0 0 0); max (1 1 0); } b { type sphere; centre (2 0.5 0); radius 0.5; } })",
                   2);
    EXPECT_TRUE(u->inside(V(0.5, 0.5)));
    EXPECT_TRUE(u->inside(V(2.5 - eps, 0.5)));
    EXPECT_FALSE(u->inside(V(2.5 + eps, 0.5)));
    EXPECT_FALSE(u->inside(V(1.2, 0.95)));  // between the two
    EXPECT_EQ(u->bounds().min, V(0, 0));
    EXPECT_EQ(u->bounds().max, V(2.5, 1));

    auto d = shape(R"(type difference;
        shapes { plate { type box; min (0 0 0); max (4 4 0); }
                 hole  { type sphere; centre (2 2 0); radius 1; }
                 slot  { type box; min (3 0 0); max (5 1 0); } })",
                   2);
    EXPECT_TRUE(d->inside(V(0.5, 0.5)));
    EXPECT_FALSE(d->inside(V(2, 2)));
    EXPECT_FALSE(d->inside(V(2 + 1 - eps, 2)));
    EXPECT_TRUE(d->inside(V(2 + 1 + eps, 2)));
    EXPECT_FALSE(d->inside(V(3.5, 0.5)));
    EXPECT_TRUE(d->inside(V(3.5, 1 + eps)));
    EXPECT_EQ(d->bounds().max, V(4, 4));

    // Nested: a union inside a difference, in 3D.
    auto n = shape(R"(type difference;
        shapes { outer { type sphere; centre (0 0 0); radius 2; }
                 cut   { type union; shapes { x { type cylinder; point1 (-3 0 0); point2 (3 0 0); radius 0.5; }
                                               z { type cylinder; point1 (0 0 -3); point2 (0 0 3); radius 0.5; } } } })",
                   3);
    EXPECT_FALSE(n->inside(V(1.5, 0, 0)));
    EXPECT_FALSE(n->inside(V(0, 0.2, 1.5)));
    EXPECT_TRUE(n->inside(V(0, 1.5, 0)));
    EXPECT_TRUE(n->inside(V(1, 0.6, 0)));

    expectError([] { shape("type difference; shapes { a { type box; min (0 0 0); max (1 1 1); } }", 3); }, "shapes",
                {"at least 2"});
    expectError([] { shape("type union; shapes { a 1; }", 3); }, "shapes/a", {"not a shape"});
    expectError([] { shape("type union; shapes { a { type cone; } }", 3); }, "shapes/a/type", {"cone"});
}

// The half of a disc with r >= 0 (an axisymmetric case's sphere): inside both, bounds clipped.
TEST(Composite, Intersection) {
    auto h = shape(R"(type intersection;
        shapes { ball { type sphere; centre (0 0 0); radius 1; } positive { type box; min (0 -2 0); max (2 2 0); } })",
                   2);
    EXPECT_TRUE(h->inside(V(0.5, 0.5)));
    EXPECT_FALSE(h->inside(V(-0.1, 0)));       // in the ball, not the box
    EXPECT_FALSE(h->inside(V(1.5, 0)));        // in the box, not the ball
    EXPECT_EQ(h->bounds().min, V(0, -1));
    EXPECT_EQ(h->bounds().max, V(1, 1));
    expectError([] { shape("type intersection; shapes { a { type box; min (0 0 0); max (1 1 1); } }", 3); }, "shapes",
                {"at least 2"});
}

// ---- transform ---------------------------------------------------------------------------------

TEST(Transform, RotateThenTranslate) {
    // Box [0,2]x[0,1] rotated by 90 degrees about z -> [-1,0]x[0,2], then moved by (10 0 0).
    auto g = shape("type box; min (0 0 0); max (2 1 0); transform { rotate { axis (0 0 1); angle 90; } translate (10 0 0); }",
                   2);
    EXPECT_TRUE(g->inside(V(10 - 0.5, 1.5)));
    EXPECT_FALSE(g->inside(V(10 + 0.5, 1.5)));
    EXPECT_TRUE(g->inside(V(10 - 1 + eps, 2 - eps)));
    EXPECT_FALSE(g->inside(V(10 - 1 - eps, 1)));
    EXPECT_FALSE(g->inside(V(10 - 0.5, 2 + eps)));
    const BoundingBox b = g->bounds();
    EXPECT_NEAR(b.min[0], 9, 1e-14);
    EXPECT_NEAR(b.max[0], 10, 1e-14);
    EXPECT_NEAR(b.max[1], 2, 1e-14);
    EXPECT_EQ(b.min[2], 0);
    EXPECT_EQ(b.max[2], 0);
}

TEST(Transform, Oblique3DRotation) {
    // A thin plate rotated 30 degrees about x: a point along the rotated local y axis is inside.
    auto g = shape("type box; min (0 0 0); max (1 2 0.1); transform { rotate { axis (2 0 0); angle 30; } }", 3);
    const Real c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
    const Vector3 ey(0, c, s), ez(0, -s, c);
    EXPECT_TRUE(g->inside(V(0.5) + 1.9 * ey + 0.05 * ez));
    EXPECT_FALSE(g->inside(V(0.5) + 2.1 * ey + 0.05 * ez));
    EXPECT_TRUE(g->inside(V(0.5) + 1.0 * ey + (0.1 - eps) * ez));
    EXPECT_FALSE(g->inside(V(0.5) + 1.0 * ey + (0.1 + eps) * ez));
    EXPECT_FALSE(g->inside(V(0.5, 1.9, 0.05)));  // the unrotated position
}

TEST(Transform, Errors) {
    expectError([] { shape("type box; min (0 0 0); max (1 1 0); transform { rotate { axis (1 0 0); angle 10; } }", 2); },
                "transform/rotate/axis", {"(0 0 1)"});
    expectError([] { shape("type box; min (0 0 0); max (1 1 1); transform { rotate { axis (0 0 0); angle 10; } }", 3); },
                "transform/rotate/axis", {"non-zero"});
    expectError([] { shape("type box; min (0 0 0); max (1 0 0); transform { rotate { axis (0 0 1); angle 10; } }", 1); },
                "transform/rotate", {"1D"});
    // translate alone is fine in 1D
    auto g = shape("type box; min (0 0 0); max (1 0 0); transform { translate (5 3 0); }", 1);
    EXPECT_TRUE(g->inside(V(5.5)));
    EXPECT_FALSE(g->inside(V(0.5)));
}

// ---- selection errors --------------------------------------------------------------------------

TEST(Geometry, UnknownTypeListsValidTypes) {
    expectError([] { shape("type spere; centre (0 0 0); radius 1;", 3); }, "type",
                {"spere", "sphere", "annulus", "box", "cylinder", "difference", "polygon", "union"});
    expectError([] { shape("centre (0 0 0); radius 1;", 3); }, "", {"type"});
}

// ---- the OpenFOAM list form of `shapes` --------------------------------------------------------

TEST(Composite, ListOfDictionariesForm) {
    const std::string text = "r 0.5;\n"
                             "type difference;\n"
                             "shapes\n"
                             "(\n"
                             "    { type box; min (0 0 0) [mm]; max (4 4 0) [mm]; }\n"
                             "    { type sphere; centre (2 2 0) [mm]; radius $r [mm]; }\n"
                             ");\n";
    auto g = Geometry::New(parse(text), 2);
    EXPECT_TRUE(g->inside(V(0.0005, 0.0005)));
    EXPECT_FALSE(g->inside(V(0.002, 0.002)));
    EXPECT_FALSE(g->inside(V(0.0024, 0.002)));
    EXPECT_TRUE(g->inside(V(0.0026, 0.002)));

    // An error inside the list names the shape by its index, and the file line.
    const std::string bad = "type union;\n"
                            "shapes\n"
                            "(\n"
                            "    { type box; min (0 0 0); max (1 1 0); }\n"
                            "    { type sphere; centre (2 2 0);\n"
                            "      radius -1; }\n"
                            ");\n";
    const auto e = era::test::errorOf([&] { Geometry::New(parse(bad, "system/caseSetupDict"), 2); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->where().entryPath, "system/caseSetupDict/shapes/1/radius") << e->what();
    EXPECT_EQ(e->where().file, "system/caseSetupDict");
    EXPECT_EQ(e->where().line, 6) << e->what();

    // A keyword no shape reads is reported (the case-wide report cannot see inside the list).
    const int before = warningCount();
    Geometry::New(parse("type union; shapes ( { type sphere; centre (0 0 0); radius 1; radiuss 2; } );"), 3);
    EXPECT_EQ(warningCount(), before + 1);

    expectError([] { shape("type union; shapes ( box );", 3); }, "shapes", {"shape dictionary"});
    expectError([] { shape("type union; shapes 3( { type sphere; centre (0 0 0); radius 1; } );", 3); }, "shapes",
                {"announces 3"});
}
