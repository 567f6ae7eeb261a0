// SPDX-License-Identifier: GPL-3.0-or-later
// Step and write control: adjustableRunTime, runTime, timeStep, cpu/clock time, endTime, stopAt,
// maxDeltaT, purgeWrite.
#include "TimeTestCase.hpp"

#include <cmath>
#include <thread>

using namespace era;
using era::testing::TestCase;

namespace {

struct Record {
    std::vector<double> steps;        ///< every step taken
    std::vector<double> requested;    ///< dt asked for at that step
    std::vector<double> writeValues;  ///< time of every write
    std::vector<std::string> writeNames;
    double maxValue = 0;
};

/// Run to the end asking for `dt(step number)` at every step, recording steps and writes.
template <class Dt>
Record run(Time& t, Dt&& dt, int maxSteps = 100000) {
    Record r;
    int n = 0;
    while (t.running() && n++ < maxSteps) {
        const double ask = dt(n);
        const double taken = t.setDeltaT(ask);
        const double before = t.value();
        t.advance();
        EXPECT_DOUBLE_EQ(t.deltaT(), taken);
        EXPECT_NEAR(t.value() - before, taken, 1e-15 * std::max(1.0, std::abs(t.value())));
        r.steps.push_back(taken);
        r.requested.push_back(ask);
        r.maxValue = std::max(r.maxValue, t.value());
        if (t.writeTime()) {
            r.writeValues.push_back(t.value());
            r.writeNames.push_back(t.name());
            t.written();
        }
    }
    EXPECT_LT(n, maxSteps) << "run did not end";
    return r;
}

}  // namespace

TEST(TimeControl, AdjustableRunTimeLandsExactlyOnWriteTimes) {
    // dt = 0.003 does not divide the interval 0.01: per interval 0.003, 0.003, then the remaining
    // 0.004 < 2 dt is split into two steps of 0.002 -- four steps, none under dt/2.
    TestCase c("endTime 0.1; deltaT 0.003; adjustTimeStep yes; writeControl adjustableRunTime; writeInterval 0.01;");
    auto t = c.time();
    const Record r = run(*t, [](int) { return 0.003; });
    EXPECT_EQ(r.steps.size(), 40u);
    ASSERT_EQ(r.writeValues.size(), 10u);
    for (std::size_t k = 0; k < 10; ++k) {
        EXPECT_DOUBLE_EQ(r.writeValues[k], static_cast<double>(k + 1) * 0.01) << k;  // no drift
        EXPECT_EQ(r.writeNames[k], formatTimeName(static_cast<double>(k + 1) * 0.01, TimeFormat::general, 6));
    }
    EXPECT_EQ(r.writeNames.front(), "0.01");
    EXPECT_EQ(r.writeNames.back(), "0.1");
    for (std::size_t i = 0; i < r.steps.size(); ++i) {
        EXPECT_GE(r.steps[i], 0.5 * r.requested[i]) << i;
        EXPECT_LE(r.steps[i], r.requested[i] * (1 + 1e-3)) << i;
    }
    EXPECT_LE(r.maxValue, 0.1);
}

TEST(TimeControl, AdjustableRunTimeWithVaryingStepHasNoSlivers) {
    TestCase c("endTime 0.05; deltaT 1e-4; adjustTimeStep yes; writeControl adjustableRunTime; writeInterval 0.0037;");
    auto t = c.time();
    // A step that varies as a CFL step does, between 0.7e-4 and 1.3e-4.
    const Record r = run(*t, [](int n) { return 1e-4 * (1 + 0.3 * std::sin(0.37 * n)); });
    const int expectedWrites = static_cast<int>(std::floor(0.05 / 0.0037)) + 1;  // multiples + the end
    ASSERT_EQ(static_cast<int>(r.writeValues.size()), expectedWrites);
    for (int k = 0; k + 1 < expectedWrites; ++k)
        EXPECT_EQ(r.writeValues[k], static_cast<double>(k + 1) * 0.0037) << k;
    EXPECT_EQ(r.writeValues.back(), 0.05);
    // A step is at least half the smaller of this and the previous request (the remainder of a
    // split is half a previous step; the step may have grown since).
    for (std::size_t i = 0; i < r.steps.size(); ++i)
        EXPECT_GE(r.steps[i], 0.5 * std::min(r.requested[i], r.requested[i ? i - 1 : 0])) << i;
}

