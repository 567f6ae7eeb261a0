// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Equations of state p(rho, e) and sound speed c(rho, e), chosen by the `equationOfState`
///   keyword of a material (registry `equationOfState`). One virtual call per particle set and
///   stage (`compute` loops over the set with the model's inlined point functions), never one per
///   particle: Spheral's EquationOfState granularity. A model given by one point function derives
///   from PointwiseEquationOfState (below), which writes the loop once.
///
/// Usage (constant/materialProperties)
///   air { equationOfState idealGas; gamma 1.4; }

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "core/Types.hpp"

#include <memory>
#include <string>

namespace era {

class EquationOfState {
public:
    using Registry = era::Registry<EquationOfState, const Dictionary&>;
    static const char* familyName() { return "equationOfState"; }

    virtual ~EquationOfState() = default;
    /// The model named by `equationOfState` in a material dictionary.
    static std::unique_ptr<EquationOfState> New(const Dictionary& material);

    virtual std::string type() const = 0;
    /// p and c for particles [begin, end) of the arrays.
    virtual void compute(Index begin, Index end, const Real* rho, const Real* e, Real* p, Real* c) const = 0;
    /// Single-point versions (tests, diagnostics).
    virtual Real pressure(Real rho, Real e) const = 0;
    virtual Real soundSpeed(Real rho, Real e) const = 0;
};

/// The arithmetic of an equation of state given by one point function, Model::state(rho, e, p, c)
/// (inlined into the set loop): its compute, pressure and soundSpeed.
template <class Model>
class PointwiseEquationOfState : public EquationOfState {
public:
    void compute(Index begin, Index end, const Real* rho, const Real* e, Real* p, Real* c) const override {
        const Model& model = static_cast<const Model&>(*this);
#pragma omp parallel for schedule(static) if (end - begin > 4096)
        for (Index i = begin; i < end; ++i) model.state(rho[i], e[i], p[i], c[i]);
    }
    Real pressure(Real rho, Real e) const override {
        Real p, c;
        static_cast<const Model&>(*this).state(rho, e, p, c);
        return p;
    }
    Real soundSpeed(Real rho, Real e) const override {
        Real p, c;
        static_cast<const Model&>(*this).state(rho, e, p, c);
        return c;
    }
};

}  // namespace era
