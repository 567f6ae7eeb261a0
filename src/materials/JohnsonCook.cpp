// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `strength johnsonCook` (Johnson & Cook 1983, Proc. 7th Int. Symp. Ballistics, The Hague):
///     sigma_y = (A + B epsP^n) (1 + C ln(epsDot*)) (1 - T*^m),
///     epsDot* = max(epsDot / epsDot0, 1),  T* = (T - Troom) / (Tmelt - Troom) in [0, 1],
///   with T = Troom + e / heatCapacity (StrengthModel). Rates below epsDot0 take the quasi-static
///   stress (the logarithm is not extrapolated to negative values); at and above the melting
///   point the stress is zero.
///
/// Usage (constant/materialProperties; the values of reference-data.md 2.1, OFHC copper)
///   copper
///   {
///       shearModulus  47.7 [GPa];
///       strength      johnsonCook;
///       johnsonCook   { A 90 [MPa]; B 292 [MPa]; n 0.31; C 0.025; m 1.09; epsDot0 1 [1/s];
///                       Tmelt 1356 [K]; Troom 293 [K]; }
///       heatCapacity  383 [J/kg/K];
///   }

#include "materials/StrengthModel.hpp"
#include "materials/MaterialParameters.hpp"

#include <algorithm>
#include <cmath>

namespace era {

class JohnsonCook final : public PointwiseStrengthModel<JohnsonCook> {
public:
    explicit JohnsonCook(const Dictionary& material) : g_(readShearModulus(material)) {
        const Dictionary& d = material.subDict("johnsonCook");
        a_ = nonNegativeParameter(d, "A", Dimensions::pressure());
        b_ = nonNegativeParameter(d, "B", Dimensions::pressure());
        n_ = nonNegativeParameter(d, "n", Dimensions::none());
        c_ = nonNegativeParameter(d, "C", Dimensions::none());
        m_ = nonNegativeParameter(d, "m", Dimensions::none());
        epsDot0_ = d.getScalarOrDefault("epsDot0", Dimensions::rate(), 1.0);
        if (!(epsDot0_ > 0)) throw Error("epsDot0 must be > 0", d.where("epsDot0"));
        tMelt_ = d.getScalar("Tmelt", Dimensions::temperature());
        tRoom_ = d.getScalarOrDefault("Troom", Dimensions::temperature(), 293.15);
        if (!(tMelt_ > tRoom_))
            throw Error(str() << "Tmelt (" << tMelt_ << " K) must be above Troom (" << tRoom_ << " K)", d.where("Tmelt"));
        cp_ = material.getScalar("heatCapacity", Dimensions::specificHeat());
        if (!(cp_ > 0)) throw Error("heatCapacity must be > 0", material.where("heatCapacity"));
        zeroStrainPower_ = std::pow(0.0, n_);  // 0, or 1 for n = 0
    }
    std::string type() const override { return "johnsonCook"; }
    Real shearModulus() const override { return g_; }

    /// sigma_y at one point (PointwiseStrengthModel's loop). The power and the logarithm are taken
    /// only where they are not 0 (no plastic strain; rates at or below epsDot0).
    Real flowStress(Real epsP, Real epsDot, Real e, Real, Real) const {
        const Real hardening = epsP > 0 ? a_ + b_ * std::pow(epsP, n_) : a_ + b_ * zeroStrainPower_;
        const Real relativeRate = epsDot / epsDot0_;
        const Real rate = relativeRate > 1 ? 1 + c_ * std::log(relativeRate) : 1;
        const Real tStar = std::clamp<Real>(e / (cp_ * (tMelt_ - tRoom_)), 0, 1);
        const Real thermal = tStar > 0 ? 1 - std::pow(tStar, m_) : 1;
        return hardening * rate * thermal;
    }

private:
    Real g_;
    Real a_ = 0, b_ = 0, n_ = 0, c_ = 0, m_ = 1, epsDot0_ = 1, tMelt_ = 0, tRoom_ = 0, cp_ = 1;
    Real zeroStrainPower_ = 0;  ///< 0^n
};

ERA_REGISTER(StrengthModel::Registry, JohnsonCook, "johnsonCook")

}  // namespace era
