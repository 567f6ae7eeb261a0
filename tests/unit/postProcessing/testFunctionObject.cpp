// SPDX-License-Identifier: GPL-3.0-or-later
// FunctionObject base (writeControl, output directory, registry) and FunctionObjectList.

#include "TestCase.hpp"

#include <algorithm>

using namespace era;
using namespace era::testing;

namespace {

ParticleStore<2> smallStore() {
    ParticleStore<2> store;
    store.addVectorField("x", Dimensions::length());
    store.addVectorField("v", Dimensions::velocity());
    store.addScalarField("h", Dimensions::length());
    store.addScalarField("m", Dimensions::mass());
    store.addSet("plate", "steel", 2);
    store.scalar("h") = {0.1, 0.1};
    store.scalar("m") = {1, 1};
    return store;
}

std::unique_ptr<FunctionObject<2>> make(const std::string& body, const FunctionObjectContext& context) {
    const Dictionary d = parse("gauge {" + body + "}");
    return FunctionObject<2>::New("gauge", d.subDict("gauge"), context);
}

const std::string probe = "type probes; fields (v); probeLocations ((0 0 0));";

fs::path probeFile(const TempCase& c, const std::string& start = "0") {
    return c.root() / "postProcessing" / "gauge" / start / "v";
}

}  // namespace

TEST(FunctionObject, EveryTypeIsRegisteredForEachDimension) {
    for (const char* type : {"probes", "setAverage", "vtk"}) {
        EXPECT_TRUE(FunctionObject<1>::Registry::contains(type)) << type;
        EXPECT_TRUE(FunctionObject<2>::Registry::contains(type)) << type;
        EXPECT_TRUE(FunctionObject<3>::Registry::contains(type)) << type;
        const auto words = RegistryIndex::instance().words("functionObject");
        EXPECT_NE(std::find(words.begin(), words.end(), type), words.end()) << type;
    }
    TempCase c;
    const Dictionary d = parse("a { type probes; fields (v); probeLocations ((0 0 0)); }");
    EXPECT_EQ(FunctionObject<3>::New("a", d.subDict("a"), c.context())->type(), "probes");
    EXPECT_EQ(FunctionObject<1>::New("a", d.subDict("a"), c.context())->name(), "a");
}

