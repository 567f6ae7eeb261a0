// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The distance test of the neighbour search in vector lanes. A cell's candidates come as
///   structure-of-arrays columns (positions, h, index), in increasing index order, padded to a
///   multiple of candidateLanePadding with lanes that pass no test; keepCandidates writes, in
///   that order, the indices j != i with |x_i - x_j| < reachFactor max(h_i, h_j) (the listed
///   pairs) and counts those with |x_i - x_j| < support max(h_i, h_j) (the pairs within the
///   support, for NeighbourWatch). The arithmetic is the scalar one's, operation for operation
///   (separate multiply and add, no fused multiply-add), so the pair set does not depend on the
///   instruction set. Compiled once per Highway target, chosen at run time.
///
/// Usage
///   CandidateColumns c{{x, y}, h, j, paddedCount};
///   const KeptCandidates k = keepCandidates(2, c, xi, hi, i, reachFactor, support, out);
///   // out[0 .. k.listed): the list of i; out needs candidateLanePadding entries of slack

#include <cstddef>
#include <cstdint>

namespace era {

/// Candidate columns are padded to a multiple of this (the widest vector of doubles).
inline constexpr std::size_t candidateLanePadding = 8;

/// A cell's candidates, column by column (entries [0, count), count a multiple of candidateLanePadding).
struct CandidateColumns {
    const double* x[3] = {};  ///< the first dim used
    const double* h = nullptr;
    const std::uint32_t* j = nullptr;
    std::size_t count = 0;
    bool uniformH = false;  ///< every candidate has the same h (the radii are then the same in every lane)
};

/// What keepCandidates found for one particle.
struct KeptCandidates {
    std::size_t listed = 0;          ///< indices written
    std::size_t withinSupport = 0;   ///< of them, the pairs within support * max(h_i, h_j)
};

/// The candidates j != i of particle i (position xi[0 .. dim), h hi) within reachFactor max(h_i,
/// h_j), in their order, into out (which needs count + candidateLanePadding entries).
KeptCandidates keepCandidates(int dim, const CandidateColumns& c, const double* xi, double hi, std::uint32_t i,
                              double reachFactor, double support, std::uint32_t* out);

}  // namespace era
