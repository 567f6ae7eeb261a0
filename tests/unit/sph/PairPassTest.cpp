// SPDX-License-Identifier: GPL-3.0-or-later
// The pair pass: every pair within the support reaches the bodies once for each side, the
// engine's mirror gives j exactly the share the body wrote for it, fused bodies see one
// geometry, ghosts are one-sided, and the sums do not depend on the thread count. The reference
// is the plain double loop over all particles.
#include "sph/PairPass.hpp"

#include "kernels/KernelFunction.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>

using namespace era;

namespace {

template <int D>
struct Scene {
    using Vector = typename Dim<D>::Vector;
    std::vector<Vector> x;
    std::vector<Real> h, m;
    Index nOwned;
};

/// n particles uniform in the unit box, h varying by a factor 3, the last nGhosts without lists.
template <int D>
Scene<D> randomScene(Index n, Index nGhosts, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<Real> u(0, 1);
    Scene<D> s;
    s.x.resize(n);
    s.h.resize(n);
    s.m.resize(n);
    const Real spacing = std::pow(1.0 / n, 1.0 / D);
    for (Index i = 0; i < n; ++i) {
        for (int d = 0; d < D; ++d) s.x[i][d] = u(rng);
        s.h[i] = spacing * (1 + 2 * u(rng));
        s.m[i] = 1 + u(rng);
    }
    s.nOwned = n - nGhosts;
    return s;
}

/// A body with a symmetric share (m_j W(h_i) on i, m_i W(h_j) on j), an antisymmetric vector
/// share (the pair's force, equal and opposite), a max and a count.
template <int D>
struct TestBody {
    using Vector = typename Dim<D>::Vector;
    const Scene<D>& s;
    std::vector<Real>& density;
    std::vector<Vector>& force;
    std::vector<Real>& nearest;
    std::vector<Index>& count;
    struct Sums {
        Real density = 0, nearest = 0, forceScale = 0;  // the sum of the force terms' magnitudes
        Vector force = Vector::Zero();
        Index count = 0;
    };
    struct Own {
        Real m;
    };
    static void merge(Sums& into, const Sums& from) {
        into.density += from.density;
        into.force += from.force;
        into.nearest = std::max(into.nearest, from.nearest);
        into.count += from.count;
    }
    Own own(Index i) const { return {s.m[i]}; }
    void pair(const PairGeometry<D>& g, Index, Index j, const Own& self, Sums& toI, Sums& toJ) const {
        toI.density += s.m[j] * g.Wi;
        toJ.density += self.m * g.Wj;
        const Vector f = (self.m * s.m[j]) * g.gradW;
        toI.force -= f;
        toJ.force += f;
        toI.nearest = std::max(toI.nearest, 1 / (1 + g.r));
        toJ.nearest = std::max(toJ.nearest, 1 / (1 + g.r));
        ++toI.count;
        ++toJ.count;
    }
    void finish(Index i, const Own&, const Sums& sums) const {
        density[i] = sums.density;
        force[i] = sums.force;
        nearest[i] = sums.nearest;
        count[i] = sums.count;
    }
};

template <int D>
struct Results {
    std::vector<Real> density, nearest;
    std::vector<typename Dim<D>::Vector> force;
    std::vector<Index> count;
};

template <int D>
Results<D> runPass(const Scene<D>& s, const Kernel<D>& kernel, Real skin, int threads) {
    NeighbourList<D> list({.skinFraction = skin});
    list.build(s.x, s.h, kernel.support(), s.nOwned);
    Results<D> r;
    r.density.assign(s.nOwned, -1);
    r.nearest.assign(s.nOwned, -1);
    r.force.assign(s.nOwned, Dim<D>::Vector::Constant(-1));
    r.count.assign(s.nOwned, -1);
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    runPairPass(PairSpace<D>{list, s.x.data(), s.h.data(), s.nOwned}, kernel,
                TestBody<D>{s, r.density, r.force, r.nearest, r.count});
    omp_set_num_threads(before);
    return r;
}

template <class T>
class PairPassTest : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 1>, std::integral_constant<int, 2>,
                              std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(PairPassTest, Dims);

TYPED_TEST(PairPassTest, everyPairReachesBothSidesOnceAsTheDoubleLoopSumsIt) {
    constexpr int D = TypeParam::value;
    using Vector = typename Dim<D>::Vector;
    const Index n = D == 3 ? 6000 : 9000, ghosts = 300;
    const Scene<D> s = randomScene<D>(n, ghosts, 11 + D);
    const Kernel<D> kernel(*KernelFunction::New("wendlandC2"));
    const Results<D> r = runPass(s, kernel, 0.1, 1);
    ASSERT_GT(s.nOwned, 2 * pairBlockSize<D>(s.nOwned)) << "the test needs pairs across blocks";
    const Real support = kernel.support();
    Real worstDensity = 0, worstForce = 0, worstNearest = 0;
    for (Index i = 0; i < s.nOwned; ++i) {
        Real density = 0, nearest = 0, forceScale = 0;  // the sum of the force terms' magnitudes
        Vector force = Vector::Zero();
        Index count = 0;
        for (Index j = 0; j < n; ++j) {
            if (j == i) continue;
            const Vector xij = s.x[i] - s.x[j];
            const Real r = xij.norm();
            if (r >= support * std::max(s.h[i], s.h[j])) continue;
            density += s.m[j] * kernel.W(r, s.h[i]);
            const Vector term = s.m[i] * s.m[j] * (kernel.meanDWdr(r, s.h[i], s.h[j]) / r) * xij;
            force -= term;
            forceScale += term.norm();
            nearest = std::max(nearest, 1 / (1 + r));
            ++count;
        }
        ASSERT_EQ(r.count[i], count) << "particle " << i;
        worstDensity = std::max(worstDensity, std::abs(r.density[i] - density) / density);
        worstForce = std::max(worstForce, (r.force[i] - force).norm() / forceScale);  // the sum cancels
        worstNearest = std::max(worstNearest, std::abs(r.nearest[i] - nearest));
    }
    EXPECT_LT(worstDensity, 1e-13);
    EXPECT_LT(worstForce, 1e-14);
    EXPECT_EQ(worstNearest, 0);
}

TYPED_TEST(PairPassTest, theSumsDoNotDependOnTheThreadCount) {
    constexpr int D = TypeParam::value;
    const Scene<D> s = randomScene<D>(D == 3 ? 6000 : 9000, 0, 23 + D);
    const Kernel<D> kernel(*KernelFunction::New("cubicSpline"));
    const Results<D> one = runPass(s, kernel, 0.2, 1), two = runPass(s, kernel, 0.2, 2);
    EXPECT_EQ(one.density, two.density);
    EXPECT_EQ(one.force, two.force);
    EXPECT_EQ(one.count, two.count);
}

TYPED_TEST(PairPassTest, theSkinChangesNoSum) {
    constexpr int D = TypeParam::value;
    const Scene<D> s = randomScene<D>(3000, 0, 31 + D);
    const Kernel<D> kernel(*KernelFunction::New("quinticSpline"));
    const Results<D> tight = runPass(s, kernel, 0, 1), loose = runPass(s, kernel, 0.3, 1);
    EXPECT_EQ(tight.count, loose.count);
    for (Index i = 0; i < s.nOwned; ++i) {
        ASSERT_NEAR(tight.density[i], loose.density[i], 1e-13 * tight.density[i]) << "particle " << i;
        ASSERT_LT((tight.force[i] - loose.force[i]).norm(), 1e-12 * (1 + tight.force[i].norm())) << "particle " << i;
    }
}

}  // namespace
