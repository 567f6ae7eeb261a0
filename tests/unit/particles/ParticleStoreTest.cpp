// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/Error.hpp"
#include "particles/ParticleStore.hpp"

#include <gtest/gtest.h>

using namespace era;

TEST(ParticleStore, fieldsExistOnlyWhenAskedForAndFollowTheSets) {
    ParticleStore<2> store;
    EXPECT_FALSE(store.has("rho"));
    store.addScalarField("rho", Dimensions::density());
    store.addSet("a", "copper", 3);
    auto& x = store.addVectorField("x", Dimensions::length());  // added after the set: sized too
    store.addSet("b", "steel", 2);
    EXPECT_EQ(store.size(), 5);
    EXPECT_EQ(store.scalar("rho").size(), 5u);
    EXPECT_EQ(x.size(), 5u);
    EXPECT_EQ(store.set("b").begin, 3);
    EXPECT_EQ(store.set("b").end, 5);
    EXPECT_EQ(store.setOf(0), 0u);
    EXPECT_EQ(store.setOf(3), 1u);
    EXPECT_EQ(store.setOf(4), 1u);
    EXPECT_THROW(store.setOf(5), Error);
    // Asking again returns the same array; a different type or dimension is an error.
    EXPECT_EQ(&store.addScalarField("rho", Dimensions::density()), &store.scalar("rho"));
    EXPECT_THROW(store.addVectorField("rho", Dimensions::density()), Error);
    EXPECT_THROW(store.addScalarField("rho", Dimensions::pressure()), Error);
    EXPECT_EQ(store.bytesPerParticle(), sizeof(Real) + 2 * sizeof(Real));
}

TEST(ParticleStore, missingFieldAndSetMessagesListTheChoices) {
    ParticleStore<3> store;
    store.addScalarField("rho", Dimensions::density());
    store.addSet("liner", "copper", 1);
    try {
        store.scalar("rh0");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'rh0'"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("rho:scalar"), std::string::npos);
    }
    try {
        store.set("lienr");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("did you mean 'liner'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(store.addSet("liner", "copper", 1), Error);
}

TEST(ParticleStore, permuteKeepsEveryFieldTogetherAndSetsContiguous) {
    ParticleStore<2> store;
    auto& id = store.addLabelField("id");
    auto& x = store.addVectorField("x", Dimensions::length());
    auto& S = store.addTensorField("S", Dimensions::pressure());
    store.addSet("a", "m", 3);
    store.addSet("b", "m", 2);
    for (Index i = 0; i < 5; ++i) {
        id[i] = i;
        x[i] = Dim<2>::Vector(i, 10 * i);
        S[i] = Dim<2>::Tensor::Constant(static_cast<Real>(i));
    }
    store.permute({2, 0, 1, 4, 3});
    EXPECT_EQ(id[0], 2);
    EXPECT_EQ(id[3], 4);
    EXPECT_EQ(x[0], Dim<2>::Vector(2, 20));
    EXPECT_EQ(S[4](1, 1), 3.0);
    EXPECT_THROW(store.permute({3, 0, 1, 2, 4}), Error);  // would move a particle between sets
}

TEST(ParticleStore, removeCompactsEachSet) {
    ParticleStore<1> store;
    auto& id = store.addLabelField("id");
    store.addSet("a", "m", 3);
    store.addSet("b", "m", 3);
    for (Index i = 0; i < 6; ++i) id[i] = i;
    store.remove({0, 1, 0, 1, 1, 0});
    EXPECT_EQ(store.size(), 3);
    EXPECT_EQ(store.set("a").size(), 2);
    EXPECT_EQ(store.set("b").begin, 2);
    EXPECT_EQ(store.set("b").size(), 1);
    EXPECT_EQ(id[0], 0);
    EXPECT_EQ(id[1], 2);
    EXPECT_EQ(id[2], 5);
}
