// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `strength elastic`: Hooke's law for the deviatoric stress with shear modulus G and no yield
///   (rubber rings, oscillating plate: Gray, Monaghan & Swift 2001).
///
/// Usage
///   rubber { equationOfState linear; rho0 1; c0 4032; strength elastic; shearModulus 3.577e6 [Pa]; }

#include "materials/StrengthModel.hpp"

namespace era {

class ElasticStrength final : public PointwiseStrengthModel<ElasticStrength> {
public:
    explicit ElasticStrength(const Dictionary& dict) : g_(readShearModulus(dict)) {}
    std::string type() const override { return "elastic"; }
    Real shearModulus() const override { return g_; }
    Real flowStress(Real, Real, Real, Real, Real) const { return great; }

private:
    Real g_;
};

ERA_REGISTER(StrengthModel::Registry, ElasticStrength, "elastic")

}  // namespace era
