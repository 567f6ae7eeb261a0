// SPDX-License-Identifier: GPL-3.0-or-later
#include "physics/Integrator.hpp"
#include "physics/Package.hpp"

#include <gtest/gtest.h>

using namespace era;

namespace {
Dictionary gravityDict(const std::string& value) {
    return Dictionary::readString("value " + value + ";", "gravityTest");
}
}  // namespace

// Constant acceleration: both integrators are exact, x = x0 + v0 t + g t^2 / 2.
class BallisticMotion : public ::testing::TestWithParam<std::string> {};

TEST_P(BallisticMotion, isExactToRoundOff) {
    ParticleStore<2> store;
    EvolvedFields evolved;
    auto integrator = Integrator<2>::New(Dictionary::readString("integrator " + GetParam() + ";"));
    integrator->registerFields(store, evolved);
    auto gravity = Package<2>::New("gravity", gravityDict("(0 -9.81 0) [m/s^2]"), PackageContext{});
    gravity->registerFields(store, evolved);
    store.addSet("cloud", "copper", 2);
    auto& x = store.vector("x");
    auto& v = store.vector("v");
    x[1] = {1, 2};
    v[0] = {5, 5};
    v[1] = {-3, 8};
    const auto x0 = x, v0 = v;

    int evaluations = 0;
    auto evaluate = [&](double t) {
        ++evaluations;
        auto& a = store.vector("dvdt");
        for (auto& ai : a) ai.setZero();
        gravity->run(Stage::forces, store, t);
    };
    bool ratesCurrent = false;
    const double dt = 1e-3;
    double t = 0;
    for (int n = 0; n < 1000; ++n, t += dt) integrator->step(store, evolved, t, dt, evaluate, ratesCurrent);
    const Dim<2>::Vector g(0, -9.81);
    for (int i = 0; i < 2; ++i) {
        const Dim<2>::Vector exact = x0[i] + v0[i] * t + 0.5 * g * t * t;
        EXPECT_NEAR((x[i] - exact).norm(), 0.0, 1e-12);
        EXPECT_NEAR((v[i] - (v0[i] + g * t)).norm(), 0.0, 1e-12);
    }
    // one evaluation per step for the leapfrog (plus the first), two for the predictor-corrector
    EXPECT_EQ(evaluations, GetParam() == "leapfrog" ? 1001 : 2000);
}

INSTANTIATE_TEST_SUITE_P(Integrators, BallisticMotion, ::testing::Values("leapfrog", "predictorCorrector"));

TEST(Gravity, outOfPlaneComponentIsAnError) {
    EXPECT_THROW(Package<2>::New("gravity", gravityDict("(0 0 -9.81)"), PackageContext{}), Error);
    EXPECT_THROW(Package<2>::New("gravity", gravityDict("(0 -9.81 0) [m/s]"), PackageContext{}), Error);
    EXPECT_NO_THROW(Package<3>::New("gravity", gravityDict("(0 0 -9.81)"), PackageContext{}));
}

TEST(Package, unknownTypeListsTheValidOnes) {
    try {
        Package<2>::New("gravty", Dictionary(), PackageContext{});
        FAIL();
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("did you mean 'gravity'"), std::string::npos) << what;
        EXPECT_NE(what.find("gravity"), std::string::npos);
    }
}
