// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/RiemannExact.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace era {

namespace {

Real soundSpeed(const GasState& s, Real gamma) { return std::sqrt(gamma * s.p / s.rho); }

void checkSide(const GasState& s, Real gamma, const char* side) {
    if (!(gamma > 1) || !std::isfinite(gamma))
        throw Error(str() << "Riemann problem: gamma of the " << side << " state must be > 1, found " << gamma);
    if (!(s.rho > 0) || !std::isfinite(s.rho))
        throw Error(str() << "Riemann problem: the " << side << " density must be > 0 (a vacuum initial state is "
                          << "not supported), found " << s.rho);
    if (!(s.p >= 0) || !std::isfinite(s.p))
        throw Error(str() << "Riemann problem: the " << side << " pressure must be >= 0, found " << s.p);
    if (!std::isfinite(s.u)) throw Error(str() << "Riemann problem: the " << side << " velocity is not finite");
}

/// Density behind a wave of pressure p moving into state s (shock: Toro 4.50/4.57; rarefaction:
/// the isentrope 4.53/4.60). Written without dividing by s.p, which may be zero.
Real starDensity(Real p, const GasState& s, Real gamma) {
    if (p > s.p) {
        const Real mu = (gamma - 1) / (gamma + 1);
        return s.rho * (p + mu * s.p) / (mu * p + s.p);
    }
    return s.rho * std::pow(p / s.p, 1 / gamma);
}

}  // namespace

RiemannExact::RiemannExact(const GasState& left, const GasState& right, Real gammaLeft, Real gammaRight)
    : left_(left), right_(right), gL_(gammaLeft), gR_(gammaRight) {
    checkSide(left_, gL_, "left");
    checkSide(right_, gR_, "right");
    cL_ = soundSpeed(left_, gL_);
    cR_ = soundSpeed(right_, gR_);

    const Real du = right_.u - left_.u;
    const Real escape = 2 * cL_ / (gL_ - 1) + 2 * cR_ / (gR_ - 1);
    if (escape <= du)
        throw Error(str() << "Riemann problem: the initial states generate a vacuum (2 cL/(gammaL-1) + 2 cR/(gammaR-1) = "
                          << escape << " <= uR - uL = " << du
                          << "; Toro eq. 4.40); the vacuum Riemann problem is not supported");

    // f(p) = f_L + f_R + du is increasing and concave; bracket its root and iterate.
    auto f = [&](Real p, Real& df) {
        Real fl, dfl, fr, dfr;
        pressureFunction(p, left_, gL_, cL_, fl, dfl);
        pressureFunction(p, right_, gR_, cR_, fr, dfr);
        df = dfl + dfr;
        return fl + fr + du;
    };
    Real lo = 0, hi = std::max({left_.p, right_.p, Real(1e-300)});
    Real dummy;
    while (f(hi, dummy) <= 0) {
        lo = hi;
        hi *= 2;
        if (!std::isfinite(hi)) throw Error("Riemann problem: no star pressure found (f(p) < 0 for all p)");
    }
    Real p = std::clamp(startingGuess(), lo, hi);
    if (!(p > lo && p < hi)) p = 0.5 * (lo + hi);
    constexpr int maxIterations = 500;
    for (iterations_ = 1; iterations_ <= maxIterations; ++iterations_) {
        Real df;
        const Real fp = f(p, df);
        if (fp == 0) break;
        if (fp < 0)
            lo = p;
        else
            hi = p;
        Real next = p - fp / df;
        if (!(next > lo && next < hi) || !std::isfinite(next)) next = 0.5 * (lo + hi);
        const Real change = std::abs(next - p);
        p = next;
        if (change <= 1e-15 * p || hi - lo <= 4 * std::numeric_limits<Real>::epsilon() * hi) break;
    }
    if (iterations_ > maxIterations)
        throw Error(str() << "Riemann problem: the star-pressure iteration did not converge (p = " << p << ")");

    pStar_ = p;
    Real fl, fr, d;
    pressureFunction(p, left_, gL_, cL_, fl, d);
    pressureFunction(p, right_, gR_, cR_, fr, d);
    uStar_ = 0.5 * (left_.u + right_.u) + 0.5 * (fr - fl);
    rhoStarL_ = starDensity(p, left_, gL_);
    rhoStarR_ = starDensity(p, right_, gR_);
}

void RiemannExact::pressureFunction(Real p, const GasState& s, Real gamma, Real c, Real& f, Real& df) {
    if (p > s.p) {  // shock
        const Real A = 2 / ((gamma + 1) * s.rho);
        const Real B = (gamma - 1) / (gamma + 1) * s.p;
        const Real q = std::sqrt(A / (B + p));
        f = (p - s.p) * q;
        df = q * (1 - 0.5 * (p - s.p) / (B + p));
    } else {  // rarefaction (p <= s.p, so s.p > 0 here unless p = s.p = 0)
        if (s.p == 0) {
            f = 0;
            df = std::numeric_limits<Real>::infinity();
            return;
        }
        const Real ratio = p / s.p;
        f = 2 * c / (gamma - 1) * (std::pow(ratio, (gamma - 1) / (2 * gamma)) - 1);
        df = std::pow(ratio, -(gamma + 1) / (2 * gamma)) / (s.rho * c);
    }
}

