// SPDX-License-Identifier: GPL-3.0-or-later
/// Description
///   Programmed burn of explosive particle sets (the high-explosive burn of production codes:
///   LS-DYNA's *MAT_HIGH_EXPLOSIVE_BURN, OpenRadioss' burn fraction, anchors.md design idea 10).
///   Each explosive particle is lit at
///       t_l,i = min over detonators (t_d + distance(x_i, detonator) / D),
///   the straight-line path from a point, a line segment or a plane (each with its time t_d), D
///   the `detonationVelocity` of the particle's material, where that path runs through explosive;
///   where it does not (behind an inert insert, a wave shaper, a void), along the shortest path
///   through the explosive particles of all the burning sets (physics/DetonationPaths.hpp: a
///   discrete eikonal solve; `lightingPaths straight` keeps the straight line everywhere, as
///   LS-DYNA's programmed burn does). From then on its burn fraction grows
///       F_i = min(1, (t - t_l,i) D / (burnWidth h_i)),
///   never decreasing, and in the `burn` stage (after the equation of state) its pressure becomes
///   F_i p(rho_i, e_i) of the products' equation of state (JWL, or a gamma law). A material with
///   an `unreacted` sub-dictionary (an equation of state of the unlit explosive; the library's
///   explosives have the unreacted JWL of their ignition-and-growth card) gives the mixture
///       p_i = F_i p_products(rho_i, e_i) + (1 - F_i) p_unreacted(rho_i, e_i - E0/rho0 + e_ref),
///   c_i = c_unreacted before the burn and max(c_products, c_unreacted) while 0 < F_i < 1: the chemical energy E0/rho0 is not part of
///   the unreacted state's energy, and e_ref (p_unreacted(rho0, e_ref) = 0) puts the charge at
///   rest at zero pressure. Without it the unreacted explosive carries no pressure (the front
///   compresses the particles just ahead of it without resistance, and a jet or a plate moves
///   through an unlit charge as through dust). Within one burn width of the front (t > t_l,i - burnWidth h_i / D) the
///   compression burns them too, F_i >= (1 - rho0/rho_i) / (1 - V_CJ), V_CJ = gamma/(gamma + 1),
///   gamma = rho0 D^2 / P_CJ - 1 (the beta burn of LS-DYNA's high-explosive burn), for a
///   material that gives rho0 and cjPressure: without it the CJ spike of a Comp B slab grows to
///   +28 % of P_CJ over 800 particles of run (explosives/compBSlab1D), with it +3.8 %. Far from
///   the front compression burns nothing, so a shock alone does not light a charge (the Held
///   initiation below decides that). The explosive's chemical energy is its initial internal
///   energy (the body's `e`: E0/rho0 for a JWL set), so the total energy of the conservation
///   function object includes it and is conserved through the burn. The lighting times and burn
///   fractions are fields (lightingTime, burnFraction), written to the time directories: a
///   restart reads them (a start directory without them, as eraCaseSetup writes, has them
///   computed from the positions there).
///
///   Impact initiation by the Held criterion (Held 1968; reference-data.md section 5): with an
///   `initiation { type held; projectiles (jet); k 35 [mm^3/us^2]; }` entry, an explosive set not
///   yet lit is tested at every evaluation while particles of a projectile set touch it: closer
///   than `contactRange` (default 2, the cubic spline's reach) times the mean of the two smoothing
///   lengths, so that the first test sees the projectile before the impact has slowed it. The
///   section is the projectile particles within `sampleDepth` (default 4) h behind the foremost
///   touching one, along their mean approach, that still move along it (sideways at most
///   `lateralLimit`, default 0.1, of their approach speed: a head spread on the target is the
///   impact's width, not the jet's diameter). The striking velocity v0 is the fastest approach in
///   the section relative to the touched explosive particles' mean velocity (the incoming jet, not
///   its tip slowed by the impact); the diameter d is the section's width across v0 plus one
///   particle spacing (the set's surface; in r-z twice the largest radius plus a spacing, in 3D
///   twice the largest distance from the section's axis plus a spacing). If v0^2 d >= k the set
///   is lit at that time from the contact point (the mean position of the touched explosive
///   particles) and burns from there as from a point detonator (around inserts too). Every evaluation is a row of
///   postProcessing/<package>/<start time>/held.dat (time, contact point, v0, d, v0^2 d, k,
///   initiated), and the initiation is logged. A covered charge (`covers (upperPlate);`: the
///   plates over the explosive) is tested where the projectiles strike a cover, as the ERA
///   paper applies the criterion to the jet striking the upper plate: a strike that meets it
///   lights the unlit explosive set nearest the contact point, at its particle nearest the
///   contact, once the strike's shock has crossed the cover at the touched cover particles' sound
///   speed (t + distance / c). The test applies to a set that no detonator
///   lights (one that a detonator lights is never tested); until the impact lights it, its
///   lightingTime is 1e30 (never).
///
/// Usage (constant/sphProperties)
///   packages
///   {
///       hydrodynamics { ... }
///       programmedBurn
///       {
///           sets        (charge);            // the explosive sets (materials with detonationVelocity)
///           burnWidth   1.5;                 // the front's width in smoothing lengths (default 1.5)
///           lightingPaths aroundInserts;     // aroundInserts (default) | straight
///           detonators
///           {
///               top    { type point; position (0 0.1 0) [m]; time 0 [s]; }
///               face   { type plane; point (0 0 0) [m]; normal (1 0 0); time 1e-6 [s]; }
///               seam   { type line; start (0 0 0) [m]; end (0 0.05 0) [m]; }   // time 0
///           }
///           initiation { type held; projectiles (jet); k 35 [mm^3/us^2]; }   // optional;
///                                        // covers (upperPlate): tested at the cover plate
///       }
///   }
///   (detonators, an initiation, or both for sets of which some have detonators)

