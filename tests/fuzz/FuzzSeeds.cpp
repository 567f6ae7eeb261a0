// SPDX-License-Identifier: GPL-3.0-or-later
// Seed corpus of the particle-field fuzz target: valid time directories as eraCaseSetup and
// sphSolve write them (1D, 2D planar and axisymmetric, 3D; ascii and binary; an empty set), each
// packed into one input (FuzzInput.hpp).
//   fuzzParticleFieldSeeds DIR    writes DIR/<name> for each seed
#include "FuzzInput.hpp"

#include "io/ParticleFieldIO.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

using namespace era;
namespace fs = std::filesystem;

namespace {

template <int D>
ParticleStore<D> sample(Index first, Index second) {
    ParticleStore<D> store;
    auto& x = store.addVectorField("x", Dimensions::length());
    auto& v = store.addVectorField("v", Dimensions::velocity());
    auto& rho = store.addScalarField("rho", Dimensions::density());
    auto& id = store.addLabelField("id");
    auto& S = store.addTensorField("S", Dimensions::pressure());
    store.addSet("plate", "steel4340", first);
    store.addSet("charge", "compositionB", second);
    for (Index i = 0; i < store.size(); ++i) {
        x[i] = Dim<D>::Vector::Constant(1e-3 * static_cast<Real>(i + 1));
        v[i] = Dim<D>::Vector::Constant(-2.5 * static_cast<Real>(i));
        rho[i] = 7830 - static_cast<Real>(i);
        id[i] = i;
        S[i] = Dim<D>::Tensor::Identity() * 1e8 * static_cast<Real>(i);
    }
    return store;
}

template <int D>
void seed(const fs::path& out, const std::string& name, Index first, Index second, WriteFormat format,
          const std::string& geometry = {}) {
    const fs::path timeDir = fs::temp_directory_path() / ("eraFuzzSeeds." + std::to_string(::getpid())) / "0";
    fs::remove_all(timeDir.parent_path());
    FieldWriteOptions options;
    options.format = format;
    options.precision = 17;
    options.location = "0";
    writeParticleFields(timeDir, sample<D>(first, second), options, geometry);
    std::ofstream(out / name, std::ios::binary) << readFuzzTimeDirectory(timeDir);
    fs::remove_all(timeDir.parent_path());
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "Usage: fuzzParticleFieldSeeds DIR\n";
        return 1;
    }
    const fs::path out = argv[1];
    fs::create_directories(out);
    for (WriteFormat format : {WriteFormat::ascii, WriteFormat::binary}) {
        const std::string f = format == WriteFormat::ascii ? "ascii" : "binary";
        seed<1>(out, "oneD." + f, 3, 2, format);
        seed<2>(out, "twoD." + f, 2, 3, format, "planar");
        seed<2>(out, "axisymmetric." + f, 1, 1, format, "axisymmetric");
        seed<3>(out, "threeD." + f, 2, 2, format);
        seed<3>(out, "emptySet." + f, 0, 2, format);
    }
    return 0;
}
