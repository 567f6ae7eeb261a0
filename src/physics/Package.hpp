// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   A physics package: one piece of physics a scene declares (gravity, hydrodynamics, strength,
///   burn ...). A package registers the fields it needs, contributes to named stages of the
///   derivative evaluation, and votes on the time step (Spheral's physics packages). The solver
///   runs the stages in a fixed order, each over the packages that take part in it:
///
///       neighbours -> density -> equationOfState -> burn -> boundaries -> forces -> constraints
///
///   (burn: a reactive package scales the pressure the equation of state gave its explosive sets)
///
///   A scene pays only for what it declares: without a package there is no field and no stage.
///   Chosen by keyword through the `package` registry, from `constant/sphProperties`:
///
///       packages
///       {
///           gravity { value (0 -9.81 0) [m/s^2]; }   // keyword = type unless `type` is given
///       }

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "particles/ParticleStore.hpp"
#include "particles/EvolvedFields.hpp"
#include "sph/PairContext.hpp"
#include "sph/Instability.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace era {

enum class Stage { neighbours, density, equationOfState, burn, boundaries, forces, constraints };

/// The stages in the order the solver runs them.
const std::vector<Stage>& stageOrder();
std::string stageName(Stage stage);

/// Set-up information a package may need beyond its own dictionary.
struct PackageContext {
    std::string geometry;                  ///< "planar" or "axisymmetric" for 2D; empty otherwise
    double maxCo = 0.3;                    ///< Courant number (controlDict maxCo)
    const Dictionary* materials = nullptr; ///< constant/materialProperties, if the case has one
    const Dictionary* boundaries = nullptr; ///< `boundaries` of constant/sphProperties, if any
    std::string postProcessing;            ///< the case's postProcessing directory (package logs)
    std::string startTime;                 ///< the start time directory's name (a log's folder)
};

/// Error naming `what` (e.g. "particle set") and the store's sets if a name of `names` is not one
/// of them.
template <int D>
void requireSets(const ParticleStore<D>& store, const std::vector<std::string>& names, const std::string& what,
                 const SourceLocation& where) {
    std::vector<std::string> sets;
    for (const auto& s : store.sets()) sets.push_back(s.name);
    for (const auto& wanted : names)
        if (std::find(sets.begin(), sets.end(), wanted) == sets.end())
            throw Error(str() << what << " '" << wanted << "' does not exist; the sets are " << joinChoices(sets), where);
}

template <int D>
class Package {
public:
    using Registry = era::Registry<Package<D>, const std::string&, const Dictionary&, const PackageContext&>;
    static const char* familyName() { return "package"; }

    Package(std::string name) : name_(std::move(name)) {}
    virtual ~Package() = default;

    /// Build the package `type` (or `name` when the dictionary has no `type`).
    static std::unique_ptr<Package> New(const std::string& name, const Dictionary& dict, const PackageContext& context);

    const std::string& name() const { return name_; }

    /// Register the fields this package reads or writes, and the fields it evolves in time.
    virtual void registerFields(ParticleStore<D>& store, EvolvedFields& evolved) = 0;
    /// Once, after the initial fields have been read.
    virtual void initialise(ParticleStore<D>& /*store*/) {}
    /// Before each step, outside the integrator: the one place where a package may reorder or
    /// remove particles (spatial re-sorting).
    /// `stepIndex` is the global index of the step about to be taken (restart-independent).
    virtual void beginStep(ParticleStore<D>& /*store*/, long long /*stepIndex*/) {}
    /// After each step, outside the integrator: updates that act on the advanced state as a whole
    /// (the plastic return mapping and damage of the solids) rather than through a rate.
    virtual void endStep(ParticleStore<D>& /*store*/, double /*dt*/) {}
    /// The particles flagged in `removed` (one flag per particle before the removal) have just
    /// left the store (the domain box); the others keep their order.
    virtual void particlesRemoved(const std::vector<char>& /*removed*/) {}
    /// The stages this package takes part in.
    virtual std::vector<Stage> stages() const = 0;
    /// Contribute to `stage` at time t (rate fields are summed into).
    virtual void run(Stage stage, ParticleStore<D>& store, double t) = 0;
    /// Largest stable time step this package allows (great = no limit).
    virtual double maxDeltaT(const ParticleStore<D>& /*store*/) const { return great; }
    /// Which particle sets this package's limit, and why (for the diagnosis of a collapsing step).
    virtual std::string describeDeltaTLimit(const ParticleStore<D>& /*store*/) const { return {}; }
    /// After each step: a sign this package saw that the run has gone unstable (none by default).
    virtual std::optional<Instability> instability(const ParticleStore<D>& /*store*/) const { return std::nullopt; }
    /// The pair context (neighbour list, ghosts, field views) the package keeps for the SPH sums,
    /// which other packages' pair searches may use; none by default.
    virtual const PairContext<D>* pairContext() const { return nullptr; }
    /// After every package of the scene is built: a package may keep what it needs of the
    /// others (the burn, the hydrodynamics' pair context); nothing by default.
    virtual void connect(const std::vector<std::unique_ptr<Package>>& /*packages*/) {}
    /// The models the package chose, for the log's list of packages (e.g. "density summation");
    /// empty by default.
    virtual std::string describe() const { return {}; }
    /// Lines for the end of the run's log (e.g. the neighbour counts); empty by default.
    virtual std::string runSummary(const ParticleStore<D>& /*store*/) const { return {}; }

private:
    std::string name_;
};

}  // namespace era
