// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The artificial viscosity of the momentum and energy equations: a family chosen by the
///   keyword `viscosity` of the hydrodynamics package, one file a model (`sphSolve -list
///   viscosity`), with its coefficients per material (`viscosity { ... }` of each material in
///   constant/materialProperties; the pair takes the mean of its two materials'):
///     monaghanGingold   Monaghan & Gingold (1983), optionally with the Balsara switch (MonaghanGingold.cpp)
///   A model supplies an inline pair function (Pi_ij and the pair's signal for the time step) to
///   the forces pass, which it runs with it (runForces: the pair body is compiled with the
///   model's function inlined, no virtual call and no model branch inside the pair loop).
///
/// Usage (constant/sphProperties, hydrodynamics)
///   viscosity  monaghanGingold;   // the default

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "kernels/Kernel.hpp"
#include "particles/ParticleStore.hpp"
#include "sph/ForcesPass.hpp"
#include "sph/PairContext.hpp"

#include <memory>
#include <string>
#include <vector>

namespace era {

template <int D>
class ArtificialViscosity {
public:
    using Registry = era::Registry<ArtificialViscosity<D>, const Dictionary&>;
    static const char* familyName() { return "viscosity"; }

    /// The model named by `viscosity` in the hydrodynamics dictionary `dict` (monaghanGingold
    /// when absent).
    static std::unique_ptr<ArtificialViscosity> New(const Dictionary& dict);
    virtual ~ArtificialViscosity() = default;

    const std::string& keyword() const { return keyword_; }
    /// The model's options for the log; empty by default.
    virtual std::string settings() const { return {}; }

    /// The coefficients of each set's material (`viscosity { ... }` in constant/materialProperties).
    virtual void initialise(const ParticleStore<D>& store, const Dictionary& materials) = 0;
    virtual void registerFields(ParticleStore<D>& /*store*/) {}
    /// Before the forces: what the model needs of the whole state (a switch's field).
    virtual void prepare(PairContext<D>& /*context*/, const Kernel<D>& /*kernel*/, ParticleStore<D>& /*store*/) {}
    /// The model has a form in vector lanes (LanePass), where the forces stage offers them.
    virtual bool hasLanes() const { return false; }
    /// The forces pass with this model's pair function (in lanes where views.lanes is set).
    virtual void forces(const PairSpace<D>& space, const Kernel<D>& kernel, const ForcesViews<D>& views) = 0;

private:
    std::string keyword_;
};

/// The coefficients `name` of each set's material: `viscosity { name value; }`, `fallback` where absent.
std::vector<Real> viscosityCoefficient(const std::vector<std::string>& materials, const Dictionary& materialDicts,
                                       const std::string& name, Real fallback);

extern template class ArtificialViscosity<1>;
extern template class ArtificialViscosity<2>;
extern template class ArtificialViscosity<3>;

}  // namespace era
