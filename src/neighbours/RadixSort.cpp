// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbours/RadixSort.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <bit>
#include <utility>

#include <omp.h>

namespace era {

int bitWidth(std::uint64_t v) { return static_cast<int>(std::bit_width(v)); }

void radixSortPairs(std::vector<std::uint64_t>& keys, std::vector<Index>& values, int keyBits,
                    std::vector<std::uint64_t>& keyScratch, std::vector<Index>& valueScratch) {
    if (keys.size() != values.size())
        throw Error(str() << "radixSortPairs: " << keys.size() << " keys for " << values.size() << " values");
    const Index n = static_cast<Index>(keys.size());
    keyBits = std::clamp(keyBits, 0, 64);
    if (n < 2 || keyBits == 0) return;

    constexpr int maxDigitBits = 11;
    const int passes = (keyBits + maxDigitBits - 1) / maxDigitBits;
    const int digitBits = (keyBits + passes - 1) / passes;  // balanced digits, <= 11 bits
    const Index buckets = Index(1) << digitBits;
    const std::uint64_t digitMask = static_cast<std::uint64_t>(buckets - 1);

    // Small inputs: one thread (the parallel region would cost more than the sort).
    const int threads = n < 32768 ? 1 : omp_get_max_threads();
    keyScratch.resize(keys.size());
    valueScratch.resize(values.size());
    std::vector<Index> histogram(static_cast<std::size_t>(threads) * buckets);

    std::uint64_t* srcKey = keys.data();
    Index* srcValue = values.data();
    std::uint64_t* dstKey = keyScratch.data();
    Index* dstValue = valueScratch.data();

#pragma omp parallel num_threads(threads)
    {
        const int t = omp_get_thread_num();
        const int nt = omp_get_num_threads();
        // Each thread keeps the same contiguous block in every pass: stable scatter by block order.
        const Index lo = n * t / nt;
        const Index hi = n * (t + 1) / nt;
        Index* count = histogram.data() + static_cast<std::size_t>(t) * buckets;

        for (int pass = 0; pass < passes; ++pass) {
            const int shift = pass * digitBits;
            std::fill(count, count + buckets, Index(0));
            for (Index k = lo; k < hi; ++k) ++count[(srcKey[k] >> shift) & digitMask];
#pragma omp barrier
#pragma omp single
            {
                // Exclusive prefix over (bucket, thread): bucket-major, then thread order.
                Index running = 0;
                for (Index b = 0; b < buckets; ++b)
                    for (int s = 0; s < nt; ++s) {
                        Index& c = histogram[static_cast<std::size_t>(s) * buckets + b];
                        const Index size = c;
                        c = running;
                        running += size;
                    }
            }  // implicit barrier
            for (Index k = lo; k < hi; ++k) {
                const Index at = count[(srcKey[k] >> shift) & digitMask]++;
                dstKey[at] = srcKey[k];
                dstValue[at] = srcValue[k];
            }
#pragma omp barrier
#pragma omp single
            {
                std::swap(srcKey, dstKey);
                std::swap(srcValue, dstValue);
            }  // implicit barrier
        }
    }
    // After an odd number of passes the sorted data is in the scratch arrays.
    if (passes % 2 == 1) {
        keys.swap(keyScratch);
        values.swap(valueScratch);
    }
}

}  // namespace era
