// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the dictionary reader (lexer, directives, $variables, #include, units) and
// the typed accessors a program applies to what it read. Any input must either read or raise
// era::Error; anything else (a crash, a sanitizer report, another exception, a hang) is a finding.
// A dictionary that reads must also read back from what it writes (a restart rewrites them).
#include "core/Dictionary.hpp"
#include "core/Error.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

using namespace era;

namespace {

/// Each typed read a program may attempt on an entry; each either gives a value or an Error.
void readEntry(const Dictionary& d, const std::string& key) {
    auto attempt = [](auto&& read) {
        try {
            read();
        } catch (const Error&) {
        }
    };
    attempt([&] { d.get<Real>(key); });
    attempt([&] { d.get<long long>(key); });
    attempt([&] { d.get<std::string>(key); });
    attempt([&] { d.get<std::vector<Real>>(key); });
    attempt([&] { d.get<std::vector<std::string>>(key); });
    attempt([&] { d.getScalar(key, Dimensions::velocity()); });
    attempt([&] { d.getScalarInRange(key, Dimensions::none(), 0, 1); });
    attempt([&] { d.getVector(key, Dimensions::length()); });
    attempt([&] { d.getSwitch(key); });
    attempt([&] { d.getWord(key, {"ascii", "binary"}); });
}

void readAll(const Dictionary& d, int depth) {
    for (const std::string& key : d.keys()) {
        if (d.isDict(key)) {
            if (depth < 16) readAll(d.subDict(key), depth + 1);
        } else {
            readEntry(d, key);
        }
    }
    d.unusedEntries();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    DictionaryReadOptions options;
    options.etcDirs = {ERA_SOURCE_DIR "/etc"};
    options.expandEnvironment = false;  // the same input reads the same on every machine
    std::string written;
    try {
        const Dictionary d = Dictionary::readString(text, "fuzzCase/system/controlDict", options);
        readAll(d, 0);
        written = d.toString();
    } catch (const Error&) {
        return 0;
    }
    try {
        Dictionary::readString(written, "fuzzCase/system/controlDict.written", options);
    } catch (const Error& e) {
        std::fprintf(stderr, "a dictionary that reads does not read back from what it writes:\n%s\n---\n%s\n",
                     e.what(), written.c_str());
        std::abort();
    }
    return 0;
}
