// SPDX-License-Identifier: GPL-3.0-or-later
#include "time/Time.hpp"

#include "core/Error.hpp"
#include "core/EtcFiles.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace era {

namespace fs = std::filesystem;

namespace {

constexpr double onMultipleTolerance = 1e-9;  ///< of writeInterval: a time this close is on it
constexpr double mergeFraction = 1e-3;        ///< of dt: leftovers below this join the step
constexpr int maxTimePrecision = 15;

const std::vector<std::string> startFromWords{"firstTime", "startTime", "latestTime"};
const std::vector<std::string> stopAtWords{"endTime", "writeNow", "noWriteNow", "nextWrite"};
const std::vector<std::string> writeControlWords{"timeStep", "runTime", "adjustableRunTime", "cpuTime",
                                                 "clockTime"};
const std::vector<std::string> timeFormatWords{"general", "fixed", "scientific"};
const std::vector<std::string> writeFormatWords{"ascii", "binary"};

template <class E>
E fromWord(const std::string& word, const std::vector<std::string>& words) {
    const auto it = std::find(words.begin(), words.end(), word);
    return static_cast<E>(it - words.begin());  // getWord has checked membership
}

/// Times as "N(a b c)" in numerical order (joinChoices would sort them as words).
std::string listTimes(const std::vector<TimeDirectory>& times) {
    std::string out = std::to_string(times.size()) + "(";
    for (std::size_t i = 0; i < times.size(); ++i) out += (i ? " " : "") + times[i].name;
    return out + ")";
}

/// Warnings that must not stop the run even in strict mode (a half-saved controlDict).
void lenientWarning(const std::string& message, const SourceLocation& where) {
    if (!strict()) {
        warning(message, where);
        return;
    }
    setStrict(false);
    try {
        warning(message, where);
    } catch (...) {
        setStrict(true);
        throw;
    }
    setStrict(true);
}

/// The settings that a controlDict (re-)read may change, parsed completely before any is used.
struct RunSettings {
    StopAt stopAt = StopAt::endTime;
    double endTime = 0;
    double deltaT = 0;
    WriteControl writeControl = WriteControl::timeStep;
    double writeInterval = 1;
    int purgeWrite = 0;
    WriteFormat writeFormat = WriteFormat::ascii;
    int writePrecision = 6;
    double maxCo = 1;
    double maxDeltaT = great;
};

long long readIntegerInRange(const Dictionary& dict, const std::string& key, long long deflt, long long lo,
                             long long hi) {
    const long long v = dict.getOrDefault<long long>(key, deflt);
    if (v < lo || v > hi)
        throw Error(str() << key << " must be an integer in [" << lo << ", " << hi << "], not " << v,
                    dict.where(key));
    return v;
}

double readPositiveTime(const Dictionary& dict, const std::string& key, const double* deflt) {
    const double v = deflt ? dict.getScalarOrDefault(key, Dimensions::time(), *deflt)
                           : dict.getScalar(key, Dimensions::time());
    if (!(v > 0) || !std::isfinite(v))
        throw Error(str() << key << " must be a positive time, not " << v, dict.where(key));
    return v;
}

WriteControl readWriteControl(const Dictionary& dict) {
    // ESI's `adjustable` is an alias; the enumeration listed on error is OpenFOAM-dev's five.
    if (const Entry* e = dict.findEntry("writeControl"); e && !e->isDict() && e->tokens().size() == 1 &&
                                                          e->tokens()[0].kind == Token::Kind::Word &&
                                                          e->tokens()[0].text == "adjustable") {
        (void)dict.get<std::string>("writeControl");  // counts as read
        return WriteControl::adjustableRunTime;
    }
    return fromWord<WriteControl>(dict.getWordOrDefault("writeControl", writeControlWords, "timeStep"),
                                  writeControlWords);
}

RunSettings readRunSettings(const Dictionary& dict) {
    RunSettings s;
    s.stopAt = fromWord<StopAt>(dict.getWordOrDefault("stopAt", stopAtWords, "endTime"), stopAtWords);
    s.endTime = dict.getScalar("endTime", Dimensions::time());
    if (!std::isfinite(s.endTime))
        throw Error(str() << "endTime must be finite, not " << s.endTime, dict.where("endTime"));
    s.deltaT = readPositiveTime(dict, "deltaT", nullptr);
    s.writeControl = readWriteControl(dict);
    if (s.writeControl == WriteControl::timeStep) {
        const double n = dict.getScalarOrDefault("writeInterval", Dimensions::none(), 1);
        if (!(n >= 1) || n != std::floor(n) || n > 1e15)
            throw Error(str() << "writeInterval must be an integer number of steps >= 1 for writeControl "
                                 "timeStep, not "
                              << n,
                        dict.where("writeInterval"));
        s.writeInterval = n;
    } else {
        const double one = 1;
        s.writeInterval = readPositiveTime(dict, "writeInterval", &one);
    }
    s.purgeWrite = static_cast<int>(readIntegerInRange(dict, "purgeWrite", 0, 0, 1000000));
    s.writeFormat =
        fromWord<WriteFormat>(dict.getWordOrDefault("writeFormat", writeFormatWords, "ascii"), writeFormatWords);
    s.writePrecision = static_cast<int>(readIntegerInRange(dict, "writePrecision", 6, 1, 17));
    s.maxCo = dict.getScalarOrDefault("maxCo", Dimensions::none(), 1);
    if (!(s.maxCo > 0) || !std::isfinite(s.maxCo))
        throw Error(str() << "maxCo must be > 0, not " << s.maxCo, dict.where("maxCo"));
    const double noLimit = great;
    s.maxDeltaT = readPositiveTime(dict, "maxDeltaT", &noLimit);
    return s;
}

}  // namespace

