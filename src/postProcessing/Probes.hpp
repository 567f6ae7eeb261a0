// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   `probes`: time histories of particle fields at fixed points. Each sample takes, for every
///   probe, the value of the particle nearest to it (`interpolation nearest`, the only scheme so
///   far). A probe whose nearest particle is farther than `maxDistance` (default 2 h of that
///   nearest particle, so a probe outside the body or in a void is caught) is "Not Found": it is
///   written as -1e+300 (OpenFOAM's -vGreat; vectors as (-1e+300 -1e+300 -1e+300)), flagged
///   `# Not Found` in the file header (state at the first sample) and reported by one warning at
///   the first sample.
///
///   Output: one file per field, named after the field, no extension, in
///   postProcessing/<name>/<startTime>/, in OpenFOAM v1912's probes layout (case-workflow.md
///   section 2.6), with w = writePrecision + 7:
///
///       # Probe 0 (0.05 0.05 0)
///       # Probe 1 (5 5 5)  # Not Found
///       #       Probe             0             1
///       #        Time
///             0.005          1001       -1e+300
///
///   i.e. `#` + the word right-aligned in w-1 columns, then ' ' + each value right-aligned in w
///   columns (numbers in C++ general format with writePrecision digits). A vector is written
///   `(x y z)` (always 3 components) with only its '(' padded to w, exactly as v1912 does. Each
///   row is flushed, so a killed run keeps its history. Files are truncated when first opened
///   by a run; a restart writes into its own <startTime> folder.
///
///   Cost: the nearest particle is searched by brute force over the whole store at every sample,
///   O(probes x particles), with OpenMP over particles (per-thread minimum, ties to the lowest
///   index, so the result does not depend on the thread count). Fine for a handful of probes; a
///   grid search replaces it when the neighbours library provides one.
///
/// Usage
///   gauges
///   {
///       type            probes;
///       fields          (p rho v);            // scalar or vector particle fields
///       probeLocations  ((0 0 0) (10 2 0)) [mm];   // unit optional (before or after), default m
///       interpolation   nearest;              // default
///       maxDistance     1 [mm];               // default 2 h of the nearest particle
///       writeControl    timeStep;
///       writeInterval   10;
///   }
///
/// References
///   OpenFOAM v1912 src/sampling/probes/probes.C, probesTemplates.C (file layout).

#include "postProcessing/FunctionObject.hpp"

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace era {

/// Result of a nearest-particle search.
struct NearestParticle {
    Index index = -1;                                   ///< -1 if there are no particles
    Real distance = std::numeric_limits<Real>::infinity();
};

/// The particle of `x` nearest to `p`, brute force over all of `x` (OpenMP for large arrays);
/// among equally near particles the lowest index is returned.
template <int D>
NearestParticle nearestParticle(const std::vector<typename Dim<D>::Vector>& x, const typename Dim<D>::Vector& p);

template <int D>
class Probes : public FunctionObject<D> {
public:
    Probes(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    const std::vector<Vector3>& locations() const { return locations_; }
    const std::vector<std::string>& fieldNames() const { return fieldNames_; }

protected:
    void prepare(const ParticleStore<D>& store) override;
    void execute(const ParticleStore<D>& store, double time) override;

private:
    void openFiles(const std::vector<char>& found);

    std::vector<std::string> fieldNames_;
    std::vector<FieldType> fieldTypes_;
    SourceLocation fieldsWhere_;
    std::vector<Vector3> locations_;
    Real maxDistance_ = -1;  ///< < 0: 2 h of the nearest particle
    std::vector<std::unique_ptr<std::ofstream>> files_;
};

}  // namespace era
