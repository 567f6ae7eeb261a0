// SPDX-License-Identifier: GPL-3.0-or-later
// Normalisation: sigma_D against the published constants, and int W dV = 1 over the support by
// radial quadrature, for the tabulated and the analytic kernel, every kernel and D.
#include "KernelTestSupport.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace era;
using namespace era::test;
using std::numbers::pi;

namespace {

TEST(KernelNormalisation, LiteratureConstants) {
    // Monaghan & Lattanzio 1985; Morris 1996; Dehnen & Aly 2012 Table 1 (C / 2^D for H = 2h).
    const std::map<std::string, std::array<Real, 3>> published{
        {"cubicSpline", {2.0 / 3.0, 10.0 / (7 * pi), 1 / pi}},
        {"quinticSpline", {1.0 / 120.0, 7.0 / (478 * pi), 1.0 / (120 * pi)}},
        {"wendlandC2", {5.0 / 8.0, 7.0 / (4 * pi), 21.0 / (16 * pi)}},
        {"wendlandC4", {3.0 / 4.0, 9.0 / (4 * pi), 495.0 / (256 * pi)}},
    };
    for (const auto& name : kernelNames()) {
        const auto f = KernelFunction::New(name);
        for (int dim = 1; dim <= 3; ++dim) {
            const Real expected = published.at(name)[dim - 1];
            EXPECT_NEAR(f->normalisation(dim), expected, 1e-14 * expected) << name << " D=" << dim;
        }
    }
}

TEST(KernelNormalisation, UnsupportedDimensionIsAnError) {
    for (const auto& name : kernelNames()) {
        const auto f = KernelFunction::New(name);
        for (int dim : {0, 4}) {
            try {
                f->normalisation(dim);
                ADD_FAILURE() << name << " accepted dimension " << dim;
            } catch (const Error& e) {
                EXPECT_NE(e.message().find("dimension " + std::to_string(dim)), std::string::npos) << e.message();
                EXPECT_NE(e.message().find("3(1 2 3)"), std::string::npos) << e.message();
            }
        }
    }
}

TEST(KernelNormalisation, RadialIntegralOfWIsOne) {
    const Real h = 0.37;  // not 1, so that the 1/h^D scaling is part of the check
    for (const auto& name : kernelNames()) {
        const auto f = KernelFunction::New(name);
        forEachDim([&](auto d) {
            constexpr int D = decltype(d)::value;
            const Kernel<D> kernel(*f);
            const Real rMax = kernel.support() * h;
            const auto integrand = [&](Real r) { return unitSphereSurface(D) * std::pow(r, D - 1) * kernel.W(r, h); };
            const auto exact = [&](Real r) {
                return unitSphereSurface(D) * std::pow(r, D - 1) * analyticW(*f, D, r, h);
            };
            const Real tabulated = simpson(integrand, 0, rMax, 6000);
            const Real analytic = simpson(exact, 0, rMax, 6000);
            EXPECT_NEAR(tabulated, 1, 1e-8) << name << " D=" << D;
            EXPECT_NEAR(analytic, 1, 1e-8) << name << " D=" << D;
            // The self contribution is the value at r = 0.
            EXPECT_NEAR(kernel.W0(h), analyticW(*f, D, 0, h), 1e-14 * kernel.W0(h)) << name << " D=" << D;
            EXPECT_EQ(kernel.W0(h), kernel.W(0, h)) << name << " D=" << D;
        });
    }
}

}  // namespace
