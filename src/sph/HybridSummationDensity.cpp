// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `density hybridSummation`: the summation density where i's kernel is complete, the
///   continuity density where it is not (free surfaces), blended between. With the Shepard sum
///   S_i = sum_j V_j W_ij (self included, V_j of the previous evaluation), the summed share is
///   w_i = 1 for S_i >= `shepardLimit`, 0 below shepardLimit - `shepardBlend`, linear between, and
///       rho_i = w_i sum_j m_j W_ij + (1 - w_i) rho_i,continuity
///   (Spheral's HybridSumDensity has the switch alone); densitySwitch is 1 - w_i. A fully summed
///   particle's density has no rate: it keeps the summed value through the step, and the volumes
///   of the next sum are summed ones. Inside a solid the density then follows the positions, so an
///   odd-even density mode, which the continuity equation does not see, cannot grow (the r-z
///   axis column of solids/taylorBarCopperRZ), and a free surface has no deficit. The blend
///   matters: the summed density of a particle with S_i = 0.95 is about 5 % below its continuity
///   density, and a switch without it (shepardBlend 0) changes the density, and the pressure, by
///   that much in one step whenever a particle at a moving surface crosses the limit; each such
///   jump puts an error of the time integration into the total energy (the tutorial's README
///   gives the measured drift with and without the blend).
///
/// Usage (constant/sphProperties, hydrodynamics)
///   density       hybridSummation;
///   shepardLimit  0.95;    // summed from this Shepard sum up, in (0, 1]
///   shepardBlend  0.05;    // blended with the continuity density over this width below it, [0, limit)

#include "sph/DensityPolicy.hpp"

namespace era {

template <int D>
class HybridSummationDensity final : public SummedDensity<D> {
public:
    explicit HybridSummationDensity(const Dictionary& dict)
        : limit_(dict.getScalarOrDefault("shepardLimit", Dimensions::none(), 0.95)),
          blend_(dict.getScalarOrDefault("shepardBlend", Dimensions::none(), 0.05)) {
        if (!(limit_ > 0 && limit_ <= 1)) throw Error("shepardLimit must be in (0, 1]", dict.where("shepardLimit"));
        if (!(blend_ >= 0 && blend_ < limit_))
            throw Error("shepardBlend must be in [0, shepardLimit)", dict.where("shepardBlend"));
    }
    std::string settings() const override { return str() << "shepardLimit " << limit_ << ", shepardBlend " << blend_; }
    bool evolvesDensity() const override { return true; }
    const Real* rateMask(const ParticleStore<D>& store) const override { return store.scalar("densitySwitch").data(); }
    void registerFields(ParticleStore<D>& store) override { addDensitySwitchField(store); }

    /// The pair body: the summed density and the Shepard sum.
    struct Body {
        DensityViews f;
        const Kernel<D>& kernel;
        Real* switched;
        Real limit, blend;
        struct Sums {
            Real similar = 0, shepard = 0;
        };
        struct Own {};
        static void merge(Sums& into, const Sums& from) {
            into.similar += from.similar;
            into.shepard += from.shepard;
        }
        Own own(Index) const { return {}; }
        void pair(const PairGeometry<D>& g, Index i, Index j, const Own&, Sums& toI, Sums& toJ) const {
            toI.similar += f.m[j] * g.Wi;
            toI.shepard += f.m[j] / f.rho[j] * g.Wi;
            toJ.similar += f.m[i] * g.Wj;
            toJ.shepard += f.m[i] / f.rho[i] * g.Wj;
        }
        void finish(Index i, const Own&, const Sums& sums) const {
            const Real w0 = kernel.W0(f.h[i]);
            const Real shepard = f.m[i] / f.rho[i] * w0 + sums.shepard;
            // the summed share: 1 from the Shepard limit up, 0 below limit - blend, linear between
            const Real summedShare =
                blend > 0 ? std::clamp<Real>((shepard - limit) / blend + 1, 0, 1) : (shepard >= limit ? 1 : 0);
            switched[i] = 1 - summedShare;
            f.out[i] = summedShare * (f.m[i] * w0 + sums.similar) + (1 - summedShare) * f.rho[i];
        }
    };

protected:
    void sum(const PairSpace<D>& space, const Kernel<D>& kernel, const DensityViews& views,
             ParticleStore<D>& store) override {
        runPairPass(space, kernel, Body{views, kernel, store.scalar("densitySwitch").data(), limit_, blend_});
    }

private:
    Real limit_, blend_;
};

ERA_REGISTER_DIMS(DensityPolicy, HybridSummationDensity, "hybridSummation")

}  // namespace era
