// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `failure pressureCutoff`: spall by a minimum pressure (the hydrocode pressure cut-off,
///   Wilkins 1964; Zukas, High Velocity Impact Dynamics, 1990, ch. 9): a particle whose pressure
///   falls below -spallPressure fails at once (D = 1).
///
/// Usage
///   steel { ... failure pressureCutoff; spallPressure 1.5 [GPa]; }

#include "core/ThreadShare.hpp"
#include "materials/FailureModel.hpp"

#include <cmath>

namespace era {

class PressureCutoffFailure final : public FailureModel {
public:
    explicit PressureCutoffFailure(const Dictionary& dict)
        : spall_(dict.getScalar("spallPressure", Dimensions::pressure())) {
        if (!(spall_ >= 0) || !std::isfinite(spall_))
            throw Error(str() << "spallPressure must be >= 0 (the magnitude of the tensile pressure), not " << spall_,
                        dict.where("spallPressure"));
    }
    std::string type() const override { return "pressureCutoff"; }
    void accumulate(Index begin, Index end, const Real* p, const Real*, const Real*, const Real*, const Real*,
                    Real* damage) const override {
        forEachParticle(begin, end, [&](Index i) {
            if (p[i] < -spall_) damage[i] = 1;
        });
    }

private:
    Real spall_;
};

ERA_REGISTER(FailureModel::Registry, PressureCutoffFailure, "pressureCutoff")

}  // namespace era
