// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Particle fields in a time directory, one FoamFile-headed list per field and set:
///
///       <time>/particles/particleSets          dictionary: dimension, sets in order, fields
///       <time>/particles/<set>/x               vectorField (always 3 components on disk)
///       <time>/particles/<set>/rho             scalarField
///       <time>/particles/<set>/id              labelField
///       <time>/particles/<set>/S               tensorField (9 components on disk)
///
///   `particleSets` makes the directory self-describing:
///
///       dimension   2;
///       geometry    planar;                  // planar | axisymmetric (2D only); optional
///       sets
///       {
///           liner  { material copper; size 1200; }
///           plate  { material steel4340; size 800; }
///       }
///       fields
///       {
///           x   { type vector; dimensions [0 1 0 0 0 0 0]; }
///           rho { type scalar; dimensions [1 -3 0 0 0 0 0]; }
///       }
///
///   Body format: ascii (OpenFOAM layout: count, '(', one value per line, ')') or binary (count and
///   parentheses in ascii, raw little-endian doubles / int32 labels between, header
///   `arch "LSB;label=32;scalar=64"`). The reader accepts both, with or without a count, checks
///   the count against the set size and the `class` against the field type, and reports a
///   truncated or garbled file with its path and line. Lists are always written multi-line (also
///   short ones, which OpenFOAM puts on one line, `3(1 2 3)`; both are read), followed by two blank
///   lines and the closing rule. Binary labels are int32: a label that does not fit is an Error
///   (write ascii). `arch` label=64 and scalar=32, and MSB byte order, are read too.
///
///   Vectors on disk have 3 components and tensors 9 (row-major), padded with zeros for D < 3;
///   reading a non-zero padding component is an Error (the particle is out of plane).

#include "core/Dictionary.hpp"
#include "particles/ParticleStore.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace era {

enum class WriteFormat { ascii, binary };

struct FieldWriteOptions {
    WriteFormat format = WriteFormat::binary;
    int precision = 8;  ///< significant digits in ascii
    std::string location;  ///< header location, e.g. "0.001" (the time name)
};

/// What `particleSets` says, read without touching a store.
struct ParticleSetsInfo {
    int dimension = 0;
    std::string geometry;  ///< empty, "planar" or "axisymmetric"
    std::vector<ParticleSet> sets;  ///< begin/end filled in file order
    std::vector<FieldInfo> fields;
};

ParticleSetsInfo readParticleSetsInfo(const std::filesystem::path& timeDir);

/// Write every field with `write == true` of every set into `timeDir/particles/`.
template <int D>
void writeParticleFields(const std::filesystem::path& timeDir, const ParticleStore<D>& store,
                         const FieldWriteOptions& options, const std::string& geometry = {});

/// Read a time directory into `store`. The store must be empty of particles and sets; fields already
/// registered are filled (Error if a file is missing for one of them unless `optional` names it, or
/// the field is registered with write == false and absent from `particleSets`: it stays zero);
/// fields present on disk and not yet registered are registered with the dimensions from
/// `particleSets`. A registered field whose type or dimensions differ from `particleSets`, and a
/// dimension mismatch between the case and D, are Errors. `<name>.gz` is read when `<name>` is absent.
/// Binary bodies are streamed from the file (no file-sized buffer); ascii ones are read whole.
template <int D>
void readParticleFields(const std::filesystem::path& timeDir, ParticleStore<D>& store,
                        const std::vector<std::string>& optional = {});

}  // namespace era
