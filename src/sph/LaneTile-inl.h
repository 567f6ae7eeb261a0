// SPDX-License-Identifier: GPL-3.0-or-later
// The 4 x 4 cluster-pair tile in vector lanes and the pairs-once visit of an i-cluster's list
// (Páll & Hess, Comput. Phys. Commun. 184 (2013) 2641, section 3.2: the i-cluster's data
// broadcast, the j-cluster's loaded, the i-side sums kept in registers for the whole list and
// reduced once, the j-side sums reduced over the i lanes of each tile), compiled once per
// Highway target. Pair p = 4 iLocal + jLocal of a tile sits in vector p / N, lane p % N:
//   N <= 4 (AVX2, SSE4, EMU128, SCALAR): one i a vector (broadcast), 4 / N vectors of j's;
//   N = 8 (AVX3): two i's a vector, one per half, the 4 j's in both halves.
// Lanes past the support or padding are masked (IfThenElseZero), never multiplied by a 0/1
// mask: a masked lane may hold an infinity.
#if defined(ERA_SPH_LANE_TILE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef ERA_SPH_LANE_TILE_INL_H_
#undef ERA_SPH_LANE_TILE_INL_H_
#else
#define ERA_SPH_LANE_TILE_INL_H_
#endif

#include "sph/ClusterPairList.hpp"
#include "sph/LaneKernel-inl.h"

#include <hwy/highway.h>

#include <algorithm>

HWY_BEFORE_NAMESPACE();
namespace era {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// HWY_SCALAR (one lane) has no half vectors (Combine, UpperHalf); the two-i's-a-vector layout
// never occurs there, so its code is left out of that target.
#define ERA_LANE_HALVES (HWY_TARGET != HWY_SCALAR)

struct Tile {
    static constexpr size_t N = hn::MaxLanes(DF());
    static_assert(N <= 8, "a vector holds at most two i's of a 4 x 4 tile");
    static constexpr size_t K = 16 / N;             ///< vectors a tile
    static constexpr bool split = N > 4;            ///< two i's a vector
    static constexpr size_t G = split ? 1 : 4 / N;  ///< distinct j vectors a tile

    /// The j vector of tile vector k.
    static constexpr size_t group(size_t k) { return split ? 0 : k % G; }

