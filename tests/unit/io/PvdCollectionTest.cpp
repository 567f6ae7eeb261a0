// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/PvdCollection.hpp"

#include "IoTestSupport.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

using namespace era;
using era::test::ScratchDir;
namespace fs = std::filesystem;

TEST(PvdCollection, addWritesAnOrderedCollection) {
    ScratchDir scratch;
    const fs::path file = scratch / "VTK" / "impact.pvd";
    PvdCollection pvd(file);
    EXPECT_TRUE(pvd.dataSets().empty());
    pvd.add(0, "liner", "liner/liner_000000.vtp");
    pvd.add(0, "plate", scratch / "VTK" / "plate" / "plate_000000.vtp");  // absolute: made relative
    pvd.add(2.5e-6, "liner", "liner/liner_000001.vtp");
    pvd.add(2.5e-6, "plate", "plate/plate_000001.vtp");
    ASSERT_TRUE(fs::exists(file));  // written after every addition

    const std::string text = era::test::readText(file);
    EXPECT_EQ(text,
              "<?xml version=\"1.0\"?>\n"
              "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
              "  <Collection>\n"
              "    <DataSet timestep=\"0\" part=\"0\" name=\"liner\" file=\"liner/liner_000000.vtp\"/>\n"
              "    <DataSet timestep=\"0\" part=\"1\" name=\"plate\" file=\"plate/plate_000000.vtp\"/>\n"
              "    <DataSet timestep=\"2.5e-06\" part=\"0\" name=\"liner\" file=\"liner/liner_000001.vtp\"/>\n"
              "    <DataSet timestep=\"2.5e-06\" part=\"1\" name=\"plate\" file=\"plate/plate_000001.vtp\"/>\n"
              "  </Collection>\n"
              "</VTKFile>\n");
    // No temporary left next to it.
    std::vector<std::string> entries;
    for (const auto& e : fs::directory_iterator(file.parent_path())) entries.push_back(e.path().filename().string());
    EXPECT_EQ(entries, std::vector<std::string>{"impact.pvd"});
}

TEST(PvdCollection, reopenTruncateAndReplace) {
    ScratchDir scratch;
    const fs::path file = scratch / "run.pvd";
    {
        PvdCollection pvd(file);
        for (int k = 0; k < 5; ++k) {
            pvd.add(0.1 * k, "fluid", "fluid/fluid_00000" + std::to_string(k) + ".vtp");
            pvd.add(0.1 * k, "walls", "walls/walls_00000" + std::to_string(k) + ".vtp");
        }
    }
    PvdCollection pvd(file);
    ASSERT_EQ(pvd.dataSets().size(), 10u);
    EXPECT_DOUBLE_EQ(pvd.dataSets()[9].time, 0.4);  // shortest round-trip text reads back exactly
    EXPECT_EQ(pvd.dataSets()[9].time, 0.1 * 4);
    EXPECT_EQ(pvd.dataSets()[9].name, "walls");
    EXPECT_EQ(pvd.dataSets()[9].part, 1);
    EXPECT_EQ(pvd.dataSets()[9].file, "walls/walls_000004.vtp");

    // Restart from 0.2: later entries go (and the file is rewritten at once).
    pvd.truncateAfter(0.1 * 2);
    ASSERT_EQ(pvd.dataSets().size(), 6u);
    EXPECT_EQ(PvdCollection(file).dataSets().size(), 6u);

    // Same time and name replaces; a new time appends after the existing ones.
    pvd.add(0.2, "fluid", "fluid/fluid_000002b.vtp");
    pvd.add(0.25, "fluid", "fluid/fluid_000005.vtp");
    pvd.add(0.25, "walls", "walls/walls_000005.vtp");
    const PvdCollection back(file);
    ASSERT_EQ(back.dataSets().size(), 8u);
    EXPECT_EQ(back.dataSets()[4].file, "fluid/fluid_000002b.vtp");
    EXPECT_EQ(back.dataSets()[4].part, 0);
    EXPECT_DOUBLE_EQ(back.dataSets()[6].time, 0.25);
    EXPECT_EQ(back.dataSets()[7].name, "walls");
    EXPECT_EQ(back.dataSets()[7].part, 1);

    pvd.truncateAfter(-1);
    EXPECT_TRUE(PvdCollection(file).dataSets().empty());
}

TEST(PvdCollection, readsForeignLayoutAndEscapes) {
    ScratchDir scratch;
    const fs::path file = scratch / "other.pvd";
    era::test::writeText(file,
                         "<?xml version='1.0'?>\n<VTKFile byte_order='LittleEndian' type='Collection'\n"
                         "         version='0.1'>\n<Collection>\n"
                         "<DataSet part='0' file='a&amp;b/p_0.vtp' timestep='1e-3' name='a&amp;b'/>\n"
                         "<DataSet timestep=\"2e-3\" group=\"\" part=\"0\" file=\"a&amp;b/p_1.vtp\" name=\"a&amp;b\">"
                         "</DataSet>\n"
                         "</Collection>\n</VTKFile>\n");
    PvdCollection pvd(file);
    ASSERT_EQ(pvd.dataSets().size(), 2u);
    EXPECT_DOUBLE_EQ(pvd.dataSets()[0].time, 1e-3);
    EXPECT_EQ(pvd.dataSets()[0].name, "a&b");
    EXPECT_EQ(pvd.dataSets()[1].file, "a&b/p_1.vtp");
    pvd.write();
    const std::string text = era::test::readText(file);
    EXPECT_NE(text.find("name=\"a&amp;b\" file=\"a&amp;b/p_1.vtp\""), std::string::npos) << text;
}

TEST(PvdCollection, notACollectionIsAnErrorNamingTheFile) {
    ScratchDir scratch;
    const fs::path file = scratch / "wrong.pvd";
    era::test::writeText(file, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\">\n</VTKFile>\n");
    try {
        PvdCollection pvd(file);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find(file.string()), std::string::npos) << e.what();
        EXPECT_NE(e.message().find("not a VTK Collection"), std::string::npos) << e.what();
        EXPECT_EQ(e.where().line, 2);
    }
    era::test::writeText(file, "just some text\n");
    EXPECT_THROW(PvdCollection{file}, Error);

    era::test::writeText(file, "<VTKFile type=\"Collection\">\n<Collection>\n<DataSet timestep=\"abc\" file=\"x\"/>\n");
    try {
        PvdCollection pvd(file);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("timestep"), std::string::npos) << e.what();
        EXPECT_EQ(e.where().line, 3);
        EXPECT_EQ(e.where().file, file.string());
    }
}
