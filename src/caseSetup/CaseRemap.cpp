// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/CaseRemap.hpp"

#include "caseSetup/Geometry.hpp"
#include "caseSetup/GeometryInput.hpp"
#include "caseSetup/ParticleGenerator.hpp"
#include "io/CaseLayout.hpp"
#include "io/ParticleFieldIO.hpp"

#include <cmath>
#include <numbers>

namespace era {

namespace fs = std::filesystem;

Real remapCellSide(Real volume, Real radius, bool axisymmetric) {
    if (!axisymmetric) return std::sqrt(volume);
    const Real pi = std::numbers::pi;
    const Real r = std::max<Real>(radius, 0);
    if (r > 0) {
        const Real l = std::sqrt(volume / (2 * pi * r));
        if (l <= 2 * r) return l;
    }
    // A cell across the axis: pi (r + l/2)^2 l = V, increasing in l; bisection from l = 2 r.
    Real lo = 2 * r, hi = std::max<Real>(2 * r, std::cbrt(4 * volume / pi)) * 2;
    for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
        const Real mid = 0.5 * (lo + hi);
        (pi * (r + mid / 2) * (r + mid / 2) * mid < volume ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

namespace {

/// The source time directory: `time` is a stored time's value or the word latestTime.
TimeDirectory sourceTime(const Dictionary& dict, const CaseLayout& source) {
    const std::vector<TimeDirectory> times = source.times();
    std::vector<std::string> names;
    for (const auto& t : times) names.push_back(t.name);
    TokenStream ts = dict.stream("time");
    if (!ts.atEnd() && !ts.peek().isNumber()) {
        const std::string word = dict.getWord("time", {"latestTime"});
        if (times.empty())
            throw Error("The source case " + source.root().string() + " has no time directory", dict.where("time"));
        return times.back();
    }
    const Real value = dict.getScalar("time", Dimensions::time());
    if (const auto t = source.findTime(value)) return *t;
    throw Error(str() << "The source case " << source.root().string() << " has no time " << value
                      << "; its stored times are " << joinChoices(names) << " (or use 'time latestTime;')",
                dict.where("time"));
}

/// The 3 x 3 deviatoric stress of a 2D source particle in its local frame (x, y, z): planar
/// plane strain, or r-z with the hoop component on the third axis.
Eigen::Matrix3d sourceStress3(const Eigen::Matrix2d& S) {
    Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
    out.topLeftCorner<2, 2>() = S;
    out(2, 2) = -(S(0, 0) + S(1, 1));
    return out;
}

struct Particle {
    Vector3 x, v;
    Real m = 0, h = 0;
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();  ///< world frame
    Index source = 0;                             ///< index in the source store
};

}  // namespace

template <int D>
void remapParticles(const Dictionary& caseSetupDict, const fs::path& caseDir, bool axisymmetric,
                    ParticleStore<D>& store, std::vector<RemapSummary>* summary) {
    const Dictionary* remapDict = caseSetupDict.findDict("remap");
    if (!remapDict) return;
    const Real pi = std::numbers::pi;
    const Real defaultHdx = caseSetupDict.found("hdx") ? caseSetupDict.getScalar("hdx", Dimensions::none()) : 1.3;
    const GeneratorContext context{D, axisymmetric, nullptr};

    for (const std::string& name : remapDict->keys()) {
        if (!remapDict->isDict(name))
            throw Error(str() << "Entry '" << name << "' of 'remap' must be a dictionary { sourceCase ..; time ..; set ..; }",
                        remapDict->where(name));
        if (store.findSet(name))
            throw Error(str() << "Remap '" << name << "' has the name of another set; rename it", remapDict->where(name));
        const Dictionary& dict = remapDict->subDict(name);

        fs::path sourceDir = dict.get<std::string>("sourceCase");
        if (sourceDir.is_relative()) sourceDir = caseDir / sourceDir;
        if (!fs::is_directory(sourceDir))
            throw Error("The source case " + sourceDir.lexically_normal().string() + " does not exist",
                        dict.where("sourceCase"));
        const CaseLayout source(sourceDir.lexically_normal());
        const TimeDirectory time = sourceTime(dict, source);
        const fs::path timeDir = source.timePath(time.name);

        const ParticleSetsInfo info = readParticleSetsInfo(timeDir);
        if (info.dimension != 2)
            throw Error(str() << "The source " << timeDir.string() << " is " << info.dimension
                              << "D; remap maps 2D cases (planar or axisymmetric)",
                        dict.where("sourceCase"));
        const bool fromAxisymmetric = info.geometry == "axisymmetric";
        if (!fromAxisymmetric && (D != 2 || axisymmetric))
            throw Error(str() << "The source case is 2D planar: it maps to a 2D planar case only (this case is "
                              << (D == 3 ? "3D" : "axisymmetric") << ")",
                        dict.where("sourceCase"));
        ParticleStore<2> src;
        readParticleFields<2>(timeDir, src);

        std::vector<std::string> setNames;
        for (const auto& s : src.sets()) setNames.push_back(s.name);
        const std::string setName = dict.get<std::string>("set");
        const ParticleSet* set = src.findSet(setName);
        if (!set)
            throw Error(str() << "The source " << timeDir.string() << " has no set '" << setName
                              << "'; its sets are " << joinChoices(setNames),
                        dict.where("set"));
        const std::string material = dict.found("material") ? dict.get<std::string>("material") : set->material;

        std::unique_ptr<Geometry> region = dict.isDict("region") ? Geometry::New(dict.subDict("region"), 2) : nullptr;
        const Real minimumSpeed = dict.getScalarOrDefault("minimumSpeed", Dimensions::velocity(), 0);
        if (!(minimumSpeed >= 0) || !std::isfinite(minimumSpeed))
            throw Error(str() << "'minimumSpeed' must be >= 0, found " << minimumSpeed << " m/s", dict.where("minimumSpeed"));
        Vector3 origin, direction;
        readGeneratorAxis(dict, context, origin, direction);
        const Vector3 outOfPlane = D == 3 ? dict.getVectorOrDefault("outOfPlane", Dimensions::none(), Vector3::Zero())
                                          : Vector3::Zero();
        if (D == 3 && outOfPlane.norm() > 0 && outOfPlane.normalized().cross(direction).norm() < 1e-6)
            throw Error("'outOfPlane' must not be parallel to 'direction'", dict.where("outOfPlane"));
        const RigidTransform frame = generatorFrame(origin, direction, outOfPlane, context);
        const Real hdx = dict.found("hdx") ? dict.getScalar("hdx", Dimensions::none()) : defaultHdx;
        if (!(hdx > 0) || !std::isfinite(hdx))
            throw Error(str() << "'hdx' must be > 0, found " << hdx, dict.where("hdx"));

        // Carried scalar fields.
        std::vector<std::string> scalars;
        std::vector<std::string> sourceScalars;
        for (const auto& f : src.fields())
            if (f.type == FieldType::Scalar) sourceScalars.push_back(f.name);
        if (dict.found("fields")) {
            scalars = dict.get<std::vector<std::string>>("fields");
            for (const std::string& f : scalars) {
                if (f == "m" || f == "rho" || f == "e" || f == "h")
                    throw Error("'" + f + "' is always carried: list only the others", dict.where("fields"));
                if (std::find(sourceScalars.begin(), sourceScalars.end(), f) == sourceScalars.end())
                    throw Error(str() << "The source has no scalar field '" << f << "'; its scalar fields are "
                                      << joinChoices(sourceScalars),
                                dict.where("fields"));
            }
        } else {
            for (const char* f : {"epsP", "damage"})
                if (src.has(f)) scalars.push_back(f);
        }
        const bool stress = src.has("S");

        const auto& xs = src.vector("x");
        const auto& vs = src.vector("v");
        const auto& ms = src.scalar("m");
        const auto& rhos = src.scalar("rho");
        const auto& ids = src.label("id");
        const std::vector<Eigen::Matrix2d>* Ss = stress ? &src.tensor("S") : nullptr;

        std::vector<Particle> made;
        RemapSummary s;
        s.name = name;
        s.source = sourceDir.lexically_normal().string() + "/" + time.name + "/" + setName;
        s.material = material;
        for (Index i = set->begin; i < set->end; ++i) {
            const Vector3 p(xs[i][0], xs[i][1], 0);
            if (region && !region->inside(p)) continue;
            if (vs[i].norm() < minimumSpeed) continue;
            ++s.sourceParticles;
            s.sourceMass += ms[i];
            const Real volume = ms[i] / rhos[i];
            const Eigen::Matrix3d S3 = stress ? sourceStress3((*Ss)[i]) : Eigen::Matrix3d::Zero();
            const Real r = xs[i][0], z = xs[i][1];
            const Real side = remapCellSide(volume, r, fromAxisymmetric);
            auto place = [&](const Vector3& local, const Vector3& localV, const Eigen::Matrix3d& localS, Real mass) {
                Particle q;
                q.x = frame.apply(local);
                q.v = frame.R * localV;
                q.S = frame.R * localS * frame.R.transpose();
                q.m = mass;
                q.h = hdx * std::pow(mass / rhos[i], 1.0 / D);
                q.source = i;
                made.push_back(q);
            };
            const Vector3 v(vs[i][0], vs[i][1], 0);
            if (!fromAxisymmetric || (D == 2 && axisymmetric)) {
                // Planar -> planar, r-z -> r-z: moved (and turned) only.
                place(p, v, S3, ms[i]);
                if (D == 2 && axisymmetric) made.back().h = hdx * side;
                continue;
            }
            if (D == 2) {
                // r-z -> planar: the meridian section, mirrored about the axis.
                Eigen::Matrix3d mirrored = S3;
                mirrored(0, 1) = mirrored(1, 0) = -S3(0, 1);
                if (side > 2 * r) {
                    place(Vector3(0, z, 0), Vector3(0, v[1], 0), 0.5 * (S3 + mirrored), rhos[i] * side * 2 * (r + side / 2));
                } else {
                    place(Vector3(r, z, 0), v, S3, rhos[i] * side * side);
                    place(Vector3(-r, z, 0), Vector3(-v[0], v[1], 0), mirrored, rhos[i] * side * side);
                }
                continue;
            }
            // r-z -> 3D: the ring revolved about the axis (the frame's y).
            if (side > 2 * r) {
                Eigen::Matrix3d onAxis = S3;  // axisymmetric about y: S_rr = S_thth
                onAxis(0, 0) = onAxis(2, 2) = 0.5 * (S3(0, 0) + S3(2, 2));
                onAxis(0, 1) = onAxis(1, 0) = 0;
                place(Vector3(0, z, 0), Vector3(0, v[1], 0), onAxis, ms[i]);
                continue;
            }
            const int n = std::max(1, static_cast<int>(std::lround(2 * pi * r / side)));
            const Real golden = 0.6180339887498949;
            const Real phase = golden * static_cast<Real>(ids[i]) - std::floor(golden * static_cast<Real>(ids[i]));
            for (int k = 0; k < n; ++k) {
                const Real phi = 2 * pi * (k + phase) / n;
                const Real c = std::cos(phi), sn = std::sin(phi);
                Eigen::Matrix3d Q;  // columns e_r, e_z, e_theta in the frame's coordinates
                Q << c, 0, -sn,
                     0, 1, 0,
                     sn, 0, c;
                place(Vector3(r * c, z, r * sn), Vector3(v[0] * c, v[1], v[0] * sn), Q * S3 * Q.transpose(), ms[i] / n);
            }
        }
        if (made.empty())
            throw Error(str() << "Remap '" << name << "' selects no particle of " << s.source
                              << " (region, minimumSpeed)",
                        dict.where());

        // Append as a new set.
        std::vector<std::string> carried = scalars;
        for (const std::string& f : carried) {
            const FieldInfo& fi = src.info(f);
            store.addScalarField(f, fi.dims, true, fi.description);
        }
        if (stress) store.addTensorField("S", Dimensions::pressure(), true, "deviatoric stress");
        const Index begin = store.addSet(name, material, static_cast<Index>(made.size()));
        auto& x = store.vector("x");
        auto& v = store.vector("v");
        auto& m = store.scalar("m");
        auto& rho = store.scalar("rho");
        auto& e = store.scalar("e");
        auto& h = store.scalar("h");
        auto& id = store.label("id");
        const auto& es = src.scalar("e");
        for (std::size_t k = 0; k < made.size(); ++k) {
            const Index i = begin + static_cast<Index>(k);
            const Particle& q = made[k];
            x[i] = toDim<D>(q.x);
            v[i] = toDim<D>(q.v);
            m[i] = q.m;
            rho[i] = rhos[q.source];
            e[i] = es[q.source];
            h[i] = q.h;
            id[i] = i;
            s.mass += q.m;
            ++s.particles;
            if (stress) store.tensor("S")[i] = q.S.template topLeftCorner<D, D>();
            for (const std::string& f : carried) store.scalar(f)[i] = src.scalar(f)[q.source];
        }
        if (summary) summary->push_back(s);
    }
}

template void remapParticles<2>(const Dictionary&, const fs::path&, bool, ParticleStore<2>&, std::vector<RemapSummary>*);
template void remapParticles<3>(const Dictionary&, const fs::path&, bool, ParticleStore<3>&, std::vector<RemapSummary>*);

}  // namespace era
