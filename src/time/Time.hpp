// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Run time and write control from `system/controlDict`, with OpenFOAM's keywords and meanings
///   (case-workflow.md section 2.2). Keywords, defaults (those of OpenFOAM-dev) and checks:
///
///     startFrom       firstTime | startTime | latestTime               default latestTime
///     startTime       time to start from with startFrom startTime; required then, and it must
///                     be a time directory of the case (matched within relative 1e-12)
///     stopAt          endTime | writeNow | noWriteNow | nextWrite        default endTime
///     endTime         required
///     deltaT          required, > 0: the step when adjustTimeStep is off, the first step else
///     writeControl    timeStep | runTime | adjustableRunTime | cpuTime | clockTime
///                     (`adjustable`, ESI's spelling, is accepted as adjustableRunTime)
///                                                                        default timeStep
///     writeInterval   steps for timeStep (an integer >= 1); otherwise > 0 seconds of simulated
///                     (runTime, adjustableRunTime), cpu (cpuTime) or wall (clockTime) time
///                                                                        default 1
///     purgeWrite      integer >= 0: keep only the N newest time directories written by this
///                     run (0 = keep all)                                 default 0
///     writeFormat     ascii | binary                                     default ascii
///     writePrecision  1..17 significant digits of ascii output           default 6
///     timeFormat      general | fixed | scientific (time directory names) default general
///     timePrecision   1..17 digits of time names (raised automatically)  default 6
///     adjustTimeStep  switch: the solver's stable step is used           default off
///     maxCo           > 0, Courant (CFL) limit of the solver's step      default 1
///     maxDeltaT       > 0, upper bound of the step when adjusting        default 1e300
///     runTimeModifiable switch: re-read the controlDict when it changes  default off
///     application     the solver's name, for the scripts' getApplication (read, not used)
///     writeCompression switch, read and exposed for the writers          default off
///
///   Every time (startTime, endTime, deltaT, writeInterval of the time-based controls,
///   maxDeltaT) is read with `getScalar(key, Dimensions::time())`, so a unit may be given:
///   `endTime 50 [us];`. Wrong words are errors in OpenFOAM's words, listing the choices:
///   `bogus is not in enumeration: 5(adjustableRunTime clockTime cpuTime runTime timeStep)`.
///   (OpenFOAM only warns for a bad writeFormat or timeFormat; we stop.) `functions` and the
///   solver's own keywords are read by others.
///
///   Start. firstTime = the earliest time directory, latestTime = the latest, startTime = the
///   directory equal to `startTime`. With no time directory at all the case has not been set up
///   ("no time directories in <case>: run eraCaseSetup first"). If the start directory holds
///   `uniform/time`, the full-precision value, index, deltaT and deltaT0 are restored from it; its
///   `name` must equal the directory name or its value the directory's value (a copied or renamed
///   directory is an Error rather than a silently inconsistent restart). Without it: index 0,
///   deltaT from the controlDict.
///
///   Write times.
///     timeStep           every writeInterval steps, counted by the global step index (as
///                        OpenFOAM), so a restarted run writes at the same steps;
///     runTime            the first step at or past each k*writeInterval;
///     adjustableRunTime  the same multiples, but the step is shortened to land on them exactly
///                        (the time is then set to the multiple itself, free of round-off);
///     cpuTime, clockTime every writeInterval seconds of process cpu / wall time.
///   A time within 1e-9*writeInterval of a multiple counts as on it. The grid of multiples is
///   absolute (k*writeInterval from time 0, whatever the start time): OpenFOAM counts from the
///   start time of the run instead, which makes a restarted run step differently from an
///   uninterrupted one; on the absolute grid a restart reproduces it bit for bit.
///
///   Step control (setDeltaT). dt -> min(dt, maxDeltaT) (with adjustTimeStep off: the controlDict
///   deltaT, whatever dt is). Then, for each target ahead -- the next write time
///   (adjustableRunTime) and endTime (always) -- with r the time left to it:
///     r <= 1.001*dt          one step of r lands on the target (a leftover under 1e-3*dt is merged
///                            into this step instead of becoming a tiny step of its own);
///     r <  2*dt              (adjustTimeStep on only) a step of r/2: the remainder is split into
///                            two equal steps rather than a full step and a sliver. OpenFOAM spreads
///                            it over all remaining steps; two is enough to bound every step from
///                            below by dt/2.
///   With adjustTimeStep off steps are only shortened, never split, and adjustableRunTime still
///   lands on its write times (OpenFOAM would then behave as runTime; we keep the names clean).
///   A write time within 1e-3*dt before endTime is merged into the end.
///
///   End and stop. Time never passes endTime. The step reaching endTime is always a write time:
///   OpenFOAM writes there only if it is a regular write time; we always write the final state.
///   stopAt writeNow: the next step is a write time and the run stops after it; noWriteNow: the
///   run stops without writing (running() is false at once; a step already being taken is not
///   written); nextWrite: the run stops after the next regular write time.
///
///   Time names follow timeFormat/timePrecision as C++ streams print them (`0`, `0.005`, `1e-07`;
///   fixed `0.005000`; scientific `5.000000e-03`), as OpenFOAM's do. When a write time would get
///   the same name as the previous write (its time printed with the current precision), the
///   precision is raised one digit at a time until the names differ (at most 15) and a warning
///   says so: "Increased the timePrecision from 6 to 8 to distinguish between timeNames at time
///   1.0000001". advance() does this as soon as it decides a step is a write time, so name() is
///   already distinct when the caller writes.
///
///   runTimeModifiable: readIfModified() compares the modification time of system/controlDict
///   with the one last seen and re-reads stopAt, endTime, deltaT, writeControl, writeInterval,
///   purgeWrite, writeFormat, writePrecision, maxCo and maxDeltaT. An edit that does not parse or
///   does not validate is a warning (even in strict mode) and every old setting stays: a run must
///   not die from a half-saved file. A new writeInterval or writeControl continues from the
///   current time (the next write is the next multiple after it).
///
///   Each written time directory holds `uniform/time` (value with 17 significant digits, name
///   quoted, index, deltaT, deltaT0: OpenFOAM's keys), read back on restart.
///
/// Usage
///   Time runTime(layout, controlDict);
///   while (runTime.running()) {
///       runTime.readIfModified();       // picks up `stopAt writeNow;` edited into the file
///       runTime.setDeltaT(stableDt);    // applies maxDeltaT, hits write times exactly if adjustable
///       runTime.advance();              // (calls setDeltaT(last requested dt) if not called)
///       ... step ...
///       if (runTime.writeTime()) { write runTime.name(); runTime.written() -> directories to purge }
///   }
///
/// References
///   OpenFOAM-dev src/OpenFOAM/db/Time/{Time.C,TimeIO.C} (keywords, defaults, precision increase,
///   adjustDeltaT); OpenFOAM's timeSelector (the -time syntax of selectTimes).

