// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/ParticleFieldIO.hpp"

#include "io/AtomicDirectory.hpp"

#include "IoTestSupport.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

using namespace era;
using era::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

/// Relative distance allowed by `precision` significant digits (half a unit in the last place).
double asciiTolerance(int precision) { return 0.51 * std::pow(10.0, 1 - precision); }

bool close(double a, double b, double rel) { return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)); }

/// Compare every field of two stores; `rel` 0 means bit-identical.
template <int D>
void expectSameStores(const ParticleStore<D>& a, const ParticleStore<D>& b, double rel) {
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.sets().size(), b.sets().size());
    for (std::size_t s = 0; s < a.sets().size(); ++s) {
        EXPECT_EQ(a.sets()[s].name, b.sets()[s].name);
        EXPECT_EQ(a.sets()[s].material, b.sets()[s].material);
        EXPECT_EQ(a.sets()[s].begin, b.sets()[s].begin);
        EXPECT_EQ(a.sets()[s].end, b.sets()[s].end);
    }
    for (const FieldInfo& f : a.fields()) {
        if (!f.write) continue;
        ASSERT_TRUE(b.has(f.name)) << f.name;
        EXPECT_EQ(b.info(f.name).type, f.type) << f.name;
        EXPECT_EQ(b.info(f.name).dims, f.dims) << f.name;
        std::size_t mismatches = 0;
        auto check = [&](double x, double y) {
            if (rel == 0 ? std::memcmp(&x, &y, sizeof x) != 0 : !close(x, y, rel)) ++mismatches;
        };
        for (std::size_t i = 0; i < static_cast<std::size_t>(a.size()); ++i) {
            switch (f.type) {
                case FieldType::Scalar: check(a.scalar(f.name)[i], b.scalar(f.name)[i]); break;
                case FieldType::Vector:
                    for (int k = 0; k < D; ++k) check(a.vector(f.name)[i][k], b.vector(f.name)[i][k]);
                    break;
                case FieldType::Tensor:
                    for (int k = 0; k < D * D; ++k) check(a.tensor(f.name)[i](k), b.tensor(f.name)[i](k));
                    break;
                case FieldType::Label:
                    if (a.label(f.name)[i] != b.label(f.name)[i]) ++mismatches;
                    break;
            }
        }
        EXPECT_EQ(mismatches, 0u) << "field " << f.name;
    }
}

template <int D>
void roundTrip(WriteFormat format, int precision, double rel) {
    ScratchDir scratch;
    const auto store = era::test::makeStore<D>(37, 11, 7 + D);
    FieldWriteOptions options;
    options.format = format;
    options.precision = precision;
    options.location = "0.001";
    const fs::path dir = scratch / "0.001";
    writeParticleFields(dir, store, options, D == 2 ? "planar" : "");

    const ParticleSetsInfo info = readParticleSetsInfo(dir);
    EXPECT_EQ(info.dimension, D);
    EXPECT_EQ(info.geometry, D == 2 ? "planar" : "");
    ASSERT_EQ(info.sets.size(), 2u);
    EXPECT_EQ(info.sets[0].name, "liner");
    EXPECT_EQ(info.sets[0].material, "copper");
    EXPECT_EQ(info.sets[1].begin, 37);
    EXPECT_EQ(info.sets[1].end, 48);
    ASSERT_EQ(info.fields.size(), store.fields().size());
    for (std::size_t k = 0; k < info.fields.size(); ++k) {
        EXPECT_EQ(info.fields[k].name, store.fields()[k].name);
        EXPECT_EQ(info.fields[k].type, store.fields()[k].type);
        EXPECT_EQ(info.fields[k].dims, store.fields()[k].dims);
    }

    ParticleStore<D> back;  // nothing registered: every field comes from particleSets
    readParticleFields(dir, back);
    expectSameStores(store, back, rel);
}

}  // namespace

