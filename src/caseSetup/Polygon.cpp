// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/Polygon.hpp"

#include "caseSetup/GeometryInput.hpp"

#include <algorithm>
#include <cmath>

namespace era {

Polygon::Polygon(const Dictionary& dict, int dim) {
    if (dim == 1) unavailableInDimension(dict, "polygon", dim, "2D, or 3D with extrude (zmin zmax)");
    std::vector<Vector3> points = readVectorListWithUnit(dict, "points", Dimensions::length());
    if (points.size() >= 2 && points.front().head<2>() == points.back().head<2>()) points.pop_back();
    if (points.size() < 3)
        throw Error(str() << "A polygon needs at least 3 distinct points, found " << points.size(),
                    dict.where("points"));

    for (std::size_t i = 0; i < points.size(); ++i) {
        const Vector3& a = points[i];
        const Vector3& b = points[(i + 1) % points.size()];
        edges_.push_back({a[0], a[1], b[0], b[1]});
        bounds_.add(Vector3(a[0], a[1], 0));
    }
    const Real extent = (bounds_.max - bounds_.min).head<2>().norm();
    if (!(std::abs(signedArea()) > 1e-12 * extent * extent))
        throw Error(str() << "The polygon has zero area (collinear or repeated points)", dict.where("points"));

    if (dim == 3) {
        if (!dict.found("extrude"))
            throw Error("A polygon in a 3D case needs 'extrude (zmin zmax);' to make a prism", dict.where());
        const std::vector<Real> z = readScalarListWithUnit(dict, "extrude", Dimensions::length());
        if (z.size() != 2 || !(z[0] < z[1]))
            throw Error(str() << "'extrude' must be (zmin zmax) with zmin < zmax", dict.where("extrude"));
        prism_ = true;
        zmin_ = z[0];
        zmax_ = z[1];
        bounds_.min[2] = zmin_;
        bounds_.max[2] = zmax_;
    } else if (dict.found("extrude")) {
        warning("'extrude' is ignored in a 2D case", dict.where("extrude"));
    }

    // Bin the edges by y (about one bin per edge).
    const int nBins = static_cast<int>(std::clamp<std::size_t>(edges_.size(), 1, 4096));
    y0_ = bounds_.min[1];
    binHeight_ = (bounds_.max[1] - bounds_.min[1]) / nBins;
    bins_.resize(nBins);
    for (int e = 0; e < static_cast<int>(edges_.size()); ++e) {
        const Edge& E = edges_[e];
        if (E.y0 == E.y1) continue;  // horizontal edges never cross a +x ray
        const int lo = std::clamp(static_cast<int>((std::min(E.y0, E.y1) - y0_) / binHeight_), 0, nBins - 1);
        const int hi = std::clamp(static_cast<int>((std::max(E.y0, E.y1) - y0_) / binHeight_), 0, nBins - 1);
        for (int b = lo; b <= hi; ++b) bins_[b].push_back(e);
    }
}

Real Polygon::signedArea() const {
    Real a = 0;
    for (const Edge& e : edges_) a += e.x0 * e.y1 - e.x1 * e.y0;
    return a / 2;
}

bool Polygon::inside(const Vector3& p) const {
    if (prism_ && (p[2] < zmin_ || p[2] > zmax_)) return false;
    const Real x = p[0], y = p[1];
    if (x < bounds_.min[0] || x > bounds_.max[0] || y < bounds_.min[1] || y > bounds_.max[1]) return false;
    const int nBins = static_cast<int>(bins_.size());
    const int b = std::clamp(static_cast<int>((y - y0_) / binHeight_), 0, nBins - 1);
    bool in = false;
    for (const int k : bins_[b]) {
        const Edge& e = edges_[k];
        // Half-open rule in y: each crossing of the ray's height is counted exactly once.
        if ((e.y0 > y) != (e.y1 > y)) {
            const Real xc = e.x0 + (y - e.y0) * (e.x1 - e.x0) / (e.y1 - e.y0);
            if (x < xc) in = !in;
        }
    }
    return in;
}

}  // namespace era

ERA_REGISTER(era::Geometry::Registry, era::Polygon, "polygon")
