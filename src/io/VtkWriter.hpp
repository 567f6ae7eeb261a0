// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   ParaView output of particles with VTK's own XML writer (vtkXMLPolyDataWriter): one `.vtp`
///   per particle set and write time, holding the points, one vertex cell per particle, every
///   field with `write == true` as point data (vectors padded to 3 components, tensors as 9), and
///   the time as `TimeValue` field data. Binary appended raw + zlib with UInt64 headers by
///   default, ascii on request (case-workflow.md section 4).
///
///   Files: `VTK/<set>/<set>_<index>.vtp` with a zero-padded write index, and a `.pvd` collection
///   `VTK/<case>.pvd` with one named part per set (see PvdCollection).

#include "particles/ParticleStore.hpp"

#include <filesystem>
#include <string>

namespace era {

struct VtkWriteOptions {
    bool ascii = false;
    bool compress = true;  ///< zlib (ignored for ascii)
};

/// Write one set to `file` (parent directories created; written to a temporary name and renamed).
/// Error naming the file if VTK fails.
template <int D>
void writeVtkSet(const std::filesystem::path& file, const ParticleStore<D>& store, const ParticleSet& set,
                 double time, const VtkWriteOptions& options = {});

}  // namespace era
