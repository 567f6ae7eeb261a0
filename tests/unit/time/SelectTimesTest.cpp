// SPDX-License-Identifier: GPL-3.0-or-later
// The -time / -latestTime / -noZero selection of section 2.4.
#include "TimeTestCase.hpp"

using namespace era;
using era::testing::errorOf;

namespace {

std::vector<TimeDirectory> times(const std::vector<std::string>& names) {
    std::vector<TimeDirectory> out;
    for (const auto& n : names) out.push_back(TimeDirectory{std::stod(n), n});
    return out;
}

std::vector<std::string> names(const std::vector<TimeDirectory>& ts) {
    std::vector<std::string> out;
    for (const auto& t : ts) out.push_back(t.name);
    return out;
}

using Names = std::vector<std::string>;
const auto tenths = times({"0", "0.1", "0.2", "0.3", "0.4", "0.5"});

}  // namespace

TEST(SelectTimes, ClosedRange) {
    EXPECT_EQ(names(selectTimes(tenths, "0.2:0.4", false, false)), (Names{"0.2", "0.3", "0.4"}));
}

TEST(SelectTimes, ListOfValues) {
    EXPECT_EQ(names(selectTimes(tenths, "0.1,0.5", false, false)), (Names{"0.1", "0.5"}));
    EXPECT_EQ(names(selectTimes(tenths, "0.5 0.1", false, false)), (Names{"0.1", "0.5"}));
}

TEST(SelectTimes, OpenRangesMixedSeparators) {
    const auto ts = times({"0", "5", "10", "20", "30", "40", "55", "70", "80", "1000", "1500"});
    EXPECT_EQ(names(selectTimes(ts, ":10,20 40:70 1000:", false, false)),
              (Names{"0", "5", "10", "20", "40", "55", "70", "1000", "1500"}));
}

TEST(SelectTimes, NoneLatestTimeAndDefaults) {
    EXPECT_TRUE(selectTimes(tenths, "none", false, false).empty());
    EXPECT_EQ(names(selectTimes(tenths, "none", true, false)), (Names{"0.5"}));
    EXPECT_EQ(names(selectTimes(tenths, "", true, false)), (Names{"0.5"}));
    EXPECT_EQ(names(selectTimes(tenths, "0.1", true, false)), (Names{"0.1", "0.5"}));
    EXPECT_EQ(selectTimes(tenths, "", false, false).size(), tenths.size());
    EXPECT_EQ(names(selectTimes(tenths, "", false, true)), (Names{"0.1", "0.2", "0.3", "0.4", "0.5"}));
    EXPECT_EQ(names(selectTimes(tenths, ":0.2", false, true)), (Names{"0.1", "0.2"}));
    EXPECT_TRUE(selectTimes({}, "", true, false).empty());
}

TEST(SelectTimes, ValuesMatchWithinRelativeTolerance) {
    const auto ts = times({"0", "1e-07", "0.30000000000000004", "2"});
    EXPECT_EQ(names(selectTimes(ts, "0.3", false, false)), (Names{"0.30000000000000004"}));
    EXPECT_EQ(names(selectTimes(ts, "1e-7,1.0000000000001e-7", false, false)), (Names{"1e-07"}));
    EXPECT_EQ(names(selectTimes(ts, "1e-13", false, false)), (Names{"0"}));  // absolute 1e-12 at 0
    // Range ends are inclusive with the same tolerance.
    EXPECT_EQ(names(selectTimes(ts, "0.3:2", false, false)), (Names{"0.30000000000000004", "2"}));
}

TEST(SelectTimes, ValueMatchingNothingIsAWarning) {
    const int before = warningCount();
    ::testing::internal::CaptureStderr();
    const auto picked = selectTimes(tenths, "0.25", false, false);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(picked.empty());
    EXPECT_EQ(warningCount(), before + 1);
    EXPECT_NE(err.find("0.25"), std::string::npos) << err;
}

TEST(SelectTimes, BadRangesAreErrorsShowingThem) {
    for (const std::string bad : {"a:b", "0.1:0.2:0.3", ":", "x", "0.5:0.1", "0.1::"}) {
        const std::string m = errorOf([&] { selectTimes(tenths, "0.1, " + bad, false, false); });
        EXPECT_NE(m.find("'" + bad + "'"), std::string::npos) << bad << ": " << m;
    }
}
