// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Lighting times of explosive particles along the shortest path through the explosive, so that
///   a detonation front goes around inert inserts and voids instead of through them: a discrete
///   eikonal solve (|grad t| = 1/D_det) over the particles, the shortest path method of seismic ray
///   tracing (Moser 1991). Dijkstra's algorithm (Dijkstra 1959) runs from the source particles, at
///   their exact straight-line times, over the graph whose edges join particles closer than
///   `stencil` max(s_i, s_j) (s: spacing), an edge costing |x_i - x_j| (1/D_i + 1/D_j)/2. The
///   paths of such a graph alone are polygons of its edge directions, longer than the straight
///   line by up to 1.3 % (square lattice, stencil 4) or 2.2 % (cubic lattice, stencil 4); so each
///   settled particle also updates its neighbours from the segments to its settled neighbours
///   closer than 1.5 spacings, along which the arrival time is interpolated linearly (the
///   two-point update of Tsitsiklis 1995, as in the ordered upwind methods; exact for a plane
///   front in 2D). Measured on open lattices lit from a point: the paths are longer than the
///   straight line by at most 0.09 spacing in 2D (stencil 4; 0.12 % beyond 60 spacings) and 0.22
///   spacing in 3D (stencil 3; 0.5 % beyond 30 spacings); behind a hole (DetonationPathsTest) by
///   0.9 % at most, 0.0 % on average (2D, radius 20 spacings) and 1.7 %, 0.1 % (3D, a ball of
///   radius 20; 3.1 %, 0.6 % at radius 8), mostly the particles' rendering of the hole's surface.
///
///   An edge must not jump a gap in the explosive: at points every sampleStep min(s_i, s_j) along
///   it the explosive indicator
///       phi(p) = sum_k w(|p - x_k| / (c s_k)) / (c^D I_D),   w(q) = (1 - q^2)^3 for q < 1,
///   (c = coverRadius, I_D the integral of w over the unit ball) must reach coverThreshold. phi is
///   ~1 among the particles (0.95 - 1.1 anywhere in a square or cubic lattice, c = 1.5), 0.5 half a
///   spacing beyond a free surface and 0.15 - 0.2 in a gap of one missing row of particles, which is
///   therefore a wall: the distance to the nearest particle could not tell a missing plane of a
///   cubic lattice (1 spacing) from the centre of one of its cells (0.87). Edges are tested lazily:
///   only the best arrival's path, when its particle leaves the heap.
///
///   Line of sight: where the graph's travel time exceeds the straight one by no more than
///   `tolerance` (relative) plus `slack` spacings of travel, g_i - t_d <= (1 + tolerance)
///   (t_s,i - t_d) + slack s_i / D_i, the front came straight: the straight-line time t_s,i is
///   returned, bit for bit, so a charge without inserts is lit exactly as before. Elsewhere the
///   front went around something and g_i is returned: so does a particle whose straight line to
///   its detonator leaves the explosive for any reason (a plane detonator whose nearest point to
///   it lies outside the charge, too). Behind an obstacle, near the edge of its shadow, t_s is
///   returned where the true path is longer by up to the tolerance and slack. A particle that no
///   path through the explosive reaches from a source (a piece with no source of its own) gets
///   `never` (1e30, as ProgrammedBurn's unlit particles).
///
///   Cost (serial; this project's 2-core machine, one core, the other busy): 1e5 particles in 2D
///   0.2 - 0.3 s, 1e6 in 3D 20 - 25 s (stencil 3, the default in 3D: stencil 4 costs 1.7 times
///   as much, for paths longer than straight by 0.13 rather than 0.22 spacing in an open lattice).
///
/// Usage
///   const auto t = DetonationPaths<2>::lightingTimes(x, spacing, slowness, straightTime, pathStart,
///                                                    source, DetonationPaths<2>::Options{});
///
/// References
///   E. W. Dijkstra, Numer. Math. 1 (1959) 269 (shortest paths);
///   T. J. Moser, Geophysics 56 (1991) 59 (shortest path calculation of seismic rays);
///   J. N. Tsitsiklis, IEEE Trans. Automat. Control 40 (1995) 1528 (Dijkstra-like eikonal solver);
///   J. A. Sethian, A. Vladimirsky, SIAM J. Numer. Anal. 41 (2003) 325 (ordered upwind methods).

#include "core/Types.hpp"

#include <vector>

namespace era {

template <int D>
struct DetonationPaths {
    using Vector = typename Dim<D>::Vector;

    struct Options {
        Real stencil = D == 3 ? 3 : 4;  ///< edges join particles closer than stencil max(s_i, s_j)
        Real tolerance = 0.01;          ///< line of sight: relative excess of the graph's travel time
        Real slack = 0.25;              ///< line of sight: absolute excess, in spacings of travel
        Real sampleStep = 0.5;          ///< paths are tested every sampleStep min(s_i, s_j)
        Real coverRadius = 1.5;         ///< reach c of the explosive indicator, in spacings
        Real coverThreshold = 0.5;      ///< a path stays where the indicator phi >= coverThreshold
    };

    static constexpr Real never = 1e30;  ///< the time of a particle no path reaches

    /// Inputs, one entry per explosive particle:
    ///  x: positions; spacing: particle spacing s (e.g. (m/rho)^(1/D)); slowness: 1/D_det of its
    ///  material; straightTime: the straight-line lighting time t_s (min over detonators of
    ///  t_d + distance/D_det; >= never: not lit); pathStart: the time t_d of the detonator that
    ///  gives t_s; source: 1 where t_s is exact by construction (within the stencil of its
    ///  detonator). Returns the lighting time of each particle along paths inside the explosive.
    static std::vector<Real> lightingTimes(const std::vector<Vector>& x, const std::vector<Real>& spacing,
                                           const std::vector<Real>& slowness, const std::vector<Real>& straightTime,
                                           const std::vector<Real>& pathStart, const std::vector<char>& source,
                                           const Options& options);
};

extern template struct DetonationPaths<1>;
extern template struct DetonationPaths<2>;
extern template struct DetonationPaths<3>;

}  // namespace era
