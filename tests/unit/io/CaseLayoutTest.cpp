// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/AtomicDirectory.hpp"
#include "io/CaseLayout.hpp"

#include "IoTestSupport.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

using namespace era;
using era::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

void makeCase(const fs::path& dir) {
    era::test::writeText(dir / "system" / "controlDict", "FoamFile { class dictionary; object controlDict; }\n");
    fs::create_directories(dir / "constant");
}

std::vector<std::string> names(const std::vector<TimeDirectory>& times) {
    std::vector<std::string> out;
    for (const auto& t : times) out.push_back(t.name);
    return out;
}

}  // namespace

TEST(CaseLayout, isTimeNameAcceptsOnlyCompleteNumbers) {
    double v = -1;
    EXPECT_TRUE(CaseLayout::isTimeName("0", &v));
    EXPECT_EQ(v, 0.0);
    EXPECT_TRUE(CaseLayout::isTimeName("0.005", &v));
    EXPECT_DOUBLE_EQ(v, 0.005);
    EXPECT_TRUE(CaseLayout::isTimeName("1e-07", &v));
    EXPECT_DOUBLE_EQ(v, 1e-7);
    EXPECT_TRUE(CaseLayout::isTimeName("1.0000001e+00", &v));
    EXPECT_DOUBLE_EQ(v, 1.0000001);
    EXPECT_TRUE(CaseLayout::isTimeName("-0.5", &v));
    EXPECT_DOUBLE_EQ(v, -0.5);
    for (const char* bad : {"", "constant", "system", "0.orig", "1e", "1.5x", " 1", "1 ", ".0.005.writing",
                            ".5", "nan", "inf", "0x10", "VTK"})
        EXPECT_FALSE(CaseLayout::isTimeName(bad)) << "'" << bad << "'";
}

TEST(CaseLayout, listsTimeDirectoriesInNumericalOrder) {
    ScratchDir scratch;
    const fs::path c = scratch / "impact";
    makeCase(c);
    for (const char* d : {"0", "0.1", "0.02", "1e-07", "10", "2", "0.orig", "postProcessing", "VTK", ".0.3.writing",
                          ".hidden", "0.05x"})
        fs::create_directories(c / d);
    era::test::writeText(c / "5", "a file named like a time is not a time directory");

    CaseLayout layout(c);
    const auto times = layout.times();
    EXPECT_EQ(names(times), (std::vector<std::string>{"0", "1e-07", "0.02", "0.1", "2", "10"}));
    ASSERT_EQ(times.size(), 6u);
    EXPECT_DOUBLE_EQ(times[1].value, 1e-7);
    EXPECT_DOUBLE_EQ(times[5].value, 10);
    ASSERT_TRUE(layout.latestTime());
    EXPECT_EQ(layout.latestTime()->name, "10");
    ASSERT_TRUE(layout.findTime(0.1));
    EXPECT_EQ(layout.findTime(0.1)->name, "0.1");
    EXPECT_EQ(layout.findTime(0.1 * (1 + 1e-14))->name, "0.1");  // within the relative 1e-12
    EXPECT_FALSE(layout.findTime(0.1 * (1 + 1e-9)));
    EXPECT_FALSE(layout.findTime(0.3));  // only a temporary exists for 0.3
    EXPECT_EQ(layout.findTime(0)->name, "0");
}

TEST(CaseLayout, pathsAndNames) {
    ScratchDir scratch;
    const fs::path c = scratch / "taylorBar";
    makeCase(c);
    CaseLayout layout(c.string() + "/");
    EXPECT_EQ(layout.name(), "taylorBar");
    EXPECT_TRUE(layout.root().is_absolute());
    EXPECT_EQ(layout.system("controlDict"), layout.root() / "system" / "controlDict");
    EXPECT_EQ(layout.system(), layout.root() / "system");
    EXPECT_EQ(layout.constant("materials"), layout.root() / "constant" / "materials");
    EXPECT_EQ(layout.vtk(), layout.root() / "VTK");
    EXPECT_EQ(layout.postProcessing(), layout.root() / "postProcessing");
    EXPECT_EQ(layout.timePath("0.005"), layout.root() / "0.005");
    EXPECT_EQ(layout.relative(layout.system("controlDict")), "system/controlDict");
    EXPECT_EQ(layout.relative("/elsewhere/file"), "/elsewhere/file");
    EXPECT_TRUE(layout.times().empty());
    EXPECT_FALSE(layout.latestTime());
}

