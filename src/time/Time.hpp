// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Run time and write control from `system/controlDict`, with OpenFOAM's keywords and meanings
///   (case-workflow.md section 2.2):
///     startFrom (firstTime | startTime | latestTime), startTime, stopAt (endTime | writeNow |
///     noWriteNow | nextWrite), endTime, deltaT, writeControl (timeStep | runTime |
///     adjustableRunTime | cpuTime | clockTime; `adjustable` accepted as adjustableRunTime),
///     writeInterval, purgeWrite, writeFormat (ascii | binary), writePrecision, timeFormat
///     (general | fixed | scientific), timePrecision, adjustTimeStep, maxCo, maxDeltaT,
///     runTimeModifiable, functions.
///
///   Time names follow timeFormat/timePrecision; when two write times would print the same name
///   the precision is raised and a warning says so, as OpenFOAM does. Each written time directory
///   holds `uniform/time` (value, name, index, deltaT, deltaT0), read back on restart.
///
/// Usage
///   Time runTime(layout, controlDict);
///   while (runTime.running()) {
///       runTime.setDeltaT(stableDt);   // applies maxDeltaT, hits write times exactly if adjustable
///       runTime.advance();
///       ... step ...
///       if (runTime.writeTime()) { write; runTime.written(name) -> directories to purge }
///   }

#include "core/Dictionary.hpp"
#include "io/CaseLayout.hpp"
#include "io/ParticleFieldIO.hpp"

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace era {

enum class StartFrom { firstTime, startTime, latestTime };
enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
enum class WriteControl { timeStep, runTime, adjustableRunTime, cpuTime, clockTime };
enum class TimeFormat { general, fixed, scientific };

/// Contents of `<time>/uniform/time`.
struct TimeState {
    double value = 0;
    std::string name;
    long long index = 0;
    double deltaT = 0;
    double deltaT0 = 0;
};

TimeState readTimeState(const std::filesystem::path& timeDir);  ///< Error if absent or bad
void writeTimeState(const std::filesystem::path& timeDir, const TimeState& state);

class Time {
public:
    /// Reads the controlDict entries (all of them validated now, with the valid choices listed on
    /// error) and sets the start time from startFrom / the case's time directories; if the start
    /// directory holds `uniform/time`, index and deltaT are restored from it.
    Time(const CaseLayout& layout, const Dictionary& controlDict);

    // ---- Settings ----
    StartFrom startFrom() const { return startFrom_; }
    StopAt stopAt() const { return stopAt_; }
    WriteControl writeControl() const { return writeControl_; }
    double startTime() const { return startTime_; }
    double endTime() const { return endTime_; }
    double writeInterval() const { return writeInterval_; }
    int purgeWrite() const { return purgeWrite_; }
    WriteFormat writeFormat() const { return writeFormat_; }
    int writePrecision() const { return writePrecision_; }
    bool adjustTimeStep() const { return adjustTimeStep_; }
    double maxCo() const { return maxCo_; }
    double maxDeltaT() const { return maxDeltaT_; }
    bool runTimeModifiable() const { return runTimeModifiable_; }
    const std::string& startTimeName() const { return startTimeName_; }  ///< directory started from

    // ---- State ----
    double value() const { return value_; }
    double deltaT() const { return deltaT_; }
    double deltaT0() const { return deltaT0_; }
    long long index() const { return index_; }
    std::string name() const { return timeName(value_); }
    TimeState state() const;

    /// Name of a time value with the current format and precision.
    std::string timeName(double t) const;

    /// True while the run should go on (time below endTime, no stop requested and done).
    bool running() const;

    /// Set the next step: min(dt, maxDeltaT), then (adjustableRunTime) shortened so the step
    /// lands on the next write time, and never past endTime. With adjustTimeStep off the
    /// controlDict deltaT is used whatever `dt` is. Returns the step taken.
    double setDeltaT(double dt);

    /// value += deltaT, index += 1; decides whether this is a write time.
    void advance();
    bool writeTime() const { return writeTime_; }

    /// Record a completed write of the current time. Returns the time directory names to delete
    /// for purgeWrite (oldest first); the caller deletes them. Raises the time precision (with a
    /// warning) if the name collides with the previous write's.
    std::vector<std::string> written();

    /// stopAt as if set in the controlDict now (signals use writeNow).
    void requestStop(StopAt how);

    /// With runTimeModifiable on, re-read the controlDict if it changed on disk: stopAt, endTime,
    /// deltaT, writeControl, writeInterval, purgeWrite, writeFormat, maxCo, maxDeltaT take effect.
    /// Returns true if it was re-read.
    bool readIfModified();

    /// Wall-clock seconds since construction, and cpu seconds of this process.
    double elapsedClockTime() const;
    double elapsedCpuTime() const;

private:
    void readSettings(const Dictionary& dict, bool initial);
    bool isWriteStep() const;

    const CaseLayout& layout_;
    std::filesystem::path controlDictPath_;
    std::filesystem::file_time_type controlDictStamp_;

    StartFrom startFrom_ = StartFrom::latestTime;
    StopAt stopAt_ = StopAt::endTime;
    WriteControl writeControl_ = WriteControl::timeStep;
    TimeFormat timeFormat_ = TimeFormat::general;
    int timePrecision_ = 6;
    double startTime_ = 0;
    double endTime_ = 0;
    double controlDeltaT_ = 0;
    double writeInterval_ = 1;
    int purgeWrite_ = 0;
    WriteFormat writeFormat_ = WriteFormat::ascii;
    int writePrecision_ = 6;
    bool adjustTimeStep_ = false;
    double maxCo_ = 1;
    double maxDeltaT_ = great;
    bool runTimeModifiable_ = false;
    std::string startTimeName_;

    double value_ = 0;
    double deltaT_ = 0;
    double deltaT0_ = 0;
    long long index_ = 0;
    long long startIndex_ = 0;
    bool writeTime_ = false;
    bool stopRequested_ = false;
    long long writeIndex_ = 0;  ///< number of the last write interval passed (runTime controls)
    std::vector<std::string> writtenTimes_;
    std::string lastWrittenName_;
    std::chrono::steady_clock::time_point clockStart_;
};

/// Time selection of the post-processing utilities: `-time RANGES` (`0.2:0.4`, `0.1,0.5`,
/// `:10,20 40:70 1000:`, `none`), `-latestTime`, `-noZero`. Without options every time is taken.
std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& times, const std::string& ranges,
                                       bool latestTime, bool noZero);

}  // namespace era
