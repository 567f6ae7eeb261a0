// SPDX-License-Identifier: GPL-3.0-or-later
// Symmetry and smoothness: W depends only on |r| and gradW is radial, gradW(xij) = -gradW(-xij),
// dW/dr(0) = 0 and gradW(0) = 0, dW/dr <= 0, W >= 0, and W, dW/dr (and f'', which the table
// relies on) are continuous at the spline knots and vanish continuously at the support.
#include "KernelTestSupport.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

using namespace era;
using namespace era::test;

namespace {

template <int D>
typename Dim<D>::Vector randomUnitVector(std::mt19937& rng) {
    std::normal_distribution<Real> normal;
    typename Dim<D>::Vector v;
    for (int a = 0; a < D; ++a) v[a] = normal(rng);
    return v.normalized();
}

TEST(KernelSymmetry, RadialAndAntisymmetricGradient) {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<Real> uniform(0, 1);
    const Real h = 0.21;
    for (const auto& name : kernelNames()) {
        const auto f = KernelFunction::New(name);
        forEachDim([&](auto d) {
            constexpr int D = decltype(d)::value;
            using Vector = typename Dim<D>::Vector;
            const Kernel<D> kernel(*f);
            const Real scale = std::abs(kernel.dWdr(0.5 * h, h)) + kernel.W0(h) / h;
            for (int k = 0; k < 200; ++k) {
                const Real r = uniform(rng) * 1.05 * kernel.support() * h;
                const Vector a = r * randomUnitVector<D>(rng), b = r * randomUnitVector<D>(rng);
                const Vector ga = kernel.gradW(a, a.norm(), h), gb = kernel.gradW(b, b.norm(), h);
                // W and |gradW| depend on |r| only (two directions, same length)
                EXPECT_NEAR(kernel.W(a.norm(), h), kernel.W(b.norm(), h), 1e-13 * kernel.W0(h));
                EXPECT_NEAR(ga.norm(), gb.norm(), 1e-13 * scale);
                // gradW is radial: along xij, with the sign of dW/dr
                EXPECT_NEAR(ga.dot(a), kernel.dWdr(a.norm(), h) * a.norm(), 1e-12 * scale * r);
                EXPECT_NEAR((ga - ga.dot(a) / (r * r) * a).norm(), 0, 1e-13 * scale);
                // antisymmetry, exact
                const Vector gMinus = kernel.gradW(-a, a.norm(), h);
                for (int c = 0; c < D; ++c) EXPECT_EQ(ga[c], -gMinus[c]);
            }
            // at r = 0
            EXPECT_EQ(kernel.dWdr(0, h), 0) << name << " D=" << D;
            EXPECT_TRUE(kernel.gradW(Vector::Zero(), 0, h).isZero(0)) << name << " D=" << D;
            Real w;
            Vector g;
            kernel.evaluate(Vector::Zero(), 0, h, w, g);
            EXPECT_EQ(w, kernel.W0(h));
            EXPECT_TRUE(g.isZero(0));
        });
    }
}

TEST(KernelSymmetry, PositiveAndMonotone) {
    const Real h = 1;
    for (const auto& name : kernelNames()) {
        const auto f = KernelFunction::New(name);
        forEachDim([&](auto d) {
            constexpr int D = decltype(d)::value;
            const Kernel<D> kernel(*f);
            const Real scale = std::abs(kernel.dWdr(0.7, h));
            for (int k = 0; k <= 10000; ++k) {
                const Real r = 1.02 * kernel.support() * k / 10000;
                Real w, dw;
                kernel.evaluate(r, h, w, dw);
                // to the table accuracy: near the support the Wendland C4 table (not exact there)
                // may be off by ~1e-14 of the maximum, of either sign
                ASSERT_GE(w, -1e-14 * kernel.W0(h)) << name << " D=" << D << " r=" << r;
                ASSERT_LE(dw, 1e-12 * scale) << name << " D=" << D << " r=" << r;
            }
        });
    }
}

TEST(KernelSymmetry, ContinuousAtKnotsAndSupport) {
    // One-sided values at distance eps from each knot and from the support. A jump of J in f
    // would show as J; a smooth f changes by ~ eps |f'| = 1e-10.
    const Real eps = 1e-10;
    for (const auto& name : kernelNames()) {
        const auto f = KernelFunction::New(name);
        for (int dim = 1; dim <= 3; ++dim) {
            const Real f0 = f->shape(0, dim), f2 = std::abs(f->shapeSecondDerivative(0, dim));
            std::vector<Real> points = f->knots();
            for (Real k : points) {
                EXPECT_NEAR(f->shape(k - eps, dim), f->shape(k + eps, dim), 1e-9 * f0) << name << " knot " << k;
                EXPECT_NEAR(f->shapeDerivative(k - eps, dim), f->shapeDerivative(k + eps, dim), 1e-9 * f0)
                    << name << " knot " << k;
                EXPECT_NEAR(f->shapeSecondDerivative(k - eps, dim), f->shapeSecondDerivative(k + eps, dim), 1e-8 * f2)
                    << name << " knot " << k;
            }
            const Real kappa = f->support();
            EXPECT_NEAR(f->shape(kappa - eps, dim), 0, 1e-12 * f0) << name;
            EXPECT_NEAR(f->shapeDerivative(kappa - eps, dim), 0, 1e-12 * f0) << name;
            EXPECT_NEAR(f->shapeSecondDerivative(kappa - eps, dim), 0, 1e-8 * f2) << name;
            EXPECT_EQ(f->shape(kappa, dim), 0) << name;
            EXPECT_EQ(f->shape(kappa + 1, dim), 0) << name;
            EXPECT_EQ(f->shapeDerivative(0, dim), 0) << name;
        }
        // the tabulated kernel: the same at the knots and at the support, W = 0 beyond
        forEachDim([&](auto d) {
            constexpr int D = decltype(d)::value;
            const Kernel<D> kernel(*f);
            const Real w0 = kernel.W0(1), dwScale = std::abs(kernel.dWdr(0.7, 1));
            std::vector<Real> points = f->knots();
            points.push_back(kernel.support());
            for (Real k : points) {
                EXPECT_NEAR(kernel.W(k - eps, 1), kernel.W(k + eps, 1), 1e-9 * w0) << name << " D=" << D;
                EXPECT_NEAR(kernel.dWdr(k - eps, 1), kernel.dWdr(k + eps, 1), 1e-9 * dwScale) << name << " D=" << D;
            }
            for (Real r : {kernel.support(), kernel.support() + 1e-12, 2 * kernel.support(), 1e30,
                           std::numeric_limits<Real>::infinity(), std::numeric_limits<Real>::quiet_NaN()}) {
                EXPECT_EQ(kernel.W(r, 1), 0) << name << " D=" << D << " r=" << r;
                EXPECT_EQ(kernel.dWdr(r, 1), 0) << name << " D=" << D << " r=" << r;
            }
        });
    }
}

}  // namespace
