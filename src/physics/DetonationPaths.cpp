// SPDX-License-Identifier: GPL-3.0-or-later
#include "physics/DetonationPaths.hpp"

#include "core/Error.hpp"
#include "neighbours/CellGrid.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>

namespace era {

namespace {

/// The integral of w(q) = (1 - q^2)^3 over the unit ball of dimension D.
template <int D>
constexpr Real unitBallIntegral() {
    if constexpr (D == 1)
        return 32.0 / 35.0;
    else if constexpr (D == 2)
        return std::numbers::pi / 4;
    else
        return 64 * std::numbers::pi / 315;
}

/// The explosive indicator phi of the class description, over the particles of its own cell grid.
template <int D>
class ExplosiveIndicator {
public:
    using Vector = typename Dim<D>::Vector;

    ExplosiveIndicator(const std::vector<Vector>& x, const std::vector<Real>& spacing, Real maxSpacing,
                       const typename DetonationPaths<D>::Options& options)
        : needed_(options.coverThreshold * std::pow(options.coverRadius, D) * unitBallIntegral<D>()) {
        grid_.build(x, options.coverRadius * maxSpacing);
        const auto& order = grid_.order();
        x_.resize(order.size());
        inverseReach2_.resize(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) {
            x_[k] = x[order[k]];
            inverseReach2_[k] = 1 / std::pow(options.coverRadius * spacing[order[k]], 2);
        }
    }

    /// phi(p) >= coverThreshold
    bool inside(const Vector& p) const {
        Real sum = 0;
        grid_.forEachAdjacentRange(grid_.cellOf(p), [&](Index begin, Index end) {
            if (sum >= needed_) return;
            for (Index k = begin; k < end; ++k) {
                const Real u = std::max<Real>(1 - (p - x_[k]).squaredNorm() * inverseReach2_[k], 0);
                sum += u * u * u;
            }
        });
        return sum >= needed_;
    }

