// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Strength models of solids: the shear modulus G and the flow stress sigma_y of the von Mises
///   yield surface sqrt(3 J2) = sigma_y, chosen by the `strength` keyword of a material (registry
///   `strength`): `none` (a fluid: no deviatoric stress at all), `elastic` (no yield),
///   `elasticPerfectlyPlastic` (constant yield stress), `johnsonCook` and `steinbergGuinan`
///   (pressure- and temperature-dependent shear modulus and yield stress). As for the equations
///   of state, one virtual call per particle set (`yieldStress` loops over the set, in parallel,
///   with the model's inlined point function: PointwiseStrengthModel below), never one per
///   particle; a model whose G is the constant shearModulus() says so (shearModulusVaries), and
///   the solid stress then takes the constant instead of a filled array.
///
///   The temperature of the thermal softening terms comes from the specific internal energy,
///   T = Troom + e / heatCapacity (e = 0 at room temperature in the initial fields): all of the
///   plastic work heats the material through the energy equation (a hydrocode's Taylor-Quinney
///   factor of 1).
///
/// Usage (constant/materialProperties)
///   steel
///   {
///       equationOfState mieGruneisen; ...
///       shearModulus    80 [GPa];
///       strength        elasticPerfectlyPlastic;   // none | elastic | elasticPerfectlyPlastic | johnsonCook
///       yieldStress     0.6 [GPa];
///   }

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "core/ThreadShare.hpp"
#include "core/Types.hpp"

#include <memory>
#include <string>

namespace era {

class StrengthModel {
public:
    using Registry = era::Registry<StrengthModel, const Dictionary&>;
    static const char* familyName() { return "strength"; }

    virtual ~StrengthModel() = default;
    /// The model named by `strength` in a material dictionary (`none` when absent).
    static std::unique_ptr<StrengthModel> New(const Dictionary& material);

    virtual std::string type() const = 0;
    /// False only for `none`: the material carries no deviatoric stress.
    virtual bool hasStrength() const { return true; }
    /// Shear modulus G at the reference state (0 for `none`).
    virtual Real shearModulus() const = 0;
    /// G for particles [begin, end) at their density, pressure and specific internal energy
    /// (the constant shearModulus() unless the model says otherwise).
    virtual void shearModulus(Index begin, Index end, const Real* rho, const Real* p, const Real* e, Real* g) const;
    /// True when G depends on the state (the array form above is then needed); false when it is
    /// the constant shearModulus() everywhere.
    virtual bool shearModulusVaries() const { return false; }
    /// sigma_y for particles [begin, end) from the equivalent plastic strain, the equivalent strain
    /// rate sqrt(2/3 D':D'), the specific internal energy, the density and the pressure.
    virtual void yieldStress(Index begin, Index end, const Real* epsP, const Real* epsDot, const Real* e,
                             const Real* rho, const Real* p, Real* yield) const = 0;
    /// Single-point versions (tests, diagnostics).
    virtual Real yieldStress(Real epsP, Real epsDot, Real e, Real rho, Real p) const = 0;
    Real shearModulus(Real rho, Real p, Real e) const {
        Real g;
        shearModulus(0, 1, &rho, &p, &e, &g);
        return g;
    }

protected:
    /// The material's shear modulus `shearModulus`, checked > 0.
    static Real readShearModulus(const Dictionary& material);
};

/// The set loop of a strength model given by one point function,
/// Model::flowStress(epsP, epsDot, e, rho, p) (inlined into the loop, forEachParticle):
/// its yieldStress, both forms.
template <class Model>
class PointwiseStrengthModel : public StrengthModel {
public:
    void yieldStress(Index begin, Index end, const Real* epsP, const Real* epsDot, const Real* e, const Real* rho,
                     const Real* p, Real* yield) const override {
        const Model& model = static_cast<const Model&>(*this);
        forEachParticle(begin, end,
                        [&](Index i) { yield[i] = model.flowStress(epsP[i], epsDot[i], e[i], rho[i], p[i]); });
    }
    Real yieldStress(Real epsP, Real epsDot, Real e, Real rho, Real p) const override {
        return static_cast<const Model&>(*this).flowStress(epsP, epsDot, e, rho, p);
    }
};

}  // namespace era