TEST(TimeControl, LeftoverUnderAThousandthOfTheStepIsMerged) {
    // Five steps of dt fall 1e-7 dt short of the interval: the fifth step takes the leftover
    // instead of leaving a step of 1e-7 dt.
    const double dt = 0.01 / (5 * (1 + 1e-7));
    TestCase c("endTime 0.03; deltaT 0.002; adjustTimeStep yes; writeControl adjustableRunTime; writeInterval 0.01;");
    auto t = c.time();
    const Record r = run(*t, [&](int) { return dt; });
    EXPECT_EQ(r.steps.size(), 15u);
    EXPECT_EQ(r.writeValues, (std::vector<double>{0.01, 0.02, 0.03}));
    for (double s : r.steps) EXPECT_GT(s, 0.999 * dt);
}

TEST(TimeControl, AdjustableRunTimeWithFixedStepOnlyShortens) {
    // adjustTimeStep off: the controlDict deltaT whatever is asked, shortened only to land.
    TestCase c("endTime 0.02; deltaT 0.003; writeControl adjustableRunTime; writeInterval 0.01;");
    auto t = c.time();
    const Record r = run(*t, [](int) { return 1.0; });
    const std::vector<double> expected{0.003, 0.003, 0.003, 0.001, 0.003, 0.003, 0.003, 0.001};
    ASSERT_EQ(r.steps.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(r.steps[i], expected[i], 1e-15) << i;
    EXPECT_EQ(r.writeValues, (std::vector<double>{0.01, 0.02}));
}

TEST(TimeControl, RunTimeWritesTheFirstStepAtOrPastEachMultiple) {
    TestCase c("endTime 0.05; deltaT 0.003; writeControl runTime; writeInterval 0.01;");
    auto t = c.time();
    const Record r = run(*t, [](int) { return 0.003; });
    EXPECT_EQ(r.writeNames, (std::vector<std::string>{"0.012", "0.021", "0.03", "0.042", "0.05"}));
    EXPECT_EQ(r.steps.size(), 17u);  // 16 full steps to 0.048, then 0.002 to the end
    EXPECT_NEAR(r.steps.back(), 0.002, 1e-15);
    EXPECT_EQ(r.writeValues.back(), 0.05);
}

TEST(TimeControl, TimeStepWritesEveryNSteps) {
    TestCase c("endTime 1; deltaT 0.1; writeControl timeStep; writeInterval 3;");
    auto t = c.time();
    std::vector<long long> writeIndices;
    std::vector<std::string> names;
    while (t->running()) {
        t->advance();
        if (t->writeTime()) {
            writeIndices.push_back(t->index());
            names.push_back(t->name());
        }
    }
    EXPECT_EQ(writeIndices, (std::vector<long long>{3, 6, 9, 10}));  // 10: the end is always written
    EXPECT_EQ(names, (std::vector<std::string>{"0.3", "0.6", "0.9", "1"}));
    EXPECT_EQ(t->value(), 1.0);
}

TEST(TimeControl, TimeStepCountsTheGlobalIndexAfterRestart) {
    TestCase c("endTime 1; deltaT 0.1; writeControl timeStep; writeInterval 3;", {"0", "0.4"});
    writeTimeState(c.root() / "0.4", TimeState{0.4, "0.4", 4, 0.1, 0.1});
    auto t = c.time();
    EXPECT_EQ(t->index(), 4);
    std::vector<long long> writeIndices;
    while (t->running()) {
        t->advance();
        if (t->writeTime()) writeIndices.push_back(t->index());
    }
    EXPECT_EQ(writeIndices, (std::vector<long long>{6, 9, 10}));
}

TEST(TimeControl, EndTimeIsNeverPassedAndAlwaysWritten) {
    for (const std::string adjust : {"no", "yes"}) {
        TestCase c("endTime 1; deltaT 0.3; writeControl timeStep; writeInterval 1000; adjustTimeStep " + adjust + ";");
        auto t = c.time();
        const Record r = run(*t, [](int) { return 0.3; });
        EXPECT_EQ(r.maxValue, 1.0) << adjust;
        ASSERT_EQ(r.writeValues.size(), 1u) << adjust;
        EXPECT_EQ(r.writeValues[0], 1.0);
        EXPECT_FALSE(t->running());
        if (adjust == "no") {
            EXPECT_EQ(r.steps.size(), 4u);  // 0.3 0.3 0.3 0.1: only the last step shortened
            EXPECT_NEAR(r.steps.back(), 0.1, 1e-15);
        } else {
            EXPECT_EQ(r.steps.size(), 4u);  // 0.3 0.3 then the remaining 0.4 as 0.2 + 0.2
            EXPECT_NEAR(r.steps[2], 0.2, 1e-15);
            EXPECT_NEAR(r.steps[3], 0.2, 1e-15);
        }
    }
}

TEST(TimeControl, AdvanceWithoutSetDeltaTStillStopsAtTheEnd) {
    TestCase c("endTime 0.25; deltaT 0.1;");
    auto t = c.time();
    int steps = 0;
    while (t->running() && steps < 10) {
        t->advance();
        ++steps;
    }
    EXPECT_EQ(steps, 3);
    EXPECT_EQ(t->value(), 0.25);
}

TEST(TimeControl, MaxDeltaTCapsAndFixedStepIgnoresTheRequest) {
    {
        TestCase c("endTime 1; deltaT 1e-3; adjustTimeStep yes; maxDeltaT 2e-3;");
        auto t = c.time();
        EXPECT_DOUBLE_EQ(t->setDeltaT(0.5), 2e-3);
        EXPECT_DOUBLE_EQ(t->setDeltaT(1e-4), 1e-4);
    }
    {
        TestCase c("endTime 1; deltaT 1e-3; adjustTimeStep no; maxDeltaT 2e-4;");
        auto t = c.time();
        EXPECT_DOUBLE_EQ(t->setDeltaT(0.5), 1e-3);
        EXPECT_DOUBLE_EQ(t->setDeltaT(1e-5), 1e-3);
    }
    TestCase c("endTime 1; deltaT 1e-3;");
    auto t = c.time();
    EXPECT_THROW(t->setDeltaT(0), Error);
    EXPECT_THROW(t->setDeltaT(std::nan("")), Error);
}

TEST(TimeControl, DeltaT0IsThePreviousStep) {
    TestCase c("endTime 1; deltaT 0.1; adjustTimeStep yes;");
    auto t = c.time();
    t->setDeltaT(0.01);
    t->advance();
    EXPECT_DOUBLE_EQ(t->deltaT0(), 0.1);  // the step that led to the start (controlDict deltaT)
    t->setDeltaT(0.02);
    t->advance();
    EXPECT_DOUBLE_EQ(t->deltaT(), 0.02);
    EXPECT_DOUBLE_EQ(t->deltaT0(), 0.01);
    const TimeState s = t->state();
    EXPECT_DOUBLE_EQ(s.value, 0.03);
    EXPECT_EQ(s.index, 2);
    EXPECT_EQ(s.name, "0.03");
    EXPECT_DOUBLE_EQ(s.deltaT0, 0.01);
}

TEST(TimeControl, StopAtWriteNowWritesOnceAndStops) {
    TestCase c("endTime 1; deltaT 0.1; stopAt writeNow; writeControl timeStep; writeInterval 100;");
    auto t = c.time();
    ASSERT_TRUE(t->running());
    t->advance();
    EXPECT_TRUE(t->writeTime());
    EXPECT_FALSE(t->running());
    EXPECT_NEAR(t->value(), 0.1, 1e-15);
}

TEST(TimeControl, StopAtNoWriteNowStopsWithoutWriting) {
    {
        TestCase c("endTime 1; deltaT 0.1; stopAt noWriteNow;");
        EXPECT_FALSE(c.time()->running());
    }
    TestCase c("endTime 1; deltaT 0.1; writeControl timeStep; writeInterval 1;");
    auto t = c.time();
    t->advance();
    EXPECT_TRUE(t->writeTime());
    t->requestStop(StopAt::noWriteNow);  // arrives while the next step is being taken
    EXPECT_FALSE(t->running());
    t->advance();
    EXPECT_FALSE(t->writeTime());
    EXPECT_FALSE(t->running());
}

TEST(TimeControl, StopAtNextWriteStopsAfterTheNextRegularWrite) {
    TestCase c("endTime 1; deltaT 0.1; stopAt nextWrite; writeControl timeStep; writeInterval 4;");
    auto t = c.time();
    int steps = 0, writes = 0;
    while (t->running()) {
        t->advance();
        ++steps;
        writes += t->writeTime();
    }
    EXPECT_EQ(steps, 4);
    EXPECT_EQ(writes, 1);
    EXPECT_EQ(t->index(), 4);
}

TEST(TimeControl, RequestStopWriteNowMidRun) {
    TestCase c("endTime 1; deltaT 0.1; writeControl timeStep; writeInterval 100;");
    auto t = c.time();
    t->advance();
    t->advance();
    EXPECT_FALSE(t->writeTime());
    t->requestStop(StopAt::writeNow);
    EXPECT_TRUE(t->running());
    t->advance();
    EXPECT_TRUE(t->writeTime());
    EXPECT_FALSE(t->running());
    EXPECT_EQ(t->index(), 3);
}

TEST(TimeControl, PurgeWriteKeepsTheNewestOfThisRun) {
    TestCase c("endTime 0.5; deltaT 0.1; writeControl timeStep; writeInterval 1; purgeWrite 2;");
    auto t = c.time();
    std::vector<std::vector<std::string>> purged;
    while (t->running()) {
        t->advance();
        ASSERT_TRUE(t->writeTime());
        purged.push_back(t->written());
    }
    const std::vector<std::vector<std::string>> expected{{}, {}, {"0.1"}, {"0.2"}, {"0.3"}};
    EXPECT_EQ(purged, expected);  // 0 (the start and time zero) is never purged
}

TEST(TimeControl, PurgeWriteNeverRemovesTheStartDirectory) {
    TestCase c("endTime 0.8; deltaT 0.1; writeControl timeStep; writeInterval 1; purgeWrite 1;", {"0", "0.5"});
    auto t = c.time();
    ASSERT_EQ(t->startTimeName(), "0.5");
    EXPECT_TRUE(t->written().empty());  // a rewrite of the start time: tracked but never purged
    t->advance();
    EXPECT_TRUE(t->written().empty());
    t->advance();
    EXPECT_EQ(t->written(), (std::vector<std::string>{"0.6"}));
    t->advance();
    EXPECT_EQ(t->written(), (std::vector<std::string>{"0.7"}));
}

TEST(TimeControl, ClockTimeWritesByWallClock) {
    TestCase c("endTime 1; deltaT 0.1; writeControl clockTime; writeInterval 0.05;");
    auto t = c.time();
    t->advance();
    EXPECT_FALSE(t->writeTime());
    std::this_thread::sleep_for(std::chrono::milliseconds(70));
    t->advance();
    EXPECT_TRUE(t->writeTime());
    t->advance();
    EXPECT_FALSE(t->writeTime());  // the next interval has not passed yet
    EXPECT_GE(t->elapsedClockTime(), 0.05);
}

TEST(TimeControl, CpuTimeWritesByProcessCpuTime) {
    TestCase c("endTime 1; deltaT 0.1; writeControl cpuTime; writeInterval 0.03;");
    auto t = c.time();
    t->advance();
    EXPECT_FALSE(t->writeTime());
    volatile double sink = 0;
    while (t->elapsedCpuTime() < 0.035) sink = sink + std::sqrt(sink + 1.0);
    t->advance();
    EXPECT_TRUE(t->writeTime());
}
