// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/JetTip.hpp"

#include "core/Error.hpp"
#include "postProcessing/NumberFormat.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace era {

template <int D>
JetTip<D>::JetTip(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject<D>(name, dict, context) {
    sets_ = dict.get<std::vector<std::string>>("sets");
    setsWhere_ = dict.where("sets");
    if (sets_.empty()) throw Error(str() << "jetTip '" << name << "': 'sets' names no particle set", setsWhere_);
    const Vector3 origin = dict.found("origin") ? dict.getVector("origin", Dimensions::length()) : Vector3::Zero();
    const Vector3 direction = dict.getVector("direction", Dimensions::none());
    if (!(direction.norm() > 0))
        throw Error(str() << "jetTip '" << name << "': 'direction' must be a non-zero vector", dict.where("direction"));
    for (int d = 0; d < D; ++d) origin_[d] = origin[d], direction_[d] = direction[d];
    if (!(direction_.norm() > 0.999 * direction.norm()))
        throw Error(str() << "jetTip '" << name << "': 'direction' has a component out of the " << D << "D space",
                    dict.where("direction"));
    direction_.normalize();
    radius_ = dict.getScalarOrDefault("radius", Dimensions::length(), great);
    if (!(radius_ > 0)) throw Error(str() << "jetTip '" << name << "': 'radius' must be > 0", dict.where("radius"));
    minimumSpeed_ = dict.getScalarOrDefault("minimumSpeed", Dimensions::velocity(), 0);
    minimumNeighbours_ = dict.getOrDefault<long long>("minimumNeighbours", 2);
    if (minimumNeighbours_ < 0)
        throw Error(str() << "jetTip '" << name << "': 'minimumNeighbours' must be >= 0",
                    dict.where("minimumNeighbours"));
}

template <int D>
void JetTip<D>::prepare(const ParticleStore<D>& store) {
    for (const auto& s : sets_) {
        if (store.findSet(s)) continue;
        std::vector<std::string> names;
        for (const ParticleSet& set : store.sets()) names.push_back(set.name);
        throw Error(str() << "jetTip '" << this->name() << "': unknown particle set '" << s << "'; the sets are "
                          << joinChoices(names),
                    setsWhere_);
    }
    for (const char* field : {"x", "v", "h"})
        if (!store.has(field))
            throw Error(str() << "jetTip '" << this->name() << "': the store has no field '" << field << "'",
                        this->where());
}

template <int D>
JetHead JetTip<D>::measure(const ParticleStore<D>& store) const {
    const auto& x = store.vector("x");
    const auto& v = store.vector("v");
    const auto& h = store.scalar("h");
    std::vector<Index> jet;
    JetHead head;
    head.fastest = -great;
    for (const auto& name : sets_) {
        const ParticleSet& s = store.set(name);
        for (Index i = s.begin; i < s.end; ++i) {
            const Vector r = x[i] - origin_;
            const Real along = r.dot(direction_);
            const Real speed = v[i].dot(direction_);
            if ((r - along * direction_).norm() > radius_ || !(speed > minimumSpeed_)) continue;
            jet.push_back(i);
            head.fastest = std::max(head.fastest, speed);
        }
    }
    head.count = static_cast<Index>(jet.size());
    if (jet.empty()) return head;
    // foremost first; the head is the first that is not a stray
    std::sort(jet.begin(), jet.end(), [&](Index a, Index b) {
        const Real za = (x[a] - origin_).dot(direction_), zb = (x[b] - origin_).dot(direction_);
        return za > zb || (za == zb && a < b);
    });
    for (Index candidate : jet) {
        const Real reach = 2 * h[candidate];
        long long neighbours = 0;
        Real sum = 0;
        for (Index j : jet)
            if ((x[j] - x[candidate]).norm() <= reach) ++neighbours, sum += v[j].dot(direction_);
        if (neighbours - 1 < minimumNeighbours_) continue;
        head.found = true;
        head.position = (x[candidate] - origin_).dot(direction_);
        head.velocity = sum / static_cast<Real>(neighbours);
        return head;
    }
    return head;
}

template <int D>
void JetTip<D>::execute(const ParticleStore<D>& store, double time) {
    const int p = this->context().writePrecision;
    const auto path = this->outputDirectory() / "jetTip.dat";
    if (!file_) {
        file_ = std::make_unique<std::ofstream>(path, std::ios::out | std::ios::trunc);
        if (!*file_)
            throw Error(str() << "jetTip '" << this->name() << "': cannot open " << path.string() << " for writing",
                        this->where());
        *file_ << "# jetTip of sets";
        for (const auto& s : sets_) *file_ << ' ' << s;
        *file_ << ": the head (foremost jet particle with >= " << minimumNeighbours_
               << " jet neighbours within 2 h), along the axis\n# Time\tposition\tvelocity\tfastest\tcount\n";
    }
    const JetHead head = measure(store);
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    *file_ << formatNumber(time, p) << '\t' << formatNumber(head.found ? head.position : nan, p) << '\t'
           << formatNumber(head.found ? head.velocity : nan, p) << '\t'
           << formatNumber(head.count > 0 ? head.fastest : nan, p) << '\t' << head.count << '\n'
           << std::flush;
    if (!*file_)
        throw Error(str() << "jetTip '" << this->name() << "': writing " << path.string() << " failed", this->where());
}

template class JetTip<1>;
template class JetTip<2>;
template class JetTip<3>;

ERA_REGISTER_FUNCTION_OBJECT(JetTip, "jetTip")

}  // namespace era
