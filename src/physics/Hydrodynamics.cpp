// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Compressible SPH hydrodynamics (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543;
///   Monaghan 2005, Rep. Prog. Phys. 68:1703), the package every material model builds on. It
///   assembles the sph library's parts for the scene and runs them in its stages:
///     neighbours       the pair context's list, ghosts and re-sorting (PairContext)
///     density          the density policy (DensityPolicy: `density`), then h when variable
///     equationOfState  each set's equation of state; the solids' stress state (SolidStress)
///     forces           the forces pass (ForcesPass, ForcesStage) with the viscosity model
///                      (ArtificialViscosity: `viscosity`)
///   or, with `formulation totalLagrangian`, the reference-configuration form (TotalLagrangian).
///   `sphSolve -list density` and `-list viscosity` list the policies and models; the log names
///   the ones chosen.
///
///   Time step (Monaghan 1992): dt = maxCo min_i h_i / v_sig,i, the viscosity model's signal
///   speed, and the force condition dt <= 0.25 min_i sqrt(h_i / |a_i|).
///   Smoothing length: `smoothingLength constant` keeps the h of the initial fields;
///   `smoothingLength variable; eta 1.3;` sets h_i = eta (m_i/rho_i)^(1/D) after each density
///   (r-z: the areal mass, h_i = eta (mu_i/rho_i)^(1/2)).
///   Boundaries (`boundaries` of constant/sphProperties: walls, symmetry planes, periodic; see
///   GhostBoundary) add ghost particles, neighbours j that carry their source's state; in r-z
///   the axis r = 0 is a symmetry plane (a particle that crosses it is reflected).
///
/// Usage (constant/sphProperties; materials in constant/materialProperties)
///   packages
///   {
///       hydrodynamics
///       {
///           kernel           cubicSpline;  // cubicSpline | quinticSpline | wendlandC2 | wendlandC4
///           density          summation;    // sphSolve -list density (their entries: DensityPolicy.hpp)
///           viscosity        monaghanGingold;  // sphSolve -list viscosity; balsara on|off
///           smoothingLength  constant;     // constant | variable (then eta)
///           energy           compatible;   // compatible | symmetric
///           pressureGradient standard;     // standard | interface (large density ratios)
///           skin             0.2;          // neighbour-list skin of a pair, fraction of its support radius (3D: 0.1)
///           resortInterval   50;           // steps between spatial re-sorts (0: never)
///           neighbourGrowthLimit 20;       // stop when a neighbour count exceeds this x the largest
///                                          //   at the start (NeighbourWatch; a particle losing all
///                                          //   its neighbours in a step stops the run too)
///           velocityGradient standard;     // standard | corrected (solids: Randles-Libersky, also in continuity)
///           hoopRate         local;        // local | interpolated (r-z: v_r/r of i, or its SPH interpolant)
///           stressDivergence standard;     // standard | corrected (Bonet-Lok kernel gradient in the momentum equation)
///           formulation      updatedLagrangian;  // updatedLagrangian | totalLagrangian (one elastic body)
///           vectorLanes      auto;         // auto | off: the pair passes in SIMD lanes where the
///                                          //   form has them (LanePass), or scalar everywhere
///       }
///   }
///   // constant/materialProperties
///   gas { equationOfState idealGas; gamma 1.4; viscosity { alpha 1; beta 2; } }

#include "kernels/Kernel.hpp"
#include "materials/EquationOfState.hpp"
#include "physics/Package.hpp"
#include "sph/ArtificialViscosity.hpp"
#include "sph/DensityPolicy.hpp"
#include "sph/ForcesStage.hpp"
#include "sph/PairContext.hpp"
#include "sph/SolidStress.hpp"
#include "sph/TotalLagrangian.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace era {

