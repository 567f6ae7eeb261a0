// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Compressible SPH hydrodynamics (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543;
///   Monaghan 2005, Rep. Prog. Phys. 68:1703), the package every material model builds on.
///
///   Density, chosen by `density`:
///     summation         rho_i = sum_j m_j W_ij(h_i)                               (self included)
///     continuity        drho_i/dt = rho_i sum_j (m_j/rho_j) v_ij . grad_i W_ij  (volume-weighted:
///                       a light particle is not driven by its heavy neighbours' masses)
///     generalised       the paper's equation 2 read per pair (see below), xi = 0.2 by default
///     ownMassSummation  rho_i = sum_j m*_j W_ij(h_i), m*_j = m_j for pairs of the same set,
///                       m_i across sets (Spheral's computeSPHSumMassDensity)
///   Equation 2 of the ERA paper switches per pair: continuity where |rho_i/rho_j - 1| > xi,
///   summation otherwise. Read per pair, the continuity term of a dissimilar neighbour j is the
///   rate of rho_i V_j W_ij (V_j = m_j/rho_j): the neighbour counts as volume filled with i's own
///   density. The summation then reads
///       rho_i = sum_{similar j} m_j W_ij + rho_i sum_{dissimilar j} V_j W_ij
///   and is solved for rho_i:
///       rho_i = sum_{similar j} m_j W_ij / (1 - sum_{dissimilar j} V_j W_ij),
///   with V_j from the previous step. Away from interfaces every pair is similar and this is the
///   summation density; at a copper/gas interface the gas sees the copper as gas-filled volume, so
///   neither side's density is smeared by the other's mass (the "compositing density" of the
///   paper's reference [10]). A particle with no similar neighbour sums over all of them: for it
///   the solved form is degenerate (with V_i = m_i/rho_i any density solves it at full kernel
///   coverage, and only zero at a free surface, where its h would run away).
///     generalisedSwitch  equation 2 read per particle: a particle with any neighbour j with
///                       |rho_i/rho_j - 1| > xi keeps the density evolved by continuity (as above),
///                       every other particle takes the summation density; the field
///                       densitySwitch shows which (1: continuity). A shock makes neighbours
///                       dissimilar too, and there this reading is continuity (hydro/sodShockTube1D
///                       validation: L1(rho) 0.00875 against 0.00388 per pair, 0.00374 summation).
///     hybridSummation   the summation density where i's kernel is complete, the continuity
///                       density where it is not (free surfaces), blended between: with the
///                       Shepard sum S_i = sum_j V_j W_ij (self included, V_j of the previous
///                       step), the summed share is w_i = 1 for S_i >= `shepardLimit` (default
///                       0.95), 0 below shepardLimit - `shepardBlend` (default 0.05), linear
///                       between, and rho_i = w_i sum_j m_j W_ij + (1 - w_i) rho_i,continuity
///                       (Spheral's HybridSumDensity has the switch alone); densitySwitch is
///                       1 - w_i. A fully summed particle's density has no rate: it keeps the
///                       summed value through the step, and the volumes V_j of the next sum are
///                       summed ones. Inside a solid the density then follows the positions, so
///                       an odd-even density mode, which the continuity equation does not see,
///                       cannot grow (the r-z axis column of solids/taylorBarCopperRZ), and a
///                       free surface has no deficit. The blend matters: the summed density of a
///                       particle with S_i = 0.95 is about 5 % below its continuity density, and
///                       a switch without it (shepardBlend 0) changes the density, and the
///                       pressure, by that much in one step whenever a particle at a moving
///                       surface crosses the limit; each such jump puts an error of the time
///                       integration into the total energy (solids/taylorBarCopperRZ: dE/E0
///                       +6.4e-4 from 27 us, when the mushroom's edge starts to cross; -3.7e-5
///                       with the blend).
///   Particle masses never change: mass is conserved exactly by every policy.
///
///   Momentum and energy, symmetric form with W_ij = (W(h_i) + W(h_j))/2:
///     dv_i/dt = - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij
///     de_i/dt =   sum_j m_j (p_i/rho_i^2 + Pi_ij/2) v_ij . grad_i W_ij          (`energy compatible`)
///     de_i/dt =   1/2 sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) v_ij . grad_i W_ij  (`energy symmetric`)
///   `pressureGradient interface` replaces p_i/rho_i^2 + p_j/rho_j^2 by (p_i + p_j)/(rho_i rho_j)
///   in both (Colagrossi & Landrini 2003, J. Comput. Phys. 191:448): a uniform pressure then
///   exerts no force across a density jump, which the standard form does at large density ratios.
///   Both conserve total energy in the semi-discrete equations with this momentum equation; the
///   first (the default) keeps each particle's pdV work its own and cannot heat a cold particle
///   through its neighbour's pressure.
///   Artificial viscosity (Monaghan & Gingold 1983): for v_ij . x_ij < 0,
///     mu_ij = h_ij v_ij . x_ij / (r^2 + 0.01 h_ij^2),
///     Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij       (pair means of h, c, rho),
///   alpha, beta per material (pair mean across materials), optionally with the Balsara (1995)
///   switch f_i = |div v| / (|div v| + |curl v| + 1e-4 c/h), Pi_ij *= (f_i + f_j)/2.
///
///   Time step (Monaghan 1992): dt = maxCo min_i h_i / (c_i + 1.2 (alpha c_i + beta max_j |mu_ij|)),
///   and the force condition dt <= 0.25 min_i sqrt(h_i / |a_i|).
///   Smoothing length: `smoothingLength constant` keeps the h of the initial fields;
///   `smoothingLength variable; eta 1.3;` sets h_i = eta (m_i/rho_i)^(1/D) after each density.
///
///   Boundaries (`boundaries` of constant/sphProperties: walls, symmetry planes, periodic; see
///   GhostBoundary) add ghost particles, neighbours j that carry their source's state.
///
///   `formulation totalLagrangian` (Bonet & Lok 1999; Vignjevic et al. 2006, Comput. Methods Appl.
///   Mech. Engrg. 195:3022; LAMMPS' smd/tlsph): the pair sums run over the neighbours of the
///   reference configuration X (the fields xRef, rhoRef: the state at the start, kept for a
///   restart), with the reference kernel gradient corrected, g_i(j) = C0_i grad_X W(X_i - X_j):
///     F_i = sum_j V0_j (x_j - x_i) g_i(j)^T,  dF_i/dt = sum_j V0_j (v_j - v_i) g_i(j)^T,
///     rho_i = rhoRef_i / det F_i,  grad v_i = dF_i/dt F_i^-1 (the stress rate's),
///     dv_i/dt = sum_j (V0_i V0_j / m_i) (P_i C0_i + P_j C0_j) grad_X W_ij,  P = J sigma F^-T,
///     de_i/dt = P_i : dF_i/dt / rhoRef_i   (exactly the work of the pair forces),
///   V0 = m/rhoRef, with the artificial viscosity of the current positions over the same pairs,
///   and hourglass control (Ganzenmueller 2015, Comput. Methods Appl. Mech. Engrg. 286:87): the
///   corrected gradient does not see a pair's separation x_ij differing from the F_i X_ij, F_j X_ij
///   it predicts (the zero-energy modes), so the pair takes the force
///     f_ij = (alpha/2) V0_i V0_j W0_ij M_ij / r0^2 ((F_i + F_j) X_ij - 2 x_ij) . x^_ij  x^_ij,
///   M = rhoRef c^2, alpha = `hourglassControl` (default 1), whose work leaves e.
///   The reference kernel never sees the current spacing, so there is no tensile instability (no
///   artificial stress), but the body keeps its reference neighbours: one body (or bodies bonded
///   at set-up), no contact, no boundaries, planar, constant h; not for flow or failure.
///
///   2D axisymmetric (`geometry axisymmetric`, x = (r, z)): a particle's mass m_i is that of its
///   ring. The pair sums run in the r-z plane with the areal mass mu_j = m_j / (2 pi r_j) in place
///   of m_j (area-weighted, as Spheral's SPHHydroBaseRZ): rho_i = sum_j mu_j W_ij, accurate up to
///   the axis with the mirror ghosts there; the pressure force as in planar geometry (a pressure
///   gradient has no hoop term, and a uniform pressure exerts no force up to the axis), its axial
///   component with the pair's mean weight, so that the axial momentum is conserved exactly;
///   continuity with -rho_i v_r,i / r_i; and an energy equation that takes exactly the work of the
///   pair forces, which brings the hoop work with it (pairForces below). h_i = eta
///   (mu_i/rho_i)^(1/2). The axis r = 0 is a symmetry plane (r -> -r, v_r -> -v_r; a particle that
///   crosses it is reflected); near it 1/r uses max(r, h/4) (Spheral's safeInv(r, h/4)).
///   The hoop strain rate v_r/r of the continuity equation and the stress rate is the particle's
///   own (`hoopRate local`) or its SPH interpolant sum_j V_j W_ij v_r,j/r_j, i included
///   (`hoopRate interpolated`; a mirror image across the axis has its source's v_r/r). The
///   in-plane divergence sum_j V_j v_ji . grad W is an SPH sum too: where the support is one-sided
///   (a free surface) it sees only a share of the rate (half at a flat surface, for v_r = a r),
///   the interpolated hoop rate three quarters, the local one all of it. The surplus compresses a
///   converging free surface, with the local rate without bound: in tutorials/era/jetFormation
///   the liner's inner surface, its own pressure pushing it on towards the axis, reached 3 to
///   11 rho0 and the Mie-Gruneisen cap (3.3 TPa); with `interpolated` (and a variable h, which
///   keeps the stretching jet's particles in contact) the densest stays below 1.4 rho0 and
///   about 100 GPa, what the collapse can give. The energy equation keeps the exact work of the
///   pair forces, whose hoop work is the local rate's: e and rho then differ by the difference,
///   as with `velocityGradient corrected`.
///
///   Pair loops: the momentum, energy and continuity sums (every form: planar, r-z, corrected)
///   and the summation density compute each pair once within blocks of spatially sorted
///   particles and from each side across blocks (visitPairsOnce, pairForces): the same sums as
///   a loop over full lists, in another order, the same whatever the thread count. Blocks go to
///   threads in contiguous ranges (schedule static), as the other particle loops do, so that
///   each core keeps working on the particles in its own cache (docs/performance.md).
///
/// Usage (constant/sphProperties; materials in constant/materialProperties)
///   packages
///   {
///       hydrodynamics
///       {
///           kernel           cubicSpline;  // cubicSpline | quinticSpline | wendlandC2 | wendlandC4
///           density          summation;    // summation | continuity | generalised | generalisedSwitch | ownMassSummation | hybridSummation
///           xi               0.2;          // generalised and generalisedSwitch
///           shepardLimit     0.95;         // hybridSummation: summed from this Shepard sum up,
///           shepardBlend     0.05;         //   blended with the continuity density over this width below it
///           smoothingLength  constant;     // constant | variable (then eta)
///           energy           compatible;   // compatible | symmetric
///           pressureGradient standard;     // standard | interface (large density ratios)
///           skin             0.2;          // neighbour-list skin of a pair, fraction of its support radius (3D: 0.1)
///           resortInterval   50;           // steps between spatial re-sorts (0: never)
///           neighbourGrowthLimit 20;       // stop when a neighbour count exceeds this x the largest
///                                          //   at the start (NeighbourWatch; a particle losing all
///                                          //   its neighbours in a step stops the run too)
///           balsara          off;
///           velocityGradient standard;     // standard | corrected (solids: Randles-Libersky, also in continuity)
///           hoopRate         local;        // local | interpolated (r-z: v_r/r of i, or its SPH interpolant)
///           stressDivergence standard;     // standard | corrected (Bonet-Lok kernel gradient in the momentum equation)
///           formulation      updatedLagrangian;  // updatedLagrangian | totalLagrangian (one elastic body, below)
///       }
///   }
///   // constant/materialProperties
///   gas { equationOfState idealGas; gamma 1.4; viscosity { alpha 1; beta 2; } }

