// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The deviatoric stress of solids, as the hydrodynamics package uses it when a material of
///   the scene declares a `strength` other than `none` (a scene without one allocates none of
///   these fields and runs none of this). The total stress is sigma = -p I + S.
///
///   Stress rate, hypoelastic with the Jaumann rate (objective under rigid rotation; Libersky &
///   Petschek 1991, Lecture Notes in Physics 395:248; Gray, Monaghan & Swift 2001):
///     dS/dt = 2 G (D - tr(D)/3 I) + W S - S W,  D = (L + L^T)/2,  W = (L - L^T)/2,
///   with the SPH velocity gradient L_i = sum_j V_j (v_j - v_i) (grad_i W_ij)^T, V_j = m_j/rho_j
///   (r-z: mu_j/rho_j), optionally corrected by K_i^-1, K_i = sum_j V_j (x_j - x_i) (grad_i W_ij)^T
///   (Randles & Libersky 1996, Comput. Methods Appl. Mech. Engrg. 139:375), which makes it exact
///   for linear fields and accurate at free surfaces.
///   Below three dimensions S is stored D x D and its out-of-plane normal components follow from
///   tr S = 0: plane strain (2D planar, D_zz = 0) and r-z (D_thth = v_r / r) both have
///   S_33 = -(S_11 + S_22); uniaxial strain (1D) has S_22 = S_33 = -S_11/2. J2 counts them.
///   Plastic flow (endStep): the radial return of Wilkins (1964) onto the yield surface of the
///   material's StrengthModel, sqrt(3 J2) <= sigma_y: S *= sigma_y / sqrt(3 J2), and the
///   equivalent plastic strain grows by (sqrt(3 J2) - sigma_y) / (3 G). Then the FailureModel
///   advances the damage; a failed particle has S = 0 and carries no tension.
///   Time step: the sound speed cs becomes the longitudinal wave speed sqrt(c^2 + 4/3 G/rho).
///   Artificial stress (Monaghan 2000, J. Comput. Phys. 159:290; Gray, Monaghan & Swift 2001):
///   in the principal frame of sigma, R_a = -epsilon sigma_a / rho^2 where sigma_a > 0 (tension),
///   0 otherwise (R = -epsilon T(sigma) / rho^2, T the closed-form tensile part of TensilePart);
///   the pair force gains f_ij^n (R_i + R_j), f_ij = W_ij / W(dp), dp the particle spacing
///   (m/rho)^(1/D).
///
/// Usage (constant/materialProperties)
///   rubber
///   {
///       equationOfState  linear;  rho0 1; c0 4032;
///       strength         elastic;  shearModulus 3.577e6 [Pa];
///       artificialStress { epsilon 0.3; n 4; }
///   }

#include "core/Dictionary.hpp"
#include "kernels/Kernel.hpp"
#include "materials/FailureModel.hpp"
#include "materials/StrengthModel.hpp"
#include "particles/ParticleStore.hpp"
#include "particles/EvolvedFields.hpp"

#include <cmath>
#include <memory>
#include <vector>

namespace era {

template <int D>
class SolidStress {
public:
    using Vector = typename Dim<D>::Vector;
    using Tensor = typename Dim<D>::Tensor;

    /// True when a material of `materials` has a strength model other than `none`.
    static bool declared(const Dictionary& materials);

    SolidStress(const Dictionary& materials, bool axisymmetric);

    void registerFields(ParticleStore<D>& store, EvolvedFields& evolved);
    /// The models of each set's material (after the sets are known).
    void initialise(const ParticleStore<D>& store);

    bool artificialStress() const { return artificialStress_; }
    /// After the equation of state: failed particles lose their tension, cs becomes the
    /// longitudinal wave speed, and the artificial stress is computed.
    void afterEquationOfState(ParticleStore<D>& store) const;
    /// W(dp_i, h_i) of every owned particle, the reference of f_ij (artificial stress only).
    /// `pairMass` is m (planar) or the areal mass mu (r-z) of the owned particles.
    void referenceKernel(const ParticleStore<D>& store, const std::vector<Real>& pairMass, const Kernel<D>& kernel,
                         std::vector<Real>& out) const;
    /// The exponent n of each set's artificial stress (0 where it has none).
    const std::vector<Real>& artificialStressExponent() const { return exponent_; }

    /// Stress rate and equivalent strain rate of particle i from its velocity gradient L (corrected
    /// or not), and the hoop strain rate `hoop` (r-z: v_r/r; 0 otherwise), with the shear modulus
    /// of its state at the last afterEquationOfState. Inline: the pair passes call it per particle.
    [[gnu::always_inline]] void rates(Index i, const Tensor& L, Real hoop, const Tensor& S, Tensor& dSdt,
                                      Real& epsDot) const {
        const Real g = shear_[i];
        const Tensor strainRate = 0.5 * (L + L.transpose());
        const Tensor spin = 0.5 * (L - L.transpose());
        // out-of-plane normal strain rates: D_33 = hoop (r-z) or 0 (plane strain); 1D: D_22 = D_33 = 0
        const Real trace = strainRate.trace() + hoop;
        const Tensor deviator = strainRate - (trace / 3) * Tensor::Identity();
        Real ss = deviator.squaredNorm();
        if constexpr (D == 2) ss += (hoop - trace / 3) * (hoop - trace / 3);
        if constexpr (D == 1) ss += 2 * (trace / 3) * (trace / 3);
        epsDot = std::sqrt(2.0 / 3.0 * ss);
        dSdt = 2 * g * deviator + spin * S - S * spin;
    }

    /// The plastic return mapping and damage of the advanced state.
    void endStep(ParticleStore<D>& store) const;

    /// sqrt(3 J2) with the out-of-plane components of S implied by tr S = 0.
    static Real vonMises(const Tensor& S);
    /// The out-of-plane normal component S_33 (D = 2) or S_22 = S_33 (D = 1); 0 in 3D.
    static Real outOfPlane(const Tensor& S);

private:
    /// The particle spacing V^(1/D) of a volume (area, length) V: sqrt and cbrt, not std::pow.
    static Real spacing(Real volume) {
        if constexpr (D == 1) return volume;
        else if constexpr (D == 2) return std::sqrt(volume);
        else return std::cbrt(volume);
    }

    /// Particles of endStep's blocks: the block's sigma_y, G and plastic strain increments stay in
    /// the first-level cache between the model's loop and the return mapping.
    static constexpr Index cacheBlock = 256;

    const Dictionary& materials_;
    bool axisymmetric_;
    bool artificialStress_ = false;
    bool failure_ = false;
    std::vector<std::unique_ptr<StrengthModel>> strength_;
    std::vector<std::unique_ptr<FailureModel>> failureModel_;
    std::vector<Real> epsilon_, exponent_;
    mutable std::vector<Real> shear_, yield_, dEpsP_;  ///< per particle: G, sigma_y, plastic strain increment
};

}  // namespace era
