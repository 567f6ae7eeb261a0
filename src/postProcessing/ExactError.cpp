// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/ExactError.hpp"

#include "core/Error.hpp"
#include "postProcessing/NumberFormat.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace era {

namespace {

constexpr Real nan = std::numeric_limits<Real>::quiet_NaN();

const std::vector<std::string>& fieldChoices() {
    static const std::vector<std::string> c{"e", "p", "rho", "v"};
    return c;
}

}  // namespace

template <int D>
ExactError<D>::ExactError(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject<D>(name, dict, context) {
    solution_ = ExactSolution::New(dict);
    const int j = solution_->geometry();
    const bool radial = solution_->radial();

    axisymmetric_ = dict.getSwitchOrDefault("axisymmetric", false);
    if (axisymmetric_ && D != 2)
        throw Error(str() << "exactError '" << name << "': axisymmetric (r-z) coordinates need a 2D case, this one is "
                          << D << "D",
                    dict.where("axisymmetric"));
    if (radial && j == 2 && D == 1)
        throw Error(str() << "exactError '" << name << "': a cylindrical solution needs a 2D or 3D case",
                    dict.where("geometry"));
    if (radial && j == 3 && (D == 1 || (D == 2 && !axisymmetric_)))
        throw Error(str() << "exactError '" << name
                          << "': a spherical solution needs a 3D case or a 2D axisymmetric one (axisymmetric yes)",
                    dict.where("geometry"));

    const int defaultAxis = (radial && j == 2 && D == 3) ? 2 : (axisymmetric_ ? 1 : 0);
    axis_ = dict.getOrDefault<int>("axis", defaultAxis);
    if (axis_ < 0 || axis_ >= D)
        throw Error(str() << "exactError '" << name << "': axis must be 0.." << D - 1 << " in a " << D << "D case, found "
                          << axis_,
                    dict.where("axis"));
    if (radial)
        centre_ = toDim<D>(dict.getVectorOrDefault("centre", Dimensions::length(), Vector3::Zero()));
    tStart_ = dict.getScalarOrDefault("tStart", Dimensions::time(), 0);

    if (dict.found("range")) {
        const auto r = dict.get<std::vector<Real>>("range");
        if (r.size() != 2 || !(r[0] < r[1]))
            throw Error(str() << "exactError '" << name << "': range must be two numbers (lo hi) with lo < hi", dict.where("range"));
        if (radial && r[0] < 0)
            throw Error(str() << "exactError '" << name << "': a radial range must start at >= 0, found " << r[0],
                        dict.where("range"));
        hasRange_ = true;
        rangeLo_ = r[0];
        rangeHi_ = r[1];
    }

    fieldNames_ = dict.getOrDefault<std::vector<std::string>>("fields", {"rho", "v", "p"});
    fieldsWhere_ = dict.found("fields") ? dict.where("fields") : dict.where();
    if (fieldNames_.empty())
        throw Error(str() << "exactError '" << name << "': the fields list is empty", fieldsWhere_);
    for (const std::string& f : fieldNames_) {
        if (f == "rho")
            fields_.push_back(Field::rho);
        else if (f == "v")
            fields_.push_back(Field::v);
        else if (f == "p")
            fields_.push_back(Field::p);
        else if (f == "e")
            fields_.push_back(Field::e);
        else {
            std::string msg = "exactError '" + name + "': cannot compare field '" + f + "'";
            const std::string near = closestMatch(f, fieldChoices());
            if (!near.empty()) msg += " (did you mean '" + near + "'?)";
            throw Error(msg + "\nThe fields an exact solution gives are " + joinChoices(fieldChoices()), fieldsWhere_);
        }
    }
}

template <int D>
void ExactError<D>::prepare(const ParticleStore<D>& store) {
    auto require = [&](const std::string& field, FieldType type, const std::string& why, const SourceLocation& at) {
        if (!store.has(field) || store.info(field).type != type)
            throw Error(str() << "exactError '" << this->name() << "': the particles have no " << fieldTypeName(type)
                              << " field '" << field << "' (" << why << ")",
                        at);
    };
    require("x", FieldType::Vector, "positions", this->where());
    require("m", FieldType::Scalar, "mass, for the weights m/rho", this->where());
    require("rho", FieldType::Scalar, "density, for the weights m/rho", this->where());
    storeHasP_ = store.has("p") && store.info("p").type == FieldType::Scalar;
    for (Field f : fields_) {
        if (f == Field::v) require("v", FieldType::Vector, "velocity", fieldsWhere_);
        if (f == Field::e) require("e", FieldType::Scalar, "specific internal energy", fieldsWhere_);
        if (f == Field::p && !storeHasP_) require("e", FieldType::Scalar, "to form p = (gamma-1) rho e", fieldsWhere_);
    }
}

template <int D>
typename ExactError<D>::Vector ExactError<D>::radialOffset(const Vector& x) const {
    const Vector d = x - centre_;
    const int j = solution_->geometry();
    if (j == 1) {
        Vector o = Vector::Zero();
        o[axis_] = d[axis_];
        return o;
    }
    if (j == 2) {
        if constexpr (D == 2) {
            if (axisymmetric_) {  // the cylinder axis is the symmetry axis: radius = r coordinate
                Vector o = Vector::Zero();
                o[0] = d[0];
                return o;
            }
            return d;
        } else if constexpr (D == 3) {
            Vector o = d;
            o[axis_] = 0;
            return o;
        }
    }
    return d;  // spherical: 3D, or 2D axisymmetric (r, z)
}

template <int D>
Real ExactError<D>::coordinate(const Vector& x) const {
    if (!solution_->radial()) return x[axis_];
    return radialOffset(x).norm();
}

template <int D>
Real ExactError<D>::velocityComponent(const Vector& x, const Vector& v) const {
    if (!solution_->radial()) return v[axis_];
    const Vector o = radialOffset(x);
    const Real r = o.norm();
    return r > 0 ? v.dot(o) / r : 0;
}

template <int D>
typename ExactError<D>::Result ExactError<D>::evaluate(const ParticleStore<D>& store, double time) const {
    const Real t = time - tStart_;
    const auto& x = store.vector("x");
    const auto& m = store.scalar("m");
    const auto& rho = store.scalar("rho");
    const std::vector<typename Dim<D>::Vector>* v = nullptr;
    const std::vector<Real>* e = store.has("e") ? &store.scalar("e") : nullptr;
    const std::vector<Real>* p = storeHasP_ ? &store.scalar("p") : nullptr;
    for (Field f : fields_)
        if (f == Field::v) v = &store.vector("v");

    const Index n = store.size();
    const std::size_t nf = fields_.size();
    std::vector<Real> coord(static_cast<std::size_t>(n));
    std::vector<char> inside(static_cast<std::size_t>(n));
    std::vector<Real> diff(static_cast<std::size_t>(n) * nf);
#pragma omp parallel for schedule(dynamic, 256)
    for (Index i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Real c = coordinate(x[k]);
        coord[k] = c;
        inside[k] = !hasRange_ || (c >= rangeLo_ && c <= rangeHi_);
        if (!inside[k]) continue;
        const ExactState s = solution_->at(c, t);
        for (std::size_t q = 0; q < nf; ++q) {
            Real d = 0;
            switch (fields_[q]) {
                case Field::rho: d = rho[k] - s.rho; break;
                case Field::v: d = velocityComponent(x[k], (*v)[k]) - s.u; break;
                case Field::e: d = (*e)[k] - s.e; break;
                case Field::p: {
                    const Real pi = p ? (*p)[k] : (solution_->gamma(c, t) - 1) * rho[k] * (*e)[k];
                    d = pi - s.p;
                    break;
                }
            }
            diff[k * nf + q] = d;
        }
    }

    Result result;
    result.norms.assign(nf, Norms{});
    std::vector<Real> s1(nf, 0), s2(nf, 0);
    Real wsum = 0;
    for (Index i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (!inside[k]) continue;
        ++result.count;
        const Real w = m[k] / rho[k];
        wsum += w;
        for (std::size_t q = 0; q < nf; ++q) {
            const Real d = std::abs(diff[k * nf + q]);
            s1[q] += w * d;
            s2[q] += w * d * d;
            // A nan (an undefined particle value) propagates instead of being skipped.
            Real& linf = result.norms[q].Linf;
            if (!std::isnan(linf) && !(d <= linf)) linf = d;
        }
    }
    for (std::size_t q = 0; q < nf; ++q) {
        if (result.count == 0) {
            result.norms[q] = Norms{nan, nan, nan};
        } else {
            result.norms[q].L1 = s1[q] / wsum;
            result.norms[q].L2 = std::sqrt(s2[q] / wsum);
        }
    }

    if (const auto front = solution_->shock(t)) {
        ShockMeasure sm;
        sm.exact = front->radius;
        std::vector<Index> order;
        for (Index i = 0; i < n; ++i)
            if (inside[static_cast<std::size_t>(i)]) order.push_back(i);
        if (order.empty()) {
            sm.atMaxDensity = sm.halfJump = sm.maxDensity = nan;
        } else {
            // Outside in: decreasing radius (ties by index, for a reproducible scan).
            std::sort(order.begin(), order.end(), [&](Index a, Index b) {
                const Real ra = coord[static_cast<std::size_t>(a)], rb = coord[static_cast<std::size_t>(b)];
                return ra != rb ? ra > rb : a < b;
            });
            sm.maxDensity = -std::numeric_limits<Real>::infinity();
            for (Index i : order) {
                const auto k = static_cast<std::size_t>(i);
                if (rho[k] > sm.maxDensity) {
                    sm.maxDensity = rho[k];
                    sm.atMaxDensity = coord[k];
                }
            }
            const Real threshold = 0.5 * (front->densityAhead + front->densityBehind);
            sm.halfJump = nan;
            for (std::size_t q = 0; q < order.size(); ++q) {
                const auto k = static_cast<std::size_t>(order[q]);
                if (rho[k] <= threshold) continue;
                if (q == 0) {
                    sm.halfJump = coord[k];
                } else {
                    const auto o = static_cast<std::size_t>(order[q - 1]);
                    const Real f = (threshold - rho[o]) / (rho[k] - rho[o]);
                    sm.halfJump = coord[o] + f * (coord[k] - coord[o]);
                }
                break;
            }
        }
        result.shock = sm;
    }
    return result;
}

template <int D>
std::string ExactError<D>::header() const {
    std::string h = "# exactError " + this->name() + ": " + solution_->describe();
    if (tStart_ != 0) h += "; tStart " + formatNumber(tStart_, 10);
    h += "\n# weights m/rho; ";
    if (!solution_->radial()) {
        h += "coordinate x[" + std::to_string(axis_) + "]";
    } else {
        Vector3 c = toVector3<D>(centre_);
        h += "radius from " + formatVector(c, 10) + (axisymmetric_ ? " (axisymmetric r-z)" : "");
    }
    if (hasRange_) h += " in [" + formatNumber(rangeLo_, 10) + ", " + formatNumber(rangeHi_, 10) + "]";
    h += "; L1 = sum(w|f-fe|)/sum(w), L2 = sqrt(sum(w (f-fe)^2)/sum(w)), Linf = max|f-fe|";
    if (solution_->radial())
        h += "; rShockHalfJump: rho first above (rhoAhead+rhoBehind)/2 scanning inward";
    h += "\n# Time";
    for (const std::string& f : fieldNames_) h += "\tL1(" + f + ")\tL2(" + f + ")\tLinf(" + f + ")";
    if (solution_->radial()) h += "\trShockExact\trShockMaxRho\trShockHalfJump\tmaxRho";
    h += "\tcount\n";
    return h;
}

template <int D>
void ExactError<D>::execute(const ParticleStore<D>& store, double time) {
    const int prec = this->context().writePrecision;
    if (!file_) {
        const auto path = this->outputDirectory() / "exactError.dat";
        file_ = std::make_unique<std::ofstream>(path, std::ios::out | std::ios::trunc);
        if (!*file_)
            throw Error(str() << "exactError '" << this->name() << "': cannot open " << path.string() << " for writing",
                        this->where());
        *file_ << header() << std::flush;
    }
    const Result r = evaluate(store, time);
    std::string row = formatNumber(time, prec);
    for (const Norms& n : r.norms)
        row += '\t' + formatNumber(n.L1, prec) + '\t' + formatNumber(n.L2, prec) + '\t' + formatNumber(n.Linf, prec);
    if (r.shock)
        row += '\t' + formatNumber(r.shock->exact, prec) + '\t' + formatNumber(r.shock->atMaxDensity, prec) + '\t' +
               formatNumber(r.shock->halfJump, prec) + '\t' + formatNumber(r.shock->maxDensity, prec);
    row += '\t' + std::to_string(r.count);
    *file_ << row << '\n' << std::flush;
    if (!*file_)
        throw Error(str() << "exactError '" << this->name() << "': writing "
                          << (this->outputDirectory() / "exactError.dat").string() << " failed",
                    this->where());
}

template class ExactError<1>;
template class ExactError<2>;
template class ExactError<3>;

ERA_REGISTER_FUNCTION_OBJECT(ExactError, "exactError")

}  // namespace era
