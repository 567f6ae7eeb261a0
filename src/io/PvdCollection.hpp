// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The `.pvd` collection file ParaView opens for a time series (case-workflow.md section 4.3):
///   `<DataSet timestep=".." part="k" name="<set>" file="<relative path>"/>` per set and time.
///   VTK 9.1 has no PVD writer, so this class writes the small XML file itself, atomically, after
///   every addition. An existing `.pvd` is read back so that a restarted run extends it;
///   `truncateAfter(t)` drops entries later than the restart time.

#include <filesystem>
#include <string>
#include <vector>

namespace era {

class PvdCollection {
public:
    struct DataSet {
        double time = 0;
        int part = 0;
        std::string name;
        std::string file;  ///< relative to the .pvd's directory
    };

    /// Open `file`; reads existing entries if it exists (Error naming the file if unparseable).
    explicit PvdCollection(const std::filesystem::path& file);

    /// Remove every entry with time > t (plus a relative tolerance of 1e-12).
    void truncateAfter(double t);
    /// Add or replace (same time and name) an entry; `path` may be absolute or relative to the pvd.
    void add(double time, const std::string& name, const std::filesystem::path& path);
    /// Rewrite the file atomically.
    void write() const;

    const std::vector<DataSet>& dataSets() const { return dataSets_; }
    const std::filesystem::path& file() const { return file_; }

private:
    int partOf(const std::string& name);
    std::filesystem::path file_;
    std::vector<DataSet> dataSets_;
    std::vector<std::string> partNames_;
};

}  // namespace era
