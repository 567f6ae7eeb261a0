// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   `density generalised`: the paper's equation 2 read per pair. Equation 2 switches per pair:
///   continuity where |rho_i/rho_j - 1| > xi, summation otherwise. Read per pair, the continuity
///   term of a dissimilar neighbour j is the rate of rho_i V_j W_ij (V_j = m_j/rho_j): the
///   neighbour counts as volume filled with i's own density. The summation then reads
///       rho_i = sum_{similar j} m_j W_ij + rho_i sum_{dissimilar j} V_j W_ij
///   and is solved for rho_i:
///       rho_i = sum_{similar j} m_j W_ij / (1 - sum_{dissimilar j} V_j W_ij),
///   with V_j from the previous evaluation, W_ij = W(r, h_i), self included in the similar sum.
///   Away from interfaces every pair is similar and this is the summation density; at a
///   copper/gas interface the gas sees the copper as gas-filled volume, so neither side's
///   density is smeared by the other's mass (the "compositing density" of the paper's
///   reference [10]). A particle with no similar neighbour sums over all of them: for it the
///   solved form is degenerate (with V_i = m_i/rho_i any density solves it at full kernel
///   coverage, and only zero at a free surface, where its h would run away). A particle whose
///   neighbourhood is nearly all dissimilar keeps at least its similar part doubled (the
///   denominator is bounded below by 1/2).
///
/// Usage (constant/sphProperties, hydrodynamics)
///   density  generalised;
///   xi       0.2;          // the similarity threshold of equation 2 (> 0)

#include "sph/DensityPolicy.hpp"

namespace era {

template <int D>
class GeneralisedDensity final : public SummedDensity<D> {
public:
    explicit GeneralisedDensity(const Dictionary& dict) : xi_(dict.getScalarOrDefault("xi", Dimensions::none(), 0.2)) {
        if (!(xi_ > 0)) throw Error("xi must be positive", dict.where("xi"));
    }
    std::string settings() const override { return str() << "xi " << xi_; }

    /// The pair body: each side classifies the other by its density ratio, within its own support.
    struct Body {
        DensityViews f;
        const Kernel<D>& kernel;
        Real xi, support;
        struct Sums {
            Real similar = 0, dissimilarVolume = 0, all = 0;
            bool anySimilar = false;
        };
        struct Own {
            Real reach2;
        };
        static void merge(Sums& into, const Sums& from) {
            into.similar += from.similar;
            into.dissimilarVolume += from.dissimilarVolume;
            into.all += from.all;
            into.anySimilar = into.anySimilar || from.anySimilar;
        }
        Own own(Index i) const { return {support * support * f.h[i] * f.h[i]}; }
        /// j as the particle a sees it (W of a's h): similar mass or dissimilar volume.
        [[gnu::always_inline]] void side(Index a, Index b, Real w, bool inSupport, Sums& to) const {
            to.all += f.m[b] * w;
            if (std::abs(f.rho[a] / f.rho[b] - 1) > xi) {
                to.dissimilarVolume += f.m[b] / f.rho[b] * w;
            } else {
                to.similar += f.m[b] * w;
                to.anySimilar = to.anySimilar || inSupport;
            }
        }
        void pair(const PairGeometry<D>& g, Index i, Index j, const Own& self, Sums& toI, Sums& toJ) const {
            side(i, j, g.Wi, g.r2 < self.reach2, toI);
            side(j, i, g.Wj, g.r2 < support * support * f.h[j] * f.h[j], toJ);
        }
        void finish(Index i, const Own&, const Sums& sums) const {
            const Real self = f.m[i] * kernel.W0(f.h[i]);
            f.out[i] = sums.anySimilar ? (self + sums.similar) / std::max<Real>(0.5, 1 - sums.dissimilarVolume)
                                       : self + sums.all;
        }
    };

protected:
    void sum(const PairSpace<D>& space, const Kernel<D>& kernel, const DensityViews& views,
             ParticleStore<D>&) override {
        runPairPass(space, kernel, Body{views, kernel, xi_, kernel.support()});
    }

private:
    Real xi_;
};

ERA_REGISTER_DIMS(DensityPolicy, GeneralisedDensity, "generalised")

}  // namespace era
