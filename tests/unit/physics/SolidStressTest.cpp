// SPDX-License-Identifier: GPL-3.0-or-later
// Solids: the semi-discrete equations with deviatoric and artificial stress conserve energy and
// momentum for random states; the Jaumann rate is objective (a rigid rotation carries the stress
// round, to the integration error); the radial return ends on the yield surface with the plastic strain of
// Wilkins' rule; the corrected velocity gradient is exact for linear fields up to a free surface.

#include "HydroTestCase.hpp"
#include "kernels/Kernel.hpp"
#include "sph/SolidStress.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>

using namespace era;

namespace {

const char* const elasticSolid =
    "solid { equationOfState linear; rho0 1; c0 1; strength elastic; shearModulus 0.7;"
    "        artificialStress { epsilon 0.3; n 4; } viscosity { alpha 1; beta 2; } }";

/// A jittered lattice of n^D particles in [0, 1)^D with random v, e and symmetric S.
template <int D>
void randomSolid(era::testing::HydroTestCase<D>& c, int n, std::mt19937& random) {
    const Real dx = 1.0 / n;
    std::uniform_real_distribution<Real> jitter(-0.2 * dx, 0.2 * dx), unit(-1, 1);
    auto& store = c.store;
    for (Index i = 0; i < store.size(); ++i) {
        Index rest = i;
        for (int d = 0; d < D; ++d) {
            store.vector("x")[i][d] = (rest % n + 0.5) * dx + jitter(random);
            rest /= n;
        }
        for (int d = 0; d < D; ++d) store.vector("v")[i][d] = unit(random);
        typename Dim<D>::Tensor s;
        for (int a = 0; a < D; ++a)
            for (int b = 0; b <= a; ++b) s(a, b) = s(b, a) = 0.3 * unit(random);
        store.tensor("S")[i] = s;
        store.scalar("e")[i] = 1 + unit(random) * 0.5;
        store.scalar("rho")[i] = 1;
        store.scalar("h")[i] = 1.3 * dx;
        store.scalar("m")[i] = std::pow(dx, D);
    }
}

/// The rates of total energy and momentum, sum_i m_i (v_i . a_i + de_i/dt) and sum_i m_i a_i, and
/// the sums of their magnitudes (the scale round-off is measured against).
template <int D>
struct Totals {
    explicit Totals(const ParticleStore<D>& store) {
        for (Index i = 0; i < store.size(); ++i) {
            const Real m = store.scalar("m")[i];
            const Real kinetic = m * store.vector("v")[i].dot(store.vector("dvdt")[i]);
            const Real internal = m * store.scalar("dedt")[i];
            energy += kinetic + internal;
            energyScale += std::abs(kinetic) + std::abs(internal);
            momentum += m * store.vector("dvdt")[i];
            momentumScale += m * store.vector("dvdt")[i].norm();
        }
    }
    Real energy = 0, energyScale = 0, momentumScale = 0;
    typename Dim<D>::Vector momentum = Dim<D>::Vector::Zero();
};

template <int D>
void expectConservation(const std::string& boundaries, bool expectMomentum, const std::string& geometry = "",
                        const std::string& options = "") {
    const int n = D == 3 ? 8 : 16;
    Index count = 1;
    for (int d = 0; d < D; ++d) count *= n;
    era::testing::HydroTestCase<D> c("density summation;" + options, boundaries, geometry, count, elasticSolid);
    std::mt19937 random(2024);
    randomSolid(c, n, random);
    if (geometry == "axisymmetric")  // ring masses, x = (r, z)
        for (Index i = 0; i < count; ++i) c.store.scalar("m")[i] *= 2 * M_PI * c.store.vector("x")[i][0];
    c.run({Stage::neighbours, Stage::density, Stage::equationOfState, Stage::forces});
    const auto& store = c.store;
    bool tension = false;
    for (Index i = 0; i < count; ++i) tension = tension || store.tensor("artificialStress")[i].norm() > 0;
    EXPECT_TRUE(tension) << "the random state must put some particles in tension";
    const Totals<D> totals(store);
    EXPECT_LT(std::abs(totals.energy), 1e-13 * totals.energyScale) << "energy rate " << totals.energy;
    // r-z: the axial component only (the hoop force takes radial momentum, as it should)
    if (expectMomentum) {
        const Real drift = geometry == "axisymmetric" ? std::abs(totals.momentum[1]) : totals.momentum.norm();
        EXPECT_LT(drift, 1e-13 * totals.momentumScale);
    }
}

/// A store with the fields SolidStress registers, over one set of `material`.
template <int D>
struct SolidStore {
    explicit SolidStore(const std::string& material, Index count)
        : materials(Dictionary::readString(material, "materialTest")), solid(materials, false) {
        for (const char* f : {"p", "e", "rho", "cs"}) store.addScalarField(f, Dimensions::none());
        solid.registerFields(store, evolved);
        const std::string name = materials.dictKeys().front();
        store.addSet(name, name, count);
        solid.initialise(store);
        for (const char* f : {"rho", "cs"}) std::fill(store.scalar(f).begin(), store.scalar(f).end(), 1.0);
        solid.afterEquationOfState(store);  // the shear modulus of each particle
    }
    Dictionary materials;
    ParticleStore<D> store;
    EvolvedFields evolved;
    SolidStress<D> solid;
};

const char* const plastic = "metal { strength elasticPerfectlyPlastic; shearModulus 10; yieldStress 1; }";

}  // namespace

