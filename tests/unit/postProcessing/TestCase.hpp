// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers of the postProcessing unit tests: a temporary case directory and file reading.

#include "core/Dictionary.hpp"
#include "io/CaseLayout.hpp"
#include "postProcessing/FunctionObject.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace era::testing {

namespace fs = std::filesystem;

/// A case directory `<TempDir>/ppCase_<test>_<pid>` with a minimal system/controlDict, removed at
/// the end of the test.
class TempCase {
public:
    TempCase() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        root_ = fs::path(::testing::TempDir()) /
                (std::string("ppCase_") + info->test_suite_name() + "_" + info->name() + "_" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "system");
        std::ofstream(root_ / "system" / "controlDict")
            << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object controlDict;\n}\n"
               "application sphSolve;\nendTime 1;\ndeltaT 1e-3;\n";
        layout_ = std::make_unique<CaseLayout>(root_);
    }
    ~TempCase() {
        layout_.reset();
        std::error_code ec;
        fs::remove_all(root_, ec);
    }
    const fs::path& root() const { return root_; }
    const CaseLayout& layout() const { return *layout_; }

    FunctionObjectContext context(const std::string& startTime = "0", int precision = 6, bool postProcess = false) const {
        FunctionObjectContext c;
        c.layout = layout_.get();
        c.startTimeName = startTime;
        c.writePrecision = precision;
        c.postProcess = postProcess;
        return c;
    }

private:
    fs::path root_;
    std::unique_ptr<CaseLayout> layout_;
};

inline Dictionary parse(const std::string& text) { return Dictionary::readString(text, "functions"); }

inline std::string readText(const fs::path& file) {
    std::ifstream is(file, std::ios::binary);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

/// The non-comment lines of a text file, split on whitespace (or on tabs when `tabs`).
inline std::vector<std::vector<std::string>> dataRows(const fs::path& file, bool tabs = false) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream is(readText(file));
    std::string line;
    while (std::getline(is, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cols;
        if (tabs) {
            std::stringstream ls(line);
            std::string c;
            while (std::getline(ls, c, '\t')) cols.push_back(c);
        } else {
            std::istringstream ls(line);
            std::string c;
            while (ls >> c) cols.push_back(c);
        }
        rows.push_back(cols);
    }
    return rows;
}

/// First column of every data row, as numbers.
inline std::vector<double> rowTimes(const fs::path& file) {
    std::vector<double> t;
    for (const auto& r : dataRows(file)) t.push_back(std::stod(r.at(0)));
    return t;
}

}  // namespace era::testing
