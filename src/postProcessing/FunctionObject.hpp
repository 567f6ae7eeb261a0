// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Function objects: run-time post-processing configured in `controlDict/functions`, run by
///   sphSolve during the run and by `sphPostProcess -func NAME` on stored times afterwards (the
///   same code both ways). Chosen by `type` through the `functionObject` registry; every type is
///   registered for D = 1, 2 and 3 (`ERA_REGISTER_FUNCTION_OBJECT`).
///
///   Common entries:
///     type           the registered keyword (probes, setAverage, vtk, ...)
///     enabled        switch, default on; a disabled object does nothing (FunctionObjectList does
///                    not even build it)
///     writeControl   when `step()` samples and writes (OpenFOAM's names):
///                      timeStep           every writeInterval-th call of step() (calls N, 2N, ...)
///                      writeTime          every writeInterval-th call with SampleTime::outputTime
///                                         (`outputTime` accepted as an alias)
///                      runTime,           the first call at or past each multiple of
///                      adjustableRunTime  writeInterval seconds (floor(t/writeInterval + 1e-9)
///                                         grows); the same rule for both, since the solver
///                                         itself lands on write times (`adjustable` accepted as
///                                         an alias). The first call of a run always samples.
///                    default timeStep (a type may choose another default: vtk uses writeTime)
///     writeInterval  steps (a whole number >= 1) for timeStep / writeTime, seconds (> 0, unit
///                    optional) for runTime / adjustableRunTime; default 1
///
///   In post-processing (`FunctionObjectContext::postProcess`, sphPostProcess) every stored time is
///   presented as an output time and every function object executes at each one: writeControl
///   and writeInterval are ignored.
///
///   Output goes to `postProcessing/<name>/<startTime>/<file>`, where startTime is the name of the
///   time the run (or the post-processing pass) started from, as OpenFOAM does: a restart opens a
///   new folder next to the old one. The folder is created on the first write, not before.
///
/// Usage
///   functions
///   {
///       gauges { type probes; fields (rho v); probeLocations ((0 0 0) (0.1 0 0)); }
///       plate  { type setAverage; set plate; fields (v); writeControl runTime; writeInterval 1e-6; }
///   }
///
///   FunctionObjectList<2> functions(controlDict.findDict("functions"), context);
///   ... each step: functions.step(store, SampleTime{t, index, runTime.writeTime()});
///   functions.end();
///
/// References
///   OpenFOAM functionObjectList / timeControl (writeControl semantics), case-workflow.md 2.6.

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "io/CaseLayout.hpp"
#include "particles/ParticleStore.hpp"

#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace era {

/// The moment a function object is called at: the time, the step index, and whether the solver
/// writes a time directory now (post-processing passes every stored time as an output time).
struct SampleTime {
    double value = 0;
    long long index = 0;
    bool outputTime = false;
};

/// What a function object needs from its surroundings.
struct FunctionObjectContext {
    const CaseLayout* layout = nullptr;
    std::string startTimeName;  ///< sub-directory of postProcessing/<name>/ ("0" if empty)
    int writePrecision = 6;
    bool postProcess = false;   ///< true when run by sphPostProcess on stored times
};

template <int D>
class FunctionObject {
public:
    using Registry = era::Registry<FunctionObject<D>, const std::string&, const Dictionary&,
                                   const FunctionObjectContext&>;
    static const char* familyName() { return "functionObject"; }

    /// Reads the common entries; writeControl defaults to timeStep.
    FunctionObject(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);
    /// Same, with another default writeControl (e.g. "writeTime" for vtk).
    FunctionObject(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context,
                   const std::string& defaultWriteControl);
    virtual ~FunctionObject() = default;

    /// Build from a dictionary with a `type` entry.
    static std::unique_ptr<FunctionObject> New(const std::string& name, const Dictionary& dict,
                                               const FunctionObjectContext& context);

    const std::string& name() const { return name_; }
    const std::string& type() const { return type_; }  ///< the `type` keyword (empty if none)
    bool enabled() const { return enabled_; }

    /// Called once per step (and once per stored time in post-processing); acts only when its own
    /// write control says so (`isTime`). The first call checks the object's settings against the
    /// store (`prepare`), so a wrong field or set name fails at once, not at the first write.
    void step(const ParticleStore<D>& store, const SampleTime& time);
    /// At the end of the run / pass.
    virtual void end() {}

