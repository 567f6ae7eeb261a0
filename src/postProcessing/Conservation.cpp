// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/Conservation.hpp"

#include "core/Error.hpp"
#include "postProcessing/BlockSum.hpp"
#include "postProcessing/NumberFormat.hpp"

namespace era {

template <int D>
Conservation<D>::Conservation(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject<D>(name, dict, context) {}

template <int D>
std::vector<Real> Conservation<D>::totals(const ParticleStore<D>& store) {
    const auto& m = store.scalar("m");
    const auto& v = store.vector("v");
    const Real* e = store.has("e") ? store.scalar("e").data() : nullptr;
    std::vector<Real> sums = blockSums(0, store.size(), D + 3, [&](Index i, Real* s) {
        s[0] += m[i];
        for (int d = 0; d < D; ++d) s[1 + d] += m[i] * v[i][d];
        s[D + 1] += 0.5 * m[i] * v[i].squaredNorm();
        if (e) s[D + 2] += m[i] * e[i];
    });
    const auto& removed = store.removedTotals();
    for (std::size_t k = 0; k < removed.size() && k < sums.size(); ++k) sums[k] += removed[k];
    return sums;
}

template <int D>
void Conservation<D>::execute(const ParticleStore<D>& store, double time) {
    const int p = this->context().writePrecision;
    const std::vector<Real> t = totals(store);
    const Real energy = t[D + 1] + t[D + 2];
    const auto path = this->outputDirectory() / "conservation.dat";
    if (!file_) {
        file_ = std::make_unique<std::ofstream>(path, std::ios::out | std::ios::trunc);
        if (!*file_)
            throw Error(str() << "conservation '" << this->name() << "': cannot open " << path.string()
                              << " for writing",
                        this->where());
        *file_ << "# conservation: totals over all particles; dE/E0 = (E - E0)/E0 since the first row\n"
               << "# Time\tmass\tmomentum_x\tmomentum_y\tmomentum_z\tkinetic\tinternal\ttotalEnergy\tdE/E0\n";
    }
    if (!haveEnergy0_) {
        energy0_ = energy;
        haveEnergy0_ = true;
    }
    std::string row = formatNumber(time, p) + '\t' + formatNumber(t[0], p);
    for (int d = 0; d < 3; ++d) row += '\t' + (d < D ? formatNumber(t[1 + d], p) : std::string("0"));
    row += '\t' + formatNumber(t[D + 1], p) + '\t' + formatNumber(t[D + 2], p) + '\t' + formatNumber(energy, p);
    row += '\t' + formatNumber(energy0_ != 0 ? (energy - energy0_) / energy0_ : 0.0, p);
    *file_ << row << '\n' << std::flush;
    if (!*file_)
        throw Error(str() << "conservation '" << this->name() << "': writing " << path.string() << " failed",
                    this->where());
}

template <int D>
void Conservation<D>::writeState(Dictionary& state) const {
    if (haveEnergy0_) state.set("energy0", energy0_);
}

template <int D>
void Conservation<D>::readState(const Dictionary& state) {
    if (state.found("energy0")) {
        energy0_ = state.get<Real>("energy0");
        haveEnergy0_ = true;
    }
}

template class Conservation<1>;
template class Conservation<2>;
template class Conservation<3>;

ERA_REGISTER_FUNCTION_OBJECT(Conservation, "conservation")

}  // namespace era
