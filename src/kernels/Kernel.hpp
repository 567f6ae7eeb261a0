// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   The kernel the pair loops use: W(r, h) = sigma_D / h^D f(r/h) tabulated once from an analytic
///   `KernelFunction` (Spheral's TableKernel idea): inline, non-virtual, copyable (copies share
///   one immutable table) and thread-safe (all members const after construction).
///
///   Table: [0, kappa] is cut into N equal intervals with a node on every knot of the shape
///   (N = the smallest count >= tableSize for which that holds). On each interval, sigma_D f is
///   the quintic Hermite interpolant of f, f' and f'' at the two ends, stored as 6 coefficients
///   in the local coordinate t in [0, 1]; W comes from the polynomial and dW/dr from its
///   derivative, so the table is itself C2 and dWdr is exactly the derivative of W. One extra
///   all-zero interval past the support makes the lookup branch-free (W = dWdr = 0 for
///   q >= kappa). The interpolation error is dq^6/46080 max|f^(6)| per interval, zero (to
///   rounding) for the cubic and quintic splines and Wendland C2, whose pieces are polynomials
///   of degree <= 5; for Wendland C4 (degree 8) the default table of 256 intervals gives
///   |W - W_exact| / max W = 8e-15 and |dW - dW_exact| / max |dW| = 3e-12, the other kernels
///   5e-15 and 6e-13 (rounding), measured in tests/unit/kernels/TableAccuracyTest.cpp. 256
///   intervals x 48 bytes = 12 kB: the table stays in L1 cache.
///
///   Preconditions (asserted only in debug builds): r >= 0, h > 0. r is |x_i - x_j|. An r past
///   the support, or a NaN q, reads the zero interval: the lookup never leaves the table.
///   gradW(xij, r, h) = dW/dr xij / r is the gradient with respect to x_i of W(|x_i - x_j|, h)
///   when xij = x_i - x_j; it is zero at r = 0.
///
/// Usage
///   const Kernel<2> kernel(*KernelFunction::New("cubicSpline"));
///   Real w, dw;
///   kernel.evaluate(r, h, w, dw);
///   const auto gradW = kernel.gradW(xij, r, h);
///
/// References
///   J.M. Owen et al., Spheral, src/Kernel/TableKernel.hh; quintic Hermite interpolation:
///   R.L. Burden, J.D. Faires, Numerical Analysis (Hermite / osculating polynomials).

#include "kernels/KernelFunction.hpp"

#include <cassert>
#include <memory>
#include <string>
#include <vector>

namespace era {

template <int D>
class Kernel {
public:
    using Vector = typename Dim<D>::Vector;
    static constexpr int defaultTableSize = 256;

    explicit Kernel(const KernelFunction& f, int tableSize = defaultTableSize);

    Real support() const { return support_; }
    const std::string& name() const { return name_; }
    /// Number of table intervals over [0, support()].
    int intervals() const { return n_; }

    Real W(Real r, Real h) const {
        const Real hInv = 1 / h;
        Real t;
        const Real* c = interval(r * hInv, t);
        return power<D>(hInv) * value(c, t);
    }

    /// dW/dr (<= 0, to the table accuracy).
    Real dWdr(Real r, Real h) const {
        const Real hInv = 1 / h;
        Real t;
        const Real* c = interval(r * hInv, t);
        return power<D + 1>(hInv) * invDq_ * derivative(c, t);
    }

