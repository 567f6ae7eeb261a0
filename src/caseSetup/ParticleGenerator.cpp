// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/ParticleGenerator.hpp"

#include "caseSetup/Geometry.hpp"
#include "caseSetup/GeometryInput.hpp"
#include "caseSetup/Lattice.hpp"
#include "caseSetup/TransformedGeometry.hpp"
#include "core/Registry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>

namespace era {

int caseDimension(const Dictionary& caseSetupDict) {
    const long long dim = caseSetupDict.get<long long>("dimension");
    if (dim < 1 || dim > 3)
        throw Error(str() << "'dimension' must be one of 3(1 2 3), found " << dim, caseSetupDict.where("dimension"));
    return static_cast<int>(dim);
}

namespace {

/// One body of caseSetupDict/bodies, read and checked, with its accepted lattice points.
struct Body {
    std::string name;
    std::string material;
    std::unique_ptr<Geometry> shape;  ///< in world coordinates (earlier-body test)
    BoundingBox worldBox;
    Lattice::Type lattice = Lattice::Type::cartesian;
    Real dx = 0, hdx = 0, rho = 0, e = 0;
    Vector3 v = Vector3::Zero();
    bool radial = false;             ///< radialVelocity given
    Vector3 radialCentre = Vector3::Zero();
    Real radialSpeed = 0;            ///< along the unit vector from the centre (negative: inward)
    bool rotating = false;           ///< angularVelocity given
    Vector3 rotationCentre = Vector3::Zero();
    Vector3 omega = Vector3::Zero();  ///< angular velocity vector (2D: along z)
    int profileCoordinate = -1;      ///< velocityProfile given: the coordinate it depends on
    Vector3 profileDirection = Vector3::Zero();
    std::vector<std::pair<Real, Real>> profile;  ///< (coordinate, speed), increasing coordinate
    Real totalEnergy = -1;           ///< totalEnergy given (>= 0): e = totalEnergy / body mass
    Real cellVolume = 0;
    bool anchored = false;           ///< generated: the lattice has a cell corner at latticeOrigin
    Vector3 latticeOrigin = Vector3::Zero();  ///< in the shape's own frame (inside all transforms)
    std::vector<Vector3> points;  ///< world positions, 3 components
};

Real readPositive(const Dictionary& dict, const std::string& key, const Dimensions& dims, const std::string& unit) {
    const Real value = dict.getScalar(key, dims);
    if (!(value > 0) || !std::isfinite(value))
        throw Error(str() << "'" << key << "' must be > 0, found " << value << unit, dict.where(key));
    return value;
}

/// The entries every body has (all but name, material, geometry and transform), from a body
/// dictionary or a generator's part dictionary; `rhoDefault` and `eDefault` (a generator's) are
/// used when `rho`, or both `e` and `totalEnergy`, are absent.
template <int D>
void readBodyEntries(Body& b, const Dictionary& dict, const Dictionary& defaults,
                     const std::optional<Real>& rhoDefault = {}, const std::optional<Real>& eDefault = {}) {
    const std::string& name = b.name;
    if (dict.found("dx"))
        b.dx = readPositive(dict, "dx", Dimensions::length(), " m");
    else if (defaults.found("dx"))
        b.dx = readPositive(defaults, "dx", Dimensions::length(), " m");
    else
        throw Error(str() << "Body '" << name << "' needs 'dx' (there is no default 'dx' in the dictionary)",
                    dict.where());
    b.hdx = dict.found("hdx") ? readPositive(dict, "hdx", Dimensions::none(), "")
          : defaults.found("hdx") ? readPositive(defaults, "hdx", Dimensions::none(), "")
                                  : 1.3;

    const std::string lattice = dict.getWordOrDefault("lattice", {"cartesian", "hexagonal"}, "cartesian");
    b.lattice = Lattice::parseType(lattice);
    if (b.lattice == Lattice::Type::hexagonal && D != 2)
        throw Error(str() << "The hexagonal lattice is available in 2D cases only (this case is " << D
                          << "D); use 'lattice cartesian;'",
                    dict.where("lattice"));

    b.rho = rhoDefault && !dict.found("rho") ? *rhoDefault
                                             : readPositive(dict, "rho", Dimensions::density(), " kg/m^3");
    b.v = dict.getVectorOrDefault("v", Dimensions::velocity(), Vector3::Zero());
    for (int k = D; k < 3; ++k)
        if (b.v[k] != 0) {
            warning(str() << "Body '" << name << "': velocity components beyond the first " << D
                          << " are ignored in a " << D << "D case",
                    dict.where("v"));
            break;
        }
    b.v = truncateToDim(b.v, D);
    const bool energyGiven = dict.found("e") || dict.found("totalEnergy");
    b.e = dict.getScalarOrDefault("e", Dimensions::specificEnergy(), eDefault && !energyGiven ? *eDefault : 0);
    if (!std::isfinite(b.e)) throw Error("'e' must be finite", dict.where("e"));
    if (const Dictionary* radial = dict.findDict("radialVelocity")) {
        b.radial = true;
        b.radialCentre = truncateToDim(radial->getVectorOrDefault("centre", Dimensions::length(), Vector3::Zero()), D);
        b.radialSpeed = radial->getScalar("speed", Dimensions::velocity());
        if (!std::isfinite(b.radialSpeed)) throw Error("'speed' must be finite", radial->where("speed"));
    }
    if (const Dictionary* rotation = dict.findDict("angularVelocity")) {
        if (D == 1) throw Error("angularVelocity needs a 2D or 3D case", dict.where("angularVelocity"));
        b.rotating = true;
        b.rotationCentre = rotation->getVectorOrDefault("centre", Dimensions::length(), Vector3::Zero());
        b.omega = rotation->getVector("omega", Dimensions::rate());
        if (D == 2 && (b.omega[0] != 0 || b.omega[1] != 0))
            throw Error("in 2D the angular velocity is about z: omega (0 0 w)", rotation->where("omega"));
    }
    if (const Dictionary* profile = dict.findDict("velocityProfile")) {
        const std::string c = profile->getWord("coordinate", {"x", "y", "z"});
        b.profileCoordinate = c == "x" ? 0 : c == "y" ? 1 : 2;
        if (b.profileCoordinate >= D)
            throw Error(str() << "coordinate " << c << " does not exist in a " << D << "D case", profile->where("coordinate"));
        b.profileDirection = profile->getVector("direction", Dimensions::none());
        if (!(b.profileDirection.norm() > 0))
            throw Error("direction must be a non-zero vector", profile->where("direction"));
        b.profileDirection.normalize();
        for (const auto& row : profile->get<std::vector<std::vector<Real>>>("table")) {
            if (row.size() != 2)
                throw Error("every row of table is (coordinate [m] speed [m/s])", profile->where("table"));
            if (!b.profile.empty() && !(row[0] > b.profile.back().first))
                throw Error("table coordinates must increase", profile->where("table"));
            b.profile.emplace_back(row[0], row[1]);
        }
        if (b.profile.size() < 2) throw Error("table needs at least two rows", profile->where("table"));
    }
    if (dict.found("totalEnergy")) {
        if (dict.found("e"))
            throw Error(str() << "Body '" << name << "' gives both 'e' and 'totalEnergy'; give one", dict.where("totalEnergy"));
        b.totalEnergy = dict.getScalar("totalEnergy", Dimensions::make(1, 2, -2));
        if (!(b.totalEnergy >= 0) || !std::isfinite(b.totalEnergy))
            throw Error("'totalEnergy' must be >= 0", dict.where("totalEnergy"));
    }
}

/// World bounding box of the body's shape; in an axisymmetric case an error if it reaches r < 0.
template <int D>
void placeBody(Body& b, const Dictionary& dict, bool axisymmetric) {
    b.worldBox = b.shape->bounds();
    if (axisymmetric && b.worldBox.min[0] < -1e-9 * b.dx)
        throw Error(str() << "Body '" << b.name << "' extends to r = " << b.worldBox.min[0]
                          << " m, below the axis r = 0 of an axisymmetric case (x = (r, z), r >= 0); its bounding box is "
                          << vectorString(b.worldBox.min, D) << " to " << vectorString(b.worldBox.max, D) << " m",
                    dict.where("geometry"));
}

template <int D>
Body readBody(const Dictionary& bodies, const std::string& name, const Dictionary& defaults, bool axisymmetric) {
    if (!bodies.isDict(name))
        throw Error(str() << "Entry '" << name << "' of 'bodies' must be a body dictionary { material ..; geometry {..} .. }",
                    bodies.where(name));
    const Dictionary& dict = bodies.subDict(name);
    Body b;
    b.name = name;
    b.material = dict.get<std::string>("material");
    readBodyEntries<D>(b, dict, defaults);
    b.shape = Geometry::New(dict.subDict("geometry"), D);
    if (dict.found("transform"))
        b.shape = std::make_unique<TransformedGeometry>(std::move(b.shape),
                                                        RigidTransform::read(dict.subDict("transform"), D));
    placeBody<D>(b, dict, axisymmetric);
    return b;
}

/// A generator's body: its part dictionary's entries with the generator's shape and defaults.
template <int D>
Body readGeneratedBody(GeneratedBody& g, const Dictionary& defaults, bool axisymmetric) {
    Body b;
    b.name = g.name;
    b.material = g.material;
    readBodyEntries<D>(b, *g.properties, defaults, g.rho, g.e);
    b.shape = std::move(g.shape);
    b.anchored = true;
    b.latticeOrigin = g.latticeOrigin;
    placeBody<D>(b, *g.properties, axisymmetric);
    return b;
}

/// Lower `box.min` onto the lattice of cell corners through `origin` (spacing dx; for the
/// hexagonal lattice two rows, 2 dy, in y, so that row parity and the x offsets are kept).
BoundingBox anchoredBox(BoundingBox box, const Vector3& origin, Real dx, bool hexagonal, int dim) {
    for (int k = 0; k < dim; ++k) {
        const Real spacing = k == 1 && hexagonal ? dx * std::sqrt(3.0) : dx;
        box.min[k] = origin[k] + std::floor((box.min[k] - origin[k]) / spacing) * spacing;
    }
    return box;
}

/// Piecewise-linear interpolation in a (coordinate, speed) table, constant beyond its ends.
Real profileSpeed(const std::vector<std::pair<Real, Real>>& table, Real c) {
    if (c <= table.front().first) return table.front().second;
    if (c >= table.back().first) return table.back().second;
    const auto hi = std::upper_bound(table.begin(), table.end(), c,
                                     [](Real value, const std::pair<Real, Real>& row) { return value < row.first; });
    const auto lo = hi - 1;
    return lo->second + (c - lo->first) / (hi->first - lo->first) * (hi->second - lo->second);
}

/// Fill `body.points` with the lattice points inside its shape and inside no earlier body. The
/// lattice is laid in the shape's own frame (inside all transforms) and then moved with it, so
/// a rotated plate keeps rows parallel to its faces.
template <int D>
void fillBody(Body& body, const std::vector<Body>& earlier, const Dictionary& dict) {
    const Geometry* local = body.shape.get();
    RigidTransform T;
    while (const auto* moved = dynamic_cast<const TransformedGeometry*>(local)) {
        T = T.after(moved->transform());
        local = &moved->shape();
    }
    const bool identity = T.R == Eigen::Matrix3d::Identity() && T.t == Vector3::Zero();
    const BoundingBox localBox = body.anchored ? anchoredBox(local->bounds(), body.latticeOrigin, body.dx,
                                                             body.lattice == Lattice::Type::hexagonal, D)
                                               : local->bounds();

    std::unique_ptr<Lattice> lattice;
    try {
        lattice = std::make_unique<Lattice>(body.lattice, D, body.dx, localBox);
    } catch (const Error& err) {
        throw Error(str() << "Body '" << body.name << "': " << err.message(), dict.where());
    }
    body.cellVolume = lattice->cellVolume();

    const Index rows = lattice->rows();
    const Index nx = lattice->pointsPerRow();
    const Index nBlocks = std::min<Index>(rows, 512);
    std::vector<std::vector<Vector3>> blocks(static_cast<std::size_t>(nBlocks));
    Index insideOwn = 0;

#pragma omp parallel for schedule(dynamic, 1) reduction(+ : insideOwn)
    for (Index blk = 0; blk < nBlocks; ++blk) {
        std::vector<Vector3>& out = blocks[static_cast<std::size_t>(blk)];
        const Index r0 = blk * rows / nBlocks, r1 = (blk + 1) * rows / nBlocks;
        for (Index r = r0; r < r1; ++r) {
            for (Index i = 0; i < nx; ++i) {
                const Vector3 xl = lattice->point(r, i);
                if (!local->inside(xl)) continue;
                ++insideOwn;
                const Vector3 x = identity ? xl : T.apply(xl);
                bool claimed = false;
                for (const Body& e : earlier)
                    if (e.worldBox.contains(x) && e.shape->inside(x)) {
                        claimed = true;
                        break;
                    }
                if (!claimed) out.push_back(x);
            }
        }
    }
    std::size_t total = 0;
    for (const auto& blk : blocks) total += blk.size();
    body.points.reserve(total);
    for (const auto& blk : blocks) body.points.insert(body.points.end(), blk.begin(), blk.end());

    if (body.points.empty()) {
        const std::string box = vectorString(body.worldBox.min, D) + " to " + vectorString(body.worldBox.max, D);
        if (insideOwn == 0)
            throw Error(str() << "Body '" << body.name << "' has no particles: no point of its "
                              << Lattice::typeName(body.lattice) << " lattice with dx = " << body.dx
                              << " m lies inside its geometry (bounding box " << box
                              << " m); use a smaller dx or check the geometry and its units",
                        dict.where());
        std::string others;
        for (const Body& e : earlier) others += (others.empty() ? "" : ", ") + e.name;
        throw Error(str() << "Body '" << body.name << "' has no particles: all " << insideOwn
                          << " lattice points inside its geometry (bounding box " << box << " m, dx = " << body.dx
                          << " m) belong to earlier bodies (" << others << "); the first body wins on overlap",
                    dict.where());
    }
}

}  // namespace

template <int D>
ParticleStore<D> generateParticles(const Dictionary& caseSetupDict, std::vector<BodySummary>* summary) {
    const int dim = caseDimension(caseSetupDict);
    if (dim != D)
        throw Error(str() << "The dictionary is for a " << dim << "D case, but particles were requested for " << D << "D",
                    caseSetupDict.where("dimension"));
    const bool axisymmetric =
        caseSetupDict.getWordOrDefault("geometry", {"planar", "axisymmetric"}, "planar") == "axisymmetric";
    if (axisymmetric && D != 2)
        throw Error(str() << "'geometry axisymmetric' needs 'dimension 2', this case has dimension " << D,
                    caseSetupDict.where("geometry"));
    if (caseSetupDict.found("dx")) readPositive(caseSetupDict, "dx", Dimensions::length(), " m");
    if (caseSetupDict.found("hdx")) readPositive(caseSetupDict, "hdx", Dimensions::none(), "");

    const bool haveBodies = caseSetupDict.found("bodies"), haveGenerators = caseSetupDict.found("generators");
    if (!haveBodies && !haveGenerators && !caseSetupDict.found("remap"))
        throw Error("The dictionary needs 'bodies' (or 'generators', or 'remap'): there is nothing to fill with particles",
                    caseSetupDict.where());
    const Dictionary* bodiesDict = haveBodies ? &caseSetupDict.subDict("bodies") : nullptr;
    const Dictionary* generatorsDict = haveGenerators ? &caseSetupDict.subDict("generators") : nullptr;

    // Expand the generators into bodies (read and checked before any lattice is filled).
    std::vector<GeneratedBody> generated;
    if (generatorsDict) {
        if (D == 1)
            throw Error("'generators' need a 2D or 3D case (this case is 1D)", caseSetupDict.where("generators"));
        const GeneratorContext context{D, axisymmetric, generatorsDict};
        for (const std::string& name : generatorsDict->keys()) {
            if (!generatorsDict->isDict(name))
                throw Error(str() << "Entry '" << name
                                  << "' of 'generators' must be a generator dictionary { type ..; .. }",
                            generatorsDict->where(name));
            for (GeneratedBody& g : BodyGenerator::New(name, generatorsDict->subDict(name), context)->bodies())
                generated.push_back(std::move(g));
        }
    }
    const std::vector<std::string> names = bodiesDict ? bodiesDict->keys() : std::vector<std::string>{};
    if (bodiesDict && names.empty() && generated.empty())
        throw Error("'bodies' is empty: there is nothing to fill with particles", bodiesDict->where());
    if (generatorsDict && !bodiesDict && generated.empty())
        throw Error("'generators' is empty: there is nothing to fill with particles", generatorsDict->where());

    // Set names are unique over bodies and generated bodies.
    std::map<std::string, SourceLocation> taken;
    for (const std::string& name : names) taken[name] = bodiesDict->where(name);
    for (const GeneratedBody& g : generated) {
        const auto [it, fresh] = taken.emplace(g.name, g.properties->where());
        if (!fresh)
            throw Error(str() << "Generated body '" << g.name << "' has the name of another body ("
                              << it->second.entryPath << "); rename the generator or the body",
                        g.properties->where());
    }

    // Dictionary order: the generators' bodies take the place of `generators` in the file.
    const std::vector<std::string> topKeys = caseSetupDict.keys();
    const bool generatorsFirst =
        haveGenerators && (!haveBodies || std::find(topKeys.begin(), topKeys.end(), "generators") <
                                              std::find(topKeys.begin(), topKeys.end(), "bodies"));
    std::vector<Body> bodies;
    bodies.reserve(names.size() + generated.size());
    auto fillGenerated = [&] {
        for (GeneratedBody& g : generated) {
            Body b = readGeneratedBody<D>(g, caseSetupDict, axisymmetric);
            fillBody<D>(b, bodies, *g.properties);
            bodies.push_back(std::move(b));
        }
    };
    if (generatorsFirst) fillGenerated();
    for (const std::string& name : names) {
        Body b = readBody<D>(*bodiesDict, name, caseSetupDict, axisymmetric);
        fillBody<D>(b, bodies, bodiesDict->subDict(name));
        bodies.push_back(std::move(b));
    }
    if (!generatorsFirst) fillGenerated();

    ParticleStore<D> store;
    using Vector = typename Dim<D>::Vector;
    store.addVectorField("x", Dimensions::length(), true, "position");
    store.addVectorField("v", Dimensions::velocity(), true, "velocity");
    store.addScalarField("m", Dimensions::mass(), true, "mass");
    store.addScalarField("rho", Dimensions::density(), true, "density");
    store.addScalarField("e", Dimensions::specificEnergy(), true, "specific internal energy");
    store.addScalarField("h", Dimensions::length(), true, "smoothing length");
    store.addLabelField("id", true, "particle index at set-up");

    if (summary) summary->clear();
    for (const Body& b : bodies) {
        const Index begin = store.addSet(b.name, b.material, static_cast<Index>(b.points.size()));
        auto& x = store.vector("x");
        auto& v = store.vector("v");
        auto& m = store.scalar("m");
        auto& rho = store.scalar("rho");
        auto& e = store.scalar("e");
        auto& h = store.scalar("h");
        auto& id = store.label("id");
        const Vector vb = toDim<D>(b.v);
        Real mass = 0;
        for (std::size_t k = 0; k < b.points.size(); ++k) {
            const Index i = begin + static_cast<Index>(k);
            const Vector3& p = b.points[k];
            x[i] = toDim<D>(p);
            v[i] = vb;
            if (b.radial) {
                const Vector d = toDim<D>(p) - toDim<D>(b.radialCentre);
                const Real r = d.norm();
                if (r > 0) v[i] += b.radialSpeed / r * d;
            }
            if (b.rotating) v[i] += toDim<D>(Vector3(b.omega.cross(p - b.rotationCentre)));
            if (b.profileCoordinate >= 0) v[i] += toDim<D>(Vector3(profileSpeed(b.profile, p[b.profileCoordinate]) * b.profileDirection));
            // Axisymmetric: the particle stands for the ring of cross-section cellVolume at radius r.
            m[i] = b.rho * b.cellVolume * (axisymmetric ? 2 * std::numbers::pi * std::max<Real>(p[0], 0) : 1);
            rho[i] = b.rho;
            e[i] = b.e;
            h[i] = b.hdx * b.dx;
            id[i] = i;
            mass += m[i];
        }
        if (b.totalEnergy >= 0)
            for (std::size_t k = 0; k < b.points.size(); ++k) e[begin + static_cast<Index>(k)] = b.totalEnergy / mass;
        if (summary)
            summary->push_back(BodySummary{b.name, b.material, static_cast<Index>(b.points.size()), mass, b.dx});
    }
    return store;
}

template ParticleStore<1> generateParticles<1>(const Dictionary&, std::vector<BodySummary>*);
template ParticleStore<2> generateParticles<2>(const Dictionary&, std::vector<BodySummary>*);
template ParticleStore<3> generateParticles<3>(const Dictionary&, std::vector<BodySummary>*);

// ---- generators ---------------------------------------------------------------------------------

std::unique_ptr<BodyGenerator> BodyGenerator::New(const std::string& name, const Dictionary& dict,
                                                  const GeneratorContext& context) {
    const std::string type = dict.get<std::string>("type");
    return Registry::create(type, dict.where("type"), name, dict, context);
}

GeneratedBody BodyGenerator::part(const Dictionary& dict, const std::string& key, const std::string& bodyName,
                                  const PartDefaults& defaults, bool required) {
    GeneratedBody g;
    g.name = bodyName;
    if (dict.found(key)) {
        if (!dict.isDict(key))
            throw Error(str() << "'" << key << "' must be a part dictionary { material ..; rho ..; .. } (the "
                              << "entries of a body without geometry)",
                        dict.where(key));
        g.properties = &dict.subDict(key);
    } else {
        if (required)
            throw Error(str() << "The generator needs its part dictionary '" << key << "' { thickness ..; .. }",
                        dict.where());
        g.ownProperties = std::make_unique<Dictionary>(dict.path() + "/" + key, dict.file());
        g.properties = g.ownProperties.get();
    }
    const Dictionary& p = *g.properties;
    for (const char* computed : {"geometry", "transform"})
        if (p.found(computed))
            throw Error(str() << "The generator computes the geometry of '" << bodyName << "': remove '" << computed
                              << "' from '" << key << "'",
                        p.where(computed));
    g.material = p.found("material") ? p.get<std::string>("material") : defaults.material;
    if (g.material == defaults.material) {
        g.rho = defaults.rho;
        if (defaults.explosive) g.e = defaults.e;
    } else if (!p.found("rho")) {
        throw Error(str() << "'" << key << "' of material '" << g.material << "' needs its density 'rho' (the default "
                          << defaults.rho << " kg/m^3 is that of " << defaults.material << ")",
                    p.where("material"));
    } else if (defaults.explosive && !p.found("e") && !p.found("totalEnergy")) {
        throw Error(str() << "The explosive '" << key << "' of material '" << g.material
                          << "' needs its initial specific energy: 'e' = E0/rho0 of its JWL set (for "
                          << defaults.material << " " << defaults.e << " J/kg), or 'totalEnergy'",
                    p.where("material"));
    }
    return g;
}

PartDefaults copperOFHCDefaults() { return {"copperOFHC", 8930, 0, false}; }
PartDefaults compositionBDefaults() { return {"compositionB", 1717, 8.5e9 / 1717, true}; }
PartDefaults steel4340Defaults() { return {"steel4340", 7830, 0, false}; }

RigidTransform generatorFrame(const Vector3& origin, const Vector3& direction, const Vector3& outOfPlane,
                              const GeneratorContext& context) {
    RigidTransform T;
    T.t = origin;
    if (context.axisymmetric) {
        if (direction[1] < 0) T.R(1, 1) = -1;
        return T;
    }
    const Vector3 y = direction.normalized();
    Vector3 z(0, 0, 1);
    if (context.dim == 3) {
        const Vector3 hint = outOfPlane.norm() > 0 ? outOfPlane
                             : std::abs(y[2]) < 0.9 ? Vector3(0, 0, 1)
                                                    : Vector3(1, 0, 0);
        z = (hint - hint.dot(y) * y).normalized();
    }
    T.R.col(0) = y.cross(z);
    T.R.col(1) = y;
    T.R.col(2) = z;
    return T;
}

void readGeneratorAxis(const Dictionary& dict, const GeneratorContext& context, Vector3& origin, Vector3& direction) {
    origin = dict.found("origin") ? readPoint(dict, "origin", context.dim) : Vector3::Zero();
    direction = dict.getVectorOrDefault("direction", Dimensions::none(), Vector3(0, 1, 0));
    const Real norm = direction.norm();
    if (!(norm > 0) || !std::isfinite(norm))
        throw Error(str() << "'direction' must be a non-zero vector, found " << vectorString(direction),
                    dict.where("direction"));
    if (context.dim == 2 && direction[2] != 0)
        throw Error(str() << "In a 2D case 'direction' must lie in the x-y plane, found " << vectorString(direction),
                    dict.where("direction"));
    direction /= norm;
    if (context.axisymmetric) {
        if (origin[0] != 0)
            throw Error(str() << "In an axisymmetric case the axis is r = 0: 'origin' must be (0 z 0), found "
                              << vectorString(origin, 2) << " m",
                        dict.where("origin"));
        if (std::abs(std::abs(direction[1]) - 1) > 1e-12)
            throw Error(str() << "In an axisymmetric case 'direction' must be the axis, (0 1 0) or (0 -1 0), found "
                              << vectorString(direction),
                        dict.where("direction"));
        direction = Vector3(0, direction[1] > 0 ? 1 : -1, 0);
    }
}

Real readInRange(const Dictionary& dict, const std::string& key, Real lo, Real hi, bool closedAbove,
                 const std::string& unit) {
    const Real value = dict.getScalar(key, Dimensions::none());
    if (!(value > lo && (closedAbove ? value <= hi : value < hi)))
        throw Error(str() << "'" << key << "' must satisfy " << lo << " < " << key << (closedAbove ? " <= " : " < ")
                          << hi << unit << ", found " << value,
                    dict.where(key));
    return value;
}

}  // namespace era
