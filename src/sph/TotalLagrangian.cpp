// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/TotalLagrangian.hpp"

#include "sph/ArtificialViscosity.hpp"
#include "sph/KernelMoment.hpp"
#include "sph/MonaghanGingold.hpp"
#include "sph/PairPass.hpp"

#include <Eigen/LU>

#include <algorithm>

namespace era {

template <int D>
void TotalLagrangian<D>::registerFields(ParticleStore<D>& store) const {
    store.addVectorField("xRef", Dimensions::length(), true, "position in the reference configuration");
    store.addScalarField("rhoRef", Dimensions::density(), true, "density in the reference configuration");
}

namespace {

/// F_i = sum_j V0_j (x_j - x_i) (C0_i grad_X W_ij)^T (the identity where unbonded) and
/// rho_i = rhoRef_i / det F_i where det F_i > 0 (the caller stops the run on an inverted F).
template <int D>
struct DeformationBody {
    using Tensor = typename Dim<D>::Tensor;
    const typename Dim<D>::Vector* x;
    const Real* m;
    const Real* rhoRef;
    const Tensor* correction;
    Tensor* deformation;
    Real* rho;

    struct Sums {
        Tensor F = Tensor::Zero();
    };
    struct Own {
        Real volume;
    };
    static void merge(Sums& into, const Sums& from) { into.F += from.F; }
    Own own(Index i) const { return {m[i] / rhoRef[i]}; }
    void pair(const PairGeometry<D>& g, Index i, Index j, const Own& self, Sums& toI, Sums& toJ) const {
        if (!(g.r2 > 0)) return;
        const typename Dim<D>::Vector xij = x[i] - x[j];
        toI.F -= (m[j] / rhoRef[j]) * xij * (correction[i] * g.gradW).transpose();
        toJ.F -= self.volume * xij * (correction[j] * g.gradW).transpose();
    }
    void finish(Index i, const Own&, const Sums& sums) const {
        const Tensor F = correction[i].isZero(0) ? Tensor(Tensor::Identity()) : sums.F;
        deformation[i] = F;
        const Real J = F.determinant();
        if (J > 0) rho[i] = rhoRef[i] / J;
    }
};

/// The total-Lagrangian forces (the class description of TotalLagrangian.hpp): the first
/// Piola-Kirchhoff stresses through the corrected reference gradients, the rate of F, the
/// hourglass control and the Monaghan-Gingold viscosity of the current configuration.
template <int D>
struct TotalLagrangianForcesBody {
    using Vector = typename Dim<D>::Vector;
    using Tensor = typename Dim<D>::Tensor;
    const Vector* x = nullptr;
    const Vector* v = nullptr;
    const Vector* xRef = nullptr;
    const Real* m = nullptr;
    const Real* rhoRef = nullptr;
    const Real* c = nullptr;
    const Real* h = nullptr;
    const Tensor* correction = nullptr;   ///< C0
    const Tensor* deformation = nullptr;  ///< F
    const Tensor* piola = nullptr;        ///< P C0
    const Kernel<D>* kernel = nullptr;
    Real hourglass = 0;
    MonaghanGingoldPair<false> viscosity{};
    const SolidStress<D>* solid = nullptr;
    const Tensor* S = nullptr;
    Tensor* dSdt = nullptr;
    Real* epsDot = nullptr;
    Vector* a = nullptr;
    Real* dedt = nullptr;
    Real* vsig = nullptr;

    struct Sums {
        Vector a = Vector::Zero();
        Real de = 0, signal = 0;
        Tensor Fdot = Tensor::Zero();
    };
    struct Own {
        Real volume, invMass;
        MonaghanGingoldPair<false>::Own viscous;
    };
    static void merge(Sums& into, const Sums& from) {
        into.a += from.a;
        into.de += from.de;
        into.signal = std::max(into.signal, from.signal);
        into.Fdot += from.Fdot;
    }
    Own own(Index i) const { return {m[i] / rhoRef[i], 1 / m[i], viscosity.own(i)}; }

