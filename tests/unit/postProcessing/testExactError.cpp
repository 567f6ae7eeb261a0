// SPDX-License-Identifier: GPL-3.0-or-later
// exactError: norms vanish for particles set from the exact solution itself and equal a known
// perturbation; shock radii within a particle spacing; file layout; configuration errors.

#include "TestCase.hpp"
#include "core/Error.hpp"
#include "postProcessing/ExactError.hpp"
#include "postProcessing/NohExact.hpp"
#include "postProcessing/RiemannExact.hpp"
#include "postProcessing/SedovExact.hpp"

#include <cmath>
#include <functional>
#include <omp.h>

using namespace era;
using namespace era::testing;

namespace {

const char* sodEntries =
    "solution riemann; left { rho 1; u 0; p 1; } right { rho 0.125; u 0; p 0.1; } gamma 1.4; x0 0.5; axis 0; ";

template <int D>
std::unique_ptr<ExactError<D>> make(const std::string& body, const FunctionObjectContext& context = {}) {
    const Dictionary d = parse("check { type exactError; " + body + "}");
    auto fo = FunctionObject<D>::New("check", d.subDict("check"), context);
    auto* ee = dynamic_cast<ExactError<D>*>(fo.get());
    if (!ee) throw std::runtime_error("not an exactError");
    fo.release();
    return std::unique_ptr<ExactError<D>>(ee);
}

template <int D>
ParticleStore<D> emptyStore(Index n, bool withP) {
    ParticleStore<D> s;
    s.addVectorField("x", Dimensions::length());
    s.addVectorField("v", Dimensions::velocity());
    s.addScalarField("m", Dimensions::mass());
    s.addScalarField("rho", Dimensions::density());
    s.addScalarField("e", Dimensions::specificEnergy());
    if (withP) s.addScalarField("p", Dimensions::pressure());
    s.addSet("gas", "air", n);
    return s;
}

/// A 1D tube of n particles on [0, 1], fields from the Sod solution at t.
ParticleStore<1> sodTube(Index n, double t, bool withP) {
    const RiemannExact r({1, 0, 1}, {0.125, 0, 0.1}, 1.4);
    ParticleStore<1> s = emptyStore<1>(n, withP);
    const double dx = 1.0 / n;
    for (Index i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const double x = (i + 0.5) * dx;
        const ExactState e = r.at(x, t, 0.5);
        s.vector("x")[k][0] = x;
        s.vector("v")[k][0] = e.u;
        s.scalar("rho")[k] = e.rho;
        s.scalar("m")[k] = e.rho * dx;
        s.scalar("e")[k] = e.e;
        if (withP) s.scalar("p")[k] = e.p;
    }
    return s;
}

/// A 2D lattice (spacing dx, cells centred so that no particle sits on a lattice axis) over
/// [x0, x1] x [y0, y1], fields from a radial exact solution state(r) about the origin, where the
/// radius and the radial direction are given by `radius(x)` / `dir(x)`.
ParticleStore<2> radialLattice(double dx, double x0, double x1, double y0, double y1,
                               const std::function<ExactState(double)>& state,
                               const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& offset) {
    const Index nx = static_cast<Index>(std::lround((x1 - x0) / dx)), ny = static_cast<Index>(std::lround((y1 - y0) / dx));
    ParticleStore<2> s = emptyStore<2>(nx * ny, false);
    Index i = 0;
    for (Index a = 0; a < nx; ++a)
        for (Index b = 0; b < ny; ++b, ++i) {
            const auto k = static_cast<std::size_t>(i);
            const Eigen::Vector2d x(x0 + (a + 0.5) * dx, y0 + (b + 0.5) * dx);
            const Eigen::Vector2d o = offset(x);
            const double r = o.norm();
            const ExactState e = state(r);
            s.vector("x")[k] = x;
            s.vector("v")[k] = e.u * o / r;
            s.scalar("rho")[k] = e.rho;
            s.scalar("m")[k] = e.rho * dx * dx;
            s.scalar("e")[k] = e.e;
        }
    return s;
}

Eigen::Vector2d plane(const Eigen::Vector2d& x) { return x; }

}  // namespace

