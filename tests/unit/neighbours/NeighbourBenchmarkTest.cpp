// SPDX-License-Identifier: GPL-3.0-or-later
// Build time and pair rate of NeighbourList on random particles (prints; loose checks only).
#include "NeighbourTestPoints.hpp"
#include "neighbours/NeighbourList.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace era;
using namespace eraTest;

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

template <int D>
void benchmark(Index n, Real targetNeighbours) {
    std::mt19937_64 rng(1000 + n + D);
    // Unit number density: box side n^(1/D).
    const Real side = std::pow(static_cast<Real>(n), 1.0 / D);
    auto x = uniformPoints<D>(n, rng, side);
    const Real support = 2, skinFraction = 0.1;
    const std::vector<Real> h(n, cutoffFor<D>(targetNeighbours, 1.0) / (support * (1 + skinFraction)));

    const int before = omp_get_max_threads();
    // One list per thread count, built once untimed first (its first build allocates and touches
    // all memory: page faults, not search work).
    std::vector<NeighbourList<D>> lists(2, NeighbourList<D>({.skinFraction = skinFraction}));
    for (const char* order : {"random", "sorted"}) {
        if (order[0] == 's') {
            const auto t0 = std::chrono::steady_clock::now();
            const auto perm = NeighbourList<D>::spatialOrder(x, {{0, n}}, lists[0].cellSize());
            const double tSort = seconds(t0);
            auto sorted = x;
            for (Index k = 0; k < n; ++k) sorted[k] = x[perm[k]];
            x.swap(sorted);
            std::printf("[ benchmark %dD N=%.0e ] spatialOrder %.3f s\n", D, static_cast<double>(n), tSort);
        }
        for (int threads : {1, 2}) {
            omp_set_num_threads(threads);
            NeighbourList<D>& list = lists[threads - 1];
            if (list.builds() == 0) list.build(x, h, support, n);
            const auto t0 = std::chrono::steady_clock::now();
            list.build(x, h, support, n);
            const double tBuild = seconds(t0);
            const auto t1 = std::chrono::steady_clock::now();
            const bool rebuild = list.needsRebuild(x, h);
            const double tCheck = seconds(t1);
            const double pairs = static_cast<double>(list.neighbours().size());
            std::printf("[ benchmark %dD N=%.0e %s order, %d thread%s ] build %.3f s, %.1f neighbours, "
                        "%.3g pairs/s, needsRebuild %.4f s, %.0f bytes/particle\n",
                        D, static_cast<double>(n), order, threads, threads > 1 ? "s" : "", tBuild,
                        list.meanNeighbours(), pairs / tBuild, tCheck,
                        static_cast<double>(list.bytes()) / static_cast<double>(n));
            EXPECT_FALSE(rebuild);
            // The neighbour count is the one asked for (a few less near the walls).
            EXPECT_NEAR(list.meanNeighbours(), targetNeighbours, 0.1 * targetNeighbours);
        }
    }
    omp_set_num_threads(before);
}

/// The same with h over a factor 8 (log-uniform: 3 grid levels) against one h, at about the same mean
/// count, spatially sorted, one and two threads.
template <int D>
void variableH(Index n, Real targetNeighbours) {
    std::mt19937_64 rng(2000 + n + D);
    const Real side = std::pow(static_cast<Real>(n), 1.0 / D);
    auto x = uniformPoints<D>(n, rng, side);
    const Real support = 2, skinFraction = 0.2;
    const Real h0 = cutoffFor<D>(targetNeighbours, 1.0) / (support * (1 + skinFraction));
    std::uniform_real_distribution<Real> u(0, 1);
    std::vector<Real> h(n);
    // smooth: h grows along x (as an adaptive h varies, level by level in space); random: each
    // particle's h log-uniform on its own (the worst case: every cell meets every level)
    const bool smooth = std::getenv("ERA_BENCH_RANDOM_H") == nullptr;
    for (Index i = 0; i < n; ++i) h[i] = h0 * std::pow(8.0, (smooth ? x[i][0] / side : u(rng)) - 0.5);
    const auto perm = NeighbourList<D>::spatialOrder(x, {{0, n}}, support * h0);
    auto sorted = x;
    for (Index k = 0; k < n; ++k) sorted[k] = x[perm[k]];
    const int before = omp_get_max_threads();
    for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        for (const bool constant : {true, false}) {
            const std::vector<Real> hs = constant ? std::vector<Real>(n, h0 * 1.71) : h;  // about the same count
            NeighbourList<D> list({.skinFraction = skinFraction});
            list.build(sorted, hs, support, n);
            const auto t0 = std::chrono::steady_clock::now();
            list.build(sorted, hs, support, n);
            const double tBuild = seconds(t0);
            std::printf("[ benchmark %dD N=%.0e %s, %d thread%s ] build %.3f s, %d levels, %.1f neighbours, "
                        "%.2f distance tests per listed pair\n",
                        D, static_cast<double>(n), constant ? "one h" : "h over a factor 8", threads,
                        threads > 1 ? "s" : "", tBuild, list.levels(), list.meanNeighbours(),
                        static_cast<double>(list.distanceTests()) / static_cast<double>(list.neighbours().size()));
            EXPECT_EQ(list.levels(), constant ? 1 : 3);
        }
    }
    omp_set_num_threads(before);
}

TEST(NeighbourListBenchmark, random2DHundredThousand) { benchmark<2>(100000, 25); }
TEST(NeighbourListBenchmark, variableH2DMillion) { variableH<2>(1000000, 25); }
TEST(NeighbourListBenchmark, random2DMillion) { benchmark<2>(1000000, 25); }
TEST(NeighbourListBenchmark, random3DHundredThousand) { benchmark<3>(100000, 60); }

}  // namespace