TEST(CaseLayout, missingCaseOrControlDictIsAnError) {
    ScratchDir scratch;
    try {
        CaseLayout layout(scratch / "noSuchCase");
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("cannot open case directory \"" + (scratch / "noSuchCase").string() + "\""),
                  std::string::npos)
            << e.what();
    }
    fs::create_directories(scratch / "bare" / "system");
    try {
        CaseLayout layout(scratch / "bare");
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("system/controlDict"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find((scratch / "bare").string()), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(CaseLayout(scratch / "bare", false));
}

TEST(AtomicDirectory, uncommittedLeavesNothing) {
    ScratchDir scratch;
    {
        AtomicDirectory dir(scratch / "0.005");
        EXPECT_EQ(dir.path(), scratch / ".0.005.writing");
        EXPECT_EQ(dir.target(), scratch / "0.005");
        EXPECT_TRUE(fs::is_directory(dir.path()));
        era::test::writeText(dir.path() / "particles" / "x", "partial");
    }
    EXPECT_FALSE(fs::exists(scratch / "0.005"));
    EXPECT_FALSE(fs::exists(scratch / ".0.005.writing"));
    EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(AtomicDirectory, commitCreatesAndReplaces) {
    ScratchDir scratch;
    {
        AtomicDirectory dir(scratch / "0.1");
        era::test::writeText(dir.path() / "a", "first");
        EXPECT_FALSE(fs::exists(scratch / "0.1"));  // invisible until commit
        dir.commit();
    }
    EXPECT_EQ(era::test::readText(scratch / "0.1" / "a"), "first");
    {
        AtomicDirectory dir(scratch / "0.1");
        era::test::writeText(dir.path() / "b", "second");
        // The complete old directory stays in place while the new one is written.
        EXPECT_EQ(era::test::readText(scratch / "0.1" / "a"), "first");
        dir.commit();
    }
    EXPECT_FALSE(fs::exists(scratch / "0.1" / "a"));  // replaced, not merged
    EXPECT_EQ(era::test::readText(scratch / "0.1" / "b"), "second");
    std::vector<std::string> entries;
    for (const auto& e : fs::directory_iterator(scratch.path())) entries.push_back(e.path().filename().string());
    EXPECT_EQ(entries, std::vector<std::string>{"0.1"});  // no .0.1.old, no .0.1.writing
}

TEST(AtomicDirectory, staleTemporaryFromACrashIsReplaced) {
    ScratchDir scratch;
    era::test::writeText(scratch / ".2.writing" / "junk", "left by a killed run");
    AtomicDirectory dir(scratch / "2");
    EXPECT_FALSE(fs::exists(dir.path() / "junk"));
    dir.commit();
    EXPECT_TRUE(fs::is_directory(scratch / "2"));
    EXPECT_TRUE(fs::is_empty(scratch / "2"));
}

TEST(AtomicDirectory, caseLayoutIgnoresADirectoryBeingWritten) {
    ScratchDir scratch;
    const fs::path c = scratch / "case";
    makeCase(c);
    fs::create_directories(c / "0");
    CaseLayout layout(c);
    AtomicDirectory dir(layout.timePath("0.5"));
    era::test::writeText(dir.path() / "particles" / "particleSets", "half written");
    EXPECT_EQ(names(layout.times()), std::vector<std::string>{"0"});
    dir.commit();
    EXPECT_EQ(names(layout.times()), (std::vector<std::string>{"0", "0.5"}));
}

TEST(AtomicDirectory, writeFileReplacesAtomically) {
    ScratchDir scratch;
    const fs::path f = scratch / "sub" / "dir" / "file.txt";
    AtomicDirectory::writeFile(f, "one");
    EXPECT_EQ(era::test::readText(f), "one");
    AtomicDirectory::writeFile(f, std::string("two\0bytes", 9));
    EXPECT_EQ(era::test::readText(f), std::string("two\0bytes", 9));
    std::vector<std::string> entries;
    for (const auto& e : fs::directory_iterator(f.parent_path())) entries.push_back(e.path().filename().string());
    EXPECT_EQ(entries, std::vector<std::string>{"file.txt"});
}
