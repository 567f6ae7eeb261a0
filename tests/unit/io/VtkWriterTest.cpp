// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/VtkWriter.hpp"

#include "IoTestSupport.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkType.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>

using namespace era;
using era::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

struct Range {
    double lo = 1e300, hi = -1e300;
    void add(double v) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
};

template <int D>
void writeAndReadBack(bool ascii, VtkCompression compression) {
    ScratchDir scratch;
    auto store = era::test::makeStore<D>(9, 13, 3);
    store.addScalarField("work", Dimensions::none(), false);  // not for output
    const ParticleSet& set = store.set("plate");              // second set: a range that does not start at 0
    const fs::path file = vtkSetFile(scratch / "VTK", set.name, 12);
    EXPECT_EQ(file, scratch / "VTK" / "plate" / "plate_000012.vtp");
    VtkWriteOptions options;
    options.ascii = ascii;
    options.compression = compression;
    writeVtkSet(file, store, set, 2.5e-5, options);

    ASSERT_TRUE(fs::exists(file));
    std::vector<std::string> entries;
    for (const auto& e : fs::directory_iterator(file.parent_path())) entries.push_back(e.path().filename().string());
    EXPECT_EQ(entries, std::vector<std::string>{"plate_000012.vtp"});  // no temporary left

    const std::string text = era::test::readText(file);
    EXPECT_NE(text.find("header_type=\"UInt64\""), std::string::npos);
    EXPECT_NE(text.find("byte_order=\"LittleEndian\""), std::string::npos);
    if (ascii) {
        EXPECT_NE(text.find("format=\"ascii\""), std::string::npos);
        EXPECT_EQ(text.find("AppendedData"), std::string::npos);
    } else {
        EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
        EXPECT_EQ(text.find("vtkZLibDataCompressor") != std::string::npos, compression == VtkCompression::zlib);
        EXPECT_EQ(text.find("vtkLZ4DataCompressor") != std::string::npos, compression == VtkCompression::lz4);
    }

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* pd = reader->GetOutput();
    const vtkIdType n = set.size();
    ASSERT_EQ(pd->GetNumberOfPoints(), n);
    EXPECT_EQ(pd->GetNumberOfVerts(), n);
    EXPECT_EQ(pd->GetVerts()->GetNumberOfConnectivityIds(), n);
    EXPECT_EQ(pd->GetNumberOfCells(), n);

    // Points are the positions of the set's particles, padded to 3D.
    const auto& x = store.vector("x");
    double worst = 0;
    for (vtkIdType i = 0; i < n; ++i) {
        double p[3];
        pd->GetPoint(i, p);
        for (int k = 0; k < 3; ++k) {
            const double expected = k < D ? x[static_cast<std::size_t>(set.begin + i)][k] : 0.0;
            worst = std::max(worst, std::abs(p[k] - expected));
        }
    }
    EXPECT_LE(worst, ascii ? 1e-12 : 0.0);

    vtkPointData* data = pd->GetPointData();
    std::vector<std::string> names;
    for (int a = 0; a < data->GetNumberOfArrays(); ++a) names.push_back(data->GetArrayName(a));
    EXPECT_EQ(names, (std::vector<std::string>{"v", "m", "rho", "e", "h", "S", "id"}));

    auto expectRange = [&](const char* name, int components, const Range& expected) {
        vtkDataArray* a = data->GetArray(name);
        ASSERT_NE(a, nullptr) << name;
        EXPECT_EQ(a->GetNumberOfComponents(), components) << name;
        EXPECT_EQ(a->GetNumberOfTuples(), n) << name;
        if (components == 1) {
            double range[2];
            a->GetRange(range, 0);
            EXPECT_NEAR(range[0], expected.lo, 1e-12 * std::abs(expected.lo)) << name;
            EXPECT_NEAR(range[1], expected.hi, 1e-12 * std::abs(expected.hi)) << name;
        }
    };
    Range rho, id;
    for (Index i = set.begin; i < set.end; ++i) {
        const auto k = static_cast<std::size_t>(i);
        rho.add(store.scalar("rho")[k]);
        id.add(static_cast<double>(store.label("id")[k]));
    }
    expectRange("rho", 1, rho);
    expectRange("id", 1, id);
    expectRange("v", 3, {});
    expectRange("S", 9, {});
    const int idType = data->GetArray("id")->GetDataType();
    EXPECT_TRUE(idType == VTK_LONG || idType == VTK_LONG_LONG || idType == VTK_ID_TYPE) << idType;
    EXPECT_NE(text.find("type=\"Int64\" Name=\"id\""), std::string::npos);
    EXPECT_NE(text.find("type=\"Float64\" Name=\"rho\""), std::string::npos);
    EXPECT_EQ(data->GetArray("id")->GetDataTypeSize(), 8);
    EXPECT_EQ(data->GetArray("x"), nullptr);     // the points already are the positions
    EXPECT_EQ(data->GetArray("work"), nullptr);  // write == false

    // Component layout of vectors and tensors (row-major, zero padding).
    vtkDataArray* v = data->GetArray("v");
    vtkDataArray* S = data->GetArray("S");
    for (vtkIdType i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(set.begin + i);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(v->GetComponent(i, c), c < D ? store.vector("v")[k][c] : 0.0, 1e-9) << i << "," << c;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(S->GetComponent(i, 3 * r + c), (r < D && c < D) ? store.tensor("S")[k](r, c) : 0.0,
                            1e-3)  // |S| ~ 1e8: 1e-3 is 1e-11 relative
                    << i << "," << r << c;
    }
    EXPECT_EQ(data->GetArray("id")->GetComponent(0, 0), static_cast<double>(store.label("id")[set.begin]));

    vtkDataArray* t = pd->GetFieldData()->GetArray("TimeValue");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->GetNumberOfTuples(), 1);
    EXPECT_DOUBLE_EQ(t->GetComponent(0, 0), 2.5e-5);
}

}  // namespace

