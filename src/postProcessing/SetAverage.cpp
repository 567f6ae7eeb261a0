// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/SetAverage.hpp"

#include "core/Error.hpp"
#include "postProcessing/BlockSum.hpp"
#include "postProcessing/NumberFormat.hpp"

#include <algorithm>

namespace era {

template <int D>
SetAverage<D>::SetAverage(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject<D>(name, dict, context) {
    setName_ = dict.get<std::string>("set");
    setWhere_ = dict.where("set");
    fieldNames_ = dict.get<std::vector<std::string>>("fields");
    fieldsWhere_ = dict.where("fields");
    if (fieldNames_.empty())
        throw Error(str() << "setAverage '" << name << "': the fields list is empty", fieldsWhere_);
    if (dict.found("region")) {
        if (!dict.isDict("region"))
            throw Error(str() << "setAverage '" << name << "': 'region' must be a box { min (..); max (..); }",
                        dict.where("region"));
        const Dictionary& box = dict.subDict("region");
        BoundingBox3 region{box.getVector("min", Dimensions::length()), box.getVector("max", Dimensions::length())};
        for (int d = 0; d < D; ++d)
            if (!(region.min[d] < region.max[d]))
                throw Error(str() << "setAverage '" << name << "': the region needs min < max in each of the " << D
                                  << " components",
                            box.where("max"));
        region_ = region;
    }
}

template <int D>
void SetAverage<D>::prepare(const ParticleStore<D>& store) {
    if (!store.findSet(setName_)) {
        std::vector<std::string> sets;
        for (const ParticleSet& s : store.sets()) sets.push_back(s.name);
        std::string msg = "setAverage '" + this->name() + "': unknown particle set '" + setName_ + "'";
        const std::string near = closestMatch(setName_, sets);
        if (!near.empty()) msg += " (did you mean '" + near + "'?)";
        msg += "\nThe particle sets are " + joinChoices(sets);
        throw Error(msg, setWhere_);
    }
    fieldTypes_ = this->sampledFieldTypes(store, fieldNames_, fieldsWhere_);
    if (!store.has("m") || store.info("m").type != FieldType::Scalar)
        throw Error(str() << "setAverage '" << this->name() << "': the store has no mass field 'm'", this->where());
}

template <int D>
std::vector<Real> SetAverage<D>::average(const ParticleStore<D>& store, const ParticleSet& set,
                                         const std::vector<std::string>& fields, const BoundingBox3* region) {
    const std::vector<Real>& m = store.scalar("m");
    const auto* x = region ? &store.vector("x") : nullptr;
    auto inside = [&](Index i) {
        if (!region) return true;
        for (int d = 0; d < D; ++d)
            if ((*x)[i][d] < region->min[d] || (*x)[i][d] > region->max[d]) return false;
        return true;
    };
    std::vector<const std::vector<Real>*> scalars;
    std::vector<const std::vector<typename Dim<D>::Vector>*> vectors;
    std::vector<int> kind;  // 0 scalar, 1 vector, in field order
    for (const std::string& f : fields) {
        if (store.info(f).type == FieldType::Vector) {
            vectors.push_back(&store.vector(f));
            kind.push_back(1);
        } else {
            scalars.push_back(&store.scalar(f));
            kind.push_back(0);
        }
    }
    const std::size_t nc = scalars.size() + D * vectors.size();  // weighted-sum columns
    const std::size_t stride = nc + 1;                            // + sum(m)

    const std::vector<Real> total = blockSums(set.begin, set.end, stride + 1, [&](Index i, Real* s) {
        if (!inside(i)) return;
        const auto k = static_cast<std::size_t>(i);
        const Real mi = m[k];
        std::size_t c = 0;
        for (auto* f : scalars) s[c++] += mi * (*f)[k];
        for (auto* f : vectors)
            for (int d = 0; d < D; ++d) s[c++] += mi * (*f)[k][d];
        s[nc] += mi;
        s[nc + 1] += 1;
    });
    const Real n = total[nc + 1];  // the particles averaged over

    const Real mass = total[nc];
    const Real inv = mass != 0 ? 1 / mass : std::numeric_limits<Real>::quiet_NaN();
    // Back to field order (the sums above are scalars first, then vectors).
    std::vector<Real> out;
    std::size_t si = 0, vi = 0;
    for (int k : kind) {
        if (k == 0) {
            out.push_back(total[si++] * inv);
        } else {
            const std::size_t base = scalars.size() + D * vi++;
            for (int d = 0; d < D; ++d) out.push_back(total[base + static_cast<std::size_t>(d)] * inv);
        }
    }
    out.push_back(mass);
    out.push_back(n);
    return out;
}

template <int D>
void SetAverage<D>::execute(const ParticleStore<D>& store, double time) {
    const int p = this->context().writePrecision;
    if (!file_) {
        const auto path = this->outputDirectory() / "setAverage.dat";
        file_ = std::make_unique<std::ofstream>(path, std::ios::out | std::ios::trunc);
        if (!*file_)
            throw Error(str() << "setAverage '" << this->name() << "': cannot open " << path.string()
                              << " for writing",
                        this->where());
        *file_ << "# setAverage of set " << setName_ << ": mass-weighted sum(m f)/sum(m)\n# Time";
        for (std::size_t k = 0; k < fieldNames_.size(); ++k) {
            if (fieldTypes_[k] == FieldType::Vector)
                *file_ << '\t' << fieldNames_[k] << "_x\t" << fieldNames_[k] << "_y\t" << fieldNames_[k] << "_z";
            else
                *file_ << '\t' << fieldNames_[k];
        }
        *file_ << "\tmass\tcount\n" << std::flush;
    }

    const ParticleSet& set = store.set(setName_);
    const std::vector<Real> values = average(store, set, fieldNames_, region_ ? &*region_ : nullptr);
    std::string row = formatNumber(time, p);
    std::size_t c = 0;
    for (std::size_t k = 0; k < fieldNames_.size(); ++k) {
        if (fieldTypes_[k] == FieldType::Vector) {
            for (int d = 0; d < 3; ++d) row += '\t' + (d < D ? formatNumber(values[c++], p) : std::string("0"));
        } else {
            row += '\t' + formatNumber(values[c++], p);
        }
    }
    row += '\t' + formatNumber(values[c], p) + '\t' + std::to_string(static_cast<long long>(values[c + 1]));
    *file_ << row << '\n' << std::flush;
    if (!*file_)
        throw Error(str() << "setAverage '" << this->name() << "': writing "
                          << (this->outputDirectory() / "setAverage.dat").string() << " failed",
                    this->where());
}

template class SetAverage<1>;
template class SetAverage<2>;
template class SetAverage<3>;

ERA_REGISTER_FUNCTION_OBJECT(SetAverage, "setAverage")

}  // namespace era