#include "kernels/Kernel.hpp"
#include "materials/EquationOfState.hpp"
#include "neighbours/NeighbourList.hpp"
#include "physics/GhostParticles.hpp"
#include "physics/NeighbourWatch.hpp"
#include "physics/Package.hpp"
#include "physics/SolidStress.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace era {

template <int D>
class Hydrodynamics final : public Package<D> {
public:
    using Vector = typename Dim<D>::Vector;
    enum class DensityPolicy { summation, continuity, generalised, generalisedSwitch, ownMassSummation, hybridSummation };

    Hydrodynamics(const std::string& name, const Dictionary& dict, const PackageContext& context)
        : Package<D>(name),
          kernelFunction_(KernelFunction::New(dict.getOrDefault<std::string>("kernel", "cubicSpline"),
                                              dict.where("kernel"))),
          kernel_(*kernelFunction_),
          ghosts_(context.boundaries),
          maxCo_(context.maxCo) {
        if (context.geometry == "axisymmetric") {
            axisymmetric_ = true;
            Dictionary axis;
            axis.set("type", std::string("symmetryPlane"));
            axis.set("point", Vector3(Vector3::Zero()));
            axis.set("normal", Vector3(-1, 0, 0));
            ghosts_.add(GhostBoundary<D>::New("axis", axis));
        }
        interpolatedHoop_ = dict.getWordOrDefault("hoopRate", {"local", "interpolated"}, "local") == "interpolated";
        if (!axisymmetric_ && dict.found("hoopRate"))
            throw Error("hoopRate is for geometry axisymmetric only (the case is planar)", dict.where("hoopRate"));
        const std::string density = dict.getWordOrDefault(
            "density",
            {"summation", "continuity", "generalised", "generalisedSwitch", "ownMassSummation", "hybridSummation"},
            "summation");
        density_ = density == "summation"          ? DensityPolicy::summation
                   : density == "continuity"       ? DensityPolicy::continuity
                   : density == "generalised"      ? DensityPolicy::generalised
                   : density == "generalisedSwitch" ? DensityPolicy::generalisedSwitch
                   : density == "hybridSummation"  ? DensityPolicy::hybridSummation
                                                    : DensityPolicy::ownMassSummation;
        shepardLimit_ = dict.getScalarOrDefault("shepardLimit", Dimensions::none(), 0.95);
        if (!(shepardLimit_ > 0 && shepardLimit_ <= 1))
            throw Error("shepardLimit must be in (0, 1]", dict.where("shepardLimit"));
        shepardBlend_ = dict.getScalarOrDefault("shepardBlend", Dimensions::none(), 0.05);
        if (!(shepardBlend_ >= 0 && shepardBlend_ < shepardLimit_))
            throw Error("shepardBlend must be in [0, shepardLimit)", dict.where("shepardBlend"));
        xi_ = dict.getScalarOrDefault("xi", Dimensions::none(), 0.2);
        if (!(xi_ > 0)) throw Error("xi must be positive", dict.where("xi"));
        variableH_ = dict.getWordOrDefault("smoothingLength", {"constant", "variable"}, "constant") == "variable";
        eta_ = dict.getScalarOrDefault("eta", Dimensions::none(), 1.3);
        if (!(eta_ > 0)) throw Error("eta must be positive", dict.where("eta"));
        compatibleEnergy_ = dict.getWordOrDefault("energy", {"compatible", "symmetric"}, "compatible") == "compatible";
        interfaceForm_ =
            dict.getWordOrDefault("pressureGradient", {"standard", "interface"}, "standard") == "interface";
        balsara_ = dict.getSwitchOrDefault("balsara", false);
        typename NeighbourList<D>::Settings settings;
        settings.skinFraction = dict.getScalarOrDefault("skin", Dimensions::none(), D == 3 ? 0.1 : 0.2);
        if (!(settings.skinFraction >= 0) || !std::isfinite(settings.skinFraction))
            throw Error("skin must be >= 0, a fraction of each pair's support radius", dict.where("skin"));
        list_ = NeighbourList<D>(settings);
        resortInterval_ = dict.getOrDefault<long long>("resortInterval", 50);
        const Real growth = dict.getScalarOrDefault("neighbourGrowthLimit", Dimensions::none(), 20);
        if (!(growth > 1))
            throw Error(str() << "neighbourGrowthLimit must be > 1 (a multiple of the largest neighbour count at "
                                 "the start), not " << growth,
                        dict.where("neighbourGrowthLimit"));
        watch_ = NeighbourWatch({.growthLimit = growth});

        if (!context.materials)
            throw Error("hydrodynamics needs constant/materialProperties with the equation of state of each material",
                        dict.where());
        materials_ = context.materials;
        correctedGradient_ =
            dict.getWordOrDefault("velocityGradient", {"standard", "corrected"}, "standard") == "corrected";
        correctedDivergence_ =
            dict.getWordOrDefault("stressDivergence", {"standard", "corrected"}, "standard") == "corrected";
        if (correctedDivergence_ && !correctedGradient_)
            throw Error("stressDivergence corrected needs velocityGradient corrected (it takes the same kernel "
                        "correction)",
                        dict.where("stressDivergence"));
        if (SolidStress<D>::declared(*materials_)) solid_ = std::make_unique<SolidStress<D>>(*materials_, axisymmetric_);
        totalLagrangian_ = dict.getWordOrDefault("formulation", {"updatedLagrangian", "totalLagrangian"},
                                                 "updatedLagrangian") == "totalLagrangian";
        if (totalLagrangian_) {
            const SourceLocation where = dict.where("formulation");
            auto refuse = [&](const std::string& what) {
                throw Error("formulation totalLagrangian " + what + " (the body keeps its reference neighbours)", where);
            };
            if (axisymmetric_) refuse("is planar only (not geometry axisymmetric)");
            if (ghosts_.active()) refuse("takes no boundaries (walls, symmetry planes, periodic)");
            if (variableH_) refuse("keeps the reference h: smoothingLength constant");
            if (dict.found("density")) refuse("takes the density from det F: remove the 'density' entry");
            if (balsara_) refuse("has no Balsara switch");
            if (dict.found("stressDivergence") || dict.found("velocityGradient"))
                refuse("always uses the corrected reference gradient: remove 'velocityGradient' and 'stressDivergence'");
            hourglass_ = dict.getScalarOrDefault("hourglassControl", Dimensions::none(), hourglass_);
            if (hourglass_ < 0) throw Error("hourglassControl must not be negative", dict.where("hourglassControl"));
            density_ = DensityPolicy::summation;  // not used: rho = rhoRef / det F
            resortInterval_ = 0;                  // the reference neighbours keep the particle order
        }
    }

