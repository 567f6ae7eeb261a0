// SPDX-License-Identifier: GPL-3.0-or-later
// Consistency on a Cartesian lattice of spacing dx, h = 1.2 dx and 1.5 dx, at an interior
// particle i (all neighbours present), V_j = dx^D:
//   sum_j V_j W_ij ~ 1
//   sum_j V_j (x_j - x_i) (x) gradW_ij ~ I   with gradW_ij = grad_i W(|x_i - x_j|) = gradW(x_i - x_j),
//     i.e. sum_j V_j x_ij (x) gradW_ij ~ -I  (x_ij = x_i - x_j)
//   sum_j V_j gradW_ij = 0   (exactly, by the lattice's symmetry; to rounding)
#include "KernelTestSupport.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

using namespace era;
using namespace era::test;

namespace {

struct LatticeSums {
    Real density = 0;   ///< |sum V W - 1|
    Real gradient = 0;  ///< max_ab |sum V (x_j - x_i)_a gradW_b - delta_ab|
    Real gradSum = 0;   ///< max_a |sum V gradW_a| * h  (made dimensionless)
};

template <int D>
LatticeSums latticeSums(const Kernel<D>& kernel, Real dx, Real hOverDx) {
    using Vector = typename Dim<D>::Vector;
    using Tensor = typename Dim<D>::Tensor;
    const Real h = hOverDx * dx, volume = std::pow(dx, D);
    const int n = static_cast<int>(std::ceil(kernel.support() * hOverDx)) + 1;
    const Vector xi = Vector::Constant(0.3);  // the lattice is not centred on the origin
    Real sumW = 0;
    Tensor sumGrad = Tensor::Zero();
    Vector sumGradW = Vector::Zero();
    int index[3] = {-n, D > 1 ? -n : 0, D > 2 ? -n : 0};
    while (true) {
        Vector offset;
        for (int a = 0; a < D; ++a) offset[a] = index[a] * dx;
        const Vector xj = xi + offset;
        const Vector xij = xi - xj;
        const Real r = xij.norm();
        sumW += volume * kernel.W(r, h);
        const Vector g = kernel.gradW(xij, r, h);
        sumGrad += volume * (xj - xi) * g.transpose();
        sumGradW += volume * g;
        int a = 0;  // odometer over the (2n+1)^D lattice points
        while (a < D && ++index[a] > n) index[a++] = -n;
        if (a == D) break;
    }
    return {std::abs(sumW - 1), (sumGrad - Tensor::Identity()).cwiseAbs().maxCoeff(), sumGradW.cwiseAbs().maxCoeff() * h};
}

TEST(KernelLattice, ConsistencyAtAnInteriorParticle) {
    // Bounds: 1.5 x the errors measured (printed below), rounded up. They are properties of the
    // kernels at these h/dx, not of the implementation (the lattice sum of W is the kernel's
    // Fourier transform summed over the reciprocal lattice; Dehnen & Aly 2012 sec. 3); a wrong
    // sigma_D or a sign error in gradW would show as an O(1) error.
    struct Bound {
        Real density, gradient;
    };
    const std::map<std::pair<std::string, double>, std::array<Bound, 3>> bounds{
        // kernel, h/dx -> {sum W, gradient} bounds for D = 1, 2, 3 (1.5 x the measured error)
        {{"cubicSpline", 1.2}, {{{2.7e-3, 3.4e-2}, {3.7e-4, 1.4e-2}, {1.3e-3, 2.8e-2}}}},
        {{"cubicSpline", 1.5}, {{{6.2e-3, 1.9e-2}, {5.2e-3, 1.1e-2}, {2.7e-3, 1.6e-2}}}},
        {{"quinticSpline", 1.2}, {{{5.7e-5, 1.3e-3}, {8.5e-5, 9.3e-4}, {9.4e-6, 1.4e-3}}}},
        {{"quinticSpline", 1.5}, {{{2.8e-4, 1.4e-3}, {2.4e-4, 2.4e-4}, {1.2e-4, 6.3e-4}}}},
        {{"wendlandC2", 1.2}, {{{4.5e-3, 3.1e-2}, {2.7e-2, 5.5e-2}, {2.7e-2, 2.3e-2}}}},
        {{"wendlandC2", 1.5}, {{{4.7e-3, 1.9e-2}, {7.8e-3, 3.9e-3}, {4.8e-3, 9.3e-4}}}},
        {{"wendlandC4", 1.2}, {{{6.5e-3, 3.2e-2}, {2.0e-2, 3.4e-2}, {2.1e-2, 2.4e-2}}}},
        {{"wendlandC4", 1.5}, {{{1.1e-3, 2.1e-3}, {4.5e-3, 1.5e-2}, {4.4e-3, 1.1e-2}}}},
    };
    const Real dx = 0.01;
    for (const auto& name : kernelNames()) {
        const auto f = KernelFunction::New(name);
        for (Real hOverDx : {1.2, 1.5}) {
            forEachDim([&](auto d) {
                constexpr int D = decltype(d)::value;
                const Kernel<D> kernel(*f);
                const LatticeSums s = latticeSums<D>(kernel, dx, hOverDx);
                std::printf("[ measured ] %-14s h/dx=%.1f D=%d  |sum VW - 1| = %.2e  |sum V dx (x) gradW - I| = %.2e"
                            "  |sum V gradW| h = %.1e\n",
                            name.c_str(), hOverDx, D, s.density, s.gradient, s.gradSum);
                const Bound& b = bounds.at({name, hOverDx})[D - 1];
                EXPECT_LT(s.density, b.density) << name << " h/dx=" << hOverDx << " D=" << D;
                EXPECT_LT(s.gradient, b.gradient) << name << " h/dx=" << hOverDx << " D=" << D;
                EXPECT_LT(s.gradSum, 1e-12) << name << " h/dx=" << hOverDx << " D=" << D;
            });
        }
    }
}

}  // namespace
