// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers of the caseSetup unit tests: dictionaries from text, and the error a call raises.

#include "core/Dictionary.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace era::test {

inline Dictionary parse(const std::string& text, const std::string& name = "caseSetupDict") {
    return Dictionary::readString(text, name);
}

/// The Error thrown by f (or nullopt).
template <class F>
std::optional<Error> errorOf(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e;
    }
    return std::nullopt;
}

inline bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// Assert that f throws an Error whose message contains each of `words` and whose entry path
/// ends with `pathTail`.
template <class F>
void expectError(F&& f, const std::string& pathTail, std::initializer_list<std::string> words) {
    const std::optional<Error> e = errorOf(f);
    ASSERT_TRUE(e.has_value()) << "no error raised; expected one at ..." << pathTail;
    EXPECT_TRUE(endsWith(e->where().entryPath, pathTail))
        << "entry path '" << e->where().entryPath << "' does not end with '" << pathTail << "'\n" << e->what();
    for (const auto& w : words)
        EXPECT_NE(e->message().find(w), std::string::npos) << "'" << w << "' missing from: " << e->message();
}

}  // namespace era::test
