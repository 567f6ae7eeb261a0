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

namespace {

// The loops over flat ranges [begin, end) of Reals, on restrict pointers (no aliasing: vectorised)
// and by-value constants.

/// x0 = x, x = x0 + dt/2 v (v still v(n)).
void predictPosition(Real* __restrict x, Real* __restrict x0, const Real* __restrict v, Index begin, Index end,
                     Real half) {
    for (Index k = begin; k < end; ++k) {
        x0[k] = x[k];
        x[k] = x0[k] + half * v[k];
    }
}

/// f0 = f, f = f0 + dt/2 df/dt.
void predict(Real* __restrict f, Real* __restrict f0, const Real* __restrict rate, Index begin, Index end,
             Real half) {
    for (Index k = begin; k < end; ++k) {
        f0[k] = f[k];
        f[k] = f0[k] + half * rate[k];
    }
}

/// v = v0 + dt a*, x = x0 + dt/2 (v0 + v).
void correctMotion(Real* __restrict x, const Real* __restrict x0, Real* __restrict v, const Real* __restrict v0,
                   const Real* __restrict a, Index begin, Index end, Real dt, Real half) {
    for (Index k = begin; k < end; ++k) {
        v[k] = v0[k] + dt * a[k];
        x[k] = x0[k] + half * (v0[k] + v[k]);
    }
}

/// f = f0 + dt (df/dt)*.
void correct(Real* __restrict f, const Real* __restrict f0, const Real* __restrict rate, Index begin, Index end,
             Real dt) {
    for (Index k = begin; k < end; ++k) f[k] = f0[k] + dt * rate[k];
}

}  // namespace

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
        fields_.bind(store, evolved, true);

        // saved: the fields at the start of the step (v0 among them)
        EvolvedArrays<D>::forEachBlock(n, [&](Index begin, Index end) {
            predictPosition(fields_.position(), fields_.positionSaved(), fields_.velocity().value, begin * D,
                            end * D, half);
            for (const auto& f : fields_.fields())  // v after x
                predict(f.value, f.saved, f.rate, begin * f.width, end * f.width, half);
        });

        evaluate(t + half);

        fields_.bind(store, evolved, true);  // the evaluation may have moved the arrays
        EvolvedArrays<D>::forEachBlock(n, [&](Index begin, Index end) {
            const auto& v = fields_.velocity();
            correctMotion(fields_.position(), fields_.positionSaved(), v.value, v.saved, v.rate, begin * D, end * D,
                          dt, half);
            for (const auto& f : fields_.others())
                correct(f.value, f.saved, f.rate, begin * f.width, end * f.width, dt);
        });
        // The rates in the store are those of the midpoint, not of the new state.
        ratesCurrent = false;
    }

private:
    EvolvedArrays<D> fields_;  ///< saved: the fields at the start of the step
};

ERA_REGISTER_DIMS(Integrator, PredictorCorrectorIntegrator, "predictorCorrector")

}  // namespace era
