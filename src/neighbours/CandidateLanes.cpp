// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   keepCandidates (CandidateLanes.hpp), compiled once per Highway target (foreach_target) and
///   chosen at run time (HWY_DYNAMIC_DISPATCH): the distance tests of a vector of candidates at a
///   time, the listed ones compressed into the output. Built with -ffp-contract=off
///   (CMakeLists.txt): a fused multiply-add would round differently from the scalar code.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "neighbours/CandidateLanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "neighbours/CandidateLanes.hpp"

HWY_BEFORE_NAMESPACE();
namespace era {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Uniform: every candidate's h is hi (max(h_i, h_j) = h_i, the radii the same in every lane).
template <int Dim, bool Uniform>
KeptCandidates keep(const CandidateColumns& c, const double* xi, double hi, std::uint32_t i, double reachFactor,
                    double support, std::uint32_t* out) {
    const hn::ScalableTag<double> d;
    const hn::Rebind<std::uint32_t, decltype(d)> du;  // the indices, one a lane of d
    using V = hn::Vec<decltype(d)>;
    const std::size_t lanes = hn::Lanes(d);
    V x0[Dim];
    for (int a = 0; a < Dim; ++a) x0[a] = hn::Set(d, xi[a]);
    const V hI = hn::Set(d, hi), factor = hn::Set(d, reachFactor), s = hn::Set(d, support);
    const V reachI = hn::Mul(factor, hI), radiusI = hn::Mul(s, hI);
    const V reach2I = hn::Mul(reachI, reachI), radius2I = hn::Mul(radiusI, radiusI);
    const auto self = hn::Set(du, i);
    std::size_t listed = 0, within = 0;
    for (std::size_t k = 0; k < c.count; k += lanes) {
        // r^2 as Eigen's squaredNorm: the squares summed in direction order
        V delta = hn::Sub(hn::LoadU(d, c.x[0] + k), x0[0]);
        V r2 = hn::Mul(delta, delta);
        for (int a = 1; a < Dim; ++a) {
            delta = hn::Sub(hn::LoadU(d, c.x[a] + k), x0[a]);
            r2 = hn::Add(r2, hn::Mul(delta, delta));
        }
        V reach2 = reach2I, radius2 = radius2I;
        if constexpr (!Uniform) {
            const V hMax = hn::Max(hn::LoadU(d, c.h + k), hI);
            const V reach = hn::Mul(factor, hMax), radius = hn::Mul(s, hMax);
            reach2 = hn::Mul(reach, reach);
            radius2 = hn::Mul(radius, radius);
        }
        within += hn::CountTrue(d, hn::Lt(r2, radius2));
        std::uint8_t bits[8] = {};
        hn::StoreMaskBits(d, hn::Lt(r2, reach2), bits);
        const auto j = hn::LoadU(du, c.j + k);
        const auto kept = hn::And(hn::LoadMaskBits(du, bits), hn::Ne(j, self));
        // compressed in a register and stored whole (a compressing store is slow on some cores)
        hn::StoreU(hn::Compress(j, kept), du, out + listed);
        listed += hn::CountTrue(du, kept);
    }
    // i itself is among its candidates (its own cell's) and within its support: not counted
    return {listed, within - 1};
}

template <int Dim>
KeptCandidates keepIn(const CandidateColumns& c, const double* xi, double hi, std::uint32_t i, double reachFactor,
                      double support, std::uint32_t* out) {
    return c.uniformH ? keep<Dim, true>(c, xi, hi, i, reachFactor, support, out)
                      : keep<Dim, false>(c, xi, hi, i, reachFactor, support, out);
}

KeptCandidates KeepCandidatesEntry(int dim, const CandidateColumns& c, const double* xi, double hi, std::uint32_t i,
                                   double reachFactor, double support, std::uint32_t* out) {
    if (dim == 1) return keepIn<1>(c, xi, hi, i, reachFactor, support, out);
    if (dim == 2) return keepIn<2>(c, xi, hi, i, reachFactor, support, out);
    return keepIn<3>(c, xi, hi, i, reachFactor, support, out);
}

}  // namespace HWY_NAMESPACE
}  // namespace era
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace era {
HWY_EXPORT(KeepCandidatesEntry);
KeptCandidates keepCandidates(int dim, const CandidateColumns& c, const double* xi, double hi, std::uint32_t i,
                              double reachFactor, double support, std::uint32_t* out) {
    return HWY_DYNAMIC_DISPATCH(KeepCandidatesEntry)(dim, c, xi, hi, i, reachFactor, support, out);
}
}  // namespace era
#endif
