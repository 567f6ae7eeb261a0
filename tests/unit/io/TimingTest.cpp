// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/ParticleFieldIO.hpp"
#include "io/VtkWriter.hpp"

#include "IoTestSupport.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

using namespace era;
using era::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

ParticleStore<2> millionParticles() {
    ParticleStore<2> store;
    auto& x = store.addVectorField("x", Dimensions::length());
    auto& v = store.addVectorField("v", Dimensions::velocity());
    auto& m = store.addScalarField("m", Dimensions::mass());
    auto& rho = store.addScalarField("rho", Dimensions::density());
    auto& e = store.addScalarField("e", Dimensions::specificEnergy());
    auto& h = store.addScalarField("h", Dimensions::length());
    auto& id = store.addLabelField("id");
    store.addSet("plate", "steel4340", 1'000'000);
    for (std::size_t i = 0; i < 1'000'000; ++i) {
        const double s = 1e-3 * static_cast<double>(i % 1000) + 1.234567891e-9 * static_cast<double>(i);
        x[i] << s, 0.5 * s + 1e-4;
        v[i] << -300.123456789 + 1e-3 * s, 17.5 * s;
        m[i] = 7.85e-6 * (1 + 1e-7 * static_cast<double>(i));
        rho[i] = 7850 + s;
        e[i] = 1e5 * s;
        h[i] = 1.3e-3;
        id[i] = static_cast<std::int64_t>(i);
    }
    return store;
}

}  // namespace

TEST(ParticleFieldIOTiming, millionParticles2DBinary) {
    ScratchDir scratch;
    const ParticleStore<2> store = millionParticles();

    auto t0 = std::chrono::steady_clock::now();
    writeParticleFields(scratch / "0.001", store, FieldWriteOptions{});
    const double write = secondsSince(t0);

    t0 = std::chrono::steady_clock::now();
    ParticleStore<2> back;
    readParticleFields(scratch / "0.001", back);
    const double read = secondsSince(t0);

    std::cout << "[ timing ] 1e6 2D particles (x v m rho e h id), binary: write " << write << " s, read " << read
              << " s\n";
    ASSERT_EQ(back.size(), 1'000'000);
    EXPECT_EQ(back.vector("x")[999'999], store.vector("x")[999'999]);
    EXPECT_EQ(back.vector("v")[123'456], store.vector("v")[123'456]);
    EXPECT_EQ(back.scalar("rho"), store.scalar("rho"));
    EXPECT_EQ(back.label("id"), store.label("id"));
    EXPECT_LT(write + read, 10.0);

    t0 = std::chrono::steady_clock::now();
    writeVtkSet(scratch / "VTK" / "plate_000000.vtp", store, store.sets()[0], 0.001);
    const double vtk = secondsSince(t0);
    std::cout << "[ timing ] 1e6 2D particles, VTK .vtp appended raw + zlib: write " << vtk << " s ("
              << fs::file_size(scratch / "VTK" / "plate_000000.vtp") / 1e6 << " MB)\n";
    EXPECT_LT(vtk, 20.0);
}

TEST(ParticleFieldIOTiming, millionVectorsAscii) {
    ScratchDir scratch;
    ParticleStore<3> store;
    auto& x = store.addVectorField("x", Dimensions::length());
    store.addSet("block", "copper", 1'000'000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] << 1e-3 * double(i % 100), 1e-3 * double(i / 100 % 100), -1e-5 * double(i);
    FieldWriteOptions options;
    options.format = WriteFormat::ascii;
    options.precision = 10;

    auto t0 = std::chrono::steady_clock::now();
    writeParticleFields(scratch / "0", store, options);
    const double write = secondsSince(t0);
    t0 = std::chrono::steady_clock::now();
    ParticleStore<3> back;
    readParticleFields(scratch / "0", back);
    const double read = secondsSince(t0);
    std::cout << "[ timing ] 1e6 3D vectors, ascii: write " << write << " s, read " << read << " s\n";
    ASSERT_EQ(back.size(), 1'000'000);
    EXPECT_NEAR(back.vector("x")[777'777][2], -7.77777, 1e-9);
    EXPECT_LT(read, 5.0);  // typically ~0.2 s; generous for a loaded machine
}
