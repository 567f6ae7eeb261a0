// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The ghost particles of a set of boundaries (GhostBoundary): which owned particle each ghost
///   images and how. Ghosts follow the owned particles in the arrays the pair loops read
///   (owned [0, n), ghosts [n, n + ghosts)), so a neighbour j >= n is a ghost. The ghost list is
///   chosen when the neighbour list is built: every image within `reach` (the neighbour list's
///   cut-off, support x max h + skin) of the domain, the boundaries applied in turn to the owned
///   particles and to the ghosts already made, so that two planes meeting at a corner also make
///   the corner's images. Between builds the ghosts keep their sources and follow them.
///
///   A field with ghosts is the owned values followed by each ghost's source value (positions and
///   velocities through the ghost's image map).

#include "sph/GhostBoundary.hpp"

#include <memory>
#include <vector>

namespace era {

template <int D>
class GhostParticles {
public:
    using Vector = typename Dim<D>::Vector;

    GhostParticles() = default;
    /// The boundaries of `boundaries` (a dictionary of boundary dictionaries), if any.
    explicit GhostParticles(const Dictionary* boundaries);

    void add(std::unique_ptr<GhostBoundary<D>> boundary) { boundaries_.push_back(std::move(boundary)); }
    bool active() const { return !boundaries_.empty(); }
    const std::vector<std::unique_ptr<GhostBoundary<D>>>& boundaries() const { return boundaries_; }

    /// Bring owned particles that crossed a boundary back into the domain; returns how many moved.
    Index enforce(std::vector<Vector>& x, std::vector<Vector>& v) const;
    /// Choose the ghosts of the n owned particles at x.
    void build(const std::vector<Vector>& x, Index n, Real reach);

    Index size() const { return static_cast<Index>(source_.size()); }
    const std::vector<Index>& sources() const { return source_; }
    const std::vector<ImageMap<D>>& maps() const { return map_; }

    /// Owned values [0, n) of `field` followed by each ghost's source value, into `out`.
    template <class T>
    void extend(const std::vector<T>& field, Index n, std::vector<T>& out) const {
        out.resize(static_cast<std::size_t>(n + size()));
        std::copy(field.begin(), field.begin() + n, out.begin());
        for (Index g = 0; g < size(); ++g) out[n + g] = field[source_[g]];
    }
    void extendPositions(const std::vector<Vector>& x, Index n, std::vector<Vector>& out) const;
    void extendVelocities(const std::vector<Vector>& v, Index n, std::vector<Vector>& out) const;
    /// Tensors (stress) with ghosts: each ghost's source tensor through its image map, R S R^T.
    void extendTensors(const std::vector<typename Dim<D>::Tensor>& s, Index n,
                       std::vector<typename Dim<D>::Tensor>& out) const;

private:
    std::vector<std::unique_ptr<GhostBoundary<D>>> boundaries_;
    std::vector<Index> source_;       ///< owned particle each ghost images
    std::vector<ImageMap<D>> map_;    ///< and how
};

}  // namespace era
