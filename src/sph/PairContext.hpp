// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   What the pair pass runs over and every pair body reads: the neighbour list with its skin,
///   the ghost particles of the boundaries (owned particles first, ghosts after), the spatial
///   re-sorting, the fields with their ghosts' values, the set (material) index of every
///   particle and ghost, and the r-z weights. The physics packages own none of this: they ask
///   the context for the views a stage needs and run their bodies through runPairPass.
///
///   Neighbours: rebuilt when the list's skin no longer covers the motion (NeighbourList), and
///   after a re-sort or a particle brought back across a boundary; each build is watched for the
///   signs of an unstable run (NeighbourWatch). Re-sorting along a space-filling curve every
///   `resortInterval` steps of the global step index, so that a restarted run re-sorts at the
///   same steps as an uninterrupted one.
///
///   2D axisymmetric (x = (r, z)): the r = 0 axis is a symmetry plane (a ghost boundary), and
///   a particle's mass is that of its ring; the pair sums take the areal mass
///   mu_j = m_j / (2 pi max(|r_j|, h_j/4)) (Spheral's safeInv(r, h/4) near the axis), a
///   ghost's that of its source (an image of the areal element).
///
/// Usage
///   PairContext<2> context({.skinFraction = 0.1, .resortInterval = 50}, boundaries, axisymmetric, support);
///   context.refreshNeighbours(store);                  // the neighbours stage
///   const auto& rho = context.scalar(store, "rho");    // owned values, then the ghosts'
///   runPairPass(context.space(store), kernel, body);

#include "core/Dictionary.hpp"
#include "neighbours/NeighbourList.hpp"
#include "particles/ParticleStore.hpp"
#include "sph/Instability.hpp"
#include "sph/AxisRadius.hpp"
#include "sph/GhostParticles.hpp"
#include "sph/LanePass.hpp"
#include "sph/NeighbourWatch.hpp"
#include "sph/PairPass.hpp"

#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace era {

/// The pair context's neighbour list and re-sorting settings.
struct PairContextSettings {
    Real skinFraction = 0.2;          ///< the list's skin, a fraction of each pair's support radius
    long long resortInterval = 50;    ///< steps between spatial re-sorts (0: never)
    double growthLimit = 20;          ///< NeighbourWatch
    bool vectorLanes = true;          ///< the vector-lane pass where a form has one (LanePass)
};

template <int D>
class PairContext {
public:
    using Vector = typename Dim<D>::Vector;
    using Tensor = typename Dim<D>::Tensor;
    using Settings = PairContextSettings;

    PairContext(Settings settings, const Dictionary* boundaries, bool axisymmetric, Real support);

    bool axisymmetric() const { return axisymmetric_; }
    Real support() const { return support_; }  ///< the kernel's support radius, in h
    const NeighbourList<D>& list() const { return list_; }
    const GhostParticles<D>& ghosts() const { return ghosts_; }
    const Settings& settings() const { return settings_; }
    /// Stop re-sorting (a formulation whose reference neighbours keep the particle order).
    void freezeOrder() { settings_.resortInterval = 0; }

    /// Before a step: bring back particles that crossed a boundary, re-sort at the interval,
    /// rebuild the list after either.
    void beginStep(ParticleStore<D>& store, long long stepIndex);
    /// The neighbours stage: rebuild the list when the skin no longer covers the motion.
    void refreshNeighbours(ParticleStore<D>& store);
    /// The store removed the flagged particles (the domain box): the list drops them and serves
    /// on (NeighbourList::removeParticles; with ghosts the next step rebuilds it).
    void particlesRemoved(const std::vector<char>& removed) {
        if (!ghosts_.active()) list_.removeParticles(removed);
    }
    /// Choose the ghosts, build the list over the owned particles and the ghosts, watch the counts.
    void buildNeighbours(ParticleStore<D>& store);

    /// The list, positions and h (with the ghosts, refreshed) the pair pass runs over.
    PairSpace<D> space(const ParticleStore<D>& store) {
        const auto& x = positions(store);
        const auto& h = scalar(store, "h");
        return {list_, x.data(), h.data(), store.size()};
    }

