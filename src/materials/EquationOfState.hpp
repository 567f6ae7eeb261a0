// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Equations of state p(rho, e) and sound speed c(rho, e), chosen by the `equationOfState`
///   keyword of a material (registry `equationOfState`). One virtual call per particle set and
///   stage (`compute` loops over the set with the model's inlined point functions), never one per
///   particle: Spheral's EquationOfState granularity. Later models (Mie-Gruneisen, JWL) have
///   the same interface.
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

}  // namespace era
