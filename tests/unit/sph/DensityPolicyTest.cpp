// SPDX-License-Identifier: GPL-3.0-or-later
// The density policies: each summed policy's pairs-once body gives its defining gather sum
// (DensityPolicy.hpp and each policy's file), computed here by a plain double loop, on two sets
// of different materials and densities with varied h; the registry lists them all, and a wrong
// word is an error naming the valid ones.
#include "sph/DensityPolicy.hpp"

#include "kernels/KernelFunction.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <random>

using namespace era;

namespace {

constexpr int D = 2;
using Vector = Dim<D>::Vector;

/// Two blocks side by side, "light" (rho 1) and "heavy" (rho 8), jittered, h varying by 30 %.
struct TwoMaterials {
    ParticleStore<D> store;
    Kernel<D> kernel{*KernelFunction::New("cubicSpline")};
    TwoMaterials() {
        store.addVectorField("x", Dimensions::length());
        store.addScalarField("m", Dimensions::mass());
        store.addScalarField("rho", Dimensions::density());
        store.addScalarField("h", Dimensions::length());
        const Index side = 40;
        store.addSet("light", "gas", side * side);
        store.addSet("heavy", "metal", side * side);
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<Real> u(-0.5, 0.5);
        const Real dx = 1.0 / side;
        auto& x = store.vector("x");
        auto& m = store.scalar("m");
        auto& rho = store.scalar("rho");
        auto& h = store.scalar("h");
        for (Index k = 0; k < 2 * side * side; ++k) {
            const Index block = k / (side * side), cell = k % (side * side);
            x[k] = Vector((cell % side + 0.5 + 0.2 * u(rng)) * dx + block, (cell / side + 0.5 + 0.2 * u(rng)) * dx);
            rho[k] = block == 0 ? 1 : 8;
            m[k] = rho[k] * dx * dx;
            h[k] = 1.3 * dx * (1 + 0.3 * (u(rng) + 0.5));
        }
    }
    /// sum over the neighbours j of i within i's support of term(j, W(r, h_i)), self excluded.
    Real gather(Index i, const std::function<Real(Index, Real)>& term) const {
        const auto& x = store.vector("x");
        const auto& h = store.scalar("h");
        Real sum = 0;
        for (Index j = 0; j < store.size(); ++j) {
            const Real r = (x[i] - x[j]).norm();
            if (j != i && r < kernel.support() * h[i]) sum += term(j, kernel.W(r, h[i]));
        }
        return sum;
    }
    /// The policy's density of every particle, from the store's present state.
    std::vector<Real> density(const std::string& policy, const std::string& entries = "") {
        const Dictionary dict = Dictionary::readString("density " + policy + ";" + entries, "densityTest");
        auto density = DensityPolicy<D>::New(dict);
        density->registerFields(store);
        PairContext<D> context({}, nullptr, false, kernel.support());
        context.buildNeighbours(store);
        const std::vector<Real> before = store.scalar("rho");
        density->compute(context, kernel, store);
        std::vector<Real> result = store.scalar("rho");
        store.scalar("rho") = before;
        return result;
    }
};

/// The largest relative difference of a policy's densities from the reference.
Real worstError(const std::vector<Real>& got, const std::function<Real(Index)>& reference) {
    Real worst = 0;
    for (Index i = 0; i < static_cast<Index>(got.size()); ++i) {
        const Real want = reference(i);
        worst = std::max(worst, std::abs(got[i] - want) / want);
    }
    return worst;
}

TEST(DensityPolicy, summationIsTheGatherSum) {
    TwoMaterials c;
    const auto& m = c.store.scalar("m");
    const auto& h = c.store.scalar("h");
    const auto got = c.density("summation");
    EXPECT_LT(worstError(got, [&](Index i) { return m[i] * c.kernel.W0(h[i]) + c.gather(i, [&](Index j, Real w) { return m[j] * w; }); }),
              1e-13);
}

TEST(DensityPolicy, ownMassSummationTakesItsOwnMassAcrossSets) {
    TwoMaterials c;
    const auto& m = c.store.scalar("m");
    const auto& h = c.store.scalar("h");
    auto set = [&](Index i) { return c.store.setOf(i); };
    const auto got = c.density("ownMassSummation");
    EXPECT_LT(worstError(got,
                         [&](Index i) {
                             return m[i] * c.kernel.W0(h[i]) +
                                    c.gather(i, [&](Index j, Real w) { return (set(j) == set(i) ? m[j] : m[i]) * w; });
                         }),
              1e-13);
    // at the interface the heavy side keeps its own density; plain summation lowers it (19 %)
    const auto summed = c.density("summation");
    // the heavy particle nearest the middle of the interface x = 1 (away from the free surfaces)
    Index interfaceParticle = c.store.sets()[1].begin;
    const auto& x = c.store.vector("x");
    const Vector middle(1, 0.5);
    for (Index i = c.store.sets()[1].begin; i < c.store.sets()[1].end; ++i)
        if ((x[i] - middle).norm() < (x[interfaceParticle] - middle).norm()) interfaceParticle = i;
    EXPECT_LT(summed[interfaceParticle], 0.85 * 8);
    EXPECT_NEAR(got[interfaceParticle], 8, 0.03 * 8) << "summed " << summed[interfaceParticle];
}

TEST(DensityPolicy, generalisedSolvesEquation2PerPair) {
    TwoMaterials c;
    const auto& m = c.store.scalar("m");
    const auto& h = c.store.scalar("h");
    const auto& rho = c.store.scalar("rho");
    const Real xi = 0.3;
    auto dissimilar = [&](Index i, Index j) { return std::abs(rho[i] / rho[j] - 1) > xi; };
    const auto got = c.density("generalised", "xi 0.3;");
    EXPECT_LT(worstError(got,
                         [&](Index i) {
                             const Real similar = m[i] * c.kernel.W0(h[i]) +
                                                  c.gather(i, [&](Index j, Real w) { return dissimilar(i, j) ? 0 : m[j] * w; });
                             const Real volume =
                                 c.gather(i, [&](Index j, Real w) { return dissimilar(i, j) ? m[j] / rho[j] * w : 0; });
                             return similar / std::max<Real>(0.5, 1 - volume);
                         }),
              1e-13);
}

TEST(DensityPolicy, generalisedSwitchKeepsTheContinuityDensityAtTheInterface) {
    TwoMaterials c;
    const auto& m = c.store.scalar("m");
    const auto& h = c.store.scalar("h");
    const auto& rho = c.store.scalar("rho");
    auto interface = [&](Index i) { return c.gather(i, [&](Index j, Real) { return std::abs(rho[i] / rho[j] - 1) > 0.2 ? 1 : 0; }) > 0; };
    const auto got = c.density("generalisedSwitch");
    const auto& switched = c.store.scalar("densitySwitch");
    Index kept = 0;
    for (Index i = 0; i < c.store.size(); ++i) {
        const bool atInterface = interface(i);
        kept += atInterface;
        ASSERT_EQ(switched[i], atInterface ? 1 : 0) << "particle " << i;
        const Real want = atInterface ? rho[i] : m[i] * c.kernel.W0(h[i]) + c.gather(i, [&](Index j, Real w) { return m[j] * w; });
        ASSERT_NEAR(got[i], want, 1e-13 * want) << "particle " << i;
    }
    EXPECT_GT(kept, 40) << "the interface must have particles of both sides";
}

TEST(DensityPolicy, hybridSummationBlendsByTheShepardSum) {
    TwoMaterials c;
    const auto& m = c.store.scalar("m");
    const auto& h = c.store.scalar("h");
    const auto& rho = c.store.scalar("rho");
    const auto got = c.density("hybridSummation");
    EXPECT_LT(worstError(got,
                         [&](Index i) {
                             const Real w0 = c.kernel.W0(h[i]);
                             const Real shepard = m[i] / rho[i] * w0 + c.gather(i, [&](Index j, Real w) { return m[j] / rho[j] * w; });
                             const Real share = std::clamp<Real>((shepard - 0.95) / 0.05 + 1, 0, 1);
                             const Real summed = m[i] * w0 + c.gather(i, [&](Index j, Real w) { return m[j] * w; });
                             return share * summed + (1 - share) * rho[i];
                         }),
              1e-13);
}

TEST(DensityPolicy, theRegistryListsEveryPolicyAndRefusesAnUnknownOne) {
    const auto words = DensityPolicy<D>::Registry::words();
    for (const char* w : {"continuity", "generalised", "generalisedSwitch", "hybridSummation", "ownMassSummation", "summation"})
        EXPECT_NE(std::find(words.begin(), words.end(), w), words.end()) << w;
    try {
        DensityPolicy<D>::New(Dictionary::readString("density sumation;", "densityTest"));
        FAIL() << "an unknown policy must be an error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("did you mean 'summation'"), std::string::npos) << what;
        EXPECT_NE(what.find("hybridSummation"), std::string::npos) << what;
    }
    EXPECT_THROW(DensityPolicy<D>::New(Dictionary::readString("density generalised; xi -1;", "densityTest")), Error);
    EXPECT_THROW(DensityPolicy<D>::New(Dictionary::readString("density hybridSummation; shepardLimit 1.5;", "densityTest")),
                 Error);
}

}  // namespace