namespace {

/// The neighbour list's and re-sorting's settings of the hydrodynamics dictionary.
/// The skin is a fraction of each pair's support radius: 0.2 in 1D and 2D, 0.1 in 3D (where the
/// listed pairs, and the memory, grow with the cube of the cut-off; docs/performance.md).
template <int D>
PairContextSettings pairSettings(const Dictionary& dict) {
    PairContextSettings s;
    s.skinFraction = dict.getScalarOrDefault("skin", Dimensions::none(), D == 3 ? 0.1 : 0.2);
    if (!(s.skinFraction >= 0) || !std::isfinite(s.skinFraction))
        throw Error(str() << "skin must be >= 0, a fraction of each pair's support radius, not " << s.skinFraction,
                    dict.where("skin"));
    s.resortInterval = dict.getOrDefault<long long>("resortInterval", s.resortInterval);
    if (s.resortInterval < 0)
        throw Error("resortInterval must not be negative (0: never re-sort)", dict.where("resortInterval"));
    s.vectorLanes = dict.getWordOrDefault("vectorLanes", {"auto", "off"}, "auto") == "auto";
    s.growthLimit = dict.getScalarOrDefault("neighbourGrowthLimit", Dimensions::none(), s.growthLimit);
    if (!(s.growthLimit > 1))
        throw Error(str() << "neighbourGrowthLimit must be > 1 (a multiple of the largest neighbour count at the "
                             "start), not " << s.growthLimit,
                    dict.where("neighbourGrowthLimit"));
    return s;
}

/// The forms of the momentum and energy equations of the hydrodynamics dictionary.
template <int D>
typename ForcesStage<D>::Options forcesOptions(const Dictionary& dict, bool axisymmetric) {
    typename ForcesStage<D>::Options o;
    if (dict.getWordOrDefault("pressureGradient", {"standard", "interface"}, "standard") == "interface")
        o.form.own = 0, o.form.partner = 1;
    if (dict.getWordOrDefault("energy", {"compatible", "symmetric"}, "compatible") == "symmetric")
        o.form.ownWork = 0.5, o.form.otherWork = 0.5;
    const bool correctedGradient =
        dict.getWordOrDefault("velocityGradient", {"standard", "corrected"}, "standard") == "corrected";
    const bool correctedDivergence =
        dict.getWordOrDefault("stressDivergence", {"standard", "corrected"}, "standard") == "corrected";
    if (correctedDivergence && !correctedGradient)
        throw Error("stressDivergence corrected needs velocityGradient corrected (it takes the same kernel "
                    "correction)",
                    dict.where("stressDivergence"));
    o.divergence = correctedDivergence ? StressDivergence::correctedDivergence
                   : correctedGradient ? StressDivergence::correctedGradient
                                       : StressDivergence::standard;
    o.interpolatedHoop = dict.getWordOrDefault("hoopRate", {"local", "interpolated"}, "local") == "interpolated";
    if (!axisymmetric && dict.found("hoopRate"))
        throw Error("hoopRate is for geometry axisymmetric only (the case is planar)", dict.where("hoopRate"));
    return o;
}

}  // namespace

template <int D>
class Hydrodynamics final : public Package<D> {
public:
    using Vector = typename Dim<D>::Vector;