#include "core/Dictionary.hpp"
#include "io/CaseLayout.hpp"
#include "io/ParticleFieldIO.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

namespace era {

enum class StartFrom { firstTime, startTime, latestTime };
enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
enum class WriteControl { timeStep, runTime, adjustableRunTime, cpuTime, clockTime };
enum class TimeFormat { general, fixed, scientific };

/// Keyword of each enumerator, as written in a controlDict.
std::string toWord(StartFrom v);
std::string toWord(StopAt v);
std::string toWord(WriteControl v);
std::string toWord(TimeFormat v);

/// Contents of `<time>/uniform/time`.
struct TimeState {
    double value = 0;
    std::string name;
    long long index = 0;
    double deltaT = 0;
    double deltaT0 = 0;
};

/// Read `<timeDir>/uniform/time`: value, index and deltaT required; name defaults to the
/// directory name, deltaT0 to deltaT. Error if absent or bad.
TimeState readTimeState(const std::filesystem::path& timeDir);
/// Write `<timeDir>/uniform/time` (creating `uniform/`), atomically. The header location is
/// "<state.name>/uniform", so `timeDir` may be a temporary directory (AtomicDirectory).
void writeTimeState(const std::filesystem::path& timeDir, const TimeState& state);

/// A time printed as a C++ stream does with the given float format and precision (-0 prints 0).
std::string formatTimeName(double t, TimeFormat format, int precision);

/// True if `a` and `b` are the same time: within relative 1e-12, or 1e-12 absolute if one is 0.
bool sameTime(double a, double b);

class Time {
public:
    /// Reads the controlDict entries (all of them validated now, with the valid choices listed on
    /// error) and sets the start time from startFrom / the case's time directories; if the start
    /// directory holds `uniform/time`, value, index and deltaT are restored from it.
    /// `rereadOptions` are used by readIfModified (caseDir defaults to the case root, etcDirs to
    /// etcSearchPath()).
    Time(const CaseLayout& layout, const Dictionary& controlDict, DictionaryReadOptions rereadOptions = {});

    // ---- Settings ----
    StartFrom startFrom() const { return startFrom_; }
    StopAt stopAt() const { return stopAt_; }
    WriteControl writeControl() const { return writeControl_; }
    TimeFormat timeFormat() const { return timeFormat_; }
    int timePrecision() const { return timePrecision_; }  ///< current (maybe raised) precision
    double startTime() const { return startTime_; }  ///< the time this run started from
    double endTime() const { return endTime_; }
    double controlDeltaT() const { return controlDeltaT_; }  ///< deltaT of the controlDict
    double writeInterval() const { return writeInterval_; }
    int purgeWrite() const { return purgeWrite_; }
    WriteFormat writeFormat() const { return writeFormat_; }
    int writePrecision() const { return writePrecision_; }
    bool adjustTimeStep() const { return adjustTimeStep_; }
    double maxCo() const { return maxCo_; }
    double maxDeltaT() const { return maxDeltaT_; }
    bool runTimeModifiable() const { return runTimeModifiable_; }
    bool writeCompression() const { return writeCompression_; }
    const std::string& application() const { return application_; }  ///< empty if not given
    const std::string& startTimeName() const { return startTimeName_; }  ///< directory started from
    const std::filesystem::path& controlDictPath() const { return controlDictPath_; }

