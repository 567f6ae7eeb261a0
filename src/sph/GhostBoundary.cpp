// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/GhostBoundary.hpp"

#include <cmath>

namespace era {

template <int D>
std::unique_ptr<GhostBoundary<D>> GhostBoundary<D>::New(const std::string& name, const Dictionary& dict) {
    return Registry::create(dict.get<std::string>("type"), dict.where("type"), name, dict);
}

template <int D>
typename GhostBoundary<D>::Vector GhostBoundary<D>::readDirection(const Dictionary& dict, const std::string& key) {
    const Vector3 full = dict.getVector(key, Dimensions::none());
    const Vector d = toDim<D>(full);
    if (!(d.norm() > 0) || (full - toVector3<D>(d)).norm() > 1e-12 * full.norm())
        throw Error(str() << "'" << key << "' must be a non-zero direction in the " << D
                          << " dimensions of the case (components beyond them zero), not (" << full.transpose() << ")",
                    dict.where(key));
    return d.normalized();
}

// ---- mirror --------------------------------------------------------------------------------

template <int D>
MirrorBoundary<D>::MirrorBoundary(const std::string& name, const Dictionary& dict)
    : GhostBoundary<D>(name),
      point_(toDim<D>(dict.getVector("point", Dimensions::length()))),
      normal_(GhostBoundary<D>::readDirection(dict, "normal")) {
    using Tensor = typename Dim<D>::Tensor;
    const Tensor reflect = Tensor::Identity() - 2 * normal_ * normal_.transpose();
    image_.position = reflect;
    image_.shift = 2 * point_.dot(normal_) * normal_;
    const bool slip = dict.get<std::string>("type") == "symmetryPlane" || dict.getSwitchOrDefault("slip", true);
    image_.velocity = slip ? reflect : Tensor(-Tensor::Identity());
}

template <int D>
void MirrorBoundary<D>::images(const Vector& x, Real reach, std::vector<ImageMap<D>>& out) const {
    const Real inside = -(x - point_).dot(normal_);  // distance into the domain
    if (inside < reach && inside > -reach) out.push_back(image_);
}

template <int D>
bool MirrorBoundary<D>::enforce(Vector& x, Vector& v) const {
    const Real outside = (x - point_).dot(normal_);
    if (outside <= 0) return false;
    x -= 2 * outside * normal_;
    const Real vn = v.dot(normal_);
    if (vn > 0) v -= 2 * vn * normal_;
    return true;
}

// ---- periodic ------------------------------------------------------------------------------

template <int D>
PeriodicBoundary<D>::PeriodicBoundary(const std::string& name, const Dictionary& dict)
    : GhostBoundary<D>(name),
      origin_(toDim<D>(dict.getVector("origin", Dimensions::length()))),
      period_(toDim<D>(dict.getVector("period", Dimensions::length()))) {
    const Vector3 full = dict.getVector("period", Dimensions::length());
    length_ = period_.norm();
    if (!(length_ > 0) || (full - toVector3<D>(period_)).norm() > 1e-12 * full.norm())
        throw Error(str() << "'period' must be a non-zero vector in the " << D
                          << " dimensions of the case (components beyond them zero), not (" << full.transpose() << ")",
                    dict.where("period"));
    direction_ = period_ / length_;
}

template <int D>
void PeriodicBoundary<D>::images(const Vector& x, Real reach, std::vector<ImageMap<D>>& out) const {
    const Real s = (x - origin_).dot(direction_);
    ImageMap<D> image;
    if (s < reach) {
        image.shift = period_;
        out.push_back(image);
    }
    if (s > length_ - reach) {
        image.shift = -period_;
        out.push_back(image);
    }
}

template <int D>
bool PeriodicBoundary<D>::enforce(Vector& x, Vector&) const {
    const Real s = (x - origin_).dot(direction_);
    if (s >= 0 && s < length_) return false;
    x -= std::floor(s / length_) * period_;
    return true;
}

template class GhostBoundary<1>;
template class GhostBoundary<2>;
template class GhostBoundary<3>;
template class MirrorBoundary<1>;
template class MirrorBoundary<2>;
template class MirrorBoundary<3>;
template class PeriodicBoundary<1>;
template class PeriodicBoundary<2>;
template class PeriodicBoundary<3>;

ERA_REGISTER_DIMS(GhostBoundary, MirrorBoundary, "symmetryPlane")
ERA_REGISTER_DIMS(GhostBoundary, MirrorBoundary, "wall")
ERA_REGISTER_DIMS(GhostBoundary, PeriodicBoundary, "periodic")

}  // namespace era