TEST(ParticleFieldIO, binaryRoundTripIsBitIdentical1D) { roundTrip<1>(WriteFormat::binary, 8, 0); }
TEST(ParticleFieldIO, binaryRoundTripIsBitIdentical2D) { roundTrip<2>(WriteFormat::binary, 8, 0); }
TEST(ParticleFieldIO, binaryRoundTripIsBitIdentical3D) { roundTrip<3>(WriteFormat::binary, 8, 0); }
TEST(ParticleFieldIO, asciiRoundTripToPrecision1D) { roundTrip<1>(WriteFormat::ascii, 8, asciiTolerance(8)); }
TEST(ParticleFieldIO, asciiRoundTripToPrecision2D) { roundTrip<2>(WriteFormat::ascii, 6, asciiTolerance(6)); }
TEST(ParticleFieldIO, asciiRoundTripToPrecision3D) { roundTrip<3>(WriteFormat::ascii, 10, asciiTolerance(10)); }
TEST(ParticleFieldIO, asciiWithPrecision17IsExact) { roundTrip<3>(WriteFormat::ascii, 17, 0); }

TEST(ParticleFieldIO, asciiPrecisionIsNotBetterThanAsked) {
    // Guard against a tolerance that would pass anything: 6 digits must lose information.
    ScratchDir scratch;
    const auto store = era::test::makeStore<2>(20, 0);
    FieldWriteOptions options;
    options.format = WriteFormat::ascii;
    options.precision = 6;
    writeParticleFields(scratch / "0", store, options);
    ParticleStore<2> back;
    readParticleFields(scratch / "0", back);
    double worst = 0;
    for (Index i = 0; i < store.size(); ++i) {
        const double a = store.scalar("rho")[static_cast<std::size_t>(i)];
        const double b = back.scalar("rho")[static_cast<std::size_t>(i)];
        worst = std::max(worst, std::abs(a - b) / std::abs(a));
    }
    EXPECT_GT(worst, 1e-9);
    EXPECT_LE(worst, asciiTolerance(6));
}

TEST(ParticleFieldIO, exactAsciiLayout) {
    ScratchDir scratch;
    ParticleStore<2> store;
    auto& x = store.addVectorField("x", Dimensions::length());
    auto& rho = store.addScalarField("rho", Dimensions::density());
    auto& id = store.addLabelField("id");
    auto& S = store.addTensorField("S", Dimensions::pressure());
    store.addScalarField("work", Dimensions::none(), false);  // not written
    store.addSet("plate", "steel4340", 3);
    x[0] << 0.1, -0.2;
    x[1] << 1.5, 2.25e-7;
    x[2] << -1e-12, 1234567.891;
    rho = {7850, 7850.1234567, 1e-300};
    id = {0, 17, -3};
    S[0] << 1, 2, 3, 4;
    S[1].setZero();
    S[2] << -1.5e9, 0, 0, 2e9;
    FieldWriteOptions options;
    options.format = WriteFormat::ascii;
    options.precision = 6;
    options.location = "0.5";
    writeParticleFields(scratch / "0.5", store, options);

    auto expected = [](const std::string& cls, const std::string& object, const std::string& body) {
        std::ostringstream os;
        writeFoamFileHeader(os, FoamFileHeader{cls, "0.5/particles/plate", object, false});
        // As OpenFOAM v1912 ends a field file: the list, two blank lines, the closing rule.
        os << body << "\n\n// ************************************************************************* //\n";
        return os.str();
    };
    const fs::path dir = scratch / "0.5" / "particles" / "plate";
    EXPECT_EQ(era::test::readText(dir / "x"),
              expected("vectorField", "x", "\n3\n(\n(0.1 -0.2 0)\n(1.5 2.25e-07 0)\n(-1e-12 1.23457e+06 0)\n)\n"));
    EXPECT_EQ(era::test::readText(dir / "rho"), expected("scalarField", "rho", "\n3\n(\n7850\n7850.12\n1e-300\n)\n"));
    EXPECT_EQ(era::test::readText(dir / "id"), expected("labelField", "id", "\n3\n(\n0\n17\n-3\n)\n"));
    EXPECT_EQ(era::test::readText(dir / "S"),
              expected("tensorField", "S",
                       "\n3\n(\n(1 2 0 3 4 0 0 0 0)\n(0 0 0 0 0 0 0 0 0)\n(-1.5e+09 0 0 0 2e+09 0 0 0 0)\n)\n"));
    EXPECT_FALSE(fs::exists(dir / "work"));

    // The header as OpenFOAM writes it, whatever the banner.
    const std::string rhoText = era::test::readText(dir / "rho");
    EXPECT_NE(rhoText.find("FoamFile"), std::string::npos);
    EXPECT_NE(rhoText.find("scalarField;"), std::string::npos);
    EXPECT_NE(rhoText.find("\"0.5/particles/plate\""), std::string::npos);
    EXPECT_NE(rhoText.find("ascii;"), std::string::npos);

    // particleSets describes the directory.
    const std::string sets = era::test::readText(scratch / "0.5" / "particles" / "particleSets");
    EXPECT_NE(sets.find("dimension"), std::string::npos) << sets;
    EXPECT_NE(sets.find("steel4340"), std::string::npos) << sets;
    EXPECT_NE(sets.find("[1 -3 0 0 0 0 0]"), std::string::npos) << sets;
    EXPECT_EQ(sets.find("work"), std::string::npos) << sets;
}