    void registerFields(ParticleStore<D>& store, EvolvedFields& evolved) override {
        store.addScalarField("m", Dimensions::mass(), true, "mass");
        store.addScalarField("rho", Dimensions::density(), true, "density");
        store.addScalarField("e", Dimensions::specificEnergy(), true, "specific internal energy");
        store.addScalarField("h", Dimensions::length(), true, "smoothing length");
        store.addScalarField("p", Dimensions::pressure(), true, "pressure");
        store.addScalarField("cs", Dimensions::velocity(), true, "sound speed");
        store.addScalarField("vsig", Dimensions::velocity(), true, "signal speed of the time-step limit");
        store.addScalarField("dedt", Dimensions::make(0, 2, -3), true, "rate of specific internal energy");
        evolved.addScalar("e", "dedt");
        if (evolvesDensity()) {
            store.addScalarField("drhodt", Dimensions::make(1, -3, -1), true, "rate of density");
            evolved.addScalar("rho", "drhodt");
        }
        if (density_ == DensityPolicy::generalisedSwitch || density_ == DensityPolicy::hybridSummation)
            store.addScalarField("densitySwitch", Dimensions::none(), true,
                                 "1 where the continuity density is kept, 0 where it sums");
        if (balsara_) store.addScalarField("balsara", Dimensions::none(), false, "Balsara switch");
        if (totalLagrangian_) {
            store.addVectorField("xRef", Dimensions::length(), true, "position in the reference configuration");
            store.addScalarField("rhoRef", Dimensions::density(), true, "density in the reference configuration");
        }
        if (solid_) solid_->registerFields(store, evolved);
        if (!totalLagrangian_)
            store.addLabelField("neighbours", false, "neighbour count at the last neighbour search");
    }

    void initialise(ParticleStore<D>& store) override {
        // One equation of state and one pair of viscosity coefficients per set.
        for (const auto& set : store.sets()) {
            const Dictionary* material = materials_->findDict(set.material);
            if (!material) {
                std::vector<std::string> names = materials_->dictKeys();
                std::erase(names, std::string("FoamFile"));  // the file's header, not a material
                throw Error(str() << "material '" << set.material << "' of particle set '" << set.name
                                  << "' is not in constant/materialProperties; its materials are "
                                  << joinChoices(names),
                            materials_->where());
            }
            eos_.push_back(EquationOfState::New(*material));
            Real alpha = 1, beta = 2;
            if (const Dictionary* viscosity = material->findDict("viscosity")) {
                alpha = viscosity->getScalarOrDefault("alpha", Dimensions::none(), alpha);
                beta = viscosity->getScalarOrDefault("beta", Dimensions::none(), beta);
            }
            alpha_.push_back(alpha);
            beta_.push_back(beta);
        }
        if (solid_) solid_->initialise(store);
        if (totalLagrangian_) initialiseReference(store);
    }

    std::vector<Stage> stages() const override {
        return {Stage::neighbours, Stage::density, Stage::equationOfState, Stage::forces};
    }

    /// Re-sort along a space-filling curve every `resortInterval` steps of the global step index,
    /// so that a restarted run re-sorts at the same steps as an uninterrupted one (the order of
    /// the particles, and so of every sum, is then the same: the restart is exact). Particles that
    /// crossed a boundary are brought back first.
    void beginStep(ParticleStore<D>& store, long long stepIndex) override {
        const bool moved = ghosts_.active() && ghosts_.enforce(store.vector("x"), store.vector("v")) > 0;
        const bool resort = resortInterval_ > 0 && stepIndex % resortInterval_ == 0;
        if (resort) {
            const auto& x = store.vector("x");
            const auto& h = store.scalar("h");
            std::vector<std::pair<Index, Index>> ranges;
            for (const auto& s : store.sets()) ranges.emplace_back(s.begin, s.end);
            const Real hMax = h.empty() ? 1 : *std::max_element(h.begin(), h.end());
            store.permute(NeighbourList<D>::spatialOrder(x, ranges, kernel_.support() * hMax));
        }
        if (moved || resort) buildNeighbours(store);
    }

    void run(Stage stage, ParticleStore<D>& store, double) override {
        if (totalLagrangian_) {
            switch (stage) {
                case Stage::density: deformationGradients(store); return;
                case Stage::forces: totalLagrangianForces(store); return;
                case Stage::neighbours: return;  // the reference neighbours are fixed
                default: break;
            }
        }
        switch (stage) {
            case Stage::neighbours:
                if (list_.needsRebuild(positions(store), withGhosts(store.scalar("h"), hAll_, store.size())))
                    buildNeighbours(store);
                break;
            case Stage::density: density(store); break;
            case Stage::equationOfState:
                for (std::size_t k = 0; k < store.sets().size(); ++k) {
                    const auto& s = store.sets()[k];
                    eos_[k]->compute(s.begin, s.end, store.scalar("rho").data(), store.scalar("e").data(),
                                     store.scalar("p").data(), store.scalar("cs").data());
                }
                if (solid_) solid_->afterEquationOfState(store);
                break;
            case Stage::forces: forces(store); break;
            case Stage::burn:
            case Stage::boundaries:
            case Stage::constraints: break;
        }
    }

    /// Solids: the plastic return mapping and the damage of the advanced state.
    void endStep(ParticleStore<D>& store, double) override {
        if (solid_) solid_->endStep(store);
    }

    double maxDeltaT(const ParticleStore<D>& store) const override {
        const auto& h = store.scalar("h");
        const auto& accel = store.vector("dvdt");
        const auto& signal = store.scalar("vsig");
        const Index n = store.size();
        double dt = great;
#pragma omp parallel for reduction(min : dt) schedule(static)
        for (Index i = 0; i < n; ++i) dt = std::min(dt, particleDeltaT(h[i], signal[i], accel[i]));
        return dt;
    }

    /// The neighbour counts of the owned particles at the last neighbour search: within the
    /// kernel's support, and in the list (with its skin).
    std::string runSummary(const ParticleStore<D>& store) const override {
        const Index n = std::min<Index>(store.size(), static_cast<Index>(list_.offsets().size()) - 1);
        if (n <= 0) return {};
        const auto& x = store.vector("x");
        const auto& h = store.scalar("h");
        const auto& offsets = list_.offsets();
        const auto& neighbours = list_.neighbours();
        const auto& all = ghosts_.active() ? xAll_ : x;  // with the ghosts of the last refresh
        const auto& hs = ghosts_.active() ? hAll_ : h;
        const Real support = kernel_.support();
        long long within = 0, largest = 0;
        for (Index i = 0; i < n; ++i) {
            long long count = 0;
            for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
                const Index j = neighbours[k];
                if (j < static_cast<Index>(std::min(all.size(), hs.size())) &&
                    (all[i] - all[j]).norm() < support * std::max(hs[i], hs[j]))
                    ++count;
            }
            within += count;
            largest = std::max(largest, count);
        }
        return str() << "Neighbours: mean " << static_cast<double>(within) / n << " within the support ("
                     << static_cast<double>(offsets[n] - offsets[0]) / n << " in the list with its skin), largest "
                     << largest << "; the list built " << list_.builds() << " times";
    }

    std::string describeDeltaTLimit(const ParticleStore<D>& store) const override {
        const auto& h = store.scalar("h");
        const auto& accel = store.vector("dvdt");
        const auto& signal = store.scalar("vsig");
        Index worst = -1;
        double dtMin = great;
        for (Index i = 0; i < store.size(); ++i) {
            const double dt = particleDeltaT(h[i], signal[i], accel[i]);
            if (dt < dtMin) {
                dtMin = dt;
                worst = i;
            }
        }
        if (worst < 0) return {};
        const auto& set = store.sets()[store.setOf(worst)];
        return str() << "hydrodynamics limits dt to " << dtMin << " at particle " << worst - set.begin << " of set '"
                     << set.name << "' (x = (" << store.vector("x")[worst].transpose() << "), h = " << h[worst]
                     << ", rho = " << store.scalar("rho")[worst] << ", p = " << store.scalar("p")[worst]
                     << ", signal speed = " << signal[worst] << ", |dv/dt| = " << accel[worst].norm() << ")";
    }