    /// The pair's mean (dW/dr(r, h_i) + dW/dr(r, h_j)) / 2, one table lookup when h_i == h_j.
    Real meanDWdr(Real r, Real hi, Real hj) const {
        return hi == hj ? dWdr(r, hi) : 0.5 * (dWdr(r, hi) + dWdr(r, hj));
    }
    /// The pair's mean (W(r, h_i) + W(r, h_j)) / 2, one table lookup when h_i == h_j.
    Real meanW(Real r, Real hi, Real hj) const { return hi == hj ? W(r, hi) : 0.5 * (W(r, hi) + W(r, hj)); }
    /// W and dW/dr at once.
    void evaluate(Real r, Real h, Real& W, Real& dWdr) const { evaluateInverse(r, 1 / h, W, dWdr); }
    /// The pair means (W(r, h_i) + W(r, h_j))/2 and (dW/dr(r, h_i) + dW/dr(r, h_j))/2 at once,
    /// from hInvI = 1/h_i (divided once per particle i): one table lookup when h_i == h_j.
    void evaluateMean(Real r, Real hInvI, Real hi, Real hj, Real& W, Real& dWdr) const {
        evaluateInverse(r, hInvI, W, dWdr);
        if (hj == hi) return;
        Real Wj, dWdrj;
        evaluate(r, hj, Wj, dWdrj);
        W = 0.5 * (W + Wj);
        dWdr = 0.5 * (dWdr + dWdrj);
    }
    /// W and dW/dr at once from hInv = 1/h (a pair loop divides once per particle, not per pair).
    void evaluateInverse(Real r, Real hInv, Real& W, Real& dWdr) const {
        Real t;
        const Real* c = interval(r * hInv, t);
        const Real hInvD = power<D>(hInv);
        W = hInvD * value(c, t);
        dWdr = hInvD * hInv * invDq_ * derivative(c, t);
    }

    /// dW/dr xij / r: the gradient with respect to x_i for xij = x_i - x_j, r = |xij|; zero at r = 0.
    Vector gradW(const Vector& xij, Real r, Real h) const {
        if (!(r > 0)) return Vector::Zero();
        return (dWdr(r, h) / r) * xij;
    }

    /// W and gradW at once (what a pair geometry needs).
    void evaluate(const Vector& xij, Real r, Real h, Real& W, Vector& gradW) const {
        Real dw;
        evaluate(r, h, W, dw);
        gradW = r > 0 ? Vector((dw / r) * xij) : Vector(Vector::Zero());
    }

    /// Kernel-weighted self contribution W(0, h).
    Real W0(Real h) const { return w0_ * power<D>(1 / h); }

private:
    template <int P>
    static Real power(Real x) {
        if constexpr (P == 1) return x;
        else if constexpr (P == 2) return x * x;
        else if constexpr (P == 3) return x * x * x;
        else return (x * x) * (x * x);
    }

    /// The coefficients of the interval holding q and the local coordinate t in it.
    const Real* interval(Real q, Real& t) const {
        assert(!(q < 0) && "Kernel: r and h must be >= 0");
        Real x = q * invDq_;
        if (!(x < n_)) x = n_;  // past the support (or NaN): the zero interval
        const int i = static_cast<int>(x);
        t = x - i;
        return coefficients_ + 6 * i;
    }

    /// The interval's quintic and its derivative in t, by Estrin's scheme: the pair loops wait
    /// on this chain's latency, three dependent multiply-adds after t^2 against Horner's five.
    static Real value(const Real* c, Real t) {
        const Real t2 = t * t;
        return (c[0] + t * c[1]) + t2 * ((c[2] + t * c[3]) + t2 * (c[4] + t * c[5]));
    }
    static Real derivative(const Real* c, Real t) {
        const Real t2 = t * t;
        return (c[1] + t * (2 * c[2])) + t2 * ((3 * c[3] + t * (4 * c[4])) + t2 * (5 * c[5]));
    }

    std::shared_ptr<const std::vector<Real>> table_;  ///< 6 (N + 1) coefficients, shared by copies
    const Real* coefficients_ = nullptr;
    Real support_ = 0;
    Real invDq_ = 0;
    Real w0_ = 0;  ///< sigma_D f(0)
    int n_ = 0;
    std::string name_;
};

extern template class Kernel<1>;
extern template class Kernel<2>;
extern template class Kernel<3>;

}  // namespace era
