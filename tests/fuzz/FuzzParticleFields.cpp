// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: reading a time directory's particle fields (particleSets, then every field
// file: FoamFile header, ascii or binary list, arch, counts; ParticleFieldIO, FoamListReader,
// FoamBinaryDecoder) as sphSolve reads its start time. Any input must either read or raise
// era::Error; anything else (a crash, a sanitizer report, another exception, a hang) is a finding.
//
// An input is a time directory in one buffer (FuzzInput.hpp): the `particleSets` text, then the
// files of the sets' fields, separated by the line `@@file <set>/<field>`.
#include "FuzzInput.hpp"

#include "core/Error.hpp"
#include "io/ParticleFieldIO.hpp"

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string_view>

using namespace era;
namespace fs = std::filesystem;

namespace {

/// The fields sphSolve registers before it reads a start time (some optional, as there).
template <int D>
void readInto(const fs::path& timeDir) {
    ParticleStore<D> store;
    store.addVectorField("x", Dimensions::length());
    store.addVectorField("v", Dimensions::velocity());
    store.addScalarField("rho", Dimensions::density());
    store.addLabelField("id");
    store.addTensorField("S", Dimensions::pressure());
    readParticleFields(timeDir, store, {"v", "S"});
}

const fs::path& scratch() {
    static const fs::path dir = fs::temp_directory_path() / ("eraFuzzFields." + std::to_string(::getpid()));
    return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const fs::path timeDir = scratch() / "0";
    fs::remove_all(scratch());
    writeFuzzTimeDirectory(std::string_view(reinterpret_cast<const char*>(data), size), timeDir);
    try {
        const ParticleSetsInfo info = readParticleSetsInfo(timeDir);
        switch (info.dimension) {
            case 1: readInto<1>(timeDir); break;
            case 2: readInto<2>(timeDir); break;
            case 3: readInto<3>(timeDir); break;
            default: break;
        }
    } catch (const Error&) {
    }
    return 0;
}
