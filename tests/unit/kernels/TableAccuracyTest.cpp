// SPDX-License-Identifier: GPL-3.0-or-later
// The tabulated Kernel<D> against the analytic shapes: W and dW/dr agree to a measured bound
// relative to max |W| and max |dW/dr|, for every kernel and D; the interpolation error of the
// one non-polynomial-exact kernel (Wendland C4) falls as dq^6; the analytic derivatives that
// build the table agree with finite differences of the shape.
#include "KernelTestSupport.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace era;
using namespace era::test;

namespace {

struct TableError {
    Real w = 0;   ///< max |W - W_exact| / max |W_exact|
    Real dw = 0;  ///< max |dW - dW_exact| / max |dW_exact|
};

/// Errors on a dense, irregular sample of r over [0, 1.1 kappa h].
template <int D>
TableError tableError(const KernelFunction& f, const Kernel<D>& kernel, Real h) {
    const int samples = 40000;
    Real maxW = 0, maxDW = 0, errW = 0, errDW = 0;
    for (int k = 0; k <= samples; ++k) {
        // irrational stride: the samples fall everywhere inside the intervals, not on nodes
        const Real u = std::fmod(k * 0.6180339887498949, 1.0);
        const Real r = 1.1 * kernel.support() * h * (k == samples ? 1.0 / 1.1 : u);
        Real w, dw;
        kernel.evaluate(r, h, w, dw);
        const Real we = analyticW(f, D, r, h), dwe = analyticDWdr(f, D, r, h);
        maxW = std::max(maxW, std::abs(we));
        maxDW = std::max(maxDW, std::abs(dwe));
        errW = std::max(errW, std::abs(w - we));
        errDW = std::max(errDW, std::abs(dw - dwe));
        // the separate calls agree with evaluate() to the last bit
        EXPECT_EQ(w, kernel.W(r, h));
        EXPECT_EQ(dw, kernel.dWdr(r, h));
    }
    return {errW / maxW, errDW / maxDW};
}

TEST(KernelTable, MatchesAnalyticKernel) {
    const Real h = 0.013;
    for (const auto& name : kernelNames()) {
        const auto f = KernelFunction::New(name);
        forEachDim([&](auto d) {
            constexpr int D = decltype(d)::value;
            const Kernel<D> kernel(*f);
            const TableError e = tableError<D>(*f, kernel, h);
            std::printf("[ measured ] %-14s D=%d  %d intervals  error W / max W = %.2e  error dWdr / max|dWdr| = %.2e\n",
                        name.c_str(), D, kernel.intervals(), e.w, e.dw);
            // Measured with the default table (256 intervals, 258 for the quintic spline):
            // W <= 4.5e-15, dW/dr <= 5.6e-13 for the kernels whose pieces are polynomials of
            // degree <= 5 (interpolated exactly; this is rounding, amplified by 1/dq in dW/dr),
            // W <= 8.1e-15, dW/dr <= 2.7e-12 for Wendland C4. Asserted with margin; the target
            // was 1e-8.
            EXPECT_LT(e.w, 5e-14) << name << " D=" << D;
            EXPECT_LT(e.dw, 1e-11) << name << " D=" << D;
        });
    }
}

TEST(KernelTable, ErrorFallsAsSixthPowerOfSpacing) {
    // Quintic Hermite interpolation: error ~ dq^6 for W (and dq^5 for dW/dr) where the shape is
    // not a polynomial of degree <= 5 on an interval.
    const auto f = KernelFunction::New("wendlandC4");
    forEachDim([&](auto d) {
        constexpr int D = decltype(d)::value;
        const TableError coarse = tableError<D>(*f, Kernel<D>(*f, 16), 1.0);
        const TableError fine = tableError<D>(*f, Kernel<D>(*f, 32), 1.0);
        const Real orderW = std::log2(coarse.w / fine.w), orderDW = std::log2(coarse.dw / fine.dw);
        std::printf("[ measured ] wendlandC4 D=%d  order W %.2f  order dW %.2f\n", D, orderW, orderDW);
        EXPECT_GT(orderW, 5.5) << "D=" << D;
        EXPECT_GT(orderDW, 4.5) << "D=" << D;
    });
}

TEST(KernelTable, PolynomialKernelsAreExactOnACoarseTable) {
    // Knots on nodes + pieces of degree <= 5: even 6 intervals reproduce the kernel to rounding.
    for (const std::string name : {"cubicSpline", "quinticSpline", "wendlandC2"}) {
        const auto f = KernelFunction::New(name);
        forEachDim([&](auto d) {
            constexpr int D = decltype(d)::value;
            const Kernel<D> kernel(*f, 6);
            const TableError e = tableError<D>(*f, kernel, 1.0);
            EXPECT_LT(e.w, 1e-13) << name << " D=" << D;
            EXPECT_LT(e.dw, 1e-13) << name << " D=" << D;
        });
    }
}

TEST(KernelTable, NodesFallOnKnots) {
    // The quintic spline (knots 1, 2 on a support of 3) needs a multiple of 3 intervals.
    const auto quintic = KernelFunction::New("quinticSpline");
    EXPECT_EQ(Kernel<3>(*quintic, 256).intervals(), 258);
    EXPECT_EQ(Kernel<3>(*quintic, 7).intervals(), 9);
    const auto cubic = KernelFunction::New("cubicSpline");
    EXPECT_EQ(Kernel<2>(*cubic, 255).intervals(), 256);
    const auto wendland = KernelFunction::New("wendlandC2");
    EXPECT_EQ(Kernel<1>(*wendland, 255).intervals(), 255);
    EXPECT_THROW(Kernel<1>(*wendland, 0), Error);
}

TEST(KernelTable, ScalesWithSmoothingLength) {
    // W(r, h) = W(r/h, 1) / h^D and dW/dr(r, h) = dW/dr(r/h, 1) / h^(D+1).
    const auto f = KernelFunction::New("cubicSpline");
    const Kernel<3> kernel(*f);
    for (Real q : {0.0, 0.3, 0.99, 1.0, 1.7}) {
        const Real h = 2.5;
        EXPECT_NEAR(kernel.W(q * h, h), kernel.W(q, 1) / (h * h * h), 1e-15 * kernel.W(0, 1));
        EXPECT_NEAR(kernel.dWdr(q * h, h), kernel.dWdr(q, 1) / (h * h * h * h), 1e-15);
    }
}

TEST(KernelTable, CopiesShareTheTable) {
    const auto f = KernelFunction::New("wendlandC4");
    const Kernel<2> original(*f);
    const Kernel<2> copy = original;
    EXPECT_EQ(copy.name(), "wendlandC4");
    EXPECT_EQ(copy.intervals(), original.intervals());
    for (Real r : {0.0, 0.5, 1.3, 1.99, 2.0, 5.0}) {
        EXPECT_EQ(copy.W(r, 1), original.W(r, 1));
        EXPECT_EQ(copy.dWdr(r, 1), original.dWdr(r, 1));
    }
}

TEST(KernelShape, DerivativesMatchFiniteDifferences) {
    // The table is built from f, f', f''; check the analytic f' and f'' by central differences
    // (step 1e-5: truncation ~1e-10 * f''', rounding ~1e-11 * f / 1e-5).
    const Real step = 1e-5;
    for (const auto& name : kernelNames()) {
        const auto f = KernelFunction::New(name);
        for (int dim = 1; dim <= 3; ++dim) {
            Real scale1 = 0, scale2 = 0, err1 = 0, err2 = 0;
            for (int k = 1; k < 1000; ++k) {
                const Real q = f->support() * (k + 0.37) / 1000;
                const Real fd1 = (f->shape(q + step, dim) - f->shape(q - step, dim)) / (2 * step);
                const Real fd2 = (f->shapeDerivative(q + step, dim) - f->shapeDerivative(q - step, dim)) / (2 * step);
                scale1 = std::max(scale1, std::abs(f->shapeDerivative(q, dim)));
                scale2 = std::max(scale2, std::abs(f->shapeSecondDerivative(q, dim)));
                err1 = std::max(err1, std::abs(fd1 - f->shapeDerivative(q, dim)));
                err2 = std::max(err2, std::abs(fd2 - f->shapeSecondDerivative(q, dim)));
            }
            EXPECT_LT(err1 / scale1, 1e-8) << name << " D=" << dim;
            EXPECT_LT(err2 / scale2, 1e-8) << name << " D=" << dim;
        }
    }
}

TEST(KernelShape, WendlandFormDependsOnDimension) {
    // 1D uses phi_{1,k}, 2D/3D phi_{3,k} (Dehnen & Aly 2012 Table 1); shape(q) is the 2D/3D form.
    const Real q = 0.8, s = q / 2;
    const auto c2 = KernelFunction::New("wendlandC2");
    EXPECT_NEAR(c2->shape(q, 1), std::pow(1 - s, 3) * (1 + 3 * s), 1e-15);
    EXPECT_NEAR(c2->shape(q, 2), std::pow(1 - s, 4) * (1 + 4 * s), 1e-15);
    EXPECT_EQ(c2->shape(q), c2->shape(q, 3));
    const auto c4 = KernelFunction::New("wendlandC4");
    EXPECT_NEAR(c4->shape(q, 1), std::pow(1 - s, 5) * (1 + 5 * s + 8 * s * s), 1e-15);
    EXPECT_NEAR(c4->shape(q, 3), std::pow(1 - s, 6) * (1 + 6 * s + 35.0 / 3.0 * s * s), 1e-15);
    EXPECT_EQ(c4->shapeDerivative(q), c4->shapeDerivative(q, 2));
}

}  // namespace