TEST(SolidStress, conservesEnergyAndMomentum2D) {
    expectConservation<2>("tube { type periodic; origin (0 0 0); period (0 1 0); }", true);   // free in x
    expectConservation<2>("", true);                                                          // free surfaces
    expectConservation<2>("wall { type wall; point (0 0 0); normal (-1 0 0); }", false);     // mirrored stress
}

// r-z: the deviatoric stress takes the pressure's weights and energy partition, and the internal
// energy gives up the work of the hoop force, so the total energy and the axial momentum are
// conserved up to the axis.
TEST(SolidStress, conservesEnergyAndAxialMomentumInRZ) {
    expectConservation<2>("", true, "axisymmetric");
    expectConservation<2>("wall { type wall; point (0 0 0); normal (0 -1 0); }", false, "axisymmetric");
}

TEST(SolidStress, conservesEnergyAndMomentum3D) {
    expectConservation<3>("a { type periodic; origin (0 0 0); period (1 0 0); }"
                          "b { type periodic; origin (0 0 0); period (0 1 0); }", true);
    expectConservation<3>("sym { type symmetryPlane; point (0 0 0); normal (0 0 -1); }", false);
}

// `stressDivergence corrected`: the pair force (sigma_i C_i + sigma_j C_j) grad W is still equal
// and opposite, and the compatible energy takes its work, for gas and solid, planar, r-z and 3D,
// with free surfaces, periodic ghosts and mirrored ones (the ghosts carry mapped corrections).
TEST(SolidStress, correctedStressDivergenceConservesEnergyAndMomentum) {
    const std::string corrected = "velocityGradient corrected; stressDivergence corrected;";
    expectConservation<2>("", true, "", corrected);
    expectConservation<2>("tube { type periodic; origin (0 0 0); period (0 1 0); }", true, "", corrected);
    expectConservation<2>("wall { type wall; point (0 0 0); normal (-1 0 0); }", false, "", corrected);
    expectConservation<2>("", true, "axisymmetric", corrected);
    expectConservation<3>("sym { type symmetryPlane; point (0 0 0); normal (0 0 -1); }", false, "", corrected);
    expectConservation<3>("", true, "", corrected);
    expectConservation<2>("", true, "", corrected + " energy symmetric;");
}

// `formulation totalLagrangian`: a random deformation of a random reference lattice, random
// velocities and stresses; the pair forces (stress, hourglass control, viscosity) are equal and
// opposite and the internal energy takes exactly their work.
template <int D>
void expectTotalLagrangianConservation(int n) {
    Index count = 1;
    for (int d = 0; d < D; ++d) count *= n;
    era::testing::HydroTestCase<D> c("smoothingLength constant; formulation totalLagrangian; hourglassControl 5;", "",
                                     "", count,
                                     "solid { equationOfState linear; rho0 1; c0 1; strength elastic; shearModulus 0.7;"
                                     "        viscosity { alpha 1; beta 2; } }");
    std::mt19937 random(7);
    randomSolid(c, n, random);
    auto& store = c.store;
    c.package->initialise(store);  // the reference: the jittered lattice
    std::uniform_real_distribution<Real> unit(-1, 1);
    const Real dx = 1.0 / n;
    for (Index i = 0; i < count; ++i) {  // a shear and a random displacement
        auto& x = store.vector("x")[i];
        const auto x0 = x;
        for (int d = 0; d < D; ++d) x[d] += 0.05 * x0[(d + 1) % D] + 0.1 * dx * unit(random);
    }
    for (Stage s : {Stage::neighbours, Stage::density, Stage::equationOfState, Stage::forces}) c.package->run(s, store, 0);
    const Totals<D> totals(store);
    EXPECT_LT(std::abs(totals.energy), 1e-13 * totals.energyScale) << "energy rate " << totals.energy;
    EXPECT_LT(totals.momentum.norm(), 1e-13 * totals.momentumScale);
}