    Hydrodynamics(const std::string& name, const Dictionary& dict, const PackageContext& context)
        : Package<D>(name),
          kernelFunction_(KernelFunction::New(dict.getOrDefault<std::string>("kernel", "cubicSpline"),
                                              dict.where("kernel"))),
          kernel_(*kernelFunction_),
          context_(pairSettings<D>(dict), context.boundaries, context.geometry == "axisymmetric", kernel_.support()),
          forces_(forcesOptions<D>(dict, context.geometry == "axisymmetric")),
          maxCo_(context.maxCo) {
        if (!context.materials)
            throw Error("hydrodynamics needs constant/materialProperties with the equation of state of each material",
                        dict.where());
        materials_ = context.materials;
        variableH_ = dict.getWordOrDefault("smoothingLength", {"constant", "variable"}, "constant") == "variable";
        eta_ = dict.getScalarOrDefault("eta", Dimensions::none(), 1.3);
        if (!(eta_ > 0)) throw Error("eta must be positive", dict.where("eta"));
        if (SolidStress<D>::declared(*materials_))
            solid_ = std::make_unique<SolidStress<D>>(*materials_, context_.axisymmetric());
        const bool totalLagrangian = dict.getWordOrDefault("formulation", {"updatedLagrangian", "totalLagrangian"},
                                                           "updatedLagrangian") == "totalLagrangian";
        if (totalLagrangian) {
            const SourceLocation where = dict.where("formulation");
            auto refuse = [&](const std::string& what) {
                throw Error("formulation totalLagrangian " + what + " (the body keeps its reference neighbours)", where);
            };
            if (context_.axisymmetric()) refuse("is planar only (not geometry axisymmetric)");
            if (context_.ghosts().active()) refuse("takes no boundaries (walls, symmetry planes, periodic)");
            if (variableH_) refuse("keeps the reference h: smoothingLength constant");
            if (dict.found("density")) refuse("takes the density from det F: remove the 'density' entry");
            if (dict.getSwitchOrDefault("balsara", false)) refuse("has no Balsara switch");
            if (dict.found("viscosity")) refuse("takes the Monaghan-Gingold viscosity: remove the 'viscosity' entry");
            if (dict.found("stressDivergence") || dict.found("velocityGradient"))
                refuse("always uses the corrected reference gradient: remove 'velocityGradient' and 'stressDivergence'");
            const Real hourglass = dict.getScalarOrDefault("hourglassControl", Dimensions::none(), 1);
            if (hourglass < 0) throw Error("hourglassControl must not be negative", dict.where("hourglassControl"));
            totalLagrangian_ = std::make_unique<TotalLagrangian<D>>(kernel_, solid_.get(), hourglass);
            context_.freezeOrder();  // the reference neighbours keep the particle order
        } else {
            density_ = DensityPolicy<D>::New(dict);
            viscosity_ = ArtificialViscosity<D>::New(dict);
        }
    }

    std::string describe() const override {
        if (totalLagrangian_) return "kernel " + kernel_.name() + ", formulation totalLagrangian";
        auto withSettings = [](const std::string& keyword, const std::string& settings) {
            return settings.empty() ? keyword : keyword + " (" + settings + ")";
        };
        return "kernel " + kernel_.name() + ", density " + withSettings(density_->keyword(), density_->settings()) +
               ", viscosity " + withSettings(viscosity_->keyword(), viscosity_->settings()) + ", " + pairPass();
    }

    /// Which passes run in vector lanes (LanePass: the forms that have them), with the
    /// instruction set the dispatch chose, or "scalar pair pass".
    std::string pairPass() const {
        const bool lanes = context_.lanesEnabled() && LanePass<D>::covers(kernel_);
        const bool density = lanes && density_->keyword() == "summation";
        const bool forces = forces_.lanesCover(context_, kernel_, *viscosity_, solid_.get());
        if (!density && !forces) return "scalar pair pass";
        return "vector lanes (" + LanePass<D>::target() + ": " +
               (density && forces ? "density, forces" : density ? "density; forces scalar" : "forces; density scalar") +
               ")";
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
        if (solid_) solid_->registerFields(store, evolved);
        if (totalLagrangian_) {
            totalLagrangian_->registerFields(store);
            return;
        }
        if (density_->evolvesDensity()) {
            store.addScalarField("drhodt", Dimensions::make(1, -3, -1), true, "rate of density");
            evolved.addScalar("rho", "drhodt");
        }
        density_->registerFields(store);
        viscosity_->registerFields(store);
        store.addLabelField("neighbours", false, "neighbour count at the last neighbour search");
    }