std::string toWord(StartFrom v) { return startFromWords[static_cast<std::size_t>(v)]; }
std::string toWord(StopAt v) { return stopAtWords[static_cast<std::size_t>(v)]; }
std::string toWord(WriteControl v) { return writeControlWords[static_cast<std::size_t>(v)]; }
std::string toWord(TimeFormat v) { return timeFormatWords[static_cast<std::size_t>(v)]; }

std::string formatTimeName(double t, TimeFormat format, int precision) {
    std::ostringstream os;
    if (format == TimeFormat::fixed)
        os << std::fixed;
    else if (format == TimeFormat::scientific)
        os << std::scientific;
    os << std::setprecision(precision) << (t == 0 ? 0.0 : t);
    return os.str();
}

bool sameTime(double a, double b) {
    if (a == 0 || b == 0) return std::abs(a - b) <= 1e-12;
    return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

// ---- Construction -----------------------------------------------------------------------------

Time::Time(const CaseLayout& layout, const Dictionary& controlDict, DictionaryReadOptions rereadOptions)
    : layout_(layout),
      rereadOptions_(std::move(rereadOptions)),
      controlDictPath_(layout.system("controlDict")),
      clockStart_(std::chrono::steady_clock::now()),
      cpuStart_(std::clock()) {
    if (rereadOptions_.caseDir.empty()) rereadOptions_.caseDir = layout.root();
    if (rereadOptions_.etcDirs.empty()) rereadOptions_.etcDirs = etcSearchPath();
    std::error_code ec;
    controlDictStamp_ = fs::last_write_time(controlDictPath_, ec);
    readSettings(controlDict, true);
    selectStart(controlDict);
}

void Time::readSettings(const Dictionary& dict, bool initial) {
    // Parse and validate everything first: an Error leaves every current setting as it was.
    const RunSettings s = readRunSettings(dict);
    StartFrom startFrom = startFrom_;
    TimeFormat timeFormat = timeFormat_;
    int timePrecision = timePrecision_;
    bool adjust = adjustTimeStep_, modifiable = runTimeModifiable_, compression = writeCompression_;
    std::string application = application_;
    if (initial) {
        startFrom = fromWord<StartFrom>(dict.getWordOrDefault("startFrom", startFromWords, "latestTime"),
                                        startFromWords);
        timeFormat =
            fromWord<TimeFormat>(dict.getWordOrDefault("timeFormat", timeFormatWords, "general"), timeFormatWords);
        timePrecision = static_cast<int>(readIntegerInRange(dict, "timePrecision", 6, 1, 17));
        adjust = dict.getSwitchOrDefault("adjustTimeStep", false);
        modifiable = dict.getSwitchOrDefault("runTimeModifiable", false);
        compression = dict.getSwitchOrDefault("writeCompression", false);
        application = dict.getOrDefault<std::string>("application", std::string());
    }

    const bool writeGridChanged = !initial && (s.writeControl != writeControl_ || s.writeInterval != writeInterval_);
    stopAt_ = s.stopAt;
    endTime_ = s.endTime;
    controlDeltaT_ = s.deltaT;
    writeControl_ = s.writeControl;
    writeInterval_ = s.writeInterval;
    purgeWrite_ = s.purgeWrite;
    writeFormat_ = s.writeFormat;
    writePrecision_ = s.writePrecision;
    maxCo_ = s.maxCo;
    maxDeltaT_ = s.maxDeltaT;
    if (initial) {
        startFrom_ = startFrom;
        timeFormat_ = timeFormat;
        timePrecision_ = timePrecision;
        adjustTimeStep_ = adjust;
        runTimeModifiable_ = modifiable;
        writeCompression_ = compression;
        application_ = application;
    }
    if (writeGridChanged) resetWriteIndex();
}

void Time::selectStart(const Dictionary& dict) {
    const std::vector<TimeDirectory> times = layout_.times();
    // Read (and so validate and mark as used) startTime whatever startFrom says: most controlDicts
    // carry `startTime 0;` next to `startFrom latestTime;`.
    const double requested = startFrom_ == StartFrom::startTime
                                 ? dict.getScalar("startTime", Dimensions::time())
                                 : dict.getScalarOrDefault("startTime", Dimensions::time(), 0);
    if (times.empty())
        throw Error(str() << "no time directories in " << layout_.root().string() << ": run eraCaseSetup first");

    TimeDirectory start;
    switch (startFrom_) {
        case StartFrom::firstTime: start = times.front(); break;
        case StartFrom::latestTime: start = times.back(); break;
        case StartFrom::startTime: {
            const auto it = std::find_if(times.begin(), times.end(),
                                         [&](const TimeDirectory& t) { return sameTime(t.value, requested); });
            if (it == times.end())
                throw Error(str() << "startTime " << requested << " is not a time directory of "
                                  << layout_.root().string() << "; available times: " << listTimes(times),
                            dict.where("startTime"));
            start = *it;
            break;
        }
    }
    startTimeName_ = start.name;
    value_ = start.value;
    index_ = 0;
    deltaT_ = controlDeltaT_;
    deltaT0_ = controlDeltaT_;

    const fs::path startDir = layout_.timePath(start.name);
    std::error_code ec;
    if (fs::exists(startDir / "uniform" / "time", ec)) {
        const TimeState s = readTimeState(startDir);
        if (s.name != start.name && !sameTime(s.value, start.value))
            throw Error(str() << "the time state of " << start.name << " says value " << std::setprecision(17)
                              << s.value << " (name \"" << s.name << "\"): the directory was copied or renamed. "
                              << "Fix the value and name, or delete " << start.name
                              << "/uniform/time to start from " << start.name << " at index 0",
                        SourceLocation{(startDir / "uniform" / "time").string(), 0, 0, {}});
        value_ = s.value;
        index_ = s.index;
        deltaT_ = s.deltaT;
        deltaT0_ = s.deltaT0;
    }
    startTime_ = value_;
    startIndex_ = index_;
    lastStep_ = deltaT_;
    requestedDeltaT_ = deltaT_;
    lastWrittenName_ = startTimeName_;
    lastWrittenValue_ = value_;
    resetWriteIndex();  // the start time's own write interval counts as written
    writeTime_ = false;
    stopRequested_ = false;
}

// ---- State ------------------------------------------------------------------------------------

TimeState Time::state() const { return TimeState{value_, name(), index_, deltaT_, deltaT0_}; }

std::string Time::timeName(double t) const { return formatTimeName(t, timeFormat_, timePrecision_); }

double Time::nextWriteTime() const {
    if (writeControl_ != WriteControl::runTime && writeControl_ != WriteControl::adjustableRunTime) return great;
    return static_cast<double>(writeIndex_ + 1) * writeInterval_;
}

bool Time::endReached(double t) const {
    const double scale = std::max(std::abs(endTime_), controlDeltaT_);
    return t >= endTime_ - 1e-9 * scale;
}

bool Time::running() const {
    if (stopRequested_ || stopAt_ == StopAt::noWriteNow) return false;
    return !endReached(value_);
}

double Time::elapsedClockTime() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart_).count();
}

