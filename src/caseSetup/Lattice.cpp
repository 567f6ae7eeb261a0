// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/Lattice.hpp"

#include "core/Error.hpp"

#include <cmath>

namespace era {

Lattice::Lattice(Type type, int dim, Real dx, const BoundingBox& box, double maxPoints)
    : min_(box.min), dx_(dx), dy_(dx), dim_(dim), hex_(type == Type::hexagonal) {
    if (hex_ && dim != 2) throw Error("The hexagonal lattice is available in 2D only");
    if (hex_) dy_ = dx * std::sqrt(3.0) / 2;
    cellVolume_ = dim == 1 ? dx : dim == 2 ? dx * dy_ : dx * dx * dx;
    // Enough points to reach the far face; points beyond it are rejected by the shape.
    auto count = [](Real length, Real spacing) -> double { return std::floor(std::max<Real>(length, 0) / spacing) + 1; };
    const double nx = count(box.max[0] - box.min[0], dx_);
    const double ny = dim > 1 ? count(box.max[1] - box.min[1], dy_) : 1;
    const double nz = dim > 2 ? count(box.max[2] - box.min[2], dx_) : 1;
    if (!(nx * ny * nz <= maxPoints))
        throw Error(str() << "The lattice would have " << nx * ny * nz << " candidate points (more than " << maxPoints
                          << "): check dx (" << dx << " m) and the units of the geometry");
    nx_ = Index(nx);
    ny_ = Index(ny);
    nz_ = Index(nz);
}

Lattice::Type Lattice::parseType(const std::string& word) {
    return word == "hexagonal" ? Type::hexagonal : Type::cartesian;
}

std::string Lattice::typeName(Type type) { return type == Type::hexagonal ? "hexagonal" : "cartesian"; }

}  // namespace era
