// SPDX-License-Identifier: GPL-3.0-or-later
// controlDict keywords: defaults, enumerations and their error texts, ranges, units.
#include "TimeTestCase.hpp"

using namespace era;
using era::testing::TestCase;
using era::testing::errorOf;

namespace {
const std::string minimal = "endTime 1;\ndeltaT 0.1;\n";
}

TEST(TimeSettings, DefaultsAreOpenFoamDevs) {
    TestCase c(minimal);
    auto t = c.time();
    EXPECT_EQ(t->startFrom(), StartFrom::latestTime);
    EXPECT_EQ(t->stopAt(), StopAt::endTime);
    EXPECT_EQ(t->writeControl(), WriteControl::timeStep);
    EXPECT_EQ(t->writeInterval(), 1);
    EXPECT_EQ(t->purgeWrite(), 0);
    EXPECT_EQ(t->writeFormat(), WriteFormat::ascii);
    EXPECT_EQ(t->writePrecision(), 6);
    EXPECT_EQ(t->timeFormat(), TimeFormat::general);
    EXPECT_EQ(t->timePrecision(), 6);
    EXPECT_FALSE(t->adjustTimeStep());
    EXPECT_EQ(t->maxCo(), 1);
    EXPECT_EQ(t->maxDeltaT(), great);
    EXPECT_FALSE(t->runTimeModifiable());
    EXPECT_EQ(t->endTime(), 1);
    EXPECT_EQ(t->controlDeltaT(), 0.1);
    EXPECT_EQ(t->deltaT(), 0.1);
    EXPECT_EQ(t->index(), 0);
    EXPECT_EQ(t->value(), 0);
    EXPECT_EQ(t->startTimeName(), "0");
}

TEST(TimeSettings, EveryKeywordIsRead) {
    TestCase c("startFrom startTime; startTime 0; stopAt nextWrite; endTime 2; deltaT 1e-3;\n"
               "writeControl adjustableRunTime; writeInterval 0.25; purgeWrite 3; writeFormat binary;\n"
               "writePrecision 10; timeFormat fixed; timePrecision 4; adjustTimeStep yes; maxCo 0.3;\n"
               "maxDeltaT 0.01; runTimeModifiable true; application sphSolve; writeCompression on;\n");
    const Dictionary controlDict = c.controlDict();
    auto t = std::make_unique<Time>(c.layout(), controlDict);
    EXPECT_TRUE(controlDict.unusedEntries().empty()) << controlDict.unusedEntries().front().entryPath;
    EXPECT_EQ(t->application(), "sphSolve");
    EXPECT_TRUE(t->writeCompression());
    EXPECT_EQ(t->startFrom(), StartFrom::startTime);
    EXPECT_EQ(t->stopAt(), StopAt::nextWrite);
    EXPECT_EQ(t->writeControl(), WriteControl::adjustableRunTime);
    EXPECT_EQ(t->writeInterval(), 0.25);
    EXPECT_EQ(t->purgeWrite(), 3);
    EXPECT_EQ(t->writeFormat(), WriteFormat::binary);
    EXPECT_EQ(t->writePrecision(), 10);
    EXPECT_EQ(t->timeFormat(), TimeFormat::fixed);
    EXPECT_EQ(t->timePrecision(), 4);
    EXPECT_TRUE(t->adjustTimeStep());
    EXPECT_DOUBLE_EQ(t->maxCo(), 0.3);
    EXPECT_DOUBLE_EQ(t->maxDeltaT(), 0.01);
    EXPECT_TRUE(t->runTimeModifiable());
    EXPECT_EQ(t->name(), "0.0000");
}

TEST(TimeSettings, AdjustableIsAcceptedAsAdjustableRunTime) {
    TestCase c(minimal + "writeControl adjustable; writeInterval 0.5;");
    EXPECT_EQ(c.time()->writeControl(), WriteControl::adjustableRunTime);
}

