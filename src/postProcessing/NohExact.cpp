// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/NohExact.hpp"

#include "core/Error.hpp"

#include <cmath>

namespace era {

NohExact::NohExact(int geometry, Real gamma, Real rho0, Real u0) : j_(geometry), gamma_(gamma), rho0_(rho0), u0_(u0) {
    if (j_ < 1 || j_ > 3)
        throw Error(str() << "Noh solution: geometry must be 1 (planar), 2 (cylindrical) or 3 (spherical), found " << j_);
    if (!(gamma_ > 1) || !std::isfinite(gamma_)) throw Error(str() << "Noh solution: gamma must be > 1, found " << gamma_);
    if (!(rho0_ > 0) || !std::isfinite(rho0_)) throw Error(str() << "Noh solution: rho0 must be > 0, found " << rho0_);
    if (!(u0_ > 0) || !std::isfinite(u0_))
        throw Error(str() << "Noh solution: u0 (the inflow speed) must be > 0, found " << u0_);
}

Real NohExact::postShockDensity() const { return rho0_ * std::pow((gamma_ + 1) / (gamma_ - 1), j_); }

Real NohExact::preShockDensity(Real r, Real t) const {
    if (t <= 0 || j_ == 1) return rho0_;
    return rho0_ * std::pow(1 + u0_ * t / r, j_ - 1);
}

Real NohExact::densityAheadOfShock(Real t) const {
    if (t <= 0) return rho0_;
    return rho0_ * std::pow((gamma_ + 1) / (gamma_ - 1), j_ - 1);
}

ExactState NohExact::state(Real r, Real t) const {
    if (!(r >= 0)) throw Error(str() << "Noh solution: the radius must be >= 0, found " << r);
    ExactState s;
    if (t > 0 && r < shockRadius(t)) {
        s.rho = postShockDensity();
        s.u = 0;
        s.e = postShockEnergy();
        s.p = (gamma_ - 1) * s.rho * s.e;
        return s;
    }
    s.rho = preShockDensity(r, t);
    s.u = -u0_;
    return s;
}

}  // namespace era
