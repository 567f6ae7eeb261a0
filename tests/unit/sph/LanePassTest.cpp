// SPDX-License-Identifier: GPL-3.0-or-later
// The vector-lane pair pass (LanePass) against the scalar pair pass, its reference: on random
// 2D and 3D scenes (a jittered lattice of graded spacing, ghosts of two walls, random fields,
// constant and varying h, Wendland C2 and the cubic spline, both pressure forms) the summed
// density and every output of the gas forces pass agree to rounding, measured as
// max_i |lanes_i - scalar_i| / max_i |scalar_i| per field (component); the lanes' results do not
// depend on the thread count. The solid forces likewise (random deviatoric stress, tension for
// the artificial stress), with and without the artificial stress, solid and gas sets mixed
// particle by particle (per-set viscosity coefficients and exponents, a gas with S = R = 0),
// for dv/dt, de/dt, drho/dt, the signal speed, the velocity gradient, dS/dt and the strain rate.
#include "sph/DensityPolicy.hpp"
#include "sph/ForcesStage.hpp"
#include "sph/PairPass.hpp"

#include "kernels/KernelFunction.hpp"

#include <gtest/gtest.h>
#include <hwy/targets.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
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

    Dictionary materials;
    std::unique_ptr<SolidStress<D>> solid;  ///< where the materials have strength
    EvolvedFields evolved;

    /// side^D particles in the unit box, spacing graded by a factor ~2 along x, jittered by 20 %;
    /// h = 1.5 dx (times 0.8 to 1.2 when varying), random v, rho, p, c; `sets` of the materials
    /// `materials` in equal shares, the lattice sites shuffled among them (each neighbourhood
    /// mixes the sets). With strength: a random deviatoric stress (zero where the set has none),
    /// pressures of both signs, and the artificial stress from them (afterEquationOfState).
    LaneScene(Index side, bool varyingH, unsigned seed,
              const std::string& materialText = "gas { viscosity { alpha 1; beta 2; } }",
              const std::vector<std::string>& sets = {"gas"})
        : materials(Dictionary::readString(materialText, "laneTest")) {
        store.addVectorField("x", Dimensions::length());
        store.addVectorField("v", Dimensions::velocity());
        store.addVectorField("dvdt", Dimensions::make(0, 1, -2));
        for (const char* name : {"m", "rho", "h", "p", "cs", "dedt", "vsig", "drhodt", "e"})
            store.addScalarField(name, Dimensions::none());
        if (SolidStress<D>::declared(materials)) {
            solid = std::make_unique<SolidStress<D>>(materials, false);
            solid->registerFields(store, evolved);
        }
        Index n = 1;
        for (int d = 0; d < D; ++d) n *= side;
        const Index share = n / static_cast<Index>(sets.size());
        for (std::size_t k = 0; k < sets.size(); ++k)
            store.addSet(sets[k], sets[k], k + 1 < sets.size() ? share : n - share * static_cast<Index>(k));
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<Real> u(-0.5, 0.5);
        std::vector<Index> site(n);
        std::iota(site.begin(), site.end(), 0);
        if (sets.size() > 1) std::shuffle(site.begin(), site.end(), rng);
        const Real dx = 1.0 / side;
        for (Index k = 0; k < n; ++k) {
            Index rest = site[k];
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
            store.scalar("p")[k] = (solid ? 0.2 : 1) + 0.5 * u(rng);
            store.scalar("cs")[k] = 1 + 0.2 * u(rng);
        }
        if (!solid) return;
        solid->initialise(store);
        auto& S = store.tensor("S");
        for (const auto& set : store.sets()) {
            const bool strength = materials.subDict(set.material).found("strength");
            for (Index k = set.begin; k < set.end; ++k) {
                S[k].setZero();
                if (!strength) continue;
                for (int a = 0; a < D; ++a)
                    for (int b = a; b < D; ++b) S[k](a, b) = S[k](b, a) = 0.5 * u(rng);
                S[k] -= (S[k].trace() / D) * Dim<D>::Tensor::Identity();
            }
        }
        solid->afterEquationOfState(store);  // the shear moduli, the longitudinal cs, R
    }
};

template <int D>
struct Outputs {
    std::vector<Real> rho, dedt, vsig, drhodt, epsDot;
    std::vector<typename Dim<D>::Vector> a;
    std::vector<typename Dim<D>::Tensor> dSdt, gradV;
};

