// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   How the density of the particles is found: a family chosen by the keyword `density` of the
///   hydrodynamics package, one file a policy (`sphSolve -list density`):
///     summation          rho_i = sum_j m_j W_ij(h_i), self included (SummationDensity.cpp)
///     continuity         drho_i/dt = rho_i sum_j V_j v_ij . grad_i W_ij (ContinuityDensity.cpp)
///     generalised        the paper's equation 2 read per pair (GeneralisedDensity.cpp)
///     generalisedSwitch  equation 2 read per particle (GeneralisedSwitchDensity.cpp)
///     ownMassSummation   Spheral's own-mass summation across sets (OwnMassSummationDensity.cpp)
///     hybridSummation    summed where the kernel is complete, continuity at free surfaces
///                        (HybridSummationDensity.cpp)
///   A summed policy runs its pair body through the pair pass in the density stage (each pair
///   once, i's share with W(r, h_i), j's with W(r, h_j)). A policy that evolves the density by
///   the continuity equation takes its rate from the forces pass, which sums V_j v_ij . grad W
///   with the momentum (the kernel gradient is computed there anyway); rateMask says where it
///   applies. In r-z the masses are the areal masses mu_j (PairContext::pairMasses).
///   Particle masses never change: every policy conserves mass exactly.
///
/// Usage (constant/sphProperties, hydrodynamics)
///   density  summation;     // or a policy above, with its own entries (xi, shepardLimit ...)

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "kernels/Kernel.hpp"
#include "particles/ParticleStore.hpp"
#include "sph/PairContext.hpp"

#include <memory>
#include <string>
#include <vector>

namespace era {

template <int D>
class DensityPolicy {
public:
    using Registry = era::Registry<DensityPolicy<D>, const Dictionary&>;
    static const char* familyName() { return "density"; }

    /// The policy named by `density` in `dict` (summation when absent).
    static std::unique_ptr<DensityPolicy> New(const Dictionary& dict);
    virtual ~DensityPolicy() = default;

    /// The keyword the policy was chosen by.
    const std::string& keyword() const { return keyword_; }
    /// The policy's entries for the log (e.g. "xi 0.2"); empty by default.
    virtual std::string settings() const { return {}; }

    /// Fields of the policy's own (densitySwitch ...); none by default.
    virtual void registerFields(ParticleStore<D>& /*store*/) {}
    /// The density is an evolved field with the rate drhodt of the forces pass.
    virtual bool evolvesDensity() const { return false; }
    /// Where the continuity rate applies when the policy evolves the density: null for every
    /// particle, else the particles with mask[i] != 0.
    virtual const Real* rateMask(const ParticleStore<D>& /*store*/) const { return nullptr; }
    /// The density stage: the density of every owned particle.
    virtual void compute(PairContext<D>& context, const Kernel<D>& kernel, ParticleStore<D>& store) = 0;

private:
    std::string keyword_;
};

/// What a summed density's pair body reads, with the ghosts' values: the pair masses (areal in
/// r-z), the density of the last evaluation, the set index, and where it writes the new density.
struct DensityViews {
    const Real* m;
    const Real* rho;
    const int* set;
    const Real* h;
    Real* out;
};

/// The pair body of a plain summed density, rho_i = m_i W(0, h_i) + sum_j mass(i, j) W(r, h_i):
/// `Mass` says what neighbour j brings to i's sum (m_j for the summation, or m_i across sets for
/// the own-mass summation); j's share is mass(j, i) W(r, h_j).
template <int D, class Mass>
struct MassSumBody {
    DensityViews f;
    const Kernel<D>& kernel;
    Mass mass;
    struct Sums {
        Real rho = 0;
    };
    struct Own {};
    static void merge(Sums& into, const Sums& from) { into.rho += from.rho; }
    Own own(Index) const { return {}; }
    void pair(const PairGeometry<D>& g, Index i, Index j, const Own&, Sums& toI, Sums& toJ) const {
        toI.rho += mass(i, j) * g.Wi;
        toJ.rho += mass(j, i) * g.Wj;
    }
    void finish(Index i, const Own&, const Sums& sums) const { f.out[i] = f.m[i] * kernel.W0(f.h[i]) + sums.rho; }
};

/// The field of the policies that switch between a summed and a continuity density.
template <int D>
void addDensitySwitchField(ParticleStore<D>& store) {
    store.addScalarField("densitySwitch", Dimensions::none(), true,
                         "1 where the continuity density is kept, 0 where it sums");
}

/// A policy that sums: gathers the views, runs `sum` (the policy's pair pass) into a new
/// density, which then replaces the store's.
template <int D>
class SummedDensity : public DensityPolicy<D> {
public:
    void compute(PairContext<D>& context, const Kernel<D>& kernel, ParticleStore<D>& store) override;

protected:
    virtual void sum(const PairSpace<D>& space, const Kernel<D>& kernel, const DensityViews& views,
                     ParticleStore<D>& store) = 0;

private:
    std::vector<Real> rhoNew_;
};

extern template class DensityPolicy<1>;
extern template class DensityPolicy<2>;
extern template class DensityPolicy<3>;
extern template class SummedDensity<1>;
extern template class SummedDensity<2>;
extern template class SummedDensity<3>;

}  // namespace era
