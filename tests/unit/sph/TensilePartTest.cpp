// SPDX-License-Identifier: GPL-3.0-or-later
// The closed-form tensile part (Sylvester's projectors) against the eigen-decomposition it
// replaces, V diag(max(sigma_a, 0)) V^T with Eigen's iterative SelfAdjointEigenSolver: random
// symmetric tensors of every sign pattern, and the degenerate ones (two or three equal principal
// values, a zero value, a pure shear).

#include "sph/TensilePart.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <random>

using namespace era;

namespace {

template <int D>
typename Dim<D>::Tensor byEigenvectors(const typename Dim<D>::Tensor& sigma) {
    using Tensor = typename Dim<D>::Tensor;
    Eigen::SelfAdjointEigenSolver<Tensor> solver(sigma);
    Tensor r = Tensor::Zero();
    for (int a = 0; a < D; ++a) r(a, a) = std::max<Real>(solver.eigenvalues()[a], 0);
    return solver.eigenvectors() * r * solver.eigenvectors().transpose();
}

/// A rotation of the principal values `values` (random orthogonal Q: Q diag Q^T).
template <int D>
typename Dim<D>::Tensor rotated(const typename Dim<D>::Vector& values, std::mt19937& random) {
    using Tensor = typename Dim<D>::Tensor;
    std::normal_distribution<Real> normal;
    Tensor a;
    for (int i = 0; i < D; ++i)
        for (int j = 0; j < D; ++j) a(i, j) = normal(random);
    const Tensor q = Eigen::HouseholderQR<Tensor>(a).householderQ();
    Tensor s = q * values.asDiagonal() * q.transpose();
    return 0.5 * (s + s.transpose());
}

template <int D>
void expectAgreement(const typename Dim<D>::Tensor& sigma, Real tolerance) {
    const Real scale = std::max<Real>(sigma.norm(), 1e-300);
    const auto closed = tensilePart<D>(sigma);
    EXPECT_LE((closed - byEigenvectors<D>(sigma)).norm() / scale, tolerance) << "sigma =\n" << sigma;
}

template <int D>
void randomTensors() {
    std::mt19937 random(D);
    std::uniform_real_distribution<Real> unit(-1, 1);
    using Vector = typename Dim<D>::Vector;
    for (int k = 0; k < 2000; ++k) {
        Vector values;
        for (int a = 0; a < D; ++a) values[a] = unit(random);
        const Real shift = unit(random);  // every sign pattern, from all negative to all positive
        values.array() += shift;
        expectAgreement<D>(1e9 * rotated<D>(values, random), 1e-13);
    }
    // degenerate: equal principal values of either sign, a zero value, a pure shear
    const Real cases[][3] = {{1, 1, 1}, {-1, -1, -1}, {1, 1, -2}, {-1, -1, 2}, {0, 1, -1},
                             {0, 0, 1}, {0, 0, -1}, {1e-12, -1, -1}, {1, 1, 1e-12}, {0, 0, 0}};
    for (const auto& c : cases)
        for (int k = 0; k < 20; ++k) {
            Vector values;
            for (int a = 0; a < D; ++a) values[a] = c[a];
            expectAgreement<D>(3e8 * rotated<D>(values, random), 1e-12);
        }
}

}  // namespace

TEST(TensilePart, AgreesWithTheEigenDecomposition2D) { randomTensors<2>(); }
TEST(TensilePart, AgreesWithTheEigenDecomposition3D) { randomTensors<3>(); }

TEST(TensilePart, AllPositiveIsTheTensorNoneIsZero) {
    Dim<3>::Tensor s;
    s << 3, 1, 0, 1, 2, 0.5, 0, 0.5, 4;
    EXPECT_EQ(tensilePart<3>(s), s);
    EXPECT_EQ(tensilePart<3>(Dim<3>::Tensor(-s)), Dim<3>::Tensor::Zero());
    Dim<2>::Tensor t;
    t << 2, 1, 1, 3;
    EXPECT_EQ(tensilePart<2>(t), t);
    EXPECT_EQ(tensilePart<2>(Dim<2>::Tensor(-t)), Dim<2>::Tensor::Zero());
    Dim<1>::Tensor u;
    u << -2;
    EXPECT_EQ(tensilePart<1>(u)(0, 0), 0);
}
