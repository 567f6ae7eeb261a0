// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Watches the neighbour count of every particle at each neighbour search for two signs of a
///   run gone unstable that no field value shows yet. The count is that of the pairs within the
///   kernel's support, |x_i - x_j| < support * max(h_i, h_j) (the listed pairs that interact), not
///   of the listed ones: the list's skin is a choice of speed and changes no result, so it must
///   not change the diagnosis either.
///     - a particle that had neighbours at the previous search and has none now. Between two
///       searches a particle moves less than half its skin, so one that had at least
///       `lossFraction` of the first search's mean count (and at least 2) cannot lose them all
///       in a stable step: its velocity has blown up (a particle shot out of its body);
///     - a count that exploded: more than `growthLimit` times the largest count of the first
///       search (smoothing lengths growing without bound, particles collapsing onto each other;
///       the neighbour lists would soon fill the memory). The strongest legitimate compression
///       of the tutorials, the constant-h Noh problem in 2D (16 x the density), stays below the
///       default 20.
///   The previous counts live in a particle field (`neighbours`, not written), so that they follow
///   the particles through a spatial re-sorting and the removal of particles.
///
/// Usage
///   NeighbourWatch watch({.growthLimit = 20});
///   // after each build, with the positions and h the list was built from (ghosts included):
///   if (auto found = watch.check(list, x, h, kernel.support(), store.label("neighbours"))) ...

#include "neighbours/NeighbourList.hpp"
#include "sph/Instability.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace era {

class NeighbourWatch {
public:
    struct Settings {
        double growthLimit = 20;     ///< > 1: the largest count, as a multiple of the first search's largest
        double lossFraction = 0.25;  ///< a particle that had this fraction of the first mean count may not lose all
    };

    NeighbourWatch() = default;
    explicit NeighbourWatch(Settings settings);

    /// The counts within the support of a search (the owned particles of `list`, built from the
    /// positions x and smoothing lengths h, ghosts included) against `previous`, the counts of
    /// the last search, which are then replaced by these. The first search sets the references.
    template <int D>
    std::optional<Instability> check(const NeighbourList<D>& list, const std::vector<typename Dim<D>::Vector>& x,
                                     const std::vector<Real>& h, Real support, std::vector<std::int64_t>& previous);
    /// The same with the counts given (one per owned particle).
    std::optional<Instability> check(const std::vector<Index>& counts, std::vector<std::int64_t>& previous);

    /// The pairs within the support, |x_i - x_j| < support * max(h_i, h_j), of each owned particle
    /// of `list` (x and h those of its build, ghosts included).
    template <int D>
    static void countWithinSupport(const NeighbourList<D>& list, const std::vector<typename Dim<D>::Vector>& x,
                                   const std::vector<Real>& h, Real support, std::vector<Index>& counts);

    const Settings& settings() const { return settings_; }
    /// The counts within the support of the last check.
    const std::vector<Index>& counts() const { return counts_; }

private:
    /// The checks on counts_ against previous (then replaced by counts_).
    std::optional<Instability> evaluate(std::vector<std::int64_t>& previous);

    Settings settings_;
    bool first_ = true;
    double firstMean_ = 0;
    Index firstLargest_ = 0;
    std::vector<Index> counts_;
};

}  // namespace era
