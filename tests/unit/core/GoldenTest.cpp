// SPDX-License-Identifier: GPL-3.0-or-later
// Golden tests: our reader + write() against `foamDictionary -expand` of OpenFOAM v1912.
// The .expected files were made once by data/golden/makeGolden.sh (see there for the command).
//
// Normalisation (the minimum): foamDictionary prints a banner and a `// "name"` comment before
// the dictionary and a `// * * *` divider line after it; neither is part of the dictionary, so
// the expected text is taken from the `FoamFile` line to the line before the divider. Numbers
// are compared as OpenFOAM writes them (writePrecision 6 of its etc/controlDict), which is
// what DictionaryWriteOptions{6} does.
#include "core/Dictionary.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace era;

namespace {

const fs::path goldenDir = fs::path(ERA_TEST_DATA) / "golden";

std::string readText(const fs::path& p) {
    std::ifstream is(p);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

/// The dictionary part of foamDictionary's output (see the note at the top).
std::string expectedBody(const std::string& text) {
    const std::size_t start = text.find("\nFoamFile\n");
    EXPECT_NE(start, std::string::npos) << "no FoamFile block in the expected output";
    std::string body = text.substr(start + 1);
    const std::size_t divider = body.rfind("// * * * * * * * *");
    EXPECT_NE(divider, std::string::npos) << "no closing divider in the expected output";
    return body.substr(0, divider);
}

class Golden : public ::testing::TestWithParam<std::string> {
protected:
    static void SetUpTestSuite() {
        // the environment makeGolden.sh used
        setenv("ERA_GOLDEN_DIR", goldenDir.c_str(), 1);
        setenv("ERA_GOLDEN_WORD", "hello", 1);
    }
};

TEST_P(Golden, ExpandsLikeFoamDictionary) {
    const std::string name = GetParam();
    DictionaryReadOptions options;
    options.etcDirs = {goldenDir / "site" / "etc"};  // WM_PROJECT_SITE/etc of makeGolden.sh
    const Dictionary dict = Dictionary::readFile(goldenDir / (name + ".dict"), options);
    const std::string ours = dict.toString(DictionaryWriteOptions{6});
    const std::string expected = expectedBody(readText(goldenDir / (name + ".expected")));
    EXPECT_EQ(ours, expected) << "golden mismatch for " << name;
}

std::vector<std::string> goldenNames() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(goldenDir))
        if (e.path().extension() == ".dict") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

INSTANTIATE_TEST_SUITE_P(Core, Golden, ::testing::ValuesIn(goldenNames()),
                         [](const auto& info) { return info.param; });

TEST(GoldenSet, CoversEveryFeatureFile) {
    // every .dict has its reference, and the feature files are all there
    const auto names = goldenNames();
    for (const char* n : {"basics", "lists", "subdicts", "macros", "includes", "directives", "controlDict"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    for (const auto& n : names) EXPECT_TRUE(fs::exists(goldenDir / (n + ".expected"))) << n;
}

TEST(GoldenSet, PrecisionZeroKeepsNumbersAsWritten) {
    // Without a precision, numbers and units are written back as they were read.
    const Dictionary dict = Dictionary::readFile(goldenDir / "basics.dict");
    const std::string text = dict.toString();
    EXPECT_NE(text.find("precise         0.123456789;"), std::string::npos);
    EXPECT_NE(text.find("small           1e-3;"), std::string::npos);
    EXPECT_NE(text.find("unitFirst       [mm^3/us^2] 35;"), std::string::npos);
    // and what is written reads back to the same dictionary
    const Dictionary again = Dictionary::readString(text, "again");
    EXPECT_EQ(again.toString(), text);
    EXPECT_EQ(again.toString(DictionaryWriteOptions{6}), dict.toString(DictionaryWriteOptions{6}));
}

}  // namespace