    void initialise(ParticleStore<D>& store) override {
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
        }
        if (solid_) solid_->initialise(store);
        if (totalLagrangian_) totalLagrangian_->initialise(store, *materials_);
        else viscosity_->initialise(store, *materials_);
    }

    std::vector<Stage> stages() const override {
        return {Stage::neighbours, Stage::density, Stage::equationOfState, Stage::forces};
    }

    /// Re-sort and rebuild as the pair context decides (a restarted run re-sorts at the same
    /// steps as an uninterrupted one: the order of every sum is the same, the restart exact).
    void beginStep(ParticleStore<D>& store, long long stepIndex) override { context_.beginStep(store, stepIndex); }
    void particlesRemoved(const std::vector<char>& removed) override { context_.particlesRemoved(removed); }

    void run(Stage stage, ParticleStore<D>& store, double) override {
        switch (stage) {
            case Stage::neighbours:
                if (!totalLagrangian_) context_.refreshNeighbours(store);  // the reference neighbours are fixed
                break;
            case Stage::density:
                if (totalLagrangian_) {
                    totalLagrangian_->deformationGradients(store);
                } else {
                    density_->compute(context_, kernel_, store);
                    if (variableH_) {
                        updateSmoothingLength(store);
                        // the forces take the new h: the list must hold their pairs too
                        context_.refreshNeighbours(store);
                    }
                }
                break;
            case Stage::equationOfState:
                for (std::size_t k = 0; k < store.sets().size(); ++k) {
                    const auto& s = store.sets()[k];
                    eos_[k]->compute(s.begin, s.end, store.scalar("rho").data(), store.scalar("e").data(),
                                     store.scalar("p").data(), store.scalar("cs").data());
                }
                if (solid_) solid_->afterEquationOfState(store);
                break;
            case Stage::forces:
                if (totalLagrangian_) totalLagrangian_->forces(store);
                else forces_.run(context_, kernel_, store, *viscosity_, *density_, solid_.get());
                break;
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

    std::string runSummary(const ParticleStore<D>& store) const override {
        return totalLagrangian_ ? std::string() : context_.summary(store, kernel_.support());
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

    std::optional<Instability> instability(const ParticleStore<D>&) const override { return context_.instability(); }

    const PairContext<D>* pairContext() const override { return totalLagrangian_ ? nullptr : &context_; }

private:
    /// The step particle i allows: Courant maxCo h / signal speed, and the force condition
    /// 0.25 sqrt(h / |a|) (Monaghan 1992); great when neither limits it.
    double particleDeltaT(Real h, Real signal, const Vector& accel) const {
        double dt = signal > 0 ? maxCo_ * h / signal : great;
        const Real a = accel.norm();
        if (a > 0) dt = std::min(dt, 0.25 * std::sqrt(h / a));
        return dt;
    }

    /// h_i = eta V_i^(1/D), V_i = m_i/rho_i (planar) or mu_i/rho_i (r-z: the area in the r-z plane).
    void updateSmoothingLength(ParticleStore<D>& store) {
        if (!variableH_) return;
        const auto& x = store.vector("x");
        const auto& m = store.scalar("m");
        const auto& rho = store.scalar("rho");
        auto& h = store.scalar("h");
        const Index n = store.size();
        const bool rz = context_.axisymmetric();
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            const Real mass = rz ? m[i] / (2 * std::numbers::pi * axisRadius(x[i], h[i])) : m[i];
            h[i] = eta_ * std::pow(mass / rho[i], 1.0 / D);
        }
    }

    std::unique_ptr<KernelFunction> kernelFunction_;
    Kernel<D> kernel_;
    PairContext<D> context_;
    ForcesStage<D> forces_;
    std::unique_ptr<DensityPolicy<D>> density_;
    std::unique_ptr<ArtificialViscosity<D>> viscosity_;
    std::unique_ptr<SolidStress<D>> solid_;
    std::unique_ptr<TotalLagrangian<D>> totalLagrangian_;
    bool variableH_ = false;
    Real eta_ = 1.3;
    double maxCo_ = 0.3;
    const Dictionary* materials_ = nullptr;
    std::vector<std::unique_ptr<EquationOfState>> eos_;
};

ERA_REGISTER_DIMS(Package, Hydrodynamics, "hydrodynamics")

}  // namespace era
