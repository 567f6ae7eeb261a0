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
#include "particles/EvolvedFields.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace era {

/// One saved array per field in EvolvedFields, and the loop over those fields written once:
/// `apply(store, evolved, f)` calls f(field, rate, saved) for every scalar pair, then for every
/// vector pair, then for every tensor pair (f is a generic lambda, so one body serves all types).
template <int D>
struct EvolvedCopies {
    std::vector<std::vector<Real>> scalars;
    std::vector<std::vector<typename Dim<D>::Vector>> vectors;
    std::vector<std::vector<typename Dim<D>::Tensor>> tensors;

    template <class F>
    void apply(ParticleStore<D>& store, const EvolvedFields& evolved, F&& f) {
        scalars.resize(evolved.scalars.size());
        for (std::size_t k = 0; k < evolved.scalars.size(); ++k)
            f(store.scalar(evolved.scalars[k].field), store.scalar(evolved.scalars[k].rate), scalars[k]);
        vectors.resize(evolved.vectors.size());
        for (std::size_t k = 0; k < evolved.vectors.size(); ++k)
            f(store.vector(evolved.vectors[k].field), store.vector(evolved.vectors[k].rate), vectors[k]);
        tensors.resize(evolved.tensors.size());
        for (std::size_t k = 0; k < evolved.tensors.size(); ++k)
            f(store.tensor(evolved.tensors[k].field), store.tensor(evolved.tensors[k].rate), tensors[k]);
    }
};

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
