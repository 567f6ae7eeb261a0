// SPDX-License-Identifier: GPL-3.0-or-later
// The r-z hoop strain rate of the continuity equation (Hydrodynamics `hoopRate`): the particle's
// own v_r/r, or its SPH interpolant sum_j V_j W_ij v_r,j/r_j. Inside a body the two agree; where
// the support is one-sided the interpolant, like the in-plane divergence, sees only a share of the
// rate, and a ring alone is compressed only at its self weight V_i W_ii of the local rate.

#include "HydroTestCase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace era;

namespace {

const char* hydro(const std::string& hoop) {
    static std::string text;
    text = "kernel wendlandC2; density continuity; smoothingLength constant; hoopRate " + hoop + ";";
    return text.c_str();
}

constexpr Real dx = 1.0 / 16;

/// A gas at rest in density and energy on an n_r x nz lattice of r-z cells (r from r0; with
/// nz = 16 z is periodic with period 1), moving with v = velocity(r): the rates of the
/// continuity equation.
template <class Velocity>
std::vector<Real> densityRates(const std::string& hoop, int nr, Real r0, Velocity velocity, int nz = 16) {
    era::testing::HydroTestCase<2> c(hydro(hoop), nz == 16 ? "z { type periodic; origin (0 0 0); period (0 1 0); }" : "",
                                     "axisymmetric", static_cast<Index>(nr) * nz);
    auto& store = c.store;
    for (Index i = 0; i < store.size(); ++i) {
        const Real r = r0 + (i % nr + 0.5) * dx, z = (i / nr + 0.5) * dx;
        store.vector("x")[i] = {r, z};
        store.vector("v")[i] = {velocity(r), 0};
        store.scalar("rho")[i] = 1;
        store.scalar("e")[i] = 2.5;
        store.scalar("h")[i] = 1.5 * dx;
        store.scalar("m")[i] = 2 * std::numbers::pi * r * dx * dx;
    }
    c.run({Stage::neighbours, Stage::density, Stage::equationOfState, Stage::forces});
    return store.scalar("drhodt");
}

}  // namespace

// v_r = a r (a uniform radial expansion from the axis, div v = 2a): inside the body, from the
// axis (its mirror ghosts) to 2h from the free edge, the interpolated hoop rate is the local one
// to the kernel's lattice error, so the continuity rates agree.
TEST(HoopRate, interpolatedAgreesWithTheLocalRateInsideABody) {
    const int nr = 16;
    const auto local = densityRates("local", nr, 0, [](Real r) { return 0.5 * r; });
    const auto interpolated = densityRates("interpolated", nr, 0, [](Real r) { return 0.5 * r; });
    Real largest = 0;
    for (Index i = 0; i < static_cast<Index>(local.size()); ++i) {
        if ((i % nr + 0.5) * dx > 1 - 3 * 1.5 * dx) continue;  // within 2h of the free edge at r = 1
        largest = std::max(largest, std::abs(interpolated[i] - local[i]) / std::abs(local[i]));
    }
    EXPECT_LT(largest, 0.02);  // measured 0.6 %
}

// A shell r in [0.5, 1] expanding as v_r = a r (div v = 2a: a in the plane, a from the hoop).
// At its inner free surface the SPH in-plane divergence sees half of a (its support is one-sided);
// the interpolated hoop rate sees three quarters, the local one all of it: the surplus over the
// divergence, which compresses a converging free surface, is halved.
TEST(HoopRate, aFreeSurfaceSeesAShareOfEachRate) {
    const int nr = 8;
    const Real a = 0.5;
    const auto local = densityRates("local", nr, 0.5, [a](Real r) { return a * r; });
    const auto interpolated = densityRates("interpolated", nr, 0.5, [a](Real r) { return a * r; });
    const Index surface = 0, inside = 3;  // the first column (r = 0.53), and the fourth
    // drho/dt = -rho (div_plane + hoop), rho = 1, the local hoop rate = a
    const Real plane = -local[surface] - a;
    const Real hoop = -interpolated[surface] - plane;
    EXPECT_NEAR(plane / a, 0.50, 0.02);  // measured 0.499
    EXPECT_NEAR(hoop / a, 0.75, 0.02);   // measured 0.752
    EXPECT_NEAR((-interpolated[inside] - (-local[inside] - a)) / a, 1, 0.02);  // measured 1.005
}

// One ring alone, converging: no neighbours, so no in-plane divergence, and with the local rate
// its density grows as 1/r without bound; the interpolant keeps only its self weight V_i W_ii.
TEST(HoopRate, aLoneRingIsCompressedAtItsSelfWeight) {
    const Real r0 = 0.5, r = r0 + 0.5 * dx;  // the ring's cell [r0, r0 + dx)
    const Real selfWeight = dx * dx * 7 / (4 * std::numbers::pi * std::pow(1.5 * dx, 2));  // V W(0), Wendland C2 in 2D
    const auto converging = [](Real) { return -1.0; };
    EXPECT_NEAR(densityRates("local", 1, r0, converging, 1)[0], 1 / r, 1e-12);
    EXPECT_NEAR(densityRates("interpolated", 1, r0, converging, 1)[0], selfWeight / r, 1e-12);
}

TEST(HoopRate, planarCaseRefusesIt) {
    try {
        era::testing::HydroTestCase<2> c(hydro("interpolated"), "", "planar", 1);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("hoopRate is for geometry axisymmetric only"), std::string::npos);
    }
}
