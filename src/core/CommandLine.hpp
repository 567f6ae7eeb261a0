// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Command-line options of the eraSPH utilities, over Boost.Program_options with OpenFOAM's
///   single-dash long style (`-case DIR`, `-latestTime`). Options common to all utilities:
///     -case DIR            case directory (default: the current directory)
///     -help                usage, then exit 0
///     -list [FAMILY]       the model families, or the keywords of one family, then exit 0
///     -strict              warnings (unused keywords ...) become errors
///   and, for the utilities that read stored times: -time RANGES, -latestTime, -noZero; for those
///   that run function objects: -noFunctionObjects.
///   An unknown option or a missing value prints the message and the usage to stderr and exits
///   with status 1 (OpenFOAM exits 0 there; we do not).
///
/// Usage
///   CommandLine args("sphSolve", "Solve the SPH equations for a case");
///   args.addTimeSelection();  args.addOption("func", "NAME", "...", true);
///   args.parse(argc, argv);
///   fs::path caseDir = args.caseDir();

#include <boost/program_options.hpp>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace era {

class CommandLine {
public:
    CommandLine(std::string program, std::string description);

    /// -time RANGES, -latestTime and (if `noZero`) -noZero.
    void addTimeSelection(bool noZero = true);
    /// -noFunctionObjects.
    void addFunctionObjectSwitch();
    /// A switch without a value.
    void addSwitch(const std::string& name, const std::string& help);
    /// An option with a value; `repeatable` collects every occurrence.
    void addOption(const std::string& name, const std::string& valueName, const std::string& help,
                   bool repeatable = false);

    /// Parse; handles -help and -list (print, exit 0) and bad options (print, exit 1).
    void parse(int argc, char** argv);

    bool found(const std::string& name) const;
    std::string value(const std::string& name) const;                ///< "" if absent
    std::vector<std::string> values(const std::string& name) const;  ///< repeatable options
    std::filesystem::path caseDir() const;                           ///< absolute
    const std::string& program() const { return program_; }
    const std::string& commandLine() const { return commandLine_; }  ///< as typed, for the log

    void printUsage(std::ostream& os) const;

private:
    std::string program_;
    std::string description_;
    boost::program_options::options_description options_;
    boost::program_options::variables_map values_;
    std::string commandLine_;
};

/// Print the OpenFOAM-style log header: banner, Build, Exec, Date, Time, Host, PID, Case, nProcs
/// (OpenMP threads).
void printHeader(std::ostream& os, const CommandLine& args);

/// Run an application body: sets the program name, catches era::Error (message to stderr, status
/// 1) and any other exception (reported as an internal error, status 2). Returns the exit status.
int runApplication(const std::string& program, const std::function<int()>& body);

}  // namespace era
