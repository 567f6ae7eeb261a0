// SPDX-License-Identifier: GPL-3.0-or-later
// SedovExact: alpha against reference-data.md 1.2 and Kamm & Timmes (LA-UR-07-2849) tables,
// similarity functions against Kamm & Timmes tables 1-3 (as ExactPack's test_sedov.py uses
// them), strong-shock jump, and checks independent of the closed form: mass conservation and
// the residuals of the Euler equations by finite differences of the solution in r and t.

#include "core/Error.hpp"
#include "postProcessing/ExactNumerics.hpp"
#include "postProcessing/SedovExact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace era;

namespace {
constexpr double pi = 3.14159265358979323846;
}

TEST(SedovExact, AlphaMatchesReferenceTableInAllGeometries) {
    // reference-data.md 1.2 (ExactPack sedov.py run), to the digits given.
    struct Row {
        int j;
        double gamma, alpha, tol, xi0;
    };
    const Row rows[] = {{1, 1.4, 0.5387, 5e-5, 1.2290},       {2, 1.4, 0.98407, 5e-6, 1.0040},
                        {3, 1.4, 0.851072, 5e-7, 1.0328},     {1, 5.0 / 3, 0.30147, 5e-6, 1.4914},
                        {2, 5.0 / 3, 0.56428, 5e-6, 1.1538},  {3, 5.0 / 3, 0.49359, 5e-6, 1.1517}};
    for (const Row& r : rows) {
        const SedovExact s(r.j, r.gamma);
        EXPECT_NEAR(s.alpha(), r.alpha, r.tol) << "j " << r.j << " gamma " << r.gamma;
        EXPECT_NEAR(s.xi0(), r.xi0, 5e-5) << "j " << r.j << " gamma " << r.gamma;
    }
    // ExactPack's default energies: R = 1 at t = 1 (spherical, E = 0.851072), R = 0.75
    // (cylindrical, E = 0.311357).
    EXPECT_NEAR(SedovExact(3, 1.4).shockRadius(0.851072, 1, 1), 1.0, 1e-6);
    EXPECT_NEAR(SedovExact(2, 1.4).shockRadius(0.311357, 1, 1), 0.75, 1e-5);
}

TEST(SedovExact, EnergyIntegralsMatchKammTimmesTable4) {
    // Kamm & Timmes table 4 (gamma 1.4) with the tolerances ExactPack's test_sedov.py asserts: J1
    // to 1e-6 everywhere; J2 to 1e-6 (spherical), 1e-4 (cylindrical), 1e-3 (planar). Our J2
    // planar is 0.175912 against the table's 0.175834 (and alpha 0.538743 against 0.538548): the
    // profile here satisfies the Euler equations and conserves mass (tests below), and the
    // reference-data.md run of ExactPack gives 0.5387 too.
    const SedovExact planar(1, 1.4), cyl(2, 1.4), sph(3, 1.4);
    EXPECT_NEAR(planar.energyIntegral1(), 0.197928, 1e-6);
    EXPECT_NEAR(cyl.energyIntegral1(), 6.54053e-2, 1e-6);
    EXPECT_NEAR(sph.energyIntegral1(), 2.96269e-2, 1e-6);
    EXPECT_NEAR(sph.energyIntegral2(), 2.11647e-2, 1e-6);
    EXPECT_NEAR(cyl.energyIntegral2(), 4.95650e-2, 1e-4);
    EXPECT_NEAR(planar.energyIntegral2(), 0.175834, 1e-3);
    EXPECT_NEAR(sph.alpha(), 2 * pi * (sph.energyIntegral1() + 2 * sph.energyIntegral2() / 0.4), 1e-14);
}

