// SPDX-License-Identifier: GPL-3.0-or-later
// RiemannExact: star states, wave speeds and sampling against ExactPack (lanl/ExactPack,
// exactpack/tests/test_riemann.py) and reference-data.md 1.1; conservation across waves.

#include "core/Error.hpp"
#include "postProcessing/RiemannExact.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace era;

namespace {

void expectRel(double value, double expected, double rel, const char* what) {
    EXPECT_NEAR(value, expected, rel * std::abs(expected)) << what;
}

RiemannExact sod() { return RiemannExact({1, 0, 1}, {0.125, 0, 0.1}, 1.4); }

}  // namespace

TEST(RiemannExact, SodStarStateMatchesExactPackTo1e8) {
    const RiemannExact r = sod();
    // ExactPack Test_Riemann1 (full precision; reference-data.md 1.1 quotes them to 8-11 digits).
    expectRel(r.pStar(), 0.30313017805042364, 1e-8, "p*");
    expectRel(r.uStar(), 0.9274526200494746, 1e-8, "u*");
    expectRel(r.rhoStarLeft(), 0.42631942817827095, 1e-8, "rho*L");
    expectRel(r.rhoStarRight(), 0.26557371170518734, 1e-8, "rho*R");
    expectRel(r.eStarLeft(), 1.7776000694229792, 1e-8, "e*L");
    expectRel(r.eStarRight(), 2.853540887990146, 1e-8, "e*R");
    expectRel(r.cStarLeft(), 0.9977254326100283, 1e-8, "c*L");
    expectRel(r.cStarRight(), 1.26411348275164, 1e-8, "c*R");
    EXPECT_FALSE(r.leftShock());
    EXPECT_TRUE(r.rightShock());
    EXPECT_LT(r.iterations(), 20);
}

TEST(RiemannExact, SodWaveSpeedsAndPositionsAtT02) {
    const RiemannExact r = sod();
    const auto w = r.waveSpeeds();
    // ExactPack Vregs.
    expectRel(w.leftHead, -1.1832159566199232, 1e-8, "head");
    expectRel(w.leftTail, -0.07027281256055373, 1e-8, "tail");
    expectRel(w.contact, 0.9274526200494746, 1e-8, "contact");
    expectRel(w.rightHead, 1.7521557320295664, 1e-8, "shock");
    EXPECT_EQ(w.rightHead, w.rightTail);
    // reference-data.md: positions at t = 0.2, to the 5 digits given.
    const double t = 0.2, x0 = 0.5;
    EXPECT_NEAR(x0 + w.leftHead * t, 0.26336, 5e-6);
    EXPECT_NEAR(x0 + w.leftTail * t, 0.48595, 5e-6);
    EXPECT_NEAR(x0 + w.contact * t, 0.68549, 5e-6);
    EXPECT_NEAR(x0 + w.rightHead * t, 0.85043, 5e-6);
    // The sampled solution changes state exactly at those positions.
    const double eps = 1e-7;
    EXPECT_DOUBLE_EQ(r.at(x0 + w.leftHead * t - eps, t, x0).rho, 1.0);
    EXPECT_LT(r.at(x0 + w.leftHead * t + 1e-3, t, x0).rho, 1.0 - 1e-3);
    EXPECT_NEAR(r.at(x0 + w.leftTail * t + eps, t, x0).rho, r.rhoStarLeft(), 1e-14);
    EXPECT_NEAR(r.at(x0 + w.contact * t - eps, t, x0).rho, r.rhoStarLeft(), 1e-14);
    EXPECT_NEAR(r.at(x0 + w.contact * t + eps, t, x0).rho, r.rhoStarRight(), 1e-14);
    EXPECT_NEAR(r.at(x0 + w.rightHead * t - eps, t, x0).p, r.pStar(), 1e-14);
    EXPECT_DOUBLE_EQ(r.at(x0 + w.rightHead * t + eps, t, x0).rho, 0.125);
    EXPECT_DOUBLE_EQ(r.at(x0 + w.rightHead * t + eps, t, x0).p, 0.1);
}

