// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `viscosity monaghanGingold` (MonaghanGingold.hpp for the pair function), with the
///   coefficients alpha (default 1) and beta (default 2) of each material, and optionally the
///   Balsara (1995, J. Comput. Phys. 121:357) switch, which lowers the viscosity where the flow
///   shears rather than compresses:
///       f_i = |div v|_i / (|div v|_i + |curl v|_i + 1e-4 c_i/h_i),   Pi_ij *= (f_i + f_j)/2,
///   with the SPH divergence and curl of v (r-z: div v gains v_r/r), a pair pass of its own
///   before the forces (the field `balsara`). Without the switch the forces run in vector lanes
///   where the forces stage offers them (ForcesViews::lanes; LaneForces.cpp, LaneSolidForces.cpp;
///   the per-set coefficients packed per particle): one decision a pass.
///
/// Usage
///   // constant/sphProperties, hydrodynamics
///   viscosity  monaghanGingold;
///   balsara    off;                    // on: the switch above
///   // constant/materialProperties, each material
///   viscosity  { alpha 1; beta 2; }

#include "sph/ArtificialViscosity.hpp"
#include "sph/MonaghanGingold.hpp"

#include <Eigen/Geometry>

#include <algorithm>

namespace era {

template <int D>
class MonaghanGingold final : public ArtificialViscosity<D> {
public:
    using Vector = typename Dim<D>::Vector;

    explicit MonaghanGingold(const Dictionary& dict) : balsara_(dict.getSwitchOrDefault("balsara", false)) {}
    /// For the log: the switch.
    std::string settings() const override { return balsara_ ? "with the Balsara switch" : ""; }
    bool hasLanes() const override { return !balsara_; }

    void initialise(const ParticleStore<D>& store, const Dictionary& materials) override {
        std::vector<std::string> names;
        for (const auto& set : store.sets()) names.push_back(set.material);
        alpha_ = viscosityCoefficient(names, materials, "alpha", 1);
        beta_ = viscosityCoefficient(names, materials, "beta", 2);
    }
    void registerFields(ParticleStore<D>& store) override {
        if (balsara_) store.addScalarField("balsara", Dimensions::none(), false, "Balsara switch");
    }

    /// The Balsara switch of every owned particle (the class description).
    struct SwitchBody {
        const Vector* x;
        const Vector* v;
        const Real* m;
        const Real* h;
        const Real* rho;
        const Real* c;
        Real* out;
        bool rz;
        struct Sums {
            Real div = 0;
            Vector3 curl = Vector3::Zero();
        };
        struct Own {};
        static void merge(Sums& into, const Sums& from) {
            into.div += from.div;
            into.curl += from.curl;
        }
        Own own(Index) const { return {}; }
        void pair(const PairGeometry<D>& g, Index i, Index j, const Own&, Sums& toI, Sums& toJ) const {
            if (!(g.r2 > 0)) return;
            // grad_i W(h_i) on i's side, grad_j W(h_j) = -dW_j/dr x_ij / r on j's, with v_ij reversed
            const Vector vji = v[j] - v[i];
            const Real along = vji.dot(g.xij) / g.r;
            const Vector3 across = toVector3<D>(vji).cross(toVector3<D>(g.xij)) / g.r;
            toI.div += m[j] * g.dWi * along;
            toI.curl += (m[j] * g.dWi) * across;
            toJ.div += m[i] * g.dWj * along;
            toJ.curl += (m[i] * g.dWj) * across;
        }
        void finish(Index i, const Own&, const Sums& sums) const {
            Real div = sums.div / rho[i];
            if (rz) div += v[i][0] / axisRadius(x[i], h[i]);
            div = std::abs(div);
            const Real curl = sums.curl.norm() / rho[i];
            out[i] = div / (div + curl + 1e-4 * c[i] / h[i] + small);
        }
    };

    void prepare(PairContext<D>& context, const Kernel<D>& kernel, ParticleStore<D>& store) override {
        if (!balsara_) return;
        const PairSpace<D> space = context.space(store);
        const auto& x = context.positions(store);
        const auto& h = context.scalar(store, "h");
        const auto& m = context.pairMasses(store, x, h);
        const auto& v = context.velocities(store);
        runPairPass(space, kernel,
                    SwitchBody{x.data(), v.data(), m.data(), h.data(), store.scalar("rho").data(),
                               store.scalar("cs").data(), store.scalar("balsara").data(), context.axisymmetric()});
        limiter_ = context.scalar(store, "balsara").data();
    }

    void forces(const PairSpace<D>& space, const Kernel<D>& kernel, const ForcesViews<D>& views) override {
        if (views.lanes) {
            views.lanes->forces(kernel, views, {alpha_, beta_});
            return;
        }
        if (balsara_)
            runForces(space, kernel, views,
                      MonaghanGingoldPair<true>{alpha_.data(), beta_.data(), views.c, views.rho, views.set, limiter_});
        else
            runForces(space, kernel, views,
                      MonaghanGingoldPair<false>{alpha_.data(), beta_.data(), views.c, views.rho, views.set, nullptr});
    }

private:
    bool balsara_;
    std::vector<Real> alpha_, beta_;
    const Real* limiter_ = nullptr;  ///< the switch with the ghosts' values
};

ERA_REGISTER_DIMS(ArtificialViscosity, MonaghanGingold, "monaghanGingold")

}  // namespace era
