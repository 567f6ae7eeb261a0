// SPDX-License-Identifier: GPL-3.0-or-later
#include "sph/TotalLagrangian.hpp"

#include "sph/ArtificialViscosity.hpp"
#include "sph/MonaghanGingold.hpp"

#include <Eigen/LU>

#include <algorithm>

namespace era {

template <int D>
void TotalLagrangian<D>::registerFields(ParticleStore<D>& store) const {
    store.addVectorField("xRef", Dimensions::length(), true, "position in the reference configuration");
    store.addScalarField("rhoRef", Dimensions::density(), true, "density in the reference configuration");
}

template <int D>
bool TotalLagrangian<D>::referenceGradient(const std::vector<Vector>& xRef, const std::vector<Real>& h, Index i,
                                           Index j, Vector& gradW) const {
    const Vector Xij = xRef[i] - xRef[j];
    const Real r = Xij.norm();
    if (r >= kernel_.support() * std::max(h[i], h[j]) || r == 0) return false;
    gradW = (kernel_.meanDWdr(r, h[i], h[j]) / r) * Xij;
    return true;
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
    const auto& offsets = referenceList_.offsets();
    const auto& neighbours = referenceList_.neighbours();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
        // M_i = sum_j V0_j (X_j - X_i) (grad_X W_ij)^T, the lattice's moment C0_i inverts
        Tensor moment = Tensor::Zero();
        Vector gradW;
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbours[k];
            if (!referenceGradient(xRef, h, i, j, gradW)) continue;
            moment -= (m[j] / rhoRef[j]) * (xRef[i] - xRef[j]) * gradW.transpose();
        }
        // F = I in the reference, corners included (a corner's det M is about 0.14); a particle
        // without the neighbours to span the space (det M ~ 0) is unbonded, F = I
        referenceCorrection_[i] =
            std::abs(moment.determinant()) > 1e-6 ? Tensor(moment.inverse().transpose()) : Tensor::Zero();
    }
    deformation_.assign(n, Tensor::Identity());
}

template <int D>
void TotalLagrangian<D>::deformationGradients(ParticleStore<D>& store) {
    const auto& x = store.vector("x");
    const auto& xRef = store.vector("xRef");
    const auto& rhoRef = store.scalar("rhoRef");
    const auto& m = store.scalar("m");
    const auto& h = store.scalar("h");
    auto& rho = store.scalar("rho");
    const Index n = store.size();
    const auto& offsets = referenceList_.offsets();
    const auto& neighbours = referenceList_.neighbours();
    Index inverted = -1;
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
        Tensor F = Tensor::Zero();
        Vector gradW;
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbours[k];
            if (!referenceGradient(xRef, h, i, j, gradW)) continue;
            F += (m[j] / rhoRef[j]) * (x[j] - x[i]) * (referenceCorrection_[i] * gradW).transpose();
        }
        if (referenceCorrection_[i].isZero(0)) F = Tensor::Identity();  // unbonded
        deformation_[i] = F;
        const Real J = F.determinant();
        if (J > 0) {
            rho[i] = rhoRef[i] / J;
        } else {
#pragma omp critical
            inverted = std::max(inverted, i);
        }
    }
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
    const auto& offsets = referenceList_.offsets();
    const auto& neighbours = referenceList_.neighbours();
    const Real support = kernel_.support();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
        const Real V0i = m[i] / rhoRef[i];
        const auto viscousI = viscosity.own(i);
        Vector ai = Vector::Zero();
        Tensor Fdot = Tensor::Zero();
        Real dei = 0, signal = 0;
        Vector gradW0;
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbours[k];
            if (!referenceGradient(xRef, h, i, j, gradW0)) continue;
            const Real V0j = m[j] / rhoRef[j];
            const Vector vij = v[i] - v[j];
            // P_i C0_i g + P_j C0_j g: equal and opposite on j
            ai += (V0i * V0j / m[i]) * (piolaCorrected_[i] + piolaCorrected_[j]) * gradW0;
            const Vector own = piolaCorrected_[i] * gradW0;
            dei -= (V0i * V0j / m[i]) * vij.dot(own);
            Fdot -= V0j * vij * (referenceCorrection_[i] * gradW0).transpose();
            const Vector xij = x[i] - x[j];
            const Real r = xij.norm();
            if (hourglass_ > 0 && r > 0) {
                // hourglass control: the pair's separation against the one F_i and F_j predict,
                // a pair force along x_ij; its work leaves e
                const Vector Xij = xRef[i] - xRef[j];
                const Real r0 = Xij.norm();
                const Vector unit = xij / r;
                const Real mismatch = ((deformation_[i] + deformation_[j]) * Xij - 2 * xij).dot(unit);
                const Real modulus = 0.5 * (rhoRef[i] * c[i] * c[i] + rhoRef[j] * c[j] * c[j]);
                const Real w0 = kernel_.meanW(r0, h[i], h[j]);
                const Vector f = (0.5 * hourglass_ * V0i * V0j * w0 * modulus / (r0 * r0) * mismatch) * unit;
                ai += f / m[i];
                dei -= 0.5 * f.dot(vij) / m[i];
            }
            // the artificial viscosity of the current configuration
            const Real hij = 0.5 * (h[i] + h[j]);
            const Real vdotx = vij.dot(xij);
            if (vdotx < 0 && r > 0 && r < support * std::max(h[i], h[j])) {
                const Real Pi = viscosity(i, j, viscousI, r * r, hij, vdotx, signal);
                const Vector gradW = (kernel_.meanDWdr(r, h[i], h[j]) / r) * xij;
                ai -= m[j] * Pi * gradW;
                dei += 0.5 * m[j] * Pi * vij.dot(gradW);
            }
        }
        if (solid_) solid_->rates(i, Tensor(Fdot * deformation_[i].inverse()), 0, S[i], dSdt[i], epsDot[i]);
        a[i] += ai;
        dedt[i] += dei;
        vsig[i] = viscosity.signalSpeed(i, viscousI, signal);
    }
}

template class TotalLagrangian<1>;
template class TotalLagrangian<2>;
template class TotalLagrangian<3>;

}  // namespace era
