// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Ideal (gamma-law) gas: p = (gamma - 1) rho e, c = sqrt(gamma p / rho) = sqrt(gamma (gamma-1) e).
///   Negative internal energy (possible transiently in a strong rarefaction) gives p = 0 and
///   c = 0 rather than NaN; the solver's checks report it if it persists.
///
/// Usage
///   air { equationOfState idealGas; gamma 1.4; }

#include "materials/EquationOfState.hpp"

#include <algorithm>
#include <cmath>

namespace era {

class IdealGas final : public EquationOfState {
public:
    explicit IdealGas(const Dictionary& dict) : gamma_(dict.getScalar("gamma", Dimensions::none())) {
        if (!(gamma_ > 1))
            throw Error(str() << "gamma must be greater than 1, not " << gamma_, dict.where("gamma"));
    }
    std::string type() const override { return "idealGas"; }

    void compute(Index begin, Index end, const Real* rho, const Real* e, Real* p, Real* c) const override {
#pragma omp parallel for schedule(static) if (end - begin > 4096)
        for (Index i = begin; i < end; ++i) {
            p[i] = pointPressure(rho[i], e[i]);
            c[i] = pointSoundSpeed(e[i]);
        }
    }
    Real pressure(Real rho, Real e) const override { return pointPressure(rho, e); }
    Real soundSpeed(Real, Real e) const override { return pointSoundSpeed(e); }

private:
    Real pointPressure(Real rho, Real e) const { return (gamma_ - 1) * rho * std::max<Real>(e, 0); }
    Real pointSoundSpeed(Real e) const { return std::sqrt(gamma_ * (gamma_ - 1) * std::max<Real>(e, 0)); }
    Real gamma_;
};

ERA_REGISTER(EquationOfState::Registry, IdealGas, "idealGas")

}  // namespace era