TEST(ParticleFieldIO, binaryLayout) {
    ScratchDir scratch;
    ParticleStore<2> store;
    auto& x = store.addVectorField("x", Dimensions::length());
    auto& id = store.addLabelField("id");
    store.addSet("b", "steel", 2);
    x[0] << 0.5, -2;
    x[1] << 3, 4;
    id = {7, -1};
    FieldWriteOptions options;  // binary by default
    options.location = "1e-05";
    writeParticleFields(scratch / "1e-05", store, options);
    const std::string text = era::test::readText(scratch / "1e-05" / "particles" / "b" / "x");
    EXPECT_NE(text.find("binary;"), std::string::npos);
    EXPECT_NE(text.find("\"LSB;label=32;scalar=64\""), std::string::npos);
    const double values[6] = {0.5, -2, 0, 3, 4, 0};
    std::string body = "\n2\n(";
    body.append(reinterpret_cast<const char*>(values), sizeof values);
    body += ")";
    EXPECT_NE(text.find(body), std::string::npos);

    const std::string ids = era::test::readText(scratch / "1e-05" / "particles" / "b" / "id");
    const std::int32_t labels[2] = {7, -1};
    std::string labelBody = "\n2\n(";
    labelBody.append(reinterpret_cast<const char*>(labels), sizeof labels);
    labelBody += ")";
    EXPECT_NE(ids.find(labelBody), std::string::npos);
}

TEST(ParticleFieldIO, locationDefaultsToTheTimeNameEvenInAnAtomicDirectory) {
    ScratchDir scratch;
    const auto store = era::test::makeStore<1>(2, 2);
    {
        AtomicDirectory dir(scratch / "0.005");
        writeParticleFields(dir.path(), store, FieldWriteOptions{});
        dir.commit();
    }
    const std::string x = era::test::readText(scratch / "0.005" / "particles" / "plate" / "x");
    EXPECT_NE(x.find("\"0.005/particles/plate\""), std::string::npos);
    const std::string sets = era::test::readText(scratch / "0.005" / "particles" / "particleSets");
    EXPECT_NE(sets.find("\"0.005/particles\""), std::string::npos);
    ParticleStore<1> back;
    readParticleFields(scratch / "0.005", back);
    expectSameStores(store, back, 0);
}

