// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Predictor-corrector (midpoint, second order; Monaghan 1989, J. Comput. Phys. 82:1, in its
///   midpoint form): the rates of the start of the step predict the half step, the rates there
///   advance the whole step:
///       predict   v* = v(n) + dt/2 a(n),   x* = x(n) + dt/2 v(n),   f* = f(n) + dt/2 (df/dt)(n)
///       evaluate  a*, (df/dt)* at (x*, v*, f*)
///       correct   v(n+1) = v(n) + dt a*,   x(n+1) = x(n) + dt (v(n) + v(n+1))/2,
///                 f(n+1) = f(n) + dt (df/dt)*
///   Two derivative evaluations per step (the start and the midpoint), against one for the
///   leapfrog; it is not symplectic, but its midpoint rates make it robust where the rates depend
///   strongly on velocity. Exact for constant acceleration.
///
/// Usage (system/sphSchemes)
///   integrator predictorCorrector;

#include "physics/Integrator.hpp"

namespace era {

template <int D>
class PredictorCorrectorIntegrator final : public Integrator<D> {
public:
    explicit PredictorCorrectorIntegrator(const Dictionary&) {}

    bool leavesCurrentRates() const override { return false; }

    /// Two fused passes over the particles, each one parallel region: keep the start and predict
    /// the midpoint of every field, then correct every field from the midpoint's rates.
    void step(ParticleStore<D>& store, const EvolvedFields& evolved, double t, double dt,
              const std::function<void(double)>& evaluate, bool& ratesCurrent) override {
        if (!ratesCurrent) evaluate(t);
        const Index n = store.size();
        const Real half = 0.5 * dt;
        fields_.bind(store, evolved);
        Real* const x = fields_.position();
        Real* const x0 = fields_.positionSaved();

        // saved: the fields at the start of the step (v0 among them)
        EvolvedArrays<D>::forEachBlock(n, [&](Index begin, Index end) {
            const Real* const v = fields_.velocity().value;
            for (Index k = begin * D; k < end * D; ++k) {
                x0[k] = x[k];
                x[k] = x0[k] + half * v[k];
            }
            for (const auto& f : fields_.fields())  // v after x
                for (Index k = begin * f.width; k < end * f.width; ++k) {
                    f.saved[k] = f.value[k];
                    f.value[k] = f.saved[k] + half * f.rate[k];
                }
        });

        evaluate(t + half);

        fields_.bind(store, evolved);  // the evaluation may have moved the arrays
        EvolvedArrays<D>::forEachBlock(n, [&](Index begin, Index end) {
            const auto& v = fields_.velocity();
            for (Index k = begin * D; k < end * D; ++k) {
                v.value[k] = v.saved[k] + dt * v.rate[k];
                x[k] = x0[k] + half * (v.saved[k] + v.value[k]);
            }
            for (const auto& f : fields_.others())
                for (Index k = begin * f.width; k < end * f.width; ++k) f.value[k] = f.saved[k] + dt * f.rate[k];
        });
        // The rates in the store are those of the midpoint, not of the new state.
        ratesCurrent = false;
    }

private:
    EvolvedArrays<D> fields_;  ///< saved: the fields at the start of the step
};

ERA_REGISTER_DIMS(Integrator, PredictorCorrectorIntegrator, "predictorCorrector")

}  // namespace era
