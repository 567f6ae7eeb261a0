// SPDX-License-Identifier: GPL-3.0-or-later
// vtk: one .vtp per set and write, a .pvd that parses back, restart continuation.

#include "TestCase.hpp"
#include "io/PvdCollection.hpp"
#include "postProcessing/VtkOutput.hpp"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <map>

using namespace era;
using namespace era::testing;

namespace {

ParticleStore<2> twoSets() {
    ParticleStore<2> store;
    store.addVectorField("x", Dimensions::length());
    store.addScalarField("rho", Dimensions::density());
    store.addSet("liner", "copper", 4);
    store.addSet("plate", "steel", 3);
    for (Index i = 0; i < store.size(); ++i) {
        store.vector("x")[i] = Eigen::Vector2d(0.1 * i, 0);
        store.scalar("rho")[i] = 1000 + i;
    }
    return store;
}

std::unique_ptr<FunctionObject<2>> make(const std::string& body, const FunctionObjectContext& context) {
    const Dictionary d = parse("vtk {" + body + "}");
    return FunctionObject<2>::New("vtk", d.subDict("vtk"), context);
}

/// Entries of the .pvd per set name: (time, file) in file order.
std::map<std::string, std::vector<std::pair<double, std::string>>> entries(const fs::path& pvd) {
    std::map<std::string, std::vector<std::pair<double, std::string>>> out;
    PvdCollection collection(pvd);
    for (const auto& d : collection.dataSets()) out[d.name].emplace_back(d.time, d.file);
    return out;
}

vtkIdType pointsIn(const fs::path& vtp, std::string* arrays = nullptr) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(vtp.string().c_str());
    reader->Update();
    vtkPolyData* data = reader->GetOutput();
    if (arrays)
        for (int k = 0; k < data->GetPointData()->GetNumberOfArrays(); ++k)
            *arrays += std::string(data->GetPointData()->GetArrayName(k)) + " ";
    return data->GetNumberOfPoints();
}

}  // namespace

TEST(VtkOutput, WritesOneFilePerSetAndWriteAndAPvdThatParsesBack) {
    TempCase c;
    auto store = twoSets();
    auto fo = make("type vtk; format ascii;", c.context("0"));
    // Default writeControl writeTime: only output times are written.
    const double times[] = {0.1, 0.15, 0.2, 0.3};
    const bool output[] = {true, false, true, true};
    for (int k = 0; k < 4; ++k) fo->step(store, SampleTime{times[k], k + 1, output[k]});

    const fs::path vtk = c.root() / "VTK";
    const fs::path pvd = vtk / (c.layout().name() + ".pvd");
    ASSERT_TRUE(fs::exists(pvd));
    const auto e = entries(pvd);
    ASSERT_EQ(e.size(), 2u);
    const std::map<std::string, Index> sizes{{"liner", 4}, {"plate", 3}};
    for (const auto& [set, n] : sizes) {
        ASSERT_EQ(e.at(set).size(), 3u) << set;
        const double expected[] = {0.1, 0.2, 0.3};
        for (int k = 0; k < 3; ++k) {
            EXPECT_DOUBLE_EQ(e.at(set)[k].first, expected[k]);
            EXPECT_EQ(e.at(set)[k].second, VtkOutput<2>::fileName(set, k));
            const fs::path file = vtk / e.at(set)[k].second;
            ASSERT_TRUE(fs::exists(file)) << file;
            std::string arrays;
            EXPECT_EQ(pointsIn(file, &arrays), n) << file;
            EXPECT_NE(arrays.find("rho"), std::string::npos) << arrays;
        }
        std::size_t vtpCount = 0;
        for (const auto& f : fs::directory_iterator(vtk / set)) vtpCount += f.path().extension() == ".vtp";
        EXPECT_EQ(vtpCount, 3u) << set;
    }
    EXPECT_EQ(VtkOutput<2>::fileName("plate", 12), "plate/plate_000012.vtp");
    EXPECT_NE(readText(vtk / "plate" / "plate_000000.vtp").find("ascii"), std::string::npos);
}

TEST(VtkOutput, RestartTruncatesLaterEntriesAndContinuesNumbering) {
    TempCase c;
    auto store = twoSets();
    {
        auto first = make("type vtk;", c.context("0"));
        for (int k = 1; k <= 4; ++k) first->step(store, SampleTime{0.1 * k, k, true});  // 0.1 ... 0.4
    }
    const fs::path pvd = c.root() / "VTK" / (c.layout().name() + ".pvd");
    ASSERT_EQ(entries(pvd).at("plate").size(), 4u);

    // Restart from 0.2: entries at 0.3 and 0.4 belong to the replaced run.
    auto restarted = make("type vtk;", c.context("0.2"));
    restarted->step(store, SampleTime{0.25, 5, true});
    restarted->step(store, SampleTime{0.3, 6, true});
    auto e = entries(pvd);
    for (const char* set : {"liner", "plate"}) {
        const auto& s = e.at(set);
        ASSERT_EQ(s.size(), 4u) << set;
        const double expected[] = {0.1, 0.2, 0.25, 0.3};
        const long long index[] = {0, 1, 2, 3};
        for (int k = 0; k < 4; ++k) {
            EXPECT_DOUBLE_EQ(s[k].first, expected[k]) << set;
            EXPECT_EQ(s[k].second, VtkOutput<2>::fileName(set, index[k])) << set;
        }
    }
    EXPECT_EQ(pointsIn(c.root() / "VTK" / VtkOutput<2>::fileName("liner", 3)), 4);

    // Post-processing a stored time again: no truncation, the time keeps its file index.
    auto post = make("type vtk;", c.context("0.1", 6, true));
    post->step(store, SampleTime{0.2, 0, true});
    e = entries(pvd);
    ASSERT_EQ(e.at("plate").size(), 4u);
    EXPECT_EQ(e.at("plate")[1].second, VtkOutput<2>::fileName("plate", 1));
    EXPECT_DOUBLE_EQ(e.at("plate")[3].first, 0.3);
    EXPECT_FALSE(fs::exists(c.root() / "VTK" / VtkOutput<2>::fileName("plate", 4)));
}

TEST(VtkOutput, BadFormatIsAnError) {
    TempCase c;
    EXPECT_THROW(make("type vtk; format hdf5;", c.context()), Error);
}