    void pair(const PairGeometry<D>& g, Index i, Index j, const Own& self, Sums& toI, Sums& toJ) const {
        if (!(g.r2 > 0)) return;
        const Vector& gradW0 = g.gradW;  // grad_X W_ij of the reference configuration
        const Real V0j = m[j] / rhoRef[j], V0ij = self.volume * V0j;
        const Real invMassJ = 1 / m[j];
        const Vector vij = v[i] - v[j];
        // P_i C0_i g + P_j C0_j g: equal and opposite; each side's work of its own stress
        const Vector ownI = piola[i] * gradW0, ownJ = piola[j] * gradW0;
        const Vector stress = ownI + ownJ;
        toI.a += (V0ij * self.invMass) * stress;
        toJ.a -= (V0ij * invMassJ) * stress;
        toI.de -= (V0ij * self.invMass) * vij.dot(ownI);
        toJ.de -= (V0ij * invMassJ) * vij.dot(ownJ);
        toI.Fdot -= V0j * vij * (correction[i] * gradW0).transpose();
        toJ.Fdot -= self.volume * vij * (correction[j] * gradW0).transpose();
        const Vector xij = x[i] - x[j];
        const Real r2 = xij.squaredNorm();
        if (!(r2 > 0)) return;
        const Real r = std::sqrt(r2);
        if (hourglass > 0) {
            // the pair's separation against the one F_i and F_j predict: a pair force along x_ij,
            // whose work leaves e
            const Vector& Xij = g.xij;
            const Vector unit = xij / r;
            const Real mismatch = ((deformation[i] + deformation[j]) * Xij - 2 * xij).dot(unit);
            const Real modulus = 0.5 * (rhoRef[i] * c[i] * c[i] + rhoRef[j] * c[j] * c[j]);
            const Vector f = (0.5 * hourglass * V0ij * g.W * modulus / g.r2 * mismatch) * unit;
            const Real work = 0.5 * f.dot(vij);
            toI.a += self.invMass * f;
            toJ.a -= invMassJ * f;
            toI.de -= self.invMass * work;
            toJ.de -= invMassJ * work;
        }
        // the artificial viscosity of the current configuration
        const Real vdotx = vij.dot(xij);
        if (vdotx < 0 && r < kernel->support() * std::max(h[i], h[j])) {
            Real signal = 0;
            const Real Pi = viscosity(i, j, self.viscous, r2, 0.5 * (h[i] + h[j]), vdotx, signal);
            const Vector gradW = (kernel->meanDWdr(r, h[i], h[j]) / r) * xij;
            const Real viscousWork = 0.5 * Pi * vij.dot(gradW);
            toI.a -= (m[j] * Pi) * gradW;
            toJ.a += (m[i] * Pi) * gradW;
            toI.de += m[j] * viscousWork;
            toJ.de += m[i] * viscousWork;
            toI.signal = std::max(toI.signal, signal);
            toJ.signal = std::max(toJ.signal, signal);
        }
    }

