// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   A directory written under a temporary name and renamed into place only when complete, so an
///   interrupted run never leaves a half-written time directory that a restart would read
///   (and never destroys a complete one it replaces before the new one is complete).
///
///   Temporary names start with '.' and end with ".writing" (`.0.005.writing`); `CaseLayout`
///   never lists them. `commit()` fsyncs the new files (four at a time) and directories, then
///   renames it into place; an existing target is exchanged with it in one atomic step (renameat2
///   RENAME_EXCHANGE, Linux 3.15+) and the old one, now under the temporary name, is removed. At
///   no moment is the name missing or half-written.
///
/// Usage
///   AtomicDirectory dir(caseDir / "0.005");
///   writeParticleFields(dir.path(), store, options);   // write into dir.path()
///   dir.commit();                                       // without commit, the destructor removes it

#include <filesystem>
#include <string>
#include <vector>

namespace era {

class AtomicDirectory {
public:
    explicit AtomicDirectory(const std::filesystem::path& target);
    ~AtomicDirectory();
    AtomicDirectory(const AtomicDirectory&) = delete;
    AtomicDirectory& operator=(const AtomicDirectory&) = delete;

    /// Where to write now (the temporary directory).
    const std::filesystem::path& path() const { return temporary_; }
    const std::filesystem::path& target() const { return target_; }
    void commit();

    /// Write `content` to `file` atomically (temporary file in the same directory, then rename).
    static void writeFile(const std::filesystem::path& file, const std::string& content);

    /// Remove the temporary directories (`.<name>.writing`) that a killed run left in `parent`;
    /// returns their names.
    static std::vector<std::string> removeLeftovers(const std::filesystem::path& parent);

private:
    std::filesystem::path target_;
    std::filesystem::path temporary_;
    bool committed_ = false;
};

}  // namespace era