TEST(RiemannExact, Toro123ProblemTwoRarefactions) {
    // Toro test 2: (1, -2, 0.4) | (1, 2, 0.4); ExactPack Test_Riemann2.
    const RiemannExact r({1, -2, 0.4}, {1, 2, 0.4}, 1.4);
    EXPECT_FALSE(r.leftShock());
    EXPECT_FALSE(r.rightShock());
    expectRel(r.pStar(), 0.0018938734192488482, 1e-8, "p*");
    expectRel(r.rhoStarLeft(), 0.021852118200170755, 1e-8, "rho*L");
    expectRel(r.rhoStarRight(), 0.021852118200170755, 1e-8, "rho*R");
    expectRel(r.eStarLeft(), 0.21666931803824513, 1e-8, "e*");
    expectRel(r.cStarLeft(), 0.3483314773336128, 1e-8, "c*");
    EXPECT_NEAR(r.uStar(), 0, 1e-12);  // symmetric problem
    // reference-data.md digits: p* = 0.00189387, rho* = 0.0218521.
    EXPECT_NEAR(r.pStar(), 0.00189387, 5e-9);
    EXPECT_NEAR(r.rhoStarLeft(), 0.0218521, 5e-8);
    const auto w = r.waveSpeeds();
    expectRel(w.leftHead, -2.748331477354788, 1e-10, "head");
    expectRel(w.leftTail, -0.3483314772277357, 1e-8, "tail");
    expectRel(w.rightTail, 0.3483314774394899, 1e-8, "right tail");
}

TEST(RiemannExact, ToroTest3LeftBlastInMovingFrame) {
    // Toro test 3 run in the frame moving with -19.59745 (ExactPack Test_Riemann3).
    const RiemannExact r({1, -19.59745, 1000}, {1, -19.59745, 0.01}, 1.4);
    expectRel(r.pStar(), 460.8937874913832, 1e-8, "p*");
    expectRel(r.rhoStarLeft(), 0.5750622984765552, 1e-8, "rho*L");
    expectRel(r.rhoStarRight(), 5.999240704796234, 1e-8, "rho*R");
    expectRel(r.eStarLeft(), 2003.6689447055342, 1e-8, "e*L");
    expectRel(r.eStarRight(), 192.06338358907274, 1e-8, "e*R");
    EXPECT_NEAR(r.uStar(), 1.388723067208275e-06, 1e-9);  // the contact almost at rest
    // reference-data.md digits: p* = 460.893787, rho*L = 0.575062, rho*R = 5.999241.
    EXPECT_NEAR(r.pStar(), 460.893787, 5e-7);
    EXPECT_NEAR(r.rhoStarLeft(), 0.575062, 5e-7);
    EXPECT_NEAR(r.rhoStarRight(), 5.999241, 5e-7);
    const auto w = r.waveSpeeds();
    expectRel(w.leftHead, -57.01402386773941, 1e-10, "head");
    expectRel(w.leftTail, -33.49708220127174, 1e-8, "tail");
    expectRel(w.rightHead, 3.920086966903227, 1e-8, "shock");
}

TEST(RiemannExact, TwoGammaShockTube) {
    // Left gamma 2 at p = 2, right gamma 1.4 (ExactPack Test_Riemann1_modified).
    const RiemannExact r({1, 0, 2}, {0.125, 0, 0.1}, 2.0, 1.4);
    expectRel(r.pStar(), 0.4303319371967973, 1e-8, "p*");
    expectRel(r.uStar(), 1.2757096812803406, 1e-8, "u*");
    expectRel(r.rhoStarLeft(), 0.46385985879185393, 1e-8, "rho*L");
    expectRel(r.rhoStarRight(), 0.3253795605032907, 1e-8, "rho*R");
    expectRel(r.eStarLeft(), 0.9277197175837077, 1e-8, "e*L");
    expectRel(r.eStarRight(), 3.3063842157999144, 1e-8, "e*R");
    expectRel(r.cStarLeft(), 1.3621451593598295, 1e-8, "c*L");
    expectRel(r.cStarRight(), 1.3607259683154251, 1e-8, "c*R");
    // reference-data.md digits: p* = 0.430332, u* = 1.275710.
    EXPECT_NEAR(r.pStar(), 0.430332, 5e-7);
    EXPECT_NEAR(r.uStar(), 1.275710, 5e-7);
    const auto w = r.waveSpeeds();
    EXPECT_NEAR(w.leftHead, -2.0, 1e-14);  // c_L = sqrt(2 * 2 / 1)
    expectRel(w.leftTail, -0.08643547807948893, 1e-8, "tail");
    expectRel(w.rightHead, 2.0715179451526007, 1e-8, "shock");
    // Each side keeps its own gamma: e = p/((gamma-1) rho) with 2 on the left, 1.4 on the right.
    EXPECT_EQ(r.gammaAt(w.contact - 1e-9), 2.0);
    EXPECT_EQ(r.gammaAt(w.contact + 1e-9), 1.4);
    const ExactState s = r.sample(0.5 * (w.leftHead + w.leftTail));
    EXPECT_NEAR(s.e, s.p / (1.0 * s.rho), 1e-14);
}

