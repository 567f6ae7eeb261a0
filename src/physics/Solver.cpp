// SPDX-License-Identifier: GPL-3.0-or-later
#include "physics/Solver.hpp"

#include "materials/MaterialLibrary.hpp"

#include "core/Error.hpp"
#include "io/AtomicDirectory.hpp"
#include "io/ParticleFieldIO.hpp"
#include "io/PvdCollection.hpp"
#include "io/VtkWriter.hpp"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <ostream>
#include <type_traits>

namespace fs = std::filesystem;

namespace era {

namespace {
std::atomic<int> receivedSignal{0};

/// The run's state beside uniform/time: the function objects' (as OpenFOAM keeps it) and the solver's.
const fs::path functionObjectsFile = fs::path("uniform") / "functionObjects" / "functionObjectProperties";
const fs::path solverFile = fs::path("uniform") / "solverProperties";

extern "C" void onStopSignal(int signal) { receivedSignal = signal; }

Dictionary readOptional(const fs::path& file, const std::string& path, const DictionaryReadOptions& options) {
    if (fs::exists(file)) return Dictionary::readFile(file, options);
    return Dictionary(path, file.string());
}

std::string formatSeconds(double s) {
    if (!std::isfinite(s) || s < 0) return "?";
    const long long t = static_cast<long long>(s + 0.5);
    std::ostringstream os;
    os << t / 3600 << ":" << std::setw(2) << std::setfill('0') << (t / 60) % 60 << ":" << std::setw(2)
       << std::setfill('0') << t % 60;
    return os.str();
}
}  // namespace

void installStopHandlers() {
    // One signal asks for a clean stop; the handler is then reset, so a second one ends the run
    // at once (a step that never finishes can still be interrupted).
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    // SA_RESTART: a write to the log that the signal interrupts is resumed, not failed (a failed
    // write would leave std::cout in a bad state and lose the rest of the log).
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

int stopSignal() { return receivedSignal; }

SolverCase::SolverCase(const CommandLine& args) : layout(args.caseDir()) {
    readOptions.caseDir = layout.root();
    controlDict = Dictionary::readFile(layout.system("controlDict"), readOptions);
    sphProperties = readOptional(layout.constant("sphProperties"), "constant/sphProperties", readOptions);
    sphSchemes = readOptional(layout.system("sphSchemes"), "system/sphSchemes", readOptions);
    materialProperties =
        readOptional(layout.constant("materialProperties"), "constant/materialProperties", readOptions);
    resolveMaterialLibrary(materialProperties);
    options.functionObjects = !args.found("noFunctionObjects");
    options.latestTime = args.found("latestTime");
    options.startTime = args.value("time");
    if (options.latestTime && !options.startTime.empty())
        throw Error("sphSolve takes either -latestTime or -time, not both");
    // The command line overrides startFrom, as a user restarting by hand expects.
    if (options.latestTime) {
        controlDict.set("startFrom", std::string("latestTime"));
    } else if (!options.startTime.empty()) {
        controlDict.set("startFrom", std::string("startTime"));
        std::size_t used = 0;
        double value = 0;
        try {
            value = std::stod(options.startTime, &used);
        } catch (const std::exception&) {
        }
        if (used != options.startTime.size())
            throw Error("-time takes one time to start from, not '" + options.startTime + "'");
        if (!layout.findTime(value)) {
            std::vector<std::string> names;
            for (const auto& t : layout.times()) names.push_back(t.name);
            throw Error("-time " + options.startTime + " (command line): no such time directory in " +
                        layout.root().string() + "; the times are " + joinChoices(names));
        }
        controlDict.set("startTime", value);
    }
    time = std::make_unique<Time>(layout, controlDict);
    startInfo = readParticleSetsInfo(layout.timePath(time->startTimeName()));
}

template <int D>
Solver<D>::Solver(SolverCase& sphCase, std::ostream& log)
    : case_(sphCase), log_(log), time_(*sphCase.time), domain_(sphCase.sphProperties) {
    const fs::path startDir = case_.layout.timePath(time_.startTimeName());
    if (time_.endTime() <= time_.startTime())
        warning(str() << "endTime " << time_.endTime() << " is not after the start time " << time_.startTime()
                      << ": there is nothing to do",
                case_.controlDict.where("endTime"));
    if (time_.writeFormat() == WriteFormat::ascii && time_.writePrecision() < 17)
        warning(str() << "writeFormat ascii with writePrecision " << time_.writePrecision()
                      << ": the time directories round the state, so a restart from them is not exact "
                      << "(use binary, or writePrecision 17)",
                case_.controlDict.where("writePrecision"));
    if (time_.writeCompression())
        warning("writeCompression is not supported for particle field files: they are written uncompressed "
                "(the VTK output is zlib-compressed)",
                case_.controlDict.where("writeCompression"));
    collapseFraction_ = case_.controlDict.getScalarOrDefault("deltaTCollapse", Dimensions::none(), 1e-6);
    logInterval_ = std::max(1LL, case_.controlDict.getOrDefault<long long>("logInterval", 1));

    // Fields: integrator first, then each package, then whatever the start time holds.
    integrator_ = Integrator<D>::New(case_.sphSchemes);
    integrator_->registerFields(store_, evolved_);
    store_.addScalarField("m", Dimensions::mass(), true, "mass");
    store_.addLabelField("id", true, "particle number at set-up");

    PackageContext context{case_.startInfo.geometry, time_.maxCo(),
                           fs::exists(case_.layout.constant("materialProperties")) ? &case_.materialProperties
                                                                                   : nullptr,
                           case_.sphProperties.findDict("boundaries"), case_.layout.postProcessing().string(),
                           time_.startTimeName()};
    if (case_.sphProperties.found("boundaries") && !context.boundaries)
        throw Error("'boundaries' must be a dictionary of boundaries: boundaries { left { type wall; ... } }",
                    case_.sphProperties.where("boundaries"));
    if (const Dictionary* packages = case_.sphProperties.findDict("packages")) {
        for (const auto& key : packages->dictKeys()) {
            packages_.push_back(Package<D>::New(key, packages->subDict(key), context));
            packages_.back()->registerFields(store_, evolved_);
        }
    } else if (case_.sphProperties.found("packages")) {
        throw Error("'packages' must be a dictionary of packages: packages { gravity { ... } }",
                    case_.sphProperties.where("packages"));
    }
    for (auto& p : packages_) p->connect(packages_);

    // The state eraCaseSetup writes is required; everything else (rates, pressure, sound speed,
    // ...) is read when present, so that a restart resumes exactly where the run stopped, and
    // computed by the first evaluation otherwise.
    const std::vector<std::string> required{"x", "v", "m", "id", "rho", "e", "h"};
    std::vector<std::string> optional;
    for (const auto& f : store_.fields())
        if (std::find(required.begin(), required.end(), f.name) == required.end()) optional.push_back(f.name);
    readParticleFields(startDir, store_, optional);
    domain_.read(startDir, store_);
    // The stored rates and derived fields are used only if every one of them was read, for every
    // set; otherwise the first evaluation computes them all.
    stateComplete_ = !store_.sets().empty();
    for (const auto& set : store_.sets())
        for (const auto& f : optional)
            if (store_.info(f).write && !fs::exists(startDir / "particles" / set.name / f)) stateComplete_ = false;

    // Stored rates of a scheme that leaves a midpoint's rates are recomputed by its first step.
    ratesCurrent_ = stateComplete_ && integrator_->leavesCurrentRates();

    for (auto& p : packages_) p->initialise(store_);
    // The stages in their order, each with the packages that take part in it (empty stages left out).
    for (Stage stage : stageOrder()) {
        std::vector<Package<D>*> members;
        for (auto& p : packages_) {
            const auto stages = p->stages();
            if (std::find(stages.begin(), stages.end(), stage) != stages.end()) members.push_back(p.get());
        }
        if (!members.empty()) stagePackages_.emplace_back(stage, std::move(members));
    }

    // Function objects: those of controlDict, plus the VTK output at write times.
    FunctionObjectContext fo;
    fo.layout = &case_.layout;
    fo.startTimeName = time_.startTimeName();
    fo.writePrecision = time_.writePrecision();
    const Dictionary* functions =
        case_.options.functionObjects ? case_.controlDict.findDict("functions") : nullptr;
    if (!case_.options.functionObjects)
        if (const Dictionary* skipped = case_.controlDict.findDict("functions")) skipped->markAllUsed();
    functions_ = FunctionObjectList<D>(functions, fo);
    if (case_.controlDict.getSwitchOrDefault("vtk", true) && !functions_.hasType("vtk")) {
        Dictionary vtk("system/controlDict/vtk", case_.layout.system("controlDict").string());
        vtk.set("type", std::string("vtk"));
        vtk.set("writeControl", std::string("writeTime"));
        functions_.add(FunctionObject<D>::New("vtk", vtk, fo));
    }
    // the state of the run that wrote the start time: its function objects' and the solver's own
    if (fs::exists(startDir / functionObjectsFile)) functions_.restore(Dictionary::readFile(startDir / functionObjectsFile));
    if (fs::exists(startDir / solverFile))
        firstStableDeltaT_ = Dictionary::readFile(startDir / solverFile).getScalar("firstStableDeltaT", Dimensions::time());

    case_.controlDict.reportUnused();
    case_.sphProperties.reportUnused();
    case_.sphSchemes.reportUnused();
    case_.materialProperties.reportUnused();

    for (const auto& leftover : AtomicDirectory::removeLeftovers(case_.layout.root()))
        log_ << "Removed " << leftover << ": a time directory that an interrupted run did not finish writing\n";
    log_ << "Case dimension " << D << (context.geometry.empty() ? "" : " (" + context.geometry + ")") << ", "
         << store_.size() << " particles in " << store_.sets().size() << " sets, starting from time "
         << time_.startTimeName() << "\n";
    for (const auto& s : store_.sets())
        log_ << "    set " << s.name << ": " << s.size() << " particles of " << s.material << "\n";
    log_ << "Packages:";
    if (packages_.empty()) log_ << " none (free motion)";
    for (const auto& p : packages_) {
        const std::string models = p->describe();
        log_ << " " << p->name() << (models.empty() ? "" : " (" + models + ")");
    }
    log_ << "\nFields:";
    for (const auto& f : store_.fields()) log_ << " " << f.name;
    log_ << "\nMemory: " << store_.bytesPerParticle() << " bytes of fields per particle\n"
         << "OpenMP threads: " << omp_get_max_threads() << "\n\n";
}

template <int D>
void Solver<D>::evaluate(double t) {
    zeroRates(store_, evolved_);
    for (const auto& [stage, members] : stagePackages_) {
        const auto start = std::chrono::steady_clock::now();
        for (Package<D>* p : members) p->run(stage, store_, t);
        stageSeconds_[stageName(stage)] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
}

template <int D>
double Solver<D>::stableDeltaT() const {
    double dt = great;
    for (const auto& p : packages_) dt = std::min(dt, p->maxDeltaT(store_));
    return dt;
}

template <int D>
std::optional<Instability> Solver<D>::findInstability() const {
    auto printed = [](const auto& value) {
        std::ostringstream os;
        if constexpr (std::is_arithmetic_v<std::decay_t<decltype(value)>>) {
            os << value;
        } else {
            os << "(" << value.reshaped().transpose() << ")";
        }
        return os.str();
    };
    const Index n = store_.size();
    for (const char* name : {"x", "v"}) {
        const auto& f = store_.vector(name);
        for (Index i = 0; i < n; ++i)
            if (!f[i].allFinite()) return Instability{"Non-finite", name, i, printed(f[i])};
    }
    for (const auto& p : evolved_.scalars) {
        const auto& f = store_.scalar(p.field);
        for (Index i = 0; i < n; ++i)
            if (!std::isfinite(f[i])) return Instability{"Non-finite", p.field, i, printed(f[i])};
    }
    for (const auto& p : evolved_.tensors) {
        const auto& f = store_.tensor(p.field);
        for (Index i = 0; i < n; ++i)
            if (!f[i].allFinite()) return Instability{"Non-finite", p.field, i, printed(f[i])};
    }
    // a density, smoothing length or mass at or below zero: no equation of state or kernel holds there
    struct Positive {
        const char* field;
        const char* quantity;
    };
    for (const Positive& q : {Positive{"rho", "density"}, Positive{"h", "smoothing length"}, Positive{"m", "mass"}}) {
        if (!store_.has(q.field)) continue;
        const auto& f = store_.scalar(q.field);
        for (Index i = 0; i < n; ++i)
            if (!(f[i] > 0)) {
                const std::string what = !std::isfinite(f[i]) ? std::string("Non-finite")
                                         : f[i] < 0           ? std::string("Negative ") + q.quantity
                                                              : std::string("Zero ") + q.quantity;
                return Instability{what, q.field, i, printed(f[i])};
            }
    }
    for (const auto& p : packages_)
        if (auto found = p->instability(store_)) return found;
    return std::nullopt;
}

template <int D>
std::string Solver<D>::dumpForParaView() const {
    // every set at this step, beside the run's VTK output: VTK/instability/<set>.vtp and a .pvd
    try {
        const fs::path dir = case_.layout.vtk() / "instability";
        const fs::path collection = case_.layout.vtk() / "instability.pvd";
        fs::remove_all(dir);
        fs::remove(collection);
        PvdCollection pvd(collection);
        for (const auto& set : store_.sets()) {
            const fs::path file = dir / (set.name + ".vtp");
            writeVtkSet(file, store_, set, time_.value());
            pvd.add(time_.value(), set.name, file);
        }
        pvd.write();
        return fs::relative(collection, case_.layout.root()).string();
    } catch (const std::exception& e) {
        return std::string("(not written: ") + e.what() + ")";
    }
}

template <int D>
void Solver<D>::stopUnstable(const std::string& diagnosis) const {
    throw Error(str() << diagnosis << "\n    last good write: " << (lastWrite_.empty() ? time_.startTimeName() : lastWrite_)
                      << "\n    the state of this step, for ParaView: " << dumpForParaView());
}

template <int D>
std::string Solver<D>::describe(const Instability& found) const {
    std::ostringstream os;
    os << found.what << " " << found.field << " = " << found.value << " at time " << time_.name() << " (step "
       << time_.index() << ")";
    if (found.particle >= 0) {
        const Index i = found.particle;
        const auto& set = store_.sets()[store_.setOf(i)];
        os << "\n    particle " << i - set.begin << " of set '" << set.name << "' (id " << store_.label("id")[i]
           << ") at x = (" << store_.vector("x")[i].transpose() << ")";
    }
    if (!found.detail.empty()) os << "\n    " << found.detail;
    return os.str();
}

template <int D>
void Solver<D>::checkState() const {
    if (const auto found = findInstability()) stopUnstable(describe(*found));
}

template <int D>
void Solver<D>::checkStartState() const {
    const auto found = findInstability();
    if (!found) return;
    std::ostringstream os;
    os << "The start time holds a state no run can start from:\n" << describe(*found);
    if (found->particle >= 0)
        os << "\n    file: "
           << (fs::path(time_.startTimeName()) / "particles" / store_.sets()[store_.setOf(found->particle)].name /
               found->field).string();
    throw Error(os.str());
}

template <int D>
void Solver<D>::write() {
    const auto start = std::chrono::steady_clock::now();
    const std::string name = time_.name();
    {
        AtomicDirectory dir(case_.layout.timePath(name));
        FieldWriteOptions options;
        options.format = time_.writeFormat();
        options.precision = time_.writePrecision();
        options.location = name;
        writeParticleFields(dir.path(), store_, options, case_.startInfo.geometry);
        writeTimeState(dir.path(), time_.state());
        writeRunState(dir.path(), name);
        domain_.write(dir.path(), store_);
        dir.commit();
    }
    lastWrite_ = name;
    for (const auto& old : time_.written()) fs::remove_all(case_.layout.timePath(old));
    stageSeconds_["write"] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

template <int D>
void Solver<D>::writeRunState(const fs::path& dir, const std::string& name) const {
    fs::create_directories(dir / functionObjectsFile.parent_path());
    FoamFileHeader header;
    header.location = name + "/uniform/functionObjects";
    header.object = "functionObjectProperties";
    writeDictionaryFile(dir / functionObjectsFile, functions_.state(name + "/" + functionObjectsFile.string()), header);
    Dictionary solver(name + "/" + solverFile.string());
    solver.set("firstStableDeltaT", firstStableDeltaT_);
    header.location = name + "/uniform";
    header.object = "solverProperties";
    writeDictionaryFile(dir / solverFile, solver, header);
}

template <int D>
void Solver<D>::report() {
    const double clock = time_.elapsedClockTime();
    const double span = time_.endTime() - time_.startTime();
    const double done = span > 0 ? (time_.value() - time_.startTime()) / span : 1.0;
    const double remaining = done > 0 ? clock * (1 - done) / done : -1;
    log_ << "deltaT = " << time_.deltaT() << "\n"
         << "Progress " << std::fixed << std::setprecision(1) << 100 * done << " %  estimated time left "
         << formatSeconds(remaining) << std::defaultfloat << std::setprecision(6) << "\n"
         << "ExecutionTime = " << time_.elapsedCpuTime() << " s  ClockTime = " << std::llround(clock) << " s\n\n";
}

template <int D>
bool Solver<D>::removeOutsideDomain() {
    if (domain_.apply(store_) == 0) return false;
    for (auto& p : packages_) p->particlesRemoved(domain_.removed());
    return true;
}

template <int D>
int Solver<D>::run() {
    installStopHandlers();
    checkStartState();
    if (removeOutsideDomain()) stateComplete_ = false;
    if (const std::string removed = domain_.report(time_.name(), time_.index()); !removed.empty()) log_ << removed << "\n";
    // The state at the start must be complete (pressure, sound speed, rates) before the first
    // time-step vote and the first function-object sample.
    if (!stateComplete_) {
        evaluate(time_.value());
        ratesCurrent_ = true;
        stateComplete_ = true;
    }
    functions_.step(store_, SampleTime{time_.value(), time_.index(), true});

    log_ << "Starting time loop\n\n";
    stageSeconds_.clear();  // the stages of the time loop only (not the first evaluation's)
    const auto loopStart = std::chrono::steady_clock::now();
    long long steps = 0;
    while (time_.running()) {
        if (time_.readIfModified()) log_ << "Re-read system/controlDict\n";
        if (stopSignal() != 0) time_.requestStop(StopAt::writeNow);

        const double t0 = time_.value();
        const double stable = stableDeltaT();
        if (firstStableDeltaT_ == 0) firstStableDeltaT_ = stable;
        if (stable < collapseFraction_ * firstStableDeltaT_) {
            std::ostringstream os;
            os << "The time step collapsed to " << stable << " (below " << collapseFraction_ << " x the first step's "
               << firstStableDeltaT_ << ") at time " << time_.name() << " (step " << time_.index()
               << "): the run is unstable.";
            for (const auto& p : packages_) {
                const std::string why = p->describeDeltaTLimit(store_);
                if (!why.empty()) os << "\n    " << why;
            }
            stopUnstable(os.str());
        }
        const double dt = time_.setDeltaT(stable);
        time_.advance();
        const bool printing = time_.index() % logInterval_ == 0 || time_.writeTime() || !time_.running();
        if (printing) log_ << "Time = " << time_.name() << "\n\n";

        // a removal changes the neighbours of the particles left: their rates are evaluated again
        if (removeOutsideDomain()) ratesCurrent_ = false;
        for (auto& p : packages_) p->beginStep(store_, time_.index());
        const auto start = std::chrono::steady_clock::now();
        integrator_->step(store_, evolved_, t0, dt, [this](double t) { evaluate(t); }, ratesCurrent_);
        for (auto& p : packages_) p->endStep(store_, dt);
        stageSeconds_["integrate"] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        checkState();
        ++steps;

        if (time_.writeTime()) write();
        const auto sampling = std::chrono::steady_clock::now();
        functions_.step(store_, SampleTime{time_.value(), time_.index(), time_.writeTime()});
        stageSeconds_["functionObjects"] +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - sampling).count();
        if (printing) {
            if (const std::string removed = domain_.report(time_.name(), time_.index()); !removed.empty())
                log_ << removed << "\n";
            report();
            log_.flush();  // a redirected log is block-buffered: keep it current, and whole on a crash
        }
    }
    functions_.end();

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart).count();
    log_ << "Steps: " << steps << ", particles: " << store_.size() << ", wall time " << wall << " s";
    if (!domain_.removedBySet().empty()) {
        long long removed = 0;
        for (const auto& entry : domain_.removedBySet()) removed += entry.second;
        log_ << ", " << removed << " removed at the domain box";
    }
    if (wall > 0 && steps > 0)
        log_ << ", " << static_cast<double>(steps) * static_cast<double>(store_.size()) / wall / 1e6
             << " million particle-steps/s";
    log_ << "\nTime by stage (s, integrate includes the stages):";
    for (const auto& [k, v] : stageSeconds_) log_ << " " << k << " " << v;
    for (const auto& p : packages_)
        if (const std::string summary = p->runSummary(store_); !summary.empty()) log_ << "\n" << summary;
    log_ << "\n\nEnd\n\n";

    if (stopSignal() != 0) {
        std::cerr << programName() << ": stopped by signal " << stopSignal() << " at time " << time_.name()
                  << "; the state is written in " << (lastWrite_.empty() ? std::string("(nothing)") : lastWrite_)
                  << "\n";
        return 1;
    }
    return 0;
}

template class Solver<1>;
template class Solver<2>;
template class Solver<3>;

}  // namespace era
