// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   A time directory's particle files in one buffer, the input of the particle-field fuzz
///   target and of its seed generator:
///
///       <text of particles/particleSets>
///       @@file plate/x
///       <bytes of particles/plate/x>
///       @@file plate/rho
///       ...
///
///   A file name is a set and a field (letters, digits, '_' and '.'; anything else is skipped
///   with its file, so that a mutation never writes outside the directory).

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace era {

inline const std::string fuzzFileMarker = "\n@@file ";

/// Split an input into (relative file name, content) pairs; the first is particleSets.
inline std::vector<std::pair<std::string, std::string_view>> splitFuzzInput(std::string_view input) {
    std::vector<std::pair<std::string, std::string_view>> files;
    std::string name = "particleSets";
    while (true) {
        const std::size_t marker = input.find(fuzzFileMarker);
        files.emplace_back(name, input.substr(0, marker));
        if (marker == std::string_view::npos) break;
        input.remove_prefix(marker + fuzzFileMarker.size());
        const std::size_t eol = input.find('\n');
        name = std::string(input.substr(0, eol));
        input.remove_prefix(eol == std::string_view::npos ? input.size() : eol + 1);
    }
    return files;
}

/// A safe relative path `set/field`: two non-empty parts of [A-Za-z0-9_.], neither "." nor "..".
inline bool safeFuzzName(const std::string& name) {
    const std::size_t slash = name.find('/');
    if (slash == std::string::npos || name.find('/', slash + 1) != std::string::npos) return false;
    const std::string a = name.substr(0, slash), b = name.substr(slash + 1);
    for (const std::string& part : {a, b}) {
        if (part.empty() || part == "." || part == "..") return false;
        for (char c : part)
            if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
    }
    return true;
}

/// Write the files of `input` under `timeDir/particles/`.
inline void writeFuzzTimeDirectory(std::string_view input, const std::filesystem::path& timeDir) {
    const std::filesystem::path particles = timeDir / "particles";
    std::filesystem::create_directories(particles);
    for (const auto& [name, content] : splitFuzzInput(input)) {
        if (name != "particleSets" && !safeFuzzName(name)) continue;
        const std::filesystem::path file = particles / name;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary).write(content.data(), static_cast<std::streamsize>(content.size()));
    }
}

/// The buffer of the files of `timeDir/particles/` (particleSets first, then the sets' files).
inline std::string readFuzzTimeDirectory(const std::filesystem::path& timeDir) {
    auto slurp = [](const std::filesystem::path& file) {
        std::ifstream is(file, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(is), {});
    };
    const std::filesystem::path particles = timeDir / "particles";
    std::string out = slurp(particles / "particleSets");
    std::vector<std::filesystem::path> files;
    for (const auto& set : std::filesystem::directory_iterator(particles))
        if (set.is_directory())
            for (const auto& f : std::filesystem::directory_iterator(set.path())) files.push_back(f.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files)
        out += fuzzFileMarker + f.parent_path().filename().string() + "/" + f.filename().string() + "\n" + slurp(f);
    return out;
}

}  // namespace era
