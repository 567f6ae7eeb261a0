// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `strength steinbergGuinan` (Steinberg, Cochran & Guinan 1980, J. Appl. Phys. 51:1498), the
///   rate-independent form used for shaped-charge liners:
///     G = G0 [1 + A P eta^(-1/3) - B (T - 300 K)],
///     Y = Y0 [1 + beta (epsP + epsI)]^n [1 + A P eta^(-1/3) - B (T - 300 K)],
///   Y0 [1 + beta (epsP + epsI)]^n <= Ymax, eta = rho/rho0, A = G'_P/G0, B = -G'_T/G0 (the
///   magnitudes Steinberg tabulates), with both G and Y zero above the
///   melting temperature Tm = Tm0 exp(2 a (1 - 1/eta)) eta^(2 (Gamma0 - a - 1/3)). The
///   temperature is T = Troom + e / heatCapacity (StrengthModel), Troom 300 K by default. The
///   factor in brackets is kept >= 0 (a strongly expanded or hot state loses its strength, it does
///   not change sign).
///
/// Usage (constant/materialProperties; OFHC copper, reference-data.md 2.2)
///   copper
///   {
///       strength        steinbergGuinan;
///       steinbergGuinan { G0 47.7 [GPa]; Y0 0.12 [GPa]; Ymax 0.64 [GPa]; beta 36; n 0.45;
///                         A 2.83 [1/Mbar]; B 3.77e-4 [1/K]; Tm0 1790 [K]; Gamma0 2.02; a 1.5; }
///       rho0            8930 [kg/m^3];
///       heatCapacity    383 [J/kg/K];
///   }

#include "core/ThreadShare.hpp"
#include "materials/MaterialParameters.hpp"
#include "materials/StrengthModel.hpp"

#include <algorithm>
#include <cmath>

namespace era {

class SteinbergGuinan final : public PointwiseStrengthModel<SteinbergGuinan> {
public:
    explicit SteinbergGuinan(const Dictionary& material) {
        const Dictionary& d = material.subDict("steinbergGuinan");
        g0_ = positiveParameter(d, "G0", Dimensions::pressure());
        y0_ = positiveParameter(d, "Y0", Dimensions::pressure());
        yMax_ = positiveParameter(d, "Ymax", Dimensions::pressure());
        beta_ = nonNegativeParameter(d, "beta", Dimensions::none());
        n_ = nonNegativeParameter(d, "n", Dimensions::none());
        pressureCoefficient_ = nonNegativeParameter(d, "A", Dimensions::make(-1, 1, 2));         // 1/pressure
        temperatureCoefficient_ = nonNegativeParameter(d, "B", Dimensions::make(0, 0, 0, -1));  // 1/K
        tm0_ = positiveParameter(d, "Tm0", Dimensions::temperature());
        gamma0_ = nonNegativeParameter(d, "Gamma0", Dimensions::none());
        a_ = nonNegativeParameter(d, "a", Dimensions::none());
        epsI_ = d.getScalarOrDefault("epsI", Dimensions::none(), 0);
        tRoom_ = d.getScalarOrDefault("Troom", Dimensions::temperature(), 300);
        rho0_ = positiveParameter(material, "rho0", Dimensions::density());
        cp_ = positiveParameter(material, "heatCapacity", Dimensions::specificHeat());
        if (yMax_ < y0_) throw Error("Ymax must be >= Y0", d.where("Ymax"));
    }
    std::string type() const override { return "steinbergGuinan"; }
    Real shearModulus() const override { return g0_; }
    bool shearModulusVaries() const override { return true; }
    void shearModulus(Index begin, Index end, const Real* rho, const Real* p, const Real* e, Real* g) const override {
        forEachParticle(begin, end, [&](Index i) { g[i] = g0_ * softening(rho[i], p[i], e[i]); });
    }
    /// Y at one point (PointwiseStrengthModel's loop).
    Real flowStress(Real epsP, Real, Real e, Real rho, Real p) const {
        const Real hardening = std::min(yMax_, y0_ * std::pow(1 + beta_ * (std::max<Real>(epsP, 0) + epsI_), n_));
        return hardening * softening(rho, p, e);
    }

private:
    /// The bracket of G and Y, zero at and above the melting temperature.
    Real softening(Real rho, Real p, Real e) const {
        const Real eta = rho / rho0_;
        const Real t = tRoom_ + e / cp_;
        const Real tMelt = tm0_ * std::exp(2 * a_ * (1 - 1 / eta)) * std::pow(eta, 2 * (gamma0_ - a_ - 1.0 / 3.0));
        if (t >= tMelt) return 0;
        return std::max<Real>(0, 1 + pressureCoefficient_ * p / std::cbrt(eta) - temperatureCoefficient_ * (t - 300));
    }
    Real g0_, y0_, yMax_, beta_, n_, pressureCoefficient_, temperatureCoefficient_, tm0_, gamma0_, a_, epsI_, tRoom_, rho0_, cp_;
};

ERA_REGISTER(StrengthModel::Registry, SteinbergGuinan, "steinbergGuinan")

}  // namespace era
