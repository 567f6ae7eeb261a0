// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `density generalisedSwitch`: the paper's equation 2 read per particle. A particle with any
///   neighbour j within its support with |rho_i/rho_j - 1| > xi keeps the density evolved by the
///   continuity equation (ContinuityDensity); every other particle takes the summation density.
///   The field densitySwitch shows which (1: continuity). A shock makes neighbours dissimilar too,
///   and there this reading is continuity (hydro/sodShockTube1D: docs of the tutorial).
///
/// Usage (constant/sphProperties, hydrodynamics)
///   density  generalisedSwitch;
///   xi       0.2;          // the similarity threshold of equation 2 (> 0)

#include "sph/DensityPolicy.hpp"

namespace era {

template <int D>
class GeneralisedSwitchDensity final : public SummedDensity<D> {
public:
    explicit GeneralisedSwitchDensity(const Dictionary& dict)
        : xi_(dict.getScalarOrDefault("xi", Dimensions::none(), 0.2)) {
        if (!(xi_ > 0)) throw Error("xi must be positive", dict.where("xi"));
    }
    std::string settings() const override { return str() << "xi " << xi_; }
    bool evolvesDensity() const override { return true; }
    void registerFields(ParticleStore<D>& store) override { addDensitySwitchField(store); }

    /// The pair body: the summed density, and whether a neighbour within the support is dissimilar.
    struct Body {
        DensityViews f;
        const Kernel<D>& kernel;
        Real* switched;
        Real xi, support;
        struct Sums {
            Real similar = 0;
            bool interface = false;
        };
        struct Own {
            Real reach2;
        };
        static void merge(Sums& into, const Sums& from) {
            into.similar += from.similar;
            into.interface = into.interface || from.interface;
        }
        Own own(Index i) const { return {support * support * f.h[i] * f.h[i]}; }
        void pair(const PairGeometry<D>& g, Index i, Index j, const Own& self, Sums& toI, Sums& toJ) const {
            const bool dissimilarI = std::abs(f.rho[i] / f.rho[j] - 1) > xi;
            const bool dissimilarJ = std::abs(f.rho[j] / f.rho[i] - 1) > xi;
            toI.similar += f.m[j] * g.Wi;
            toI.interface = toI.interface || (dissimilarI && g.r2 < self.reach2);
            toJ.similar += f.m[i] * g.Wj;
            toJ.interface = toJ.interface || (dissimilarJ && g.r2 < support * support * f.h[j] * f.h[j]);
        }
        void finish(Index i, const Own&, const Sums& sums) const {
            switched[i] = sums.interface ? 1 : 0;
            f.out[i] = sums.interface ? f.rho[i] : f.m[i] * kernel.W0(f.h[i]) + sums.similar;
        }
    };

protected:
    void sum(const PairSpace<D>& space, const Kernel<D>& kernel, const DensityViews& views,
             ParticleStore<D>& store) override {
        runPairPass(space, kernel, Body{views, kernel, store.scalar("densitySwitch").data(), xi_, kernel.support()});
    }

private:
    Real xi_;
};

ERA_REGISTER_DIMS(DensityPolicy, GeneralisedSwitchDensity, "generalisedSwitch")

}  // namespace era