TEST(ParticleFieldIO, registeredFieldsAreFilledAndChecked) {
    ScratchDir scratch;
    const auto store = era::test::makeStore<2>(5, 4);
    writeParticleFields(scratch / "0", store, FieldWriteOptions{});

    // A field registered by the solver with write == false and absent on disk is left at zero;
    // an optional one is allowed to be missing.
    ParticleStore<2> back;
    back.addScalarField("rho", Dimensions::density());
    back.addScalarField("p", Dimensions::pressure(), false);
    back.addVectorField("dvdt", Dimensions::acceleration());
    readParticleFields(scratch / "0", back, {"dvdt"});
    EXPECT_EQ(back.size(), 9);
    EXPECT_EQ(back.scalar("rho"), store.scalar("rho"));
    EXPECT_EQ(back.scalar("p"), std::vector<Real>(9, 0.0));
    EXPECT_TRUE(back.has("S"));

    // Without `optional`, a registered written field with no file is an Error naming the file.
    ParticleStore<2> strict;
    strict.addVectorField("dvdt", Dimensions::acceleration());
    try {
        readParticleFields(scratch / "0", strict);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find((scratch / "0" / "particles" / "liner" / "dvdt").string()), std::string::npos)
            << e.what();
    }

    // Type or dimension disagreements with particleSets.
    ParticleStore<2> wrongType;
    wrongType.addVectorField("rho", Dimensions::density());
    EXPECT_THROW(readParticleFields(scratch / "0", wrongType), Error);
    ParticleStore<2> wrongDims;
    wrongDims.addScalarField("rho", Dimensions::pressure());
    try {
        readParticleFields(scratch / "0", wrongDims);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("particleSets"), std::string::npos) << e.what();
    }

    // The store must be empty (of particles and of sets).
    ParticleStore<2> full;
    full.addSet("a", "b", 3);
    EXPECT_THROW(readParticleFields(scratch / "0", full), Error);
    ParticleStore<2> emptySet;
    emptySet.addSet("a", "b", 0);
    EXPECT_THROW(readParticleFields(scratch / "0", emptySet), Error);
}

TEST(ParticleFieldIO, emptySetsAndGzipFiles) {
    ScratchDir scratch;
    const auto store = era::test::makeStore<3>(0, 6);
    for (WriteFormat format : {WriteFormat::ascii, WriteFormat::binary}) {
        FieldWriteOptions options;
        options.format = format;
        options.precision = 17;
        const fs::path dir = scratch / (format == WriteFormat::ascii ? "1" : "2");
        writeParticleFields(dir, store, options);
        ParticleStore<3> back;
        readParticleFields(dir, back);
        EXPECT_EQ(back.sets()[0].size(), 0);
        expectSameStores(store, back, 0);
    }
    // `name.gz` is read when `name` is absent (OpenFOAM's writeCompression).
    const fs::path rho = scratch / "2" / "particles" / "plate" / "rho";
    const std::string text = era::test::readText(rho);
    gzFile gz = gzopen((rho.string() + ".gz").c_str(), "wb");
    ASSERT_NE(gz, nullptr);
    ASSERT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
    gzclose(gz);
    fs::remove(rho);
    ParticleStore<3> back;
    readParticleFields(scratch / "2", back);
    EXPECT_EQ(back.scalar("rho"), store.scalar("rho"));
}

// ---- Bad input --------------------------------------------------------------------------------

namespace {

struct BadInput : ::testing::Test {
    ScratchDir scratch;
    fs::path dir;
    ParticleStore<2> store = era::test::makeStore<2>(3, 4);

    void write(WriteFormat format) {
        dir = scratch / "0.25";
        FieldWriteOptions options;
        options.format = format;
        writeParticleFields(dir, store, options);
    }
    fs::path file(const std::string& set, const std::string& field) const { return dir / "particles" / set / field; }

    /// Read and return the Error (fails the test if there is none).
    Error readError() {
        try {
            ParticleStore<2> back;
            readParticleFields(dir, back);
        } catch (const Error& e) {
            return e;
        }
        ADD_FAILURE() << "expected an Error";
        return Error("none");
    }
};

void expectContains(const Error& e, const std::string& what) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << "'" << what << "' not in:\n" << e.what();
}

}  // namespace

