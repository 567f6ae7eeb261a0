// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `strength none`: a fluid. No deviatoric stress; the default when a material has no
///   `strength` entry.

#include "materials/StrengthModel.hpp"

namespace era {

class NoStrength final : public PointwiseStrengthModel<NoStrength> {
public:
    explicit NoStrength(const Dictionary&) {}
    std::string type() const override { return "none"; }
    bool hasStrength() const override { return false; }
    Real shearModulus() const override { return 0; }
    Real flowStress(Real, Real, Real, Real, Real) const { return 0; }
};

ERA_REGISTER(StrengthModel::Registry, NoStrength, "none")

}  // namespace era
