// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/GhostParticles.hpp"

namespace era {

template <int D>
GhostParticles<D>::GhostParticles(const Dictionary* boundaries) {
    if (!boundaries) return;
    for (const auto& key : boundaries->keys()) {
        if (!boundaries->isDict(key))
            throw Error(str() << "Entry '" << key
                              << "' of 'boundaries' must be a boundary dictionary { type wall|symmetryPlane|periodic; ... }",
                        boundaries->where(key));
        add(GhostBoundary<D>::New(key, boundaries->subDict(key)));
    }
}

template <int D>
Index GhostParticles<D>::enforce(std::vector<Vector>& x, std::vector<Vector>& v) const {
    Index moved = 0;
    const Index n = static_cast<Index>(x.size());
    for (const auto& b : boundaries_)
        for (Index i = 0; i < n; ++i) moved += b->enforce(x[i], v[i]) ? 1 : 0;
    return moved;
}

template <int D>
void GhostParticles<D>::build(const std::vector<Vector>& x, Index n, Real reach) {
    source_.clear();
    map_.clear();
    std::vector<ImageMap<D>> images;
    for (const auto& b : boundaries_) {
        if (reach > b->period())
            throw Error(str() << "boundary '" << b->name() << "': its period " << b->period()
                              << " m is shorter than the interaction reach " << reach
                              << " m (kernel support x largest h + skin); make the periodic domain longer or h smaller");
        // Images of the owned particles, then of the ghosts made by the boundaries before this one.
        const Index ghostsBefore = size();
        for (Index c = 0; c < n + ghostsBefore; ++c) {
            const bool owned = c < n;
            const Index src = owned ? c : source_[c - n];
            const ImageMap<D> first = owned ? ImageMap<D>{} : map_[c - n];
            images.clear();
            b->images(first.mapPosition(x[src]), reach, images);
            for (const auto& image : images) {
                source_.push_back(src);
                map_.push_back(image.after(first));
            }
        }
    }
}

template <int D>
void GhostParticles<D>::extendPositions(const std::vector<Vector>& x, Index n, std::vector<Vector>& out) const {
    out.resize(static_cast<std::size_t>(n + size()));
    std::copy(x.begin(), x.begin() + n, out.begin());
    for (Index g = 0; g < size(); ++g) out[n + g] = map_[g].mapPosition(x[source_[g]]);
}

template <int D>
void GhostParticles<D>::extendVelocities(const std::vector<Vector>& v, Index n, std::vector<Vector>& out) const {
    out.resize(static_cast<std::size_t>(n + size()));
    std::copy(v.begin(), v.begin() + n, out.begin());
    for (Index g = 0; g < size(); ++g) out[n + g] = map_[g].mapVelocity(v[source_[g]]);
}

template <int D>
void GhostParticles<D>::extendTensors(const std::vector<typename Dim<D>::Tensor>& s, Index n,
                                      std::vector<typename Dim<D>::Tensor>& out) const {
    out.resize(static_cast<std::size_t>(n + size()));
    std::copy(s.begin(), s.begin() + n, out.begin());
    for (Index g = 0; g < size(); ++g) out[n + g] = map_[g].mapTensor(s[source_[g]]);
}

template class GhostParticles<1>;
template class GhostParticles<2>;
template class GhostParticles<3>;

}  // namespace era
