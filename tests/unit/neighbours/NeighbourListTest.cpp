// SPDX-License-Identifier: GPL-3.0-or-later
// NeighbourList against the O(N^2) reference, for D = 1, 2, 3.
#include "NeighbourTestPoints.hpp"
#include "core/Error.hpp"
#include "neighbours/CellGrid.hpp"
#include "neighbours/NeighbourList.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <string>

using namespace era;
using namespace eraTest;

namespace {

template <class T>
class NeighbourListTest : public ::testing::Test {
public:
    static constexpr int D = DimOf<T>::value;
    using Vector = typename Dim<D>::Vector;
    static constexpr Real support = 2;  // e.g. the cubic spline

    /// Every owned list equals the brute force (same criterion, same skin), strictly increasing.
    /// Returns the mean list length so that callers can check the test was not trivial.
    static double expectMatchesBruteForce(const NeighbourList<D>& list, const Points<D>& x,
                                          const std::vector<Real>& h, Index nOwned) {
        EXPECT_EQ(list.nOwned(), nOwned);
        EXPECT_EQ(list.offsets().size(), static_cast<std::size_t>(nOwned) + 1);
        EXPECT_EQ(list.offsets().front(), 0);
        EXPECT_EQ(static_cast<std::size_t>(list.offsets().back()), list.neighbours().size());
        const auto reference = bruteForceNeighbours<D>(x, h, support, list.settings().skinFraction, nOwned);
        int failures = 0;
        std::size_t total = 0;
        for (Index i = 0; i < nOwned && failures < 5; ++i) {
            const auto got = listOf(list, i);
            total += reference[i].size();
            EXPECT_TRUE(std::adjacent_find(got.begin(), got.end(), std::greater_equal<Index>()) == got.end())
                << "list of particle " << i << " is not strictly increasing";
            if (got != reference[i]) {
                ++failures;
                ADD_FAILURE() << "particle " << i << ": " << got.size() << " neighbours listed, " << reference[i].size()
                              << " by brute force";
            }
        }
        if (failures == 0) {
            EXPECT_NEAR(list.meanNeighbours(), static_cast<double>(total) / nOwned, 1e-12);
        }
        return nOwned > 0 ? static_cast<double>(total) / nOwned : 0.0;
    }

