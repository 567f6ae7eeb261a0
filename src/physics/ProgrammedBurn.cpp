// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Programmed burn of explosive particle sets (the high-explosive burn of production codes:
///   LS-DYNA's *MAT_HIGH_EXPLOSIVE_BURN, OpenRadioss' burn fraction, anchors.md design idea 10).
///   Each explosive particle is lit at
///       t_l,i = min over detonators (t_d + distance(x_i, detonator) / D),
///   the straight-line path from a point, a line segment or a plane (each with its time t_d), D
///   the `detonationVelocity` of the particle's material. From then on its burn fraction grows
///       F_i = min(1, (t - t_l,i) D / (burnWidth h_i)),
///   never decreasing, and in the `burn` stage (after the equation of state) its pressure becomes
///   F_i p(rho_i, e_i) of the products' equation of state (JWL, or a gamma law). The unreacted
///   explosive carries no pressure. The explosive's chemical energy is its initial internal
///   energy (the body's `e`: E0/rho0 for a JWL set), so the total energy of the conservation
///   function object includes it and is conserved through the burn. The lighting times and burn
///   fractions are fields (lightingTime, burnFraction), written to the time directories: a
///   restart reads them (a start directory without them, as eraCaseSetup writes, has them
///   computed from the positions there).
///
/// Usage (constant/sphProperties)
///   packages
///   {
///       hydrodynamics { ... }
///       programmedBurn
///       {
///           sets        (charge);            // the explosive sets (materials with detonationVelocity)
///           burnWidth   1.5;                 // the front's width in smoothing lengths (default 1.5)
///           detonators
///           {
///               top    { type point; position (0 0.1 0) [m]; time 0 [s]; }
///               face   { type plane; point (0 0 0) [m]; normal (1 0 0); time 1e-6 [s]; }
///               seam   { type line; start (0 0 0) [m]; end (0 0.05 0) [m]; }   // time 0
///           }
///       }
///   }

#include "physics/Package.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace era {

template <int D>
class ProgrammedBurn final : public Package<D> {
public:
    using Vector = typename Dim<D>::Vector;

    ProgrammedBurn(const std::string& name, const Dictionary& dict, const PackageContext& context)
        : Package<D>(name), sets_(dict.get<std::vector<std::string>>("sets")), where_(dict.where("sets")) {
        if (sets_.empty()) throw Error("'sets' names no particle set", where_);
        burnWidth_ = dict.getScalarOrDefault("burnWidth", Dimensions::none(), burnWidth_);
        if (!(burnWidth_ > 0) || !std::isfinite(burnWidth_))
            throw Error(str() << "burnWidth must be > 0 (smoothing lengths), not " << burnWidth_, dict.where("burnWidth"));
        const Dictionary* detonators = dict.findDict("detonators");
        if (!detonators || detonators->dictKeys().empty())
            throw Error("programmedBurn needs a 'detonators' dictionary with at least one detonator "
                        "(type point, line or plane)",
                        dict.where());
        for (const auto& key : detonators->dictKeys()) detonators_.push_back(readDetonator(detonators->subDict(key)));
        if (!context.materials)
            throw Error("programmedBurn needs constant/materialProperties (the detonationVelocity of each explosive)",
                        dict.where());
        materials_ = context.materials;
    }

    void registerFields(ParticleStore<D>& store, EvolvedFields&) override {
        store.addScalarField("lightingTime", Dimensions::time(), true, "time the programmed burn lights the particle");
        store.addScalarField("burnFraction", Dimensions::none(), true, "burn fraction F (pressure F p_products)");
    }

    void initialise(ParticleStore<D>& store) override {
        std::vector<std::string> names;
        for (const auto& s : store.sets()) names.push_back(s.name);
        for (const auto& wanted : sets_)
            if (std::find(names.begin(), names.end(), wanted) == names.end())
                throw Error(str() << "particle set '" << wanted << "' does not exist; the sets are " << joinChoices(names),
                            where_);
        velocity_.assign(store.sets().size(), 0);
        for (std::size_t k = 0; k < store.sets().size(); ++k) {
            const auto& s = store.sets()[k];
            if (!burns(s.name)) continue;
            const Dictionary* material = materials_->findDict(s.material);
            if (!material || !material->found("detonationVelocity"))
                throw Error(str() << "explosive set '" << s.name << "': its material '" << s.material
                                  << "' has no detonationVelocity (an explosive of the library, e.g. compositionB, "
                                     "has one)",
                            material ? material->where() : materials_->where());
            velocity_[k] = material->getScalar("detonationVelocity", Dimensions::velocity());
            if (!(velocity_[k] > 0))
                throw Error("detonationVelocity must be > 0", material->where("detonationVelocity"));
        }
        auto& lighting = store.scalar("lightingTime");
        const auto& fraction = store.scalar("burnFraction");
        const bool read = std::any_of(lighting.begin(), lighting.end(), [](Real t) { return t != 0; }) ||
                          std::any_of(fraction.begin(), fraction.end(), [](Real f) { return f != 0; });
        const auto& x = store.vector("x");
        const auto& e = store.scalar("e");
        for (std::size_t k = 0; k < store.sets().size(); ++k) {
            const auto& s = store.sets()[k];
            if (!burns(s.name)) continue;
            for (Index i = s.begin; i < s.end; ++i) {
                if (!read) lighting[i] = lightingTime(x[i], velocity_[k]);
                if (fraction[i] == 0 && !(e[i] > 0))
                    throw Error(str() << "explosive set '" << s.name << "' has an unburnt particle with e = " << e[i]
                                      << " J/kg: its chemical energy is its initial internal energy; give the body "
                                         "`e` (E0/rho0 for a JWL set) in system/caseSetupDict",
                                where_);
            }
        }
    }

