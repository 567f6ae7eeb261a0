// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/PackedFields.hpp"

#include "sph/LaneArgs.hpp"

#include <algorithm>
#include <cmath>

namespace era {

template <int D>
bool PackedFields<D>::allocate(Index count) {
    const bool resized = count != packed;
    packed = count;
    if (count <= allocated) return resized;
    auto make = [&](Array& a) { a = hwy::AllocateAligned<Real>(static_cast<std::size_t>(count)); };
    for (int d = 0; d < D; ++d) {
        make(x[d]);
        make(v[d]);
    }
    for (Array* a : {&h, &hInv, &m, &rho, &ownPressure, &partnerPressure, &invRho, &c, &volume}) make(*a);
    allocated = count;
    return true;
}

namespace {
/// The particle (owned, or ghost of the views) at packed index k, or -1 for a padding entry.
inline Index sourceOf(const ClusterPairList& L, Index k) {
    if (k < L.nOwned) return k;
    if (k < L.ownedPadded) return -1;
    const Index g = k - L.ownedPadded + L.nOwned;
    return g < L.nAll ? g : -1;
}
}  // namespace

template <int D>
bool PackedFields<D>::packPositions(const ClusterPairList& L, const Vector* xs, const Real* hs, const Real* ms) {
    const bool fresh = allocate(L.packed);
    Real lo = great, hi = 0;
    bool changed = fresh;
#pragma omp parallel for schedule(static) reduction(min : lo) reduction(max : hi) reduction(|| : changed)
    for (Index k = 0; k < L.packed; ++k) {
        const Index s = sourceOf(L, k);
        if (s >= 0) {
            for (int d = 0; d < D; ++d) {
                changed = changed || x[d][k] != xs[s][d];
                x[d][k] = xs[s][d];
            }
            changed = changed || h[k] != hs[s];
            h[k] = hs[s];
            hInv[k] = 1 / hs[s];
            m[k] = ms[s];
            lo = std::min(lo, hs[s]);
            hi = std::max(hi, hs[s]);
        } else {
            for (int d = 0; d < D; ++d) x[d][k] = 1e30;
            h[k] = hInv[k] = 1;
            m[k] = 0;
        }
    }
    hMin = lo;
    hMax = hi;
    return changed;
}

template <int D>
void PackedFields<D>::packForces(const ClusterPairList& L, const Vector* vs, const Real* rhos, const Real* ps,
                                 const Real* cs, Real own, Real partner) {
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < L.packed; ++k) {
        const Index s = sourceOf(L, k);
        if (s >= 0) {
            const Real inverse = 1 / rhos[s];
            for (int d = 0; d < D; ++d) v[d][k] = vs[s][d];
            rho[k] = rhos[s];
            invRho[k] = inverse;
            // as the scalar body: P_i = (p_i / rho_i) (own / rho_i + partner / rho_j)
            const Real pressure = ps[s] * inverse;
            ownPressure[k] = pressure * (own * inverse);
            partnerPressure[k] = pressure * partner;
            c[k] = cs[s];
            volume[k] = m[k] * inverse;
        } else {
            for (int d = 0; d < D; ++d) v[d][k] = 0;
            rho[k] = invRho[k] = 1;
            ownPressure[k] = partnerPressure[k] = c[k] = volume[k] = 0;
        }
    }
}

template <int D>
void PackedFields<D>::fit(std::initializer_list<std::span<Array>> group, Index& capacity) {
    if (packed <= capacity) return;
    for (std::span<Array> arrays : group)
        for (Array& a : arrays) a = hwy::AllocateAligned<Real>(static_cast<std::size_t>(packed));
    capacity = packed;
}

template <int D>
void PackedFields<D>::packViscosity(const ClusterPairList& L, const int* set, const Real* alphaOfSet,
                                    const Real* betaOfSet) {
    fit({std::span(&alpha, 1), std::span(&beta, 1)}, viscosityAllocated_);
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < L.packed; ++k) {
        const Index s = sourceOf(L, k);
        alpha[k] = s >= 0 ? alphaOfSet[set[s]] : 0;
        beta[k] = s >= 0 ? betaOfSet[set[s]] : 0;
    }
}

template <int D>
void PackedFields<D>::packSolid(const ClusterPairList& L, const Tensor* S, const Tensor* R, const Kernel<D>& kernel,
                                const int* set, const Real* exponentOfSet) {
    fit({std::span(stress)}, stressAllocated_);
    if (R) fit({std::span(artificial), std::span(&wRef, 1), std::span(&exponent, 1)}, artificialAllocated_);
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < L.packed; ++k) {
        const Index s = sourceOf(L, k);
        const Real squared = invRho[k] * invRho[k];  // as the scalar body: S (1/rho^2)
        for (int a = 0; a < D; ++a)
            for (int b = a; b < D; ++b) {
                const int q = symmetricIndex(D, a, b);
                stress[q][k] = s >= 0 ? S[s](a, b) * squared : 0;
                if (R) artificial[q][k] = s >= 0 ? R[s](a, b) : 0;
            }
        if (R) {
            const Real spacing = D == 1 ? volume[k] : D == 2 ? std::sqrt(volume[k]) : std::cbrt(volume[k]);
            wRef[k] = s >= 0 ? kernel.W(spacing, h[k]) : 1;
            exponent[k] = s >= 0 ? exponentOfSet[set[s]] : 0;
        }
    }
}

template struct PackedFields<1>;
template struct PackedFields<2>;
template struct PackedFields<3>;

}  // namespace era