TEST(FunctionObject, UnknownTypeListsTheValidTypes) {
    TempCase c;
    try {
        make("type probe; fields (v);", c.context());
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        const std::string m = e.message();
        EXPECT_NE(m.find("'probe'"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'probes'"), std::string::npos) << m;
        for (const char* t : {"probes", "setAverage", "vtk"}) EXPECT_NE(m.find(t), std::string::npos) << m;
    }
}

TEST(FunctionObject, TimeStepControlWritesEveryNthCall) {
    TempCase c;
    auto store = smallStore();
    auto fo = make(probe + "writeControl timeStep; writeInterval 2;", c.context("0.5"));
    fo->step(store, SampleTime{0.1, 1, false});
    // Nothing written yet, so the output directory does not exist yet.
    EXPECT_FALSE(fs::exists(c.root() / "postProcessing" / "gauge"));
    for (int k = 2; k <= 6; ++k) fo->step(store, SampleTime{0.1 * k, k, true});
    EXPECT_EQ(rowTimes(probeFile(c, "0.5")), (std::vector<double>{0.2, 0.4, 0.6}));
}

TEST(FunctionObject, DefaultControlWritesEveryCall) {
    TempCase c;
    auto store = smallStore();
    auto fo = make(probe, c.context());
    for (int k = 1; k <= 3; ++k) fo->step(store, SampleTime{0.1 * k, k, false});
    EXPECT_EQ(rowTimes(probeFile(c)).size(), 3u);
}

TEST(FunctionObject, RunTimeControlWritesAtTheFirstCallAtOrPastEachMultiple) {
    for (const char* control : {"runTime", "adjustableRunTime", "adjustable"}) {
        TempCase c;
        auto store = smallStore();
        auto fo = make(probe + "writeControl " + control + "; writeInterval 0.1;", c.context());
        for (int k = 0; k <= 11; ++k) fo->step(store, SampleTime{0.03 * k, k, false});  // 0 ... 0.33
        const auto t = rowTimes(probeFile(c));
        ASSERT_EQ(t.size(), 4u) << control;
        EXPECT_DOUBLE_EQ(t[0], 0.0);
        EXPECT_DOUBLE_EQ(t[1], 0.12);
        EXPECT_DOUBLE_EQ(t[2], 0.21);
        EXPECT_DOUBLE_EQ(t[3], 0.3);  // 0.03*10 = 0.30000000000000004, 3 steps of 0.1 summed would be 0.3
    }
    // A time a hair below a multiple (rounding of a sum of steps) counts as on it.
    TempCase c;
    auto store = smallStore();
    auto fo = make(probe + "writeControl runTime; writeInterval 0.1;", c.context());
    double t = 0;
    fo->step(store, SampleTime{t, 0, false});
    for (int k = 1; k <= 10; ++k) {
        t += 0.01;  // 10 steps of 0.01 sum to 0.09999999999999999
        fo->step(store, SampleTime{t, k, false});
    }
    EXPECT_EQ(rowTimes(probeFile(c)).size(), 2u);
}

TEST(FunctionObject, WriteTimeControlFollowsOutputTimes) {
    TempCase c;
    auto store = smallStore();
    auto fo = make(probe + "writeControl writeTime;", c.context());
    const bool output[] = {false, true, false, false, true, false};
    for (int k = 0; k < 6; ++k) fo->step(store, SampleTime{k + 1.0, k + 1, output[k]});
    EXPECT_EQ(rowTimes(probeFile(c)), (std::vector<double>{2, 5}));

    TempCase c2;
    auto every2 = make(probe + "writeControl writeTime; writeInterval 2;", c2.context());
    for (int k = 1; k <= 6; ++k) every2->step(store, SampleTime{double(k), k, true});
    EXPECT_EQ(rowTimes(probeFile(c2)), (std::vector<double>{2, 4, 6}));
}

TEST(FunctionObject, PostProcessingExecutesAtEveryStoredTime) {
    TempCase c;
    auto store = smallStore();
    auto fo = make(probe + "writeControl timeStep; writeInterval 5;", c.context("0.1", 6, true));
    for (int k = 1; k <= 3; ++k) fo->step(store, SampleTime{0.1 * k, 0, true});
    EXPECT_EQ(rowTimes(probeFile(c, "0.1")), (std::vector<double>{0.1, 0.2, 0.3}));
}

TEST(FunctionObject, DisabledObjectDoesNothing) {
    TempCase c;
    auto store = smallStore();
    auto fo = make(probe + "enabled off;", c.context());
    EXPECT_FALSE(fo->enabled());
    fo->step(store, SampleTime{0.1, 1, true});
    EXPECT_FALSE(fs::exists(c.root() / "postProcessing"));
}

TEST(FunctionObject, BadWriteControlSettingsAreErrors) {
    TempCase c;
    EXPECT_THROW(make(probe + "writeControl clockTime;", c.context()), Error);
    EXPECT_THROW(make(probe + "writeControl timeStep; writeInterval 0;", c.context()), Error);
    EXPECT_THROW(make(probe + "writeControl timeStep; writeInterval 1.5;", c.context()), Error);
    EXPECT_THROW(make(probe + "writeControl runTime; writeInterval -1;", c.context()), Error);
    EXPECT_NO_THROW(make(probe + "writeControl runTime; writeInterval 2 [ms];", c.context()));
    EXPECT_THROW(make(probe + "writeControl runTime; writeInterval 2 [m];", c.context()), Error);
}

TEST(FunctionObjectList, BuildsEnabledObjectsInFileOrder) {
    TempCase c;
    const Dictionary d = parse(
        "functions {"
        "  zeta  { type setAverage; set plate; fields (v); }"
        "  off   { type probes; enabled off; fields (v); probeLocations ((0 0 0)); }"
        "  alpha { type probes; fields (v); probeLocations ((0 0 0)); }"
        "  libs  (sampling);"
        "}");
    FunctionObjectList<2> list(&d.subDict("functions"), c.context());
    ASSERT_EQ(list.size(), 2u);
    EXPECT_EQ(list[0].name(), "zeta");
    EXPECT_EQ(list[1].name(), "alpha");
    EXPECT_TRUE(list.hasType("probes"));
    EXPECT_FALSE(list.hasType("vtk"));
    EXPECT_TRUE(list.has("alpha"));
    EXPECT_FALSE(list.has("off"));

    auto store = smallStore();
    list.step(store, SampleTime{0.1, 1, false});
    list.end();
    EXPECT_TRUE(fs::exists(c.root() / "postProcessing" / "zeta" / "0" / "setAverage.dat"));
    EXPECT_TRUE(fs::exists(c.root() / "postProcessing" / "alpha" / "0" / "v"));
    EXPECT_FALSE(fs::exists(c.root() / "postProcessing" / "off"));

    const Dictionary vtk = parse("vtk { type vtk; }");
    list.add(FunctionObject<2>::New("vtk", vtk.subDict("vtk"), c.context()));
    EXPECT_TRUE(list.hasType("vtk"));
    EXPECT_EQ(list.size(), 3u);

    FunctionObjectList<2> none(nullptr, c.context());
    EXPECT_EQ(none.size(), 0u);
}

TEST(FunctionObjectList, OnlyRestrictsAndUnknownNamesListTheDefinedOnes) {
    TempCase c;
    const Dictionary d = parse(
        "functions {"
        "  plate  { type setAverage; set plate; fields (v); }"
        "  gauges { type probes; fields (v); probeLocations ((0 0 0)); }"
        "}");
    FunctionObjectList<2> only(&d.subDict("functions"), c.context(), {"gauges"});
    ASSERT_EQ(only.size(), 1u);
    EXPECT_EQ(only[0].name(), "gauges");

    try {
        FunctionObjectList<2> bad(&d.subDict("functions"), c.context(), {"gauge"});
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        const std::string m = e.message();
        EXPECT_NE(m.find("'gauge'"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'gauges'"), std::string::npos) << m;
        EXPECT_NE(m.find("plate"), std::string::npos) << m;
    }
    EXPECT_THROW(FunctionObjectList<2>(nullptr, c.context(), {"vtk"}), Error);
}