    std::vector<Stage> stages() const override { return {Stage::burn}; }

    void run(Stage, ParticleStore<D>& store, double t) override {
        const auto& lighting = store.scalar("lightingTime");
        const auto& h = store.scalar("h");
        auto& fraction = store.scalar("burnFraction");
        auto& p = store.scalar("p");
        for (std::size_t k = 0; k < store.sets().size(); ++k) {
            const auto& s = store.sets()[k];
            if (!burns(s.name)) continue;
            const Real velocity = velocity_[k];
#pragma omp parallel for schedule(static)
            for (Index i = s.begin; i < s.end; ++i) {
                const Real F = std::clamp<Real>((t - lighting[i]) * velocity / (burnWidth_ * h[i]), 0, 1);
                fraction[i] = std::max(fraction[i], F);
                p[i] *= fraction[i];
            }
        }
    }

private:
    enum class Type { point, line, plane };
    struct Detonator {
        Type type = Type::point;
        Vector a = Vector::Zero();  ///< point; line start; a point of the plane
        Vector b = Vector::Zero();  ///< line end; the plane's unit normal
        Real time = 0;
    };

    Detonator readDetonator(const Dictionary& d) const {
        Detonator det;
        const std::string type = d.getWord("type", {"point", "line", "plane"});
        det.time = d.getScalarOrDefault("time", Dimensions::time(), 0);
        if (!std::isfinite(det.time)) throw Error("detonator time must be finite", d.where("time"));
        auto position = [&](const std::string& key) {
            const Vector3 v = d.getVector(key, Dimensions::length());
            for (int k = D; k < 3; ++k)
                if (v[k] != 0)
                    throw Error(str() << "'" << key << "' has a component out of the " << D << "D space", d.where(key));
            return toDim<D>(v);
        };
        if (type == "point") {
            det.type = Type::point;
            det.a = position("position");
        } else if (type == "line") {
            det.type = Type::line;
            det.a = position("start");
            det.b = position("end");
            if (!((det.b - det.a).norm() > 0)) throw Error("a line detonator needs start != end", d.where("end"));
        } else {
            det.type = Type::plane;
            det.a = position("point");
            const Vector3 n = d.getVector("normal", Dimensions::none());
            if (!(n.norm() > 0)) throw Error("normal must be a non-zero vector", d.where("normal"));
            det.b = toDim<D>(Vector3(n.normalized()));
            if (!(det.b.norm() > 0.999))
                throw Error(str() << "normal has a component out of the " << D << "D space", d.where("normal"));
        }
        return det;
    }

    /// The earliest arrival of a straight detonation front at x.
    Real lightingTime(const Vector& x, Real velocity) const {
        Real earliest = std::numeric_limits<Real>::max();
        for (const auto& det : detonators_) {
            Real distance = 0;
            switch (det.type) {
                case Type::point: distance = (x - det.a).norm(); break;
                case Type::plane: distance = std::abs((x - det.a).dot(det.b)); break;
                case Type::line: {
                    const Vector s = det.b - det.a;
                    const Real along = std::clamp<Real>((x - det.a).dot(s) / s.squaredNorm(), 0, 1);
                    distance = (x - det.a - along * s).norm();
                    break;
                }
            }
            earliest = std::min(earliest, det.time + distance / velocity);
        }
        return earliest;
    }

    bool burns(const std::string& set) const { return std::find(sets_.begin(), sets_.end(), set) != sets_.end(); }

    std::vector<std::string> sets_;
    SourceLocation where_;
    Real burnWidth_ = 1.5;
    std::vector<Detonator> detonators_;
    const Dictionary* materials_ = nullptr;
    std::vector<Real> velocity_;  ///< detonationVelocity of each set (0: not burning)
};

ERA_REGISTER_DIMS(Package, ProgrammedBurn, "programmedBurn")

}  // namespace era