TEST_F(BadInput, truncatedBinary) {
    write(WriteFormat::binary);
    const fs::path f = file("plate", "rho");
    const std::string text = era::test::readText(f);
    fs::resize_file(f, text.find("\n4\n(") + 4 + 2 * sizeof(double) + 3);  // in the third value
    const Error e = readError();
    expectContains(e, "truncated");
    expectContains(e, f.string());
    expectContains(e, "field 'rho' of set 'plate'");
}

TEST_F(BadInput, truncatedAscii) {
    write(WriteFormat::ascii);
    const fs::path f = file("liner", "v");
    const std::string text = era::test::readText(f);
    era::test::writeText(f, text.substr(0, text.find(")\n)") - 8));
    const Error e = readError();
    expectContains(e, "truncated");
    expectContains(e, f.string());
}

TEST_F(BadInput, wrongCount) {
    write(WriteFormat::ascii);
    const fs::path f = file("plate", "e");
    const std::string text = era::test::readText(f);
    era::test::writeText(f, era::test::replaceOnce(text, "\n4\n(\n", "\n5\n(\n"));
    const Error e = readError();
    expectContains(e, "wrong number of values: the list has 5 values but the set has 4 particles");
    expectContains(e, f.string());
    EXPECT_EQ(e.where().line, era::test::lineAt(text, text.find("\n4\n(\n") + 1));
}

TEST_F(BadInput, countDisagreesWithTheValues) {
    write(WriteFormat::ascii);
    const fs::path f = file("plate", "e");
    std::string text = era::test::readText(f);
    const auto open = text.find("\n4\n(\n");
    const auto firstValueEnd = text.find('\n', open + 5);
    text.erase(open + 5, firstValueEnd - open - 4);  // remove one value line: 3 values, count 4
    era::test::writeText(f, text);
    const Error e = readError();
    expectContains(e, "the list ends after 3 values but its count is 4");
    expectContains(e, f.string());
}

TEST_F(BadInput, wrongCountBinary) {
    write(WriteFormat::binary);
    const fs::path f = file("liner", "x");
    const std::string text = era::test::readText(f);
    era::test::writeText(f, era::test::replaceOnce(text, "\n3\n(", "\n2\n("));
    const Error e = readError();
    expectContains(e, "the list has 2 values but the set has 3 particles");
}

TEST_F(BadInput, garbageTokenWithItsLine) {
    write(WriteFormat::ascii);
    const fs::path f = file("plate", "m");
    std::string text = era::test::readText(f);
    const auto open = text.find("\n4\n(\n") + 5;
    const auto second = text.find('\n', open) + 1;  // the second value
    text.replace(second, text.find('\n', second) - second, "1.5e-6abc");
    era::test::writeText(f, text);
    const Error e = readError();
    expectContains(e, "expected a number, found '1.5e-6abc'");
    expectContains(e, f.string());
    EXPECT_EQ(e.where().line, era::test::lineAt(text, second));
    expectContains(e, "at line " + std::to_string(era::test::lineAt(text, second)));
}

TEST_F(BadInput, garbageInsideAVector) {
    write(WriteFormat::ascii);
    const fs::path f = file("liner", "v");
    std::string text = era::test::readText(f);
    const auto open = text.find("\n3\n(\n") + 5;
    const auto third = text.find('\n', text.find('\n', open) + 1) + 1;
    text.replace(third, 1, "(x");  // "(x..." : an unexpected word where a number belongs
    era::test::writeText(f, text);
    const Error e = readError();
    expectContains(e, "expected a number");
    EXPECT_EQ(e.where().line, era::test::lineAt(text, third));
}

TEST_F(BadInput, classMismatch) {
    write(WriteFormat::ascii);
    const fs::path f = file("liner", "rho");
    const std::string text = era::test::readText(f);
    era::test::writeText(f, era::test::replaceOnce(text, "scalarField", "vectorField"));
    const Error e = readError();
    expectContains(e, "unexpected class name vectorField expected scalarField");
    expectContains(e, f.string());
    EXPECT_EQ(e.where().line, era::test::lineAt(text, text.find("scalarField")));
}

