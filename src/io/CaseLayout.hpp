// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The directories of a case (case-workflow.md section 2.1): `system/`, `constant/`, the time
///   directories (any directory whose name parses as a number), `postProcessing/`, `VTK/`.
///   Time directories are listed in numerical order. Opening a case that does not exist, or has
///   no `system/controlDict`, is an Error naming the directory.
///
/// Usage
///   CaseLayout layout(caseDir);                       // checks the directory exists
///   for (const TimeDirectory& t : layout.times()) ... // sorted by value
///   fs::path f = layout.system("controlDict");

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace era {

struct TimeDirectory {
    double value = 0;     ///< the number the name parses to
    std::string name;     ///< directory name, e.g. "0", "0.005", "1e-07"
};

class CaseLayout {
public:
    /// `requireControlDict`: fail if system/controlDict is absent (all utilities do).
    explicit CaseLayout(const std::filesystem::path& caseDir, bool requireControlDict = true);

    const std::filesystem::path& root() const { return root_; }  ///< absolute case path
    std::string name() const;                                     ///< last path component
    std::filesystem::path system(const std::string& file = {}) const;
    std::filesystem::path constant(const std::string& file = {}) const;
    std::filesystem::path postProcessing() const { return root_ / "postProcessing"; }
    std::filesystem::path vtk() const { return root_ / "VTK"; }
    std::filesystem::path timePath(const std::string& timeName) const { return root_ / timeName; }

    /// Complete time directories, sorted by value (temporary write directories are skipped).
    std::vector<TimeDirectory> times() const;
    std::optional<TimeDirectory> latestTime() const;
    /// The time directory whose value equals `value` to within a relative 1e-12 (or none).
    std::optional<TimeDirectory> findTime(double value) const;

    /// Path relative to the case, for messages and entry paths (`system/controlDict`).
    std::string relative(const std::filesystem::path& p) const;

    /// True if `name` parses completely as a number (a time directory name).
    static bool isTimeName(const std::string& name, double* value = nullptr);

private:
    std::filesystem::path root_;
};

}  // namespace era