    /// Constant h giving ~`neighbours` neighbours (cut-off including the skin) at density n/volume.
    static Real hFor(Real neighbours, Real density, Real skinFraction = 0.1) {
        return cutoffFor<D>(neighbours, density) / (support * (1 + skinFraction));
    }
};

/// Distance tests per listed pair the search may take (measured at most 1.98, 4.53, 12.1 in 1D,
/// 2D, 3D: theListHoldsTheSupportAndItsSkinWhateverTheSpreadOfH).
constexpr double maxTestsPerPair[3] = {2.2, 5, 13};

/// The former search, for comparison: one grid of the largest cut-off, the skin of the largest h
/// for every pair. Its listed pairs and distance tests over the owned particles.
template <int D>
std::pair<double, double> formerSearch(const Points<D>& x, const std::vector<Real>& h, Real support, Real skinFraction,
                                       Index nOwned) {
    const Real hMax = *std::max_element(h.begin(), h.end()), skin = skinFraction * support * hMax;
    CellGrid<D> grid;
    grid.build(x, support * hMax + skin);
    double listed = 0, tests = 0;
    for (Index i = 0; i < nOwned; ++i)
        grid.forEachAdjacentRange(grid.cellOf(x[i]), [&](Index b, Index e) {
            for (Index k = b; k < e; ++k) {
                const Index j = grid.order()[k];
                const Real rc = support * std::max(h[i], h[j]) + skin;
                tests += 1;
                listed += j != i && (x[j] - x[i]).squaredNorm() < rc * rc;
            }
        });
    return {listed, tests};
}

using Dims = ::testing::Types<std::integral_constant<int, 1>, std::integral_constant<int, 2>,
                              std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(NeighbourListTest, Dims);

TYPED_TEST(NeighbourListTest, randomParticlesMatchBruteForceOnDenseAndHashedGrids) {
    constexpr int D = TestFixture::D;
    std::mt19937_64 rng(11 + D);
    const Index n = 1500;
    const auto x = uniformPoints<D>(n, rng);
    const std::vector<Real> h(n, TestFixture::hFor(20, n));

    NeighbourList<D> dense;
    dense.build(x, h, TestFixture::support, n);
    EXPECT_FALSE(dense.hashedGrid());
    EXPECT_DOUBLE_EQ(dense.reachFactor(), 1.1 * TestFixture::support);
    EXPECT_EQ(dense.levels(), 1) << "one h: one grid level";
    EXPECT_GE(dense.cellSize(), dense.reachFactor() * h[0]);
    EXPECT_LT(dense.cellSize(), dense.reachFactor() * h[0] * (1 + 1e-9));
    const double mean = TestFixture::expectMatchesBruteForce(dense, x, h, n);
    EXPECT_GT(mean, 14);  // ~20 away from the walls
    EXPECT_LT(mean, 21);
    EXPECT_GE(dense.bytes(), dense.neighbours().size() * sizeof(NeighbourIndex) + n * (sizeof(typename TestFixture::Vector)));

    NeighbourList<D> hashed({.skinFraction = 0.1, .maxCellsPerParticle = 0});  // force the hash table
    hashed.build(x, h, TestFixture::support, n);
    EXPECT_TRUE(hashed.hashedGrid());
    EXPECT_EQ(hashed.offsets(), dense.offsets());
    EXPECT_EQ(hashed.neighbours(), dense.neighbours());

    // Scratch kept between builds is counted, can be released, and changes nothing.
    const std::size_t held = dense.bytes();
    EXPECT_GE(dense.scratchBytes(), dense.neighbours().size() * sizeof(std::uint32_t));
    dense.releaseScratch();
    EXPECT_EQ(dense.scratchBytes(), 0u);
    EXPECT_LT(dense.bytes(), held);
    dense.build(x, h, TestFixture::support, n);
    EXPECT_EQ(dense.neighbours(), hashed.neighbours());
    EXPECT_EQ(dense.builds(), 2u);
}

TYPED_TEST(NeighbourListTest, stronglyClusteredParticlesWithFarOutliersMatchBruteForce) {
    constexpr int D = TestFixture::D;
    std::mt19937_64 rng(21 + D);
    const Index n = 2000, nCluster = 1800, nOutliers = 4;
    // 90% of the particles in 1% of the unit box, the rest spread over it, a few very far away.
    const Real side = std::pow(0.01, 1.0 / D);
    auto x = uniformPoints<D>(n, rng);
    const auto cluster = uniformPoints<D>(nCluster, rng, side, 0.3);
    std::copy(cluster.begin(), cluster.end(), x.begin() + 100);
    for (Index k = 0; k < nOutliers; ++k) x[n - 1 - 37 * k] = TestFixture::Vector::Constant(1e4 * (k % 2 ? -1 : 1) + k);
    x[n - 1].setConstant(1e4);  // two outliers close together: they must find each other
    x[n - 38].setConstant(1e4 + 1e-6);
    const std::vector<Real> h(n, TestFixture::hFor(20, nCluster / 0.01));

    NeighbourList<D> list;
    list.build(x, h, TestFixture::support, n);
    EXPECT_TRUE(list.hashedGrid()) << "the far outliers should make the dense grid too large";
    const double mean = TestFixture::expectMatchesBruteForce(list, x, h, n);
    EXPECT_GT(mean, 10);
    EXPECT_EQ(listOf(list, n - 1), std::vector<Index>{n - 38});

    // Without the outliers, on a dense grid (limit lifted) and on the hashed one.
    auto inside = x;
    for (auto& p : inside)
        if (p.norm() > 10) p.setConstant(0.5);
    NeighbourList<D> dense({.skinFraction = 0.1, .maxCellsPerParticle = 1e9});
    dense.build(inside, h, TestFixture::support, n);
    EXPECT_FALSE(dense.hashedGrid());
    TestFixture::expectMatchesBruteForce(dense, inside, h, n);
}

TYPED_TEST(NeighbourListTest, variableSmoothingLengthOverAFactorOfTenMatchesBruteForce) {
    constexpr int D = TestFixture::D;
    std::mt19937_64 rng(31 + D);
    const Index n = 2000;
    const auto x = uniformPoints<D>(n, rng);
    // Log-uniform h in [hMax/10, hMax], the largest cut-off an eighth of the box.
    const Real hMax = 0.125 / (TestFixture::support * 1.1);
    std::uniform_real_distribution<Real> u(0, 1);
    std::vector<Real> h(n);
    for (auto& hi : h) hi = hMax * std::pow(10.0, -u(rng));
    h[5] = hMax;

    NeighbourList<D> list;
    list.build(x, h, TestFixture::support, n);
    EXPECT_EQ(list.levels(), 4) << "h over a factor 10: levels 0 to 3";
    EXPECT_GE(list.cellSize(), list.reachFactor() * hMax);
    const double mean = TestFixture::expectMatchesBruteForce(list, x, h, n);
    EXPECT_GT(mean, 3);
    // The pair criterion uses max(h_i, h_j): a small-h particle lists a large-h one that reaches it.
    const auto& l5 = listOf(list, 5);
    for (Index j : l5) {
        const auto lj = listOf(list, j);
        EXPECT_TRUE(std::binary_search(lj.begin(), lj.end(), Index(5))) << "pair (5, " << j << ") not symmetric";
    }
}

TYPED_TEST(NeighbourListTest, listsAndSupportCountsMatchBruteForceInEveryParticleOrder) {
    // The search sorts each cell's candidates by index: nothing to do in an order that follows
    // the cells, a bitmap where the candidates span few indices (a lattice row by row, or
    // spatially sorted particles), a merge of the cells' runs in random order. Each must give
    // the brute force's lists, with h over a factor 8 (several grid levels) and with one h;
    // the pairs within the support (skin 0) are counted by the search for the neighbour watch.
    constexpr int D = TestFixture::D;
    const int side = D == 1 ? 3000 : (D == 2 ? 60 : 15);
    const Index n = static_cast<Index>(std::pow(side, D));
    std::mt19937_64 rng(71 + D);
    std::uniform_real_distribution<Real> jitter(-0.2, 0.2), u(0, 1);
    Points<D> lattice(n);  // row by row, direction 0 fastest
    for (Index c = 0; c < n; ++c)
        for (int d = 0, code = static_cast<int>(c); d < D; ++d, code /= side) lattice[c][d] = code % side + jitter(rng);
    std::vector<Real> varied(n);
    for (auto& hi : varied) hi = 1.3 * std::pow(8.0, u(rng) - 0.5);
    const auto sortedOrder = NeighbourList<D>::spatialOrder(lattice, {{0, n}}, 2.6);
    std::vector<Index> randomOrder(n);
    std::iota(randomOrder.begin(), randomOrder.end(), Index(0));
    std::shuffle(randomOrder.begin(), randomOrder.end(), rng);
    std::vector<Index> identity(n);
    std::iota(identity.begin(), identity.end(), Index(0));
    std::shuffle(randomOrder.begin(), randomOrder.end(), rng);
    for (const bool oneH : {true, false}) {
        for (const std::vector<Index>* order : std::vector<const std::vector<Index>*>{&identity, &sortedOrder, &randomOrder}) {
            Points<D> x(n);
            std::vector<Real> h(n);
            for (Index k = 0; k < n; ++k) {
                const Index from = (*order)[k];
                x[k] = lattice[from];
                h[k] = oneH ? 1.3 : varied[from];
            }
            const Index nOwned = n - n / 10;  // the rest as ghosts
            NeighbourList<D> list({.skinFraction = 0.2});
            list.build(x, h, TestFixture::support, nOwned);
            EXPECT_GT(TestFixture::expectMatchesBruteForce(list, x, h, nOwned), 2);
            const auto within = bruteForceNeighbours<D>(x, h, TestFixture::support, 0, nOwned);
            ASSERT_EQ(list.supportCounts().size(), static_cast<std::size_t>(nOwned));
            for (Index i = 0; i < nOwned; ++i)
                ASSERT_EQ(list.supportCounts()[i], static_cast<Index>(within[i].size())) << "particle " << i;
        }
    }
}

TYPED_TEST(NeighbourListTest, randomOrderOfManyParticlesListsThePairsOfTheLatticeOrder) {
    // Random order over some 40000 particles: a cell's candidates span too many indices for the
    // bitmap and are merged; the lattice order row by row takes the bitmap. The same pairs.
    constexpr int D = TestFixture::D;
    const int side = D == 1 ? 40000 : (D == 2 ? 200 : 34);
    const Index n = static_cast<Index>(std::pow(side, D));
    std::mt19937_64 rng(81 + D);
    std::uniform_real_distribution<Real> jitter(-0.2, 0.2), u(0, 1);
    Points<D> lattice(n), shuffled(n);
    for (Index c = 0; c < n; ++c)
        for (int d = 0, code = static_cast<int>(c); d < D; ++d, code /= side) lattice[c][d] = code % side + jitter(rng);
    std::vector<Real> h(n), hShuffled(n);
    for (auto& hi : h) hi = 1.3 * std::pow(4.0, u(rng) - 0.5);
    std::vector<Index> order(n);
    std::iota(order.begin(), order.end(), Index(0));
    std::shuffle(order.begin(), order.end(), rng);
    for (Index k = 0; k < n; ++k) {
        shuffled[k] = lattice[order[k]];
        hShuffled[k] = h[order[k]];
    }
    NeighbourList<D> inLattice({.skinFraction = 0.2}), inRandom({.skinFraction = 0.2});
    inLattice.build(lattice, h, TestFixture::support, n);
    inRandom.build(shuffled, hShuffled, TestFixture::support, n);
    EXPECT_GT(inLattice.meanNeighbours(), 2);
    for (Index k = 0; k < n; ++k) {
        auto got = listOf(inRandom, k);
        EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
        for (auto& j : got) j = order[j];
        std::sort(got.begin(), got.end());
        ASSERT_EQ(got, listOf(inLattice, order[k])) << "particle " << order[k];
        ASSERT_EQ(inRandom.supportCounts()[k], inLattice.supportCounts()[order[k]]);
    }
}

TYPED_TEST(NeighbourListTest, particlesExactlyOnCellFacesAndAtTheCutOff) {
    constexpr int D = TestFixture::D;
    using Vector = typename TestFixture::Vector;
    // (a) Lattice of spacing 0.5 with cut-off exactly 1 (support 2, h 0.5, no skin): the second
    // lattice neighbour at exactly the cut-off is excluded (strict <), all closer ones listed.
    {
        const int side = D == 1 ? 200 : (D == 2 ? 40 : 12);
        Points<D> x;
        std::array<int, 3> k{0, 0, 0};
        const Index n = static_cast<Index>(std::pow(side, D));
        for (Index c = 0; c < n; ++c) {
            Index code = c;
            Vector p;
            for (int d = 0; d < D; ++d) {
                k[d] = static_cast<int>(code % side);
                code /= side;
                p[d] = 0.5 * k[d];
            }
            x.push_back(p);
        }
        const std::vector<Real> h(n, 0.5);
        NeighbourList<D> list({.skinFraction = 0});
        list.build(x, h, TestFixture::support, n);
        TestFixture::expectMatchesBruteForce(list, x, h, n);
        // An interior particle: 3^D - 1 neighbours (the ones at distance 1 = 2 spacings are out).
        Index interior = 0, stride = 1;
        for (int d = 0; d < D; ++d, stride *= side) interior += (side / 2) * stride;
        EXPECT_EQ(listOf(list, interior).size(), static_cast<std::size_t>(std::pow(3, D) - 1));
    }
    // (b) Random particles, half of them moved exactly onto cell faces (lo + k * cellSize) with a
    // partner just inside the cut-off across the face: binning round-off must not lose a pair.
    {
        std::mt19937_64 rng(41 + D);
        const Index n = 1200;
        auto x = uniformPoints<D>(n, rng);
        x[0].setZero();  // keep the bounding box, hence the grid, fixed
        x[1].setOnes();
        const std::vector<Real> h(n, TestFixture::hFor(15, n));
        NeighbourList<D> list;
        list.build(x, h, TestFixture::support, n);
        const Real cs = list.cellSize();
        const Real rc = list.reachFactor() * h[0];
        const auto nCells = static_cast<int>(std::floor(1 / cs));
        std::uniform_int_distribution<int> cell(2, nCells - 1);
        std::vector<std::pair<Index, Index>> faceCrossing;
        for (Index i = 2; i + 1 < n / 2; i += 2) {
            for (int d = 0; d < D; ++d) x[i][d] = cell(rng) * cs;
            // Partner across the face, the closest representable position inside the cut-off.
            const int d = static_cast<int>((i / 2) % D);
            const Real xi = x[i][d];
            Real p = xi - rc;
            const Real ulp = std::numeric_limits<Real>::epsilon() * xi;
            while (!((xi - p) * (xi - p) < rc * rc)) p += ulp;
            x[i + 1] = x[i];
            x[i + 1][d] = p;
            faceCrossing.emplace_back(i, i + 1);
        }
        list.build(x, h, TestFixture::support, n);
        EXPECT_EQ(list.cellSize(), cs);
        TestFixture::expectMatchesBruteForce(list, x, h, n);
        for (auto [i, j] : faceCrossing) {
            const auto li = listOf(list, i);
            EXPECT_TRUE(std::binary_search(li.begin(), li.end(), j))
                << "pair across a cell face lost: " << i << " " << j;
        }
    }
}

TYPED_TEST(NeighbourListTest, singleParticleCoincidentParticlesAndEmptyInput) {
    constexpr int D = TestFixture::D;
    using Vector = typename TestFixture::Vector;
    NeighbourList<D> list;
    list.build({Vector::Constant(0.3)}, {0.1}, TestFixture::support, 1);
    EXPECT_EQ(list.offsets(), (std::vector<Index>{0, 0}));
    EXPECT_TRUE(list.neighbours().empty());
    EXPECT_EQ(list.meanNeighbours(), 0.0);

    // Two particles at the same point list each other (r = 0 < cut-off); a third far away does not.
    list.build({Vector::Constant(0.3), Vector::Constant(0.3), Vector::Constant(5)}, {0.1, 0.1, 0.1},
               TestFixture::support, 3);
    EXPECT_EQ(list.offsets(), (std::vector<Index>{0, 1, 2, 2}));
    EXPECT_EQ(list.neighbours(), (std::vector<NeighbourIndex>{1, 0}));

    list.build({}, {}, TestFixture::support, 0);
    EXPECT_EQ(list.offsets(), std::vector<Index>{0});
    EXPECT_EQ(list.builds(), 3u);
    EXPECT_FALSE(list.needsRebuild({}, {}));
}

TYPED_TEST(NeighbourListTest, ghostsGetNoListButAppearAsNeighbours) {
    constexpr int D = TestFixture::D;
    std::mt19937_64 rng(51 + D);
    const Index n = 1500, nOwned = 1000;
    const auto x = uniformPoints<D>(n, rng);
    const std::vector<Real> h(n, TestFixture::hFor(20, n));
    NeighbourList<D> list;
    list.build(x, h, TestFixture::support, nOwned);
    EXPECT_EQ(list.nParticles(), n);
    TestFixture::expectMatchesBruteForce(list, x, h, nOwned);
    const auto ghostsListed = std::count_if(list.neighbours().begin(), list.neighbours().end(),
                                            [&](Index j) { return j >= nOwned; });
    // About a third of every list are ghosts (a third of the particles are ghosts).
    EXPECT_GT(ghostsListed, static_cast<long>(0.25 * list.neighbours().size()));
    EXPECT_LT(ghostsListed, static_cast<long>(0.42 * list.neighbours().size()));
}

TYPED_TEST(NeighbourListTest, needsRebuildAtHalfTheSkinAndWhenHGrows) {
    constexpr int D = TestFixture::D;
    using Vector = typename TestFixture::Vector;
    std::mt19937_64 rng(61 + D);
    const Index n = 800;
    const auto x0 = uniformPoints<D>(n, rng);
    const std::vector<Real> h0(n, TestFixture::hFor(20, n));
    NeighbourList<D> list;
    EXPECT_TRUE(list.needsRebuild(x0, h0)) << "true before any build";
    list.build(x0, h0, TestFixture::support, n);
    EXPECT_FALSE(list.needsRebuild(x0, h0));
    const Real skin = list.settings().skinFraction * TestFixture::support * h0[0];  // every particle's (one h)
    ASSERT_GT(skin, 0);

    Vector dir = Vector::Ones().normalized();
    auto x = x0;
    x[7] = x0[7] + 0.5 * skin * (1 + 1e-6) * dir;
    EXPECT_TRUE(list.needsRebuild(x, h0));
    x[7] = x0[7] + 0.5 * skin * (1 - 1e-6) * dir;
    EXPECT_FALSE(list.needsRebuild(x, h0));

    // Every particle moved by just under skin/2 in a random direction: the old lists still hold
    // every pair that interacts now (brute force at the new positions, no skin).
    std::normal_distribution<Real> g(0, 1);
    for (Index i = 0; i < n; ++i) {
        Vector r;
        for (int d = 0; d < D; ++d) r[d] = g(rng);
        x[i] = x0[i] + 0.5 * skin * (1 - 1e-9) * r.normalized();
    }
    EXPECT_FALSE(list.needsRebuild(x, h0));
    const auto now = bruteForceNeighbours<D>(x, h0, TestFixture::support, 0, n);
    std::size_t covered = 0, needed = 0;
    for (Index i = 0; i < n; ++i) {
        const auto old = listOf(list, i);
        needed += now[i].size();
        covered += static_cast<std::size_t>(std::count_if(now[i].begin(), now[i].end(), [&](Index j) {
            return std::binary_search(old.begin(), old.end(), j);
        }));
    }
    EXPECT_GT(needed, 5u * n);
    EXPECT_EQ(covered, needed);

    // h growth: 2 support dh against the particle's skin.
    auto h = h0;
    h[3] = h0[3] + skin * (1 + 1e-6) / (2 * TestFixture::support);
    EXPECT_TRUE(list.needsRebuild(x0, h));
    h[3] = h0[3] + skin * (1 - 1e-6) / (2 * TestFixture::support);
    EXPECT_FALSE(list.needsRebuild(x0, h));
    h[3] = 0.5 * h0[3];  // shrinking never invalidates the list
    EXPECT_FALSE(list.needsRebuild(x0, h));
    // Displacement and growth of one particle add up; those of two particles do not.
    h[3] = h0[3] + 0.3 * skin / TestFixture::support;  // 2 s dh = 0.6 skin
    x = x0;
    x[3] = x0[3] + 0.15 * skin * dir;  // 2 (0.15 + 0.3) skin = 0.9 skin
    EXPECT_FALSE(list.needsRebuild(x, h));
    x[3] = x0[3] + 0.25 * skin * dir;  // 1.1 skin
    EXPECT_TRUE(list.needsRebuild(x, h));
    x[3] = x0[3];
    x[9] = x0[9] + 0.45 * skin * dir;
    EXPECT_FALSE(list.needsRebuild(x, h));

    // Particle count changed; a non-finite position.
    auto fewer = x0;
    fewer.pop_back();
    EXPECT_TRUE(list.needsRebuild(fewer, std::vector<Real>(n - 1, h0[0])));
    x = x0;
    x[2][0] = std::nan("");
    EXPECT_TRUE(list.needsRebuild(x, h0));
}

// Smoothing lengths over a factor F = 8 (the Sod tube's) or 100 (a free end expanding into
// vacuum): either as an adaptive h makes them, a dense cluster of small h (h / F, about 20
// neighbours) in a sparse cloud of large h (about 20 neighbours) that leaves the cluster's cube
// free, or log-uniform over F on uniform particles (the largest cut-off a quarter of the box at
// 3000 particles, and as many neighbours at other counts). The
// cluster straddles the owned particles and the ghosts (the last third).
template <int D>
struct VariedH {
    Points<D> x;
    std::vector<Real> h;
};
template <int D>
VariedH<D> variedH(Real factor, bool logUniform, std::mt19937_64& rng, Index n = 3000) {
    VariedH<D> c;
    const Real support = 2, reach = 1.1 * support;
    if (logUniform) {
        const Real hLarge = 0.25 * std::pow(3000.0 / n, 1.0 / D) / reach;  // the same counts at any n
        c.x = uniformPoints<D>(n, rng);
        std::uniform_real_distribution<Real> u(0, 1);
        for (Index i = 0; i < n; ++i) c.h.push_back(hLarge * std::pow(factor, -u(rng)));
        c.h[11] = hLarge;
        c.h[12] = hLarge / factor;
        return c;
    }
    const Index nCluster = n / 5, nCloud = n - nCluster;
    const Real hCloud = cutoffFor<D>(20, nCloud) / reach, hCluster = hCloud / factor;
    const Real side = std::pow(nCluster * ballVolume<D>(reach * hCluster) / 20, 1.0 / D), lo = 0.4;
    while (static_cast<Index>(c.x.size()) < nCloud) {
        const auto p = uniformPoints<D>(1, rng)[0];
        if ((p.array() < lo || p.array() > lo + side).any()) c.x.push_back(p);
    }
    c.h.assign(nCloud, hCloud);
    const auto cluster = uniformPoints<D>(nCluster, rng, side, lo);
    const Index at = 2 * n / 3 - nCluster / 2;
    c.x.insert(c.x.begin() + at, cluster.begin(), cluster.end());
    c.h.insert(c.h.begin() + at, nCluster, hCluster);
    return c;
}

TYPED_TEST(NeighbourListTest, smoothingLengthsOverFactorsOf8And100MatchBruteForceOnTheirGridLevels) {
    constexpr int D = TestFixture::D;
    std::mt19937_64 rng(91 + D);
    struct Case {
        Real factor;
        bool logUniform;
        int levels;  ///< occupied grid levels: a level holds the reaches within a factor 2 of its cell (with
                     ///< the rounding margin, the reach of hMax / 8 just misses level 3: on level 2)
    };
    for (const Case& k : {Case{8, false, 2}, Case{100, false, 2}, Case{8, true, 3}, Case{100, true, 7}}) {
        SCOPED_TRACE(testing::Message() << "factor " << k.factor << (k.logUniform ? ", log-uniform" : ", cluster"));
        const auto c = variedH<D>(k.factor, k.logUniform, rng);
        const Index n = static_cast<Index>(c.x.size()), nOwned = 2 * n / 3;
        for (const Real maxCells : {8.0, 0.0}) {  // dense grids where they fit, and every level hashed
            NeighbourList<D> list({.skinFraction = 0.1, .maxCellsPerParticle = maxCells});
            list.build(c.x, c.h, TestFixture::support, nOwned);
            if (maxCells == 0) {
                EXPECT_TRUE(list.hashedGrid());
            }
            EXPECT_EQ(list.levels(), k.levels);
            const double mean = TestFixture::expectMatchesBruteForce(list, c.x, c.h, nOwned);
            EXPECT_GT(mean, 3);
        }
    }
}

// The per-pair skin: the list holds about (1 + f)^D times the pairs within the support (measured
// at most 1.109, 1.223, 1.359 in 1D, 2D, 3D), however the h of the scene vary; and the search on
// its grid levels tests a bounded number of candidates per listed pair. With one grid of the
// largest cut-off and the skin of the largest h for every pair (the former search) the cluster
// with h / 100 listed 2.8, 9.4 and 12.7 times the pairs within the support.
TYPED_TEST(NeighbourListTest, theListHoldsTheSupportAndItsSkinWhateverTheSpreadOfH) {
    constexpr int D = TestFixture::D;
    std::mt19937_64 rng(101 + D);
    for (const Real factor : {8.0, 100.0}) {
        for (const bool logUniform : {false, true}) {
            SCOPED_TRACE(testing::Message() << "factor " << factor << (logUniform ? ", log-uniform" : ", cluster"));
            const auto c = variedH<D>(factor, logUniform, rng, 6000);
            const Index n = static_cast<Index>(c.x.size());
            NeighbourList<D> list;
            list.build(c.x, c.h, TestFixture::support, n);
            const auto within = bruteForceNeighbours<D>(c.x, c.h, TestFixture::support, 0, n);
            std::size_t inSupport = 0;
            for (const auto& l : within) inSupport += l.size();
            const double listed = static_cast<double>(list.neighbours().size());
            const double ratio = listed / static_cast<double>(inSupport);
            const double tests = static_cast<double>(list.distanceTests()) / listed;
            const auto [formerListed, formerTests] = formerSearch<D>(c.x, c.h, TestFixture::support, 0.1, n);
            std::printf("[ %dD factor %g %s ] listed / in support %.3f, distance tests per listed pair %.2f; "
                        "the former search: %.3f and %.2f, %.1f times the distance tests\n",
                        D, factor, logUniform ? "log-uniform" : "cluster", ratio, tests,
                        formerListed / static_cast<double>(inSupport), formerTests / formerListed,
                        formerTests / static_cast<double>(list.distanceTests()));
            EXPECT_LT(ratio, std::pow(1.1, D) * 1.04);
            EXPECT_GT(ratio, 1.0);
            EXPECT_LT(tests, maxTestsPerPair[D - 1]);
            // The former search: more listed pairs (1.17-12.7 times the support's, measured) for
            // more distance tests (1.3-6.9 times these).
            EXPECT_GT(formerListed / static_cast<double>(inSupport), ratio);
            EXPECT_GT(formerTests, 1.2 * static_cast<double>(list.distanceTests()));
        }
    }
}

// needsRebuild is exactly safe with variable h: after every particle moved and grew its h by
// random shares of just under its budget (2 (d + s dh) = skinFraction s h), every pair within
// the support now was listed at the build, though some were outside the support at the build;
// a particle just over its budget asks for a rebuild.
TYPED_TEST(NeighbourListTest, needsRebuildIsSafeAfterRandomMovesAndGrowthOfVariedH) {
    constexpr int D = TestFixture::D;
    using Vector = typename TestFixture::Vector;
    std::mt19937_64 rng(111 + D);
    for (const Real factor : {8.0, 100.0}) {
        SCOPED_TRACE(testing::Message() << "factor " << factor);
        auto c = variedH<D>(factor, true, rng, 2500);
        const Index n = static_cast<Index>(c.x.size()), nOwned = 2 * n / 3;
        const Real s = TestFixture::support, f = 0.2;
        NeighbourList<D> list({.skinFraction = f});
        list.build(c.x, c.h, s, nOwned);
        const auto before = bruteForceNeighbours<D>(c.x, c.h, s, 0, nOwned);

        std::uniform_real_distribution<Real> u(0, 1);
        std::normal_distribution<Real> g(0, 1);
        auto x = c.x;
        auto h = c.h;
        for (Index i = 0; i < n; ++i) {
            const Real budget = 0.5 * f * s * c.h[i] * (1 - 1e-9);  // d + s dh
            const Real share = u(rng);
            Vector r;
            for (int d = 0; d < D; ++d) r[d] = g(rng);
            x[i] = c.x[i] + share * budget * r.normalized();
            h[i] = c.h[i] + (1 - share) * budget / s;
        }
        EXPECT_FALSE(list.needsRebuild(x, h));
        const auto now = bruteForceNeighbours<D>(x, h, s, 0, nOwned);
        std::size_t needed = 0, covered = 0, entered = 0;
        for (Index i = 0; i < nOwned; ++i) {
            const auto old = listOf(list, i);
            needed += now[i].size();
            for (Index j : now[i]) {
                covered += std::binary_search(old.begin(), old.end(), j);
                entered += !std::binary_search(before[i].begin(), before[i].end(), j);
            }
        }
        EXPECT_EQ(covered, needed);
        EXPECT_GT(entered, 0.02 * needed) << "the moves should bring pairs into the support";

        // One particle just over its budget, by its motion or by its growth.
        auto over = x;
        over[5] = c.x[5] + 0.5 * f * s * c.h[5] * (1 + 1e-6) * Vector::Ones().normalized();
        auto hOver = c.h;
        EXPECT_TRUE(list.needsRebuild(over, hOver));
        hOver[5] = c.h[5] * (1 + 0.5 * f * (1 + 1e-6));
        EXPECT_TRUE(list.needsRebuild(c.x, hOver));
        hOver[5] = c.h[5] * (1 + 0.5 * f * (1 - 1e-6));
        EXPECT_FALSE(list.needsRebuild(c.x, hOver));
    }
}

TYPED_TEST(NeighbourListTest, resultsDoNotDependOnTheThreadCount) {
    constexpr int D = TestFixture::D;
    std::mt19937_64 rng(71 + D);
    // Large enough for the parallel radix sort; clustered, variable h, with ghosts.
    const Index n = 40000, nOwned = 36000;
    auto x = uniformPoints<D>(n, rng);
    const auto cluster = uniformPoints<D>(n / 2, rng, 0.1, 0.45);
    std::copy(cluster.begin(), cluster.end(), x.begin());
    // h in [1, 2] h0, h0 for ~8 neighbours inside the cluster (fewer outside).
    std::uniform_real_distribution<Real> u(1, 2);
    std::vector<Real> h(n);
    const Real h0 = TestFixture::hFor(8, (n / 2) / std::pow(0.1, D));
    for (auto& hi : h) hi = h0 * u(rng);

    const int before = omp_get_max_threads();
    std::vector<NeighbourList<D>> lists(3);
    std::vector<std::vector<Index>> orders(3);
    for (int t = 1; t <= 3; ++t) {
        omp_set_num_threads(t);
        lists[t - 1].build(x, h, TestFixture::support, nOwned);
        orders[t - 1] = NeighbourList<D>::spatialOrder(x, {{0, nOwned}, {nOwned, n}}, lists[t - 1].cellSize());
    }
    omp_set_num_threads(before);
    EXPECT_GT(lists[0].meanNeighbours(), 5);
    EXPECT_LT(lists[0].meanNeighbours(), 100);
    for (int t = 2; t <= 3; ++t) {
        EXPECT_EQ(lists[t - 1].offsets(), lists[0].offsets()) << t << " threads";
        EXPECT_EQ(lists[t - 1].neighbours(), lists[0].neighbours()) << t << " threads";
        EXPECT_EQ(orders[t - 1], orders[0]) << t << " threads";
    }

    // h over a factor 100 on 7 grid levels, past the parallel threshold.
    const auto c = variedH<D>(100, true, rng, 12000);
    for (int t = 1; t <= 3; ++t) {
        omp_set_num_threads(t);
        lists[t - 1].build(c.x, c.h, TestFixture::support, 10000);
    }
    omp_set_num_threads(before);
    EXPECT_EQ(lists[0].levels(), 7);
    for (int t = 2; t <= 3; ++t) {
        EXPECT_EQ(lists[t - 1].offsets(), lists[0].offsets()) << t << " threads, h over a factor 100";
        EXPECT_EQ(lists[t - 1].neighbours(), lists[0].neighbours()) << t << " threads, h over a factor 100";
    }
}

TYPED_TEST(NeighbourListTest, forEachNeighbourVisitsExactlyTheListedPairs) {
    constexpr int D = TestFixture::D;
    std::mt19937_64 rng(81 + D);
    const Index n = 3000, nOwned = 2500;
    const auto x = uniformPoints<D>(n, rng);
    const std::vector<Real> h(n, TestFixture::hFor(20, n));
    NeighbourList<D> list;
    list.build(x, h, TestFixture::support, nOwned);
    std::vector<std::vector<Index>> visited(n);
    std::vector<Real> sum(n, 0.0);  // gather form: only particle i's accumulator is written
    forEachNeighbour(list, [&](Index i, Index j) {
        visited[i].push_back(j);
        sum[i] += static_cast<Real>(j);
    });
    for (Index i = 0; i < nOwned; ++i) {
        const auto expected = listOf(list, i);
        ASSERT_EQ(visited[i], expected) << "particle " << i;
        Real s = 0;
        for (Index j : expected) s += static_cast<Real>(j);
        ASSERT_EQ(sum[i], s);
    }
    for (Index i = nOwned; i < n; ++i) EXPECT_TRUE(visited[i].empty()) << "ghost " << i << " got a body call";
}

// The pairs-once loop of the hydrodynamics: over all blocks, every listed pair (i, j) of owned
// particles is taken exactly once for i (once as i's visit of j, or as j's two-sided visit of i
// when both are in one block and j < i), two-sided only within a block, and ghosts only one-sided.
TYPED_TEST(NeighbourListTest, visitPairsOnceTakesEachListedPairOnceForEachSide) {
    constexpr int D = TestFixture::D;
    std::mt19937_64 rng(97 + D);
    const Index n = 3000, nOwned = 2500;
    const auto x = uniformPoints<D>(n, rng);
    const std::vector<Real> h(n, TestFixture::hFor(20, n));
    NeighbourList<D> list;
    list.build(x, h, TestFixture::support, nOwned);
    const Index blockSize = pairBlockSize<D>(nOwned);
    ASSERT_GT(nOwned, 2 * blockSize) << "the test needs pairs across blocks";
    std::vector<std::vector<Index>> taken(nOwned);  // the neighbours whose share i received
    for (Index begin = 0; begin < nOwned; begin += blockSize) {
        const Index end = std::min(nOwned, begin + blockSize);
        for (Index i = begin; i < end; ++i)
            visitPairsOnce(list, i, begin, end, [&]<bool Both>(Index j) {
                taken[i].push_back(j);
                if constexpr (Both) {
                    ASSERT_TRUE(j > i && j < end) << "two-sided pair (" << i << ", " << j << ") outside its block";
                    taken[j].push_back(i);
                }
            });
    }
    for (Index i = 0; i < nOwned; ++i) {
        std::sort(taken[i].begin(), taken[i].end());
        ASSERT_EQ(taken[i], listOf(list, i)) << "particle " << i;
    }
}

TYPED_TEST(NeighbourListTest, badInputIsAnErrorNamingTheProblem) {
    constexpr int D = TestFixture::D;
    using Vector = typename TestFixture::Vector;
    NeighbourList<D> list;
    const std::vector<Vector> x{Vector::Zero(), Vector::Ones()};
    auto message = [&](auto&& f) {
        try {
            f();
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message([&] { list.build(x, {0.1}, 2, 2); }).find("1 smoothing lengths h for 2 particles"),
              std::string::npos);
    EXPECT_NE(message([&] { list.build(x, {0.1, 0.1}, 2, 3); }).find("nOwned = 3 outside [0, 2]"), std::string::npos);
    EXPECT_NE(message([&] { list.build(x, {0.1, 0.1}, 0, 2); }).find("support 0"), std::string::npos);
    EXPECT_NE(message([&] { list.build(x, {0.1, -1.0}, 2, 2); }).find("h of particle 1 is -1"), std::string::npos);
    auto bad = x;
    bad[1][0] = std::nan("");
    EXPECT_NE(message([&] { list.build(bad, {0.1, 0.1}, 2, 2); }).find("particle 1 is not finite"), std::string::npos);
    EXPECT_TRUE(list.needsRebuild(x, {0.1, 0.1})) << "a failed build leaves no valid list";
    EXPECT_NE(message([] { NeighbourList<D>({.skinFraction = -0.1}); }).find("skinFraction"), std::string::npos);
}

}  // namespace

// Removing particles (the domain box) renumbers the remaining ones in the lists: the result is
// the list a build over the remaining particles gives (their positions unchanged), and the
// reuse criterion still holds; a list with ghosts asks for a rebuild instead.
TYPED_TEST(NeighbourListTest, removedParticlesLeaveTheListABuildOfTheRestGives) {
    constexpr int D = TestFixture::D;
    std::mt19937_64 rng(29 + D);
    const Index n = 1200;
    const auto x = uniformPoints<D>(n, rng);
    std::vector<Real> h(n);
    std::uniform_real_distribution<Real> factor(1, 3);
    for (Real& hi : h) hi = TestFixture::hFor(20, n) * factor(rng);
    std::vector<char> removed(n, 0);
    std::bernoulli_distribution drop(0.1);
    for (char& r : removed) r = drop(rng) ? 1 : 0;
    removed[0] = removed[n - 1] = 1;

    NeighbourList<D> list;
    list.build(x, h, TestFixture::support, n);
    const std::size_t revision = list.revision();
    list.removeParticles(removed);
    EXPECT_GT(list.revision(), revision);
    Points<D> xKept;
    std::vector<Real> hKept;
    for (Index i = 0; i < n; ++i)
        if (!removed[i]) xKept.push_back(x[i]), hKept.push_back(h[i]);
    const Index kept = static_cast<Index>(xKept.size());
    NeighbourList<D> rebuilt;
    rebuilt.build(xKept, hKept, TestFixture::support, kept);
    ASSERT_EQ(list.nOwned(), kept);
    ASSERT_EQ(list.nParticles(), kept);
    EXPECT_EQ(list.offsets(), rebuilt.offsets());
    EXPECT_EQ(list.neighbours(), rebuilt.neighbours());
    EXPECT_FALSE(list.needsRebuild(xKept, hKept));
    EXPECT_EQ(list.builds(), 1u) << "a removal is not a build";

    // ghosts: their lists follow the owned particles, so the list asks to be built again
    NeighbourList<D> withGhosts;
    withGhosts.build(x, h, TestFixture::support, n - 100);
    withGhosts.removeParticles(removed);
    EXPECT_TRUE(withGhosts.needsRebuild(xKept, hKept));
}
