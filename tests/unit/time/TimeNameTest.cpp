// SPDX-License-Identifier: GPL-3.0-or-later
// Time directory names (case-workflow.md 2.3) and the automatic precision increase.
#include "TimeTestCase.hpp"

using namespace era;
using era::testing::TestCase;

TEST(TimeName, GeneralFormatAsCppStreamsAndOpenFoam) {
    EXPECT_EQ(formatTimeName(0, TimeFormat::general, 6), "0");
    EXPECT_EQ(formatTimeName(-0.0, TimeFormat::general, 6), "0");
    EXPECT_EQ(formatTimeName(0.005, TimeFormat::general, 6), "0.005");
    EXPECT_EQ(formatTimeName(0.1, TimeFormat::general, 6), "0.1");
    EXPECT_EQ(formatTimeName(0.1 + 0.2, TimeFormat::general, 6), "0.3");
    EXPECT_EQ(formatTimeName(1e-7, TimeFormat::general, 6), "1e-07");
    EXPECT_EQ(formatTimeName(1.0000001, TimeFormat::general, 6), "1");
    EXPECT_EQ(formatTimeName(1.0000001, TimeFormat::general, 8), "1.0000001");
    EXPECT_EQ(formatTimeName(1234567, TimeFormat::general, 6), "1.23457e+06");
}

TEST(TimeName, FixedAndScientific) {
    EXPECT_EQ(formatTimeName(0.005, TimeFormat::fixed, 6), "0.005000");
    EXPECT_EQ(formatTimeName(1.0000001, TimeFormat::fixed, 7), "1.0000001");
    EXPECT_EQ(formatTimeName(0.005, TimeFormat::scientific, 6), "5.000000e-03");
    EXPECT_EQ(formatTimeName(1.0000001, TimeFormat::scientific, 7), "1.0000001e+00");
}

namespace {

struct NamedRun {
    std::vector<std::string> names;
    int warnings = 0;
    std::string stderrText;
    int finalPrecision = 0;
};

/// deltaT 1e-7 from startTime 1, a write every step: the run of section 2.3.
NamedRun runFromOne(const std::string& format) {
    TestCase c("startFrom latestTime; endTime 1.0000003; deltaT 1e-7; writeControl timeStep; writeInterval 1;"
               "timeFormat " + format + ";",
               {"1"});
    auto t = c.time();
    NamedRun run;
    const int before = warningCount();
    ::testing::internal::CaptureStderr();
    while (t->running()) {
        t->advance();
        EXPECT_TRUE(t->writeTime());
        run.names.push_back(t->name());
        EXPECT_TRUE(t->written().empty());
    }
    run.stderrText = ::testing::internal::GetCapturedStderr();
    run.warnings = warningCount() - before;
    run.finalPrecision = t->timePrecision();
    return run;
}

}  // namespace

TEST(TimeName, PrecisionIsRaisedToDistinguishWritesGeneral) {
    const NamedRun run = runFromOne("general");
    EXPECT_EQ(run.names, (std::vector<std::string>{"1.0000001", "1.0000002", "1.0000003"}));
    EXPECT_EQ(run.warnings, 1);
    EXPECT_EQ(run.finalPrecision, 8);
    EXPECT_NE(run.stderrText.find(
                  "Increased the timePrecision from 6 to 8 to distinguish between timeNames at time 1.0000001"),
              std::string::npos)
        << run.stderrText;
}

TEST(TimeName, PrecisionIsRaisedToDistinguishWritesFixed) {
    const NamedRun run = runFromOne("fixed");
    EXPECT_EQ(run.names, (std::vector<std::string>{"1.0000001", "1.0000002", "1.0000003"}));
    EXPECT_EQ(run.warnings, 1);
    EXPECT_EQ(run.finalPrecision, 7);
    EXPECT_NE(run.stderrText.find("from 6 to 7"), std::string::npos) << run.stderrText;
}

TEST(TimeName, PrecisionIsRaisedToDistinguishWritesScientific) {
    const NamedRun run = runFromOne("scientific");
    EXPECT_EQ(run.names, (std::vector<std::string>{"1.0000001e+00", "1.0000002e+00", "1.0000003e+00"}));
    EXPECT_EQ(run.warnings, 1);
}

TEST(TimeName, NoIncreaseWhenNamesDiffer) {
    TestCase c("endTime 0.3; deltaT 0.1; writeControl timeStep; writeInterval 1;");
    auto t = c.time();
    const int before = warningCount();
    std::vector<std::string> names;
    while (t->running()) {
        t->advance();
        names.push_back(t->name());
        t->written();
    }
    EXPECT_EQ(names, (std::vector<std::string>{"0.1", "0.2", "0.3"}));
    EXPECT_EQ(warningCount(), before);
    EXPECT_EQ(t->timePrecision(), 6);
}

TEST(TimeName, IncreaseStopsAtFifteenDigits) {
    // 1 + 1e-16 cannot be told from 1 with 15 digits (it even rounds to 1 + 2.2e-16 as a double).
    TestCase c("endTime 2; deltaT 2.3e-16; writeControl timeStep; writeInterval 1;", {"1"});
    auto t = c.time();
    const int before = warningCount();
    ::testing::internal::CaptureStderr();
    t->advance();
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(t->writeTime());
    EXPECT_EQ(t->timePrecision(), 15);
    EXPECT_EQ(warningCount() - before, 2);  // the increase, then "the write replaces it"
    EXPECT_NE(err.find("even with timePrecision 15"), std::string::npos) << err;
}