    // ---- State ----
    double value() const { return value_; }
    double deltaT() const { return deltaT_; }
    double deltaT0() const { return deltaT0_; }
    long long index() const { return index_; }
    long long startIndex() const { return startIndex_; }  ///< index at the start of this run
    std::string name() const { return timeName(value_); }
    TimeState state() const;

    /// Name of a time value with the current format and precision.
    std::string timeName(double t) const;

    /// The next write time of runTime / adjustableRunTime (startTime + (k+1)*writeInterval);
    /// `great` for the other controls.
    double nextWriteTime() const;

    /// True while the run should go on (time below endTime, no stop requested and done).
    bool running() const;

    /// Set the next step: min(dt, maxDeltaT), then (adjustableRunTime) shortened so the step
    /// lands on the next write time, and never past endTime. With adjustTimeStep off the
    /// controlDict deltaT is used whatever `dt` is. Returns the step taken. Error unless dt is
    /// finite and > 0.
    double setDeltaT(double dt);

    /// value += deltaT, index += 1; decides whether this is a write time (and, if so, raises
    /// the time precision when the name would repeat the previous write's).
    void advance();
    bool writeTime() const { return writeTime_; }

    /// Record a completed write of the current time. Returns the time directory names to delete
    /// for purgeWrite (oldest first); the caller deletes them. The start directory of this run
    /// and a directory of time 0 are never returned. Raises the time precision (with a warning)
    /// if the name collides with the previous write's (only possible for writes made outside
    /// write times: advance() has already done it for those).
    std::vector<std::string> written();

    /// stopAt as if set in the controlDict now (signals use writeNow).
    void requestStop(StopAt how);

    /// With runTimeModifiable on, re-read the controlDict if it changed on disk: stopAt, endTime,
    /// deltaT, writeControl, writeInterval, purgeWrite, writeFormat, writePrecision, maxCo,
    /// maxDeltaT take effect. Returns true if it was re-read (false also when the edit was
    /// rejected with a warning).
    bool readIfModified();

    /// Wall-clock seconds since construction, and cpu seconds of this process since then.
    double elapsedClockTime() const;
    double elapsedCpuTime() const;

private:
    void readSettings(const Dictionary& dict, bool initial);
    void selectStart(const Dictionary& dict);
    bool isWriteStep();            ///< regular write decision; advances writeIndex_
    void resetWriteIndex();        ///< writeIndex_ for the current time (after a settings change)
    void ensureDistinctName();
    bool endReached(double t) const;

    const CaseLayout& layout_;
    DictionaryReadOptions rereadOptions_;
    std::filesystem::path controlDictPath_;
    std::filesystem::file_time_type controlDictStamp_{};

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
    bool writeCompression_ = false;
    std::string application_;
    std::string startTimeName_;

    double value_ = 0;
    double deltaT_ = 0;
    double deltaT0_ = 0;
    double lastStep_ = 0;          ///< the step that arrived at value_ (deltaT0 after the next)
    double requestedDeltaT_ = 0;   ///< last dt asked for (used if advance() comes without setDeltaT)
    bool deltaTSet_ = false;       ///< setDeltaT called since the last advance
    bool landing_ = false;         ///< this step lands exactly on landingTarget_
    double landingTarget_ = 0;
    long long index_ = 0;
    long long startIndex_ = 0;
    bool writeTime_ = false;
    bool stopRequested_ = false;   ///< the run stops after the current step
    long long writeIndex_ = 0;  ///< number of the last write interval passed (runTime, cpu, clock)
    std::vector<std::string> writtenTimes_;
    std::string lastWrittenName_;
    double lastWrittenValue_ = 0;
    std::chrono::steady_clock::time_point clockStart_;
    std::clock_t cpuStart_ = 0;
};

/// Time selection of the post-processing utilities, OpenFOAM's `-time RANGES`: items separated
/// by commas or white space, each a value (`0.1`), a closed range (`0.2:0.4`), open ranges
/// (`:0.3`, `0.5:`) or `none` (selects nothing). Values match times within relative 1e-12
/// (1e-12 absolute at 0); a value matching no time is a warning. `latestTime` adds the latest
/// time; `noZero` drops time 0. With no ranges (empty string) and no latestTime every time is
/// taken. A malformed item (`a:b:c`, `:`, `x`, `0.5:0.1`) is an Error showing it. The result
/// keeps the order of `times`.
std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& times, const std::string& ranges,
                                       bool latestTime, bool noZero);

}  // namespace era
