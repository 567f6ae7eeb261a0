// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/Probes.hpp"

#include "core/Error.hpp"
#include "postProcessing/NumberFormat.hpp"

#include <cmath>

namespace era {

template <int D>
NearestParticle nearestParticle(const std::vector<typename Dim<D>::Vector>& x, const typename Dim<D>::Vector& p) {
    const Index n = static_cast<Index>(x.size());
    Index best = -1;
    Real bestD2 = std::numeric_limits<Real>::infinity();
#pragma omp parallel if (n > 20000)
    {
        Index localBest = -1;
        Real localD2 = std::numeric_limits<Real>::infinity();
#pragma omp for schedule(static) nowait
        for (Index i = 0; i < n; ++i) {
            const Real d2 = (x[static_cast<std::size_t>(i)] - p).squaredNorm();
            if (d2 < localD2) {
                localD2 = d2;
                localBest = i;
            }
        }
#pragma omp critical(eraNearestParticle)
        {
            if (localBest >= 0 && (localD2 < bestD2 || (localD2 == bestD2 && localBest < best))) {
                bestD2 = localD2;
                best = localBest;
            }
        }
    }
    NearestParticle out;
    out.index = best;
    if (best >= 0) out.distance = std::sqrt(bestD2);
    return out;
}

template <int D>
Probes<D>::Probes(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject<D>(name, dict, context) {
    fieldNames_ = dict.get<std::vector<std::string>>("fields");
    fieldsWhere_ = dict.where("fields");
    if (fieldNames_.empty())
        throw Error(str() << "probes '" << name << "': the fields list is empty", fieldsWhere_);

    TokenStream ts = dict.stream("probeLocations");
    std::optional<Unit> unit = ts.readUnitIfPresent();
    locations_ = ts.readVectorList();
    if (!unit) unit = ts.readUnitIfPresent();
    ts.checkEnd();
    if (unit) {
        if (unit->dims != Dimensions::length())
            throw Error(str() << "probes '" << name << "': the unit [" << unit->text << "] of probeLocations is "
                              << unit->dims.toString() << ", not a length",
                        dict.where("probeLocations"));
        for (Vector3& p : locations_) p *= unit->factor;
    }
    if (locations_.empty())
        throw Error(str() << "probes '" << name << "': probeLocations is empty", dict.where("probeLocations"));

    dict.getWordOrDefault("interpolation", {"nearest"}, "nearest");
    if (dict.found("maxDistance")) {
        maxDistance_ = dict.getScalar("maxDistance", Dimensions::length());
        if (!(maxDistance_ > 0))
            throw Error(str() << "probes '" << name << "': maxDistance " << maxDistance_ << " must be > 0",
                        dict.where("maxDistance"));
    }
}

template <int D>
void Probes<D>::prepare(const ParticleStore<D>& store) {
    fieldTypes_ = this->sampledFieldTypes(store, fieldNames_, fieldsWhere_);
    if (!store.has("x") || store.info("x").type != FieldType::Vector)
        throw Error(str() << "probes '" << this->name() << "': the store has no position field 'x'", this->where());
    if (maxDistance_ < 0 && (!store.has("h") || store.info("h").type != FieldType::Scalar))
        throw Error(str() << "probes '" << this->name()
                          << "': no smoothing-length field 'h' for the default maxDistance (2 h); "
                             "give maxDistance",
                    this->where());
}

template <int D>
void Probes<D>::openFiles(const std::vector<char>& found) {
    const int p = this->context().writePrecision;
    const std::size_t w = static_cast<std::size_t>(p) + 7;
    const auto dir = this->outputDirectory();

    std::string header;
    for (std::size_t i = 0; i < locations_.size(); ++i) {
        header += "# Probe " + std::to_string(i) + ' ' + formatVector(locations_[i], p);
        if (!found[i]) header += "  # Not Found";
        header += '\n';
    }
    header += '#' + padLeft("Probe", w - 1);
    for (std::size_t i = 0; i < locations_.size(); ++i) header += ' ' + padLeft(std::to_string(i), w);
    header += '\n';
    header += '#' + padLeft("Time", w - 1) + '\n';

    files_.clear();
    for (const std::string& field : fieldNames_) {
        const auto file = dir / field;
        auto os = std::make_unique<std::ofstream>(file, std::ios::out | std::ios::trunc);
        if (!*os)
            throw Error(str() << "probes '" << this->name() << "': cannot open " << file.string() << " for writing",
                        this->where());
        *os << header << std::flush;
        files_.push_back(std::move(os));
    }
}

template <int D>
void Probes<D>::execute(const ParticleStore<D>& store, double time) {
    const auto& x = store.vector("x");
    const std::vector<Real>* h = maxDistance_ < 0 ? &store.scalar("h") : nullptr;

    const std::size_t nProbes = locations_.size();
    std::vector<Index> nearest(nProbes, -1);
    std::vector<char> found(nProbes, 0);
    for (std::size_t i = 0; i < nProbes; ++i) {
        const NearestParticle np = nearestParticle<D>(x, toDim<D>(locations_[i]));
        nearest[i] = np.index;
        if (np.index < 0) continue;
        const Real limit = h ? 2 * (*h)[static_cast<std::size_t>(np.index)] : maxDistance_;
        found[i] = np.distance <= limit;
    }

    if (files_.empty()) {
        openFiles(found);
        std::string missing;
        int nMissing = 0;
        for (std::size_t i = 0; i < nProbes; ++i) {
            if (found[i]) continue;
            ++nMissing;
            missing += "\n    probe " + std::to_string(i) + ' ' + formatVector(locations_[i], 6);
        }
        if (nMissing > 0)
            warning(str() << "probes '" << this->name() << "': " << nMissing << " of " << nProbes
                          << " probes not found (no particle within "
                          << (h ? std::string("2 h") : "maxDistance " + formatNumber(maxDistance_, 6))
                          << "); their values are written as -1e+300:" << missing,
                    this->where());
    }

    const int p = this->context().writePrecision;
    const std::size_t w = static_cast<std::size_t>(p) + 7;
    const std::string timeColumn = padLeft(formatNumber(time, p), w);
    const std::string notFoundScalar = formatNumber(-great, p);
    const std::string notFoundVector = formatVector(Vector3::Constant(-great), p);

    for (std::size_t k = 0; k < fieldNames_.size(); ++k) {
        std::string row = timeColumn;
        if (fieldTypes_[k] == FieldType::Scalar) {
            const auto& f = store.scalar(fieldNames_[k]);
            for (std::size_t i = 0; i < nProbes; ++i)
                row += ' ' + padLeft(found[i] ? formatNumber(f[static_cast<std::size_t>(nearest[i])], p) : notFoundScalar, w);
        } else {
            const auto& f = store.vector(fieldNames_[k]);
            for (std::size_t i = 0; i < nProbes; ++i) {
                // v1912 pads only the '(' of a vector to the column width.
                const std::string v = found[i]
                                          ? formatVector(toVector3<D>(f[static_cast<std::size_t>(nearest[i])]), p)
                                          : notFoundVector;
                row += ' ' + padLeft("(", w) + v.substr(1);
            }
        }
        std::ofstream& os = *files_[k];
        os << row << '\n' << std::flush;
        if (!os)
            throw Error(str() << "probes '" << this->name() << "': writing "
                              << (this->outputDirectory() / fieldNames_[k]).string() << " failed",
                        this->where());
    }
}

template NearestParticle nearestParticle<1>(const std::vector<Dim<1>::Vector>&, const Dim<1>::Vector&);
template NearestParticle nearestParticle<2>(const std::vector<Dim<2>::Vector>&, const Dim<2>::Vector&);
template NearestParticle nearestParticle<3>(const std::vector<Dim<3>::Vector>&, const Dim<3>::Vector&);

template class Probes<1>;
template class Probes<2>;
template class Probes<3>;

ERA_REGISTER_FUNCTION_OBJECT(Probes, "probes")

}  // namespace era
