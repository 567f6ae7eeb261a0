// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/SedovExact.hpp"

#include "core/Error.hpp"
#include "postProcessing/ExactNumerics.hpp"

#include <cmath>
#include <limits>

namespace era {

namespace {
constexpr Real pi = 3.14159265358979323846;
}

SedovExact::SedovExact(int geometry, Real gamma) : j_(geometry), gamma_(gamma) {
    if (j_ < 1 || j_ > 3)
        throw Error(str() << "Sedov solution: geometry must be 1 (planar), 2 (cylindrical) or 3 (spherical), found "
                          << j_);
    if (!(gamma_ > 1) || !std::isfinite(gamma_))
        throw Error(str() << "Sedov solution: gamma must be > 1, found " << gamma_);
    if (j_ == 3 && gamma_ >= 7 - 1e-6)
        throw Error(str() << "Sedov solution: spherical blasts with gamma >= 7 (found " << gamma_
                          << ") have a vacuum core (Kamm & Timmes' vacuum/singular cases), which is not supported; "
                          << "the supported range is 1 < gamma < 7 for spherical, gamma > 1 for planar and cylindrical");
    const Real g = gamma_, j = j_;
    special_ = std::abs(g - 2) < 1e-8;
    // Kamm & Timmes eqs. 33-37 (w = 0).
    a_ = 0.25 * (j + 2) * (g + 1);
    b_ = (g + 1) / (g - 1);
    c_ = 0.5 * (j + 2) * g;
    d_ = (j + 2) * (g + 1) / ((j + 2) * (g + 1) - 2 * (2 + j * (g - 1)));
    e_ = 0.5 * (2 + j * (g - 1));
    // Eqs. 42-47.
    a0_ = 2 / (j + 2);
    a2_ = -(g - 1) / (2 * (g - 1) + j);
    a1_ = (j + 2) * g / (2 + j * (g - 1)) * (2 * j * (2 - g) / (g * (j + 2) * (j + 2)) - a2_);
    a3_ = j / (2 * (g - 1) + j);
    a4_ = special_ ? 0 : (j + 2) * a1_ / (2 - g);
    a5_ = special_ ? 0 : -2 / (2 - g);

    // The centre (V -> V0 = 1/c): x1, x3, x4 must stay positive there for the standard solution.
    const Real V0 = 1 / c_;
    const Real x1c = a_ * V0, x3c = d_ * (1 - e_ * V0), x4c = b_ * (1 - c_ * V0 / g);
    if (!(x1c > 0 && x4c > 0 && (special_ || x3c > 0)))
        throw Error(str() << "Sedov solution: gamma " << g << " in geometry " << j_
                          << " is outside the standard (no vacuum) case");
    lnLambdaCentre_ = -a0_ * std::log(x1c) - a1_ * std::log(special_ ? x4c : x3c);

    // Energy integrals over q = ln x2 (Kamm & Timmes eqs. 56-57 with dlambda = lambda dlnlambda/dq dq),
    // cut where lambda^j < 1e-18: the rest contributes below double precision.
    const Real qMin = solveQ(std::log(1e-18) / j);
    // Near gamma = 2 the exponents a4, a5 ~ 1/(2 - gamma) amplify rounding: loosen the tolerance to
    // what the integrand can deliver.
    const Real relTol = special_ ? 1e-12 : std::max(1e-12, 1e-14 / std::abs(2 - g));
    const Real z = 8 / ((j + 2) * (j + 2) * (g + 1));
    J1_ = exactIntegrate(
        [&](Real q) {
            const Logs L = evaluate(q);
            return std::exp((j + 2) * L.lnLambda + L.lnG) * L.dlnLambda * b_ * L.V * L.V;
        },
        qMin, 0, relTol);
    J2_ = exactIntegrate(
        [&](Real q) {
            const Logs L = evaluate(q);
            return std::exp(j * L.lnLambda + L.lnH) * L.dlnLambda * z;
        },
        qMin, 0, relTol);
    alpha_ = j_ == 1 ? 0.5 * J1_ + J2_ / (g - 1) : (j - 1) * pi * (J1_ + 2 * J2_ / (g - 1));
}

SedovExact::Logs SedovExact::evaluate(Real q) const {
    const Real g = gamma_;
    const Real x2 = std::exp(q);
    const Real V = (1 + x2 / b_) / c_;
    const Real dVdq = x2 / (b_ * c_);
    const Real x1 = a_ * V;
    const Real y3 = 1 - e_ * V, y4 = 1 - c_ * V / g;  // x3 = d y3, x4 = b y4
    const Real lnx1 = std::log(x1), lnx3 = std::log(d_ * y3), lnx4 = std::log(b_ * y4);
    Logs L;
    L.V = V;
    if (!special_) {
        L.lnLambda = -a0_ * lnx1 - a2_ * q - a1_ * lnx3;
        L.dlnLambda = (-a0_ / V + a1_ * e_ / y3) * dVdq - a2_;
        L.lnG = a3_ * q + a4_ * lnx3 + a5_ * lnx4;
        L.lnH = a0_ * j_ * lnx1 + (a4_ - 2 * a1_) * lnx3 + (1 + a5_) * lnx4;
    } else {
        // omega3 singular case, Kamm & Timmes eqs. 23-25 (as in ExactPack).
        const Real beta0 = 1 / (2 * e_);
        const Real pp2 = 1 - 4 * beta0;
        const Real c6 = 0.5 * (g + 1);
        const Real pp3 = -j_ * g * (g + 1) * beta0 * (1 - x1) / (c6 - x1);
        const Real pp4 = 2 * (j_ * (g - 1) - g) * beta0;
        L.lnLambda = -a0_ * lnx1 - a2_ * q - a1_ * lnx4;
        L.dlnLambda = (-a0_ / V + a1_ * (c_ / g) / y4) * dVdq - a2_;
        L.lnG = a3_ * q + pp2 * lnx4 + pp3;
        L.lnH = a0_ * j_ * lnx1 + pp4 * lnx4 + pp3;
    }
    L.lnF = lnx1 + L.lnLambda;
    return L;
}

Real SedovExact::solveQ(Real lnLambda) const {
    if (lnLambda >= 0) return 0;
    auto F = [&](Real q) { return evaluate(q).lnLambda - lnLambda; };
    // ln lambda ~ lnLambdaCentre - a2 q near the centre (-a2 > 0): start below that estimate.
    Real lo = std::min(Real(0), (lnLambda - lnLambdaCentre_) / (-a2_)) - 1;
    for (int k = 0; F(lo) > 0; ++k) {
        lo = 2 * lo - 1;
        if (k > 60) throw Error(str() << "Sedov solution: cannot bracket lambda = exp(" << lnLambda << ")");
    }
    return exactBrentRoot(F, lo, 0, 1e-14);
}

Real SedovExact::xi0() const { return std::pow(alpha_, -1.0 / (j_ + 2)); }

Real SedovExact::shockRadius(Real energy, Real rho0, Real t) const {
    if (!(energy > 0) || !(rho0 > 0))
        throw Error(str() << "Sedov solution: energy and rho0 must be > 0, found " << energy << " and " << rho0);
    if (t <= 0) return 0;
    return std::pow(energy * t * t / (alpha_ * rho0), 1.0 / (j_ + 2));
}

Real SedovExact::shockSpeed(Real energy, Real rho0, Real t) const {
    if (t <= 0) return std::numeric_limits<Real>::infinity();
    return 2 * shockRadius(energy, rho0, t) / ((j_ + 2) * t);
}

SedovExact::Similarity SedovExact::similarity(Real lambda) const {
    if (!(lambda >= 0 && lambda <= 1))
        throw Error(str() << "Sedov solution: lambda = r/R must be in [0, 1], found " << lambda);
    Similarity s;
    s.lambda = lambda;
    if (lambda == 0) {  // the centre: the limit q -> -inf
        const Logs L = evaluate(-std::numeric_limits<Real>::max() / 4);
        s.V = 1 / c_;
        s.f = 0;
        s.g = 0;
        s.h = std::exp(L.lnH);
        return s;
    }
    const Real q = solveQ(std::log(lambda));
    const Logs L = evaluate(q);
    s.V = L.V;
    s.f = std::exp(L.lnF);
    s.g = std::exp(L.lnG);
    s.h = std::exp(L.lnH);
    return s;
}

ExactState SedovExact::state(Real r, Real t, Real energy, Real rho0) const {
    const Real R = shockRadius(energy, rho0, t);
    ExactState s;
    s.rho = rho0;
    if (t <= 0 || r > R) return s;
    if (!(r >= 0)) throw Error(str() << "Sedov solution: the radius must be >= 0, found " << r);
    const Similarity sim = similarity(r / R);
    const Real Rdot = 2 * R / ((j_ + 2) * t);
    s.rho = postShockDensity(rho0) * sim.g;
    s.u = 2 * Rdot / (gamma_ + 1) * sim.f;
    s.p = 2 * rho0 * Rdot * Rdot / (gamma_ + 1) * sim.h;
    s.e = s.rho > 0 ? s.p / ((gamma_ - 1) * s.rho) : std::numeric_limits<Real>::infinity();
    return s;
}

}  // namespace era
