// SPDX-License-Identifier: GPL-3.0-or-later
// jetTip: the head of a jet along an axis is the foremost particle with jet neighbours (a stray
// ahead of it does not count), its velocity the mean of its neighbourhood; particles off the
// axis or too slow are not jet; the file has one row per sample, nan before a jet exists.

#include "TestCase.hpp"
#include "postProcessing/JetTip.hpp"

using namespace era;
using namespace era::testing;

namespace {

/// A jet of 20 particles on the y axis, y = 0.01 k (k = 0..19), v_y = 100 k, h = 0.006; a stray
/// at y = 0.5 moving at 5000; a slug particle off the axis at x = 0.05; a second set at rest.
ParticleStore<2> jetStore() {
    ParticleStore<2> store;
    store.addVectorField("x", Dimensions::length());
    store.addVectorField("v", Dimensions::velocity());
    store.addScalarField("h", Dimensions::length());
    store.addScalarField("m", Dimensions::mass());
    store.addSet("liner", "copper", 22);
    store.addSet("plate", "steel", 3);
    for (Index k = 0; k < 20; ++k) {
        store.vector("x")[k] << 0, 0.01 * k;
        store.vector("v")[k] << 0, 100.0 * k;
    }
    store.vector("x")[20] << 0, 0.5;
    store.vector("v")[20] << 0, 5000;
    store.vector("x")[21] << 0.05, 0.3;
    store.vector("v")[21] << 0, 9000;
    for (Index k = 22; k < 25; ++k) store.vector("x")[k] << 0, 1.0 + k;
    for (auto& h : store.scalar("h")) h = 0.006;
    return store;
}

}  // namespace

TEST(JetTip, headIsTheForemostParticleWithJetNeighbours) {
    TempCase c;
    ParticleStore<2> store = jetStore();
    const Dictionary d = parse("jet { type jetTip; sets (liner); direction (0 2 0); radius 0.02; minimumSpeed 50; }");
    auto fo = FunctionObject<2>::New("jet", d.subDict("jet"), c.context());
    auto* jet = dynamic_cast<JetTip<2>*>(fo.get());
    ASSERT_NE(jet, nullptr);
    fo->step(store, SampleTime{1e-6, 1, false});
    const JetHead head = jet->measure(store);
    ASSERT_TRUE(head.found);
    // the stray at 0.5 has no neighbour within 2 h = 0.012, particle 19 at 0.19 only one (18);
    // particle 18 has two (17, 19): the head, with their mean velocity
    EXPECT_DOUBLE_EQ(head.position, 0.18);
    EXPECT_DOUBLE_EQ(head.velocity, (1700.0 + 1800.0 + 1900.0) / 3);
    EXPECT_DOUBLE_EQ(head.fastest, 5000) << "the off-axis particle (9000 m/s) is not jet";
    EXPECT_EQ(head.count, 20) << "19 fast enough on the axis (k >= 1) and the stray";
    const auto rows = dataRows(c.root() / "postProcessing" / "jet" / "0" / "jetTip.dat", true);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0][0], "1e-06");
    EXPECT_EQ(rows[0][1], "0.18");
    EXPECT_EQ(rows[0][2], "1800");
}

TEST(JetTip, noJetWritesNan) {
    TempCase c;
    ParticleStore<2> store = jetStore();
    const Dictionary d = parse("jet { type jetTip; sets (plate); direction (0 1 0); }");
    auto fo = FunctionObject<2>::New("jet", d.subDict("jet"), c.context());
    fo->step(store, SampleTime{0, 0, false});
    const auto rows = dataRows(c.root() / "postProcessing" / "jet" / "0" / "jetTip.dat", true);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0][1], "nan");
    EXPECT_EQ(rows[0][4], "0");
}

TEST(JetTip, badInputNamesTheEntry) {
    TempCase c;
    ParticleStore<2> store = jetStore();
    for (const char* bad : {"jet { type jetTip; sets (); direction (0 1 0); }",
                            "jet { type jetTip; sets (liner); direction (0 0 0); }",
                            "jet { type jetTip; sets (liner); direction (0 0 1); }",
                            "jet { type jetTip; sets (liner); direction (0 1 0); radius -1; }"}) {
        const Dictionary d = parse(bad);
        EXPECT_THROW(FunctionObject<2>::New("jet", d.subDict("jet"), c.context()), Error) << bad;
    }
    const Dictionary d = parse("jet { type jetTip; sets (jett); direction (0 1 0); }");
    auto fo = FunctionObject<2>::New("jet", d.subDict("jet"), c.context());
    try {
        fo->step(store, SampleTime{0, 0, false});
        ADD_FAILURE() << "an unknown set was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("unknown particle set 'jett'"), std::string::npos) << e.what();
    }
}