TEST(SolidStress, totalLagrangianConservesEnergyAndMomentum) {
    expectTotalLagrangianConservation<2>(16);
    expectTotalLagrangianConservation<3>(8);
}

// What the total Lagrangian formulation cannot take is refused by name.
TEST(SolidStress, totalLagrangianRefusesWhatItCannotDo) {
    const std::string tl = "formulation totalLagrangian; ";
    const char* solid = "solid { equationOfState linear; rho0 1; c0 1; strength elastic; shearModulus 0.7; }";
    auto message = [&](const std::string& hydro, const std::string& boundaries, const std::string& geometry,
                       const std::string& material) -> std::string {
        try {
            era::testing::HydroTestCase<2> c(hydro, boundaries, geometry, 4, material);
            for (Index i = 0; i < 4; ++i) {
                c.store.vector("x")[i] << 0.1 * (i % 2) + 0.05, 0.1 * (i / 2) + 0.05;
                c.store.scalar("h")[i] = 0.13;
                c.store.scalar("rho")[i] = 1;
                c.store.scalar("m")[i] = 0.01;
            }
            c.run({});
        } catch (const Error& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_NE(message(tl, "", "axisymmetric", solid).find("planar only"), std::string::npos);
    EXPECT_NE(message(tl, "w { type wall; point (0 0 0); normal (-1 0 0); }", "", solid).find("no boundaries"),
              std::string::npos);
    EXPECT_NE(message(tl + "density continuity;", "", "", solid).find("det F"), std::string::npos);
    EXPECT_NE(message(tl + "smoothingLength variable;", "", "", solid).find("smoothingLength constant"),
              std::string::npos);
    EXPECT_NE(message(tl + "velocityGradient corrected;", "", "", solid).find("corrected reference gradient"),
              std::string::npos);
    EXPECT_NE(message(tl, "", "", elasticSolid).find("artificialStress"), std::string::npos);
    EXPECT_NE(message(tl + "hourglassControl -1;", "", "", solid).find("hourglassControl"), std::string::npos);
    EXPECT_EQ(message(tl, "", "", solid), "");
    EXPECT_NE(message("stressDivergence corrected;", "", "", solid).find("needs velocityGradient corrected"),
              std::string::npos);
    EXPECT_NE(message("density hybridSummation; shepardLimit 1.5;", "", "", solid).find("shepardLimit must be in"),
              std::string::npos);
    EXPECT_NE(message("density hybridSummation; shepardBlend 0.96;", "", "", solid).find("shepardBlend must be in"),
              std::string::npos);
}

// `density hybridSummation`: on a block with free surfaces the particles with a complete kernel
// (Shepard sum >= 0.95) take the summed density and no density rate; those at the surfaces
// (Shepard sum < 0.90) keep the continuity density and its rate (here a uniform expansion,
// div v = 0.2); between, the density is the blend of the two with the summed share
// (S - 0.95)/0.05 + 1. The right half's continuity density is 1.08, so its inner Shepard sums
// (about 1/1.08) fall between the two limits. The sums are recomputed here over all pairs.
TEST(SolidStress, hybridSummationSumsInsideBlendsAndIntegratesAtTheSurfaces) {
    const int n = 14;
    const Real dx = 1.0 / n, h = 1.3 * dx;
    era::testing::HydroTestCase<2> c("density hybridSummation; smoothingLength constant;", "", "", n * n,
                                     "solid { equationOfState linear; rho0 1; c0 1; strength elastic; shearModulus 0.7; }");
    auto& store = c.store;
    for (Index i = 0; i < n * n; ++i) {
        store.vector("x")[i] << (i % n + 0.5) * dx, (i / n + 0.5) * dx;
        store.vector("v")[i] = 0.1 * store.vector("x")[i];
        store.scalar("rho")[i] = i % n < n / 2 ? 1.02 : 1.08;  // the evolved (continuity) value
        store.scalar("e")[i] = 0;
        store.scalar("h")[i] = h;
        store.scalar("m")[i] = dx * dx;
    }
    const auto& x = store.vector("x");
    const std::vector<Real> rhoContinuity = store.scalar("rho");
    c.run({Stage::neighbours, Stage::density, Stage::equationOfState, Stage::forces});
    const Kernel<2> kernel(*KernelFunction::New("cubicSpline"));
    int summed = 0, blended = 0, integrated = 0;
    for (Index i = 0; i < n * n; ++i) {
        Real sum = 0, shepard = 0;
        for (Index j = 0; j < n * n; ++j) {
            const Real w = kernel.W((x[i] - x[j]).norm(), h);
            sum += dx * dx * w;
            shepard += dx * dx / rhoContinuity[j] * w;
        }
        const Real share = std::clamp<Real>((shepard - 0.95) / 0.05 + 1, 0, 1);
        const Real distance = std::min({x[i][0], x[i][1], 1 - x[i][0], 1 - x[i][1]});
        const Real rho = store.scalar("rho")[i], rate = store.scalar("drhodt")[i];
        EXPECT_NEAR(store.scalar("densitySwitch")[i], 1 - share, 1e-12);
        EXPECT_NEAR(rho, share * sum + (1 - share) * rhoContinuity[i], 1e-12);
        if (share == 1) {
            ++summed;
            EXPECT_GT(distance, dx) << "an outer particle summed at (" << x[i][0] << ", " << x[i][1] << ")";
            EXPECT_EQ(rate, 0);
        } else if (share == 0) {
            ++integrated;
            EXPECT_LT(distance, 2 * h) << "an inner particle integrated at (" << x[i][0] << ", " << x[i][1] << ")";
            EXPECT_LT(rate, 0) << "an expansion lowers it";
        } else {
            ++blended;
            EXPECT_LT(rate, 0) << "the continuity share keeps its rate";
        }
    }
    EXPECT_GT(summed, 0);
    EXPECT_GT(blended, 0);
    EXPECT_GT(integrated, 0);
}

// A stress linear in x, S_xx = b x (p = 0: continuity keeps rho = rho0), on a lattice strip
// periodic in y: inside, the corrected divergence gives a_x = b / rho exactly; the standard one
// is off by the lattice's gradient factor (cubic spline, h = 1.3 dx: 1.0105).
TEST(SolidStress, correctedStressDivergenceIsExactForALinearStress) {
    const int n = 24;
    const Real dx = 1.0 / n, b = 0.4;
    for (const bool corrected : {true, false}) {
        era::testing::HydroTestCase<2> c(
            std::string("density continuity; velocityGradient corrected; stressDivergence ") +
                (corrected ? "corrected;" : "standard;"),
            "tube { type periodic; origin (0 0 0); period (0 1 0); }", "", n * n,
            "solid { equationOfState linear; rho0 1; c0 1; strength elastic; shearModulus 0.7; }");
        auto& store = c.store;
        for (Index i = 0; i < n * n; ++i) {
            store.vector("x")[i] << (i % n + 0.5) * dx, (i / n + 0.5) * dx;
            store.vector("v")[i].setZero();
            store.tensor("S")[i] << b * store.vector("x")[i][0], 0, 0, 0;
            store.scalar("rho")[i] = 1;
            store.scalar("e")[i] = 0;
            store.scalar("h")[i] = 1.3 * dx;
            store.scalar("m")[i] = dx * dx;
        }
        c.run({Stage::neighbours, Stage::density, Stage::equationOfState, Stage::forces});
        Real worst = 0;
        for (Index i = 0; i < n * n; ++i) {
            const Real x = store.vector("x")[i][0];
            // inside: i's neighbours have complete kernels too (two supports from the surfaces)
            if (x < 2 * 2.6 * dx || x > 1 - 2 * 2.6 * dx) continue;
            const auto& a = store.vector("dvdt")[i];
            worst = std::max({worst, std::abs(a[0] / b - 1), std::abs(a[1] / b)});
        }
        if (corrected) EXPECT_LT(worst, 1e-10);
        else EXPECT_NEAR(worst, 0.0105, 0.002) << "the lattice factor the correction removes";
    }
}

// dS/dt = W S - S W under a rigid rotation (L = W): integrated over a quarter and a whole turn the
// stress is R S0 R^T and S0 again, with its invariants unchanged (RK4, 4000 steps a turn: the
// truncation error is below 1e-10).
TEST(SolidStress, jaumannRateIsObjectiveUnderRigidRotation) {
    SolidStore<3> s(plastic, 1);
    const Real omega = 2.0;
    const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();
    Eigen::Matrix3d L;
    L << 0, -axis[2], axis[1], axis[2], 0, -axis[0], -axis[1], axis[0], 0;
    L *= omega;
    Eigen::Matrix3d S0;
    S0 << 0.4, 0.1, -0.2, 0.1, -0.1, 0.05, -0.2, 0.05, -0.3;
    auto rate = [&](const Eigen::Matrix3d& S) {
        Eigen::Matrix3d dSdt;
        Real epsDot;
        s.solid.rates(0, L, 0, S, dSdt, epsDot);
        EXPECT_NEAR(epsDot, 0, 1e-14);  // a rotation does not strain
        return dSdt;
    };
    const int steps = 4000;
    const Real period = 2 * M_PI / omega, dt = period / steps;
    Eigen::Matrix3d S = S0;
    for (int k = 1; k <= steps; ++k) {
        const Eigen::Matrix3d k1 = rate(S), k2 = rate(S + 0.5 * dt * k1), k3 = rate(S + 0.5 * dt * k2),
                              k4 = rate(S + dt * k3);
        S += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        if (k == steps / 4) {
            const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5 * M_PI, axis).toRotationMatrix();
            EXPECT_LT((S - R * S0 * R.transpose()).norm(), 1e-10 * S0.norm());
        }
    }
    EXPECT_LT((S - S0).norm(), 1e-10 * S0.norm());
    EXPECT_NEAR(SolidStress<3>::vonMises(S), SolidStress<3>::vonMises(S0), 1e-11);
    EXPECT_NEAR(S.determinant(), S0.determinant(), 1e-11);
}

// Radial return: a trial stress above the yield surface is scaled onto it (direction kept) and
// the plastic strain grows by (sqrt(3 J2) - Y) / (3 G); one below it is left alone.
TEST(SolidStress, radialReturnEndsOnTheYieldSurface) {
    SolidStore<2> s(plastic, 3);
    auto& S = s.store.tensor("S");
    S[0] << 2.0, 0.7, 0.7, -0.5;   // far above yield
    S[1] << 0.2, 0.1, 0.1, -0.3;   // below yield
    S[2] << 0.0, 0.6, 0.6, 0.0;    // pure shear: sqrt(3) 0.6 = 1.039 > 1
    const std::vector<Eigen::Matrix2d> trial(S.begin(), S.end());
    s.solid.endStep(s.store);
    const auto& epsP = s.store.scalar("epsP");
    for (int i : {0, 2}) {
        EXPECT_NEAR(SolidStress<2>::vonMises(S[i]), 1.0, 1e-14);
        EXPECT_NEAR((S[i] - trial[i] / SolidStress<2>::vonMises(trial[i])).norm(), 0, 1e-14);
        EXPECT_NEAR(epsP[i], (SolidStress<2>::vonMises(trial[i]) - 1) / 30, 1e-15);
        EXPECT_NEAR(s.store.scalar("vonMises")[i], 1.0, 1e-14);
    }
    EXPECT_EQ(S[1], trial[1]);
    EXPECT_EQ(epsP[1], 0);
    EXPECT_NEAR(SolidStress<2>::vonMises(S[2]), std::sqrt(3.0) * S[2](0, 1), 1e-14);  // S_33 = 0 here
}

// The implied out-of-plane components: uniaxial strain (1D) yields at |S_xx| = 2/3 Y; plane
// strain and r-z count S_33 = -(S_11 + S_22).
TEST(SolidStress, vonMisesCountsTheImpliedComponents) {
    Eigen::Matrix<Real, 1, 1> s1;
    s1 << -2.0 / 3.0;
    EXPECT_NEAR(SolidStress<1>::vonMises(s1), 1.0, 1e-15);
    Eigen::Matrix2d s2;
    s2 << 1.0, 0.0, 0.0, 0.0;  // S_33 = -1: sqrt(1.5 (1 + 1)) = sqrt(3)
    EXPECT_NEAR(SolidStress<2>::vonMises(s2), std::sqrt(3.0), 1e-15);
    Eigen::Matrix3d s3 = Eigen::Matrix3d::Zero();
    s3(0, 0) = 1;
    s3(2, 2) = -1;
    EXPECT_NEAR(SolidStress<3>::vonMises(s3), std::sqrt(3.0), 1e-15);
}

// v = (a x, c x) on a strip periodic in y with free surfaces at x = 0 and 1: with the corrected
// gradient every particle gets dS/dt = 2 G dev(D) exactly (plane strain, D_33 = 0). The standard
// gradient is off by the lattice's sum_j V_j x_ji grad W^T - I inside (1.2 % for the cubic spline
// at h = 1.3 dx) and by tens of per cent at the surfaces (the missing half of the kernel).
TEST(SolidStress, correctedVelocityGradientIsExactUpToAFreeSurface) {
    const int n = 20;
    const Real dx = 1.0 / n, a = 0.3, cc = -0.8, g = 0.7;
    Eigen::Matrix2d L;
    L << a, 0, cc, 0;
    const Eigen::Matrix2d D = 0.5 * (L + L.transpose());
    const Eigen::Matrix2d exact = 2 * g * (D - D.trace() / 3 * Eigen::Matrix2d::Identity());
    for (const bool corrected : {true, false}) {
        era::testing::HydroTestCase<2> c(
            std::string("density summation; velocityGradient ") + (corrected ? "corrected;" : "standard;"),
            "tube { type periodic; origin (0 0 0); period (0 1 0); }", "", n * n, elasticSolid);
        auto& store = c.store;
        for (Index i = 0; i < n * n; ++i) {
            store.vector("x")[i] << (i % n + 0.5) * dx, (i / n + 0.5) * dx;
            store.vector("v")[i] = L * store.vector("x")[i];
            store.scalar("rho")[i] = 1;
            store.scalar("e")[i] = 1;
            store.scalar("h")[i] = 1.3 * dx;
            store.scalar("m")[i] = dx * dx;
        }
        c.run({Stage::neighbours, Stage::density, Stage::equationOfState, Stage::forces});
        Real worstSurface = 0, worstInterior = 0;
        for (Index i = 0; i < n * n; ++i) {
            const Real x = store.vector("x")[i][0];
            const Real err = (store.tensor("dSdt")[i] - exact).norm() / exact.norm();
            if (x < 3 * dx || x > 1 - 3 * dx) worstSurface = std::max(worstSurface, err);
            else worstInterior = std::max(worstInterior, err);
        }
        if (corrected) {
            EXPECT_LT(worstInterior, 1e-10);
            EXPECT_LT(worstSurface, 1e-10);
        } else {
            EXPECT_LT(worstInterior, 0.015);
            EXPECT_GT(worstSurface, 0.1);
        }
    }
}

// A stressed disc spinning rigidly, through the package's own pair loop: with the corrected
// gradient every particle (up to the free edge) gets dS/dt = W S - S W, the rate that rotates S
// with the disc (so its invariants are kept: d J2/dt = 0), and no strain rate.
TEST(SolidStress, spinningDiscRotatesItsStress) {
    const int n = 24;
    const Real dx = 2.0 / n, omega = 5;
    std::vector<Eigen::Vector2d> points;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const Eigen::Vector2d x((a + 0.5) * dx - 1, (b + 0.5) * dx - 1);
            if (x.norm() < 1) points.push_back(x);
        }
    era::testing::HydroTestCase<2> c("density summation; velocityGradient corrected;", "", "",
                                     static_cast<Index>(points.size()), elasticSolid);
    auto& store = c.store;
    Eigen::Matrix2d S0, W;
    S0 << 0.3, -0.2, -0.2, 0.1;
    W << 0, -omega, omega, 0;
    for (Index i = 0; i < store.size(); ++i) {
        store.vector("x")[i] = points[i];
        store.vector("v")[i] = W * points[i];
        store.tensor("S")[i] = S0;
        store.scalar("rho")[i] = 1;
        store.scalar("e")[i] = 1;
        store.scalar("h")[i] = 1.3 * dx;
        store.scalar("m")[i] = dx * dx;
    }
    c.run({Stage::neighbours, Stage::density, Stage::equationOfState, Stage::forces});
    const Eigen::Matrix2d exact = W * S0 - S0 * W;
    Real worst = 0, worstStrainRate = 0, worstJ2Rate = 0;
    for (Index i = 0; i < store.size(); ++i) {
        const Eigen::Matrix2d& dSdt = store.tensor("dSdt")[i];
        worst = std::max(worst, (dSdt - exact).norm() / exact.norm());
        worstStrainRate = std::max(worstStrainRate, store.scalar("epsDot")[i] / omega);
        // d(S:S + S_33^2)/dt / 2 with S_33 = -tr S
        worstJ2Rate = std::max(worstJ2Rate, std::abs((S0.array() * dSdt.array()).sum() + S0.trace() * dSdt.trace()) /
                                                (omega * S0.squaredNorm()));
    }
    EXPECT_LT(worst, 1e-10);
    EXPECT_LT(worstStrainRate, 1e-10);
    EXPECT_LT(worstJ2Rate, 1e-10);
}