TEST_F(BadInput, nonZeroZInA2DCase) {
    write(WriteFormat::ascii);
    const fs::path f = file("plate", "x");
    std::string text = era::test::readText(f);
    const auto at = text.find(" 0)\n", text.find("\n4\n(\n"));
    text.replace(at, 3, " 0.001)");
    era::test::writeText(f, text);
    const Error e = readError();
    expectContains(e, "out of plane");
    expectContains(e, "particle 0 has a non-zero z component (0.001)");
    expectContains(e, f.string());
    EXPECT_EQ(e.where().line, era::test::lineAt(text, at));
}

TEST_F(BadInput, nonZeroZInA2DCaseBinary) {
    write(WriteFormat::binary);
    const fs::path f = file("plate", "v");
    std::string text = era::test::readText(f);
    const auto open = text.find("\n4\n(") + 4;
    const double z = -3.5;
    std::memcpy(&text[open + (3 * 2 + 2) * sizeof(double)], &z, sizeof z);  // particle 2, z
    era::test::writeText(f, text);
    const Error e = readError();
    expectContains(e, "particle 2 has a non-zero z component (-3.5)");
    expectContains(e, f.string());
}

TEST_F(BadInput, nonZeroOutOfPlaneTensorComponent) {
    write(WriteFormat::ascii);
    const fs::path f = file("liner", "S");
    std::string text = era::test::readText(f);
    const auto line = text.find('\n', text.find("\n3\n(\n") + 5) + 1;  // particle 1
    const auto close = text.find(')', line);
    text.replace(close - 1, 1, "7");  // zz component
    era::test::writeText(f, text);
    const Error e = readError();
    expectContains(e, "particle 1 has a non-zero zz component (7)");
}

TEST_F(BadInput, missingFieldFile) {
    write(WriteFormat::binary);
    fs::remove(file("plate", "h"));
    const Error e = readError();
    expectContains(e, "cannot find field file \"" + file("plate", "h").string() + "\"");
}

TEST_F(BadInput, missingParticleSets) {
    write(WriteFormat::binary);
    fs::remove(dir / "particles" / "particleSets");
    const Error e = readError();
    expectContains(e, (dir / "particles" / "particleSets").string());
}

TEST_F(BadInput, dimensionOfTheCase) {
    write(WriteFormat::binary);
    try {
        ParticleStore<3> back;
        readParticleFields(dir, back);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        expectContains(e, "are 2-dimensional but this case is 3-dimensional");
        expectContains(e, (dir / "particles" / "particleSets").string());
    }
}

TEST_F(BadInput, excessDataAfterTheList) {
    write(WriteFormat::ascii);
    const fs::path f = file("plate", "rho");
    const std::string text = era::test::readText(f);
    era::test::writeText(f, text + "\n12\n");
    const Error e = readError();
    expectContains(e, "after the end of the list");
    expectContains(e, f.string());
}