double Time::elapsedCpuTime() const {
    return static_cast<double>(std::clock() - cpuStart_) / static_cast<double>(CLOCKS_PER_SEC);
}

// ---- Stepping ---------------------------------------------------------------------------------

double Time::setDeltaT(double dt) {
    if (!(dt > 0) || !std::isfinite(dt))
        throw Error(str() << "time step must be positive and finite, not " << dt << " (at time " << name() << ")");
    requestedDeltaT_ = dt;
    double step = adjustTimeStep_ ? std::min(dt, maxDeltaT_) : controlDeltaT_;
    const bool split = adjustTimeStep_;
    landing_ = false;

    // Shorten (or split) the step towards `target`; true if this step lands on it.
    auto approach = [&](double target) {
        const double r = target - value_;
        if (!(r > 0)) return false;
        if (r <= step * (1 + mergeFraction)) {
            step = r;
            landing_ = true;
            landingTarget_ = target;
            return true;
        }
        if (split && r < 2 * step) step = 0.5 * r;
        return false;
    };

    bool landed = false;
    if (writeControl_ == WriteControl::adjustableRunTime) {
        // A write time just before the end is merged into the end, which is written anyway.
        const double w = nextWriteTime();
        if (w < endTime_ - mergeFraction * step) landed = approach(w);
    }
    // The end lies beyond a write time not landed on, so this only acts when it is the nearer.
    if (!landed) approach(endTime_);
    deltaT_ = step;
    deltaTSet_ = true;
    return deltaT_;
}