TEST(SedovExact, SimilarityFunctionsMatchKammTimmesTables) {
    struct Table {
        int j;
        std::vector<double> lambda, V, f, g, h;
    };
    const Table tables[] = {
        {1,
         {0.9797, 0.9420, 0.9013, 0.8565, 0.8050, 0.7419, 0.7029, 0.6553, 0.5925, 0.5396, 0.4912, 0.4589, 0.4161,
          0.3480, 0.2810, 0.2320, 0.1680, 0.1040},
         {0.5500, 0.5400, 0.5300, 0.5200, 0.5100, 0.5000, 0.4950, 0.4900, 0.4850, 0.4820, 0.4800, 0.4790, 0.4780,
          0.4770, 0.4765, 0.4763, 0.4762, 0.4762},
         {0.9699, 0.9157, 0.8598, 0.8017, 0.7390, 0.6677, 0.6263, 0.5780, 0.5173, 0.4682, 0.4244, 0.3957, 0.3580,
          0.2988, 0.2410, 0.1989, 0.1440, 0.0891},
         {0.8620, 0.6662, 0.5159, 0.3981, 0.3020, 0.2201, 0.1823, 0.1453, 0.1075, 0.0826, 0.0641, 0.0535, 0.0415,
          0.0263, 0.0153, 0.0095, 0.0042, 0.0013},
         {0.9159, 0.7917, 0.6922, 0.6119, 0.5458, 0.4905, 0.4661, 0.4437, 0.4230, 0.4112, 0.4037, 0.4001, 0.3964,
          0.3929, 0.3911, 0.3905, 0.3901, 0.3900}},
        {2,
         {0.9998, 0.9802, 0.9644, 0.9476, 0.9295, 0.9096, 0.8725, 0.8442, 0.8094, 0.7629, 0.7242, 0.6894,
          0.6390, 0.5745, 0.5180, 0.4748, 0.4222, 0.3654, 0.3000, 0.2500, 0.2000, 0.1500, 0.1000},
         {0.4166, 0.4100, 0.4050, 0.4000, 0.3950, 0.3900, 0.3820, 0.3770, 0.3720, 0.3670, 0.3640, 0.3620,
          0.3600, 0.3585, 0.3578, 0.3575, 0.3573, 0.3572, 0.3572, 0.3571, 0.3571, 0.3571, 0.3571},
         {0.9996, 0.9645, 0.9374, 0.9097, 0.8812, 0.8514, 0.7999, 0.7638, 0.7226, 0.6720, 0.6327, 0.5990,
          0.5521, 0.4943, 0.4448, 0.4074, 0.3620, 0.3133, 0.2572, 0.2143, 0.1714, 0.1286, 0.0857},
         {0.9972, 0.7651, 0.6281, 0.5161, 0.4233, 0.3450, 0.2427, 0.1892, 0.1415, 0.0974, 0.0718, 0.0545,
          0.0362, 0.0208, 0.0123, 0.0079, 0.0044, 0.0021, 0.0008, 0.0003, 0.0001, 0.0000, 0.0000},
         {0.9984, 0.8658, 0.7829, 0.7122, 0.6513, 0.5982, 0.5266, 0.4884, 0.4545, 0.4241, 0.4074, 0.3969,
          0.3867, 0.3794, 0.3760, 0.3746, 0.3737, 0.3732, 0.3730, 0.3729, 0.3729, 0.3729, 0.3729}},
        {3,
         {0.9913, 0.9773, 0.9622, 0.9342, 0.9080, 0.8747, 0.8359, 0.7950, 0.7493, 0.6788, 0.5794, 0.4560, 0.3600,
          0.2960, 0.2000, 0.1040},
         {0.3300, 0.3250, 0.3200, 0.3120, 0.3060, 0.3000, 0.2950, 0.2915, 0.2890, 0.2870, 0.2860, 0.2857, 0.2857,
          0.2857, 0.2857, 0.2857},
         {0.9814, 0.9529, 0.9238, 0.8745, 0.8335, 0.7872, 0.7398, 0.6952, 0.6497, 0.5844, 0.4971, 0.3909, 0.3086,
          0.2537, 0.1714, 0.0891},
         {0.8388, 0.6454, 0.4984, 0.3248, 0.2275, 0.1508, 0.0968, 0.0620, 0.0379, 0.0174, 0.0052, 0.0009, 0.0001,
          0.0000, 0.0000, 0.0000},
         {0.9116, 0.7992, 0.7082, 0.5929, 0.5238, 0.4674, 0.4273, 0.4021, 0.3857, 0.3732, 0.3672, 0.3656, 0.3655,
          0.3655, 0.3655, 0.3655}}};
    for (const Table& t : tables) {
        const SedovExact s(t.j, 1.4);
        for (std::size_t k = 0; k < t.lambda.size(); ++k) {
            const auto sim = s.similarity(t.lambda[k]);
            // The tables are rounded to 4 decimals (ExactPack compares with atol 1e-4).
            EXPECT_NEAR(sim.V, t.V[k], 1e-4) << "j " << t.j << " lambda " << t.lambda[k];
            EXPECT_NEAR(sim.f, t.f[k], 1e-4) << "j " << t.j << " lambda " << t.lambda[k];
            EXPECT_NEAR(sim.g, t.g[k], 1e-4) << "j " << t.j << " lambda " << t.lambda[k];
            EXPECT_NEAR(sim.h, t.h[k], 1e-4) << "j " << t.j << " lambda " << t.lambda[k];
        }
    }
}

