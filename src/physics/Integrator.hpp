// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Time integrators, chosen by `integrator` in `system/sphSchemes` through the `integrator`
///   registry. An integrator owns x, v and the acceleration dvdt, advances them and every field
///   declared in EvolvedFields by one step, calling `evaluate()` (all stages of all packages) as
///   its scheme requires.

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "particles/ParticleStore.hpp"
#include "physics/EvolvedFields.hpp"

#include <functional>
#include <memory>

namespace era {

template <int D>
class Integrator {
public:
    using Registry = era::Registry<Integrator<D>, const Dictionary&>;
    static const char* familyName() { return "integrator"; }

    virtual ~Integrator() = default;
    static std::unique_ptr<Integrator> New(const Dictionary& sphSchemes);

    /// x, v, dvdt (dvdt is written with the fields so that a restart resumes exactly).
    virtual void registerFields(ParticleStore<D>& store, EvolvedFields& evolved);

    /// True when, after a step, the rate fields are the derivatives of the new state (so that
    /// rates read back on a restart can be used as they are); false for schemes that leave the
    /// rates of an intermediate stage.
    virtual bool leavesCurrentRates() const { return true; }

    /// Advance by dt. `ratesCurrent` says whether the rate fields hold the derivatives of the
    /// present state (true after a step, or after a restart that read them back).
    virtual void step(ParticleStore<D>& store, const EvolvedFields& evolved, double t, double dt,
                      const std::function<void(double)>& evaluate, bool& ratesCurrent) = 0;
};

}  // namespace era
