// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   ParaView output of particles with VTK's own XML writer (vtkXMLPolyDataWriter): one `.vtp`
///   per particle set and write time, holding the points, one vertex cell per particle, every
///   field with `write == true` as point data (vectors padded to 3 components, tensors as 9), and
///   the time as `TimeValue` field data. Binary appended raw, LZ4-compressed, with UInt64 headers
///   by default; zlib, uncompressed, or ascii on request (case-workflow.md section 4). The position field `x` gives the
///   points and is not repeated as point data; labels are written as Int64.
///
///   Files: `VTK/<set>/<set>_<index>.vtp` with a zero-padded write index, and a `.pvd` collection
///   `VTK/<case>.pvd` with one named part per set (see PvdCollection).

#include "particles/ParticleStore.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace era {

/// How the appended binary data are compressed (vtkXMLWriter's compressors; ParaView and
/// vtkXMLPolyDataReader read all three; docs/performance.md, "Output", has the measured costs).
enum class VtkCompression { lz4, zlib, none };

/// The keywords of VtkCompression, in its order: lz4, zlib, none.
const std::vector<std::string>& vtkCompressionNames();

struct VtkWriteOptions {
    bool ascii = false;
    /// lz4 at its default acceleration (VTK level 9); zlib at level 1. Ignored for ascii.
    VtkCompression compression = VtkCompression::lz4;
};

/// `vtkDir/<set>/<set>_<index>.vtp`, the index zero-padded to 6 digits (`plate/plate_000012.vtp`).
std::filesystem::path vtkSetFile(const std::filesystem::path& vtkDir, const std::string& setName, long index);

/// Write one set to `file` (parent directories created; written to a temporary name and renamed).
/// Error naming the file if VTK fails.
template <int D>
void writeVtkSet(const std::filesystem::path& file, const ParticleStore<D>& store, const ParticleSet& set,
                 double time, const VtkWriteOptions& options = {});

}  // namespace era