TEST(SedovExact, PostShockStateIsStrongShockRankineHugoniot) {
    for (int j = 1; j <= 3; ++j)
        for (double gamma : {1.4, 5.0 / 3.0, 1.2, 3.0}) {
            const SedovExact s(j, gamma);
            const double E = 2.5, rho0 = 1.7, t = 0.3;
            const double R = s.shockRadius(E, rho0, t);
            EXPECT_NEAR(E, s.alpha() * rho0 * std::pow(R, j + 2) / (t * t), 1e-12 * E);
            const double Rdot = 2 * R / ((j + 2) * t);
            EXPECT_NEAR(s.shockSpeed(E, rho0, t), Rdot, 1e-14 * Rdot);
            const ExactState in = s.state(R * (1 - 1e-13), t, E, rho0);
            const double rho2 = rho0 * (gamma + 1) / (gamma - 1);
            EXPECT_NEAR(in.rho, rho2, 1e-9 * rho2) << j << " " << gamma;
            EXPECT_NEAR(in.u, 2 * Rdot / (gamma + 1), 1e-9 * Rdot) << j << " " << gamma;
            EXPECT_NEAR(in.p, 2 * rho0 * Rdot * Rdot / (gamma + 1), 1e-9 * rho0 * Rdot * Rdot) << j << " " << gamma;
            EXPECT_NEAR(in.e, in.p / ((gamma - 1) * in.rho), 1e-12 * in.e);
            const ExactState out = s.state(R * (1 + 1e-13), t, E, rho0);
            EXPECT_EQ(out.rho, rho0);
            EXPECT_EQ(out.u, 0.0);
            EXPECT_EQ(out.p, 0.0);
            EXPECT_EQ(out.e, 0.0);
        }
    // gamma 1.4: rho2 = 6 rho0; gamma 5/3: 4 rho0 (reference-data.md 1.2).
    const SedovExact sph(3, 1.4);
    EXPECT_NEAR(sph.rho(sph.shockRadius(0.851072, 1, 1) * (1 - 1e-14), 1, 0.851072, 1), 6.0, 1e-9);
    EXPECT_NEAR(SedovExact(2, 5.0 / 3.0).postShockDensity(2), 8.0, 1e-14);
}

TEST(SedovExact, ExactPackPointJustInsideTheShock) {
    // reference-data.md 1.2: spherical, E = 0.851072, t = 1 (R = 1): at 0.999 R rho -> 5.88,
    // p -> 0.1319, u -> 0.3326; at the front 6, 0.13333, 0.33333.
    const SedovExact s(3, 1.4);
    const ExactState a = s.state(0.999, 1, 0.851072, 1);
    EXPECT_NEAR(a.rho, 5.88, 5e-3);
    EXPECT_NEAR(a.p, 0.1319, 5e-5);
    EXPECT_NEAR(a.u, 0.3326, 5e-5);
    const ExactState f = s.state(1 - 1e-12, 1, 0.851072, 1);
    EXPECT_NEAR(f.rho, 6, 5e-6);
    EXPECT_NEAR(f.p, 0.13333, 5e-6);
    EXPECT_NEAR(f.u, 0.33333, 5e-6);
    EXPECT_NEAR(f.e, 5.5555e-2, 1e-5);  // ExactPack TestSedovShock
}