void Time::advance() {
    if (!deltaTSet_) setDeltaT(requestedDeltaT_);
    deltaTSet_ = false;
    deltaT0_ = lastStep_;
    lastStep_ = deltaT_;
    value_ = landing_ ? landingTarget_ : value_ + deltaT_;
    landing_ = false;
    ++index_;

    writeTime_ = isWriteStep();
    switch (stopAt_) {
        case StopAt::endTime: break;
        case StopAt::writeNow:
            writeTime_ = true;
            stopRequested_ = true;
            break;
        case StopAt::noWriteNow:
            writeTime_ = false;
            stopRequested_ = true;
            break;
        case StopAt::nextWrite:
            if (writeTime_) stopRequested_ = true;
            break;
    }
    // We always write the final state (OpenFOAM only if it is a regular write time).
    if (stopAt_ != StopAt::noWriteNow && endReached(value_)) writeTime_ = true;
    if (writeTime_) ensureDistinctName();
}

bool Time::isWriteStep() {
    switch (writeControl_) {
        case WriteControl::timeStep: return index_ % static_cast<long long>(writeInterval_) == 0;
        case WriteControl::runTime:
        case WriteControl::adjustableRunTime: {
            const auto k = static_cast<long long>(std::floor(value_ / writeInterval_ + onMultipleTolerance));
            if (k > writeIndex_) {
                writeIndex_ = k;
                return true;
            }
            return false;
        }
        case WriteControl::cpuTime:
        case WriteControl::clockTime: {
            const double elapsed =
                writeControl_ == WriteControl::cpuTime ? elapsedCpuTime() : elapsedClockTime();
            const auto k = static_cast<long long>(std::floor(elapsed / writeInterval_));
            if (k > writeIndex_) {
                writeIndex_ = k;
                return true;
            }
            return false;
        }
    }
    return false;
}