#include "materials/EquationOfState.hpp"
#include "neighbours/NeighbourList.hpp"
#include "sph/AxisRadius.hpp"
#include "physics/DetonationPaths.hpp"
#include "physics/Package.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>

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
            throw Error(str() << "burnWidth must be > 0 (smoothing lengths), not " << burnWidth_,
                        dict.where("burnWidth"));
        aroundInserts_ = dict.getWordOrDefault("lightingPaths", {"aroundInserts", "straight"}, "aroundInserts") ==
                         "aroundInserts";
        axisymmetric_ = context.geometry == "axisymmetric";
        if (const Dictionary* initiation = dict.findDict("initiation")) {
            initiation->getWord("type", {"held"});
            if (D == 1)
                throw Error("Held initiation needs a 2D or 3D case (a jet diameter)", initiation->where("type"));
            projectiles_ = initiation->get<std::vector<std::string>>("projectiles");
            if (projectiles_.empty())
                throw Error("'projectiles' names no particle set", initiation->where("projectiles"));
            heldK_ = initiation->getScalar("k", Dimensions::make(0, 3, -2));
            contactRange_ = initiation->getScalarOrDefault("contactRange", Dimensions::none(), contactRange_);
            sampleDepth_ = initiation->getScalarOrDefault("sampleDepth", Dimensions::none(), sampleDepth_);
            lateralLimit_ = initiation->getScalarOrDefault("lateralLimit", Dimensions::none(), lateralLimit_);
            if (!(lateralLimit_ >= 0))
                throw Error("lateralLimit must be >= 0 (a fraction of the approach speed)", initiation->where("lateralLimit"));
            if (!(contactRange_ > 0))
                throw Error("contactRange must be > 0 (smoothing lengths)", initiation->where("contactRange"));
            if (!(sampleDepth_ > 0))
                throw Error("sampleDepth must be > 0 (smoothing lengths)", initiation->where("sampleDepth"));
            if (!(heldK_ > 0)) throw Error("k must be > 0 (Held: v0^2 d >= k)", initiation->where("k"));
            projectilesWhere_ = initiation->where("projectiles");
            if (initiation->found("covers")) {
                covers_ = initiation->get<std::vector<std::string>>("covers");
                coversWhere_ = initiation->where("covers");
            }
            logDirectory_ =
                std::filesystem::path(context.postProcessing.empty() ? "postProcessing" : context.postProcessing) /
                name / (context.startTime.empty() ? std::string("0") : context.startTime);
        }
        const Dictionary* detonators = dict.findDict("detonators");
        if ((!detonators || detonators->dictKeys().empty()) && projectiles_.empty())
            throw Error(
                "programmedBurn needs a 'detonators' dictionary with at least one detonator "
                "(type point, line or plane), or an 'initiation' entry",
                dict.where());
        if (detonators)
            for (const auto& key : detonators->dictKeys())
                detonators_.push_back(readDetonator(detonators->subDict(key)));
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
        requireSets(store, sets_, "particle set", where_);
        requireSets(store, projectiles_, "projectile set", projectilesWhere_);
        requireSets(store, covers_, "cover set", coversWhere_);
        coverSets_.clear();
        for (std::size_t k = 0; k < store.sets().size(); ++k)
            if (std::find(covers_.begin(), covers_.end(), store.sets()[k].name) != covers_.end()) coverSets_.push_back(k);
        velocity_.assign(store.sets().size(), 0);
        rho0_.assign(store.sets().size(), 0);
        cjVolume_.assign(store.sets().size(), 0);
        unreacted_.clear();
        unreacted_.resize(store.sets().size());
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
            if (material->found("cjPressure") && material->found("rho0")) {
                // the CJ relative volume V_CJ = gamma / (gamma + 1), gamma = rho0 D^2 / P_CJ - 1
                const Real rho0 = material->getScalar("rho0", Dimensions::density());
                const Real gamma =
                    rho0 * velocity_[k] * velocity_[k] / material->getScalar("cjPressure", Dimensions::pressure()) - 1;
                rho0_[k] = rho0;
                cjVolume_[k] = gamma / (gamma + 1);
            }
            if (const Dictionary* unreacted = material->findDict("unreacted")) unreacted_[k] = readUnreacted(*material, *unreacted);
        }
        auto& lighting = store.scalar("lightingTime");
        const auto& fraction = store.scalar("burnFraction");
        // read from the start directory when any of this package's particles has a value there
        // (another programmedBurn package may have set its own sets' already)
        // the lighting times along paths through the explosive replace the straight ones
        const bool paths = aroundInserts_ && !detonators_.empty();
        bool read = false;
        for (const auto& s : store.sets())
            if (burns(s.name))
                for (Index i = s.begin; i < s.end; ++i) read = read || lighting[i] != 0 || fraction[i] != 0;
        const auto& x = store.vector("x");
        const auto& e = store.scalar("e");
        for (std::size_t k = 0; k < store.sets().size(); ++k) {
            const auto& s = store.sets()[k];
            if (!burns(s.name)) continue;
            for (Index i = s.begin; i < s.end; ++i) {
                if (!read && !paths) lighting[i] = straightArrival(x[i], velocity_[k]).time;
                if (fraction[i] == 0 && !(e[i] > 0))
                    throw Error(str() << "explosive set '" << s.name << "' has an unburnt particle with e = " << e[i]
                                      << " J/kg: its chemical energy is its initial internal energy; give the body "
                                         "`e` (E0/rho0 for a JWL set) in system/caseSetupDict",
                                where_);
            }
        }
        if (!read && paths)
            lightAroundInserts(
                store, [&](const Vector& x, Real velocity) { return straightArrival(x, velocity); }, false);
    }

    std::vector<Stage> stages() const override { return {Stage::burn}; }

    /// The Held test's contacts come from the pair context of the scene's hydrodynamics.
    void connect(const std::vector<std::unique_ptr<Package<D>>>& packages) override {
        for (const auto& p : packages)
            if (const PairContext<D>* context = p->pairContext()) pairs_ = context;
    }

    void run(Stage, ParticleStore<D>& store, double t) override {
        if (!projectiles_.empty() && t > lastEvaluation_) {
            lastEvaluation_ = t;
            if (coverSets_.empty()) {
                for (std::size_t k = 0; k < store.sets().size(); ++k)
                    if (burns(store.sets()[k].name)) testHeld(store, k, t);
            } else {
                testHeldCovered(store, t);
            }
        }
        const auto& lighting = store.scalar("lightingTime");
        const auto& h = store.scalar("h");
        auto& fraction = store.scalar("burnFraction");
        auto& p = store.scalar("p");
        for (std::size_t k = 0; k < store.sets().size(); ++k) {
            const auto& s = store.sets()[k];
            if (!burns(s.name)) continue;
            const Real velocity = velocity_[k], rho0 = rho0_[k], cjVolume = cjVolume_[k];
            const Real* rho = cjVolume > 0 || unreacted_[k] ? store.scalar("rho").data() : nullptr;
            Real* cs = unreacted_[k] ? store.scalar("cs").data() : nullptr;
            if (unreacted_[k]) unreactedState(store, k);
#pragma omp parallel for schedule(static)
            for (Index i = s.begin; i < s.end; ++i) {
                const Real ramp = (t - lighting[i]) * velocity / (burnWidth_ * h[i]);
                Real F = std::clamp<Real>(ramp, 0, 1);
                // within one burn width of the front, compression burns too (beta burn)
                if (cjVolume > 0 && ramp > -1)
                    F = std::max(F, std::clamp<Real>((1 - rho0 / rho[i]) / (1 - cjVolume), 0, 1));
                fraction[i] = std::max(fraction[i], F);
                p[i] *= fraction[i];
                if (unreacted_[k] && fraction[i] < 1) {
                    const Index u = i - s.begin;
                    p[i] += (1 - fraction[i]) * unreactedP_[u];
                    cs[i] = fraction[i] > 0 ? std::max(cs[i], unreactedC_[u]) : unreactedC_[u];
                }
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

    /// The unreacted explosive of a set: its equation of state, and the energy shift from the
    /// products' scale (which includes the chemical energy E0/rho0) to its own, e_ref - E0/rho0.
    struct Unreacted {
        std::unique_ptr<EquationOfState> eos;
        Real energyShift = 0;
        explicit operator bool() const { return static_cast<bool>(eos); }
    };

    static Unreacted readUnreacted(const Dictionary& material, const Dictionary& unreacted) {
        Unreacted u;
        u.eos = EquationOfState::New(unreacted);
        for (const char* key : {"rho0", "E0"})
            if (!material.found(key))
                throw Error(str() << "an explosive with an 'unreacted' state needs '" << key
                                  << "' (the products' reference density and detonation energy per volume)",
                            material.where());
        const Real rho0 = material.getScalar("rho0", Dimensions::density());
        const Real chemical = material.getScalar("E0", Dimensions::pressure()) / rho0;
        // e_ref: p_unreacted(rho0, e_ref) = 0, the charge at rest (p is linear in e at fixed rho
        // for the Mie-Gruneisen, JWL and gamma-law forms; two secant steps make sure)
        Real e0 = 0, e1 = chemical, p0 = u.eos->pressure(rho0, e0);
        for (int iteration = 0; iteration < 2; ++iteration) {
            const Real p1 = u.eos->pressure(rho0, e1);
            if (p1 == p0) break;
            const Real next = e1 - p1 * (e1 - e0) / (p1 - p0);
            e0 = e1, p0 = p1, e1 = next;
        }
        if (!std::isfinite(e1) || std::abs(u.eos->pressure(rho0, e1)) > 1e-6 * std::abs(u.eos->pressure(rho0, 0)) + 1)
            throw Error("the 'unreacted' equation of state has no zero-pressure state at the material's rho0",
                        unreacted.where());
        u.energyShift = e1 - chemical;
        return u;
    }

    /// p and c of set k's unreacted explosive (unreactedP_, unreactedC_, indexed from the set's begin).
    void unreactedState(ParticleStore<D>& store, std::size_t k) {
        const auto& s = store.sets()[k];
        const Index n = s.end - s.begin;
        const auto& e = store.scalar("e");
        unreactedE_.resize(n), unreactedP_.resize(n), unreactedC_.resize(n);
        for (Index u = 0; u < n; ++u) unreactedE_[u] = e[s.begin + u] + unreacted_[k].energyShift;
        unreacted_[k].eos->compute(0, n, store.scalar("rho").data() + s.begin, unreactedE_.data(), unreactedP_.data(),
                                   unreactedC_.data());
    }

    /// A straight front's arrival at a particle: its time, the time and distance of the detonator
    /// it comes from.
    struct Arrival {
        Real time = never;
        Real start = 0;
        Real distance = great;
    };

    /// The earliest arrival of a straight detonation front at x.
    Arrival straightArrival(const Vector& x, Real velocity) const {
        Arrival earliest;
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
            if (det.time + distance / velocity < earliest.time) earliest = {det.time + distance / velocity, det.time, distance};
        }
        return earliest;
    }

    /// The lighting times of every burning set's particles along the shortest paths through the
    /// explosive (DetonationPaths), from the straight arrivals `arrival(x, D)`: a particle within
    /// the paths' stencil of its detonator is a source (its straight time is exact). With
    /// `keepEarlier` a particle keeps an earlier time it has (an impact lighting a charge that
    /// another front may already have lit).
    template <class ArrivalAt>
    void lightAroundInserts(ParticleStore<D>& store, ArrivalAt&& arrival, bool keepEarlier) {
        const auto& x = store.vector("x");
        const auto& m = store.scalar("m");
        const auto& rho = store.scalar("rho");
        const auto& h = store.scalar("h");
        auto& lighting = store.scalar("lightingTime");
        const typename DetonationPaths<D>::Options options;
        std::vector<Vector> px;
        std::vector<Real> spacing, slowness, straight, start;
        std::vector<char> source;
        std::vector<Index> index;
        for (std::size_t k = 0; k < store.sets().size(); ++k) {
            const auto& s = store.sets()[k];
            if (!burns(s.name)) continue;
            for (Index i = s.begin; i < s.end; ++i) {
                // the particle's spacing: its volume's side (r-z: of its areal mass m / (2 pi r))
                const Real mass = planarMass(m[i], x[i], h[i]);
                const Arrival a = arrival(x[i], velocity_[k]);
                px.push_back(x[i]);
                spacing.push_back(std::pow(mass / rho[i], 1.0 / D));
                slowness.push_back(1 / velocity_[k]);
                straight.push_back(a.time);
                start.push_back(a.start);
                source.push_back(a.distance <= options.stencil * spacing.back() ? 1 : 0);
                index.push_back(i);
            }
        }
        const std::vector<Real> times =
            DetonationPaths<D>::lightingTimes(px, spacing, slowness, straight, start, source, options);
        for (std::size_t n = 0; n < index.size(); ++n)
            lighting[index[n]] = keepEarlier ? std::min(lighting[index[n]], times[n]) : times[n];
    }

    /// A particle's mass in the plane of the case: m, or in r-z its areal mass m / (2 pi r)
    /// (r floored at h/4, as the hydrodynamics does near the axis); with rho, its spacing.
    Real planarMass(Real m, const Vector& x, Real h) const {
        return axisymmetric_ ? m / (2 * std::numbers::pi * axisRadius(x, h)) : m;
    }

    bool burns(const std::string& set) const { return std::find(sets_.begin(), sets_.end(), set) != sets_.end(); }
    bool projectile(const std::string& set) const {
        return std::find(projectiles_.begin(), projectiles_.end(), set) != projectiles_.end();
    }

    /// One Held evaluation of a strike on target particles: the contact point (the touched
    /// targets' mean position), v0, d, v0^2 d, and the touched targets' mean sound speed.
    struct Strike {
        Vector contact = Vector::Zero();
        Real v0 = 0, d = 0, criterion = 0, soundSpeed = 0;
        bool initiated = false;
    };

    /// The projectile particles touching a target, closer than contactRange (h_i + h_j)/2, in
    /// set order, and which targets they touch: from the pair context's neighbour list (the
    /// hydrodynamics', valid for the positions of this evaluation: it lists every pair closer than
    /// support max(h_i, h_j)) where the contact range is within the kernel's support, else by a
    /// search of its own among the projectile particles near the targets' bounding box.
    void findContacts(const ParticleStore<D>& store, const std::vector<Index>& targets, std::vector<Index>& touching,
                      std::vector<char>& touched) {
        const auto& x = store.vector("x");
        const auto& h = store.scalar("h");
        const Index n = store.size();
        if (pairs_ && contactRange_ <= pairs_->support() && pairs_->list().nOwned() == n) {
            std::vector<Index> slot(n, -1);  // each target's place in `targets`
            for (std::size_t k = 0; k < targets.size(); ++k) slot[targets[k]] = static_cast<Index>(k);
            const auto& offsets = pairs_->list().offsets();
            const auto& neighbours = pairs_->list().neighbours();
            for (const auto& s : store.sets())
                if (projectile(s.name))
                    for (Index j = s.begin; j < s.end; ++j) {
                        bool touches = false;
                        for (Index k = offsets[j]; k < offsets[j + 1]; ++k) {
                            const Index i = neighbours[k];
                            if (i >= n || slot[i] < 0) continue;  // a ghost, or not a target
                            if ((x[i] - x[j]).norm() < contactRange_ * 0.5 * (h[i] + h[j])) {
                                touches = true;
                                touched[slot[i]] = 1;
                            }
                        }
                        if (touches) touching.push_back(j);
                    }
            return;
        }
        // the projectile particles within reach of the targets' bounding box
        Vector lo = x[targets[0]], hi = x[targets[0]];
        Real hMax = 0;
        for (Index i : targets) lo = lo.cwiseMin(x[i]), hi = hi.cwiseMax(x[i]), hMax = std::max(hMax, h[i]);
        std::vector<Index> candidates;
        for (const auto& s : store.sets())
            if (projectile(s.name))
                for (Index j = s.begin; j < s.end; ++j) {
                    const Real reach = contactRange_ * 0.5 * (h[j] + hMax);
                    if (((x[j] - lo).array() >= -reach).all() && ((x[j] - hi).array() <= reach).all())
                        candidates.push_back(j);
                }
        if (candidates.empty()) return;
        // the neighbour search of the candidates (first) among them and the targets: it lists
        // every pair closer than contactRange max(h_i, h_j), of which the touching ones are those
        // closer than contactRange (h_i + h_j) / 2
        const Index nCandidates = static_cast<Index>(candidates.size());
        contactX_.clear();
        contactH_.clear();
        for (Index j : candidates) contactX_.push_back(x[j]), contactH_.push_back(h[j]);
        for (Index i : targets) contactX_.push_back(x[i]), contactH_.push_back(h[i]);
        contacts_.build(contactX_, contactH_, contactRange_, nCandidates);
        for (Index c = 0; c < nCandidates; ++c) {
            const Index j = candidates[c];
            bool touches = false;
            for (Index k = contacts_.offsets()[c]; k < contacts_.offsets()[c + 1]; ++k) {
                const Index other = contacts_.neighbours()[k];
                if (other < nCandidates) continue;  // another projectile particle
                const Index i = targets[other - nCandidates];
                if ((x[i] - x[j]).norm() < contactRange_ * 0.5 * (h[i] + h[j])) {
                    touches = true;
                    touched[other - nCandidates] = 1;
                }
            }
            if (touches) touching.push_back(j);
        }
    }

    /// The Held test of the projectiles against the particles of the target sets (class
    /// description): the touching pairs from the neighbour search, then v0 and d; logged in
    /// held.dat. Nothing when no projectile touches a target.
    std::optional<Strike> strike(ParticleStore<D>& store, const std::vector<std::size_t>& targetSets, double t) {
        const auto& x = store.vector("x");
        const auto& v = store.vector("v");
        const auto& h = store.scalar("h");
        const auto& m = store.scalar("m");
        const auto& rho = store.scalar("rho");
        const Real* cs = store.has("cs") ? store.scalar("cs").data() : nullptr;  // (a unit test's store may lack it)
        std::vector<Index> targets;
        for (std::size_t k : targetSets)
            for (Index i = store.sets()[k].begin; i < store.sets()[k].end; ++i) targets.push_back(i);
        if (targets.empty()) return std::nullopt;
        std::vector<Index> touching;
        std::vector<char> touched(targets.size(), 0);
        findContacts(store, targets, touching, touched);
        if (touching.empty()) return std::nullopt;
        // the contact point and the target's velocity and sound speed: the touched targets' means
        Strike result;
        Vector vJet = Vector::Zero(), vTarget = Vector::Zero();
        Real mJet = 0, mTarget = 0;
        for (Index j : touching) vJet += m[j] * v[j], mJet += m[j];
        for (std::size_t n = 0; n < targets.size(); ++n)
            if (touched[n]) {
                const Index i = targets[n];
                vTarget += m[i] * v[i], result.contact += m[i] * x[i], result.soundSpeed += cs ? m[i] * cs[i] : 0;
                mTarget += m[i];
            }
        vTarget /= mTarget;
        result.contact /= mTarget;
        result.soundSpeed /= mTarget;
        const Vector approach = vJet / mJet - vTarget;
        if (!(approach.norm() > 0)) return std::nullopt;
        const Vector along = approach.normalized();
        // the section: the projectile particles within sampleDepth h behind the foremost touching one
        Real front = -great;
        for (Index j : touching) front = std::max(front, x[j].dot(along));
        // that still move along the approach: the head that has spread on the target (lateral
        // speed above lateralLimit of the axial) is the impact's, not the jet's
        std::vector<Index> section;
        for (const auto& s : store.sets())
            if (projectile(s.name))
                for (Index j = s.begin; j < s.end; ++j) {
                    const Real behind = front - x[j].dot(along);
                    const Vector relative = v[j] - vTarget;
                    const Real axial = relative.dot(along);
                    if (behind >= -0.5 * h[j] && behind <= sampleDepth_ * h[j] && axial > 0 &&
                        (relative - axial * along).norm() <= lateralLimit_ * axial)
                        section.push_back(j);
                }
        if (section.empty()) return std::nullopt;
        // v0: the fastest approach in the section (the incoming jet, not its tip slowed by the
        // impact); d: the section's width across v0 plus one particle spacing
        Real spacing = 0, across = 0;
        Vector centre = Vector::Zero();
        for (Index j : section) result.v0 = std::max(result.v0, (v[j] - vTarget).dot(along)), centre += x[j];
        centre /= static_cast<Real>(section.size());
        for (Index j : section) {
            const Vector lateral = (x[j] - centre) - (x[j] - centre).dot(along) * along;
            across = std::max(across, 2 * (axisymmetric_ ? std::abs(x[j][0]) : lateral.norm()));
            const Real area = planarMass(m[j], x[j], h[j]);
            spacing += std::pow(area / rho[j], 1.0 / D);
        }
        spacing /= static_cast<Real>(section.size());
        result.d = across + spacing;  // r-z: twice the largest radius; 3D: twice the largest distance from the axis
        if constexpr (D == 2) {
            if (!axisymmetric_) {  // planar: the width across v0
                Real low = great, high = -great;
                const Vector normal(-along[1], along[0]);
                for (Index j : section) low = std::min(low, x[j].dot(normal)), high = std::max(high, x[j].dot(normal));
                result.d = high - low + spacing;
            }
        }
        result.criterion = result.v0 * result.v0 * result.d;
        result.initiated = result.criterion >= heldK_;
        writeHeld(t, result.contact, result.v0, result.d, result.criterion, result.initiated);
        return result;
    }

    /// The Held test of a bare explosive set k at time t: struck directly, it is lit at the contact.
    void testHeld(ParticleStore<D>& store, std::size_t k, double t) {
        const auto& set = store.sets()[k];
        // a set is lit as a whole (by its detonators at the start, or by an impact)
        if (set.end == set.begin || store.scalar("lightingTime")[set.begin] < never) return;
        const auto hit = strike(store, {k}, t);
        if (!hit || !hit->initiated) return;
        reportInitiation(set.name, t, *hit, hit->contact, t);
        lightFrom(store, k, hit->contact, t);
    }

    /// The Held test of the cover sets at time t: a strike that meets the criterion lights the
    /// unlit explosive set nearest the contact, at its particle nearest the contact, when the
    /// strike's shock has crossed the cover at the cover's sound speed.
    void testHeldCovered(ParticleStore<D>& store, double t) {
        const auto& lighting = store.scalar("lightingTime");
        const auto& x = store.vector("x");
        bool unlit = false;
        for (const auto& s : store.sets()) unlit |= burns(s.name) && s.end > s.begin && lighting[s.begin] >= never;
        if (!unlit) return;
        const auto hit = strike(store, coverSets_, t);
        if (!hit || !hit->initiated) return;
        std::size_t nearestSet = 0;
        Index nearest = -1;
        Real distance = great;
        for (std::size_t k = 0; k < store.sets().size(); ++k) {
            const auto& s = store.sets()[k];
            if (!burns(s.name) || s.end == s.begin || lighting[s.begin] < never) continue;
            for (Index i = s.begin; i < s.end; ++i)
                if ((x[i] - hit->contact).norm() < distance) distance = (x[i] - hit->contact).norm(), nearest = i, nearestSet = k;
        }
        const Real when = t + (hit->soundSpeed > 0 ? distance / hit->soundSpeed : 0);
        reportInitiation(store.sets()[nearestSet].name, t, *hit, x[nearest], when);
        lightFrom(store, nearestSet, x[nearest], when);
    }

    void reportInitiation(const std::string& set, double t, const Strike& hit, const Vector& point, double when) const {
        std::cout << "programmedBurn: Held initiation of set '" << set << "' at t = " << t << " s, contact x = ("
                  << hit.contact.transpose() << ") m: v0 = " << hit.v0 << " m/s, d = " << hit.d
                  << " m, v0^2 d = " << hit.criterion << " m^3/s^2 >= k = " << heldK_;
        if (when != t) std::cout << "; lit at x = (" << point.transpose() << ") m, t = " << when << " s";
        std::cout << std::endl;
    }

    /// Light explosive set k (and, around inserts, the explosive it touches) from `point` at `when`.
    void lightFrom(ParticleStore<D>& store, std::size_t k, const Vector& point, double when) {
        if (aroundInserts_) {
            lightAroundInserts(store, [&](const Vector& at, Real velocity) {
                const Real distance = (at - point).norm();
                return Arrival{when + distance / velocity, when, distance};
            }, true);
        } else {
            const auto& set = store.sets()[k];
            const auto& x = store.vector("x");
            auto& lighting = store.scalar("lightingTime");
            for (Index i = set.begin; i < set.end; ++i)
                lighting[i] = std::min(lighting[i], when + (x[i] - point).norm() / velocity_[k]);
        }
    }

    void writeHeld(double t, const Vector& contact, Real v0, Real d, Real criterion, bool initiated) {
        if (!heldLog_) {
            std::filesystem::create_directories(logDirectory_);
            heldLog_ = std::make_unique<std::ofstream>(logDirectory_ / "held.dat", std::ios::out | std::ios::trunc);
            if (!*heldLog_) throw Error(str() << "cannot write " << (logDirectory_ / "held.dat").string());
            *heldLog_ << "# Held criterion (v0^2 d >= k), SI units\n# Time\tx\ty\tz\tv0\td\tv0^2d\tk\tinitiated\n";
            heldLog_->precision(10);
        }
        const Vector3 c = toVector3<D>(contact);
        *heldLog_ << t << '\t' << c[0] << '\t' << c[1] << '\t' << c[2] << '\t' << v0 << '\t' << d << '\t' << criterion
                  << '\t' << heldK_ << '\t' << (initiated ? 1 : 0) << '\n';
        heldLog_->flush();
    }

    std::vector<std::string> sets_;
    SourceLocation where_;
    Real burnWidth_ = 1.5;
    std::vector<Detonator> detonators_;
    bool aroundInserts_ = true;  ///< lighting paths through the explosive (false: straight lines)
    const Dictionary* materials_ = nullptr;
    std::vector<Real> velocity_;  ///< detonationVelocity of each set (0: not burning)
    std::vector<Real> rho0_, cjVolume_;  ///< rho0 and the CJ relative volume (0: no compression burn)
    std::vector<Unreacted> unreacted_;   ///< each set's unreacted explosive (none: no pressure before the burn)
    std::vector<Real> unreactedE_, unreactedP_, unreactedC_;  ///< scratch: one set's unreacted e, p, c
    static constexpr Real never = 1e30;  ///< the lighting time of a particle nothing has lit
    std::vector<std::string> projectiles_;  ///< Held initiation: the striking sets (none: no test)
    Real heldK_ = 0;
    Real contactRange_ = 2;  ///< touching: closer than contactRange (h_i + h_j)/2 (the cubic spline's reach)
    Real sampleDepth_ = 4;   ///< the section behind the front that gives v0 and d, in h
    Real lateralLimit_ = 0.1;  ///< the section's particles move across the approach at most this fraction of along it
    SourceLocation projectilesWhere_;
    std::vector<std::string> covers_;   ///< Held initiation: the plates covering the explosive (none: bare)
    std::vector<std::size_t> coverSets_;
    SourceLocation coversWhere_;
    bool axisymmetric_ = false;
    std::filesystem::path logDirectory_;
    std::unique_ptr<std::ofstream> heldLog_;
    const PairContext<D>* pairs_ = nullptr;  ///< the hydrodynamics' pair context, if the scene has one
    NeighbourList<D> contacts_{{.skinFraction = 0}};  ///< the Held test's own contact search (scratch kept)
    std::vector<Vector> contactX_;
    std::vector<Real> contactH_;
    double lastEvaluation_ = -great;
};

ERA_REGISTER_DIMS(Package, ProgrammedBurn, "programmedBurn")

}  // namespace era
