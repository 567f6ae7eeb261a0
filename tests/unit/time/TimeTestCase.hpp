// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// A temporary case directory for the time tests: system/controlDict from a body of entries,
/// time directories by name, removed again at the end of the test.

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "io/CaseLayout.hpp"
#include "time/Time.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

namespace era::testing {

namespace fs = std::filesystem;

inline std::string foamFile(const std::string& object, const std::string& body) {
    return "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object " + object +
           ";\n}\n\n" + body + "\n";
}

class TestCase {
public:
    explicit TestCase(const std::string& controlDictBody, const std::vector<std::string>& times = {"0"}) {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        root_ = fs::path(::testing::TempDir()) /
                ("eraTime_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                 std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "system");
        fs::create_directories(root_ / "constant");
        writeControlDict(controlDictBody);
        for (const auto& t : times) fs::create_directories(root_ / t);
    }
    ~TestCase() {
        std::error_code ec;
        fs::remove_all(root_, ec);
    }
    TestCase(const TestCase&) = delete;
    TestCase& operator=(const TestCase&) = delete;

    const fs::path& root() const { return root_; }
    fs::path controlDictPath() const { return root_ / "system" / "controlDict"; }

    /// Rewrite system/controlDict; its modification time is set `later` after the previous one
    /// so that a re-read notices it whatever the file system's time resolution.
    void writeControlDict(const std::string& body, std::chrono::seconds later = std::chrono::seconds(0)) {
        std::error_code ec;
        const auto before = fs::last_write_time(controlDictPath(), ec);
        std::ofstream(controlDictPath()) << foamFile("controlDict", body);
        if (!ec && later.count() > 0) fs::last_write_time(controlDictPath(), before + later);
    }

    Dictionary controlDict() const {
        DictionaryReadOptions options;
        options.caseDir = root_;
        return Dictionary::readFile(controlDictPath(), options);
    }

    const CaseLayout& layout() {
        if (!layout_) layout_ = std::make_unique<CaseLayout>(root_);
        return *layout_;
    }

    std::unique_ptr<Time> time() { return std::make_unique<Time>(layout(), controlDict()); }

private:
    fs::path root_;
    std::unique_ptr<CaseLayout> layout_;
};

/// The message of the Error `f` throws (empty, and a test failure, if it throws none).
template <class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no era::Error thrown";
    return {};
}

}  // namespace era::testing
