// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   One parallel region for a per-particle stage. `forEachThread(n, f)` runs f() on every thread
///   of a team (one thread below 4096 particles); inside it, `threadShare(begin, end)` is the
///   calling thread's contiguous share of [begin, end), the split of `schedule(static)` (outside a
///   region: the whole range). A stage over several particle sets, or over several fields, then
///   takes one region (one wake-up of the waiting threads) instead of one per set or field.
///   `forEachParticle(begin, end, f)`, the loop of a model's set function (an equation of
///   state's, a strength model's), is parallel when called outside a region and serial, without
///   the cost of an inactive region, when called on a thread's share inside one.

#include "core/Types.hpp"

#include <omp.h>

#include <utility>

namespace era {

/// The calling thread's share [first, second) of [begin, end).
inline std::pair<Index, Index> threadShare(Index begin, Index end) {
    const Index threads = omp_get_num_threads(), t = omp_get_thread_num(), n = end - begin;
    return {begin + n * t / threads, begin + n * (t + 1) / threads};
}

/// f() on every thread of one parallel region, serial when n (the particles of the stage) is
/// below 4096.
template <class F>
void forEachThread(Index n, F&& f) {
#pragma omp parallel if (n > 4096)
    f();
}

/// f(i) for i in [begin, end): a static parallel loop over more than 4096 particles outside a
/// parallel region, the calling thread's loop otherwise.
template <class F>
void forEachParticle(Index begin, Index end, F&& f) {
    if (end - begin > 4096 && !omp_in_parallel()) {
#pragma omp parallel for schedule(static)
        for (Index i = begin; i < end; ++i) f(i);
    } else {
        for (Index i = begin; i < end; ++i) f(i);
    }
}

}  // namespace era
