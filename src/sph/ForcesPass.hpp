// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The forces pass: the momentum, energy and continuity pair sums of compressible SPH
///   (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543; Monaghan 2005, Rep. Prog. Phys.
///   68:1703) as one pair body of the pair pass, with the deviatoric stress of solids, the r-z
///   weights and the corrected kernel gradients as compile-time forms of it, and the artificial
///   viscosity as a compile-time model (ArtificialViscosity).
///
///   Planar, with W_ij the pair mean (PairGeometry):
///     dv_i/dt = - sum_j m_j (P_i + P_j + Pi_ij) grad_i W_ij,
///     de_i/dt =   sum_j m_j (P_i + Pi_ij/2) v_ij . grad_i W_ij         (`energy compatible`)
///     de_i/dt =   1/2 sum_j m_j (P_i + P_j + Pi_ij) v_ij . grad_i W_ij  (`energy symmetric`)
///     drho_i/dt = rho_i sum_j V_j v_ij . grad_i W_ij                     (where the density policy evolves it)
///   with P_i = p_i/rho_i^2 (`pressureGradient standard`) or p_i/(rho_i rho_j) (`interface`,
///   Colagrossi & Landrini 2003, J. Comput. Phys. 191:448: a uniform pressure then exerts no
///   force across a density jump). Both energy forms conserve the total energy with this
///   momentum equation; the compatible one keeps each particle's pdV work its own and cannot heat
///   a cold particle through its neighbour's pressure. The two forms of each are one formula with
///   the shares as coefficients (PressureForm): no branch in the pair body.
///
///   r-z (Form rz): a particle's mass m_i is that of its ring, and the pair sums take the areal
///   mass mu_j (PairContext). The pressure force of (i, j), P_ij = (P_i + P_j) grad_i W_ij,
///   takes two weights: its radial component the areal weight of the neighbour (m_i mu_j P_r on
///   i, -m_j mu_i P_r on j: a uniform pressure exerts no force, up to the axis), its axial
///   component the mean weight c_ij = (m_i mu_j + m_j mu_i)/2 on both (equal and opposite: the
///   axial momentum is conserved exactly). The viscous force takes c_ij on both components. The
///   internal energy takes exactly the work of all of it (a compatible partition, Owen 2014,
///   J. Comput. Phys. 258:453): with d_ij = m_i mu_j - m_j mu_i,
///       m_i de_i/dt = sum_j c_ij (P_i + Pi_ij/2) v_ij . grad_i W_ij + d_ij/4 (v_r,i + v_r,j) P_ij,r,
///   whose second term carries the hoop work -(p_i/rho_i) v_r,i/r_i to leading order. The
///   continuity equation gains -rho_i v_r,i/r_i; the hoop strain rate v_r/r is the particle's own
///   (`hoopRate local`) or its SPH interpolant sum_j V_j W_ij v_r,j/r_j, i included (`hoopRate
///   interpolated`; a mirror image across the axis has its source's v_r/r).
///
///   Solids (Form solid) add the deviatoric stress S (SolidStress) with the pressure's pair form,
///   weights and energy partition (P_i becomes the matrix -(S_i/rho_i^2 + f_ij^n R_i), R the
///   artificial stress of Monaghan 2000, J. Comput. Phys. 159:290, f_ij = W_ij / W(dp)), and the
///   velocity gradient L_i = sum_j V_j (v_j - v_i) (grad_i W_ij)^T of the stress rate:
///     divergence standard            L as it is; the continuity from the pair sum
///     divergence correctedGradient   L K_i^-1 with the kernel moment K_i summed in the same pass
///                                    (Randles & Libersky 1996), and the continuity -tr L
///     divergence correctedDivergence every stress term through each side's corrected gradient
///                                    C grad W (Bonet & Lok 1999, Comput. Methods Appl. Mech.
///                                    Engrg. 180:97), L C_i^T, the continuity -tr L
///   In r-z the radial hoop term of div S, (S_rr - S_thth)/(rho r), is added, and de/dt gives up
///   exactly its work; the axial one is in the pair sum through the mean weight.
///
///   The fused variants (runForces) are the forms below, each compiled with the viscosity model's
///   pair function inlined:
///       planar and r-z x {gas, gas correctedDivergence, solid, solid correctedGradient, solid
///       correctedDivergence}.

