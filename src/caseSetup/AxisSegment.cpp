// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/AxisSegment.hpp"

#include "caseSetup/GeometryInput.hpp"

#include <algorithm>
#include <cmath>

namespace era {

AxisSegment::AxisSegment(const Vector3& p1, const Vector3& p2, int dim)
    : p1_(truncateToDim(p1, dim)), p2_(truncateToDim(p2, dim)), a_(p2_ - p1_), dim_(dim) {
    const Real length2 = a_.squaredNorm();
    invLength2_ = length2 > 0 ? 1 / length2 : 0;
}

AxisSegment::AxisSegment(const Dictionary& dict, int dim)
    : AxisSegment(readPoint(dict, "point1", dim), readPoint(dict, "point2", dim), dim) {
    if (!(invLength2_ > 0) || !std::isfinite(invLength2_))
        throw Error(str() << "'point1' " << vectorString(p1_, dim_) << " and 'point2' " << vectorString(p2_, dim_)
                          << " coincide in the first " << dim_ << " components: the axis has zero length",
                    dict.where("point2"));
}

BoundingBox AxisSegment::bounds(Real radius) const {
    const Vector3 ahat = a_ * std::sqrt(invLength2_);
    Vector3 reach = Vector3::Zero();
    for (int k = 0; k < dim_; ++k) reach[k] = radius * std::sqrt(std::max<Real>(0, 1 - ahat[k] * ahat[k]));
    BoundingBox b;
    b.add(p1_ - reach);
    b.add(p1_ + reach);
    b.add(p2_ - reach);
    b.add(p2_ + reach);
    return b;
}

}  // namespace era
