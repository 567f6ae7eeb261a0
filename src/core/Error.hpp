// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Errors and warnings that say where: the program, the message, the file and line, and the
///   entry path of the dictionary entry at fault (`system/controlDict/endTime`).
///
///   An `Error` is thrown; each application catches it in `main`, prints `what()` to stderr and
///   exits with status 1. Printed form:
///
///       sphSolve: error: Wrong token type - expected a number, found word 'abc'
///           entry: system/controlDict/endTime
///           file: /case/system/controlDict at line 26.
///
///   Warnings go to stderr in the same shape with `warning:`; in strict mode (`-strict`) every
///   warning is raised as an Error instead.

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace era {

/// Where in the input something was found. Any part may be empty / zero.
struct SourceLocation {
    std::string file;       ///< path of the file as opened
    int line = 0;           ///< 1-based line, 0 = unknown
    int endLine = 0;        ///< for a range "from line A to line B"; 0 = single line
    std::string entryPath;  ///< dictionary entry path, e.g. system/controlDict/endTime

    std::string describe() const;  ///< the "entry: ... / file: ... at line N." lines

    /// A location in a file only (no entry path).
    static SourceLocation inFile(const std::string& file, int line = 0) {
        SourceLocation where;
        where.file = file;
        where.line = line;
        return where;
    }
};

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message, SourceLocation where = {});

    const std::string& message() const { return message_; }
    const SourceLocation& where() const { return where_; }

private:
    std::string message_;
    SourceLocation where_;
};

/// Name used as the prefix of every message (set by each application's main).
void setProgramName(const std::string& name);
const std::string& programName();

/// Strict mode turns warnings into errors.
void setStrict(bool strict);
bool strict();

/// Print a warning to stderr (or throw, in strict mode).
void warning(const std::string& message, const SourceLocation& where = {});

/// Number of warnings issued so far (tests and the end-of-run summary use it).
int warningCount();

/// Levenshtein distance, used for "did you mean" suggestions.
int editDistance(const std::string& a, const std::string& b);

/// The closest candidate to `word` (empty when none is close enough to be a plausible typo).
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

/// "N(a b c)" list in OpenFOAM's style, for "valid choices" messages.
std::string joinChoices(std::vector<std::string> choices);

/// Build a message with stream syntax: `throw Error(str() << "bad " << x)`.
class str {
public:
    template <class T>
    str& operator<<(const T& v) {
        s_ << v;
        return *this;
    }
    operator std::string() const { return s_.str(); }

private:
    std::ostringstream s_;
};

}  // namespace era
