// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Helpers shared by the io unit tests: a scratch directory per test, whole-file read/write, and
/// a particle store filled with reproducible values that use all 17 significant digits.

#include "particles/ParticleStore.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

namespace era::test {

namespace fs = std::filesystem;

/// A fresh directory under the system temporary directory, removed at the end of the test.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string("eraIo-") + std::to_string(::getpid()) + "-" +
                           (info ? std::string(info->test_suite_name()) + "." + info->name() : std::string("x"));
        for (char& c : name)
            if (c == '/') c = '_';
        path_ = fs::temp_directory_path() / name;
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }
    fs::path operator/(const std::string& p) const { return path_ / p; }

private:
    fs::path path_;
};

inline std::string readText(const fs::path& file) {
    std::ifstream is(file, std::ios::binary);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

inline void writeText(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream os(file, std::ios::binary | std::ios::trunc);
    os << text;
}

/// Replace the first occurrence of `from` (which must be present) by `to`.
inline std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << "'" << from << "' not found";
    if (pos != std::string::npos) text.replace(pos, from.size(), to);
    return text;
}

/// 1-based line number of byte offset `pos`.
inline int lineAt(const std::string& text, std::size_t pos) {
    int line = 1;
    for (std::size_t i = 0; i < pos && i < text.size(); ++i)
        if (text[i] == '\n') ++line;
    return line;
}

/// Sets "liner" (n1 particles, copper) and "plate" (n2, steel) with fields x v m rho e h S id.
template <int D>
ParticleStore<D> makeStore(Index n1, Index n2, unsigned seed = 42, bool withTensor = true) {
    ParticleStore<D> store;
    auto& x = store.addVectorField("x", Dimensions::length());
    auto& v = store.addVectorField("v", Dimensions::velocity());
    auto& m = store.addScalarField("m", Dimensions::mass());
    auto& rho = store.addScalarField("rho", Dimensions::density());
    auto& e = store.addScalarField("e", Dimensions::specificEnergy());
    auto& h = store.addScalarField("h", Dimensions::length());
    std::vector<typename ParticleStore<D>::Tensor>* S = nullptr;
    if (withTensor) S = &store.addTensorField("S", Dimensions::pressure());
    auto& id = store.addLabelField("id");
    store.addSet("liner", "copper", n1);
    store.addSet("plate", "steel4340", n2);

    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (Index i = 0; i < store.size(); ++i) {
        const auto k = static_cast<std::size_t>(i);
        for (int d = 0; d < D; ++d) {
            x[k][d] = u(gen) * 0.05;
            v[k][d] = u(gen) * 1500;
        }
        m[k] = 1e-6 * (1.5 + u(gen));
        rho[k] = 7850 + 100 * u(gen);
        e[k] = u(gen) * 1e5;
        h[k] = 1e-3 * (2 + u(gen));
        if (S)
            for (int r = 0; r < D; ++r)
                for (int c = 0; c < D; ++c) (*S)[k](r, c) = 1e8 * u(gen);
        id[k] = 1000 + 7 * i;
    }
    return store;
}

}  // namespace era::test
