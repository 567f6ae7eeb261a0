// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The pair pass: the one neighbour loop of the SPH physics. It visits each pair of the
///   context's neighbour list once (within blocks of spatially sorted particles; from each side
///   across blocks and with ghosts, visitPairsOnce), computes the pair geometry once (PairGeometry)
///   and hands it to every body fused into the pass. A body returns an i-share and a j-share of
///   the pair; the pass applies the mirror: the i-share to i, the j-share to j when the pair acts
///   on both (j in i's block), nothing otherwise (then j's own visit of the pair takes it). No
///   body writes to another particle by hand. The order of every sum is a function of the
///   particle count alone: the results do not depend on the thread count.
///
///   A body is a type with
///       using Sums = ...;                          // what a particle accumulates; Sums{} is zero
///       static void merge(Sums& into, const Sums& from);
///       using Own = ...;                           // what the body caches of particle i
///       Own own(Index i) const;
///       void pair(const PairGeometry<D>& g, Index i, Index j, const Own& self, Sums& toI, Sums& toJ) const;
///       void finish(Index i, const Own& self, const Sums& sums);   // i's sums are complete
///   `pair` writes both shares as if the pair acted on both; where it acts on i alone the j-share
///   goes to a local that is never read, and the compiler drops its arithmetic (the pair body is
///   inlined whole). j's shares received from the lower-index particles of its block are kept in
///   a buffer of the block (per thread), merged into j's own sums at its visit.
///   A pair with r = 0 (a particle on a mirror plane and its own image) reaches the bodies with
///   a zero gradient: the bodies that need 1/r check g.r2 > 0.
///
/// Usage
///   runPairPass(context, kernel, SummationBody{...});             // one body
///   runPairPass(context, kernel, ForcesBody{...}, HoopBody{...});  // fused: one geometry a pair
///
/// References
///   W. Verlet, Phys. Rev. 159 (1967) 98; the pairs-once blocks: NeighbourList.hpp visitPairsOnce.

#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourList.hpp"
#include "sph/PairGeometry.hpp"

#include <tuple>
#include <utility>
#include <vector>

namespace era {

/// The neighbour list, positions and smoothing lengths (owned particles, then ghosts) a pass runs over.
template <int D>
struct PairSpace {
    const NeighbourList<D>& list;
    const typename Dim<D>::Vector* x;
    const Real* h;
    Index nOwned;
};

namespace detail {
template <class Body>
using BodySums = typename std::decay_t<Body>::Sums;
template <class Body>
using BodyOwn = typename std::decay_t<Body>::Own;
}  // namespace detail

/// Run the fused bodies over every pair of `space` (the class description).
template <int D, class... Bodies>
void runPairPass(const PairSpace<D>& space, const Kernel<D>& kernelIn, Bodies&&... bodies) {
    using Vector = typename Dim<D>::Vector;
    using SumsTuple = std::tuple<detail::BodySums<Bodies>...>;
    const Index n = space.nOwned;
    const Index blockSize = pairBlockSize<D>(n), blocks = (n + blockSize - 1) / blockSize;
    const Kernel<D> kernel = kernelIn;  // a local copy: its table pointer stays in a register
    const Real support = kernel.support();
    const Vector* x = space.x;
    const Real* h = space.h;
#pragma omp parallel
    {
        // each thread's own copy of the bodies: local to the loop, their views need no reload
        // after the pass's stores
        auto bodyTuple = std::make_tuple(bodies...);
        std::vector<SumsTuple> received(static_cast<std::size_t>(std::min(blockSize, n)));
#pragma omp for schedule(static)
        for (Index block = 0; block < blocks; ++block) {
            const Index begin = block * blockSize, end = std::min(n, begin + blockSize);
            std::fill(received.begin(), received.begin() + (end - begin), SumsTuple{});
            for (Index i = begin; i < end; ++i) {
                const Real hi = h[i], hInvI = 1 / hi;
                const Vector xi = x[i];
                const auto owns = std::apply([&](auto&... b) { return std::make_tuple(b.own(i)...); }, bodyTuple);
                SumsTuple toI{};
                auto visit = [&]<bool Both>(Index j) __attribute__((always_inline, flatten)) {
                    PairGeometry<D> g;
                    if (!g.evaluate(kernel, support, xi, x[j], hi, hInvI, h[j])) return;
                    SumsTuple toJ{};
                    [&]<std::size_t... k>(std::index_sequence<k...>) __attribute__((always_inline)) {
                        (std::get<k>(bodyTuple).pair(g, i, j, std::get<k>(owns), std::get<k>(toI), std::get<k>(toJ)),
                         ...);
                        if constexpr (Both)
                            (std::decay_t<std::tuple_element_t<k, std::tuple<Bodies...>>>::merge(
                                 std::get<k>(received[j - begin]), std::get<k>(toJ)),
                             ...);
                    }(std::index_sequence_for<Bodies...>{});
                };
                visitPairsOnce(space.list, i, begin, end, visit);
                [&]<std::size_t... k>(std::index_sequence<k...>) {
                    ((std::decay_t<std::tuple_element_t<k, std::tuple<Bodies...>>>::merge(
                          std::get<k>(toI), std::get<k>(received[i - begin])),
                      std::get<k>(bodyTuple).finish(i, std::get<k>(owns), std::get<k>(toI))),
                     ...);
                }(std::index_sequence_for<Bodies...>{});
            }
        }
    }
}

}  // namespace era
