// SPDX-License-Identifier: GPL-3.0-or-later
// The O(N^2) reference of NeighbourList, for the tests: every pair tested, no grid, serial.
#include "core/Error.hpp"
#include "neighbours/NeighbourList.hpp"

#include <algorithm>

namespace era {

template <int D>
std::vector<std::vector<Index>> bruteForceNeighbours(const std::vector<typename Dim<D>::Vector>& x,
                                                     const std::vector<Real>& h, Real support, Real skinFraction,
                                                     Index nOwned) {
    const Index n = static_cast<Index>(x.size());
    if (static_cast<Index>(h.size()) != n || nOwned < 0 || nOwned > n)
        throw Error(str() << "bruteForceNeighbours: " << n << " positions, " << h.size() << " h, nOwned " << nOwned);
    const Real reachFactor = (1 + skinFraction) * support;  // as NeighbourList: the same rounding
    std::vector<std::vector<Index>> lists(nOwned);
    for (Index i = 0; i < nOwned; ++i)
        for (Index j = 0; j < n; ++j) {
            if (j == i) continue;
            const Real rc = reachFactor * std::max(h[i], h[j]);
            if ((x[j] - x[i]).squaredNorm() < rc * rc) lists[i].push_back(j);
        }
    return lists;
}

template std::vector<std::vector<Index>> bruteForceNeighbours<1>(const std::vector<Dim<1>::Vector>&,
                                                                 const std::vector<Real>&, Real, Real, Index);
template std::vector<std::vector<Index>> bruteForceNeighbours<2>(const std::vector<Dim<2>::Vector>&,
                                                                 const std::vector<Real>&, Real, Real, Index);
template std::vector<std::vector<Index>> bruteForceNeighbours<3>(const std::vector<Dim<3>::Vector>&,
                                                                 const std::vector<Real>&, Real, Real, Index);

}  // namespace era
