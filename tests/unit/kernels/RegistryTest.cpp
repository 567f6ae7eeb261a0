// SPDX-License-Identifier: GPL-3.0-or-later
// The kernel registry: the four keywords, names round-trip, an unknown keyword lists the valid
// ones and says where it was found.
#include "KernelTestSupport.hpp"

#include <gtest/gtest.h>

using namespace era;
using namespace era::test;

namespace {

TEST(KernelRegistry, ListsTheFourKernels) {
    EXPECT_EQ(KernelFunction::Registry::words(), kernelNames());  // sorted, and exactly these
    EXPECT_EQ(RegistryIndex::instance().words("kernel"), kernelNames());
    for (const auto& name : kernelNames()) {
        const auto f = KernelFunction::New(name);
        ASSERT_TRUE(f);
        EXPECT_EQ(f->name(), name);
        EXPECT_EQ(Kernel<2>(*f).name(), name);
    }
    EXPECT_EQ(KernelFunction::New("cubicSpline")->support(), 2);
    EXPECT_EQ(KernelFunction::New("quinticSpline")->support(), 3);
    EXPECT_EQ(KernelFunction::New("wendlandC2")->support(), 2);
    EXPECT_EQ(KernelFunction::New("wendlandC4")->support(), 2);
}

TEST(KernelRegistry, UnknownNameListsValidNames) {
    const SourceLocation where{"/case/constant/sphProperties", 12, 0, "constant/sphProperties/kernel"};
    try {
        KernelFunction::New("gaussian", where);
        FAIL() << "no error for an unknown kernel";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("Unknown kernel 'gaussian'"), std::string::npos) << what;
        EXPECT_NE(what.find("4(cubicSpline quinticSpline wendlandC2 wendlandC4)"), std::string::npos) << what;
        EXPECT_NE(what.find("constant/sphProperties/kernel"), std::string::npos) << what;
        EXPECT_NE(what.find("at line 12"), std::string::npos) << what;
    }
    try {
        KernelFunction::New("wendlandc2");
        FAIL() << "no error for a misspelt kernel";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("did you mean 'wendlandC2'"), std::string::npos) << e.message();
    }
}

}  // namespace
