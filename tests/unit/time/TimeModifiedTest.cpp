// SPDX-License-Identifier: GPL-3.0-or-later
// runTimeModifiable: a controlDict edited during the run takes effect; a broken edit does not
// stop the run.
#include "TimeTestCase.hpp"

using namespace era;
using era::testing::TestCase;
using std::chrono::seconds;

namespace {
const std::string base = "endTime 1; deltaT 0.1; writeControl timeStep; writeInterval 100; runTimeModifiable true;";
}

TEST(TimeModified, UnchangedFileIsNotReRead) {
    TestCase c(base);
    auto t = c.time();
    EXPECT_FALSE(t->readIfModified());
}

TEST(TimeModified, StopAtWriteNowEditedIntoTheFileStopsTheRun) {
    TestCase c(base);
    auto t = c.time();
    t->advance();
    EXPECT_FALSE(t->writeTime());
    c.writeControlDict(base + "stopAt writeNow;", seconds(2));
    EXPECT_TRUE(t->readIfModified());
    EXPECT_EQ(t->stopAt(), StopAt::writeNow);
    EXPECT_FALSE(t->readIfModified());  // once per edit
    ASSERT_TRUE(t->running());
    t->advance();
    EXPECT_TRUE(t->writeTime());
    EXPECT_FALSE(t->running());
}

TEST(TimeModified, OtherSettingsTakeEffect) {
    TestCase c(base + "adjustTimeStep yes;");
    auto t = c.time();
    t->setDeltaT(0.1);
    t->advance();
    c.writeControlDict("endTime 0.5; deltaT 0.05; writeControl adjustableRunTime; writeInterval 0.15; purgeWrite 2;"
                       "writeFormat binary; writePrecision 9; maxCo 0.4; maxDeltaT 0.02; adjustTimeStep yes;"
                       "runTimeModifiable true;",
                       seconds(2));
    ASSERT_TRUE(t->readIfModified());
    EXPECT_EQ(t->endTime(), 0.5);
    EXPECT_EQ(t->controlDeltaT(), 0.05);
    EXPECT_EQ(t->writeControl(), WriteControl::adjustableRunTime);
    EXPECT_EQ(t->writeInterval(), 0.15);
    EXPECT_EQ(t->purgeWrite(), 2);
    EXPECT_EQ(t->writeFormat(), WriteFormat::binary);
    EXPECT_EQ(t->writePrecision(), 9);
    EXPECT_DOUBLE_EQ(t->maxCo(), 0.4);
    EXPECT_DOUBLE_EQ(t->maxDeltaT(), 0.02);
    // The new write grid continues from now (0.1): next write at 0.15, then 0.3, 0.45, end 0.5.
    EXPECT_DOUBLE_EQ(t->nextWriteTime(), 0.15);
    std::vector<std::string> names;
    while (t->running()) {
        EXPECT_LE(t->setDeltaT(1.0), 0.02 * (1 + 1e-3));
        t->advance();
        if (t->writeTime()) names.push_back(t->name());
    }
    EXPECT_EQ(names, (std::vector<std::string>{"0.15", "0.3", "0.45", "0.5"}));
}

TEST(TimeModified, BrokenEditIsAWarningAndTheOldSettingsStay) {
    TestCase c(base);
    auto t = c.time();
    const std::vector<std::string> broken{
        "endTime 1; deltaT 0.1; stopAt writeNow; runTimeModifiable true; functions {",  // half-saved
        "endTime abc; deltaT 0.1; stopAt writeNow; runTimeModifiable true;",           // bad value
        "endTime 1; deltaT 0.1; stopAt writeNo; runTimeModifiable true;",              // bad word
        "endTime 1; deltaT 0.1; writeControl timeStep; writeInterval 0; stopAt writeNow;",  // out of range
    };
    int k = 2;
    for (const auto& text : broken) {
        c.writeControlDict(text, seconds(k++));
        const int before = warningCount();
        ::testing::internal::CaptureStderr();
        EXPECT_FALSE(t->readIfModified()) << text;
        const std::string err = ::testing::internal::GetCapturedStderr();
        EXPECT_EQ(warningCount(), before + 1) << text;
        EXPECT_NE(err.find("the previous settings stay"), std::string::npos) << err;
        EXPECT_EQ(t->stopAt(), StopAt::endTime) << text;
        EXPECT_EQ(t->endTime(), 1);
        EXPECT_EQ(t->writeInterval(), 100);
        EXPECT_FALSE(t->readIfModified());  // warned once, not at every step
    }
    EXPECT_TRUE(t->running());
    // The file repaired: read again.
    c.writeControlDict(base + "stopAt noWriteNow;", seconds(k));
    EXPECT_TRUE(t->readIfModified());
    EXPECT_FALSE(t->running());
}

TEST(TimeModified, BrokenEditDoesNotStopAStrictRun) {
    TestCase c(base);
    auto t = c.time();
    setStrict(true);
    c.writeControlDict("endTime 1; deltaT", seconds(2));
    ::testing::internal::CaptureStderr();
    bool reread = true;
    EXPECT_NO_THROW(reread = t->readIfModified());
    ::testing::internal::GetCapturedStderr();
    setStrict(false);
    EXPECT_FALSE(reread);
    EXPECT_TRUE(strict() == false);
}

TEST(TimeModified, NotWatchedWithoutRunTimeModifiable) {
    TestCase c("endTime 1; deltaT 0.1;");
    auto t = c.time();
    c.writeControlDict("endTime 1; deltaT 0.1; stopAt writeNow;", seconds(2));
    EXPECT_FALSE(t->readIfModified());
    EXPECT_EQ(t->stopAt(), StopAt::endTime);
}
