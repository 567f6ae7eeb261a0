// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/FunctionObject.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace era {

namespace fs = std::filesystem;

template <int D>
FunctionObject<D>::FunctionObject(const std::string& name, const Dictionary& dict,
                                  const FunctionObjectContext& context)
    : FunctionObject(name, dict, context, "timeStep") {}

template <int D>
FunctionObject<D>::FunctionObject(const std::string& name, const Dictionary& dict,
                                  const FunctionObjectContext& context, const std::string& defaultWriteControl)
    : name_(name), context_(context), where_(dict.where()) {
    type_ = dict.getOrDefault<std::string>("type", std::string());
    enabled_ = dict.getSwitchOrDefault("enabled", true);

    const std::string control = dict.getWordOrDefault(
        "writeControl", {"timeStep", "writeTime", "outputTime", "runTime", "adjustableRunTime", "adjustable"},
        defaultWriteControl);
    if (control == "timeStep")
        writeControl_ = Control::timeStep;
    else if (control == "writeTime" || control == "outputTime")
        writeControl_ = Control::writeTime;
    else
        writeControl_ = Control::runTime;

    if (writeControl_ == Control::runTime) {
        writeInterval_ = dict.getScalarOrDefault("writeInterval", Dimensions::time(), 1.0);
        if (!(writeInterval_ > 0))
            throw Error(str() << "Function object '" << name_ << "': writeInterval " << writeInterval_
                              << " must be > 0 seconds for writeControl " << control,
                        dict.where("writeInterval"));
    } else {
        writeInterval_ = dict.getOrDefault<Real>("writeInterval", 1.0);
        if (!(writeInterval_ >= 1) || writeInterval_ != std::floor(writeInterval_) || writeInterval_ > 1e15)
            throw Error(str() << "Function object '" << name_ << "': writeInterval " << writeInterval_
                              << " must be a whole number >= 1 for writeControl " << control,
                        dict.where("writeInterval"));
        stepInterval_ = static_cast<long long>(writeInterval_);
    }
}

template <int D>
std::unique_ptr<FunctionObject<D>> FunctionObject<D>::New(const std::string& name, const Dictionary& dict,
                                                          const FunctionObjectContext& context) {
    const std::string type = dict.get<std::string>("type");
    return Registry::create(type, dict.where("type"), name, dict, context);
}

template <int D>
void FunctionObject<D>::step(const ParticleStore<D>& store, const SampleTime& time) {
    if (!enabled_) return;
    if (!prepared_) {
        prepare(store);
        prepared_ = true;
    }
    if (isTime(time)) execute(store, time.value);
}

template <int D>
bool FunctionObject<D>::isTime(const SampleTime& time) {
    if (context_.postProcess) return true;
    switch (writeControl_) {
        case Control::timeStep:
            // On the global step index, as OpenFOAM: the start (index 0) is sampled, and a
            // restarted run samples at the same steps as an uninterrupted one.
            return time.index % stepInterval_ == 0;
        case Control::writeTime:
            if (!time.outputTime) return false;
            ++stepsSeen_;
            return stepsSeen_ % stepInterval_ == 0;
        case Control::runTime: {
            // Index of the interval [k w, (k+1) w) holding t; the tolerance absorbs the rounding
            // of times summed from many steps (0.3/0.1 = 2.9999999999999996).
            const long long k = static_cast<long long>(std::floor(time.value / writeInterval_ + 1e-9));
            if (k > lastInterval_) {
                lastInterval_ = k;
                return true;
            }
            return false;
        }
    }
    return false;
}

template <int D>
void FunctionObject<D>::saveState(Dictionary& state) const {
    state.set("writeTimesSeen", stepsSeen_);
    if (lastInterval_ != std::numeric_limits<long long>::min()) state.set("lastInterval", lastInterval_);
    writeState(state);
}

template <int D>
void FunctionObject<D>::restoreState(const Dictionary& state) {
    stepsSeen_ = state.getOrDefault<long long>("writeTimesSeen", stepsSeen_);
    lastInterval_ = state.getOrDefault<long long>("lastInterval", lastInterval_);
    readState(state);
}

template <int D>
const CaseLayout& FunctionObject<D>::layout() const {
    if (!context_.layout)
        throw Error(str() << "Function object '" << name_ << "' has no case to write into (no CaseLayout in its context)",
                    where_);
    return *context_.layout;
}

