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
    using Vector = typename Dim<D>::Vector;

    explicit LeapfrogIntegrator(const Dictionary&) {}

    void step(ParticleStore<D>& store, const EvolvedFields& evolved, double t, double dt,
              const std::function<void(double)>& evaluate, bool& ratesCurrent) override {
        if (!ratesCurrent) evaluate(t);
        const Index n = store.size();
        const Real half = 0.5 * dt;

        auto& x = store.vector("x");
        auto& v = store.vector("v");
        auto& a = store.vector("dvdt");
        vHalf_.resize(n);
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            vHalf_[i] = v[i] + half * a[i];
            x[i] += dt * vHalf_[i];
            v[i] = vHalf_[i] + half * a[i];  // prediction for the evaluation
        }

        // Half kick of every evolved field (kept in fh) and its prediction for the evaluation.
        auto kick = [&](auto& f, const auto& dfdt, auto& fh) {
            fh.resize(n);
#pragma omp parallel for schedule(static)
            for (Index i = 0; i < n; ++i) {
                fh[i] = f[i] + half * dfdt[i];
                f[i] = fh[i] + half * dfdt[i];
            }
        };
        half_.apply(store, evolved, kick);

        evaluate(t + dt);

#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) v[i] = vHalf_[i] + half * a[i];
        // Second half kick from the new rates.
        auto finish = [&](auto& f, const auto& dfdt, auto& fh) {
#pragma omp parallel for schedule(static)
            for (Index i = 0; i < n; ++i) f[i] = fh[i] + half * dfdt[i];
        };
        half_.apply(store, evolved, finish);
        ratesCurrent = true;
    }

private:
    std::vector<Vector> vHalf_;
    EvolvedCopies<D> half_;  ///< the evolved fields at the half step
};

ERA_REGISTER_DIMS(Integrator, LeapfrogIntegrator, "leapfrog")

}  // namespace era
