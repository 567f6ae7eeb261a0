// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   An analytic SPH kernel shape f(q), q = r/h, chosen by keyword (`kernel` registry):
///
///       W(r, h) = sigma_D / h^D * f(q),   zero for q >= support() (kappa),
///
///   with sigma_D fixed by the normalisation  S_D sigma_D int_0^kappa q^(D-1) f(q) dq = 1
///   (S_1 = 2, S_2 = 2 pi, S_3 = 4 pi). Every shape computes sigma_D from this integral
///   (`normalisationsFromShape`, Gauss-Legendre on each polynomial piece, exact for the
///   polynomial kernels here); the unit tests compare the result with the published constants.
///
///   The shape may depend on the dimension (the Wendland functions do: the 1D form differs from
///   the 2D/3D one), so besides the dimension-free `shape(q)` / `shapeDerivative(q)` (for a
///   dimension-dependent shape these give the 2D/3D form) each shape offers
///   `shape(q, dim)`, `shapeDerivative(q, dim)` and `shapeSecondDerivative(q, dim)`;
///   the tabulated `Kernel<D>` uses only the dimension-aware ones. `knots()` lists the interior
///   break points of a piecewise shape (the support is not included); the table places a node on
///   each of them. All shapes here are C2 across their knots and at the support, which is what
///   the quintic Hermite table of `Kernel<D>` relies on.
///
///   Shapes are defined for q >= 0; f(q) = f'(q) = f''(q) = 0 for q >= support().
///
///   The pair loops never call this class: they use the tabulated, non-virtual `Kernel<D>`
///   (kernels/Kernel.hpp) built once from it, after Spheral's TableKernel.
///
/// Usage
///   auto shape = KernelFunction::New("wendlandC2");         // keywords: cubicSpline,
///   Kernel<3> kernel(*shape);                                // quinticSpline, wendlandC2,
///   Real w = kernel.W(r, h);                                 // wendlandC4
///
/// References
///   J.J. Monaghan, J.C. Lattanzio, A&A 149 (1985) 135 (cubic spline).
///   J.P. Morris, PhD thesis, Monash University (1996); Morris, Fox, Zhu, JCP 136 (1997) 214
///     (quintic spline).
///   H. Wendland, Adv. Comput. Math. 4 (1995) 389; W. Dehnen, H. Aly, MNRAS 425 (2012) 1068,
///     Table 1 (Wendland C2, C4 and their normalisations).
///   Spheral, src/Kernel/TableKernel.hh (tabulated kernel built from an analytic one).

#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "core/Types.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace era {

class KernelFunction {
public:
    using Registry = era::Registry<KernelFunction>;  // no constructor arguments
    static const char* familyName() { return "kernel"; }

    virtual ~KernelFunction() = default;

    /// The shape registered as `name`; an Error at `where` listing the valid names otherwise.
    static std::unique_ptr<KernelFunction> New(const std::string& name, const SourceLocation& where = {});

    virtual std::string name() const = 0;
    /// kappa: f(q) = 0 for q >= kappa.
    virtual Real support() const = 0;
    /// f(q), for a dimension-dependent shape the 2D/3D form.
    virtual Real shape(Real q) const = 0;
    /// df/dq, for a dimension-dependent shape the 2D/3D form.
    virtual Real shapeDerivative(Real q) const = 0;
    /// sigma_D for dim = 1, 2, 3; an Error for a dimension the shape does not support.
    virtual Real normalisation(int dim) const = 0;

    /// f(q) in dimension `dim` (the same as shape(q) unless the shape depends on the dimension).
    virtual Real shape(Real q, int /*dim*/) const { return shape(q); }
    /// df/dq in dimension `dim`.
    virtual Real shapeDerivative(Real q, int /*dim*/) const { return shapeDerivative(q); }
    /// d2f/dq2 in dimension `dim` (used to build the quintic Hermite table of Kernel<D>).
    virtual Real shapeSecondDerivative(Real q, int dim) const = 0;
    /// Interior break points of a piecewise shape, ascending, in (0, support()).
    virtual std::vector<Real> knots() const { return {}; }

protected:
    /// sigma_1, sigma_2, sigma_3 from the normalisation integral of shape(q, D), by Gauss-Legendre
    /// quadrature on every piece between knots (exact for polynomial pieces up to degree 19).
    /// Call from the constructor of the final shape class.
    std::array<Real, 3> normalisationsFromShape() const;
    /// An Error unless 1 <= dim <= 3.
    void checkDimension(int dim) const;
};

}  // namespace era
