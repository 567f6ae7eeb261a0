// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/NeighbourWatch.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace era {

NeighbourWatch::NeighbourWatch(Settings settings) : settings_(settings) {
    if (!(settings_.growthLimit > 1) || !std::isfinite(settings_.growthLimit))
        throw Error(str() << "the neighbour growth limit must be > 1, not " << settings_.growthLimit);
}

template <int D>
void NeighbourWatch::countWithinSupport(const NeighbourList<D>& list, const std::vector<typename Dim<D>::Vector>& x,
                                        const std::vector<Real>& h, Real support, std::vector<Index>& counts) {
    const Index n = list.nOwned();
    if (static_cast<Index>(x.size()) != list.nParticles() || static_cast<Index>(h.size()) != list.nParticles())
        throw Error(str() << "NeighbourWatch: " << x.size() << " positions and " << h.size() << " h for a list of "
                          << list.nParticles() << " particles");
    const Index* offsets = list.offsets().data();
    const NeighbourIndex* neighbours = list.neighbours().data();
    counts.resize(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static) if (list.neighbours().size() >= std::size_t(parallelMinimum))
    for (Index i = 0; i < n; ++i) {
        Index count = 0;
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbours[k];
            const Real rc = support * std::max(h[i], h[j]);
            count += (x[i] - x[j]).squaredNorm() < rc * rc;
        }
        counts[i] = count;
    }
}

template <int D>
std::optional<Instability> NeighbourWatch::check(const NeighbourList<D>& list,
                                                 const std::vector<typename Dim<D>::Vector>& x,
                                                 const std::vector<Real>& h, Real support,
                                                 std::vector<std::int64_t>& previous) {
    countWithinSupport(list, x, h, support, counts_);
    return evaluate(previous);
}

std::optional<Instability> NeighbourWatch::check(const std::vector<Index>& counts, std::vector<std::int64_t>& previous) {
    counts_ = counts;
    return evaluate(previous);
}

std::optional<Instability> NeighbourWatch::evaluate(std::vector<std::int64_t>& previous) {
    const std::vector<Index>& counts = counts_;
    const Index n = static_cast<Index>(counts.size());
    if (first_ && n > 0) {
        first_ = false;
        firstMean_ = static_cast<double>(std::accumulate(counts.begin(), counts.end(), Index(0))) / static_cast<double>(n);
        firstLargest_ = *std::max_element(counts.begin(), counts.end());
        for (Index i = 0; i < n && i < static_cast<Index>(previous.size()); ++i) previous[i] = counts[i];
        return std::nullopt;
    }
    const double lossFloor = std::max(2.0, settings_.lossFraction * firstMean_);
    const double growthCeiling = settings_.growthLimit * static_cast<double>(std::max<Index>(firstLargest_, 1));
    std::optional<Instability> found;
    for (Index i = 0; i < n && i < static_cast<Index>(previous.size()); ++i) {
        const Index now = counts[i];
        if (!found && now == 0 && static_cast<double>(previous[i]) >= lossFloor)
            found = Instability{"A particle lost all its neighbours:", "neighbours", i, "0",
                                str() << "it had " << previous[i] << " at the previous neighbour search, within the "
                                      << "support (a step moves a particle less than the list's skin: its velocity "
                                      << "has blown up)"};
        if (!found && static_cast<double>(now) > growthCeiling)
            found = Instability{"The neighbour count exploded:", "neighbours", i, std::to_string(now),
                                str() << "more than " << settings_.growthLimit << " x the largest count at the start, "
                                      << firstLargest_ << ", within the support (smoothing lengths growing without "
                                      << "bound, or particles collapsing onto each other)"};
        previous[i] = now;
    }
    return found;
}

template std::optional<Instability> NeighbourWatch::check<1>(const NeighbourList<1>&, const std::vector<Dim<1>::Vector>&,
                                                             const std::vector<Real>&, Real, std::vector<std::int64_t>&);
template std::optional<Instability> NeighbourWatch::check<2>(const NeighbourList<2>&, const std::vector<Dim<2>::Vector>&,
                                                             const std::vector<Real>&, Real, std::vector<std::int64_t>&);
template std::optional<Instability> NeighbourWatch::check<3>(const NeighbourList<3>&, const std::vector<Dim<3>::Vector>&,
                                                             const std::vector<Real>&, Real, std::vector<std::int64_t>&);
template void NeighbourWatch::countWithinSupport<1>(const NeighbourList<1>&, const std::vector<Dim<1>::Vector>&,
                                                    const std::vector<Real>&, Real, std::vector<Index>&);
template void NeighbourWatch::countWithinSupport<2>(const NeighbourList<2>&, const std::vector<Dim<2>::Vector>&,
                                                    const std::vector<Real>&, Real, std::vector<Index>&);
template void NeighbourWatch::countWithinSupport<3>(const NeighbourList<3>&, const std::vector<Dim<3>::Vector>&,
                                                    const std::vector<Real>&, Real, std::vector<Index>&);

}  // namespace era