TEST_F(BadInput, labelTooLargeForBinary) {
    store.label("id")[2] = 5'000'000'000LL;
    try {
        write(WriteFormat::binary);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        expectContains(e, "does not fit");
        expectContains(e, "'id'");
    }
    EXPECT_NO_THROW(write(WriteFormat::ascii));
    ParticleStore<2> back;
    readParticleFields(dir, back);
    EXPECT_EQ(back.label("id")[2], 5'000'000'000LL);
}

// Files larger than the first chunk the reader takes (64 KiB) are streamed: same checks.
TEST(ParticleFieldIO, largeBinaryFilesAreStreamedWithTheSameChecks) {
    ScratchDir scratch;
    const Index n = 20000;  // x: 480 kB
    auto store = era::test::makeStore<2>(3, n);
    writeParticleFields(scratch / "0", store, FieldWriteOptions{});
    {
        ParticleStore<2> back;
        readParticleFields(scratch / "0", back);
        EXPECT_EQ(back.vector("x"), store.vector("x"));
        EXPECT_EQ(back.tensor("S"), store.tensor("S"));
    }
    const fs::path x = scratch / "0" / "particles" / "plate" / "x";
    std::string text = era::test::readText(x);
    const auto open = text.find("\n" + std::to_string(n) + "\n(") + 3 + std::to_string(n).size();
    const Index particle = 12345;  // in a later run than the first
    const double z = 0.25;
    std::memcpy(&text[open + (3 * particle + 2) * sizeof(double)], &z, sizeof z);
    era::test::writeText(x, text);
    try {
        ParticleStore<2> back;
        readParticleFields(scratch / "0", back);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("particle 12345 has a non-zero z component (0.25)"), std::string::npos) << e.what();
        EXPECT_EQ(e.where().file, x.string());
    }
    fs::resize_file(x, open + 1000 * 3 * sizeof(double));
    try {
        ParticleStore<2> back;
        readParticleFields(scratch / "0", back);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("truncated"), std::string::npos) << e.what();
        EXPECT_EQ(e.where().file, x.string());
    }
    // More data than the count says: the ')' is not where it should be.
    const fs::path rho = scratch / "0" / "particles" / "plate" / "rho";
    text = era::test::readText(rho);
    const auto rhoOpen = text.find("\n" + std::to_string(n) + "\n(") + 3 + std::to_string(n).size();
    text.insert(rhoOpen + n * sizeof(double), std::string(sizeof(double), '\1'));
    era::test::writeText(rho, text);
    fs::remove(x);  // broken above; optional below
    try {
        ParticleStore<2> back;
        readParticleFields(scratch / "0", back, {"x"});
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("expected ')' after the 160000 bytes of 20000 binary values"), std::string::npos)
            << e.what();
        EXPECT_EQ(e.where().file, rho.string());
    }
}

// ---- Other producers' files -------------------------------------------------------------------

namespace {

std::string header(const std::string& cls, const std::string& object, const std::string& arch) {
    std::ostringstream os;
    writeFoamFileHeader(os, FoamFileHeader{cls, "0/particles/s", object, true});
    std::string text = os.str();
    return arch.empty() ? text : era::test::replaceOnce(text, "LSB;label=32;scalar=64", arch);
}

template <class T>
std::string raw(std::initializer_list<T> values, bool swap = false) {
    std::string out;
    for (T v : values) {
        char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        if (swap) std::reverse(b, b + sizeof(T));
        out.append(b, sizeof(T));
    }
    return out;
}

void writeSets(const fs::path& dir, const std::string& fields) {
    era::test::writeText(dir / "particles" / "particleSets",
                         "FoamFile { version 2.0; format ascii; class dictionary; object particleSets; }\n"
                         "dimension 1;\nsets { s { material air; size 3; } }\nfields {" +
                             fields + "}\n");
}

}  // namespace

