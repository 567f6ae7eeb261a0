// SPDX-License-Identifier: GPL-3.0-or-later
// The vector-lane pair pass (LanePass) against the scalar pair pass, its reference: on random
// 2D and 3D scenes (a jittered lattice of graded spacing, ghosts of two walls, random fields,
// constant and varying h, Wendland C2 and the cubic spline, both pressure forms) the summed
// density and every output of the gas forces pass agree to rounding, measured as
// max_i |lanes_i - scalar_i| / max_i |scalar_i| per field (component); the lanes' results do not
// depend on the thread count.
#include "sph/DensityPolicy.hpp"
#include "sph/ForcesStage.hpp"

#include "kernels/KernelFunction.hpp"

#include <gtest/gtest.h>
#include <hwy/targets.h>
#include <omp.h>

#include <cmath>
#include <random>

using namespace era;

namespace {

template <int D>
struct LaneScene {
    using Vector = typename Dim<D>::Vector;
    ParticleStore<D> store;
    Dictionary boundaries = Dictionary::readString(
        "left { type wall; point (0 0 0); normal (-1 0 0); } bottom { type symmetryPlane; point (0 0 0); "
        "normal (0 -1 0); }",
        "laneTest");

    /// side^D particles in the unit box, spacing graded by a factor ~2 along x, jittered by 20 %;
    /// h = 1.5 dx (times 0.8 to 1.2 when varying), random v, rho, p, c.
    LaneScene(Index side, bool varyingH, unsigned seed) {
        store.addVectorField("x", Dimensions::length());
        store.addVectorField("v", Dimensions::velocity());
        store.addVectorField("dvdt", Dimensions::make(0, 1, -2));
        for (const char* name : {"m", "rho", "h", "p", "cs", "dedt", "vsig", "drhodt", "e"})
            store.addScalarField(name, Dimensions::none());
        Index n = 1;
        for (int d = 0; d < D; ++d) n *= side;
        store.addSet("gas", "gas", n);
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<Real> u(-0.5, 0.5);
        const Real dx = 1.0 / side;
        for (Index k = 0; k < n; ++k) {
            Index rest = k;
            Vector x;
            for (int d = 0; d < D; ++d) {
                x[d] = (rest % side + 0.5 + 0.2 * u(rng)) * dx;
                rest /= side;
            }
            x[0] = x[0] * (0.5 + 0.5 * x[0]) * 1.4;  // graded: spacing 0.7 dx at the wall, 2.1 dx at x = 1
            store.vector("x")[k] = x;
            for (int d = 0; d < D; ++d) store.vector("v")[k][d] = u(rng);
            store.scalar("rho")[k] = 1 + 0.3 * u(rng);
            store.scalar("m")[k] = store.scalar("rho")[k] * std::pow(dx, D) * (1 + 0.1 * u(rng));
            store.scalar("h")[k] = 1.5 * dx * (varyingH ? 1 + 0.4 * u(rng) : 1.0);
            store.scalar("p")[k] = 1 + 0.5 * u(rng);
            store.scalar("cs")[k] = 1 + 0.2 * u(rng);
        }
    }
};

template <int D>
struct Outputs {
    std::vector<Real> rho, dedt, vsig, drhodt;
    std::vector<typename Dim<D>::Vector> a;
};

/// The density (summation) and the forces (continuity density: its rate drhodt too) of the
/// scene, with the lanes or without, on `threads` threads.
template <int D>
Outputs<D> run(LaneScene<D>& scene, const std::string& kernelName, bool lanes, PressureForm form, int threads,
               bool* ranInLanes = nullptr) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    const Kernel<D> kernel(*KernelFunction::New(kernelName));
    PairContextSettings settings;
    settings.vectorLanes = lanes;
    PairContext<D> context(settings, &scene.boundaries, false, kernel.support());
    ParticleStore<D>& store = scene.store;
    context.beginStep(store, 0);  // the spatial sort, the ghosts, the list
    const std::vector<Real> rho0 = store.scalar("rho");
    auto summation = DensityPolicy<D>::New(Dictionary::readString("density summation;", "laneTest"));
    summation->compute(context, kernel, store);
    Outputs<D> out;
    out.rho = store.scalar("rho");
    store.scalar("rho") = rho0;
    const Dictionary hydro = Dictionary::readString("density continuity; viscosity monaghanGingold;", "laneTest");
    auto continuity = DensityPolicy<D>::New(hydro);
    auto viscosity = ArtificialViscosity<D>::New(hydro);
    viscosity->initialise(store, Dictionary::readString("gas { viscosity { alpha 1; beta 2; } }", "laneTest"));
    ForcesStage<D> forces({.form = form});
    for (auto* f : {&store.scalar("dedt"), &store.scalar("drhodt"), &store.scalar("vsig")}) std::fill(f->begin(), f->end(), 0);
    std::fill(store.vector("dvdt").begin(), store.vector("dvdt").end(), Dim<D>::Vector::Zero());
    forces.run(context, kernel, store, *viscosity, *continuity, nullptr);
    out.a = store.vector("dvdt");
    out.dedt = store.scalar("dedt");
    out.vsig = store.scalar("vsig");
    out.drhodt = store.scalar("drhodt");
    if (ranInLanes) *ranInLanes = context.lanes(store) != nullptr && context.lanes(store)->clusterPairs().nI > 0;
    EXPECT_GT(context.ghosts().size(), 0) << "the test needs ghosts";
    omp_set_num_threads(before);
    return out;
}

