// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/LanePass.hpp"

#include "sph/ForcesPass.hpp"

#include <algorithm>

namespace era {

template <int D>
void LanePass<D>::refresh(const NeighbourList<D>& list, Index nOwned, Index nAll) {
    if (builtAt_ == list.revision() && list_.nOwned == nOwned && list_.nAll == nAll && !list_.offsets.empty()) return;
    deriveClusterPairs(list, nOwned, nAll, list_);
    builtAt_ = list.revision();
    pruned_ = false;
}

template <int D>
LaneFields LanePass<D>::laneFields() const {
    LaneFields f;
    for (int d = 0; d < D; ++d) {
        f.x[d] = packed_.x[d].get();
        f.v[d] = packed_.v[d].get();
    }
    f.h = packed_.h.get();
    f.hInv = packed_.hInv.get();
    f.m = packed_.m.get();
    f.rho = packed_.rho.get();
    f.ownPressure = packed_.ownPressure.get();
    f.partnerPressure = packed_.partnerPressure.get();
    f.invRho = packed_.invRho.get();
    f.c = packed_.c.get();
    f.volume = packed_.volume.get();
    for (int q = 0; q < PackedFields<D>::components; ++q) {
        f.stress[q] = packed_.stress[q].get();
        f.artificial[q] = packed_.artificial[q].get();
    }
    f.wRef = packed_.wRef.get();
    f.exponent = packed_.exponent.get();
    return f;
}

template <int D>
LaneSetup LanePass<D>::prepare(const Kernel<D>& kernel, const Vector* x, const Real* h, const Real* m) {
    (void)laneTarget();  // the dispatch chooses its target here, before the threads call it
    const bool moved = packed_.packPositions(list_, x, h, m);
    LaneSetup s;
    s.dim = D;
    s.kernel = laneKernelOf(kernel);
    s.uniformH = packed_.hMin == packed_.hMax;
    s.h = packed_.hMin;
    s.hInv = 1 / packed_.hMin;
    // the prune at the present positions and h (the same reach test as the lanes'), unless
    // the last still holds (the forces after the density of one evaluation)
    if (pruned_ && !moved) return s;
    pruned_ = true;
    LanePruneArgs prune{&list_, laneFields(), s};
    const Index chunk = 256;
#pragma omp parallel for schedule(static)
    for (Index I = 0; I < list_.nI; I += chunk) lanePruneRange(prune, I, std::min(list_.nI, I + chunk));
    return s;
}

template <int D>
void LanePass<D>::density(const Kernel<D>& kernel, const Vector* x, const Real* h, const Real* m, Real* out) {
    const LaneSetup s = prepare(kernel, x, h, m);
    const Index n = list_.nOwned;
    received_[0].resize(list_.ownedPadded);
    LaneDensityArgs args{&list_, laneFields(), s, kernel.W0(1), received_[0].data(), out};
    const Index blockSize = clusterBlockSize<D>(n), blocks = (n + blockSize - 1) / blockSize;
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < blocks; ++b) laneDensityBlock(args, b * blockSize, std::min(n, (b + 1) * blockSize));
}

template <int D>
void LanePass<D>::forces(const Kernel<D>& kernel, const ForcesViews<D>& views, const Viscosity& viscosity) {
    static_assert(sizeof(Vector) == D * sizeof(Real), "the lanes write dv/dt as D reals a particle");
    const LaneSetup s = prepare(kernel, views.x, views.h, views.mu);
    packed_.packForces(list_, views.v, views.rho, views.p, views.c, views.form.own, views.form.partner);
    const Index n = list_.nOwned;
    LaneForcesArgs args;
    args.list = &list_;
    args.s = s;
    // the lanes' energy form: selfWork P_i + pairWork (P_i + P_j), from the own and other shares
    args.selfWork = views.form.ownWork - views.form.otherWork;
    args.pairWork = views.form.otherWork;
    const bool uniform = std::ranges::all_of(viscosity.alpha, [&](Real a) { return a == viscosity.alpha[0]; }) &&
                         std::ranges::all_of(viscosity.beta, [&](Real b) { return b == viscosity.beta[0]; });
    if (!viscosity.alpha.empty()) {  // else no set, no particle
        args.alpha = viscosity.alpha[0];
        args.beta = viscosity.beta[0];
    }
    if (!uniform) packed_.packViscosity(list_, views.set, viscosity.alpha.data(), viscosity.beta.data());
    if (views.solid) {
        args.material = views.R ? LaneMaterial::artificial : LaneMaterial::solid;
        packed_.packSolid(list_, views.S, views.R, kernel, views.set, views.exponent);
    }
    args.f = laneFields();
    if (uniform) args.f.alpha = args.f.beta = nullptr;
    else {
        args.f.alpha = packed_.alpha.get();
        args.f.beta = packed_.beta.get();
    }
    const int sums = D + 3 + (views.solid ? D * D : 0);
    for (int q = 0; q < sums; ++q) {
        received_[q].resize(list_.ownedPadded);
        args.received[q] = received_[q].data();
    }
    args.a = reinterpret_cast<Real*>(views.a);
    args.dedt = views.dedt;
    args.vsig = views.vsig;
    args.drhodt = views.drhodt;
    args.rateMask = views.rateMask;
    const Index blockSize = clusterBlockSize<D>(n), blocks = (n + blockSize - 1) / blockSize;
    auto block = views.solid ? laneSolidForcesBlock : laneForcesBlock;
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < blocks; ++b) block(args, b * blockSize, std::min(n, (b + 1) * blockSize));
    if (!views.solid) return;
    // the rest of ForcesBody::finish of the planar solid: the stress rate from L (no hoop rate)
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
        views.strength->rates(i, velocityGradient(i), 0, views.S[i], views.dSdt[i], views.epsDot[i]);
}

template <int D>
typename Dim<D>::Tensor LanePass<D>::velocityGradient(Index i) const {
    typename Dim<D>::Tensor L;
    for (int c = 0; c < D; ++c)
        for (int r = 0; r < D; ++r) L(r, c) = received_[D + 3 + r + D * c][i];
    return L;
}

template <int D>
std::vector<typename Dim<D>::Tensor> LanePass<D>::velocityGradients() const {
    std::vector<typename Dim<D>::Tensor> L(list_.nOwned);
    for (Index i = 0; i < list_.nOwned; ++i) L[i] = velocityGradient(i);
    return L;
}

template class LanePass<1>;
template class LanePass<2>;
template class LanePass<3>;

}  // namespace era