    /// Positions and velocities with the ghosts' (through their image maps), refreshed.
    const std::vector<Vector>& positions(const ParticleStore<D>& store);
    const std::vector<Vector>& velocities(const ParticleStore<D>& store);
    /// A scalar field of the store with the ghosts' values (its sources'), refreshed; the store's
    /// own array when the scene has no ghosts.
    const std::vector<Real>& scalar(const ParticleStore<D>& store, const std::string& name) {
        return extend(store.scalar(name), scalarScratch_[name], store.size());
    }
    /// A tensor field with the ghosts' (each through its image map: R S R^T), refreshed.
    const std::vector<Tensor>& tensor(const ParticleStore<D>& store, const std::string& name) {
        const auto& field = store.tensor(name);
        if (!ghosts_.active()) return field;
        ghosts_.extendTensors(field, store.size(), tensorScratch_[name]);
        return tensorScratch_[name];
    }
    /// Any per-particle array of the n owned particles followed by its ghosts' values.
    template <class T>
    const std::vector<T>& extend(const std::vector<T>& owned, std::vector<T>& scratch, Index n) const {
        if (!ghosts_.active()) return owned;
        ghosts_.extend(owned, n, scratch);
        return scratch;
    }
    /// Tensors of the owned particles followed by the ghosts' through their image maps.
    const std::vector<Tensor>& extendTensors(const std::vector<Tensor>& owned, std::vector<Tensor>& scratch,
                                             Index n) const {
        if (!ghosts_.active()) return owned;
        ghosts_.extendTensors(owned, n, scratch);
        return scratch;
    }

    /// The set (material) index of every particle and ghost.
    const std::vector<int>& setIndex(const ParticleStore<D>& store);
    /// The mass each neighbour brings to the pair sums: m_j, or in r-z the areal mass mu_j
    /// (the class description), refreshed; `x` and `h` with ghosts.
    const std::vector<Real>& pairMasses(const ParticleStore<D>& store, const std::vector<Vector>& x,
                                        const std::vector<Real>& h);
    /// r-z: the ring masses of the particles and ghosts, a ghost's 2 pi |r| times its areal mass
    /// (`mu` from pairMasses).
    const std::vector<Real>& ringMasses(const ParticleStore<D>& store, const std::vector<Vector>& x,
                                        const std::vector<Real>& h, const std::vector<Real>& mu);
    /// r-z: 1 / (2 pi r_i) of the owned particles, which turns a ring mass into i's areal weight.
    const std::vector<Real>& arealFactors(const ParticleStore<D>& store);

    /// The vector-lane pass over this list's cluster pairs (refreshed after each rebuild of the
    /// list), or null where the settings or the geometry leave every pass scalar (`vectorLanes
    /// off`, 1D, r-z); whether a pass's form has lanes its caller decides (LanePass).
    LanePass<D>* lanes(const ParticleStore<D>& store) {
        if (!lanesEnabled()) return nullptr;
        lanes_.refresh(list_, store.size(), list_.nParticles());
        return &lanes_;
    }
    bool lanesEnabled() const { return settings_.vectorLanes && D >= 2 && !axisymmetric_; }

    std::optional<Instability> instability() const { return instability_; }
    /// The neighbour counts of the owned particles at the last search: within the support and in
    /// the list, and the number of builds.
    std::string summary(const ParticleStore<D>& store, Real support) const;

private:
    Settings settings_;
    bool axisymmetric_;
    Real support_;
    NeighbourList<D> list_;
    NeighbourWatch watch_;
    GhostParticles<D> ghosts_;
    std::optional<Instability> instability_;
    std::vector<Vector> xAll_, vAll_;
    std::map<std::string, std::vector<Real>> scalarScratch_;
    std::map<std::string, std::vector<Tensor>> tensorScratch_;
    std::vector<int> setOwned_, setAll_;
    std::vector<Real> muOwned_, muAll_, ringAll_, arealFactor_;
    LanePass<D> lanes_;
};

extern template class PairContext<1>;
extern template class PairContext<2>;
extern template class PairContext<3>;

}  // namespace era
