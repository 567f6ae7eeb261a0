// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Candidate particle positions over a bounding box, row by row (a row runs along x; rows are
///   indexed over y, then z), anchored at the box minimum:
///     cartesian (1D, 2D, 3D): x = min + (i + 1/2) dx in each of the first D directions; cell
///       volume dx^D.
///     hexagonal (2D): rows at y = min_y + (j + 1/2) dy with dy = dx sqrt(3)/2, points at
///       x = min_x + (i + 1/4) dx on even rows and (i + 3/4) dx on odd rows, so neighbouring rows
///       are offset by dx/2, every nearest neighbour is at distance dx, the cell area is
///       dx^2 sqrt(3)/2, and no point lies on the faces of a box whose sides are whole multiples
///       of dx (x) and dy (y); the pattern is symmetric about the centre of such a box.
///   The last point of each direction may lie beyond the box; the caller keeps the points inside
///   its shape.

#include "caseSetup/Geometry.hpp"

#include <string>
#include <vector>

namespace era {

class Lattice {
public:
    enum class Type { cartesian, hexagonal };

    /// Error (without location; the caller adds it) when the lattice would exceed `maxPoints`.
    Lattice(Type type, int dim, Real dx, const BoundingBox& box, double maxPoints = 2e9);

    Index rows() const { return ny_ * nz_; }
    Index pointsPerRow() const { return nx_; }
    double candidates() const { return double(nx_) * double(ny_) * double(nz_); }
    Real cellVolume() const { return cellVolume_; }  ///< dx, dx^2 (or dx^2 sqrt(3)/2), dx^3

    /// Position of point i of row r.
    Vector3 point(Index row, Index i) const {
        const Index j = row % ny_, k = row / ny_;
        Vector3 x = Vector3::Zero();
        x[0] = min_[0] + (Real(i) + (hex_ ? ((j & 1) ? 0.75 : 0.25) : 0.5)) * dx_;
        if (dim_ > 1) x[1] = min_[1] + (Real(j) + 0.5) * dy_;
        if (dim_ > 2) x[2] = min_[2] + (Real(k) + 0.5) * dx_;
        return x;
    }

    static Type parseType(const std::string& word);
    static std::string typeName(Type type);

private:
    Vector3 min_;
    Real dx_, dy_;
    int dim_;
    bool hex_;
    Index nx_ = 1, ny_ = 1, nz_ = 1;
    Real cellVolume_;
};

}  // namespace era