    /// The state a restarted run needs to go on as the uninterrupted one would (the write
    /// control's counters and what `writeState` adds), kept in each time directory's
    /// uniform/functionObjects/functionObjectProperties as OpenFOAM keeps it.
    void saveState(Dictionary& state) const;
    void restoreState(const Dictionary& state);

protected:
    /// Check store-dependent settings (field and set names); called once, at the first step().
    virtual void prepare(const ParticleStore<D>& /*store*/) {}
    /// Sample and write now.
    virtual void execute(const ParticleStore<D>& store, double time) = 0;
    /// A derived object's own restart state (e.g. a reference value taken at the first sample).
    virtual void writeState(Dictionary& /*state*/) const {}
    virtual void readState(const Dictionary& /*state*/) {}

    /// postProcessing/<name>/<startTime>/ (created on each call; call it when writing).
    std::filesystem::path outputDirectory() const;

    /// Types of the fields `names`, each of which must be a scalar or vector field of `store`;
    /// otherwise an Error at `where` naming this function object and listing the valid fields.
    std::vector<FieldType> sampledFieldTypes(const ParticleStore<D>& store, const std::vector<std::string>& names,
                                             const SourceLocation& where) const;
    const FunctionObjectContext& context() const { return context_; }
    /// The case layout; Error if the context has none.
    const CaseLayout& layout() const;
    /// Entry path and file of this object's dictionary, for messages.
    const SourceLocation& where() const { return where_; }

private:
    enum class Control { timeStep, writeTime, runTime };

    bool isTime(const SampleTime& time);

    std::string name_;
    std::string type_;
    FunctionObjectContext context_;
    SourceLocation where_;
    Control writeControl_ = Control::timeStep;
    double writeInterval_ = 1;
    long long stepInterval_ = 1;
    bool enabled_ = true;
    bool prepared_ = false;
    long long lastInterval_ = std::numeric_limits<long long>::min();
    long long stepsSeen_ = 0;
};

/// The `functions` sub-dictionary of a controlDict as a list of function objects, in file order.
/// Primitive entries are skipped with a warning (`libs` silently, for OpenFOAM dictionaries).
template <int D>
class FunctionObjectList {
public:
    FunctionObjectList() = default;
    /// `functions` may be null (no function objects). `only` restricts to the named ones; a name
    /// not defined in `functions` is an Error listing the defined names. Disabled objects
    /// (`enabled off`) are skipped, with a warning if `only` names them.
    FunctionObjectList(const Dictionary* functions, const FunctionObjectContext& context,
                       const std::vector<std::string>& only = {});
    void step(const ParticleStore<D>& store, const SampleTime& time);
    void end();
    std::size_t size() const { return objects_.size(); }

    /// Every object's restart state, one sub-dictionary per object name (FunctionObject::saveState).
    Dictionary state(const std::string& path) const;
    /// Restore each object that has a sub-dictionary in `state` (a start time written by sphSolve).
    void restore(const Dictionary& state);

    /// Append an object built by the application (e.g. sphSolve's implicit `vtk`).
    void add(std::unique_ptr<FunctionObject<D>> object);
    /// True if an object of this `type` is in the list.
    bool hasType(const std::string& type) const;
    /// True if an object of this name is in the list.
    bool has(const std::string& name) const;
    const FunctionObject<D>& operator[](std::size_t k) const { return *objects_[k]; }

private:
    std::vector<std::unique_ptr<FunctionObject<D>>> objects_;
};

extern template class FunctionObject<1>;
extern template class FunctionObject<2>;
extern template class FunctionObject<3>;
extern template class FunctionObjectList<1>;
extern template class FunctionObjectList<2>;
extern template class FunctionObjectList<3>;

}  // namespace era

/// Register the class template `Derived<D>` (constructible from the family's arguments) under
/// `word` for D = 1, 2 and 3. Use at namespace scope inside namespace era, in Derived's .cpp.
#define ERA_REGISTER_FUNCTION_OBJECT(Derived, word)                                                    \
    ERA_REGISTER_FUNCTION_OBJECT_D_(Derived, word, 1)                                                  \
    ERA_REGISTER_FUNCTION_OBJECT_D_(Derived, word, 2)                                                  \
    ERA_REGISTER_FUNCTION_OBJECT_D_(Derived, word, 3)

#define ERA_REGISTER_FUNCTION_OBJECT_D_(Derived, word, D)                                              \
    namespace {                                                                                        \
    [[maybe_unused]] const bool ERA_REGISTRY_CONCAT(ERA_REGISTRY_CONCAT(eraFunctionObject##D##_, Derived), \
                                                    __LINE__) =                                        \
        ::era::FunctionObject<D>::Registry::add(                                                       \
            word,                                                                                      \
            [](const std::string& n, const ::era::Dictionary& d, const ::era::FunctionObjectContext& c) \
                -> std::unique_ptr<::era::FunctionObject<D>> { return std::make_unique<Derived<D>>(n, d, c); }); \
    }
