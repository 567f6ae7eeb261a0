// SPDX-License-Identifier: GPL-3.0-or-later
#include "postProcessing/ExactNumerics.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace era {

Real exactBrentRoot(const std::function<Real(Real)>& f, Real a, Real b, Real xtol, int maxIterations) {
    constexpr Real eps = std::numeric_limits<Real>::epsilon();
    Real fa = f(a), fb = f(b);
    if (fa == 0) return a;
    if (fb == 0) return b;
    if (!(std::isfinite(fa) && std::isfinite(fb)) || (fa > 0) == (fb > 0))
        throw Error(str() << "exactBrentRoot: the interval [" << a << ", " << b
                          << "] does not bracket a root (f = " << fa << ", " << fb << ")");
    Real c = a, fc = fa, d = b - a, e = d;
    for (int it = 0; it < maxIterations; ++it) {
        if ((fb > 0) == (fc > 0)) {  // keep the root between b and c
            c = a;
            fc = fa;
            d = e = b - a;
        }
        if (std::abs(fc) < std::abs(fb)) {  // b is the best estimate
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        const Real tol = 2 * eps * std::abs(b) + 0.5 * xtol;
        const Real m = 0.5 * (c - b);
        if (std::abs(m) <= tol || fb == 0) return b;
        if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
            // Inverse quadratic interpolation (secant when only two points are distinct).
            Real p, q;
            const Real s = fb / fa;
            if (a == c) {
                p = 2 * m * s;
                q = 1 - s;
            } else {
                const Real qq = fa / fc, r = fb / fc;
                p = s * (2 * m * qq * (qq - r) - (b - a) * (r - 1));
                q = (qq - 1) * (r - 1) * (s - 1);
            }
            if (p > 0) q = -q;
            p = std::abs(p);
            if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
        fb = f(b);
    }
    throw Error(str() << "exactBrentRoot: no convergence in " << maxIterations << " iterations (x = " << b << ")");
}

namespace {

// QUADPACK qk15: Kronrod abscissae (the odd ones are the 7-point Gauss nodes) and weights.
constexpr Real xgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                         0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                         0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                         0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr Real wgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                         0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                         0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                         0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr Real wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                        0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Piece {
    Real a, b, value, error;
    bool operator<(const Piece& o) const { return error < o.error; }  // max-heap on error
};

Piece kronrod(const std::function<Real(Real)>& f, Real a, Real b) {
    const Real centre = 0.5 * (a + b), half = 0.5 * (b - a);
    const Real fc = f(centre);
    Real k = fc * wgk[7], g = fc * wg[3];
    for (int j = 0; j < 7; ++j) {
        const Real dx = half * xgk[j];
        const Real s = f(centre - dx) + f(centre + dx);
        k += wgk[j] * s;
        if (j % 2 == 1) g += wg[j / 2] * s;
    }
    return {a, b, k * half, std::abs((k - g) * half)};
}

}  // namespace

Real exactIntegrate(const std::function<Real(Real)>& f, Real a, Real b, Real relTol, Real absTol, int maxIntervals) {
    if (a == b) return 0;
    std::priority_queue<Piece> pieces;
    Piece first = kronrod(f, a, b);
    Real value = first.value, error = first.error;
    pieces.push(first);
    while (error > std::max(absTol, relTol * std::abs(value))) {
        if (!std::isfinite(value) || !std::isfinite(error))
            throw Error(str() << "exactIntegrate: the integrand is not finite on [" << a << ", " << b << "]");
        if (static_cast<int>(pieces.size()) >= maxIntervals)
            throw Error(str() << "exactIntegrate: no convergence on [" << a << ", " << b << "] with " << maxIntervals
                              << " intervals (estimate " << value << ", error " << error << ")");
        const Piece worst = pieces.top();
        pieces.pop();
        const Real mid = 0.5 * (worst.a + worst.b);
        const Piece left = kronrod(f, worst.a, mid), right = kronrod(f, mid, worst.b);
        value += left.value + right.value - worst.value;
        error += left.error + right.error - worst.error;
        pieces.push(left);
        pieces.push(right);
    }
    if (!std::isfinite(value) || !std::isfinite(error))
        throw Error(str() << "exactIntegrate: the integrand is not finite on [" << a << ", " << b << "]");
    // Re-add the pieces from scratch: the running sum collects rounding over many updates.
    Real sum = 0;
    std::vector<Real> values;
    while (!pieces.empty()) {
        values.push_back(pieces.top().value);
        pieces.pop();
    }
    std::sort(values.begin(), values.end(), [](Real x, Real y) { return std::abs(x) < std::abs(y); });
    for (Real v : values) sum += v;
    return sum;
}

}  // namespace era
