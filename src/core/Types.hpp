// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Basic numeric types of eraSPH: `Real`, `Index`, and `Dim<D>` with the fixed-size Eigen
///   vector and tensor types of dimension D (1, 2 or 3). Dictionaries and files always carry
///   3-component vectors (OpenFOAM's `vector`); `toDim`/`toVector3` convert at the boundary.

#include <Eigen/Core>
#include <cstdint>
#include <limits>

namespace era {

using Real = double;
using Index = std::int64_t;
using Vector3 = Eigen::Matrix<Real, 3, 1>;

template <int D>
struct Dim {
    static_assert(D >= 1 && D <= 3, "eraSPH supports dimensions 1, 2 and 3");
    static constexpr int dim = D;
    using Vector = Eigen::Matrix<Real, D, 1>;
    using Tensor = Eigen::Matrix<Real, D, D>;
};

/// First D components of a 3-vector.
template <int D>
inline typename Dim<D>::Vector toDim(const Vector3& v) {
    return v.template head<D>();
}

/// A D-vector padded with zeros to 3 components.
template <int D>
inline Vector3 toVector3(const typename Dim<D>::Vector& v) {
    Vector3 out = Vector3::Zero();
    out.template head<D>() = v;
    return out;
}

constexpr Real great = 1e300;   ///< OpenFOAM's vGreat: the "not found" sentinel of probes
constexpr Real small = 1e-300;

}  // namespace era