TEST(SedovExact, CentreIsAHotHomologousCore) {
    for (int j = 1; j <= 3; ++j) {
        const double gamma = 1.4, E = 1, rho0 = 1, t = 1;
        const SedovExact s(j, gamma);
        const double R = s.shockRadius(E, rho0, t);
        // Near the centre u = 2 r / ((j+2) gamma t) (V -> V0), rho -> 0 and p -> a constant.
        for (double lambda : {1e-3, 1e-6, 1e-12}) {
            const ExactState c = s.state(lambda * R, t, E, rho0);
            EXPECT_NEAR(c.u, 2 * lambda * R / ((j + 2) * gamma * t), 1e-6 * c.u) << j << " " << lambda;
            EXPECT_LT(c.rho, 1e-3 * rho0);
        }
        const ExactState c0 = s.state(0, t, E, rho0), c1 = s.state(1e-6 * R, t, E, rho0);
        EXPECT_EQ(c0.rho, 0.0);
        EXPECT_EQ(c0.u, 0.0);
        EXPECT_TRUE(std::isinf(c0.e));
        EXPECT_GT(c0.p, 0.0);
        EXPECT_NEAR(c0.p, c1.p, 1e-9 * c0.p);
    }
    // Kamm & Timmes table 3: h(0) = 0.3655 (spherical, gamma 1.4).
    EXPECT_NEAR(SedovExact(3, 1.4).similarity(0).h, 0.3655, 1e-4);
}

TEST(SedovExact, SweptMassIsConserved) {
    // Independent of the energy integral: all the gas swept by the shock is inside it,
    // S_j Int_0^R rho r^(j-1) dr = rho0 S_j R^j / j, i.e. j (gamma+1)/(gamma-1) Int_0^1 g l^(j-1) dl = 1.
    for (int j = 1; j <= 3; ++j)
        for (double gamma : {1.1, 1.4, 5.0 / 3.0, 3.0}) {
            const SedovExact s(j, gamma);
            const double I = exactIntegrate([&](double l) { return s.similarity(l).g * std::pow(l, j - 1); }, 0, 1, 1e-11);
            EXPECT_NEAR(j * (gamma + 1) / (gamma - 1) * I, 1.0, 1e-9) << "j " << j << " gamma " << gamma;
        }
}

TEST(SedovExact, ProfileEnergyEqualsTheBlastEnergy) {
    // Kinetic plus internal energy of the profile, integrated over r (not over the parameter q
    // used for alpha), recovers E.
    for (int j = 1; j <= 3; ++j) {
        const double gamma = 5.0 / 3.0, E = 3, rho0 = 2, t = 0.7;
        const SedovExact s(j, gamma);
        const double R = s.shockRadius(E, rho0, t);
        const double Sj = j == 1 ? 1 : j == 2 ? 2 * pi : 4 * pi;
        const double total = exactIntegrate(
            [&](double r) {
                const ExactState st = s.state(r, t, E, rho0);
                return Sj * std::pow(r, j - 1) * (0.5 * st.rho * st.u * st.u + st.p / (gamma - 1));
            },
            0, R, 1e-11);
        EXPECT_NEAR(total, E, 1e-8 * E) << j;
    }
}

TEST(SedovExact, ProfilesSolveTheEulerEquations) {
    // Residuals of mass, momentum and entropy equations by central differences in r and t:
    //   rho_t + (rho u)_r + (j-1) rho u / r = 0,  u_t + u u_r + p_r / rho = 0,  s_t + u s_r = 0,
    // s = ln(p / rho^gamma). Each residual is compared with the size of its largest term.
    for (int j = 1; j <= 3; ++j)
        for (double gamma : {1.4, 5.0 / 3.0, 2.5}) {
            const SedovExact s(j, gamma);
            const double E = 1, rho0 = 1, t = 1, R = s.shockRadius(E, rho0, t);
            auto at = [&](double r, double tt) { return s.state(r, tt, E, rho0); };
            for (double lambda : {0.55, 0.7, 0.85, 0.95}) {
                const double r = lambda * R, h = 1e-5 * R, k = 1e-5 * t;
                const ExactState c = at(r, t), rp = at(r + h, t), rm = at(r - h, t), tp = at(r, t + k), tm = at(r, t - k);
                const double rho_t = (tp.rho - tm.rho) / (2 * k);
                const double flux_r = (rp.rho * rp.u - rm.rho * rm.u) / (2 * h);
                const double mass = rho_t + flux_r + (j - 1) * c.rho * c.u / r;
                const double massScale = std::abs(rho_t) + std::abs(flux_r) + std::abs((j - 1) * c.rho * c.u / r);
                EXPECT_LT(std::abs(mass), 1e-7 * massScale) << "mass j " << j << " gamma " << gamma << " l " << lambda;
                const double u_t = (tp.u - tm.u) / (2 * k), u_r = (rp.u - rm.u) / (2 * h), p_r = (rp.p - rm.p) / (2 * h);
                const double mom = u_t + c.u * u_r + p_r / c.rho;
                const double momScale = std::abs(u_t) + std::abs(c.u * u_r) + std::abs(p_r / c.rho);
                EXPECT_LT(std::abs(mom), 1e-7 * momScale) << "momentum j " << j << " gamma " << gamma << " l " << lambda;
                auto ent = [&](const ExactState& x) { return std::log(x.p) - gamma * std::log(x.rho); };
                const double s_t = (ent(tp) - ent(tm)) / (2 * k), s_r = (ent(rp) - ent(rm)) / (2 * h);
                EXPECT_LT(std::abs(s_t + c.u * s_r), 1e-7 * (std::abs(s_t) + std::abs(c.u * s_r)))
                    << "entropy j " << j << " gamma " << gamma << " l " << lambda;
            }
        }
}

