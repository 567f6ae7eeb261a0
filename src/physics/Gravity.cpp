// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Uniform body force: dv/dt += g for every particle. With no other package the particles
///   move ballistically, x(t) = x0 + v0 t + g t^2 / 2, which the leapfrog integrator reproduces
///   to round-off (tutorials/basic/ballisticCloud verifies it).
///
/// Usage (constant/sphProperties)
///   packages { gravity { value (0 -9.81 0) [m/s^2]; } }

#include "physics/Package.hpp"

namespace era {

template <int D>
class Gravity final : public Package<D> {
public:
    using Vector = typename Dim<D>::Vector;

    Gravity(const std::string& name, const Dictionary& dict, const PackageContext&)
        : Package<D>(name), g3_(dict.getVector("value", Dimensions::acceleration())) {
        for (int k = D; k < 3; ++k)
            if (g3_[k] != 0)
                throw Error(str() << "gravity has a component out of the " << D << "D plane: (" << g3_.transpose()
                                  << ")",
                            dict.where("value"));
        g_ = toDim<D>(g3_);
    }

    void registerFields(ParticleStore<D>& store, EvolvedFields&) override {
        store.addVectorField("dvdt", Dimensions::acceleration());
    }
    std::vector<Stage> stages() const override { return {Stage::forces}; }
    void run(Stage, ParticleStore<D>& store, double) override {
        auto& a = store.vector("dvdt");
        const Index n = store.size();
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) a[i] += g_;
    }

private:
    Vector3 g3_;
    Vector g_;
};

ERA_REGISTER_DIMS(Package, Gravity, "gravity")

}  // namespace era
