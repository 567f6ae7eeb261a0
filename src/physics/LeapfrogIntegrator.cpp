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
        scalarHalf_.resize(evolved.scalars.size());
        for (std::size_t k = 0; k < evolved.scalars.size(); ++k)
            kick(store.scalar(evolved.scalars[k].field), store.scalar(evolved.scalars[k].rate), scalarHalf_[k]);
        vectorHalf_.resize(evolved.vectors.size());
        for (std::size_t k = 0; k < evolved.vectors.size(); ++k)
            kick(store.vector(evolved.vectors[k].field), store.vector(evolved.vectors[k].rate), vectorHalf_[k]);

        evaluate(t + dt);

#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) v[i] = vHalf_[i] + half * a[i];
        // Second half kick from the new rates.
        auto finish = [&](auto& f, const auto& dfdt, const auto& fh) {
#pragma omp parallel for schedule(static)
            for (Index i = 0; i < n; ++i) f[i] = fh[i] + half * dfdt[i];
        };
        for (std::size_t k = 0; k < evolved.scalars.size(); ++k)
            finish(store.scalar(evolved.scalars[k].field), store.scalar(evolved.scalars[k].rate), scalarHalf_[k]);
        for (std::size_t k = 0; k < evolved.vectors.size(); ++k)
            finish(store.vector(evolved.vectors[k].field), store.vector(evolved.vectors[k].rate), vectorHalf_[k]);
        ratesCurrent = true;
    }

private:
    std::vector<Vector> vHalf_;
    std::vector<std::vector<Real>> scalarHalf_;
    std::vector<std::vector<Vector>> vectorHalf_;
};

ERA_REGISTER_DIMS(Integrator, LeapfrogIntegrator, "leapfrog")

}  // namespace era
