// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/Geometry.hpp"

#include "caseSetup/TransformedGeometry.hpp"

namespace era {

std::unique_ptr<Geometry> Geometry::New(const Dictionary& dict, int dim) {
    if (dim < 1 || dim > 3) throw Error(str() << "Geometry dimension must be 1, 2 or 3, not " << dim, dict.where());
    const std::string type = dict.get<std::string>("type");
    std::unique_ptr<Geometry> shape = Registry::create(type, dict.where("type"), dict, dim);
    if (dict.found("transform"))
        shape = std::make_unique<TransformedGeometry>(std::move(shape),
                                                      RigidTransform::read(dict.subDict("transform"), dim));
    return shape;
}

}  // namespace era
