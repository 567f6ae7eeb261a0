// SPDX-License-Identifier: GPL-3.0-or-later
// The domain box: particles outside it are removed, set by set, with a log line; the totals
// they take away go to the store's ledger, so the conservation totals do not change; the ledger
// survives a write and a read exactly; a non-finite position is left for the state check; bad
// boxes name the entry.

#include "physics/DomainBox.hpp"
#include "postProcessing/Conservation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <sstream>

using namespace era;

namespace {

/// Two sets of 10 particles on the x axis at x = 0.1 k (k = 0..9 and 10..19), v = (k, 1), e = k.
ParticleStore<2> lineOfParticles() {
    ParticleStore<2> store;
    store.addVectorField("x", Dimensions::length());
    store.addVectorField("v", Dimensions::velocity());
    store.addScalarField("m", Dimensions::mass());
    store.addScalarField("e", Dimensions::specificEnergy());
    store.addSet("jet", "copper", 10);
    store.addSet("plate", "steel", 10);
    for (Index k = 0; k < 20; ++k) {
        store.vector("x")[k] << 0.1 * k, 0;
        store.vector("v")[k] << k, 1;
        store.scalar("m")[k] = 1 + 0.01 * k;
        store.scalar("e")[k] = k;
    }
    return store;
}

const Dictionary box = Dictionary::readString("domain { min (0.25 -1 0) [m]; max (1.45 1 0) [m]; }", "sphProperties");

}  // namespace

TEST(DomainBox, removesTheParticlesOutsideAndKeepsTheirTotals) {
    ParticleStore<2> store = lineOfParticles();
    const std::vector<Real> before = Conservation<2>::totals(store);
    DomainBox<2> domain(box);
    ASSERT_TRUE(domain.active());
    // x = 0, 0.1, 0.2 (jet) and 1.5 .. 1.9 (plate) are outside
    EXPECT_EQ(domain.apply(store), 8);
    EXPECT_EQ(store.size(), 12);
    EXPECT_EQ(store.sets()[0].size(), 7);
    EXPECT_EQ(store.sets()[1].size(), 5);
    EXPECT_EQ(domain.report("1e-05", 42), "Domain box: removed 8 particles by time 1e-05 (step 42): jet 3 (3 so far) plate 5 (5 so far)");
    EXPECT_EQ(domain.report("2e-05", 43), "") << "reported once";
    for (Index i = 0; i < store.size(); ++i) EXPECT_TRUE(store.vector("x")[i][0] > 0.25 && store.vector("x")[i][0] < 1.45);
    const std::vector<Real> after = Conservation<2>::totals(store);
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t k = 0; k < before.size(); ++k) EXPECT_NEAR(after[k], before[k], 1e-12 * std::abs(before[k])) << k;
    EXPECT_EQ(domain.apply(store), 0) << "nothing more to remove";

    // the ledger and the counts survive a write and a read exactly
    const auto dir = std::filesystem::temp_directory_path() / "eraDomainBoxTest";
    std::filesystem::remove_all(dir);
    domain.write(dir, store);
    ParticleStore<2> restarted = lineOfParticles();
    DomainBox<2> again(box);
    again.read(dir, restarted);
    EXPECT_EQ(restarted.removedTotals(), store.removedTotals());
    EXPECT_EQ(again.removedBySet(), domain.removedBySet());
    std::filesystem::remove_all(dir);
}

TEST(DomainBox, leavesNonFinitePositionsToTheStateCheck) {
    ParticleStore<2> store = lineOfParticles();
    store.vector("x")[0][1] = std::numeric_limits<Real>::quiet_NaN();  // outside at x = 0, but NaN in y
    DomainBox<2> domain(box);
    EXPECT_EQ(domain.apply(store), 7);
    EXPECT_EQ(store.size(), 13);
}

TEST(DomainBox, withoutTheEntryNothingIsRemoved) {
    ParticleStore<2> store = lineOfParticles();
    DomainBox<2> domain(Dictionary::readString("packages {}", "sphProperties"));
    EXPECT_FALSE(domain.active());
    EXPECT_EQ(domain.apply(store), 0);
    EXPECT_EQ(domain.report("0", 0), "");
}

TEST(DomainBox, badBoxesNameTheEntry) {
    for (const char* bad : {"domain { min (0 0 0); max (1 0 0); }", "domain { min (0 0 0); }", "domain 1;"}) {
        try {
            DomainBox<2> domain(Dictionary::readString(bad, "sphProperties"));
            ADD_FAILURE() << bad << " was accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("sphProperties"), std::string::npos) << e.what();
        }
    }
}