TEST(ExactError, RegisteredForAllDimensionsWithThreeSolutions) {
    EXPECT_TRUE(FunctionObject<1>::Registry::contains("exactError"));
    EXPECT_TRUE(FunctionObject<2>::Registry::contains("exactError"));
    EXPECT_TRUE(FunctionObject<3>::Registry::contains("exactError"));
    EXPECT_EQ(ExactSolution::Registry::words(), (std::vector<std::string>{"noh", "riemann", "sedov"}));
}

TEST(ExactError, SodTubeSetFromTheExactSolutionHasZeroNorms) {
    auto fo = make<1>(std::string(sodEntries) + "range (0.1 0.9); fields (rho v p e);");
    ParticleStore<1> s = sodTube(1000, 0.2, true);
    fo->check(s);
    const auto r = fo->evaluate(s, 0.2);
    EXPECT_EQ(r.count, 800);  // x = 0.1005 ... 0.8995
    ASSERT_EQ(r.norms.size(), 4u);
    for (const auto& n : r.norms) {
        EXPECT_EQ(n.L1, 0.0);
        EXPECT_EQ(n.L2, 0.0);
        EXPECT_EQ(n.Linf, 0.0);
    }
    EXPECT_FALSE(r.shock.has_value());
}

TEST(ExactError, SodNormsEqualAKnownPerturbation) {
    auto fo = make<1>(std::string(sodEntries) + "range (0.1 0.9); fields (rho v p e);");
    {
        // rho + 1e-3 everywhere: |f - fe| = 1e-3 at every particle, whatever the weights.
        ParticleStore<1> s = sodTube(1000, 0.2, true);
        for (double& rho : s.scalar("rho")) rho += 1e-3;
        fo->check(s);
        const auto r = fo->evaluate(s, 0.2);
        EXPECT_NEAR(r.norms[0].L1, 1e-3, 1e-14);
        EXPECT_NEAR(r.norms[0].L2, 1e-3, 1e-14);
        EXPECT_NEAR(r.norms[0].Linf, 1e-3, 1e-14);
        EXPECT_EQ(r.norms[1].L1, 0.0);
    }
    {
        // v + 0.02 on x < 0.5 only: half of the (equal) weights in range -> L1 = 0.01, L2 = 0.02/sqrt(2).
        ParticleStore<1> s = sodTube(1000, 0.2, true);
        for (std::size_t k = 0; k < 500; ++k) s.vector("v")[k][0] += 0.02;
        fo->check(s);
        const auto r = fo->evaluate(s, 0.2);
        EXPECT_NEAR(r.norms[1].L1, 0.01, 1e-13);
        EXPECT_NEAR(r.norms[1].L2, 0.02 / std::sqrt(2.0), 1e-13);
        EXPECT_NEAR(r.norms[1].Linf, 0.02, 1e-13);
        EXPECT_EQ(r.norms[0].L1, 0.0);
    }
    {
        // Particles at the wrong time: the L1 error of rho is about (jump) x (displacement) per
        // wave; it must be small but clearly non-zero.
        ParticleStore<1> s = sodTube(1000, 0.2, true);
        fo->check(s);
        const auto r = fo->evaluate(s, 0.21);
        EXPECT_GT(r.norms[0].L1, 1e-3);
        EXPECT_LT(r.norms[0].L1, 0.05);
    }
}

