// SPDX-License-Identifier: GPL-3.0-or-later
#include "physics/DomainBox.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <sstream>

namespace era {

namespace fs = std::filesystem;

template <int D>
DomainBox<D>::DomainBox(const Dictionary& sphProperties) {
    if (!sphProperties.found("domain")) return;
    if (!sphProperties.isDict("domain"))
        throw Error("'domain' must be a dictionary: domain { min (..) [m]; max (..) [m]; }",
                    sphProperties.where("domain"));
    const Dictionary& dict = sphProperties.subDict("domain");
    const Vector3 lo = dict.getVector("min", Dimensions::length()), hi = dict.getVector("max", Dimensions::length());
    for (int d = 0; d < D; ++d) {
        if (!std::isfinite(lo[d]) || !std::isfinite(hi[d]) || !(lo[d] < hi[d]))
            throw Error(str() << "the domain box needs min < max in each of the " << D << " components; component "
                              << d << " has min " << lo[d] << ", max " << hi[d],
                        dict.where("max"));
        min_[d] = lo[d];
        max_[d] = hi[d];
    }
    active_ = true;
}

template <int D>
Index DomainBox<D>::apply(ParticleStore<D>& store) {
    if (!active_) return 0;
    const auto& x = store.vector("x");
    std::vector<char> outside(store.size(), 0);
    Index count = 0;
    for (Index i = 0; i < store.size(); ++i) {
        if (!x[i].allFinite()) continue;  // the state check's business
        if (((x[i] - min_).array() < 0).any() || ((x[i] - max_).array() > 0).any()) outside[i] = 1, ++count;
    }
    if (count == 0) return 0;
    auto& ledger = store.removedTotals();
    ledger.resize(D + 3, 0);
    const auto& m = store.scalar("m");
    const auto& v = store.vector("v");
    const Real* e = store.has("e") ? store.scalar("e").data() : nullptr;
    for (const auto& s : store.sets()) {
        Index inSet = 0;
        for (Index i = s.begin; i < s.end; ++i) {
            if (!outside[i]) continue;
            ++inSet;
            ledger[0] += m[i];
            for (int d = 0; d < D; ++d) ledger[1 + d] += m[i] * v[i][d];
            ledger[D + 1] += 0.5 * m[i] * v[i].squaredNorm();
            if (e) ledger[D + 2] += m[i] * e[i];
        }
        if (inSet > 0) removedBySet_[s.name] += inSet, pending_[s.name] += inSet;
    }
    store.remove(outside);
    removed_ = std::move(outside);
    return count;
}

template <int D>
std::string DomainBox<D>::report(const std::string& timeName, long long step) {
    if (pending_.empty()) return {};
    long long count = 0;
    for (const auto& entry : pending_) count += entry.second;
    std::ostringstream os;
    os << "Domain box: removed " << count << " particle" << (count == 1 ? "" : "s") << " by time " << timeName
       << " (step " << step << "):";
    for (const auto& [name, n] : pending_) os << " " << name << " " << n << " (" << removedBySet_[name] << " so far)";
    pending_.clear();
    return os.str();
}

template <int D>
void DomainBox<D>::write(const fs::path& timeDir, const ParticleStore<D>& store) const {
    if (removedBySet_.empty()) return;
    fs::create_directories(timeDir / "uniform");
    const fs::path file = timeDir / "uniform" / "removedParticles";
    Dictionary dict("uniform/removedParticles", file.string());
    Dictionary& sets = dict.addDict("sets");
    for (const auto& [name, count] : removedBySet_) sets.set(name, count);
    // numbers in their shortest exact form: a restart reads the same totals back
    std::vector<Token> totals{Token::makePunctuation('(')};
    for (Real v : store.removedTotals()) totals.push_back(Token::makeNumber(v));
    totals.push_back(Token::makePunctuation(')'));
    dict.set("totals", totals);
    FoamFileHeader header;
    header.location = "uniform";
    header.object = "removedParticles";
    writeDictionaryFile(file, dict, header);
}

template <int D>
void DomainBox<D>::read(const fs::path& timeDir, ParticleStore<D>& store) {
    const fs::path file = timeDir / "uniform" / "removedParticles";
    if (!fs::exists(file)) return;
    const Dictionary dict = Dictionary::readFile(file);
    const Dictionary& sets = dict.subDict("sets");
    for (const auto& name : sets.keys()) removedBySet_[name] = sets.get<long long>(name);
    const auto totals = dict.get<std::vector<Real>>("totals");
    if (totals.size() != static_cast<std::size_t>(D + 3))
        throw Error(str() << "'totals' must have " << D + 3 << " numbers (mass, " << D
                          << " momentum components, kinetic, internal), not " << totals.size(),
                    dict.where("totals"));
    store.removedTotals() = totals;
}

template class DomainBox<1>;
template class DomainBox<2>;
template class DomainBox<3>;

}  // namespace era