TEST(RiemannExact, MirroredProblemGivesMirroredSolution) {
    const RiemannExact a = sod();
    const RiemannExact b({0.125, 0, 0.1}, {1, 0, 1}, 1.4);
    EXPECT_NEAR(b.pStar(), a.pStar(), 1e-14);
    EXPECT_NEAR(b.uStar(), -a.uStar(), 1e-14);
    EXPECT_NEAR(b.rhoStarLeft(), a.rhoStarRight(), 1e-14);
    for (double xi = -2; xi <= 2; xi += 0.01234) {
        const ExactState sa = a.sample(xi), sb = b.sample(-xi);
        EXPECT_NEAR(sb.rho, sa.rho, 1e-13) << xi;
        EXPECT_NEAR(sb.u, -sa.u, 1e-13) << xi;
        EXPECT_NEAR(sb.p, sa.p, 1e-13) << xi;
    }
}

TEST(RiemannExact, SamplingIsContinuousAcrossFanEnds) {
    for (const RiemannExact& r : {sod(), RiemannExact({1, -2, 0.4}, {1, 2, 0.4}, 1.4),
                                  RiemannExact({1, 0, 2}, {0.125, 0, 0.1}, 2.0, 1.4)}) {
        const auto w = r.waveSpeeds();
        const double eps = 1e-9;
        for (double xi : {w.leftHead, w.leftTail}) {
            const ExactState lo = r.sample(xi - eps), hi = r.sample(xi + eps);
            EXPECT_NEAR(lo.rho, hi.rho, 1e-7) << xi;
            EXPECT_NEAR(lo.u, hi.u, 1e-7) << xi;
            EXPECT_NEAR(lo.p, hi.p, 1e-7) << xi;
            EXPECT_NEAR(lo.e, hi.e, 1e-7) << xi;
        }
        if (!r.rightShock())
            for (double xi : {w.rightTail, w.rightHead}) {
                const ExactState lo = r.sample(xi - eps), hi = r.sample(xi + eps);
                EXPECT_NEAR(lo.rho, hi.rho, 1e-7) << xi;
                EXPECT_NEAR(lo.u, hi.u, 1e-7) << xi;
                EXPECT_NEAR(lo.p, hi.p, 1e-7) << xi;
            }
        // Across the contact p and u are continuous, rho jumps from rho*L to rho*R.
        const ExactState l = r.sample(w.contact - eps), c = r.sample(w.contact + eps);
        EXPECT_NEAR(l.p, c.p, 1e-12);
        EXPECT_NEAR(l.u, c.u, 1e-12);
        EXPECT_NEAR(l.rho - c.rho, r.rhoStarLeft() - r.rhoStarRight(), 1e-12);
    }
}