private:
    /// The step particle i allows: Courant maxCo h / signal speed, and the force condition
    /// 0.25 sqrt(h / |a|) (Monaghan 1992); great when neither limits it.
    double particleDeltaT(Real h, Real signal, const Vector& accel) const {
        double dt = signal > 0 ? maxCo_ * h / signal : great;
        const Real a = accel.norm();
        if (a > 0) dt = std::min(dt, 0.25 * std::sqrt(h / a));
        return dt;
    }

    /// Field values of the owned particles followed by the ghosts' (the store's own array when
    /// the scene has no ghosts).
    template <class T>
    const std::vector<T>& withGhosts(const std::vector<T>& field, std::vector<T>& scratch, Index n) const {
        if (!ghosts_.active()) return field;
        ghosts_.extend(field, n, scratch);
        return scratch;
    }
    /// Tensors with ghosts, each ghost's through its image map (stress: R S R^T).
    template <class T>
    const std::vector<T>& withGhostTensors(const std::vector<T>& field, std::vector<T>& scratch, Index n) const {
        if (!ghosts_.active()) return field;
        ghosts_.extendTensors(field, n, scratch);
        return scratch;
    }
    /// Positions with ghosts (refreshed from the owned particles).
    const std::vector<Vector>& positions(const ParticleStore<D>& store) {
        if (!ghosts_.active()) return store.vector("x");
        ghosts_.extendPositions(store.vector("x"), store.size(), xAll_);
        return xAll_;
    }
    const std::vector<Vector>& velocities(const ParticleStore<D>& store) {
        if (!ghosts_.active()) return store.vector("v");
        ghosts_.extendVelocities(store.vector("v"), store.size(), vAll_);
        return vAll_;
    }

    std::optional<Instability> instability(const ParticleStore<D>&) const override { return instability_; }

    /// Choose the ghosts (within the list's reach of the domain), then build the list over the
    /// owned particles and the ghosts, and watch the neighbour counts (NeighbourWatch).
    void buildNeighbours(ParticleStore<D>& store) {
        const Index n = store.size();
        const auto& h = store.scalar("h");
        if (ghosts_.active()) {
            const Real hMax = n > 0 ? *std::max_element(h.begin(), h.begin() + n) : 0;
            const Real reach = kernel_.support() * hMax * (1 + list_.settings().skinFraction);
            ghosts_.build(store.vector("x"), n, reach);
        }
        const auto& xs = positions(store);
        const auto& hs = withGhosts(h, hAll_, n);
        list_.build(xs, hs, kernel_.support(), n);
        if (!instability_ && !totalLagrangian_)
            instability_ = watch_.check(list_, xs, hs, kernel_.support(), store.label("neighbours"));
    }

    /// Material (set) index of every particle (refreshed when the store changes size) and ghost.
    const std::vector<int>& setIndex(const ParticleStore<D>& store) {
        const Index n = store.size();
        if (static_cast<Index>(setOwned_.size()) != n) {
            setOwned_.assign(n, 0);
            for (std::size_t k = 0; k < store.sets().size(); ++k)
                for (Index i = store.sets()[k].begin; i < store.sets()[k].end; ++i) setOwned_[i] = static_cast<int>(k);
        }
        return withGhosts(setOwned_, setAll_, n);
    }

    /// The mass each neighbour contributes to the pair sums: m_j, or in r-z the areal mass
    /// mu_j = m_j / (2 pi max(|r_j|, h_j/4)), a ghost's that of its source (an image of the
    /// areal element: across the axis it is the same ring).
    const std::vector<Real>& pairMasses(const ParticleStore<D>& store, const std::vector<Vector>& x,
                                        const std::vector<Real>& h) {
        const Index n = store.size();
        if (!axisymmetric_) return withGhosts(store.scalar("m"), mAll_, n);
        const auto& m = store.scalar("m");
        muOwned_.resize(n);
#pragma omp parallel for schedule(static)
        for (Index j = 0; j < n; ++j) muOwned_[j] = m[j] / (2 * std::numbers::pi * radius(x[j], h[j]));
        return withGhosts(muOwned_, mu_, n);
    }
    /// r-z: the ring masses, a ghost's 2 pi |r| times its areal mass (its source's ring mass across
    /// the axis or along z).
    const std::vector<Real>& ringMasses(const ParticleStore<D>& store, const std::vector<Vector>& x,
                                        const std::vector<Real>& h, const std::vector<Real>& mu) {
        const Index n = store.size();
        const auto& ring = withGhosts(store.scalar("m"), mAll_, n);
        if (!ghosts_.active()) return ring;
        for (Index g = n; g < static_cast<Index>(x.size()); ++g)
            mAll_[g] = 2 * std::numbers::pi * radius(x[g], h[g]) * mu[g];
        return mAll_;
    }
    /// The density is an evolved field (continuity, or the continuity part of the switch).
    bool evolvesDensity() const {
        return density_ == DensityPolicy::continuity || density_ == DensityPolicy::generalisedSwitch ||
               density_ == DensityPolicy::hybridSummation;
    }
    /// |r| bounded below by h/4 near the axis (r-z).
    /// f^n, by multiplication for the integer exponents 1 to 8 (the artificial stress's n = 4 of
    /// Monaghan 2000): std::pow per pair was a third of a solid step.
    static Real powerOf(Real f, Real n) {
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

    static Real radius(const Vector& x, Real h) { return std::max<Real>(std::abs(x[0]), 0.25 * h); }

    void density(ParticleStore<D>& store) {
        if (density_ == DensityPolicy::continuity) {
            updateSmoothingLength(store);
            return;  // the rate is computed with the forces
        }
        const Index n = store.size();
        const auto& x = positions(store);
        const auto& h = withGhosts(store.scalar("h"), hAll_, n);
        const auto& m = pairMasses(store, x, h);
        const auto& rho = withGhosts(store.scalar("rho"), rhoAll_, n);
        const auto& set = setIndex(store);
        rhoNew_.resize(n);
        const auto& offsets = list_.offsets();
        const auto& neighbours = list_.neighbours();
        const Real support = kernel_.support();
        Real* switched = density_ == DensityPolicy::generalisedSwitch || density_ == DensityPolicy::hybridSummation
                             ? store.scalar("densitySwitch").data()
                             : nullptr;
        const Kernel<D> kernel = kernel_;  // a local copy: its table pointer stays in a register
        if (density_ == DensityPolicy::summation) {
            // rho_i = sum_j m_j W(r_ij, h_i): the common case, without the policies' branches, each
            // pair once (visitPairsOnce); one table lookup serves both sides where h_i = h_j
            const Index blockSize = pairBlockSize<D>(n), blocks = (n + blockSize - 1) / blockSize;
#pragma omp parallel for schedule(static)
            for (Index block = 0; block < blocks; ++block) {
                const Index begin = block * blockSize, end = std::min(n, begin + blockSize);
                std::fill(rhoNew_.begin() + begin, rhoNew_.begin() + end, Real(0));
                for (Index i = begin; i < end; ++i) {
                    const Real hi = h[i], hInvI = 1 / hi, reach = support * hi;
                    Real sum = m[i] * kernel.W0(hi);
                    auto pair = [&]<bool Both>(Index j) __attribute__((always_inline, flatten)) {
                        const Real r2 = (x[i] - x[j]).squaredNorm();
                        const Real reachJ = Both ? std::max(reach, support * h[j]) : reach;
                        if (r2 >= reachJ * reachJ) return;
                        const Real r = std::sqrt(r2);
                        Real w, dWdr;
                        kernel.evaluateInverse(r, hInvI, w, dWdr);  // zero past i's support
                        sum += m[j] * w;
                        if constexpr (Both) {
                            if (h[j] != hi) w = kernel.W(r, h[j]);
                            rhoNew_[j] += m[i] * w;
                        }
                    };
                    visitPairsOnce(list_, i, begin, end, pair);
                    rhoNew_[i] += sum;
                }
            }
            store.scalar("rho").swap(rhoNew_);
            updateSmoothingLength(store);
            return;
        }
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            const Real hi = h[i];
            Real similar = m[i] * kernel_.W0(hi);
            Real dissimilarVolume = 0, all = similar;
            Real shepard = m[i] / rho[i] * kernel_.W0(hi);  // hybridSummation: sum_j V_j W_ij
            bool interface = false, anySimilar = false;
            for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
                const Index j = neighbours[k];
                const Real r = (x[i] - x[j]).norm();
                if (r >= support * hi) continue;
                const Real w = kernel_.W(r, hi);
                switch (density_) {
                    case DensityPolicy::summation: similar += m[j] * w; break;
                    case DensityPolicy::ownMassSummation: similar += (set[j] == set[i] ? m[j] : m[i]) * w; break;
                    case DensityPolicy::generalised:
                        all += m[j] * w;
                        if (std::abs(rho[i] / rho[j] - 1) > xi_) {
                            dissimilarVolume += m[j] / rho[j] * w;
                        } else {
                            similar += m[j] * w;
                            anySimilar = true;
                        }
                        break;
                    case DensityPolicy::generalisedSwitch:
                        similar += m[j] * w;
                        interface = interface || std::abs(rho[i] / rho[j] - 1) > xi_;
                        break;
                    case DensityPolicy::hybridSummation:
                        similar += m[j] * w;
                        shepard += m[j] / rho[j] * w;
                        break;
                    case DensityPolicy::continuity: break;
                }
            }
            if (density_ == DensityPolicy::hybridSummation) {
                // the summed share: 1 from the Shepard limit up, 0 below limit - blend, linear between
                const Real summedShare =
                    shepardBlend_ > 0 ? std::clamp<Real>((shepard - shepardLimit_) / shepardBlend_ + 1, 0, 1)
                                      : (shepard >= shepardLimit_ ? 1 : 0);
                switched[i] = 1 - summedShare;
                rhoNew_[i] = summedShare * similar + (1 - summedShare) * rho[i];
            } else if (switched) {
                // next to a dissimilar neighbour (or at a free surface): keep the continuity-evolved density
                switched[i] = interface ? 1 : 0;
                rhoNew_[i] = interface ? rho[i] : similar;
            } else if (density_ == DensityPolicy::generalised && !anySimilar) {
                // No similar neighbour: the compositing sum would hold i's own mass alone, and
                // its solution is degenerate (any density at full kernel coverage, zero at a free
                // surface); such a particle (the front of an expansion into vacuum) sums.
                rhoNew_[i] = all;
            } else {
                // A particle whose neighbourhood is nearly all dissimilar keeps at least its
                // similar part doubled (the denominator is bounded below by 1/2).
                rhoNew_[i] = similar / std::max<Real>(0.5, 1 - dissimilarVolume);
            }
        }
        store.scalar("rho").swap(rhoNew_);
        updateSmoothingLength(store);
    }

    /// h_i = eta V_i^(1/D), V_i = m_i/rho_i (planar) or mu_i/rho_i (r-z: the area in the r-z plane).
    void updateSmoothingLength(ParticleStore<D>& store) {
        if (!variableH_) return;
        const auto& x = store.vector("x");
        const auto& m = store.scalar("m");
        const auto& rho = store.scalar("rho");
        auto& h = store.scalar("h");
        const Index n = store.size();
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            const Real mass = axisymmetric_ ? m[i] / (2 * std::numbers::pi * radius(x[i], h[i])) : m[i];
            h[i] = eta_ * std::pow(mass / rho[i], 1.0 / D);
        }
        // The forces take the new h: the list must hold their pairs too (NeighbourList::needsRebuild).
        if (list_.needsRebuild(positions(store), withGhosts(h, hAll_, n))) buildNeighbours(store);
    }

    void forces(ParticleStore<D>& store) {
        const Index n = store.size();
        const auto& x = positions(store);
        const auto& v = velocities(store);
        const auto& h = withGhosts(store.scalar("h"), hAll_, n);
        const auto& m = pairMasses(store, x, h);
        const auto& rho = withGhosts(store.scalar("rho"), rhoAll_, n);
        const auto& c = withGhosts(store.scalar("cs"), cAll_, n);
        const Real* balsara = nullptr;
        if (balsara_) {
            balsaraSwitch(store, x, v, m, rho, h, c);
            balsara = withGhosts(store.scalar("balsara"), balsaraAll_, n).data();
        }
        // the forms as template parameters: each pair body compiles without the others' terms
        if (axisymmetric_) {
            if (solid_) pairForcesOf<true, true>(store, x, v, h, m, rho, c, balsara);
            else pairForcesOf<true, false>(store, x, v, h, m, rho, c, balsara);
        } else {
            if (solid_) pairForcesOf<false, true>(store, x, v, h, m, rho, c, balsara);
            else pairForcesOf<false, false>(store, x, v, h, m, rho, c, balsara);
        }
    }

    /// pairForces of the form, with the corrected divergence chosen at run time.
    template <bool RZ, bool Solid>
    void pairForcesOf(ParticleStore<D>& store, const std::vector<Vector>& x, const std::vector<Vector>& v,
                      const std::vector<Real>& h, const std::vector<Real>& mu, const std::vector<Real>& rho,
                      const std::vector<Real>& c, const Real* balsara) {
        if (correctedDivergence_) pairForces<RZ, Solid, true>(store, x, v, h, mu, rho, c, balsara);
        else pairForces<RZ, Solid, false>(store, x, v, h, mu, rho, c, balsara);
    }

    /// The momentum, energy (and continuity) pair sums. In r-z (RZ true) the pressure force of
    /// (i, j), P_ij = (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij, takes two weights: its radial
    /// component the areal weight of the neighbour (m_i mu_j P_r on i, -m_j mu_i P_r on j: a
    /// uniform pressure exerts no force, up to the axis), its axial component the mean weight
    /// c_ij = (m_i mu_j + m_j mu_i)/2 on both (equal and opposite: the axial momentum is conserved
    /// exactly, and a uniform pressure exerts no axial force on a lattice). The viscous force
    /// takes c_ij on both components (with the areal weight on its radial component the r-z Noh
    /// and Sedov tutorials lost accuracy: Sedov's shock radius +2.15 % against +0.74 %). The
    /// internal energy takes exactly the work of all of it (a compatible partition, Owen 2014,
    /// J. Comput. Phys. 258:453): with d_ij = m_i mu_j - m_j mu_i,
    ///     m_i de_i/dt = sum_j c_ij (p_i/rho_i^2 + Pi_ij/2) v_ij . grad_i W_ij
    ///                 + d_ij/4 (v_r,i + v_r,j) P_ij,r
    /// (`energy symmetric`: c_ij (P_ij + Pi_ij grad W) . v_ij / 2 for the first term). The
    /// second term carries the hoop work -(p_i/rho_i) v_r,i/r_i to leading order; it reads radial
    /// velocities only, so the energy equation is Galilean invariant along the axis. Total energy and axial momentum
    /// are conserved as in planar geometry. Planar: mu_j = m_j, c_ij = m_i m_j, d_ij = 0, the
    /// standard forms.
    /// Solids (Solid true) add the deviatoric stress S (SolidStress) with the same pair form, the
    /// same weights and the same energy partition as the pressure (the pressure's p_i/rho_i^2
    /// becomes the matrix -(S_i/rho_i^2 + f_ij^n R_i)): planar,
    ///     dv_i/dt += sum_j m_j (S_i/rho_i^2 + S_j/rho_j^2 + f_ij^n (R_i + R_j)) grad_i W_ij,
    ///     de_i/dt -= sum_j m_j v_ij . (S_i/rho_i^2 + f_ij^n R_i) grad_i W_ij,
    /// and compute the velocity gradient for the stress rate in the same pass; with `velocityGradient
    /// corrected` the continuity equation takes the trace of the corrected gradient (as Spheral's
    /// solid hydro does): exact for a linear velocity field, as the stress rate's (in
    /// tutorials/solids/taylorBarRZ it removed the near-axis defect at 12 and 16 particles across
    /// the radius, not at 24). The pdV work of the energy equation keeps the uncorrected pair form
    /// (it must, for the exact energy balance), so e and rho then differ by the correction: an
    /// entropy error of the order of the correction, largest at free surfaces. With
    /// `stressDivergence corrected` each side of a pair acts through its own corrected gradient
    /// (Bonet & Lok 1999): the force on i is m_i m_j (T_i C_i + T_j C_j) grad W for the
    /// pressure, deviatoric and artificial stress terms T (the viscosity keeps grad W), equal and
    /// opposite on j, and the compatible energy takes v_ij . T_i C_i grad W: the pdV and stress
    /// work then use the corrected gradient, as the continuity and the stress rate do, and e and
    /// rho agree; inside a body the force is exact for a linear stress, whatever the kernel's
    /// lattice factor. In r-z the
    /// cylindrical divergence of S
    /// has hoop terms ((S_rr - S_thth)/(rho r), S_rz/(rho r)), S_thth = -(S_rr + S_zz): the axial
    /// one is the (r_j - r_i)/(2 r_i) part of the mean weight c_ij/m_i = mu_j (1 + r_j/r_i)/2
    /// (sum_j (mu_j/rho_j) (r_j - r_i) d W_ij/d r_i = 1 where the kernel is complete: to leading
    /// order, and not within about 2h of the axis, where r_i is bounded by h/4 and the ghosts'
    /// r is |r|), the radial one is added, and de_i/dt
    /// gives up exactly its work: with the d_ij term, which carries (sigma v)_r/(rho r) to leading
    /// order, the internal energy gains the hoop work sigma_thth v_r/(rho r), and the total
    /// energy is conserved as in planar geometry.
    ///
    /// Each pair is computed once where that is free of write conflicts. The particles, in the
    /// spatial order of the last re-sort, are cut into blocks (pairBlockSize); one thread takes a
    /// block and writes only to its particles. A pair within a block is computed once and acts on
    /// both (visitPairsOnce): equal and opposite pair forces, each side with its own weights and
    /// its own share of the work, which is the full-list sum's term of j read with i and j
    /// exchanged (grad_j W_ji = -grad_i W_ij and v_ji = -v_ij: the forces change sign, the work
    /// and the gradients' terms do not). A pair across blocks, or with a ghost, is computed from
    /// each side for its own particle. A particle's sums are complete after its own visit (every
    /// lower-index particle of its block has been visited before), and it is finished there (the
    /// stress rate, the hoop terms, the signal speed). The shares j receives accumulate in dvdt
    /// and dedt, the signal speed's max_j -mu_ij in vsig (which the signal speed then overwrites),
    /// the continuity and hoop sums in continuitySums_ and hoopSums_, the velocity gradient in
    /// dSdt (which the stress rate then overwrites) and the kernel moment in momentSums_.
    template <bool RZ, bool Solid, bool Corrected>
    void pairForces(ParticleStore<D>& store, const std::vector<Vector>& x, const std::vector<Vector>& v,
                    const std::vector<Real>& h, const std::vector<Real>& mu, const std::vector<Real>& rho,
                    const std::vector<Real>& c, const Real* balsara) {
        using Tensor = typename Dim<D>::Tensor;
        const Index n = store.size();
        const auto& p = withGhosts(store.scalar("p"), pAll_, n);
        Vector* a = store.vector("dvdt").data();
        Real* dedt = store.scalar("dedt").data();
        Real* vsig = store.scalar("vsig").data();
        Real* drhodt = evolvesDensity() ? store.scalar("drhodt").data() : nullptr;
        // hybridSummation: a summed particle keeps its summed density through the step (no rate)
        const Real* summed = density_ == DensityPolicy::hybridSummation ? store.scalar("densitySwitch").data() : nullptr;
        const auto& set = setIndex(store);
        const Real support = kernel_.support();
        const Real* ring = RZ ? ringMasses(store, x, h, mu).data() : nullptr;
        // `stressDivergence corrected` (Corrected): the kernel-gradient corrections C_i
        const Tensor* correction = Corrected ? kernelCorrections(store, x, h, mu, rho).data() : nullptr;
        const Tensor* S = nullptr;
        const Tensor* R = nullptr;
        const Real* wRef = nullptr;
        Tensor* dSdt = nullptr;
        Real* epsDot = nullptr;
        const Real* exponent = nullptr;
        Tensor* moment = nullptr;  // `velocityGradient corrected` (without the corrected divergence)
        if constexpr (Solid) {
            S = withGhostTensors(store.tensor("S"), SAll_, n).data();
            dSdt = store.tensor("dSdt").data();
            epsDot = store.scalar("epsDot").data();
            if (solid_->artificialStress()) {
                R = withGhostTensors(store.tensor("artificialStress"), RAll_, n).data();
                solid_->referenceKernel(store, mu, kernel_, wRefOwned_);
                wRef = withGhosts(wRefOwned_, wRefAll_, n).data();
                exponent = solid_->artificialStressExponent().data();
            }
            if (correctedGradient_ && !Corrected) {
                momentSums_.resize(n);
                moment = momentSums_.data();
            }
        }
        // r-z: 1/(2 pi r_i) turns a ring mass into i's areal weight: m_j mu_i / m_i = m_j / (2 pi r_i)
        if constexpr (RZ) {
            arealFactor_.resize(n);
#pragma omp parallel for schedule(static)
            for (Index i = 0; i < n; ++i) arealFactor_[i] = 1 / (2 * std::numbers::pi * radius(x[i], h[i]));
        }
        const Real* toAreal = RZ ? arealFactor_.data() : nullptr;
        if (RZ && interpolatedHoop_) hoopSums_.resize(n);
        Real* receivedHoop = RZ && interpolatedHoop_ ? hoopSums_.data() : nullptr;
        if (drhodt) continuitySums_.resize(n);
        Real* receivedDrho = drhodt ? continuitySums_.data() : nullptr;
        const Kernel<D> kernel = kernel_;  // a local copy: its table pointer stays in a register
        const bool compatible = compatibleEnergy_, interfaceForm = interfaceForm_, interpolatedHoop = interpolatedHoop_;
        const Index blockSize = pairBlockSize<D>(n), blocks = (n + blockSize - 1) / blockSize;

#pragma omp parallel for schedule(static)
        for (Index block = 0; block < blocks; ++block) {
            const Index begin = block * blockSize, end = std::min(n, begin + blockSize);
            for (Index i = begin; i < end; ++i) {
                vsig[i] = 0;  // the received max_j -mu_ij until i is finished
                if (receivedDrho) receivedDrho[i] = 0;
                if (receivedHoop) receivedHoop[i] = 0;
                if constexpr (Solid) {
                    dSdt[i].setZero();
                    if (moment) moment[i].setZero();
                }
            }
            for (Index i = begin; i < end; ++i) {
                // per particle, so that a pair divides only by r, rho_j and the means of its
                // viscosity and artificial stress (the divider's throughput bounded the loop)
                const Real invRhoI = 1 / rho[i], hInvI = 1 / h[i];
                const Real pi = p[i] * invRhoI * invRhoI, volumeI = mu[i] * invRhoI;
                const Real alphaI = alpha_[set[i]], betaI = beta_[set[i]];
                // r-z, hoopRate interpolated: v_r/r of i as its neighbours see it
                [[maybe_unused]] const Real hoopOfI =
                    RZ && interpolatedHoop ? v[i][0] / std::copysign(radius(x[i], h[i]), x[i][0]) : 0;
                Vector ai = Vector::Zero();
                Real dei = 0, drhoi = 0, muMaxI = 0;
                [[maybe_unused]] Real hoopSum = 0;  // r-z, hoopRate interpolated: sum_j V_j W_ij v_r,j / r_j
                [[maybe_unused]] Tensor Ti, gradVi, momentI;
                [[maybe_unused]] Real exponentI = 0;
                if constexpr (Solid) {
                    Ti = S[i] * (invRhoI * invRhoI);
                    gradVi.setZero();
                    momentI.setZero();
                    if (R) exponentI = exponent[set[i]];
                }
                // the pair (i, j): i's share always, j's too when Both (j in i's block, j > i)
                auto pair = [&]<bool Both>(Index j) __attribute__((always_inline, flatten)) {
                    const Vector xij = x[i] - x[j];
                    const Real r2 = xij.squaredNorm();
                    const Real reach = support * std::max(h[i], h[j]);
                    if (r2 >= reach * reach || r2 == 0) return;
                    const Real r = std::sqrt(r2);
                    Real w, dWdr;  // the pair means of W and dW/dr
                    kernel.evaluateMean(r, hInvI, h[i], h[j], w, dWdr);
                    const Vector gradW = (dWdr / r) * xij;
                    const Vector vij = v[i] - v[j];
                    const Real vdotx = vij.dot(xij);
                    const Real invRhoJ = 1 / rho[j], volumeJ = mu[j] * invRhoJ;
                    Real Pi = 0, muPair = 0;
                    if (vdotx < 0) {
                        Pi = viscosity(i, j, r2, 0.5 * (h[i] + h[j]), vdotx, c.data(), rho.data(), set.data(), muPair);
                        if (balsara) Pi *= 0.5 * (balsara[i] + balsara[j]);
                    }
                    // pressure terms of i and j: p/rho^2 each (standard), or p/(rho_i rho_j) (interface)
                    const Real termI = interfaceForm ? p[i] * invRhoI * invRhoJ : pi;
                    const Real termJ = interfaceForm ? p[j] * invRhoI * invRhoJ : p[j] * invRhoJ * invRhoJ;
                    // c_ij / m_i: m_j (planar), (mu_j + m_j/(2 pi r_i))/2 (r-z); the weights of
                    // i's force: the areal mu_j on the radial component, the shared one on the
                    // axial (equal and opposite: the axial momentum is conserved); d_ij / (4 m_i)
                    // times the pair's mean radial velocity, for the energy partition
                    const Real sharedI = RZ ? 0.5 * (mu[j] + ring[j] * toAreal[i]) : mu[j];
                    Vector weightI = Vector::Constant(sharedI);
                    weightI[0] = mu[j];
                    const Real radialVelocity = RZ ? v[i][0] + v[j][0] : 0;
                    const Real radialShareI = RZ ? 0.25 * (mu[j] - ring[j] * toAreal[i]) * radialVelocity : 0;
                    const Real work = vij.dot(gradW);
                    // `stressDivergence corrected`: each side's stress acts through its own corrected
                    // kernel gradient, gi = C_i grad W on i's, gj = C_j grad W on j's (kernelCorrections)
                    Vector gi = gradW, gj = gradW;
                    if constexpr (Corrected) {
                        gi = correction[i] * gradW;
                        gj = correction[j] * gradW;
                    }
                    // The pressure force per unit weight; the viscous force takes c_ij on both
                    // components. i's share of the work: its own pressure's and half the viscous
                    // (compatible), or half the pair's (symmetric). Without the corrections the planar
                    // force is one scaled gradient and the work one scaled v_ij . grad W: written so,
                    // the planar step measured 13 % faster than in the general form.
                    const Vector pressure = Corrected ? Vector(termI * gi + termJ * gj) : Vector((termI + termJ) * gradW);
                    if constexpr (RZ) ai -= weightI.cwiseProduct(pressure) + sharedI * Pi * gradW;
                    else if constexpr (Corrected) ai -= mu[j] * (pressure + Pi * gradW);
                    else ai -= (mu[j] * (termI + termJ + Pi)) * gradW;
                    if constexpr (Corrected)
                        dei += sharedI * (compatible ? termI * vij.dot(gi) + 0.5 * Pi * work
                                                     : 0.5 * (vij.dot(pressure) + Pi * work));
                    else
                        dei += sharedI * (compatible ? termI + 0.5 * Pi : 0.5 * (termI + termJ + Pi)) * work;
                    if constexpr (RZ) dei += radialShareI * pressure[0];
                    drhoi += volumeJ * work;
                    muMaxI = std::max(muMaxI, muPair);
                    // a mirror image across the axis (r < 0, v_r reversed) has its source's v_r/r
                    if (RZ && interpolatedHoop)
                        hoopSum += volumeJ * w * v[j][0] / std::copysign(radius(x[j], h[j]), x[j][0]);
                    [[maybe_unused]] Real sharedJ = 0, radialShareJ = 0;
                    [[maybe_unused]] Vector weightJ;
                    if constexpr (Both) {
                        sharedJ = RZ ? 0.5 * (mu[i] + ring[i] * toAreal[j]) : mu[i];
                        weightJ = Vector::Constant(sharedJ);
                        weightJ[0] = mu[i];
                        radialShareJ = RZ ? 0.25 * (mu[i] - ring[i] * toAreal[j]) * radialVelocity : 0;
                        if constexpr (RZ) a[j] += weightJ.cwiseProduct(pressure) + sharedJ * Pi * gradW;
                        else if constexpr (Corrected) a[j] += mu[i] * (pressure + Pi * gradW);
                        else a[j] += (mu[i] * (termI + termJ + Pi)) * gradW;
                        if constexpr (Corrected)
                            dedt[j] += sharedJ * (compatible ? termJ * vij.dot(gj) + 0.5 * Pi * work
                                                             : 0.5 * (vij.dot(pressure) + Pi * work));
                        else
                            dedt[j] += sharedJ * (compatible ? termJ + 0.5 * Pi : 0.5 * (termI + termJ + Pi)) * work;
                        if constexpr (RZ) dedt[j] -= radialShareJ * pressure[0];
                        if (receivedDrho) receivedDrho[j] += volumeI * work;
                        vsig[j] = std::max(vsig[j], muPair);
                        if (RZ && interpolatedHoop) receivedHoop[j] += volumeI * w * hoopOfI;
                    }
                    if constexpr (Solid) {
                        Tensor ownI = Ti, ownJ = S[j] * (invRhoJ * invRhoJ);
                        // the larger exponent of the pair's two materials (0 where neither has one)
                        const Real exponentIJ = R ? std::max(exponentI, exponent[set[j]]) : 0;
                        if (exponentIJ > 0) {
                            const Real fn = powerOf(w / (0.5 * (wRef[i] + wRef[j])), exponentIJ);
                            ownI += fn * R[i];
                            ownJ += fn * R[j];
                        }
                        // the pressure's weights and energy partition (in r-z the split weights and the d_ij term)
                        const Vector forceI = ownI * gi, forceJ = ownJ * gj;
                        const Vector force = forceI + forceJ;
                        if constexpr (RZ) ai += weightI.cwiseProduct(force);
                        else ai += mu[j] * force;
                        dei -= sharedI * (compatible ? vij.dot(forceI) : 0.5 * vij.dot(force));
                        if constexpr (RZ) dei -= radialShareI * force[0];
                        const Tensor velocityTerm = vij * gradW.transpose();
                        gradVi -= volumeJ * velocityTerm;
                        if (moment) momentI -= volumeJ * xij * gradW.transpose();
                        if constexpr (Both) {
                            if constexpr (RZ) a[j] -= weightJ.cwiseProduct(force);
                            else a[j] -= mu[i] * force;
                            dedt[j] -= sharedJ * (compatible ? vij.dot(forceJ) : 0.5 * vij.dot(force));
                            if constexpr (RZ) dedt[j] += radialShareJ * force[0];
                            dSdt[j] -= volumeI * velocityTerm;
                            if (moment) moment[j] -= volumeI * xij * gradW.transpose();
                        }
                    }
                };
                visitPairsOnce(list_, i, begin, end, pair);
                // every share of i is in: finish it
                if (receivedDrho) drhoi += receivedDrho[i];
                muMaxI = std::max(muMaxI, vsig[i]);
                [[maybe_unused]] const Real hoop =
                    RZ ? hoopStrainRate(i, x, v, h, mu, rho, kernel, hoopSum + (receivedHoop ? receivedHoop[i] : 0)) : 0;
                if constexpr (Solid) {
                    Tensor gradV = gradVi + dSdt[i];
                    if constexpr (Corrected) {
                        gradV = gradV * correction[i].transpose();  // sum_j V_j (v_j - v_i) (C_i grad W)^T
                        drhoi = -gradV.trace();
                    } else if (moment) {
                        momentI += moment[i];
                        if (std::abs(momentI.determinant()) > 0.25) {
                            gradV = gradV * momentI.inverse();
                            drhoi = -gradV.trace();  // continuity with the same divergence
                        }
                    }
                    solid_->rates(i, gradV, hoop, S[i], dSdt[i], epsDot[i]);
                    if constexpr (RZ && D == 2) {
                        // the radial hoop term of div S, (S_rr - S_thth)/(rho r); the internal energy
                        // gives up exactly its work, and with the d_ij partition above is left with the
                        // hoop work sigma_thth v_r/(rho r). The axial one, S_rz/(rho r), is already in
                        // the pair sum: the shared weight's (r_j - r_i)/(2 r_i) part brings it.
                        const Real hoopStress = -S[i].trace();
                        const Real hoopForce = (S[i](0, 0) - hoopStress) / (rho[i] * radius(x[i], h[i]));
                        ai[0] += hoopForce;
                        dei -= v[i][0] * hoopForce;
                    }
                }
                if constexpr (RZ) drhoi -= hoop;  // the hoop part of div v
                a[i] += ai;
                dedt[i] += dei;
                if (drhodt && !(summed && summed[i] == 0)) drhodt[i] += rho[i] * drhoi;
                vsig[i] = c[i] + 1.2 * (alphaI * c[i] + betaI * muMaxI);
            }
        }
    }

    /// r-z: the hoop strain rate v_r/r of particle i (`hoopRate`, the class description): local
    /// v_r,i / r_i, or its SPH interpolant hoopSum + V_i W_ii v_r,i / r_i, hoopSum the neighbours'
    /// sum_j V_j W_ij v_r,j / r_j.
    Real hoopStrainRate(Index i, const std::vector<Vector>& x, const std::vector<Vector>& v,
                        const std::vector<Real>& h, const std::vector<Real>& mu, const std::vector<Real>& rho,
                        const Kernel<D>& kernel, Real hoopSum) const {
        const Real own = v[i][0] / radius(x[i], h[i]);
        if (!interpolatedHoop_) return own;
        return hoopSum + mu[i] / rho[i] * kernel.W0(h[i]) * own;
    }

    /// The Monaghan & Gingold (1983) viscosity Pi_ij of an approaching pair (v_ij . x_ij < 0) at
    /// squared distance r2 (the class description), with the pair means of the materials' alpha
    /// and beta; muMax takes the pair's -mu_ij for the signal speed. One division gives both mu_ij
    /// and 1/rho_ij (the pair loops are bound by the divider's throughput).
    Real viscosity(Index i, Index j, Real r2, Real hij, Real vdotx, const Real* c, const Real* rho,
                   const int* set, Real& muMax) const {
        const Real distance = r2 + 0.01 * hij * hij, rhoSum = rho[i] + rho[j];
        const Real inverse = 1 / (distance * rhoSum);
        const Real muij = hij * vdotx * rhoSum * inverse;
        const Real alpha = 0.5 * (alpha_[set[i]] + alpha_[set[j]]);
        const Real beta = 0.5 * (beta_[set[i]] + beta_[set[j]]);
        muMax = std::max(muMax, -muij);
        return (-alpha * 0.5 * (c[i] + c[j]) * muij + beta * muij * muij) * 2 * distance * inverse;
    }

    /// M_i = sum_j (m_j/rho_j) (x_j - x_i) (grad_i W_ij)^T over the neighbours of i in `list`
    /// (the pair-mean kernel gradient): the lattice's moment the kernel corrections invert.
    typename Dim<D>::Tensor kernelMoment(const NeighbourList<D>& list, Index i, const std::vector<Vector>& x,
                                         const std::vector<Real>& h, const std::vector<Real>& mass,
                                         const std::vector<Real>& rho) const {
        typename Dim<D>::Tensor moment = Dim<D>::Tensor::Zero();
        const auto& offsets = list.offsets();
        const auto& neighbours = list.neighbours();
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbours[k];
            const Vector xij = x[i] - x[j];
            const Real r = xij.norm();
            if (r >= kernel_.support() * std::max(h[i], h[j]) || r == 0) continue;
            const Real dWdr = kernel_.meanDWdr(r, h[i], h[j]);
            moment -= (mass[j] / rho[j]) * xij * ((dWdr / r) * xij).transpose();
        }
        return moment;
    }

    /// The kernel-gradient corrections C_i = M_i^-T, M_i = sum_j V_j (x_j - x_i) (grad_i W_ij)^T
    /// (Randles & Libersky 1996, Comput. Methods Appl. Mech. Engrg. 139:375; Bonet & Lok 1999,
    /// ibid. 180:97): sum_j V_j (f_j - f_i) (C_i grad_i W_ij)^T is exact for a linear f; the
    /// identity where M is near singular (|det M| <= 1/4: few neighbours). A ghost carries its
    /// source's through its image map (a mirror's R C R^T).
    const std::vector<typename Dim<D>::Tensor>& kernelCorrections(const ParticleStore<D>& store,
                                                                 const std::vector<Vector>& x,
                                                                 const std::vector<Real>& h,
                                                                 const std::vector<Real>& mu,
                                                                 const std::vector<Real>& rho) {
        using Tensor = typename Dim<D>::Tensor;
        const Index n = store.size();
        correctionOwned_.resize(n);
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            const Tensor moment = kernelMoment(list_, i, x, h, mu, rho);
            correctionOwned_[i] =
                std::abs(moment.determinant()) > 0.25 ? Tensor(moment.inverse().transpose()) : Tensor::Identity();
        }
        return withGhostTensors(correctionOwned_, correctionAll_, n);
    }

    /// Total Lagrangian: the reference configuration (the state at the start, unless xRef and
    /// rhoRef were read with the fields: a restart), its neighbours and corrections C0_i.
    void initialiseReference(ParticleStore<D>& store) {
        using Tensor = typename Dim<D>::Tensor;
        if (solid_ && solid_->artificialStress())
            throw Error("formulation totalLagrangian is free of the tensile instability: remove the artificialStress "
                        "entries of the materials",
                        materials_->where());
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
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            const Tensor moment = kernelMoment(referenceList_, i, xRef, h, m, rhoRef);
            // F = I in the reference, corners included (a corner's det M is about 0.14); a
            // particle without the neighbours to span the space (det M ~ 0) is unbonded, F = I
            referenceCorrection_[i] =
                std::abs(moment.determinant()) > 1e-6 ? Tensor(moment.inverse().transpose()) : Tensor::Zero();
        }
        deformation_.assign(n, Tensor::Identity());
    }

    /// Total Lagrangian: the reference kernel gradient of pair (i, j), grad_X W_ij (the mean of
    /// the two h), zero beyond the support. Returns false for a pair out of reach.
    bool referenceGradient(const std::vector<Vector>& xRef, const std::vector<Real>& h, Index i, Index j,
                           Vector& gradW) const {
        const Vector Xij = xRef[i] - xRef[j];
        const Real r = Xij.norm();
        if (r >= kernel_.support() * std::max(h[i], h[j]) || r == 0) return false;
        gradW = (kernel_.meanDWdr(r, h[i], h[j]) / r) * Xij;
        return true;
    }

    /// Total Lagrangian: F_i = sum_j V0_j (x_j - x_i) (C0_i grad_X W_ij)^T and rho_i = rhoRef_i /
    /// det F_i (F = I for an unbonded particle). A particle whose F is inverted (det F <= 0: the
    /// body has folded through itself) stops the run.
    void deformationGradients(ParticleStore<D>& store) {
        using Tensor = typename Dim<D>::Tensor;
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

    /// Total Lagrangian momentum and energy (the class description): the first Piola-Kirchhoff
    /// stress P = J sigma F^-T through each side's corrected reference gradient, and the
    /// Monaghan viscosity of the current positions over the reference pairs.
    void totalLagrangianForces(ParticleStore<D>& store) {
        using Tensor = typename Dim<D>::Tensor;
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
        const auto& set = setIndex(store);
        const Tensor* S = solid_ ? store.tensor("S").data() : nullptr;
        Tensor* dSdt = solid_ ? store.tensor("dSdt").data() : nullptr;
        Real* epsDot = solid_ ? store.scalar("epsDot").data() : nullptr;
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
            const Real alphaI = alpha_[set[i]], betaI = beta_[set[i]];
            Vector ai = Vector::Zero();
            Tensor Fdot = Tensor::Zero();
            Real dei = 0, muMax = 0;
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
                    // hourglass control (Ganzenmueller 2015): the pair's separation against the
                    // one F_i and F_j predict, a pair force along x_ij; its work leaves e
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
                    const Real Pi = viscosity(i, j, r * r, hij, vdotx, c.data(), rho.data(), set.data(), muMax);
                    const Vector gradW = (kernel_.meanDWdr(r, h[i], h[j]) / r) * xij;
                    ai -= m[j] * Pi * gradW;
                    dei += 0.5 * m[j] * Pi * vij.dot(gradW);
                }
            }
            if (solid_) solid_->rates(i, Tensor(Fdot * deformation_[i].inverse()), 0, S[i], dSdt[i], epsDot[i]);
            a[i] += ai;
            dedt[i] += dei;
            vsig[i] = c[i] + 1.2 * (alphaI * c[i] + betaI * muMax);
        }
    }

    /// Balsara (1995) switch from the SPH divergence and curl of v (r-z: div v gains v_r/r).
    void balsaraSwitch(ParticleStore<D>& store, const std::vector<Vector>& x, const std::vector<Vector>& v,
                       const std::vector<Real>& m, const std::vector<Real>& rho, const std::vector<Real>& h,
                       const std::vector<Real>& c) {
        auto& f = store.scalar("balsara");
        const Index n = store.size();
        const auto& offsets = list_.offsets();
        const auto& neighbours = list_.neighbours();
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            Real div = 0;
            Eigen::Matrix<Real, 3, 1> curl = Eigen::Matrix<Real, 3, 1>::Zero();
            for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
                const Index j = neighbours[k];
                const Vector xij = x[i] - x[j];
                const Real r = xij.norm();
                if (r == 0 || r >= kernel_.support() * h[i]) continue;
                const Vector gradW = (kernel_.dWdr(r, h[i]) / r) * xij;
                const Vector vji = v[j] - v[i];
                div += m[j] * vji.dot(gradW);
                curl += m[j] * toVector3<D>(vji).cross(toVector3<D>(gradW));
            }
            div /= rho[i];
            if (axisymmetric_) div += v[i][0] / radius(x[i], h[i]);
            div = std::abs(div);
            const Real curlNorm = curl.norm() / rho[i];
            f[i] = div / (div + curlNorm + 1e-4 * c[i] / h[i] + small);
        }
    }

    std::unique_ptr<KernelFunction> kernelFunction_;
    Kernel<D> kernel_;
    NeighbourList<D> list_;
    NeighbourWatch watch_;
    std::optional<Instability> instability_;  ///< the first sign of an unstable run the searches saw
    GhostParticles<D> ghosts_;
    bool axisymmetric_ = false;
    bool interpolatedHoop_ = false;  ///< r-z `hoopRate interpolated`
    DensityPolicy density_ = DensityPolicy::summation;
    Real xi_ = 0.2;
    Real shepardLimit_ = 0.95;
    Real shepardBlend_ = 0.05;
    bool variableH_ = false;
    Real eta_ = 1.3;
    bool compatibleEnergy_ = true;
    bool interfaceForm_ = false;
    bool balsara_ = false;
    long long resortInterval_ = 10;
    double maxCo_ = 0.3;
    const Dictionary* materials_ = nullptr;
    std::vector<std::unique_ptr<EquationOfState>> eos_;
    std::vector<Real> alpha_, beta_;
    std::vector<int> setOwned_, setAll_;
    std::vector<Real> rhoNew_;
    // pairForces: the shares a particle receives from the lower-index particles of its block
    std::vector<Real> continuitySums_;  ///< sum_j V_j v_ij . grad_i W_ij (with a continuity rate)
    std::vector<Real> hoopSums_;        ///< r-z, hoopRate interpolated: sum_j V_j W_ij v_r,j / r_j
    std::vector<Real> arealFactor_;     ///< r-z: 1 / (2 pi r_i)
    std::vector<typename Dim<D>::Tensor> momentSums_;
    // fields with ghosts, refreshed by each stage that reads them
    std::vector<Vector> xAll_, vAll_;
    std::vector<Real> hAll_, mAll_, muOwned_, mu_, rhoAll_, pAll_, cAll_, balsaraAll_;
    // solids
    std::unique_ptr<SolidStress<D>> solid_;
    bool correctedGradient_ = false;
    bool correctedDivergence_ = false;
    std::vector<typename Dim<D>::Tensor> correctionOwned_, correctionAll_;
    // total Lagrangian: the reference neighbours and corrections, F, and P C0 of each particle
    bool totalLagrangian_ = false;
    Real hourglass_ = 1;
    NeighbourList<D> referenceList_;
    std::vector<typename Dim<D>::Tensor> referenceCorrection_, deformation_, piolaCorrected_;
    std::vector<typename Dim<D>::Tensor> SAll_, RAll_;
    std::vector<Real> wRefOwned_, wRefAll_;
};

ERA_REGISTER_DIMS(Package, Hydrodynamics, "hydrodynamics")

}  // namespace era
