// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `strength elasticPerfectlyPlastic`: von Mises plasticity with a constant yield stress Y
///   (Wilkins 1964, Methods Comput. Phys. 3:211): sqrt(3 J2) <= Y, with the radial return of the
///   deviatoric stress onto the yield surface.
///
/// Usage
///   aluminium { ... shearModulus 28.6 [GPa]; strength elasticPerfectlyPlastic; yieldStress 0.26 [GPa]; }

#include "materials/StrengthModel.hpp"

#include <cmath>

namespace era {

class ElasticPerfectlyPlastic final : public PointwiseStrengthModel<ElasticPerfectlyPlastic> {
public:
    explicit ElasticPerfectlyPlastic(const Dictionary& dict)
        : g_(readShearModulus(dict)), y_(dict.getScalar("yieldStress", Dimensions::pressure())) {
        if (!(y_ >= 0) || !std::isfinite(y_))
            throw Error(str() << "yieldStress must be >= 0, not " << y_, dict.where("yieldStress"));
    }
    std::string type() const override { return "elasticPerfectlyPlastic"; }
    Real shearModulus() const override { return g_; }
    Real flowStress(Real, Real, Real, Real, Real) const { return y_; }

private:
    Real g_, y_;
};

ERA_REGISTER(StrengthModel::Registry, ElasticPerfectlyPlastic, "elasticPerfectlyPlastic")

}  // namespace era
