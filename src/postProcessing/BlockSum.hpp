// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Sums over particles that do not depend on the number of OpenMP threads: the range is cut
///   into fixed blocks, each block summed in order (in parallel), then the blocks added in order.
///   `accumulate(i, s)` adds particle i's `width` terms into s[0 .. width).

#include "core/Types.hpp"

#include <algorithm>
#include <vector>

namespace era {

template <class Accumulate>
std::vector<Real> blockSums(Index begin, Index end, std::size_t width, Accumulate&& accumulate) {
    constexpr Index block = 4096;
    const Index n = std::max<Index>(end - begin, 0);
    const Index nBlocks = (n + block - 1) / block;
    std::vector<Real> partial(static_cast<std::size_t>(nBlocks) * width, 0.0);
#pragma omp parallel for schedule(static) if (nBlocks > 1)
    for (Index b = 0; b < nBlocks; ++b) {
        Real* s = &partial[static_cast<std::size_t>(b) * width];
        const Index i1 = std::min(end, begin + (b + 1) * block);
        for (Index i = begin + b * block; i < i1; ++i) accumulate(i, s);
    }
    std::vector<Real> total(width, 0.0);
    for (Index b = 0; b < nBlocks; ++b)
        for (std::size_t c = 0; c < width; ++c) total[c] += partial[static_cast<std::size_t>(b) * width + c];
    return total;
}

}  // namespace era