#include "sph/AxisRadius.hpp"
#include "sph/LanePass.hpp"
#include "sph/PairPass.hpp"
#include "sph/SolidStress.hpp"

#include <Eigen/LU>

#include <cmath>
#include <type_traits>

namespace era {

/// How a solid's velocity gradient and stress divergence are formed (the class description).
enum class StressDivergence { standard, correctedGradient, correctedDivergence };

/// The pressure gradient and energy forms as the coefficients of one formula:
///   P_i = p_i / rho_i (own / rho_i + partner / rho_j),
///   i's share of the pair's work = ownWork P_i + otherWork P_j (+ Pi_ij/2), the same for S.
struct PressureForm {
    Real own = 1, partner = 0;         ///< standard (1, 0); interface (0, 1)
    Real ownWork = 1, otherWork = 0;   ///< compatible (1, 0); symmetric (1/2, 1/2)
};

/// What the forces pass reads and writes, with the ghosts' values where a neighbour's are read.
template <int D>
struct ForcesViews {
    using Vector = typename Dim<D>::Vector;
    using Tensor = typename Dim<D>::Tensor;
    // the form (chosen outside the pair loop)
    bool rz = false, solid = false;
    StressDivergence divergence = StressDivergence::standard;
    bool interpolatedHoop = false;
    PressureForm form;
    /// The vector-lane pass where the form has one (planar gas or solid, standard divergence, a
    /// kernel and a viscosity model with a lane form; ForcesStage::lanesCover decides), else null.
    LanePass<D>* lanes = nullptr;
    // fields with ghosts
    const Vector* x = nullptr;
    const Vector* v = nullptr;
    const Real* h = nullptr;
    const Real* mu = nullptr;      ///< pair masses: m, or in r-z the areal masses
    const Real* rho = nullptr;
    const Real* c = nullptr;
    const Real* p = nullptr;
    const int* set = nullptr;
    // r-z, with ghosts: ring masses, 1/(2 pi r), v_r/r (signed across the axis)
    const Real* ring = nullptr;
    const Real* toAreal = nullptr;
    const Real* hoopOf = nullptr;
    const Kernel<D>* kernel = nullptr;  ///< for the self term of the hoop interpolant
    // solids, with ghosts
    const Tensor* S = nullptr;
    const Tensor* R = nullptr;     ///< artificial stress (read only where a pair's exponent > 0)
    const Real* wRef = nullptr;      ///< W(dp), with ghosts (the scalar pass; the lanes form their own)
    const Real* exponent = nullptr;  ///< per set, 0 where the material has no artificial stress
    const Tensor* correction = nullptr;  ///< correctedDivergence: C_i
    const SolidStress<D>* strength = nullptr;
    // outputs (owned particles)
    Vector* a = nullptr;
    Real* dedt = nullptr;
    Real* vsig = nullptr;
    Real* drhodt = nullptr;          ///< null where the density has no rate
    const Real* rateMask = nullptr;  ///< the rate applies where mask != 0 (null: everywhere)
    Tensor* dSdt = nullptr;
    Real* epsDot = nullptr;
};

/// f^n, by multiplication for the integer exponents 1 to 8 (the artificial stress's n = 4 of
/// Monaghan 2000): std::pow per pair was a third of a solid step.
inline Real powerOf(Real f, Real n) {
    const int k = static_cast<int>(n);
    if (k != n || k < 1 || k > 8) return std::pow(f, n);
    const Real f2 = f * f, f4 = f2 * f2;
    switch (k) {
        case 1: return f;
        case 2: return f2;
        case 3: return f2 * f;
        case 4: return f4;
        case 5: return f4 * f;
        case 6: return f4 * f2;
        case 7: return f4 * f2 * f;
        default: return f4 * f4;
    }
}

/// The pair sums a particle accumulates in the forces pass: what its form needs, no more (the
/// pass zeroes, merges and reads every member of a particle's sums).
struct NoSum {};
template <int D, bool RZ, bool Solid, bool Moment>
struct ForcesSums {
    using Tensor = typename Dim<D>::Tensor;
    typename Dim<D>::Vector a = Dim<D>::Vector::Zero();
    Real de = 0, drho = 0, muMax = 0;
    [[no_unique_address]] std::conditional_t<RZ, Real, NoSum> hoop{};
    [[no_unique_address]] std::conditional_t<Solid, Tensor, NoSum> gradV{};
    [[no_unique_address]] std::conditional_t<Moment, Tensor, NoSum> moment{};
    ForcesSums() {
        if constexpr (Solid) gradV.setZero();
        if constexpr (Moment) moment.setZero();
    }
    void add(const ForcesSums& o) {
        a += o.a;
        de += o.de;
        drho += o.drho;
        muMax = std::max(muMax, o.muMax);
        if constexpr (RZ) hoop += o.hoop;
        if constexpr (Solid) gradV += o.gradV;
        if constexpr (Moment) moment += o.moment;
    }
};

/// The forces pair body of one form (RZ, Solid, Divergence) and viscosity model `Viscosity`
/// (a type with Own own(i), Real operator()(i, j, own, r2, hij, vdotx, Real& signal) for an
/// approaching pair, Real signalSpeed(i, own, signal)).
template <int D, bool RZ, bool Solid, StressDivergence Divergence, class Viscosity>
struct ForcesBody {
    using Vector = typename Dim<D>::Vector;
    using Tensor = typename Dim<D>::Tensor;
    static constexpr bool corrected = Divergence == StressDivergence::correctedDivergence;
    static constexpr bool moment = Divergence == StressDivergence::correctedGradient;

