// SPDX-License-Identifier: GPL-3.0-or-later
// The output written by two OpenMP threads at once (ctest runs the unit tests with one): the
// field files of a time directory (one file a thread), its parallel fsync, and several VTK
// writers at once (VtkOutput writes one set a thread), each read back bit for bit.
#include "io/AtomicDirectory.hpp"
#include "io/ParticleFieldIO.hpp"
#include "io/VtkWriter.hpp"

#include "IoTestSupport.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

using namespace era;
using era::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

/// Two OpenMP threads for the scope of the test.
class TwoThreads {
public:
    TwoThreads() : before_(omp_get_max_threads()) { omp_set_num_threads(2); }
    ~TwoThreads() { omp_set_num_threads(before_); }

private:
    int before_;
};

}  // namespace

TEST(ParallelWrite, timeDirectoryOnTwoThreadsReadsBackExactly) {
    TwoThreads threads;
    ScratchDir scratch;
    const auto store = era::test::makeStore<2>(70000, 90000, 5);
    AtomicDirectory dir(scratch / "0.5");
    writeParticleFields(dir.path(), store, FieldWriteOptions{});
    dir.commit();
    EXPECT_FALSE(fs::exists(scratch / ".0.5.writing"));

    ParticleStore<2> back;
    readParticleFields(scratch / "0.5", back);
    ASSERT_EQ(back.size(), store.size());
    for (const char* f : {"m", "rho", "e", "h"}) EXPECT_EQ(back.scalar(f), store.scalar(f)) << f;
    EXPECT_EQ(back.vector("x"), store.vector("x"));
    EXPECT_EQ(back.vector("v"), store.vector("v"));
    EXPECT_EQ(back.tensor("S"), store.tensor("S"));
    EXPECT_EQ(back.label("id"), store.label("id"));
    // no temporary file is left beside the fields
    for (const auto& e : fs::recursive_directory_iterator(scratch / "0.5"))
        EXPECT_EQ(e.path().filename().string().find(".writing"), std::string::npos) << e.path();
}

TEST(ParallelWrite, failingFileIsReportedAndNothingHalfWritten) {
    TwoThreads threads;
    ScratchDir scratch;
    const auto store = era::test::makeStore<2>(100, 100, 6);
    // a directory where the file `plate/rho` must go: that file cannot be written
    fs::create_directories(scratch / "t" / "particles" / "plate" / "rho" / "x");
    try {
        writeParticleFields(scratch / "t", store, FieldWriteOptions{});
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("rho"), std::string::npos) << e.what();
    }
    for (const auto& e : fs::recursive_directory_iterator(scratch / "t"))
        EXPECT_EQ(e.path().filename().string().find(".writing"), std::string::npos) << e.path();
}

TEST(ParallelWrite, severalVtkWritersAtOnceReadBackExactly) {
    TwoThreads threads;
    ScratchDir scratch;
    const auto store = era::test::makeStore<3>(80000, 120000, 7);
    const std::vector<VtkCompression> compressions{VtkCompression::lz4, VtkCompression::zlib, VtkCompression::none};
    const auto files = static_cast<int>(2 * compressions.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (int k = 0; k < files; ++k) {
        VtkWriteOptions options;
        options.compression = compressions[static_cast<std::size_t>(k / 2)];
        const ParticleSet& set = store.sets()[static_cast<std::size_t>(k % 2)];
        writeVtkSet(scratch / (std::to_string(k) + ".vtp"), store, set, 1.0, options);
    }
    for (int k = 0; k < files; ++k) {
        const ParticleSet& set = store.sets()[static_cast<std::size_t>(k % 2)];
        vtkNew<vtkXMLPolyDataReader> reader;
        reader->SetFileName((scratch / (std::to_string(k) + ".vtp")).c_str());
        reader->Update();
        vtkPolyData* pd = reader->GetOutput();
        ASSERT_EQ(pd->GetNumberOfPoints(), set.size()) << k;
        vtkDataArray* S = pd->GetPointData()->GetArray("S");
        vtkDataArray* rho = pd->GetPointData()->GetArray("rho");
        ASSERT_NE(S, nullptr);
        ASSERT_NE(rho, nullptr);
        std::size_t mismatches = 0;
        for (vtkIdType i = 0; i < set.size(); ++i) {
            const auto j = static_cast<std::size_t>(set.begin + i);
            if (rho->GetComponent(i, 0) != store.scalar("rho")[j]) ++mismatches;
            for (int c = 0; c < 9; ++c)
                if (S->GetComponent(i, c) != store.tensor("S")[j](c / 3, c % 3)) ++mismatches;
            double p[3];
            pd->GetPoint(i, p);
            for (int c = 0; c < 3; ++c)
                if (p[c] != store.vector("x")[j][c]) ++mismatches;
        }
        EXPECT_EQ(mismatches, 0u) << "file " << k;
    }
}
