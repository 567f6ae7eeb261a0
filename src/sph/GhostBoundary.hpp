// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   A boundary of the particle domain represented by ghost particles: images of the owned
///   particles near it, which carry their source's mass, density, pressure and smoothing length
///   and take part in every pair sum as neighbours (mirror particles, Libersky et al. 1993,
///   J. Comput. Phys. 109:67; Monaghan 2005, Rep. Prog. Phys. 68:1703, section 5.3).
///   Chosen by `type` in `boundaries` of constant/sphProperties:
///     symmetryPlane  mirror image across the plane through `point` with outward `normal` n:
///                    x' = x - 2 ((x - point).n) n,  v' = v - 2 (v.n) n
///     wall           the same reflecting wall; `slip no` mirrors the whole velocity (v' = -v), so
///                    that the artificial viscosity sees a no-slip wall
///     periodic       images shifted by -period beyond the plane through `origin + period` and by
///                    +period below the plane through `origin` (normal along `period`)
///   Each image is an affine map x' = R x + b, v' = Q v; the images of images (corners, edges)
///   come from applying the boundaries in turn to the ghosts already made (GhostParticles).
///   A particle that crossed a boundary is brought back once per step: reflected (mirror) or
///   wrapped (periodic).
///
/// Usage (constant/sphProperties)
///   boundaries
///   {
///       left   { type wall; point (-0.5 0 0) [m]; normal (-1 0 0); }
///       axis   { type symmetryPlane; point (0 0 0); normal (-1 0 0); }
///       tube   { type periodic; origin (0 0 0) [m]; period (0 0.1 0) [m]; }
///   }

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "core/Types.hpp"

#include <memory>
#include <string>
#include <vector>

namespace era {

/// An image x' = position x + shift, v' = velocity v.
template <int D>
struct ImageMap {
    using Vector = typename Dim<D>::Vector;
    using Tensor = typename Dim<D>::Tensor;
    Tensor position = Tensor::Identity();
    Vector shift = Vector::Zero();
    Tensor velocity = Tensor::Identity();

    Vector mapPosition(const Vector& x) const { return position * x + shift; }
    Vector mapVelocity(const Vector& v) const { return velocity * v; }
    /// A second-order tensor field (stress) through the position map's rotation or reflection:
    /// S' = R S R^T.
    Tensor mapTensor(const Tensor& s) const { return position * s * position.transpose(); }
    /// `this` applied after `first`.
    ImageMap after(const ImageMap& first) const {
        return {position * first.position, position * first.shift + shift, velocity * first.velocity};
    }
};

template <int D>
class GhostBoundary {
public:
    using Vector = typename Dim<D>::Vector;
    using Registry = era::Registry<GhostBoundary<D>, const std::string&, const Dictionary&>;
    static const char* familyName() { return "boundary"; }

    explicit GhostBoundary(std::string name) : name_(std::move(name)) {}
    virtual ~GhostBoundary() = default;

    /// Build the boundary `type` of `dict` (entry `name` of `boundaries`).
    static std::unique_ptr<GhostBoundary> New(const std::string& name, const Dictionary& dict);

    const std::string& name() const { return name_; }
    /// Append the images of a particle at x that lie within `reach` of the domain.
    virtual void images(const Vector& x, Real reach, std::vector<ImageMap<D>>& out) const = 0;
    /// Bring a particle that crossed the boundary back into the domain; true if it moved.
    virtual bool enforce(Vector& x, Vector& v) const = 0;
    /// Smallest distance between images this boundary can make (great for a mirror): a reach
    /// beyond it would need more than one image per particle.
    virtual Real period() const { return great; }

protected:
    /// A unit vector from the D components of `key` (the others must be zero).
    static Vector readDirection(const Dictionary& dict, const std::string& key);

private:
    std::string name_;
};

/// Mirror across a plane: `symmetryPlane`, and `wall` (with `slip yes|no`).
template <int D>
class MirrorBoundary final : public GhostBoundary<D> {
public:
    using Vector = typename Dim<D>::Vector;
    MirrorBoundary(const std::string& name, const Dictionary& dict);
    void images(const Vector& x, Real reach, std::vector<ImageMap<D>>& out) const override;
    bool enforce(Vector& x, Vector& v) const override;

private:
    Vector point_, normal_;
    ImageMap<D> image_;
};

/// Periodic pair of planes through `origin` and `origin + period`.
template <int D>
class PeriodicBoundary final : public GhostBoundary<D> {
public:
    using Vector = typename Dim<D>::Vector;
    PeriodicBoundary(const std::string& name, const Dictionary& dict);
    void images(const Vector& x, Real reach, std::vector<ImageMap<D>>& out) const override;
    bool enforce(Vector& x, Vector& v) const override;
    Real period() const override { return length_; }

private:
    Vector origin_, period_, direction_;
    Real length_ = 0;
};

}  // namespace era
