// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `failure johnsonCook` (Johnson & Cook 1985, Eng. Fract. Mech. 21:31): cumulative damage
///     D += dEpsP / eps_f,
///     eps_f = (D1 + D2 exp(D3 sigma*)) (1 + D4 ln epsDot*) (1 + D5 T*),  sigma* = -p / sigma_eq,
///   with epsDot* and T* as in the Johnson-Cook strength (its `johnsonCook` entries epsDot0,
///   Tmelt, Troom and the material's heatCapacity; without them D4 and D5 must be 0). A
///   `spallPressure` entry adds the pressure cut-off. The particle fails when D reaches 1.
///
/// Usage (reference-data.md 2.1, OFHC copper)
///   copper { ... failure johnsonCook; johnsonCookDamage { D1 0.54; D2 4.89; D3 -3.03; D4 0.014; D5 1.12; } }

#include "core/ThreadShare.hpp"
#include "materials/FailureModel.hpp"

#include <algorithm>
#include <cmath>

namespace era {

class JohnsonCookFailure final : public FailureModel {
public:
    explicit JohnsonCookFailure(const Dictionary& material) {
        const Dictionary& d = material.subDict("johnsonCookDamage");
        for (int k = 0; k < 5; ++k) coefficient_[k] = d.getScalar("D" + std::to_string(k + 1), Dimensions::none());
        spall_ = material.getScalarOrDefault("spallPressure", Dimensions::pressure(), great);
        if (const Dictionary* jc = material.findDict("johnsonCook")) {
            epsDot0_ = jc->getScalarOrDefault("epsDot0", Dimensions::rate(), 1.0);
            if (jc->found("Tmelt") && material.found("heatCapacity")) {
                const Real tMelt = jc->getScalar("Tmelt", Dimensions::temperature());
                const Real tRoom = jc->getScalarOrDefault("Troom", Dimensions::temperature(), 293.15);
                energyToMelt_ = material.getScalar("heatCapacity", Dimensions::specificHeat()) * (tMelt - tRoom);
            }
        }
        if (coefficient_[4] != 0 && !(energyToMelt_ > 0))
            throw Error("johnsonCookDamage D5 needs the temperature: the material's johnsonCook { Tmelt; Troom; } "
                        "and heatCapacity",
                        d.where("D5"));
    }
    std::string type() const override { return "johnsonCook"; }
    void accumulate(Index begin, Index end, const Real* p, const Real* sigmaEq, const Real* dEpsP, const Real* epsDot,
                    const Real* e, Real* damage) const override {
        forEachParticle(begin, end, [&](Index i) {
            if (p[i] < -spall_) damage[i] = 1;
            if (damage[i] >= 1 || dEpsP[i] <= 0) return;
            const Real triaxiality = sigmaEq[i] > 0 ? -p[i] / sigmaEq[i] : 0;
            const Real rate = std::max<Real>(epsDot[i] / epsDot0_, 1);
            const Real tStar = energyToMelt_ > 0 ? std::clamp<Real>(e[i] / energyToMelt_, 0, 1) : 0;
            const Real strain = (coefficient_[0] + coefficient_[1] * std::exp(coefficient_[2] * triaxiality)) *
                                (1 + coefficient_[3] * std::log(rate)) * (1 + coefficient_[4] * tStar);
            damage[i] = strain > 0 ? std::min<Real>(1, damage[i] + dEpsP[i] / strain) : 1;
        });
    }

private:
    Real coefficient_[5] = {0, 0, 0, 0, 0};
    Real spall_ = great, epsDot0_ = 1, energyToMelt_ = 0;
};

ERA_REGISTER(FailureModel::Registry, JohnsonCookFailure, "johnsonCook")

}  // namespace era
