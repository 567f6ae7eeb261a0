// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/VtkOutput.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <vector>

namespace era {

namespace fs = std::filesystem;

namespace {

bool sameTime(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

/// The `<index>` of a file named `..._<index>.vtp`, or -1.
long long indexOfFile(const std::string& file) {
    const std::string stem = fs::path(file).stem().string();
    const std::size_t u = stem.rfind('_');
    if (u == std::string::npos || u + 1 >= stem.size()) return -1;
    long long value = 0;
    for (std::size_t i = u + 1; i < stem.size(); ++i) {
        if (stem[i] < '0' || stem[i] > '9') return -1;
        if (value > 1'000'000'000'000LL) return -1;
        value = 10 * value + (stem[i] - '0');
    }
    return value;
}

}  // namespace

template <int D>
VtkOutput<D>::VtkOutput(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject<D>(name, dict, context, "writeTime") {
    const std::string format = dict.getWordOrDefault("format", {"ascii", "binary"}, "binary");
    options_.ascii = format == "ascii";
    const std::vector<std::string>& names = vtkCompressionNames();
    const std::string compression = dict.getWordOrDefault("compression", names, names.front());
    options_.compression =
        static_cast<VtkCompression>(std::find(names.begin(), names.end(), compression) - names.begin());
}

template <int D>
std::string VtkOutput<D>::fileName(const std::string& set, long long index) {
    char digits[32];
    std::snprintf(digits, sizeof digits, "%06lld", index);
    return set + "/" + set + "_" + digits + ".vtp";
}

template <int D>
void VtkOutput<D>::openCollection() {
    const CaseLayout& layout = this->layout();
    std::error_code ec;
    fs::create_directories(layout.vtk(), ec);
    if (ec)
        throw Error(str() << "vtk '" << this->name() << "': cannot create directory " << layout.vtk().string() << ": "
                          << ec.message(),
                    this->where());
    pvd_ = std::make_unique<PvdCollection>(layout.vtk() / (layout.name() + ".pvd"));

    double start = 0;
    if (!this->context().postProcess && CaseLayout::isTimeName(this->context().startTimeName, &start))
        pvd_->truncateAfter(start);

    std::vector<double> times;
    long long next = 0;
    for (const auto& d : pvd_->dataSets()) {
        times.push_back(d.time);
        next = std::max(next, indexOfFile(d.file) + 1);
    }
    std::sort(times.begin(), times.end());
    long long distinct = 0;
    for (std::size_t k = 0; k < times.size(); ++k)
        if (k == 0 || !sameTime(times[k], times[k - 1])) ++distinct;
    nextIndex_ = std::max(next, distinct);
}

template <int D>
long long VtkOutput<D>::indexFor(double time) {
    for (const auto& d : pvd_->dataSets()) {
        if (!sameTime(d.time, time)) continue;
        const long long k = indexOfFile(d.file);
        if (k >= 0) return k;
    }
    return nextIndex_++;
}

template <int D>
void VtkOutput<D>::execute(const ParticleStore<D>& store, double time) {
    if (!pvd_) openCollection();
    const long long index = indexFor(time);
    const fs::path vtkDir = this->layout().vtk();
    // One set a thread, the largest first (each writer compresses its file alone); a set left alone
    // on its thread copies its arrays serially, a single set with every thread. The error of the
    // first failing set in set order is the one reported.
    const std::vector<ParticleSet>& sets = store.sets();
    std::vector<std::size_t> order(sets.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sets[a].size() > sets[b].size(); });
    std::vector<std::exception_ptr> failures(sets.size());
    const auto count = static_cast<std::ptrdiff_t>(sets.size());
#pragma omp parallel for schedule(dynamic, 1) if (count > 1)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
        const ParticleSet& set = sets[order[static_cast<std::size_t>(k)]];
        try {
            writeVtkSet<D>(vtkDir / fileName(set.name, index), store, set, time, options_);
        } catch (...) {
            failures[order[static_cast<std::size_t>(k)]] = std::current_exception();
        }
    }
    for (const std::exception_ptr& failure : failures)
        if (failure) std::rethrow_exception(failure);
    for (const ParticleSet& set : sets) pvd_->add(time, set.name, fs::path(fileName(set.name, index)));
    pvd_->write();
}

template class VtkOutput<1>;
template class VtkOutput<2>;
template class VtkOutput<3>;

ERA_REGISTER_FUNCTION_OBJECT(VtkOutput, "vtk")

}  // namespace era