    /// The segment from a to b stays inside: phi >= coverThreshold every `step` along it.
    bool inside(const Vector& a, const Vector& b, Real step) const {
        const Vector d = b - a;
        const int samples = static_cast<int>(std::ceil(d.norm() / step));
        for (int m = 1; m < samples; ++m)
            if (!inside(a + (Real(m) / samples) * d)) return false;
        return true;
    }

private:
    CellGrid<D> grid_;
    std::vector<Vector> x_;            ///< in grid order
    std::vector<Real> inverseReach2_;  ///< 1 / (c s_k)^2, in grid order
    Real needed_;                      ///< coverThreshold c^D I_D
};

/// Segment updates join a node to its settled neighbours closer than this many spacings: shorter
/// than a gap of one missing row (2 spacings), longer than a lattice's diagonal (1.41).
constexpr Real segmentLength = 1.5;

}  // namespace

template <int D>
std::vector<Real> DetonationPaths<D>::lightingTimes(const std::vector<Vector>& x, const std::vector<Real>& spacing,
                                                    const std::vector<Real>& slowness,
                                                    const std::vector<Real>& straightTime,
                                                    const std::vector<Real>& pathStart, const std::vector<char>& source,
                                                    const Options& options) {
    const std::size_t n = x.size();
    if (spacing.size() != n || slowness.size() != n || straightTime.size() != n || pathStart.size() != n ||
        source.size() != n)
        throw Error(str() << "DetonationPaths: " << n << " positions but " << spacing.size() << " spacings, "
                          << slowness.size() << " slownesses, " << straightTime.size() << " straight times, "
                          << pathStart.size() << " path starts and " << source.size() << " source flags");
    if (!(options.stencil > 0) || !(options.sampleStep > 0) || !(options.coverRadius > 0) ||
        !(options.coverThreshold > 0) || !(options.tolerance >= 0) || !(options.slack >= 0))
        throw Error(
            "DetonationPaths: stencil, sampleStep, coverRadius and coverThreshold must be > 0, tolerance and "
            "slack >= 0");
    if (n == 0) return {};
    Real maxSpacing = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(spacing[i] > 0) || !std::isfinite(spacing[i]) || !(slowness[i] > 0) || !std::isfinite(slowness[i]))
            throw Error(str() << "DetonationPaths: particle " << i << " has spacing " << spacing[i] << " and slowness "
                              << slowness[i] << " (both must be finite and > 0)");
        maxSpacing = std::max(maxSpacing, spacing[i]);
    }

    // Node k is particle order[k] of the edge grid (neighbours close in memory). Its cells are a
    // quarter of the largest reach: the 3^D blocks of 3^D cells around a node's cell hold its
    // edges, in (9/4)^D rather than 3^D cubes of the reach.
    CellGrid<D> grid;
    grid.build(x, options.stencil * maxSpacing / 4);
    const std::vector<Index>& order = grid.order();
    struct Node {
        Vector x;
        Real s, w, t;  ///< spacing, slowness, arrival time
    };
    std::vector<Node> node(n);  // one cache stream for the edge loops
    for (std::size_t k = 0; k < n; ++k)
        node[k] = {x[order[k]], spacing[order[k]], slowness[order[k]], std::numeric_limits<Real>::infinity()};
    auto forEachEdge = [&](Index k, auto&& f) {  // f(j, |x_j - x_k|)
        const auto centre = grid.cellOf(node[k].x);
        const auto& cells = grid.cellsPerDirection();
        for (int block = 0; block < (D == 1 ? 3 : D == 2 ? 9 : 27); ++block) {
            auto c = centre;
            bool inGrid = true;
            for (int d = 0, code = block; d < D; ++d, code /= 3) {
                c[d] += 3 * (code % 3 - 1);
                inGrid = inGrid && c[d] >= -1 && c[d] <= cells[d];
            }
            if (!inGrid) continue;
            grid.forEachAdjacentRange(c, [&](Index begin, Index end) {
                for (Index j = begin; j < end; ++j) {
                    const Real r2 = (node[j].x - node[k].x).squaredNorm();
                    const Real reach = options.stencil * std::max(node[k].s, node[j].s);
                    if (r2 < reach * reach && j != k) f(j, std::sqrt(r2));
                }
            });
        }
    };
    const ExplosiveIndicator<D> explosive(x, spacing, maxSpacing, options);
    auto straight = [&](Index k) { return straightTime[order[k]]; };
    // lit at time t by the graph, the particle is in line of sight of its detonator
    auto inSight = [&](Index k, Real t) {
        const Real start = pathStart[order[k]];
        return straight(k) < never &&
               t - start <= (1 + options.tolerance) * (straight(k) - start) + options.slack * node[k].s * node[k].w;
    };

    // Dijkstra from the sources (binary heap, stale entries skipped). Paths are tested lazily: a
    // node is relaxed untested and the path of its best arrival tested when it leaves the heap; if
    // that path leaves the explosive, the node takes its best tested edge from the nodes settled so
    // far and goes back into the heap (one test a node where nothing is in the way). The line of
    // sight is decided at the end, never fed back: a time set to t_s could light the next node
    // within the tolerance again, and the shadow would creep away.
    constexpr Real infinity = std::numeric_limits<Real>::infinity();
    auto sourceTime = [&](Index k) { return source[order[k]] && straight(k) < never ? straight(k) : infinity; };
    std::vector<Vector> from(n);  // where the path of the best arrival starts (a node or a segment's point)
    std::vector<char> settled(n, 0), tested(n, 1);
    using Entry = std::pair<Real, Index>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> front;
    for (std::size_t k = 0; k < n; ++k)
        if ((node[k].t = sourceTime(k)) < infinity) front.emplace(node[k].t, static_cast<Index>(k));

    struct Segment {
        Vector direction;             ///< unit, from the settled node k to its settled neighbour k2
        Real length, c, sine, slope;  ///< c = (t_k2 - t_k) / (w |x_k2 - x_k|), sine = sqrt(1 - c^2), c / sine
    };
    std::vector<Entry> reach;
    std::vector<Segment> segments;
    while (!front.empty()) {
        const auto [t, k] = front.top();
        front.pop();
        if (settled[k] || t != node[k].t) continue;  // stale
        if (!tested[k] && !explosive.inside(from[k], node[k].x, options.sampleStep * node[k].s)) {
            reach.clear();
            forEachEdge(k, [&](Index j, Real r) {
                if (settled[j]) reach.emplace_back(node[j].t + r * 0.5 * (node[k].w + node[j].w), j);
            });
            std::sort(reach.begin(), reach.end());
            node[k].t = sourceTime(k);
            tested[k] = 1;
            for (const auto& [arrival, j] : reach) {
                if (arrival >= node[k].t) break;
                if (explosive.inside(node[j].x, node[k].x, options.sampleStep * std::min(node[j].s, node[k].s))) {
                    node[k].t = arrival;
                    from[k] = node[j].x;
                    break;
                }
            }
            if (node[k].t < infinity) front.emplace(node[k].t, k);
            continue;
        }
        settled[k] = 1;
        reach.clear();
        segments.clear();
        forEachEdge(k, [&](Index j, Real r) {
            if (!settled[j])
                reach.emplace_back(r, j);
            else if (r < segmentLength * std::max(node[k].s, node[j].s)) {
                const Real c = (node[j].t - t) / (node[k].w * r);
                if (std::abs(c) < 1) {
                    const Real sine = std::sqrt(1 - c * c);
                    segments.push_back({(node[j].x - node[k].x) / r, r, c, sine, c / sine});
                }
            }
        });
        for (const auto& [r, j] : reach) {
            const Real edgeArrival = t + r * 0.5 * (node[k].w + node[j].w);
            bool improved = edgeArrival < node[j].t;
            Real best = std::min(edgeArrival, node[j].t);
            Vector origin = node[k].x;
            // Segment updates (Tsitsiklis 1995): the front between k and a settled neighbour k2
            // interpolated linearly is a plane wave of normal c e + sqrt(1 - c^2) e_perp (slowness
            // w_k); it reaches j at t_k + w_k (c along + sqrt(1 - c^2) across), from the point of
            // the segment where its ray to j starts, if that point is on the segment.
            const Vector toJ = node[j].x - node[k].x;
            for (const auto& segment : segments) {
                const Real along = toJ.dot(segment.direction);
                const Real room = (best - t) / node[k].w - segment.c * along;  // > sine * across to improve
                if (!(room > 0)) continue;
                const Real across2 = std::max<Real>(r * r - along * along, 0);
                if (segment.sine * segment.sine * across2 >= room * room) continue;
                const Real across = std::sqrt(across2);
                const Real distance = along - segment.slope * across;
                if (!(distance > 0 && distance < segment.length)) continue;
                best = t + node[k].w * (segment.c * along + segment.sine * across);
                origin = node[k].x + distance * segment.direction;
                improved = true;
            }
            if (improved) {
                node[j].t = best;
                from[j] = origin;
                tested[j] = 0;
                front.emplace(best, j);
            }
        }
    }

    std::vector<Real> lighting(n, never);
    for (std::size_t k = 0; k < n; ++k)
        if (node[k].t < never) lighting[order[k]] = inSight(k, node[k].t) ? straight(k) : node[k].t;
    return lighting;
}

template struct DetonationPaths<1>;
template struct DetonationPaths<2>;
template struct DetonationPaths<3>;

}  // namespace era
