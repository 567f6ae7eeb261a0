// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Mie-Gruneisen equation of state with a linear shock-velocity / particle-velocity Hugoniot,
///   Us = c0 + s up (Meyers 1994, Dynamic Behavior of Materials, ch. 4; the LS-DYNA/AUTODYN
///   "shock" form with Gamma rho = Gamma0 rho0). With eta = 1 - rho0/rho and mu = rho/rho0 - 1:
///     compression (mu > 0): p = p_H + Gamma0 rho0 (e - e_H),
///                           p_H = rho0 c0^2 eta / (1 - s eta)^2,  e_H = p_H eta / (2 rho0)
///                           (the Hugoniot from the unshocked state p = 0, e = 0);
///     tension (mu <= 0):    p = rho0 c0^2 mu + Gamma0 rho0 e.
///   The two branches meet at rho0 with the same slope c0^2. The sound speed is the isentropic
///   derivative c^2 = dp/drho|_e + (p/rho^2) dp/de|_rho, bounded below by (c0/100)^2 so that a
///   strongly expanded, cold state still has a signal speed. The Hugoniot diverges at
///   eta = 1/s; compressions beyond eta = 0.9/s are evaluated there (rho = 10 rho0 / (10 - 9/s)),
///   far above the tens of GPa of the jet problem (copper: eta 0.60, p_H 8 TPa).
///
/// Usage (constant/materialProperties; SI or units)
///   copper
///   {
///       equationOfState mieGruneisen;
///       rho0    8930 [kg/m^3];
///       c0      3940 [m/s];
///       s       1.489;
///       Gamma0  2.02;
///   }

#include "materials/EquationOfState.hpp"
#include "materials/MaterialParameters.hpp"

#include <algorithm>
#include <cmath>

namespace era {

class MieGruneisen final : public PointwiseEquationOfState<MieGruneisen> {
public:
    explicit MieGruneisen(const Dictionary& dict)
        : rho0_(positiveParameter(dict, "rho0", Dimensions::density())),
          c0_(positiveParameter(dict, "c0", Dimensions::velocity())),
          s_(positiveParameter(dict, "s", Dimensions::none())),
          gamma0_(dict.getScalar("Gamma0", Dimensions::none())) {
        if (!(gamma0_ >= 0) || !std::isfinite(gamma0_))
            throw Error(str() << "Gamma0 must be >= 0, not " << gamma0_, dict.where("Gamma0"));
        etaMax_ = 0.9 / s_;
    }
    std::string type() const override { return "mieGruneisen"; }

    /// p and c at one point (PointwiseEquationOfState's loop).
    void state(Real rho, Real e, Real& p, Real& c) const {
        const Real k0 = rho0_ * c0_ * c0_;  // bulk modulus at rho0
        const Real gammaRho = gamma0_ * rho0_;
        Real dpdrho;  // at constant e
        if (rho > rho0_) {
            const Real eta = std::min<Real>(1 - rho0_ / rho, etaMax_);
            const Real r = rho0_ / (1 - eta);  // rho, bounded at the divergence
            const Real d = 1 - s_ * eta;
            const Real pH = k0 * eta / (d * d);
            const Real dpHdeta = k0 * (1 + s_ * eta) / (d * d * d);
            const Real eH = pH * eta / (2 * rho0_);
            const Real deHdeta = (pH + eta * dpHdeta) / (2 * rho0_);
            p = pH + gammaRho * (e - eH);
            dpdrho = (rho0_ / (r * r)) * (dpHdeta - gammaRho * deHdeta);
            rho = r;
        } else {
            p = k0 * (rho / rho0_ - 1) + gammaRho * e;
            dpdrho = c0_ * c0_;
        }
        const Real c2 = dpdrho + p * gammaRho / (rho * rho);
        c = std::sqrt(std::max(c2, 1e-4 * c0_ * c0_));
    }


private:
    Real rho0_, c0_, s_, gamma0_;
    Real etaMax_ = 0;
};

ERA_REGISTER(EquationOfState::Registry, MieGruneisen, "mieGruneisen")

}  // namespace era