TEST(VtkWriter, appendedLz4_2D) { writeAndReadBack<2>(false, VtkCompression::lz4); }
TEST(VtkWriter, appendedLz4_3D) { writeAndReadBack<3>(false, VtkCompression::lz4); }
TEST(VtkWriter, appendedZlib2D) { writeAndReadBack<2>(false, VtkCompression::zlib); }
TEST(VtkWriter, appendedRaw3D) { writeAndReadBack<3>(false, VtkCompression::none); }
TEST(VtkWriter, ascii1D) { writeAndReadBack<1>(true, VtkCompression::zlib); }
TEST(VtkWriter, ascii3D) { writeAndReadBack<3>(true, VtkCompression::none); }

TEST(VtkWriter, compressionNamesFollowTheEnum) {
    EXPECT_EQ(vtkCompressionNames(), (std::vector<std::string>{"lz4", "zlib", "none"}));
    EXPECT_EQ(vtkCompressionNames()[static_cast<std::size_t>(VtkCompression::zlib)], "zlib");
    EXPECT_EQ(VtkWriteOptions{}.compression, VtkCompression::lz4);
}

TEST(VtkWriter, emptySetAndErrors) {
    ScratchDir scratch;
    auto store = era::test::makeStore<2>(0, 3);
    const fs::path file = scratch / "VTK" / "liner" / "liner_000000.vtp";
    writeVtkSet(file, store, store.set("liner"), 0.0);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);

    // A directory where the file should go: VTK cannot write, the Error names the file.
    const fs::path blocked = scratch / "blocked.vtp";
    fs::create_directories(scratch / ".blocked.vtp.writing");
    era::test::writeText(scratch / ".blocked.vtp.writing" / "f", "x");
    try {
        writeVtkSet(blocked, store, store.set("plate"), 0.0);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find(blocked.string()), std::string::npos) << e.what();
    }

    ParticleStore<2> noPositions;
    noPositions.addScalarField("rho", Dimensions::density());
    noPositions.addSet("a", "b", 2);
    EXPECT_THROW(writeVtkSet(scratch / "a.vtp", noPositions, noPositions.set("a"), 0.0), Error);
}

class VtkWriterBlocks : public ::testing::TestWithParam<VtkCompression> {};

TEST_P(VtkWriterBlocks, manyCompressedBlocksReadBackExactly) {
    ScratchDir scratch;
    // v: 720 kB, S: 2.2 MB, several compressed blocks each; 1e5 particles: the copies run in parallel
    auto store = era::test::makeStore<3>(1, 100000, 11);
    const ParticleSet& set = store.set("plate");
    const fs::path file = scratch / "p.vtp";
    VtkWriteOptions options;
    options.compression = GetParam();
    writeVtkSet(file, store, set, 1.0, options);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* pd = reader->GetOutput();
    ASSERT_EQ(pd->GetNumberOfPoints(), set.size());
    vtkDataArray* S = pd->GetPointData()->GetArray("S");
    vtkDataArray* rho = pd->GetPointData()->GetArray("rho");
    ASSERT_NE(S, nullptr);
    ASSERT_NE(rho, nullptr);
    std::size_t mismatches = 0;
    for (vtkIdType i = 0; i < set.size(); ++i) {
        const auto k = static_cast<std::size_t>(set.begin + i);
        if (rho->GetComponent(i, 0) != store.scalar("rho")[k]) ++mismatches;
        for (int c = 0; c < 9; ++c)
            if (S->GetComponent(i, c) != store.tensor("S")[k](c / 3, c % 3)) ++mismatches;
        double p[3];
        pd->GetPoint(i, p);
        for (int c = 0; c < 3; ++c)
            if (p[c] != store.vector("x")[k][c]) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0u);
}

INSTANTIATE_TEST_SUITE_P(VtkWriter, VtkWriterBlocks,
                         ::testing::Values(VtkCompression::lz4, VtkCompression::zlib, VtkCompression::none),
                         [](const auto& info) { return vtkCompressionNames()[static_cast<std::size_t>(info.param)]; });