void Time::resetWriteIndex() {
    switch (writeControl_) {
        case WriteControl::timeStep: writeIndex_ = 0; break;
        case WriteControl::runTime:
        case WriteControl::adjustableRunTime:
            writeIndex_ = static_cast<long long>(std::floor(value_ / writeInterval_ + onMultipleTolerance));
            break;
        case WriteControl::cpuTime: writeIndex_ = static_cast<long long>(std::floor(elapsedCpuTime() / writeInterval_)); break;
        case WriteControl::clockTime:
            writeIndex_ = static_cast<long long>(std::floor(elapsedClockTime() / writeInterval_));
            break;
    }
}

void Time::ensureDistinctName() {
    if (value_ == lastWrittenValue_) return;  // a rewrite of the same time
    auto collides = [&] {
        const std::string n = name();
        return n == timeName(lastWrittenValue_) || n == lastWrittenName_;
    };
    if (!collides()) return;
    const int old = timePrecision_;
    while (timePrecision_ < maxTimePrecision && collides()) ++timePrecision_;
    if (timePrecision_ != old)
        warning(str() << "Increased the timePrecision from " << old << " to " << timePrecision_
                      << " to distinguish between timeNames at time " << name());
    if (collides())
        warning(str() << "the time " << std::setprecision(17) << value_ << " has the same name '" << name()
                      << "' as the previous write even with timePrecision " << timePrecision_
                      << "; the write replaces it");
}

std::vector<std::string> Time::written() {
    ensureDistinctName();
    const std::string n = name();
    lastWrittenName_ = n;
    lastWrittenValue_ = value_;
    if (writtenTimes_.empty() || writtenTimes_.back() != n) writtenTimes_.push_back(n);

    std::vector<std::string> purge;
    if (purgeWrite_ > 0) {
        while (writtenTimes_.size() > static_cast<std::size_t>(purgeWrite_)) {
            const std::string old = writtenTimes_.front();
            writtenTimes_.erase(writtenTimes_.begin());
            double v = 0;
            const bool isZero = CaseLayout::isTimeName(old, &v) && v == 0;
            if (old != startTimeName_ && !isZero && old != n) purge.push_back(old);
        }
    }
    return purge;
}

void Time::requestStop(StopAt how) { stopAt_ = how; }

bool Time::readIfModified() {
    if (!runTimeModifiable_) return false;
    std::error_code ec;
    const auto stamp = fs::last_write_time(controlDictPath_, ec);
    if (ec || stamp == controlDictStamp_) return false;  // absent for a moment while an editor saves
    controlDictStamp_ = stamp;
    try {
        const Dictionary dict = Dictionary::readFile(controlDictPath_, rereadOptions_);
        readSettings(dict, false);
    } catch (const Error& e) {
        // Warn once per edit (the stamp is taken) and keep running with the old settings.
        lenientWarning("cannot re-read " + layout_.relative(controlDictPath_) +
                           " (the previous settings stay): " + e.message(),
                       e.where());
        return false;
    } catch (const std::exception& e) {
        lenientWarning("cannot re-read " + layout_.relative(controlDictPath_) +
                           " (the previous settings stay): " + e.what(),
                       SourceLocation{controlDictPath_.string(), 0, 0, {}});
        return false;
    }
    return true;
}

}  // namespace era