template <int D>
std::vector<FieldType> FunctionObject<D>::sampledFieldTypes(const ParticleStore<D>& store,
                                                            const std::vector<std::string>& names,
                                                            const SourceLocation& where) const {
    std::vector<std::string> choices;
    for (const FieldInfo& f : store.fields())
        if (f.type == FieldType::Scalar || f.type == FieldType::Vector) choices.push_back(f.name);
    std::vector<FieldType> types;
    for (const std::string& field : names) {
        if (!store.has(field)) {
            std::string msg = type() + " '" + name() + "': unknown field '" + field + "'";
            const std::string near = closestMatch(field, choices);
            if (!near.empty()) msg += " (did you mean '" + near + "'?)";
            msg += "\nThe scalar and vector particle fields are " + joinChoices(choices);
            throw Error(msg, where);
        }
        const FieldType t = store.info(field).type;
        if (t != FieldType::Scalar && t != FieldType::Vector)
            throw Error(str() << type() << " '" << name() << "': field '" << field << "' is a " << fieldTypeName(t)
                              << " field; " << type() << " takes scalar and vector fields " << joinChoices(choices),
                        where);
        types.push_back(t);
    }
    return types;
}

template <int D>
fs::path FunctionObject<D>::outputDirectory() const {
    const std::string start = context_.startTimeName.empty() ? std::string("0") : context_.startTimeName;
    const fs::path dir = layout().postProcessing() / name_ / start;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
        throw Error(str() << "Function object '" << name_ << "': cannot create directory " << dir.string() << ": "
                          << ec.message(),
                    where_);
    return dir;
}

// ---- FunctionObjectList ---------------------------------------------------------------------

template <int D>
FunctionObjectList<D>::FunctionObjectList(const Dictionary* functions, const FunctionObjectContext& context,
                                          const std::vector<std::string>& only) {
    const std::vector<std::string> defined = functions ? functions->dictKeys() : std::vector<std::string>{};
    for (const std::string& n : only) {
        if (std::find(defined.begin(), defined.end(), n) != defined.end()) continue;
        std::string msg = "Unknown function object '" + n + "'";
        const std::string near = closestMatch(n, defined);
        if (!near.empty()) msg += " (did you mean '" + near + "'?)";
        if (functions)
            msg += "\nFunction objects defined in " + functions->path() + " are " + joinChoices(defined);
        else
            msg += "\nNo functions dictionary is defined, so there are no function objects to select";
        throw Error(msg, functions ? functions->where() : SourceLocation{});
    }
    if (!functions) return;

    auto selected = [&](const std::string& n) {
        return only.empty() || std::find(only.begin(), only.end(), n) != only.end();
    };
    for (const std::string& key : functions->keys()) {
        if (!functions->isDict(key)) {
            const Entry& e = functions->entry(key);  // marks it read
            if (key != "libs")
                warning(str() << "Entry '" << key << "' in " << functions->path()
                              << " is not a dictionary; ignored (a function object is name { type ...; })",
                        e.where());
            continue;
        }
        const Dictionary& dict = functions->subDict(key);
        if (!selected(key)) {
            dict.markAllUsed();
            continue;
        }
        if (!dict.getSwitchOrDefault("enabled", true)) {
            dict.markAllUsed();
            if (!only.empty())
                warning(str() << "Function object '" << key << "' is disabled (enabled off); not run",
                        dict.where("enabled"));
            continue;
        }
        objects_.push_back(FunctionObject<D>::New(key, dict, context));
    }
}

template <int D>
void FunctionObjectList<D>::step(const ParticleStore<D>& store, const SampleTime& time) {
    for (auto& object : objects_) object->step(store, time);
}

template <int D>
void FunctionObjectList<D>::end() {
    for (auto& object : objects_) object->end();
}

template <int D>
Dictionary FunctionObjectList<D>::state(const std::string& path) const {
    Dictionary state(path);
    for (const auto& object : objects_) object->saveState(state.addDict(object->name()));
    return state;
}

template <int D>
void FunctionObjectList<D>::restore(const Dictionary& state) {
    for (auto& object : objects_)
        if (const Dictionary* own = state.findDict(object->name())) object->restoreState(*own);
    state.markAllUsed();
}

template <int D>
void FunctionObjectList<D>::add(std::unique_ptr<FunctionObject<D>> object) {
    if (object) objects_.push_back(std::move(object));
}

template <int D>
bool FunctionObjectList<D>::hasType(const std::string& type) const {
    return std::any_of(objects_.begin(), objects_.end(), [&](const auto& o) { return o->type() == type; });
}

template <int D>
bool FunctionObjectList<D>::has(const std::string& name) const {
    return std::any_of(objects_.begin(), objects_.end(), [&](const auto& o) { return o->name() == name; });
}

template class FunctionObject<1>;
template class FunctionObject<2>;
template class FunctionObject<3>;
template class FunctionObjectList<1>;
template class FunctionObjectList<2>;
template class FunctionObjectList<3>;

}  // namespace era