Real worst(const std::vector<Real>& a, const std::vector<Real>& b) {
    Real scale = 0, diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        scale = std::max(scale, std::abs(b[i]));
        diff = std::max(diff, std::abs(a[i] - b[i]));
    }
    return diff / scale;
}
template <class V>
Real worst(const std::vector<V>& a, const std::vector<V>& b, int c) {
    std::vector<Real> x(a.size()), y(b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        x[i] = a[i][c];
        y[i] = b[i][c];
    }
    return worst(x, y);
}

// the largest differences measured (2D and 3D, every case below, AVX3 and the scalar target
// alike): 7.9e-16 (density), 1.8e-14 (forces, dv/dt); the thresholds leave a factor of ~3
constexpr Real densityLimit = 3e-15, forcesLimit = 5e-14;

template <int D>
void compare(Index side, bool varyingH, const std::string& kernel, PressureForm form, unsigned seed) {
    LaneScene<D> lanesScene(side, varyingH, seed), scalarScene(side, varyingH, seed);
    bool ran = false;
    const Outputs<D> lanes = run(lanesScene, kernel, true, form, 1, &ran);
    const Outputs<D> scalar = run(scalarScene, kernel, false, form, 1);
    ASSERT_TRUE(ran) << "the lanes did not run";
    ASSERT_EQ(lanesScene.store.scalar("m"), scalarScene.store.scalar("m")) << "the two runs sorted alike";
    const Real rho = worst(lanes.rho, scalar.rho), dedt = worst(lanes.dedt, scalar.dedt),
               vsig = worst(lanes.vsig, scalar.vsig), drhodt = worst(lanes.drhodt, scalar.drhodt);
    Real a = 0;
    for (int c = 0; c < D; ++c) a = std::max(a, worst(lanes.a, scalar.a, c));
    std::printf("LanePass %dD %s %s h: rho %.2g, a %.2g, dedt %.2g, drhodt %.2g, vsig %.2g\n", D, kernel.c_str(),
                varyingH ? "varying" : "uniform", rho, a, dedt, drhodt, vsig);
    EXPECT_LT(rho, densityLimit);
    EXPECT_LT(a, forcesLimit);
    EXPECT_LT(dedt, forcesLimit);
    EXPECT_LT(drhodt, forcesLimit);
    EXPECT_LT(vsig, forcesLimit);
    EXPECT_GT(rho + a + dedt, 0) << "bit for bit the scalar results: did the lanes run?";
}

TEST(LanePass, the2DLanesAgreeWithTheScalarPass) {
    compare<2>(60, false, "wendlandC2", {}, 3);
    compare<2>(60, true, "wendlandC2", {}, 4);
    compare<2>(60, false, "cubicSpline", {}, 5);
    compare<2>(60, true, "cubicSpline", {.own = 0, .partner = 1, .ownWork = 0.5, .otherWork = 0.5}, 6);
}

TEST(LanePass, the3DLanesAgreeWithTheScalarPass) {
    compare<3>(16, false, "wendlandC2", {}, 7);
    compare<3>(16, true, "cubicSpline", {.own = 0, .partner = 1, .ownWork = 0.5, .otherWork = 0.5}, 8);
}

TEST(LanePass, everyCompiledInstructionSetAgrees) {
    // each target the build has and the processor supports (AVX3, AVX2, SSE4, SSSE3, EMU128 here)
    for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        std::printf("LanePass: target %s\n", LanePass<2>::target().c_str());
        compare<2>(40, true, "wendlandC2", {}, 10);
        compare<3>(12, false, "cubicSpline", {}, 11);
    }
    hwy::SetSupportedTargetsForTest(0);
}

TEST(LanePass, theLanesDoNotDependOnTheThreadCount) {
    LaneScene<2> one(80, true, 9), two(80, true, 9);
    const Outputs<2> a = run(one, "wendlandC2", true, {}, 1), b = run(two, "wendlandC2", true, {}, 2);
    EXPECT_EQ(a.rho, b.rho);
    EXPECT_EQ(a.a, b.a);
    EXPECT_EQ(a.dedt, b.dedt);
    EXPECT_EQ(a.drhodt, b.drhodt);
    EXPECT_EQ(a.vsig, b.vsig);
}

TEST(LanePass, aKernelWithoutALaneFormIsLeftToTheScalarPass) {
    EXPECT_FALSE(LanePass<2>::covers(Kernel<2>(*KernelFunction::New("quinticSpline"))));
    EXPECT_FALSE(LanePass<2>::covers(Kernel<2>(*KernelFunction::New("wendlandC4"))));
    EXPECT_FALSE(LanePass<1>::covers(Kernel<1>(*KernelFunction::New("wendlandC2"))));
    EXPECT_TRUE(LanePass<3>::covers(Kernel<3>(*KernelFunction::New("cubicSpline"))));
}

}  // namespace