TEST(ExactError, PressureFromDensityAndEnergyWhenTheStoreHasNoP) {
    // Two gammas: p = (gamma - 1) rho e must use 2 left of the contact and 1.4 right of it.
    auto fo = make<1>("solution riemann; left { rho 1; u 0; p 2; gamma 2; } right { rho 0.125; u 0; p 0.1; gamma 1.4; } "
                      "x0 0.5; fields (p);");
    const RiemannExact ex({1, 0, 2}, {0.125, 0, 0.1}, 2.0, 1.4);
    ParticleStore<1> s = emptyStore<1>(400, false);
    for (std::size_t k = 0; k < 400; ++k) {
        const double x = (k + 0.5) / 400.0;
        const ExactState e = ex.at(x, 0.2, 0.5);
        s.vector("x")[k][0] = x;
        s.scalar("rho")[k] = e.rho;
        s.scalar("m")[k] = e.rho / 400;
        s.scalar("e")[k] = e.e;
    }
    fo->check(s);
    EXPECT_LT(fo->evaluate(s, 0.2).norms[0].Linf, 1e-14);
    for (std::size_t k = 0; k < 400; ++k) s.scalar("e")[k] += 0.1;  // dp = (gamma-1) rho de
    double expected = 0, wsum = 0;
    for (std::size_t k = 0; k < 400; ++k) {
        const double x = (k + 0.5) / 400.0, w = s.scalar("m")[k] / s.scalar("rho")[k];
        expected += w * (ex.gammaAt((x - 0.5) / 0.2) - 1) * s.scalar("rho")[k] * 0.1;
        wsum += w;
    }
    EXPECT_NEAR(fo->evaluate(s, 0.2).norms[0].L1, expected / wsum, 1e-13);
}

TEST(ExactError, TubeAlongTheSecondAxisOfA2DCase) {
    auto fo = make<2>(std::string("solution riemann; left { rho 1; u 0; p 1; } right { rho 0.125; u 0; p 0.1; } "
                                  "gamma 1.4; x0 0.5; axis 1; fields (rho v);"));
    const RiemannExact ex({1, 0, 1}, {0.125, 0, 0.1}, 1.4);
    ParticleStore<2> s = emptyStore<2>(200, false);
    for (std::size_t k = 0; k < 200; ++k) {
        const double y = (k + 0.5) / 200.0;
        const ExactState e = ex.at(y, 0.15, 0.5);
        s.vector("x")[k] = Eigen::Vector2d(0.37 * k, y);      // x[0] is irrelevant
        s.vector("v")[k] = Eigen::Vector2d(5.0, e.u);          // so is v[0]
        s.scalar("rho")[k] = e.rho;
        s.scalar("m")[k] = e.rho / 200;
    }
    fo->check(s);
    const auto r = fo->evaluate(s, 0.15);
    EXPECT_EQ(r.count, 200);
    EXPECT_EQ(r.norms[0].Linf, 0.0);
    EXPECT_EQ(r.norms[1].Linf, 0.0);
}

