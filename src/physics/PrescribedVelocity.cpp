// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Particle sets that move with a prescribed constant velocity whatever the forces on them:
///   pistons, clamps (value 0), rigid anvils or projectiles made of particles. The sets' velocity
///   is set to `value` at the start and their acceleration is zeroed in the `constraints` stage,
///   after every force. They interact with the other particles as material of their own sets
///   (their density, pressure and stress evolve), but do not move otherwise.
///
/// Usage (constant/sphProperties)
///   packages
///   {
///       hydrodynamics { ... }
///       clamp { type prescribedVelocity; sets (clampedEnd); value (0 0 0) [m/s]; }
///   }

#include "physics/Package.hpp"

#include <algorithm>

namespace era {

template <int D>
class PrescribedVelocity final : public Package<D> {
public:
    using Vector = typename Dim<D>::Vector;

    PrescribedVelocity(const std::string& name, const Dictionary& dict, const PackageContext&)
        : Package<D>(name),
          sets_(dict.get<std::vector<std::string>>("sets")),
          value3_(dict.getVector("value", Dimensions::velocity())),
          where_(dict.where("sets")) {
        for (int k = D; k < 3; ++k)
            if (value3_[k] != 0)
                throw Error(str() << "prescribed velocity has a component out of the " << D << "D space: ("
                                  << value3_.transpose() << ")",
                            dict.where("value"));
        if (sets_.empty()) throw Error("'sets' names no particle set", where_);
        value_ = toDim<D>(value3_);
    }

    void registerFields(ParticleStore<D>& store, EvolvedFields&) override {
        store.addVectorField("dvdt", Dimensions::acceleration());
    }

    void initialise(ParticleStore<D>& store) override {
        requireSets(store, sets_, "particle set", where_);
        auto& v = store.vector("v");
        forEachParticle(store, [&](Index i) { v[i] = value_; });
    }

    std::vector<Stage> stages() const override { return {Stage::constraints}; }

    void run(Stage, ParticleStore<D>& store, double) override {
        auto& a = store.vector("dvdt");
        forEachParticle(store, [&](Index i) { a[i].setZero(); });
    }

private:
    template <class F>
    void forEachParticle(const ParticleStore<D>& store, F&& f) const {
        for (const auto& s : store.sets())
            if (std::find(sets_.begin(), sets_.end(), s.name) != sets_.end())
                for (Index i = s.begin; i < s.end; ++i) f(i);
    }

    std::vector<std::string> sets_;
    Vector3 value3_;
    Vector value_;
    SourceLocation where_;
};

ERA_REGISTER_DIMS(Package, PrescribedVelocity, "prescribedVelocity")

}  // namespace era
