// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Jones-Wilkins-Lee (JWL) equation of state of detonation products (Lee, Hornig & Kury 1968,
///   UCRL-50422; reference-data.md section 3). With the relative volume V = rho0/rho and the
///   energy per initial volume E = rho0 e,
///     p = A (1 - omega/(R1 V)) exp(-R1 V) + B (1 - omega/(R2 V)) exp(-R2 V) + omega E / V
///       = f(V) + omega rho e,
///   and the sound speed is the isentropic derivative
///     c^2 = dp/drho|_e + (p/rho^2) dp/de|_rho = -(V/rho) f'(V) + omega e + omega p / rho,
///   (0 where that is negative: a strongly expanded, cold state). E0 is the detonation energy per
///   initial volume: unreacted explosive starts at e = E0/rho0, and the programmed burn
///   (src/physics/ProgrammedBurn.cpp) scales the pressure by the burn fraction.
///   `detonationVelocity` D and `cjPressure` P_CJ are the Chapman-Jouguet values of the set
///   (materials/ChapmanJouguet.hpp recomputes them from the other constants; a unit test checks
///   every shipped set); the burn reads D.
///   The same form with a large A, a negative B and no E0 is the unreacted explosive's equation
///   of state of the Lee-Tarver ignition-and-growth cards (an `unreacted` sub-dictionary of an
///   explosive material, read by the programmed burn).
///
/// Usage (constant/materialProperties, or `material compositionB;` from the library)
///   explosive
///   {
///       equationOfState    jwl;
///       rho0               1717 [kg/m^3];
///       A                  524.2 [GPa];
///       B                  7.678 [GPa];
///       R1                 4.2;
///       R2                 1.1;
///       omega              0.34;
///       E0                 8.5 [GPa];      // per initial volume
///       detonationVelocity 7980 [m/s];
///       cjPressure         29.5 [GPa];
///   }

#include "materials/EquationOfState.hpp"
#include "materials/MaterialParameters.hpp"

#include <algorithm>
#include <cmath>

namespace era {

class JonesWilkinsLee final : public PointwiseEquationOfState<JonesWilkinsLee> {
public:
    explicit JonesWilkinsLee(const Dictionary& dict)
        : rho0_(positiveParameter(dict, "rho0", Dimensions::density())),
          A_(positiveParameter(dict, "A", Dimensions::pressure())),
          B_(finiteParameter(dict, "B", Dimensions::pressure())),
          R1_(positiveParameter(dict, "R1", Dimensions::none())),
          R2_(positiveParameter(dict, "R2", Dimensions::none())),
          omega_(positiveParameter(dict, "omega", Dimensions::none())) {
        if (dict.found("E0"))  // read here so that a bad value names the entry
            positiveParameter(dict, "E0", Dimensions::pressure());
    }
    std::string type() const override { return "jwl"; }

    /// p and c at one point (PointwiseEquationOfState's loop).
    void state(Real rho, Real e, Real& p, Real& c) const {
        const Real V = rho0_ / rho;
        const Real x1 = std::exp(-R1_ * V), x2 = std::exp(-R2_ * V);
        const Real f = A_ * (1 - omega_ / (R1_ * V)) * x1 + B_ * (1 - omega_ / (R2_ * V)) * x2;
        // f'(V) = A exp(-R1 V) (omega/(R1 V^2) + omega/V - R1) + the same with B, R2
        const Real df = A_ * x1 * (omega_ / (R1_ * V * V) + omega_ / V - R1_) +
                        B_ * x2 * (omega_ / (R2_ * V * V) + omega_ / V - R2_);
        p = f + omega_ * rho * e;
        const Real c2 = -(V / rho) * df + omega_ * e + omega_ * p / rho;
        c = std::sqrt(std::max<Real>(c2, 0));
    }


private:
    Real rho0_, A_, B_, R1_, R2_, omega_;
};

ERA_REGISTER(EquationOfState::Registry, JonesWilkinsLee, "jwl")

}  // namespace era