TEST(ExactError, CylindricalSedovLatticeNormsAndShockRadius) {
    const SedovExact sedov(2, 1.4);
    const double t = 1, R = sedov.shockRadius(1, 1, t), dx = 0.02;
    ParticleStore<2> s = radialLattice(dx, -1.3, 1.3, -1.3, 1.3, [&](double r) { return sedov.state(r, t, 1, 1); }, plane);
    auto fo = make<2>("solution sedov; geometry cylindrical; gamma 1.4; energy 1; rho0 1; centre (0 0 0); fields (rho v p);");
    fo->check(s);
    const auto r = fo->evaluate(s, t);
    EXPECT_EQ(r.count, s.size());
    for (const auto& n : r.norms) EXPECT_LT(n.Linf, 1e-12);
    ASSERT_TRUE(r.shock.has_value());
    EXPECT_NEAR(r.shock->exact, R, 1e-14);
    // The densest particle is the last one inside the shock; the half-jump radius lies between it
    // and the first one outside.
    EXPECT_LE(r.shock->atMaxDensity, R);
    EXPECT_GT(r.shock->atMaxDensity, R - dx);
    EXPECT_NEAR(r.shock->halfJump, R, dx);
    EXPECT_LE(r.shock->maxDensity, 6.0);
    EXPECT_GT(r.shock->maxDensity, 5.0);

    // A tangential velocity leaves the radial component, and the norm, unchanged...
    for (std::size_t k = 0; k < static_cast<std::size_t>(s.size()); ++k) {
        const Eigen::Vector2d x = s.vector("x")[k];
        s.vector("v")[k] += 0.3 * Eigen::Vector2d(-x[1], x[0]) / x.norm();
    }
    EXPECT_LT(fo->evaluate(s, t).norms[1].Linf, 1e-12);
    // ... a radial one of 0.01 is measured as 0.01.
    for (std::size_t k = 0; k < static_cast<std::size_t>(s.size()); ++k) {
        const Eigen::Vector2d x = s.vector("x")[k];
        s.vector("v")[k] += 0.01 * x / x.norm();
    }
    const auto rv = fo->evaluate(s, t);
    EXPECT_NEAR(rv.norms[1].L1, 0.01, 1e-12);
    EXPECT_NEAR(rv.norms[1].L2, 0.01, 1e-12);
    EXPECT_NEAR(rv.norms[1].Linf, 0.01, 1e-12);

    // The same numbers whatever the number of threads.
    for (double& rho : s.scalar("rho")) rho *= 1.0 + 1e-3 * std::sin(rho);
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const auto one = fo->evaluate(s, t);
    omp_set_num_threads(2);
    const auto two = fo->evaluate(s, t);
    omp_set_num_threads(threads);
    for (std::size_t q = 0; q < one.norms.size(); ++q) {
        EXPECT_EQ(one.norms[q].L1, two.norms[q].L1);
        EXPECT_EQ(one.norms[q].L2, two.norms[q].L2);
        EXPECT_EQ(one.norms[q].Linf, two.norms[q].Linf);
    }
    EXPECT_EQ(one.shock->halfJump, two.shock->halfJump);
}

TEST(ExactError, AxisymmetricSphericalSedovUsesTheRZRadius) {
    const SedovExact sedov(3, 1.4);
    const double t = 0.5, R = sedov.shockRadius(0.851072, 1, t), dx = 0.01;  // R = 0.5^(2/5)
    ParticleStore<2> s = radialLattice(dx, 0, 1.0, -1.0, 1.0, [&](double r) { return sedov.state(r, t, 0.851072, 1); }, plane);
    auto fo = make<2>("solution sedov; geometry spherical; gamma 1.4; energy 0.851072; rho0 1; axisymmetric yes; "
                      "range (0.05 2); fields (rho v p e);");
    fo->check(s);
    EXPECT_DOUBLE_EQ(fo->coordinate(Eigen::Vector2d(0.3, -0.4)), 0.5);
    EXPECT_NEAR(fo->velocityComponent(Eigen::Vector2d(0.3, 0.4), Eigen::Vector2d(1, 0)), 0.6, 1e-15);
    const auto r = fo->evaluate(s, t);
    for (const auto& n : r.norms) EXPECT_LT(n.Linf, 1e-12);
    EXPECT_NEAR(r.shock->exact, R, 1e-12);
    EXPECT_NEAR(r.shock->halfJump, R, dx);
    EXPECT_LE(r.shock->atMaxDensity, R);
    EXPECT_GT(r.shock->atMaxDensity, R - dx);
    // Range (0.05 2) leaves out the particles within 0.05 of the centre.
    Index inside = 0;
    for (const auto& x : s.vector("x")) inside += x.norm() >= 0.05;
    EXPECT_EQ(r.count, inside);
    // rho scaled by 1 + 1e-3: L1 = 1e-3 <rho>_w with the weights m/rho of the scaled field.
    double num = 0, den = 0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(s.size()); ++k) {
        if (s.vector("x")[k].norm() < 0.05) continue;
        const double rho = s.scalar("rho")[k], w = s.scalar("m")[k] / (rho * 1.001);
        num += w * 1e-3 * rho;
        den += w;
    }
    for (double& rho : s.scalar("rho")) rho *= 1.001;
    EXPECT_NEAR(fo->evaluate(s, t).norms[0].L1, num / den, 1e-14);
}

