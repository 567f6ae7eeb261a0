// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Stable, parallel least-significant-digit radix sort of (key, value) pairs by the low
///   `keyBits` bits of 64-bit keys: O(passes * N) with passes = ceil(keyBits / 11), 2^11 buckets
///   per pass, one histogram per thread and one prefix sum per pass. Stability makes the result
///   unique, hence independent of the thread count. Used to bin particles into grid cells and to
///   sort them along a space-filling curve.
///
/// Usage
///   std::vector<std::uint64_t> keys = ..., keyScratch;
///   std::vector<Index> values = ..., valueScratch;
///   radixSortPairs(keys, values, 24, keyScratch, valueScratch);   // keys < 2^24
///
/// References
///   Knuth, The Art of Computer Programming vol. 3, section 5.2.5 (radix sorting).

#include "core/Types.hpp"

#include <cstdint>
#include <vector>

namespace era {

/// Sort `keys` (and `values` with them) ascending by bits [0, keyBits) of the keys, stably.
/// keys.size() == values.size(). The scratch vectors are resized as needed and may be reused
/// between calls (their contents are garbage afterwards).
void radixSortPairs(std::vector<std::uint64_t>& keys, std::vector<Index>& values, int keyBits,
                    std::vector<std::uint64_t>& keyScratch, std::vector<Index>& valueScratch);

/// Number of bits needed to write `v` (0 for 0).
int bitWidth(std::uint64_t v);

}  // namespace era
