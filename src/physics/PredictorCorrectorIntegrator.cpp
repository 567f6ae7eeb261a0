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
    using Vector = typename Dim<D>::Vector;

    explicit PredictorCorrectorIntegrator(const Dictionary&) {}

    bool leavesCurrentRates() const override { return false; }

    void step(ParticleStore<D>& store, const EvolvedFields& evolved, double t, double dt,
              const std::function<void(double)>& evaluate, bool& ratesCurrent) override {
        if (!ratesCurrent) evaluate(t);
        const Index n = store.size();
        const Real half = 0.5 * dt;
        auto& x = store.vector("x");
        auto& v = store.vector("v");
        const auto& a = store.vector("dvdt");

        // Keep the start of the step, then predict the midpoint.
        x0_ = x;
        v0_ = v;
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            x[i] = x0_[i] + half * v0_[i];
            v[i] = v0_[i] + half * a[i];
        }
        auto predict = [&](auto& f, const auto& dfdt, auto& f0) {
            f0 = f;
#pragma omp parallel for schedule(static)
            for (Index i = 0; i < n; ++i) f[i] = f0[i] + half * dfdt[i];
        };
        start_.apply(store, evolved, predict);

        evaluate(t + half);

#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            v[i] = v0_[i] + dt * a[i];
            x[i] = x0_[i] + half * (v0_[i] + v[i]);
        }
        auto correct = [&](auto& f, const auto& dfdt, auto& f0) {
#pragma omp parallel for schedule(static)
            for (Index i = 0; i < n; ++i) f[i] = f0[i] + dt * dfdt[i];
        };
        start_.apply(store, evolved, correct);
        // The rates in the store are those of the midpoint, not of the new state.
        ratesCurrent = false;
    }

private:
    std::vector<Vector> x0_, v0_;
    EvolvedCopies<D> start_;  ///< the evolved fields at the start of the step
};

ERA_REGISTER_DIMS(Integrator, PredictorCorrectorIntegrator, "predictorCorrector")

}  // namespace era
