// SPDX-License-Identifier: GPL-3.0-or-later
#include "Kernel.hpp"

#include <cmath>

namespace era {

namespace {

/// The smallest interval count >= requested that puts a node on every knot.
int alignedIntervals(const KernelFunction& f, int requested) {
    const Real kappa = f.support();
    const auto knots = f.knots();
    for (int n = requested; n <= 4 * requested; ++n) {
        bool aligned = true;
        for (Real k : knots) {
            const Real x = k / kappa * n;
            if (std::abs(x - std::round(x)) > 1e-9) aligned = false;
        }
        if (aligned) return n;
    }
    throw Error(str() << "Kernel '" << f.name() << "': no table of " << requested << " to " << 4 * requested
                      << " intervals has a node on every knot");
}

}  // namespace

template <int D>
Kernel<D>::Kernel(const KernelFunction& f, int tableSize) : support_(f.support()), name_(f.name()) {
    if (tableSize < 1)
        throw Error(str() << "Kernel '" << name_ << "': table size must be >= 1, got " << tableSize);
    if (!(support_ > 0)) throw Error(str() << "Kernel '" << name_ << "': support must be > 0");
    const Real sigma = f.normalisation(D);
    n_ = alignedIntervals(f, tableSize);
    const Real dq = support_ / n_;
    invDq_ = n_ / support_;
    w0_ = sigma * f.shape(0, D);

    // Node positions, snapped onto the knots so that every interval lies in one piece.
    std::vector<Real> nodes(n_ + 1);
    for (int i = 0; i <= n_; ++i) nodes[i] = support_ * i / n_;
    for (Real k : f.knots()) {
        const int i = static_cast<int>(std::lround(k / dq));
        nodes[i] = k;
    }
    nodes[n_] = support_;

    auto table = std::make_shared<std::vector<Real>>(6 * (n_ + 1), 0.0);
    for (int i = 0; i < n_; ++i) {
        // f, f', f'' are continuous (C2 shapes), so the node values serve both neighbours.
        const Real a = nodes[i], b = nodes[i + 1], h = b - a;
        const Real p0 = sigma * f.shape(a, D), p1 = sigma * f.shape(b, D);
        const Real d0 = sigma * f.shapeDerivative(a, D) * h, d1 = sigma * f.shapeDerivative(b, D) * h;
        const Real s0 = sigma * f.shapeSecondDerivative(a, D) * h * h;
        const Real s1 = sigma * f.shapeSecondDerivative(b, D) * h * h;
        const Real A = p1 - p0 - d0 - 0.5 * s0, B = d1 - d0 - s0, C = s1 - s0;
        Real* c = table->data() + 6 * i;
        c[0] = p0;
        c[1] = d0;
        c[2] = 0.5 * s0;
        c[3] = 10 * A - 4 * B + 0.5 * C;
        c[4] = -15 * A + 7 * B - C;
        c[5] = 6 * A - 3 * B + 0.5 * C;
    }
    coefficients_ = table->data();
    table_ = std::move(table);
}

template class Kernel<1>;
template class Kernel<2>;
template class Kernel<3>;

}  // namespace era
