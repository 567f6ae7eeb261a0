// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/NeighbourWatch.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace era {

NeighbourWatch::NeighbourWatch(Settings settings) : settings_(settings) {
    if (!(settings_.growthLimit > 1) || !std::isfinite(settings_.growthLimit))
        throw Error(str() << "the neighbour growth limit must be > 1, not " << settings_.growthLimit);
}

std::optional<Instability> NeighbourWatch::check(const std::vector<Index>& offsets, std::vector<std::int64_t>& previous) {
    const Index n = offsets.empty() ? 0 : static_cast<Index>(offsets.size()) - 1;
    auto count = [&](Index i) { return offsets[i + 1] - offsets[i]; };
    if (first_ && n > 0) {
        first_ = false;
        firstMean_ = static_cast<double>(offsets[n] - offsets[0]) / static_cast<double>(n);
        for (Index i = 0; i < n; ++i) firstLargest_ = std::max(firstLargest_, count(i));
        for (Index i = 0; i < n && i < static_cast<Index>(previous.size()); ++i) previous[i] = count(i);
        return std::nullopt;
    }
    const double lossFloor = std::max(2.0, settings_.lossFraction * firstMean_);
    const double growthCeiling = settings_.growthLimit * static_cast<double>(std::max<Index>(firstLargest_, 1));
    std::optional<Instability> found;
    for (Index i = 0; i < n && i < static_cast<Index>(previous.size()); ++i) {
        const Index now = count(i);
        if (!found && now == 0 && static_cast<double>(previous[i]) >= lossFloor)
            found = Instability{"A particle lost all its neighbours:", "neighbours", i, "0",
                                str() << "it had " << previous[i] << " at the previous neighbour search (a step moves "
                                      << "a particle less than the list's skin: its velocity has blown up)"};
        if (!found && static_cast<double>(now) > growthCeiling)
            found = Instability{"The neighbour count exploded:", "neighbours", i, std::to_string(now),
                                str() << "more than " << settings_.growthLimit << " x the largest count at the start, "
                                      << firstLargest_ << " (smoothing lengths growing without bound, or particles "
                                      << "collapsing onto each other)"};
        previous[i] = now;
    }
    return found;
}

}  // namespace era