Real RiemannExact::startingGuess() const {
    const Real du = right_.u - left_.u;
    const Real pMin = std::min(left_.p, right_.p), pMax = std::max(left_.p, right_.p);
    // PVRS, Toro eq. 4.47.
    const Real pPV =
        std::max(Real(0), 0.5 * (left_.p + right_.p) - 0.125 * du * (left_.rho + right_.rho) * (cL_ + cR_));
    if (pMin > 0 && pMax / pMin < 2 && pPV >= pMin && pPV <= pMax) return pPV;
    if (pPV < pMin && pMin > 0) {
        // Two-rarefaction approximation, Toro eq. 4.46 (mean gamma when the two differ).
        const Real g = 0.5 * (gL_ + gR_);
        const Real z = (g - 1) / (2 * g);
        const Real num = cL_ + cR_ - 0.5 * (g - 1) * du;
        const Real den = cL_ / std::pow(left_.p, z) + cR_ / std::pow(right_.p, z);
        if (num > 0) return std::pow(num / den, 1 / z);
        return 0.5 * pMin;
    }
    // Two-shock approximation, Toro eq. 4.48, from max(0, pPV).
    const Real p0 = std::max(pPV, Real(1e-12) * std::max(pMax, Real(1e-300)));
    auto gK = [&](const GasState& s, Real gamma) {
        const Real A = 2 / ((gamma + 1) * s.rho), B = (gamma - 1) / (gamma + 1) * s.p;
        return std::sqrt(A / (p0 + B));
    };
    const Real gl = gK(left_, gL_), gr = gK(right_, gR_);
    return std::max(Real(0), (gl * left_.p + gr * right_.p - du) / (gl + gr));
}

Real RiemannExact::cStarLeft() const { return std::sqrt(gL_ * pStar_ / rhoStarL_); }
Real RiemannExact::cStarRight() const { return std::sqrt(gR_ * pStar_ / rhoStarR_); }

RiemannExact::WaveSpeeds RiemannExact::waveSpeeds() const {
    WaveSpeeds w;
    w.contact = uStar_;
    if (leftShock()) {
        // Toro eq. 4.52, written without p*/pL: S = uL - sqrt(((g+1) p* + (g-1) pL) / (2 rhoL)).
        w.leftHead = w.leftTail = left_.u - std::sqrt(((gL_ + 1) * pStar_ + (gL_ - 1) * left_.p) / (2 * left_.rho));
    } else {
        w.leftHead = left_.u - cL_;
        w.leftTail = uStar_ - cStarLeft();
    }
    if (rightShock()) {
        w.rightHead = w.rightTail =
            right_.u + std::sqrt(((gR_ + 1) * pStar_ + (gR_ - 1) * right_.p) / (2 * right_.rho));
    } else {
        w.rightHead = right_.u + cR_;
        w.rightTail = uStar_ + cStarRight();
    }
    return w;
}

ExactState RiemannExact::state(Real rho, Real u, Real p, Real gamma) const {
    ExactState s;
    s.rho = rho;
    s.u = u;
    s.p = p;
    s.e = p / ((gamma - 1) * rho);
    return s;
}

ExactState RiemannExact::sample(Real xi) const {
    const WaveSpeeds w = waveSpeeds();
    if (xi < uStar_) {  // left of the contact
        if (xi < w.leftHead) return state(left_.rho, left_.u, left_.p, gL_);
        if (xi >= w.leftTail) return state(rhoStarL_, uStar_, pStar_, gL_);
        // Inside the left fan (Toro eq. 4.56).
        const Real g = gL_;
        const Real base = 2 / (g + 1) + (g - 1) / ((g + 1) * cL_) * (left_.u - xi);
        return state(left_.rho * std::pow(base, 2 / (g - 1)), 2 / (g + 1) * (cL_ + 0.5 * (g - 1) * left_.u + xi),
                     left_.p * std::pow(base, 2 * g / (g - 1)), g);
    }
    if (xi > w.rightHead) return state(right_.rho, right_.u, right_.p, gR_);
    if (xi <= w.rightTail) return state(rhoStarR_, uStar_, pStar_, gR_);
    // Inside the right fan (Toro eq. 4.63).
    const Real g = gR_;
    const Real base = 2 / (g + 1) - (g - 1) / ((g + 1) * cR_) * (right_.u - xi);
    return state(right_.rho * std::pow(base, 2 / (g - 1)), 2 / (g + 1) * (-cR_ + 0.5 * (g - 1) * right_.u + xi),
                 right_.p * std::pow(base, 2 * g / (g - 1)), g);
}

ExactState RiemannExact::at(Real x, Real t, Real x0) const {
    if (t <= 0) return x < x0 ? state(left_.rho, left_.u, left_.p, gL_) : state(right_.rho, right_.u, right_.p, gR_);
    return sample((x - x0) / t);
}

}  // namespace era