TEST(ExactError, CylindricalNohLatticeShockRadiusAndPeak) {
    const NohExact noh(2, 5.0 / 3.0, 1, 1);
    const double t = 0.6, dx = 0.005;
    ParticleStore<2> s = radialLattice(dx, -0.5, 0.5, -0.5, 0.5, [&](double r) { return noh.state(r, t); }, plane);
    auto fo = make<2>("solution noh; geometry cylindrical; gamma 1.6666667; rho0 1; u0 1; fields (rho v e);");
    fo->check(s);
    const auto r = fo->evaluate(s, t);
    // The dictionary's 1.6666667 differs from 5/3 by 3e-8: the post-shock density 16 moves by ~1e-6.
    EXPECT_LT(r.norms[0].Linf, 1e-5);
    EXPECT_LT(r.norms[1].Linf, 1e-14);
    EXPECT_LT(r.norms[2].Linf, 1e-14);
    EXPECT_NEAR(r.shock->exact, 0.2, 1e-7);
    EXPECT_NEAR(r.shock->halfJump, 0.2, dx);
    EXPECT_NEAR(r.shock->atMaxDensity, 0.2, dx);  // the outermost particle at the plateau
    EXPECT_NEAR(r.shock->maxDensity, 16, 1e-12);
    // Everything 2% denser: L1 = 0.02 <rho>_w.
    for (double& rho : s.scalar("rho")) rho *= 1.02;
    double num = 0, den = 0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(s.size()); ++k) {
        const double w = s.scalar("m")[k] / s.scalar("rho")[k];
        num += w * s.scalar("rho")[k] / 1.02 * 0.02;
        den += w;
    }
    EXPECT_NEAR(fo->evaluate(s, t).norms[0].L1, num / den, 1e-5);
}

TEST(ExactError, TStartShiftsTheSolutionTime) {
    const SedovExact sedov(2, 1.4);
    ParticleStore<2> s = radialLattice(0.05, -1, 1, -1, 1, [&](double r) { return sedov.state(r, 0.5, 1, 1); }, plane);
    auto fo = make<2>("solution sedov; geometry cylindrical; gamma 1.4; energy 1; rho0 1; tStart 1e-3; fields (rho);");
    fo->check(s);
    EXPECT_LT(fo->evaluate(s, 0.501).norms[0].Linf, 1e-12);
    EXPECT_GT(fo->evaluate(s, 0.5).norms[0].Linf, 1e-3);
    // At the blast time itself the exact solution is the undisturbed gas: no error, R = 0.
    const auto r0 = fo->evaluate(s, 1e-3);
    EXPECT_EQ(r0.shock->exact, 0.0);
    EXPECT_TRUE(std::isfinite(r0.norms[0].L1));
}

TEST(ExactError, WritesOneRowPerSampleWithShockColumns) {
    TempCase c;
    const SedovExact sedov(2, 1.4);
    ParticleStore<2> s = radialLattice(0.05, -1, 1, -1, 1, [&](double r) { return sedov.state(r, 0.5, 1, 1); }, plane);
    auto fo = make<2>("solution sedov; geometry cylindrical; gamma 1.4; energy 1; rho0 1; fields (rho v);", c.context("0", 10));
    fo->step(s, SampleTime{0.5, 1, false});
    fo->step(s, SampleTime{0.6, 2, false});
    const fs::path file = c.root() / "postProcessing" / "check" / "0" / "exactError.dat";
    const std::string text = readText(file);
    EXPECT_NE(text.find("# exactError check: sedov cylindrical gamma 1.4 energy 1 rho0 1"), std::string::npos) << text;
    EXPECT_NE(text.find("\n# Time\tL1(rho)\tL2(rho)\tLinf(rho)\tL1(v)\tL2(v)\tLinf(v)\trShockExact\trShockMaxRho\t"
                        "rShockHalfJump\tmaxRho\tcount\n"),
              std::string::npos)
        << text;
    const auto rows = dataRows(file, true);
    ASSERT_EQ(rows.size(), 2u);
    ASSERT_EQ(rows[0].size(), 12u);
    const auto r0 = fo->evaluate(s, 0.5), r1 = fo->evaluate(s, 0.6);
    EXPECT_EQ(std::stod(rows[0][0]), 0.5);
    EXPECT_LT(std::stod(rows[0][1]), 1e-12);
    EXPECT_NEAR(std::stod(rows[1][1]), r1.norms[0].L1, 1e-9 * r1.norms[0].L1);
    EXPECT_NEAR(std::stod(rows[1][7]), sedov.shockRadius(1, 1, 0.6), 1e-9);
    EXPECT_NEAR(std::stod(rows[0][9]), r0.shock->halfJump, 1e-9);
    EXPECT_EQ(rows[0][11], std::to_string(s.size()));
}

