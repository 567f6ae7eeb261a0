// SPDX-License-Identifier: GPL-3.0-or-later
#include "Error.hpp"

#include <algorithm>
#include <atomic>
#include <iostream>
#include <vector>

namespace era {

namespace {
std::string& programNameStorage() {
    static std::string name = "eraSPH";
    return name;
}
std::atomic<bool> strictMode{false};
std::atomic<int> warnings{0};

std::string format(const std::string& kind, const std::string& message, const SourceLocation& where) {
    std::string text = programName() + ": " + kind + ": " + message;
    const std::string loc = where.describe();
    if (!loc.empty()) text += "\n" + loc;
    return text;
}
}  // namespace

std::string SourceLocation::describe() const {
    std::string out;
    if (!entryPath.empty()) out += "    entry: " + entryPath;
    if (!file.empty()) {
        if (!out.empty()) out += "\n";
        out += "    file: " + file;
        if (line > 0 && endLine > line)
            out += " from line " + std::to_string(line) + " to line " + std::to_string(endLine) + ".";
        else if (line > 0)
            out += " at line " + std::to_string(line) + ".";
    }
    return out;
}

Error::Error(const std::string& message, SourceLocation where)
    : std::runtime_error(format("error", message, where)), message_(message), where_(std::move(where)) {}

void setProgramName(const std::string& name) { programNameStorage() = name; }
const std::string& programName() { return programNameStorage(); }

void setStrict(bool s) { strictMode = s; }
bool strict() { return strictMode; }

void warning(const std::string& message, const SourceLocation& where) {
    if (strictMode) throw Error(message + " (strict mode: warnings are errors)", where);
    ++warnings;
    std::cerr << format("warning", message, where) << std::endl;
}

int warningCount() { return warnings; }

int editDistance(const std::string& a, const std::string& b) {
    // Optimal string alignment distance: Levenshtein plus transposition of adjacent letters,
    // the commonest typo ("lienr" for "liner" is one edit).
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j) {
            const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[n][m];
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    int bestDistance = 1 << 30;
    for (const auto& c : candidates) {
        const int d = editDistance(word, c);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    // A plausible typo: at most a third of the word's letters wrong (and at least one allowed).
    const int allowed = std::max<int>(1, static_cast<int>(std::max(word.size(), best.size())) / 3);
    return bestDistance <= allowed ? best : std::string();
}

std::string joinChoices(std::vector<std::string> choices) {
    std::sort(choices.begin(), choices.end());
    std::string out = std::to_string(choices.size()) + "(";
    for (std::size_t i = 0; i < choices.size(); ++i) out += (i ? " " : "") + choices[i];
    return out + ")";
}

}  // namespace era