    ForcesViews<D> f;
    Viscosity viscosity;

    using Sums = ForcesSums<D, RZ, Solid, moment>;
    struct Own {
        Real invRho, pressure, volume, hoopOf, exponent;
        Tensor stress;  ///< S_i / rho_i^2 (solids)
        typename Viscosity::Own viscous;
    };
    static void merge(Sums& into, const Sums& from) { into.add(from); }

    [[gnu::always_inline]] Own own(Index i) const {
        Own o;
        o.invRho = 1 / f.rho[i];
        o.pressure = f.p[i] * o.invRho;  // p_i / rho_i; the form's 1/rho of the pair follows
        o.volume = f.mu[i] * o.invRho;
        o.hoopOf = RZ ? f.hoopOf[i] : 0;
        o.exponent = Solid ? f.exponent[f.set[i]] : 0;
        if constexpr (Solid) o.stress = f.S[i] * (o.invRho * o.invRho);
        o.viscous = viscosity.own(i);
        return o;
    }

    [[gnu::always_inline]] void pair(const PairGeometry<D>& g, Index i, Index j, const Own& self, Sums& toI,
                                     Sums& toJ) const {
        if (!(g.r2 > 0)) return;  // a particle and its own mirror image
        const Vector& gradW = g.gradW;
        const Vector vij = f.v[i] - f.v[j];
        const Real vdotx = vij.dot(g.xij);
        const Real invRhoJ = 1 / f.rho[j], volumeJ = f.mu[j] * invRhoJ;
        Real Pi = 0, signal = 0;
        if (vdotx < 0) Pi = viscosity(i, j, self.viscous, g.r2, 0.5 * (f.h[i] + f.h[j]), vdotx, signal);
        const PressureForm& form = f.form;
        const Real termI = self.pressure * (form.own * self.invRho + form.partner * invRhoJ);
        const Real termJ = f.p[j] * invRhoJ * (form.own * invRhoJ + form.partner * self.invRho);
        // c_ij / m_i: m_j (planar), (mu_j + m_j/(2 pi r_i))/2 (r-z), the radial component with
        // the areal mu_j; d_ij / (4 m_i) times the pair's mean radial velocity
        const Real sharedI = RZ ? 0.5 * (f.mu[j] + f.ring[j] * f.toAreal[i]) : f.mu[j];
        const Real sharedJ = RZ ? 0.5 * (f.mu[i] + f.ring[i] * f.toAreal[j]) : f.mu[i];
        Vector weightI = Vector::Constant(sharedI), weightJ = Vector::Constant(sharedJ);
        weightI[0] = f.mu[j];
        weightJ[0] = f.mu[i];
        const Real radialVelocity = RZ ? f.v[i][0] + f.v[j][0] : 0;
        const Real radialShareI = RZ ? 0.25 * (f.mu[j] - f.ring[j] * f.toAreal[i]) * radialVelocity : 0;
        const Real radialShareJ = RZ ? 0.25 * (f.mu[i] - f.ring[i] * f.toAreal[j]) * radialVelocity : 0;
        const Real work = vij.dot(gradW);
        // correctedDivergence: each side's stress acts through its own corrected gradient
        Vector gi = gradW, gj = gradW;
        if constexpr (corrected) {
            gi = f.correction[i] * gradW;
            gj = f.correction[j] * gradW;
        }
        const Vector pressure = corrected ? Vector(termI * gi + termJ * gj) : Vector((termI + termJ) * gradW);
        if constexpr (RZ) {
            toI.a -= weightI.cwiseProduct(pressure) + sharedI * Pi * gradW;
            toJ.a += weightJ.cwiseProduct(pressure) + sharedJ * Pi * gradW;
        } else if constexpr (corrected) {
            const Vector force = pressure + Pi * gradW;
            toI.a -= f.mu[j] * force;
            toJ.a += f.mu[i] * force;
        } else {
            const Real scale = termI + termJ + Pi;
            toI.a -= (f.mu[j] * scale) * gradW;
            toJ.a += (f.mu[i] * scale) * gradW;
        }
        if constexpr (corrected) {
            const Real workI = termI * vij.dot(gi), workJ = termJ * vij.dot(gj), viscous = 0.5 * Pi * work;
            toI.de += sharedI * (form.ownWork * workI + form.otherWork * workJ + viscous);
            toJ.de += sharedJ * (form.ownWork * workJ + form.otherWork * workI + viscous);
        } else {
            toI.de += sharedI * (form.ownWork * termI + form.otherWork * termJ + 0.5 * Pi) * work;
            toJ.de += sharedJ * (form.ownWork * termJ + form.otherWork * termI + 0.5 * Pi) * work;
        }
        if constexpr (RZ) {
            toI.de += radialShareI * pressure[0];
            toJ.de -= radialShareJ * pressure[0];
            toI.hoop += volumeJ * g.W * f.hoopOf[j];
            toJ.hoop += self.volume * g.W * self.hoopOf;
        }
        toI.drho += volumeJ * work;
        toJ.drho += self.volume * work;
        toI.muMax = std::max(toI.muMax, signal);
        toJ.muMax = std::max(toJ.muMax, signal);
        if constexpr (Solid) {
            Tensor ownI = self.stress, ownJ = f.S[j] * (invRhoJ * invRhoJ);
            // the larger exponent of the pair's two materials (0 where neither has one)
            const Real exponentIJ = std::max(self.exponent, f.exponent[f.set[j]]);
            if (exponentIJ > 0) {
                const Real fn = powerOf(g.W / (0.5 * (f.wRef[i] + f.wRef[j])), exponentIJ);
                ownI += fn * f.R[i];
                ownJ += fn * f.R[j];
            }
            const Vector forceI = ownI * gi, forceJ = ownJ * gj;
            const Vector force = forceI + forceJ;
            if constexpr (RZ) {
                toI.a += weightI.cwiseProduct(force);
                toJ.a -= weightJ.cwiseProduct(force);
            } else {
                toI.a += f.mu[j] * force;
                toJ.a -= f.mu[i] * force;
            }
            const Real workI = vij.dot(forceI), workJ = vij.dot(forceJ);
            toI.de -= sharedI * (form.ownWork * workI + form.otherWork * workJ);
            toJ.de -= sharedJ * (form.ownWork * workJ + form.otherWork * workI);
            if constexpr (RZ) {
                toI.de -= radialShareI * force[0];
                toJ.de += radialShareJ * force[0];
            }
            const Tensor velocityTerm = vij * gradW.transpose();
            toI.gradV -= volumeJ * velocityTerm;
            toJ.gradV -= self.volume * velocityTerm;
            if constexpr (moment) {
                const Tensor lattice = g.xij * gradW.transpose();
                toI.moment -= volumeJ * lattice;
                toJ.moment -= self.volume * lattice;
            }
        }
    }