TEST(ExactError, EmptyRangeWritesNan) {
    auto fo = make<1>(std::string(sodEntries) + "range (2 3); fields (rho);");
    ParticleStore<1> s = sodTube(100, 0.1, true);
    fo->check(s);
    const auto r = fo->evaluate(s, 0.1);
    EXPECT_EQ(r.count, 0);
    EXPECT_TRUE(std::isnan(r.norms[0].L1));
}

TEST(ExactError, ConfigurationErrorsNameTheProblem) {
    auto message = [](auto&& f) {
        try {
            f();
        } catch (const Error& e) {
            return e.message();
        }
        return std::string("no error");
    };
    EXPECT_NE(message([] { make<2>("solution sedow; geometry cylindrical; gamma 1.4; energy 1; rho0 1;"); })
                  .find("did you mean 'sedov'"),
              std::string::npos);
    EXPECT_NE(message([] { make<1>(std::string(sodEntries) + "fields (rhoo);"); }).find("did you mean 'rho'"),
              std::string::npos);
    EXPECT_NE(message([] { make<2>("solution sedov; geometry spherical; gamma 1.4; energy 1; rho0 1;"); })
                  .find("axisymmetric"),
              std::string::npos);
    EXPECT_NE(message([] { make<1>("solution noh; geometry cylindrical; gamma 1.4; rho0 1; u0 1;"); }).find("2D or 3D"),
              std::string::npos);
    EXPECT_NE(message([] { make<3>("solution noh; geometry spherical; gamma 1.4; rho0 1; u0 1; axisymmetric yes;"); })
                  .find("axisymmetric"),
              std::string::npos);
    EXPECT_NE(message([] { make<2>(std::string(sodEntries) + "axis 2;"); }).find("axis must be 0..1"), std::string::npos);
    EXPECT_NE(message([] { make<1>("solution riemann; left { rho 1; u 0; p 1; } right { rho 1; u 0; p 1; } gamma 1.4;"); })
                  .find("x0"),
              std::string::npos);
    EXPECT_NE(message([] { make<2>("solution sedov; geometry cylindrical; gamma 0.9; energy 1; rho0 1;"); })
                  .find("gamma must be > 1"),
              std::string::npos);
    EXPECT_NE(message([] { make<1>(std::string(sodEntries) + "range (0.9 0.1);"); }).find("lo < hi"), std::string::npos);
    // The vacuum error of the solver is reported at the function object's dictionary.
    try {
        make<1>("solution riemann; left { rho 1; u -4; p 0.4; } right { rho 1; u 4; p 0.4; } gamma 1.4; x0 0;");
        ADD_FAILURE() << "no vacuum error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("vacuum"), std::string::npos);
        EXPECT_EQ(e.where().entryPath, "functions/check");
    }
    // A store without densities cannot be weighted.
    auto fo = make<1>(std::string(sodEntries));
    ParticleStore<1> s;
    s.addVectorField("x", Dimensions::length());
    s.addScalarField("m", Dimensions::mass());
    s.addSet("gas", "air", 3);
    EXPECT_NE(message([&] { fo->check(s); }).find("'rho'"), std::string::npos);
}
