// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Index of an integer cell (c_0 .. c_{D-1}), 0 <= c_d < 2^bits, along the D-dimensional
///   Hilbert curve of order `bits`: consecutive indices are face-adjacent cells, so ordering
///   particles by it keeps neighbours close in memory. Skilling's transpose algorithm
///   (axes -> transposed Hilbert index, then bit interleave); for D = 1 the index is c_0.
///   maxBits is the largest order whose index fits 63 bits: 63, 31, 21 for D = 1, 2, 3.
///
/// Usage
///   std::uint64_t key = HilbertCurve<2>::index({ix, iy}, 20);
///
/// References
///   J. Skilling, "Programming the Hilbert curve", AIP Conf. Proc. 707 (2004) 381-387.

#include <array>
#include <cstdint>

namespace era {

template <int D>
struct HilbertCurve {
    static constexpr int maxBits = 63 / D;
    using Cell = std::array<std::uint64_t, D>;

    /// Hilbert index of cell c on the 2^bits-per-side grid (1 <= bits <= maxBits).
    static std::uint64_t index(Cell c, int bits) {
        if constexpr (D == 1) {
            (void)bits;
            return c[0];
        } else {
            const std::uint64_t m = std::uint64_t(1) << (bits - 1);
            // Inverse undo excess work (Skilling, AxestoTranspose).
            for (std::uint64_t q = m; q > 1; q >>= 1) {
                const std::uint64_t p = q - 1;
                for (int i = 0; i < D; ++i) {
                    if (c[i] & q) {
                        c[0] ^= p;  // invert
                    } else {        // exchange
                        const std::uint64_t t = (c[0] ^ c[i]) & p;
                        c[0] ^= t;
                        c[i] ^= t;
                    }
                }
            }
            // Gray encode.
            for (int i = 1; i < D; ++i) c[i] ^= c[i - 1];
            std::uint64_t t = 0;
            for (std::uint64_t q = m; q > 1; q >>= 1)
                if (c[D - 1] & q) t ^= q - 1;
            for (int i = 0; i < D; ++i) c[i] ^= t;
            // Interleave the transposed bits, most significant first.
            std::uint64_t key = 0;
            for (int b = bits - 1; b >= 0; --b)
                for (int i = 0; i < D; ++i) key = (key << 1) | ((c[i] >> b) & 1u);
            return key;
        }
    }
};

}  // namespace era
