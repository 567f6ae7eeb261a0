// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Kick-drift-kick leapfrog (velocity Verlet), second order and symplectic for forces that do
///   not depend on velocity:
///       v(n+1/2) = v(n) + dt/2 a(n)            f(n+1/2) = f(n) + dt/2 (df/dt)(n)
///       x(n+1)   = x(n) + dt v(n+1/2)
///       a(n+1)   = a(x(n+1), v*, f*)  with the predicted v* = v(n+1/2) + dt/2 a(n), f* likewise
///       v(n+1)   = v(n+1/2) + dt/2 a(n+1)      f(n+1) = f(n+1/2) + dt/2 (df/dt)(n+1)
///   One derivative evaluation per step; the rates of the end of a step are those of the start
///   of the next. Exact for constant acceleration (the ballistic verification case).
///   Reference: Springel (2005), MNRAS 364, 1105, section 2.4; Monaghan (2005) Rep. Prog. Phys.
///
/// Usage (system/sphSchemes)
///   integrator leapfrog;

#include "physics/Integrator.hpp"

namespace era {

template <int D>
class LeapfrogIntegrator final : public Integrator<D> {
public:
    explicit LeapfrogIntegrator(const Dictionary&) {}

    /// Two fused passes over the particles, each one parallel region: the half kick, drift and
    /// prediction of every field before the evaluation, the second half kick after it.
    void step(ParticleStore<D>& store, const EvolvedFields& evolved, double t, double dt,
              const std::function<void(double)>& evaluate, bool& ratesCurrent) override {
        if (!ratesCurrent) evaluate(t);
        const Index n = store.size();
        const Real half = 0.5 * dt;
        fields_.bind(store, evolved);
        const auto& velocity = fields_.velocity();  // saved: v(n+1/2)
        Real* const x = fields_.position();

        EvolvedArrays<D>::forEachBlock(n, [&](Index begin, Index end) {
            Real* const v = velocity.value;
            Real* const vh = velocity.saved;
            const Real* const a = velocity.rate;
            for (Index k = begin * D; k < end * D; ++k) {
                vh[k] = v[k] + half * a[k];
                x[k] += dt * vh[k];
                v[k] = vh[k] + half * a[k];  // prediction for the evaluation
            }
            // half kick of every evolved field (kept in saved) and its prediction
            for (const auto& f : fields_.others())
                for (Index k = begin * f.width; k < end * f.width; ++k) {
                    f.saved[k] = f.value[k] + half * f.rate[k];
                    f.value[k] = f.saved[k] + half * f.rate[k];
                }
        });

        evaluate(t + dt);

        fields_.bind(store, evolved);  // the evaluation may have moved the arrays
        EvolvedArrays<D>::forEachBlock(n, [&](Index begin, Index end) {
            // second half kick from the new rates, v among them
            for (const auto& f : fields_.fields())
                for (Index k = begin * f.width; k < end * f.width; ++k) f.value[k] = f.saved[k] + half * f.rate[k];
        });
        ratesCurrent = true;
    }

private:
    EvolvedArrays<D> fields_;  ///< saved: the fields at the half step
};

ERA_REGISTER_DIMS(Integrator, LeapfrogIntegrator, "leapfrog")

}  // namespace era
