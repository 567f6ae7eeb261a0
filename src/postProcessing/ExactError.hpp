// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   `exactError`: error norms of particle fields against an exact solution at the sample time,
///   for verification problems (Sod and other shock tubes, Sedov, Noh). The exact solution is
///   chosen by `solution` (riemann | sedov | noh, see ExactSolution.hpp) and evaluated at
///   t - tStart at each particle's coordinate:
///
///     riemann          x[axis]                                  velocity: v[axis]
///     sedov, noh       r = distance from `centre`:              velocity: v . (radial unit vector)
///       planar           |x[axis] - centre[axis]|
///       cylindrical      D = 2: |x - centre|; D = 3: distance from the line through centre along
///                        `axis` (default 2); axisymmetric (r-z, x0 = r, x1 = z): |x0 - centre0|
///       spherical        D = 3: |x - centre|; axisymmetric: sqrt((x0-c0)^2 + (x1-c1)^2)
///
///   `fields` are any of rho, v, p, e (default (rho v p)). If the store has no field "p", the
///   particle pressure is (gamma-1) rho e with the exact solution's gamma at the particle.
///   Over the particles whose coordinate lies in `range` (a b) (inclusive; default: all), with
///   weights w_i = m_i/rho_i (particle volume):
///
///       L1   = sum_i w_i |f_i - f(x_i)| / sum_i w_i
///       L2   = sqrt( sum_i w_i (f_i - f(x_i))^2 / sum_i w_i )
///       Linf = max_i |f_i - f(x_i)|
///
///   For equally spaced particles of a 1D tube the weights are all dx, so L1 is the usual mean
///   (1/N) sum |f_i - f(x_i)|, the midpoint-rule value of (1/L) Int |f - f_exact| dx; in 2D/3D
///   it is the volume integral of |f - f_exact| over the selected region divided by its volume.
///   The weights use the particle density, so a density error moves the weights slightly: the
///   norm is that of the particle approximation, not of a fixed mesh. In an axisymmetric case the
///   weights are whatever m/rho is there (a ring volume if the particle mass includes 2 pi r).
///   Sedov's exact e is infinite at r = 0 (rho -> 0): leave the centre out with `range` when
///   comparing e.
///
///   For sedov and noh the row also holds the shock: the exact radius, the radius of the
///   outermost particle of largest density, the radius where the density first exceeds (rho_a + rho_b)/2 when
///   scanning the particles from the outside inward (linear interpolation between that particle
///   and the previous one), and the largest density. rho_b is the exact post-shock density and
///   rho_a the exact density just ahead of the shock: rho0 for Sedov, the compressed inflow
///   rho0 ((gamma+1)/(gamma-1))^(j-1) for Noh (rho0 in planar geometry).
///
///   Output: postProcessing/<name>/<startTime>/exactError.dat, tab-separated, one row per sample:
///
///       # exactError sod: riemann left (rho u p) = (1 0 1) gamma 1.4, right ... x0 0.5; ...
///       # weights m/rho; coordinate x[0] in [0.1, 0.9]; L1 = sum(w|f-fe|)/sum(w), ...
///       # Time	L1(rho)	L2(rho)	Linf(rho)	L1(v)	...	count
///       0.2	0.0031	0.011	0.09	...	800
///
///   (sedov/noh add `rShockExact rShockMaxRho rShockHalfJump maxRho` before `count`). Rows with
///   no particle in range hold nan.
///
///   The exact solutions are evaluated per particle in parallel and the sums taken in particle
///   order, so the result does not depend on the number of OpenMP threads.
///
/// Usage
///   sod   { type exactError; solution riemann; left { rho 1; u 0; p 1; } right { rho 0.125; u 0; p 0.1; }
///           gamma 1.4; x0 0.5; axis 0; range (0.1 0.9); fields (rho v p e); }
///   blast { type exactError; solution sedov; geometry cylindrical; gamma 1.4; energy 1; rho0 1;
///           centre (0 0 0); tStart 0; fields (rho); }
///   noh   { type exactError; solution noh; geometry spherical; gamma 1.6666667; rho0 1; u0 1;
///           axisymmetric yes; }
///
///   Entries: solution; the solution's own (ExactSolution.hpp); fields; range (a b); axis
///   (0..D-1); centre (vector, default (0 0 0)); axisymmetric (switch, D = 2 only, default no);
///   tStart (time of the diaphragm burst / blast, default 0); plus the common writeControl
///   entries (FunctionObject.hpp).

#include "postProcessing/ExactSolution.hpp"
#include "postProcessing/FunctionObject.hpp"

#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace era {

template <int D>
class ExactError : public FunctionObject<D> {
public:
    using Vector = typename Dim<D>::Vector;

    ExactError(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    enum class Field { rho, v, p, e };

    struct Norms {
        Real L1 = 0, L2 = 0, Linf = 0;
    };
    struct ShockMeasure {
        Real exact = 0;         ///< exact shock radius
        Real atMaxDensity = 0;  ///< radius of the particle of largest density
        Real halfJump = 0;      ///< radius where rho first exceeds (rho_a + rho_b)/2, scanning inward
        Real maxDensity = 0;    ///< largest particle density
    };
    struct Result {
        std::vector<Norms> norms;  ///< one per field, in the order of fields()
        Index count = 0;           ///< particles in range
        std::optional<ShockMeasure> shock;  ///< sedov, noh
    };

    /// Norms (and shock measures) of the store at time t (the exact solution at t - tStart).
    /// prepare() must have accepted the store (step() does it; tests may call check()).
    Result evaluate(const ParticleStore<D>& store, double time) const;
    /// The settings check of prepare(), callable directly.
    void check(const ParticleStore<D>& store) { prepare(store); }

    const ExactSolution& solution() const { return *solution_; }
    const std::vector<std::string>& fieldNames() const { return fieldNames_; }
    /// The coordinate of a position: x[axis] (riemann) or the radius (sedov, noh).
    Real coordinate(const Vector& x) const;
    /// The compared velocity component: v[axis] (riemann) or radial.
    Real velocityComponent(const Vector& x, const Vector& v) const;

protected:
    void prepare(const ParticleStore<D>& store) override;
    void execute(const ParticleStore<D>& store, double time) override;

private:
    std::unique_ptr<ExactSolution> solution_;
    std::vector<std::string> fieldNames_;
    std::vector<Field> fields_;
    SourceLocation fieldsWhere_;
    int axis_ = 0;
    Vector centre_ = Vector::Zero();
    bool axisymmetric_ = false;
    Real tStart_ = 0;
    Real rangeLo_, rangeHi_;
    bool hasRange_ = false;
    bool storeHasP_ = false;
    std::unique_ptr<std::ofstream> file_;

    /// Offset from the centre (or axis) whose length is the radius and whose direction is radial.
    Vector radialOffset(const Vector& x) const;
    std::string header() const;
};

}  // namespace era
