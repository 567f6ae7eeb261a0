// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The explicit SPH solver loop of sphSolve. It owns the particle store, the packages declared
///   in `constant/sphProperties`, the integrator of `system/sphSchemes`, the run time of
///   `system/controlDict` and its function objects, and runs, each step:
///
///       dt from the packages' votes -> integrator step (evaluating the stages
///       neighbours -> density -> equationOfState -> burn -> boundaries -> forces of every package)
///       -> checks -> function objects -> write the time directory (atomically) and purge old ones.
///
///   The checks stop an unstable run with a diagnosis (what, the field and its value, time, step,
///   the particle's set, index, id and position, the last good write) and write the state of the
///   offending step for ParaView (VTK/instability.pvd): a non-finite position, velocity or evolved
///   field, a density or smoothing length at or below zero, a particle that lost all its
///   neighbours or a neighbour count that exploded (sph/NeighbourWatch.hpp), and a stable
///   time step collapsing below `deltaTCollapse` times the first step's.
///
///   A time directory holds, beside the fields and uniform/time, the state of the function
///   objects (uniform/functionObjects/functionObjectProperties) and the solver's reference step
///   for `deltaTCollapse` (uniform/solverProperties): a restart from it goes on as the
///   uninterrupted run.
///
///   SIGINT and SIGTERM stop the run after the current step with a complete time directory
///   written (stopAt writeNow), and the run then exits with status 1.
///
///   Dictionaries:
///     constant/sphProperties (optional): `packages { name { type ...; ... } }`
///     constant/materialProperties (optional): one dictionary per material named by the sets
///     system/sphSchemes      (optional): `integrator leapfrog;`
///     system/controlDict: the OpenFOAM keywords (see time/Time.hpp) plus
///         `logInterval N;`  print the step report every N steps (default 1)
///         `vtk on;`         VTK output at write times (default on; off = time directories only)
///         `deltaTCollapse 1e-6;`  stop with a diagnosis when the stable step falls below this
///                           fraction of the first step's (an unstable run)

#include "core/CommandLine.hpp"
#include "core/Dictionary.hpp"
#include "io/CaseLayout.hpp"
#include "particles/ParticleStore.hpp"
#include "particles/EvolvedFields.hpp"
#include "physics/DomainBox.hpp"
#include "physics/Integrator.hpp"
#include "physics/Package.hpp"
#include "postProcessing/FunctionObject.hpp"
#include "time/Time.hpp"

#include <filesystem>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace era {

/// Options of a run taken from the command line.
struct SolverOptions {
    bool functionObjects = true;
    std::string startTime;  ///< -time T: start from this time (overrides startFrom)
    bool latestTime = false;
};

/// Everything sphSolve needs that does not depend on the dimension.
struct SolverCase {
    SolverCase(const CommandLine& args);
    CaseLayout layout;
    Dictionary controlDict;
    Dictionary sphProperties;
    Dictionary sphSchemes;
    Dictionary materialProperties;
    SolverOptions options;
    DictionaryReadOptions readOptions;
    std::unique_ptr<Time> time;  ///< run time, positioned at the start time
    ParticleSetsInfo startInfo;  ///< particleSets of the start time (gives the dimension)
};

template <int D>
class Solver {
public:
    explicit Solver(SolverCase& sphCase, std::ostream& log);

    /// Run to the end; returns the exit status (0, or 1 after a signal).
    int run();

    const ParticleStore<D>& store() const { return store_; }

private:
    void evaluate(double t);
    /// The domain box's removal, told to the packages; true when a particle was removed.
    bool removeOutsideDomain();
    double stableDeltaT() const;
    /// Stop with a diagnosis if the state after a step is unstable (findInstability).
    void checkState() const;
    /// Error naming the file if the start time holds such a state (a non-finite or negative value read).
    void checkStartState() const;
    /// What, field, value, time, step, and the particle's set, index, id and position.
    std::string describe(const Instability& found) const;
    /// Non-finite x, v or evolved field, a density or h <= 0, or a package's sign (neighbours).
    std::optional<Instability> findInstability() const;
    /// Error with `diagnosis`, the last good write and the state of this step written for ParaView.
    [[noreturn]] void stopUnstable(const std::string& diagnosis) const;
    /// Write every set at this step to VTK/instability/<set>.vtp and VTK/instability.pvd; returns
    /// the .pvd relative to the case (or why it could not be written).
    std::string dumpForParaView() const;
    void write();
    /// uniform/functionObjects/functionObjectProperties and uniform/solverProperties of `dir`
    /// (the time directory `name` being written): what a restart from it needs beyond the fields.
    void writeRunState(const std::filesystem::path& dir, const std::string& name) const;
    void report();

    SolverCase& case_;
    std::ostream& log_;
    Time& time_;
    ParticleStore<D> store_;
    EvolvedFields evolved_;
    std::unique_ptr<Integrator<D>> integrator_;
    std::vector<std::unique_ptr<Package<D>>> packages_;
    std::vector<std::pair<Stage, std::vector<Package<D>*>>> stagePackages_;  ///< run order of evaluate()
    FunctionObjectList<D> functions_;
    DomainBox<D> domain_;         ///< particles leaving it are removed (none without `domain`)
    bool ratesCurrent_ = false;   ///< the rate fields are the derivatives of the present state
    bool stateComplete_ = false;  ///< every derived field holds a value (read back, or evaluated)
    long long logInterval_ = 1;
    double collapseFraction_ = 1e-6;
    double firstStableDeltaT_ = 0;
    std::string lastWrite_;
    std::map<std::string, double> stageSeconds_;
};

/// Install SIGINT/SIGTERM handlers that request a clean stop; `stopSignal()` is the signal
/// received (0 if none).
void installStopHandlers();
int stopSignal();

}  // namespace era
