// SPDX-License-Identifier: GPL-3.0-or-later
// startFrom, the missing-directory errors, and uniform/time: round trip and restore.
#include "TimeTestCase.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

using namespace era;
using era::testing::TestCase;
using era::testing::errorOf;

namespace {
const std::string body = "endTime 1; deltaT 0.01;";
const std::vector<std::string> threeTimes{"0", "0.1", "0.2"};

std::string readText(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
}  // namespace

TEST(TimeStart, FirstTimeLatestTimeAndStartTime) {
    {
        TestCase c(body + "startFrom firstTime;", threeTimes);
        auto t = c.time();
        EXPECT_EQ(t->startTimeName(), "0");
        EXPECT_EQ(t->value(), 0);
    }
    {
        TestCase c(body + "startFrom latestTime;", threeTimes);
        auto t = c.time();
        EXPECT_EQ(t->startTimeName(), "0.2");
        EXPECT_DOUBLE_EQ(t->value(), 0.2);
        EXPECT_DOUBLE_EQ(t->startTime(), 0.2);
    }
    {
        TestCase c(body + "startFrom startTime; startTime 0.1;", threeTimes);
        auto t = c.time();
        EXPECT_EQ(t->startTimeName(), "0.1");
        EXPECT_DOUBLE_EQ(t->value(), 0.1);
        EXPECT_EQ(t->index(), 0);
        EXPECT_DOUBLE_EQ(t->deltaT(), 0.01);
    }
    {
        TestCase c(body + "startFrom startTime; startTime 100 [ms];", threeTimes);
        EXPECT_EQ(c.time()->startTimeName(), "0.1");
    }
}

TEST(TimeStart, LatestTimeIsNumericNotAlphabetical) {
    TestCase c(body, {"0", "9", "10", "1e-3"});
    EXPECT_EQ(c.time()->startTimeName(), "10");
}

TEST(TimeStart, StartTimeMustBeADirectory) {
    TestCase c(body + "startFrom startTime; startTime 0.15;", threeTimes);
    const std::string m = errorOf([&] { c.time(); });
    EXPECT_NE(m.find("startTime 0.15 is not a time directory"), std::string::npos) << m;
    EXPECT_NE(m.find("available times: 3(0 0.1 0.2)"), std::string::npos) << m;
    EXPECT_NE(m.find("startTime"), std::string::npos) << m;
}

TEST(TimeStart, StartTimeIsRequiredForStartFromStartTime) {
    TestCase c(body + "startFrom startTime;", threeTimes);
    const std::string m = errorOf([&] { c.time(); });
    EXPECT_NE(m.find("startTime"), std::string::npos) << m;
}

TEST(TimeStart, NoTimeDirectoryAtAll) {
    for (const std::string mode : {"firstTime", "latestTime"}) {
        TestCase c(body + "startFrom " + mode + ";", {});
        const std::string m = errorOf([&] { c.time(); });
        EXPECT_NE(m.find("no time directories in " + c.layout().root().string() + ": run eraCaseSetup first"),
                  std::string::npos)
            << m;
    }
}

TEST(TimeState, RoundTripKeepsEveryBit) {
    TestCase c(body);
    const TimeState in{0.1 + 0.2, "0.3", 123456789012LL, 1.0 / 3.0e6, 2.0 / 7.0e6};
    writeTimeState(c.root() / "0.3", in);
    const TimeState out = readTimeState(c.root() / "0.3");
    EXPECT_EQ(out.value, in.value);  // 0.30000000000000004, not 0.3
    EXPECT_EQ(out.name, in.name);
    EXPECT_EQ(out.index, in.index);
    EXPECT_EQ(out.deltaT, in.deltaT);
    EXPECT_EQ(out.deltaT0, in.deltaT0);

    const std::string text = readText(c.root() / "0.3" / "uniform" / "time");
    EXPECT_NE(text.find("FoamFile"), std::string::npos) << text;
    EXPECT_NE(text.find("\"0.3/uniform\""), std::string::npos) << text;
    EXPECT_NE(text.find("0.30000000000000004"), std::string::npos) << text;
    EXPECT_NE(text.find("\"0.3\""), std::string::npos) << text;  // name is quoted
    for (const char* key : {"class", "object", "value", "name", "index", "deltaT", "deltaT0"})
        EXPECT_NE(text.find(key), std::string::npos) << key;
}

TEST(TimeState, LocationComesFromTheNameNotTheTemporaryDirectory) {
    TestCase c(body);
    writeTimeState(c.root() / ".0.5.writing", TimeState{0.5, "0.5", 50, 0.01, 0.01});
    const std::string text = readText(c.root() / ".0.5.writing" / "uniform" / "time");
    EXPECT_NE(text.find("\"0.5/uniform\""), std::string::npos) << text;
    EXPECT_EQ(text.find("writing"), std::string::npos) << text;
}

TEST(TimeState, MissingOrBadFilesAreErrors) {
    TestCase c(body, {"0"});
    const std::string m = errorOf([&] { readTimeState(c.root() / "0"); });
    EXPECT_NE(m.find("uniform/time"), std::string::npos) << m;
    std::filesystem::create_directories(c.root() / "0" / "uniform");
    std::ofstream(c.root() / "0" / "uniform" / "time") << era::testing::foamFile("time", "value 0; name \"0\"; deltaT 0.1;");
    const std::string m2 = errorOf([&] { readTimeState(c.root() / "0"); });
    EXPECT_NE(m2.find("index"), std::string::npos) << m2;
}

TEST(TimeStart, RestoresTheStateOfTheStartDirectory) {
    TestCase c(body + "adjustTimeStep yes;", threeTimes);
    const double value = std::nextafter(0.2, 1.0);  // what the directory "0.2" really holds
    writeTimeState(c.root() / "0.2", TimeState{value, "0.2", 57, 2.5e-3, 3.5e-3});
    auto t = c.time();
    EXPECT_EQ(t->value(), value);
    EXPECT_EQ(t->index(), 57);
    EXPECT_EQ(t->startIndex(), 57);
    EXPECT_EQ(t->deltaT(), 2.5e-3);
    EXPECT_EQ(t->deltaT0(), 3.5e-3);
    t->setDeltaT(1e-3);
    t->advance();
    EXPECT_EQ(t->index(), 58);
    EXPECT_EQ(t->deltaT0(), 2.5e-3);
}

TEST(TimeStart, WithoutStateTheIndexIsZeroAndDeltaTFromTheControlDict) {
    TestCase c(body, threeTimes);
    auto t = c.time();
    EXPECT_EQ(t->index(), 0);
    EXPECT_EQ(t->deltaT(), 0.01);
    EXPECT_EQ(t->deltaT0(), 0.01);
}

TEST(TimeStart, StateOfACopiedDirectoryIsAnError) {
    TestCase c(body, {"0", "0.4"});
    writeTimeState(c.root() / "0.4", TimeState{0.3, "0.3", 30, 0.01, 0.01});  // copied from 0.3
    const std::string m = errorOf([&] { c.time(); });
    EXPECT_NE(m.find("copied or renamed"), std::string::npos) << m;
    EXPECT_NE(m.find("0.4/uniform/time"), std::string::npos) << m;
}

TEST(TimeStart, StateOfADirectoryWithAnotherSpellingIsAccepted) {
    TestCase c(body, {"0", "0.40"});
    writeTimeState(c.root() / "0.40", TimeState{0.4, "0.4", 40, 0.01, 0.01});
    auto t = c.time();
    EXPECT_EQ(t->startTimeName(), "0.40");
    EXPECT_EQ(t->index(), 40);
}

TEST(TimeStart, RestartContinuesTheRun) {
    // Run 0 -> 0.5 writing every 0.1, stop; restart from the latest and run to 1: the writes
    // continue on the same grid and the index carries on.
    TestCase c("endTime 0.5; deltaT 0.03; adjustTimeStep yes; writeControl adjustableRunTime; writeInterval 0.1;");
    long long lastIndex = 0;
    {
        auto t = c.time();
        while (t->running()) {
            t->setDeltaT(0.03);
            t->advance();
            if (t->writeTime()) {
                writeTimeState(c.root() / t->name(), t->state());
                t->written();
            }
        }
        lastIndex = t->index();
    }
    c.writeControlDict("endTime 1; deltaT 0.03; adjustTimeStep yes; writeControl adjustableRunTime; writeInterval 0.1;");
    auto t = c.time();
    EXPECT_EQ(t->startTimeName(), "0.5");
    EXPECT_EQ(t->index(), lastIndex);
    std::vector<std::string> names;
    while (t->running()) {
        t->setDeltaT(0.03);
        t->advance();
        if (t->writeTime()) names.push_back(t->name());
    }
    EXPECT_EQ(names, (std::vector<std::string>{"0.6", "0.7", "0.8", "0.9", "1"}));
}
