// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   `vtk`: ParaView output of every particle set through io's `writeVtkSet`:
///
///       <case>/VTK/<set>/<set>_<index>.vtp     index zero-padded to 6 digits
///       <case>/VTK/<caseName>.pvd              one named part per set, kept up to date
///
///   `index` counts this case's vtk writes: it starts after the entries already in the `.pvd`
///   (the number of distinct times, or one past the highest `_<index>` in their file names,
///   whichever is larger), so a restarted run continues the series. At the first write of a run
///   the `.pvd` loses every entry later than the start time (those belong to the run being
///   replaced); then each write adds one entry per set. A time already in the `.pvd` keeps its
///   index (its files are overwritten), so writing the same time twice does not grow the series.
///   In post-processing (sphPostProcess -func vtk) the `.pvd` is not truncated: entries of the
///   processed times are replaced and the others kept.
///
///   The sets are written in parallel, one a thread. `compression` trades the write's time against
///   the files' size (docs/performance.md, "Output": lz4 costs about what no compression costs,
///   zlib several times more, for files a few tens of per cent smaller).
///
///   sphSolve adds one `vtk` function object implicitly (named `vtk`) unless the case defines
///   one; `sphPostProcess -func vtk` runs it on stored times.
///
/// Usage
///   vtk
///   {
///       type            vtk;
///       format          binary;        // binary (appended raw) | ascii; default binary
///       compression     lz4;           // of binary: lz4 | zlib | none; default lz4
///       writeControl    writeTime;     // default writeTime (with the time directories)
///   }

#include "io/PvdCollection.hpp"
#include "io/VtkWriter.hpp"
#include "postProcessing/FunctionObject.hpp"

#include <memory>
#include <string>

namespace era {

template <int D>
class VtkOutput : public FunctionObject<D> {
public:
    VtkOutput(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    /// `<set>/<set>_<index>.vtp`, relative to the VTK directory.
    static std::string fileName(const std::string& set, long long index);

protected:
    void execute(const ParticleStore<D>& store, double time) override;

private:
    void openCollection();
    long long indexFor(double time);

    VtkWriteOptions options_;
    std::unique_ptr<PvdCollection> pvd_;
    long long nextIndex_ = 0;
};

}  // namespace era