    void finish(Index i, const Own& self, const Sums& sums) const {
        if (solid) solid->rates(i, Tensor(sums.Fdot * deformation[i].inverse()), 0, S[i], dSdt[i], epsDot[i]);
        a[i] += sums.a;
        dedt[i] += sums.de;
        vsig[i] = viscosity.signalSpeed(i, self.viscous, sums.signal);
    }
};

}  // namespace

template <int D>
PairSpace<D> TotalLagrangian<D>::referenceSpace(const ParticleStore<D>& store) const {
    return {referenceList_, store.vector("xRef").data(), store.scalar("h").data(), store.size()};
}

template <int D>
void TotalLagrangian<D>::initialise(ParticleStore<D>& store, const Dictionary& materials) {
    if (solid_ && solid_->artificialStress())
        throw Error("formulation totalLagrangian is free of the tensile instability: remove the artificialStress "
                    "entries of the materials",
                    materials.where());
    std::vector<std::string> names;
    for (const auto& set : store.sets()) names.push_back(set.material);
    alpha_ = viscosityCoefficient(names, materials, "alpha", 1);
    beta_ = viscosityCoefficient(names, materials, "beta", 2);
    set_.assign(store.size(), 0);
    for (std::size_t k = 0; k < store.sets().size(); ++k)
        for (Index i = store.sets()[k].begin; i < store.sets()[k].end; ++i) set_[i] = static_cast<int>(k);

    auto& xRef = store.vector("xRef");
    auto& rhoRef = store.scalar("rhoRef");
    const Index n = store.size();
    const bool read = std::any_of(rhoRef.begin(), rhoRef.end(), [](Real r) { return r > 0; });
    if (!read) {
        xRef = store.vector("x");
        rhoRef = store.scalar("rho");
    }
    const auto& h = store.scalar("h");
    const auto& m = store.scalar("m");
    referenceList_.build(xRef, h, kernel_.support(), n);
    referenceCorrection_.resize(n);
    // C0 of the reference lattice; F = I there, corners included (a corner's det M is about
    // 0.14); a particle without the neighbours to span the space (det M ~ 0) is unbonded, C0 = 0
    runPairPass(referenceSpace(store), kernel_,
                KernelMomentBody<D>{m.data(), rhoRef.data(), referenceCorrection_.data(), 1e-6, Tensor::Zero()});
    deformation_.assign(n, Tensor::Identity());
}

template <int D>
void TotalLagrangian<D>::deformationGradients(ParticleStore<D>& store) {
    const auto& x = store.vector("x");
    const auto& xRef = store.vector("xRef");
    const auto& rhoRef = store.scalar("rhoRef");
    auto& rho = store.scalar("rho");
    const Index n = store.size();
    runPairPass(referenceSpace(store), kernel_,
                DeformationBody<D>{x.data(), store.scalar("m").data(), rhoRef.data(), referenceCorrection_.data(),
                                   deformation_.data(), rho.data()});
    Index inverted = -1;
#pragma omp parallel for schedule(static) reduction(max : inverted)
    for (Index i = 0; i < n; ++i)
        if (!(deformation_[i].determinant() > 0)) inverted = std::max(inverted, i);
    if (inverted >= 0) {
        const auto& set = store.sets()[store.setOf(inverted)];
        throw Error(str() << "formulation totalLagrangian: the deformation gradient of particle "
                          << inverted - set.begin << " of set '" << set.name << "' (x = ("
                          << x[inverted].transpose() << "), reference (" << xRef[inverted].transpose()
                          << ")) is inverted, det F = " << deformation_[inverted].determinant()
                          << ": the body has folded through itself");
    }
}

template <int D>
void TotalLagrangian<D>::forces(ParticleStore<D>& store) {
    const Index n = store.size();
    const auto& x = store.vector("x");
    const auto& v = store.vector("v");
    const auto& xRef = store.vector("xRef");
    const auto& rhoRef = store.scalar("rhoRef");
    const auto& m = store.scalar("m");
    const auto& h = store.scalar("h");
    const auto& rho = store.scalar("rho");
    const auto& c = store.scalar("cs");
    const auto& p = store.scalar("p");
    auto& a = store.vector("dvdt");
    auto& dedt = store.scalar("dedt");
    auto& vsig = store.scalar("vsig");
    const Tensor* S = solid_ ? store.tensor("S").data() : nullptr;
    Tensor* dSdt = solid_ ? store.tensor("dSdt").data() : nullptr;
    Real* epsDot = solid_ ? store.scalar("epsDot").data() : nullptr;
    const MonaghanGingoldPair<false> viscosity{alpha_.data(), beta_.data(), c.data(), rho.data(), set_.data(), nullptr};
    // P_i C0_i of every particle, the pairs' stress terms
    piolaCorrected_.resize(n);
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
        Tensor sigma = -p[i] * Tensor::Identity();
        if (S) sigma += S[i];
        const Tensor& F = deformation_[i];
        piolaCorrected_[i] = F.determinant() * sigma * F.inverse().transpose() * referenceCorrection_[i];
    }
    TotalLagrangianForcesBody<D> body;
    body.x = x.data();
    body.v = v.data();
    body.xRef = xRef.data();
    body.m = m.data();
    body.rhoRef = rhoRef.data();
    body.c = c.data();
    body.h = h.data();
    body.correction = referenceCorrection_.data();
    body.deformation = deformation_.data();
    body.piola = piolaCorrected_.data();
    body.kernel = &kernel_;
    body.hourglass = hourglass_;
    body.viscosity = viscosity;
    body.solid = solid_;
    body.S = S;
    body.dSdt = dSdt;
    body.epsDot = epsDot;
    body.a = a.data();
    body.dedt = dedt.data();
    body.vsig = vsig.data();
    runPairPass(referenceSpace(store), kernel_, body);
}

template class TotalLagrangian<1>;
template class TotalLagrangian<2>;
template class TotalLagrangian<3>;

}  // namespace era