TEST(SedovExact, GammaTwoSpecialCaseJoinsTheGeneralForm) {
    // gamma = 2 uses Kamm & Timmes' omega3 singular form; it must agree with the general form
    // just beside it (the variation of alpha with gamma is O(1) here).
    for (int j = 1; j <= 3; ++j) {
        const SedovExact at2(j, 2.0), below(j, 2.0 - 1e-6), above(j, 2.0 + 1e-6);
        EXPECT_NEAR(at2.alpha(), below.alpha(), 2e-6 * at2.alpha()) << j;
        EXPECT_NEAR(at2.alpha(), above.alpha(), 2e-6 * at2.alpha()) << j;
        for (double lambda : {0.3, 0.8, 0.99}) {
            const auto a = at2.similarity(lambda), b = below.similarity(lambda);
            EXPECT_NEAR(a.g, b.g, 1e-5 * std::max(1e-3, a.g)) << j << " " << lambda;
            EXPECT_NEAR(a.h, b.h, 1e-5) << j << " " << lambda;
            EXPECT_NEAR(a.f, b.f, 1e-5) << j << " " << lambda;
        }
    }
}

TEST(SedovExact, ScalingWithEnergyDensityAndTime) {
    const SedovExact s(2, 1.4);
    const double R1 = s.shockRadius(1, 1, 1);
    EXPECT_NEAR(s.shockRadius(1, 1, 4), R1 * std::pow(4.0, 2.0 / 4), 1e-13);   // R ~ t^(2/(j+2))
    EXPECT_NEAR(s.shockRadius(16, 1, 1), R1 * 2, 1e-13);                      // R ~ E^(1/(j+2))
    EXPECT_NEAR(s.shockRadius(1, 16, 1), R1 / 2, 1e-13);
    // Self-similar: rho(lambda R(t), t) does not depend on t.
    EXPECT_NEAR(s.rho(0.8 * s.shockRadius(1, 1, 0.5), 0.5, 1, 1), s.rho(0.8 * s.shockRadius(1, 1, 2), 2, 1, 1), 1e-12);
    // Before the blast: undisturbed gas.
    EXPECT_EQ(s.shockRadius(1, 1, 0), 0.0);
    EXPECT_EQ(s.state(0.1, 0, 1, 3).rho, 3.0);
}

TEST(SedovExact, UnsupportedParametersAreErrors) {
    EXPECT_THROW(SedovExact(3, 7.0), Error);   // vacuum core
    EXPECT_THROW(SedovExact(3, 8.0), Error);
    EXPECT_NO_THROW(SedovExact(1, 8.0));        // planar has no vacuum case
    EXPECT_THROW(SedovExact(3, 1.0), Error);
    EXPECT_THROW(SedovExact(0, 1.4), Error);
    EXPECT_THROW(SedovExact(4, 1.4), Error);
    EXPECT_THROW(SedovExact(3, 1.4).shockRadius(-1, 1, 1), Error);
    EXPECT_THROW(SedovExact(3, 1.4).similarity(1.5), Error);
}