TEST(RiemannExact, FanKeepsRiemannInvariantAndEntropy) {
    const double g = 1.4;
    const RiemannExact r = sod();
    const auto w = r.waveSpeeds();
    const double cL = std::sqrt(g * 1 / 1), JL = 0 + 2 * cL / (g - 1), sL = 1 / std::pow(1.0, g);
    for (int k = 1; k < 10; ++k) {
        const double xi = w.leftHead + (w.leftTail - w.leftHead) * k / 10.0;
        const ExactState s = r.sample(xi);
        const double c = std::sqrt(g * s.p / s.rho);
        EXPECT_NEAR(s.u + 2 * c / (g - 1), JL, 1e-12) << xi;        // J+ constant through a 1-fan
        EXPECT_NEAR(s.p / std::pow(s.rho, g), sL, 1e-12) << xi;     // isentropic
        EXPECT_NEAR(s.u - c, xi, 1e-12) << xi;                      // the C- characteristic through the origin
    }
}

TEST(RiemannExact, ShockSatisfiesRankineHugoniot) {
    const double g = 1.4;
    const RiemannExact r = sod();
    const double S = r.waveSpeeds().rightHead;
    const ExactState a = r.sample(S + 1e-9), b = r.sample(S - 1e-9);  // ahead, behind
    const double ma = a.rho * (a.u - S), mb = b.rho * (b.u - S);
    EXPECT_NEAR(ma, mb, 1e-12);
    EXPECT_NEAR(ma * (a.u - S) + a.p, mb * (b.u - S) + b.p, 1e-12);
    const double ha = a.e + a.p / a.rho + 0.5 * (a.u - S) * (a.u - S);
    const double hb = b.e + b.p / b.rho + 0.5 * (b.u - S) * (b.u - S);
    EXPECT_NEAR(ha, hb, 1e-12);
    EXPECT_NEAR(a.e, 0.1 / ((g - 1) * 0.125), 1e-14);
}

TEST(RiemannExact, ColdSlabsCollidingMatchStrongShockValues) {
    // Two cold (p = 0) gamma = 5/3 slabs meeting at +-1: the wall problem of reference-data.md 1.4
    // (Saltzmann piston): rho2 = 4, p2 = 4/3, shock speed 1/3 in the lab frame (4/3 from the piston).
    const RiemannExact r({1, 1, 0}, {1, -1, 0}, 5.0 / 3.0);
    EXPECT_NEAR(r.uStar(), 0, 1e-14);
    EXPECT_NEAR(r.pStar(), 4.0 / 3.0, 1e-12);
    EXPECT_NEAR(r.rhoStarLeft(), 4, 1e-12);
    EXPECT_NEAR(r.eStarRight(), 0.5, 1e-12);
    EXPECT_NEAR(r.waveSpeeds().rightHead, 1.0 / 3.0, 1e-12);
}

TEST(RiemannExact, VacuumAndBadStatesAreErrors) {
    // 2 c/(gamma-1) * 2 = 7.48 < u_R - u_L = 8: the rarefactions separate.
    try {
        RiemannExact({1, -4, 0.4}, {1, 4, 0.4}, 1.4);
        FAIL() << "vacuum not detected";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("vacuum"), std::string::npos) << e.message();
    }
    // Just short of the vacuum: still a solution, with a tiny positive p*.
    const RiemannExact nearVacuum({1, -3.7, 0.4}, {1, 3.7, 0.4}, 1.4);
    EXPECT_GT(nearVacuum.pStar(), 0);
    EXPECT_LT(nearVacuum.pStar(), 1e-5);
    EXPECT_THROW(RiemannExact({0, 0, 1}, {1, 0, 1}, 1.4), Error);
    EXPECT_THROW(RiemannExact({1, 0, -1}, {1, 0, 1}, 1.4), Error);
    EXPECT_THROW(RiemannExact({1, 0, 1}, {1, 0, 1}, 1.0), Error);
    EXPECT_THROW(RiemannExact({1, 0, 1}, {1, 0, 1}, 1.4, 0.9), Error);
}

TEST(RiemannExact, InitialStatesAtTimeZero) {
    const RiemannExact r = sod();
    EXPECT_EQ(r.at(0.4999, 0, 0.5).rho, 1.0);
    EXPECT_EQ(r.at(0.5, 0, 0.5).rho, 0.125);
    EXPECT_NEAR(r.at(0.7, 0, 0.5).e, 0.1 / (0.4 * 0.125), 1e-15);
}