TEST(TimeSettings, WrongWordsListTheChoicesInOpenFoamStyle) {
    {
        TestCase c(minimal + "writeControl bogus;");
        const std::string m = errorOf([&] { c.time(); });
        EXPECT_NE(m.find("bogus is not in enumeration: 5(adjustableRunTime clockTime cpuTime runTime timeStep)"),
                  std::string::npos)
            << m;
        EXPECT_NE(m.find("writeControl"), std::string::npos) << m;
    }
    const std::vector<std::pair<std::string, std::string>> cases{
        {"stopAt", "4(endTime nextWrite noWriteNow writeNow)"},
        {"startFrom", "3(firstTime latestTime startTime)"},
        {"timeFormat", "3(fixed general scientific)"},
        {"writeFormat", "2(ascii binary)"},
    };
    for (const auto& [key, choices] : cases) {
        TestCase c(minimal + key + " bogus;");
        const std::string m = errorOf([&] { c.time(); });
        EXPECT_NE(m.find("bogus is not in enumeration: " + choices), std::string::npos) << key << ": " << m;
    }
}

TEST(TimeSettings, RequiredEntriesAreNamed) {
    {
        TestCase c("deltaT 0.1;");
        const std::string m = errorOf([&] { c.time(); });
        EXPECT_NE(m.find("endTime"), std::string::npos) << m;
    }
    {
        TestCase c("endTime 1;");
        const std::string m = errorOf([&] { c.time(); });
        EXPECT_NE(m.find("deltaT"), std::string::npos) << m;
    }
    {
        TestCase c("endTime 1; deltaT 0;");
        const std::string m = errorOf([&] { c.time(); });
        EXPECT_NE(m.find("deltaT must be a positive time"), std::string::npos) << m;
    }
}

TEST(TimeSettings, WriteIntervalIsCheckedPerControl) {
    for (const std::string bad : {"2.5", "0", "-3"}) {
        TestCase c(minimal + "writeControl timeStep; writeInterval " + bad + ";");
        const std::string m = errorOf([&] { c.time(); });
        EXPECT_NE(m.find("writeInterval must be an integer number of steps >= 1"), std::string::npos) << m;
        EXPECT_NE(m.find("writeInterval"), std::string::npos);
    }
    for (const std::string control : {"runTime", "adjustableRunTime", "cpuTime", "clockTime"}) {
        TestCase c(minimal + "writeControl " + control + "; writeInterval 0;");
        const std::string m = errorOf([&] { c.time(); });
        EXPECT_NE(m.find("writeInterval must be a positive time"), std::string::npos) << control << ": " << m;
    }
    TestCase ok(minimal + "writeControl runTime; writeInterval 0.05;");
    EXPECT_DOUBLE_EQ(ok.time()->writeInterval(), 0.05);
}

TEST(TimeSettings, TimesTakeUnits) {
    TestCase c("endTime 50 [us]; deltaT 10 [ns]; writeControl adjustableRunTime; writeInterval 5 [us];"
               "maxDeltaT 1 [us]; adjustTimeStep on;");
    auto t = c.time();
    EXPECT_NEAR(t->endTime(), 50e-6, 1e-20);
    EXPECT_NEAR(t->controlDeltaT(), 10e-9, 1e-24);
    EXPECT_NEAR(t->writeInterval(), 5e-6, 1e-20);
    EXPECT_NEAR(t->maxDeltaT(), 1e-6, 1e-20);
}

TEST(TimeSettings, RangesAreChecked) {
    for (const std::string bad : {"purgeWrite -1;", "writePrecision 0;", "timePrecision 40;", "maxCo 0;",
                                  "maxDeltaT -1;"}) {
        TestCase c(minimal + bad);
        const std::string m = errorOf([&] { c.time(); });
        EXPECT_NE(m.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << m;
    }
}

TEST(TimeSettings, EnumeratorWords) {
    EXPECT_EQ(toWord(WriteControl::adjustableRunTime), "adjustableRunTime");
    EXPECT_EQ(toWord(StopAt::noWriteNow), "noWriteNow");
    EXPECT_EQ(toWord(StartFrom::firstTime), "firstTime");
    EXPECT_EQ(toWord(TimeFormat::scientific), "scientific");
}
