// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/LanePass.hpp"

#include <algorithm>

namespace era {

template <int D>
void LanePass<D>::refresh(const NeighbourList<D>& list, Index nOwned, Index nAll) {
    if (builtAt_ == list.builds() && list_.nOwned == nOwned && list_.nAll == nAll && !list_.offsets.empty()) return;
    deriveClusterPairs(list, nOwned, nAll, list_);
    builtAt_ = list.builds();
    pruned_ = false;
}

template <int D>
LaneFields LanePass<D>::views() const {
    LaneFields f;
    for (int d = 0; d < D; ++d) {
        f.x[d] = packed_.x[d].get();
        f.v[d] = packed_.v[d].get();
    }
    f.h = packed_.h.get();
    f.hInv = packed_.hInv.get();
    f.m = packed_.m.get();
    f.rho = packed_.rho.get();
    f.pOverRho = packed_.pOverRho.get();
    f.invRho = packed_.invRho.get();
    f.c = packed_.c.get();
    f.volume = packed_.volume.get();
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
    LanePruneArgs prune{&list_, views(), s};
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
    LaneDensityArgs args{&list_, views(), s, kernel.W0(1), received_[0].data(), out};
    const Index blockSize = clusterBlockSize<D>(n), blocks = (n + blockSize - 1) / blockSize;
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < blocks; ++b) laneDensityBlock(args, b * blockSize, std::min(n, (b + 1) * blockSize));
}

template <int D>
void LanePass<D>::forces(const Kernel<D>& kernel, const Vector* x, const Real* h, const Real* m, const Vector* v,
                         const Real* rho, const Real* p, const Real* c, const ForcesModel& model,
                         const ForcesOutputs& out) {
    static_assert(sizeof(Vector) == D * sizeof(Real), "the lanes write dv/dt as D reals a particle");
    const LaneSetup s = prepare(kernel, x, h, m);
    packed_.packForces(list_, v, rho, p, c);
    const Index n = list_.nOwned;
    LaneForcesArgs args;
    args.list = &list_;
    args.f = views();
    args.s = s;
    args.own = model.own;
    args.partner = model.partner;
    args.selfWork = model.selfWork;
    args.pairWork = model.pairWork;
    args.alpha = model.alpha;
    args.beta = model.beta;
    for (int q = 0; q < D + 3; ++q) {
        received_[q].resize(list_.ownedPadded);
        args.received[q] = received_[q].data();
    }
    args.a = reinterpret_cast<Real*>(out.a);
    args.dedt = out.dedt;
    args.vsig = out.vsig;
    args.drhodt = out.drhodt;
    args.rateMask = out.rateMask;
    const Index blockSize = clusterBlockSize<D>(n), blocks = (n + blockSize - 1) / blockSize;
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < blocks; ++b) laneForcesBlock(args, b * blockSize, std::min(n, (b + 1) * blockSize));
}

template class LanePass<1>;
template class LanePass<2>;
template class LanePass<3>;

}  // namespace era