// A scene without strength pays nothing for it: no stress field is allocated or evolved.
TEST(SolidStress, gasSceneHasNoStressFields) {
    era::testing::HydroTestCase<2> gas("density summation;", "", "", 10);
    for (const char* f : {"S", "dSdt", "epsP", "epsDot", "vonMises", "artificialStress", "damage"})
        EXPECT_FALSE(gas.store.has(f)) << f;
    EXPECT_TRUE(gas.evolved.tensors.empty());
    era::testing::HydroTestCase<2> solid("density summation;", "", "", 10, elasticSolid);
    EXPECT_TRUE(solid.store.has("S"));
    EXPECT_EQ(solid.evolved.tensors.size(), 1u);
}

// r-z: a uniform shear stress S_rz on a lattice has the cylindrical divergence (0, S_rz / r): the
// axial hoop term comes from the mean weight of the axial pair force, (r_j - r_i)/(2 r_i), with no
// explicit term (Hydrodynamics pairForces). Checked in the interior (3h from the axis, away
// from the free edge at r = 1; z periodic), where the kernel is complete.
TEST(SolidStress, uniformShearStressInRZHasTheAxialHoopForce) {
    const int n = 32;
    const Real dx = 1.0 / n, shear = 0.1;
    era::testing::HydroTestCase<2> c("density summation;", "z { type periodic; origin (0 0 0); period (0 1 0); }",
                                     "axisymmetric", n * n,
                                     "solid { equationOfState linear; rho0 1; c0 1; strength elastic; shearModulus 0.7; }");
    auto& store = c.store;
    for (Index i = 0; i < store.size(); ++i) {
        const Real r = (i % n + 0.5) * dx, z = (i / n + 0.5) * dx;
        store.vector("x")[i] = Eigen::Vector2d(r, z);
        store.vector("v")[i].setZero();
        store.tensor("S")[i] << 0, shear, shear, 0;
        store.scalar("e")[i] = 1;
        store.scalar("rho")[i] = 1;
        store.scalar("h")[i] = 1.3 * dx;
        store.scalar("m")[i] = 2 * M_PI * r * dx * dx;
    }
    c.run({Stage::neighbours, Stage::density, Stage::equationOfState, Stage::forces});
    Real worstAxial = 0, worstRadial = 0;
    for (Index i = 0; i < store.size(); ++i) {
        const Real r = store.vector("x")[i][0];
        if (r < 3 * 1.3 * dx || r > 0.7) continue;
        const Real expected = shear / (store.scalar("rho")[i] * r);
        const auto& a = store.vector("dvdt")[i];
        worstAxial = std::max(worstAxial, std::abs(a[1] / expected - 1));
        worstRadial = std::max(worstRadial, std::abs(a[0]) / expected);
    }
    // measured: a_z within 1.06 % of S_rz/(rho r) (the lattice's and kernel's error), a_r 7e-15
    EXPECT_LT(worstAxial, 0.013) << "a_z against S_rz/(rho r)";
    EXPECT_LT(worstRadial, 1e-12) << "a_r against S_rz/(rho r)";
}
