// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Cochran-Chan equation of state of a condensed material (Cochran & Chan 1979, LLNL report
///   UCID-18024; the form of blastFoam's `CochranChan`, the copper of reference-data.md 1.7): a
///   Mie-Gruneisen form about a reference isentrope in the relative volume V = rho0/rho,
///     p_ref(V) = A V^-eps1 - B V^-eps2,
///     e_ref(V) = -A / ((1 - eps1) rho0) (V^(1 - eps1) - 1) + B / ((1 - eps2) rho0) (V^(1 - eps2) - 1)
///                (de_ref = -p_ref dv along it),
///     p = p_ref(V) + Gamma0 rho (e - e_ref(V)),
///   and the sound speed is the isentropic derivative
///     c^2 = -(V/rho) dp_ref/dV + Gamma0 (e - e_ref) - Gamma0 p_ref / rho + Gamma0 p / rho
///   (0 where negative). At rho0 and e = 0 the pressure is A - B (about -2 GPa for the copper
///   set): a case gives the e of its initial pressure.
///
/// Usage (constant/materialProperties)
///   copper
///   {
///       equationOfState cochranChan;
///       rho0     8900 [kg/m^3];
///       A        1.45667e11 [Pa];
///       B        1.4775e11 [Pa];
///       epsilon1 2.994;
///       epsilon2 1.994;
///       Gamma0   2;
///   }

#include "materials/EquationOfState.hpp"
#include "materials/MaterialParameters.hpp"

#include <algorithm>
#include <cmath>

namespace era {

class CochranChan final : public PointwiseEquationOfState<CochranChan> {
public:
    explicit CochranChan(const Dictionary& dict)
        : rho0_(positiveParameter(dict, "rho0", Dimensions::density())),
          A_(positiveParameter(dict, "A", Dimensions::pressure())),
          B_(nonNegativeParameter(dict, "B", Dimensions::pressure())),
          eps1_(positiveParameter(dict, "epsilon1", Dimensions::none())),
          eps2_(positiveParameter(dict, "epsilon2", Dimensions::none())),
          gamma0_(nonNegativeParameter(dict, "Gamma0", Dimensions::none())) {
        if (eps1_ == 1 || eps2_ == 1)
            throw Error("epsilon1 and epsilon2 must differ from 1 (e_ref divides by 1 - epsilon)",
                        dict.where(eps1_ == 1 ? "epsilon1" : "epsilon2"));
    }
    std::string type() const override { return "cochranChan"; }

    /// p and c at one point (PointwiseEquationOfState's loop).
    void state(Real rho, Real e, Real& p, Real& c) const {
        const Real V = rho0_ / rho;
        const Real a = A_ * std::pow(V, -eps1_), b = B_ * std::pow(V, -eps2_);
        const Real pRef = a - b;
        const Real eRef = -A_ / ((1 - eps1_) * rho0_) * (V * std::pow(V, -eps1_) - 1) +
                          B_ / ((1 - eps2_) * rho0_) * (V * std::pow(V, -eps2_) - 1);
        const Real dpRefdV = (-eps1_ * a + eps2_ * b) / V;
        p = pRef + gamma0_ * rho * (e - eRef);
        const Real c2 = -(V / rho) * dpRefdV + gamma0_ * (e - eRef) - gamma0_ * pRef / rho + gamma0_ * p / rho;
        c = std::sqrt(std::max<Real>(c2, 0));
    }


private:
    Real rho0_, A_, B_, eps1_, eps2_, gamma0_;
};

ERA_REGISTER(EquationOfState::Registry, CochranChan, "cochranChan")

}  // namespace era
