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

namespace {

// The loops over flat ranges [begin, end) of Reals, on restrict pointers (no aliasing: vectorised)
// and by-value constants.

/// vh = v + dt/2 a, x += dt vh, v = vh + dt/2 a (the prediction for the evaluation).
void kickDrift(Real* __restrict x, Real* __restrict v, Real* __restrict vh, const Real* __restrict a, Index begin,
               Index end, Real dt, Real half) {
    for (Index k = begin; k < end; ++k) {
        vh[k] = v[k] + half * a[k];
        x[k] += dt * vh[k];
        v[k] = vh[k] + half * a[k];
    }
}

/// fh = f + dt/2 df/dt and the prediction f = fh + dt/2 df/dt.
void halfKick(Real* __restrict f, Real* __restrict fh, const Real* __restrict rate, Index begin, Index end,
              Real half) {
    for (Index k = begin; k < end; ++k) {
        fh[k] = f[k] + half * rate[k];
        f[k] = fh[k] + half * rate[k];
    }
}

/// f = fh + dt/2 df/dt from the new rates.
void secondKick(Real* __restrict f, const Real* __restrict fh, const Real* __restrict rate, Index begin, Index end,
                Real half) {
    for (Index k = begin; k < end; ++k) f[k] = fh[k] + half * rate[k];
}

}  // namespace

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

        EvolvedArrays<D>::forEachBlock(n, [&](Index begin, Index end) {
            const auto& v = fields_.velocity();  // saved: v(n+1/2)
            kickDrift(fields_.position(), v.value, v.saved, v.rate, begin * D, end * D, dt, half);
            for (const auto& f : fields_.others())  // saved: f(n+1/2)
                halfKick(f.value, f.saved, f.rate, begin * f.width, end * f.width, half);
        });

        evaluate(t + dt);

        fields_.bind(store, evolved);  // the evaluation may have moved the arrays
        EvolvedArrays<D>::forEachBlock(n, [&](Index begin, Index end) {
            for (const auto& f : fields_.fields())  // v among them
                secondKick(f.value, f.saved, f.rate, begin * f.width, end * f.width, half);
        });
        ratesCurrent = true;
    }

private:
    EvolvedArrays<D> fields_;  ///< saved: the fields at the half step
};

ERA_REGISTER_DIMS(Integrator, LeapfrogIntegrator, "leapfrog")

}  // namespace era
