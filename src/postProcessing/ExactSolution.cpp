// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/ExactSolution.hpp"

#include "core/Error.hpp"
#include "postProcessing/NohExact.hpp"
#include "postProcessing/NumberFormat.hpp"
#include "postProcessing/RiemannExact.hpp"
#include "postProcessing/SedovExact.hpp"

#include <cmath>

namespace era {

namespace {

std::string num(Real v) { return formatNumber(v, 10); }

const char* geometryName(int j) { return j == 1 ? "planar" : j == 2 ? "cylindrical" : "spherical"; }

Real readGamma(const Dictionary& dict) {
    const Real g = dict.getScalar("gamma", Dimensions::none());
    if (!(g > 1) || !std::isfinite(g))
        throw Error(str() << "gamma must be > 1 (ratio of specific heats), found " << g, dict.where("gamma"));
    return g;
}

Real readPositive(const Dictionary& dict, const std::string& key, const Dimensions& dims, bool allowZero = false) {
    const Real v = dict.getScalar(key, dims);
    if (!std::isfinite(v) || v < 0 || (!allowZero && v == 0))
        throw Error(str() << "'" << key << "' must be " << (allowZero ? ">= 0" : "> 0") << ", found " << v,
                    dict.where(key));
    return v;
}

/// Rethrow an error of an exact-solution class at the dictionary that configured it.
template <class F>
auto located(const Dictionary& dict, F&& build) {
    try {
        return build();
    } catch (const Error& e) {
        if (!e.where().file.empty() || !e.where().entryPath.empty()) throw;
        throw Error(e.message(), dict.where());
    }
}

/// riemann: Toro's exact solver for a shock tube along one axis.
class RiemannSolution : public ExactSolution {
public:
    explicit RiemannSolution(const Dictionary& dict)
        : x0_(dict.getScalar("x0", Dimensions::length())), riemann_(located(dict, [&] {
              const Dictionary& l = dict.subDict("left");
              const Dictionary& r = dict.subDict("right");
              const Real gl = l.found("gamma") ? readGamma(l) : readGamma(dict);
              const Real gr = r.found("gamma") ? readGamma(r) : readGamma(dict);
              return RiemannExact(side(l), side(r), gl, gr);
          })) {}

    ExactState at(Real x, Real t) const override { return riemann_.at(x, t, x0_); }
    Real gamma(Real x, Real t) const override {
        if (t <= 0) return x < x0_ ? riemann_.gammaLeft() : riemann_.gammaRight();
        return riemann_.gammaAt((x - x0_) / t);
    }
    bool radial() const override { return false; }
    int geometry() const override { return 1; }
    std::string describe() const override {
        const GasState& l = riemann_.left();
        const GasState& r = riemann_.right();
        return str() << "riemann left (rho u p) = (" << num(l.rho) << ' ' << num(l.u) << ' ' << num(l.p) << ") gamma "
                     << num(riemann_.gammaLeft()) << ", right (" << num(r.rho) << ' ' << num(r.u) << ' ' << num(r.p)
                     << ") gamma " << num(riemann_.gammaRight()) << ", x0 " << num(x0_) << "; p* " << num(riemann_.pStar())
                     << " u* " << num(riemann_.uStar());
    }

private:
    static GasState side(const Dictionary& d) {
        GasState s;
        s.rho = readPositive(d, "rho", Dimensions::density());
        s.u = d.getScalarOrDefault("u", Dimensions::velocity(), 0);
        s.p = readPositive(d, "p", Dimensions::pressure(), true);
        return s;
    }

    Real x0_;
    RiemannExact riemann_;
};

/// sedov: the point blast in a cold uniform gas.
class SedovSolution : public ExactSolution {
public:
    explicit SedovSolution(const Dictionary& dict)
        : sedov_(located(dict, [&] { return SedovExact(readExactGeometry(dict), readGamma(dict)); })) {
        // Energy per unit area / length / total for j = 1, 2, 3: kg s^-2, kg m s^-2, kg m^2 s^-2.
        energy_ = readPositive(dict, "energy", Dimensions::make(1, sedov_.geometry() - 1, -2));
        rho0_ = readPositive(dict, "rho0", Dimensions::density());
    }

    ExactState at(Real r, Real t) const override { return sedov_.state(r, t, energy_, rho0_); }
    Real gamma(Real, Real) const override { return sedov_.gamma(); }
    bool radial() const override { return true; }
    int geometry() const override { return sedov_.geometry(); }
    std::optional<ShockFront> shock(Real t) const override {
        return ShockFront{sedov_.shockRadius(energy_, rho0_, t), rho0_, sedov_.postShockDensity(rho0_)};
    }
    std::string describe() const override {
        return str() << "sedov " << geometryName(sedov_.geometry()) << " gamma " << num(sedov_.gamma()) << " energy "
                     << num(energy_) << " rho0 " << num(rho0_) << "; alpha " << num(sedov_.alpha());
    }

private:
    SedovExact sedov_;
    Real energy_ = 0, rho0_ = 0;
};

/// noh: the cold-gas implosion.
class NohSolution : public ExactSolution {
public:
    explicit NohSolution(const Dictionary& dict)
        : noh_(located(dict, [&] {
              const int j = readExactGeometry(dict);
              const Real g = readGamma(dict);
              return NohExact(j, g, readPositive(dict, "rho0", Dimensions::density()),
                              readPositive(dict, "u0", Dimensions::velocity()));
          })) {}

    ExactState at(Real r, Real t) const override { return noh_.state(r, t); }
    Real gamma(Real, Real) const override { return noh_.gamma(); }
    bool radial() const override { return true; }
    int geometry() const override { return noh_.geometry(); }
    std::optional<ShockFront> shock(Real t) const override {
        return ShockFront{noh_.shockRadius(t), noh_.densityAheadOfShock(t), t > 0 ? noh_.postShockDensity() : noh_.rho0()};
    }
    std::string describe() const override {
        return str() << "noh " << geometryName(noh_.geometry()) << " gamma " << num(noh_.gamma()) << " rho0 "
                     << num(noh_.rho0()) << " u0 " << num(noh_.u0());
    }

private:
    NohExact noh_;
};

}  // namespace

int readExactGeometry(const Dictionary& dict) {
    const std::string g = dict.getWord("geometry", {"planar", "cylindrical", "spherical"});
    return g == "planar" ? 1 : g == "cylindrical" ? 2 : 3;
}

std::unique_ptr<ExactSolution> ExactSolution::New(const Dictionary& dict) {
    const std::string word = dict.get<std::string>("solution");
    return Registry::create(word, dict.where("solution"), dict);
}

ERA_REGISTER(ExactSolution::Registry, RiemannSolution, "riemann")
ERA_REGISTER(ExactSolution::Registry, SedovSolution, "sedov")
ERA_REGISTER(ExactSolution::Registry, NohSolution, "noh")

}  // namespace era