TEST(ParticleFieldIO, honoursArch) {
    ScratchDir scratch;
    const fs::path dir = scratch / "0";
    writeSets(dir,
              "id { type label; dimensions [0 0 0 0 0 0 0]; } rho { type scalar; dimensions [1 -3 0 0 0 0 0]; }"
              "x { type vector; dimensions [0 1 0 0 0 0 0]; } e { type scalar; }");
    const fs::path s = dir / "particles" / "s";
    era::test::writeText(s / "id", header("labelField", "id", "LSB;label=64;scalar=64") + "\n3\n(" +
                                       raw<std::int64_t>({1, -2, 6'000'000'000LL}) + ")\n");
    era::test::writeText(s / "rho", header("scalarField", "rho", "LSB;label=32;scalar=32") + "\n3\n(" +
                                        raw<float>({0.5f, 1.25f, -3.0f}) + ")\n");
    era::test::writeText(s / "x", header("vectorField", "x", "MSB;label=32;scalar=64") + "\n3\n(" +
                                      raw<double>({0.1, 0, 0, 0.2, 0, 0, 1e-300, 0, 0}, true) + ")\n");
    // Ascii with a one-line list and no count, comments, a `+` sign: what other tools write.
    era::test::writeText(s / "e", "FoamFile { version 2.0; format ascii; class scalarField; object e; }\n"
                                  "// energy\n(1e5 /* mid */ +2.5e5\n-7)\n");

    ParticleStore<1> store;
    readParticleFields(dir, store);
    EXPECT_EQ(store.label("id"), (std::vector<std::int64_t>{1, -2, 6'000'000'000LL}));
    EXPECT_EQ(store.scalar("rho"), (std::vector<double>{0.5, 1.25, -3.0}));
    EXPECT_EQ(store.vector("x")[0][0], 0.1);
    EXPECT_EQ(store.vector("x")[1][0], 0.2);
    EXPECT_EQ(store.vector("x")[2][0], 1e-300);
    EXPECT_EQ(store.scalar("e"), (std::vector<double>{1e5, 2.5e5, -7}));
    EXPECT_EQ(store.info("e").dims, Dimensions::none());

    era::test::writeText(s / "rho", header("scalarField", "rho", "LSB;label=32;scalar=128") + "\n3\n(" +
                                        std::string(48, '\0') + ")\n");
    try {
        ParticleStore<1> again;
        readParticleFields(dir, again);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("scalar=128"), std::string::npos) << e.what();
        EXPECT_EQ(e.where().file, (s / "rho").string());
    }
}

TEST(ParticleFieldIO, uniformListAndShortForms) {
    ScratchDir scratch;
    const fs::path dir = scratch / "0";
    writeSets(dir, "h { type scalar; } id { type label; } v { type vector; }");
    const fs::path s = dir / "particles" / "s";
    const std::string head = "FoamFile { version 2.0; format ascii; class %; object f; }\n";
    auto withClass = [&](const std::string& cls) { return era::test::replaceOnce(head, "%", cls); };
    era::test::writeText(s / "h", withClass("scalarField") + "3{0.002}\n");
    era::test::writeText(s / "id", withClass("labelField") + "3(4 8 15)\n");
    era::test::writeText(s / "v", withClass("vectorField") + "List<vector> 3((1 0 0)(2 0 0) (3 0 0))\n");
    ParticleStore<1> store;
    readParticleFields(dir, store);
    EXPECT_EQ(store.scalar("h"), (std::vector<double>(3, 0.002)));
    EXPECT_EQ(store.label("id"), (std::vector<std::int64_t>{4, 8, 15}));
    EXPECT_EQ(store.vector("v")[2][0], 3.0);

    era::test::writeText(s / "id", withClass("labelField") + "3(4 8.5 15)\n");
    ParticleStore<1> bad;
    try {
        readParticleFields(dir, bad);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("expected an integer label, found '8.5'"), std::string::npos) << e.what();
        EXPECT_EQ(e.where().line, 2);
    }
}

TEST(ParticleFieldIO, badParticleSets) {
    ScratchDir scratch;
    const fs::path dir = scratch / "0";
    era::test::writeText(dir / "particles" / "particleSets",
                         "FoamFile { version 2.0; format ascii; class dictionary; object particleSets; }\n"
                         "dimension 2;\nsets { s { material air; size 3; } }\n"
                         "fields { x { type vektor; } }\n");
    try {
        readParticleSetsInfo(dir);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("vektor"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("vector"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("particleSets"), std::string::npos) << e.what();
    }
    era::test::writeText(dir / "particles" / "particleSets",
                         "FoamFile { version 2.0; format ascii; class dictionary; object particleSets; }\n"
                         "dimension 3;\ngeometry axisymmetric;\nsets { }\n");
    EXPECT_THROW(readParticleSetsInfo(dir), Error);
    EXPECT_THROW(writeParticleFields(dir, ParticleStore<3>{}, FieldWriteOptions{}, "axisymmetric"), Error);
    EXPECT_THROW(writeParticleFields(dir, ParticleStore<2>{}, FieldWriteOptions{}, "spherical"), Error);
}