/// L_i = -sum_j V_j v_ij (grad_i W_ij)^T, the scalar pass's definition (ForcesBody), for the
/// lanes' velocity gradients.
template <int D>
struct VelocityGradientBody {
    using Tensor = typename Dim<D>::Tensor;
    const typename Dim<D>::Vector* v;
    const Real *m, *rho;
    Tensor* out;
    struct Sums {
        Tensor L = Tensor::Zero();
    };
    struct Own {};
    static void merge(Sums& into, const Sums& from) { into.L += from.L; }
    Own own(Index) const { return {}; }
    void pair(const PairGeometry<D>& g, Index i, Index j, const Own&, Sums& toI, Sums& toJ) const {
        if (!(g.r2 > 0)) return;
        const Tensor term = (v[i] - v[j]) * g.gradW.transpose();
        toI.L -= (m[j] / rho[j]) * term;
        toJ.L -= (m[i] / rho[i]) * term;
    }
    void finish(Index i, const Own&, const Sums& sums) const { out[i] = sums.L; }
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
    viscosity->initialise(store, scene.materials);
    ForcesStage<D> forces({.form = form});
    for (auto* f : {&store.scalar("dedt"), &store.scalar("drhodt"), &store.scalar("vsig")}) std::fill(f->begin(), f->end(), 0);
    std::fill(store.vector("dvdt").begin(), store.vector("dvdt").end(), Dim<D>::Vector::Zero());
    forces.run(context, kernel, store, *viscosity, *continuity, scene.solid.get());
    out.a = store.vector("dvdt");
    out.dedt = store.scalar("dedt");
    out.vsig = store.scalar("vsig");
    out.drhodt = store.scalar("drhodt");
    if (lanes) {
        EXPECT_TRUE(forces.lanesCover(context, kernel, *viscosity, scene.solid.get()));
    }
    if (scene.solid) {
        out.dSdt = store.tensor("dSdt");
        out.epsDot = store.scalar("epsDot");
        out.gradV.resize(store.size());
        if (lanes) {
            out.gradV = context.lanes(store)->velocityGradients();
        } else {
            runPairPass(context.space(store), kernel,
                        VelocityGradientBody<D>{context.velocities(store).data(), context.scalar(store, "m").data(),
                                                context.scalar(store, "rho").data(), out.gradV.data()});
        }
    }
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
    return scale > 0 ? diff / scale : diff;  // 0 for an empty field
}
template <class V>
Real worst(const std::vector<V>& a, const std::vector<V>& b, int c) {
    std::vector<Real> x(a.size()), y(b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        x[i] = a[i](c);
        y[i] = b[i](c);
    }
    return worst(x, y);
}
/// The largest of worst() over the components of a vector or tensor field.
template <class V>
Real worstComponent(const std::vector<V>& a, const std::vector<V>& b) {
    Real w = 0;
    for (int c = 0; c < V::SizeAtCompileTime; ++c) w = std::max(w, worst(a, b, c));
    return w;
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

// the solid forces: within 1e-13 of the scalar pass, relative to each field's largest value
constexpr Real solidLimit = 1e-13;

// steel: strength and artificial stress n = 4; copper: strength, n = 2 and its own alpha, beta;
// gas: no strength (S = R = 0, n = 0), alpha 0.5, beta 1
const char* const mixedMaterials =
    "steel { strength elastic; shearModulus 10; artificialStress { epsilon 0.3; n 4; } viscosity { alpha 1; beta 2; } }"
    "copper { strength elastic; shearModulus 4; artificialStress { epsilon 0.2; n 2; } "
    "viscosity { alpha 1.5; beta 2.5; } }"
    "gas { viscosity { alpha 0.5; beta 1; } }";
const char* const plainSolid = "steel { strength elastic; shearModulus 10; viscosity { alpha 1; beta 2; } }";
const char* const stressedSolid =
    "steel { strength elastic; shearModulus 10; artificialStress { epsilon 0.3; n 4; } "
    "viscosity { alpha 1; beta 2; } }";

template <int D>
void compareSolid(Index side, bool varyingH, const std::string& kernel, PressureForm form, unsigned seed,
                  const std::string& materials, const std::vector<std::string>& sets) {
    LaneScene<D> lanesScene(side, varyingH, seed, materials, sets), scalarScene(side, varyingH, seed, materials, sets);
    bool ran = false;
    const Outputs<D> lanes = run(lanesScene, kernel, true, form, 1, &ran);
    const Outputs<D> scalar = run(scalarScene, kernel, false, form, 1);
    ASSERT_TRUE(ran) << "the lanes did not run";
    ASSERT_EQ(lanesScene.store.scalar("m"), scalarScene.store.scalar("m")) << "the two runs sorted alike";
    if (materials.find("artificialStress") != std::string::npos) {
        Real tension = 0;
        for (const auto& R : scalarScene.store.tensor("artificialStress")) tension = std::max(tension, R.norm());
        ASSERT_GT(tension, 0) << "the scene must have some artificial stress";
    }
    const Real a = worstComponent(lanes.a, scalar.a), dedt = worst(lanes.dedt, scalar.dedt),
               drhodt = worst(lanes.drhodt, scalar.drhodt), vsig = worst(lanes.vsig, scalar.vsig),
               gradV = worstComponent(lanes.gradV, scalar.gradV), dSdt = worstComponent(lanes.dSdt, scalar.dSdt),
               epsDot = worst(lanes.epsDot, scalar.epsDot);
    std::printf("LanePass forces %dD %s %s h, %zu set(s): a %.2g, dedt %.2g, drhodt %.2g, vsig %.2g, gradV %.2g, "
                "dSdt %.2g, epsDot %.2g\n",
                D, kernel.c_str(), varyingH ? "varying" : "uniform", sets.size(), a, dedt, drhodt, vsig, gradV, dSdt,
                epsDot);
    for (Real w : {a, dedt, drhodt, vsig, gradV, dSdt, epsDot}) EXPECT_LT(w, solidLimit);
    EXPECT_GT(a + dedt + gradV, 0) << "bit for bit the scalar results: did the lanes run?";
}

TEST(LanePass, theSolid2DLanesAgreeWithTheScalarPass) {
    compareSolid<2>(50, false, "wendlandC2", {}, 21, plainSolid, {"steel"});
    compareSolid<2>(50, false, "wendlandC2", {}, 22, stressedSolid, {"steel"});
    compareSolid<2>(50, true, "cubicSpline", {.own = 0, .partner = 1, .ownWork = 0.5, .otherWork = 0.5}, 23,
                    stressedSolid, {"steel"});
    compareSolid<2>(50, false, "wendlandC2", {.own = 0, .partner = 1}, 24, mixedMaterials, {"steel", "copper", "gas"});
    compareSolid<2>(50, true, "wendlandC2", {}, 25, mixedMaterials, {"steel", "copper", "gas"});
}

TEST(LanePass, theSolid3DLanesAgreeWithTheScalarPass) {
    compareSolid<3>(14, false, "wendlandC2", {}, 26, plainSolid, {"steel"});
    compareSolid<3>(14, true, "cubicSpline", {.own = 0, .partner = 1, .ownWork = 0.5, .otherWork = 0.5}, 27,
                    stressedSolid, {"steel"});
    compareSolid<3>(14, false, "wendlandC2", {.own = 0, .partner = 1}, 28, mixedMaterials, {"steel", "copper", "gas"});
}

// the gas forces with per-set alpha and beta (two gas sets mixed)
TEST(LanePass, perSetViscosityCoefficientsRunInLanes) {
    const char* const gases = "light { viscosity { alpha 0.5; beta 1; } } heavy { viscosity { alpha 1.5; beta 3; } }";
    compareSolid<2>(50, true, "wendlandC2", {}, 29, gases, {"light", "heavy"});
    compareSolid<3>(14, false, "cubicSpline", {}, 30, gases, {"light", "heavy"});
}

TEST(LanePass, everyCompiledInstructionSetAgreesOnSolids) {
    for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        std::printf("LanePass: target %s\n", LanePass<2>::target().c_str());
        compareSolid<2>(30, true, "wendlandC2", {}, 31, mixedMaterials, {"steel", "copper", "gas"});
        compareSolid<3>(10, false, "cubicSpline", {.own = 0, .partner = 1}, 32, mixedMaterials,
                        {"steel", "copper", "gas"});
    }
    hwy::SetSupportedTargetsForTest(0);
}

TEST(LanePass, theSolidLanesDoNotDependOnTheThreadCount) {
    LaneScene<2> one(60, true, 33, mixedMaterials, {"steel", "copper", "gas"}),
        two(60, true, 33, mixedMaterials, {"steel", "copper", "gas"});
    const Outputs<2> a = run(one, "wendlandC2", true, {}, 1), b = run(two, "wendlandC2", true, {}, 2);
    EXPECT_EQ(a.a, b.a);
    EXPECT_EQ(a.dedt, b.dedt);
    EXPECT_EQ(a.drhodt, b.drhodt);
    EXPECT_EQ(a.vsig, b.vsig);
    EXPECT_EQ(a.dSdt, b.dSdt);
    EXPECT_EQ(a.epsDot, b.epsDot);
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