    /// The i lanes of vector k from the i-cluster's 4 values fi.
    static HWY_INLINE VF loadI(const double* fi, size_t k) {
        const DF d;
        if constexpr (!split) {
            return hn::Set(d, fi[k * N / 4]);
        } else {
#if ERA_LANE_HALVES
            const hn::Half<DF> dh;
            return hn::Combine(d, hn::Set(dh, fi[2 * k + 1]), hn::Set(dh, fi[2 * k]));
#endif
        }
    }
    /// The j lanes of group g from the j-cluster's 4 values fj.
    static HWY_INLINE VF loadJ(const double* fj, size_t g) {
        const DF d;
        if constexpr (!split) {
            return hn::LoadU(d, fj + g * N);
        } else {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
            (void)d;
            return VF{_mm512_broadcast_f64x4(_mm256_loadu_pd(fj))};  // one instruction
#elif ERA_LANE_HALVES
            const hn::Half<DF> dh;
            const auto v = hn::LoadU(dh, fj);
            return hn::Combine(d, v, v);
#endif
        }
    }
    /// mem[0..4) += the tile's j sums s[0..G) (or the two halves of s[0]).
    static HWY_INLINE void addJ(double* mem, const VF* s) {
        const DF d;
        if constexpr (!split) {
            for (size_t g = 0; g < G; ++g) hn::StoreU(hn::Add(hn::LoadU(d, mem + g * N), s[g]), d, mem + g * N);
        } else {
#if ERA_LANE_HALVES
            const hn::Half<DF> dh;
            const auto folded = hn::Add(hn::LowerHalf(dh, s[0]), hn::UpperHalf(dh, s[0]));
            hn::StoreU(hn::Add(hn::LoadU(dh, mem), folded), dh, mem);
#endif
        }
    }
    static HWY_INLINE void maxJ(double* mem, const VF* s) {
        const DF d;
        if constexpr (!split) {
            for (size_t g = 0; g < G; ++g) hn::StoreU(hn::Max(hn::LoadU(d, mem + g * N), s[g]), d, mem + g * N);
        } else {
#if ERA_LANE_HALVES
            const hn::Half<DF> dh;
            const auto folded = hn::Max(hn::LowerHalf(dh, s[0]), hn::UpperHalf(dh, s[0]));
            hn::StoreU(hn::Max(hn::LoadU(dh, mem), folded), dh, mem);
#endif
        }
    }
    /// out[a] = the sum of i-cluster member a's lanes over the K accumulators.
    static HWY_INLINE void sumI(const VF* acc, double out[4]) {
        const DF d;
        if constexpr (!split) {
            for (size_t a = 0; a < 4; ++a) {
                VF s = acc[a * G];
                for (size_t g = 1; g < G; ++g) s = hn::Add(s, acc[a * G + g]);
                out[a] = hn::GetLane(hn::SumOfLanes(d, s));
            }
        } else {
#if ERA_LANE_HALVES
            const hn::Half<DF> dh;
            for (size_t k = 0; k < K; ++k) {
                out[2 * k] = hn::GetLane(hn::SumOfLanes(dh, hn::LowerHalf(dh, acc[k])));
                out[2 * k + 1] = hn::GetLane(hn::SumOfLanes(dh, hn::UpperHalf(dh, acc[k])));
            }
#endif
        }
    }
    static HWY_INLINE void maxI(const VF* acc, double out[4]) {
        const DF d;
        if constexpr (!split) {
            for (size_t a = 0; a < 4; ++a) {
                VF s = acc[a * G];
                for (size_t g = 1; g < G; ++g) s = hn::Max(s, acc[a * G + g]);
                out[a] = hn::GetLane(hn::MaxOfLanes(d, s));
            }
        } else {
#if ERA_LANE_HALVES
            const hn::Half<DF> dh;
            for (size_t k = 0; k < K; ++k) {
                out[2 * k] = hn::GetLane(hn::MaxOfLanes(dh, hn::LowerHalf(dh, acc[k])));
                out[2 * k + 1] = hn::GetLane(hn::MaxOfLanes(dh, hn::UpperHalf(dh, acc[k])));
            }
#endif
        }
    }
    /// The lanes of vector k where i and j are the same particle (the tile of I with itself).
    static HWY_INLINE hn::Mask<DF> selfLanes(size_t k) {
        const DF d;
        const VF p = hn::Iota(d, static_cast<double>(k * N));
        const VF iLocal = hn::Floor(hn::Mul(p, hn::Set(d, 0.25)));
        const VF jLocal = hn::NegMulAdd(hn::Set(d, 4.0), iLocal, p);
        return hn::Eq(jLocal, iLocal);
    }
};

/// The visit of i-cluster I's pruned list in the block [begin, end) of owned particles, as
/// visitPairsOnce visits a particle's: the j-clusters outside the block (ghosts among them)
/// one-sided, those of the block below I skipped (their visits took the pairs), I itself
/// one-sided without the diagonal (each pair of I from both its sides), those above both-sided.
template <class Visitor>
HWY_INLINE void visitClusterPairs(const ClusterPairList& L, Index I, Index begin, Index end, Visitor& visit) {
    const std::uint32_t* first = L.kept.data() + L.begin(I);
    const std::uint32_t* last = L.kept.data() + L.end(I);
    const auto jb = static_cast<std::uint32_t>(begin / 4), je = static_cast<std::uint32_t>((end + 3) / 4);
    const auto self = static_cast<std::uint32_t>(I);
    const std::uint32_t* blockFirst = std::lower_bound(first, last, jb);
    const std::uint32_t* at = std::lower_bound(blockFirst, last, self);
    const std::uint32_t* blockLast = std::lower_bound(at, last, je);
    for (const std::uint32_t* p = first; p < blockFirst; ++p) visit.template tile<false, false>(*p);
    const std::uint32_t* later = at;
    if (at < last && *at == self) {
        visit.template tile<false, true>(self);
        later = at + 1;
    }
    for (const std::uint32_t* p = later; p < blockLast; ++p) visit.template tile<true, false>(*p);
    for (const std::uint32_t* p = blockLast; p < last; ++p) visit.template tile<false, false>(*p);
}

}  // namespace HWY_NAMESPACE
}  // namespace era
HWY_AFTER_NAMESPACE();

#endif  // ERA_SPH_LANE_TILE_INL_H_
