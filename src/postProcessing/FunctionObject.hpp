// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Function objects: run-time post-processing configured in `controlDict/functions`, run by
///   sphSolve during the run and by `sphPostProcess -func NAME` on stored times afterwards (the
///   same code both ways). Chosen by `type` through the `functionObject` registry.
///
///   Common entries: `type`, `writeControl` (timeStep | writeTime | runTime | adjustableRunTime;
///   default timeStep), `writeInterval` (default 1), `enabled` (default yes).
///   Output goes to `postProcessing/<name>/<startTime>/<file>`, where startTime is the name of the
///   time the run (or the post-processing pass) started from, as OpenFOAM does.
///
/// Usage
///   functions
///   {
///       gauges { type probes; fields (rho v); probeLocations ((0 0 0) (0.1 0 0)); }
///       plate  { type setAverage; set plate; fields (v); }
///   }

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "io/CaseLayout.hpp"
#include "particles/ParticleStore.hpp"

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
    std::string startTimeName;  ///< sub-directory of postProcessing/<name>/
    int writePrecision = 6;
    bool postProcess = false;   ///< true when run by sphPostProcess on stored times
};

template <int D>
class FunctionObject {
public:
    using Registry = era::Registry<FunctionObject<D>, const std::string&, const Dictionary&,
                                   const FunctionObjectContext&>;
    static const char* familyName() { return "functionObject"; }

    FunctionObject(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);
    virtual ~FunctionObject() = default;

    /// Build from a dictionary with a `type` entry.
    static std::unique_ptr<FunctionObject> New(const std::string& name, const Dictionary& dict,
                                               const FunctionObjectContext& context);

    const std::string& name() const { return name_; }

    /// Called once per step (and once per stored time in post-processing); acts only when its own
    /// write control says so (`isTime`).
    void step(const ParticleStore<D>& store, const SampleTime& time);
    /// At the end of the run / pass.
    virtual void end() {}

protected:
    /// Sample and write now.
    virtual void execute(const ParticleStore<D>& store, double time) = 0;

    /// postProcessing/<name>/<startTime>/ (created on first call).
    std::filesystem::path outputDirectory() const;
    const FunctionObjectContext& context() const { return context_; }

private:
    bool isTime(const SampleTime& time);

    std::string name_;
    FunctionObjectContext context_;
    std::string writeControl_;
    double writeInterval_ = 1;
    bool enabled_ = true;
    long long lastInterval_ = -1;
    long long stepsSeen_ = 0;
};

/// The `functions` sub-dictionary of a controlDict as a list of function objects.
template <int D>
class FunctionObjectList {
public:
    FunctionObjectList() = default;
    /// `functions` may be null (no function objects). `only` restricts to the named ones.
    FunctionObjectList(const Dictionary* functions, const FunctionObjectContext& context,
                       const std::vector<std::string>& only = {});
    void step(const ParticleStore<D>& store, const SampleTime& time);
    void end();
    std::size_t size() const { return objects_.size(); }

private:
    std::vector<std::unique_ptr<FunctionObject<D>>> objects_;
};

}  // namespace era