    /// Every share of i is in: its rates, the stress rate, the hoop terms, the signal speed.
    void finish(Index i, const Own& self, const Sums& sums) const {
        Vector a = sums.a;
        Real de = sums.de, drho = sums.drho;
        Real hoop = 0;
        if constexpr (RZ) {
            const Real local = f.v[i][0] / axisRadius(f.x[i], f.h[i]);
            hoop = f.interpolatedHoop ? sums.hoop + f.mu[i] / f.rho[i] * f.kernel->W0(f.h[i]) * local : local;
        }
        if constexpr (Solid) {
            Tensor gradV = sums.gradV;
            if constexpr (corrected) {
                gradV = gradV * f.correction[i].transpose();  // sum_j V_j (v_j - v_i) (C_i grad W)^T
                drho = -gradV.trace();
            } else if constexpr (moment) {
                if (std::abs(sums.moment.determinant()) > 0.25) {
                    gradV = gradV * sums.moment.inverse();
                    drho = -gradV.trace();  // continuity with the same divergence
                }
            }
            f.strength->rates(i, gradV, hoop, f.S[i], f.dSdt[i], f.epsDot[i]);
            if constexpr (RZ && D == 2) {
                // the radial hoop term of div S, (S_rr - S_thth)/(rho r); the internal energy gives
                // up exactly its work, and with the d_ij partition is left with the hoop work
                const Real hoopStress = -f.S[i].trace();
                const Real hoopForce = (f.S[i](0, 0) - hoopStress) / (f.rho[i] * axisRadius(f.x[i], f.h[i]));
                a[0] += hoopForce;
                de -= f.v[i][0] * hoopForce;
            }
        }
        if constexpr (RZ) drho -= hoop;  // the hoop part of div v
        f.a[i] += a;
        f.dedt[i] += de;
        if (f.drhodt && !(f.rateMask && f.rateMask[i] == 0)) f.drhodt[i] += f.rho[i] * drho;
        f.vsig[i] = viscosity.signalSpeed(i, self.viscous, sums.muMax);
    }
};

/// The forces pass of the form in `views` with the viscosity model's pair function: the one
/// place that lists the fused variants (the class description).
template <int D, class Viscosity>
void runForces(const PairSpace<D>& space, const Kernel<D>& kernel, const ForcesViews<D>& views,
               const Viscosity& viscosity) {
    auto run = [&]<bool RZ, bool Solid, StressDivergence Divergence>() {
        runPairPass(space, kernel, ForcesBody<D, RZ, Solid, Divergence, Viscosity>{views, viscosity});
    };
    using enum StressDivergence;
    auto solid = [&]<bool RZ>() {
        switch (views.divergence) {
            case standard: run.template operator()<RZ, true, standard>(); break;
            case correctedGradient: run.template operator()<RZ, true, correctedGradient>(); break;
            case correctedDivergence: run.template operator()<RZ, true, correctedDivergence>(); break;
        }
    };
    auto gas = [&]<bool RZ>() {
        if (views.divergence == correctedDivergence) run.template operator()<RZ, false, correctedDivergence>();
        else run.template operator()<RZ, false, standard>();
    };
    if constexpr (D == 2) {
        if (views.rz) {
            if (views.solid) solid.template operator()<true>();
            else gas.template operator()<true>();
            return;
        }
    }
    if (views.solid) solid.template operator()<false>();
    else gas.template operator()<false>();
}

}  // namespace era
