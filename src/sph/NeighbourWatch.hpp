// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Watches the neighbour count of every particle at each neighbour search for two signs of a
///   run gone unstable that no field value shows yet:
///     - a particle that had neighbours at the previous search and has none now. Between two
///       searches a particle moves less than the list's skin, so one that had at least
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
///   if (auto found = watch.check(list.offsets(), store.label("neighbours"))) ... // after each build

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

    /// The counts of a search (CSR `offsets` of the owned particles) against `previous`, the counts
    /// of the last search, which are then replaced by these. The first search sets the references.
    std::optional<Instability> check(const std::vector<Index>& offsets, std::vector<std::int64_t>& previous);

    const Settings& settings() const { return settings_; }

private:
    Settings settings_;
    bool first_ = true;
    double firstMean_ = 0;
    Index firstLargest_ = 0;
};

}  // namespace era
