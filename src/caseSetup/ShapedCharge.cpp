// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/ShapedCharge.hpp"

#include "caseSetup/GeometryInput.hpp"
#include "caseSetup/TransformedGeometry.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace era {

namespace {

constexpr Real degree = std::numbers::pi / 180;

}  // namespace

ShapedCharge::ShapedCharge(const std::string& name, const Dictionary& dict, const GeneratorContext& context)
    : name_(name), dict_(dict), context_(context) {
    radius_ = readPositiveLength(dict, "diameter") / 2;
    length_ = readPositiveLength(dict, "length");
    const Real coneAngle = readInRange(dict, "coneAngle", 0, 180, false, " degrees");
    halfAngle_ = coneAngle / 2 * degree;
    coneHeight_ = radius_ / std::tan(halfAngle_);
    if (coneHeight_ > length_ * (1 + 1e-12))
        throw Error(str() << "The liner cone (base diameter " << 2 * radius_ << " m on the front face, apex angle "
                          << coneAngle << " degrees) is H = D / (2 tan(coneAngle/2)) = " << coneHeight_
                          << " m tall, more than the charge length " << length_ << " m: 'coneAngle' must be >= "
                          << 2 * std::atan(radius_ / length_) / degree << " degrees for this diameter and length",
                    dict.where("coneAngle"));
    coneHeight_ = std::min(coneHeight_, length_);

    const GeneratedBody liner = part(dict, "liner", name + "Liner", copperOFHCDefaults(), true);
    linerThickness_ = readPositiveLength(*liner.properties, "thickness");
    const Real maxThickness = radius_ * std::cos(halfAngle_);
    if (!(linerThickness_ < maxThickness))
        throw Error(str() << "The liner 'thickness' must be < D/2 cos(coneAngle/2) = " << maxThickness
                          << " m (at that thickness the inner cone surface closes on the axis at the front face and "
                          << "no cavity is left), found " << linerThickness_ << " m",
                    liner.properties->where("thickness"));
    part(dict, "explosive", name + "Explosive", compositionBDefaults(), false);
    if (const Dictionary* casing = dict.findDict("casing")) {
        casingThickness_ = readNonNegativeLength(*casing, "thickness");
        if (casingThickness_ > 0)
            part(dict, "casing", name + "Casing", steel4340Defaults(), false);
        else
            casing->markAllUsed();  // thickness 0 turns the casing off: its other entries are not needed
    } else if (dict.found("casing")) {
        part(dict, "casing", name + "Casing", steel4340Defaults(), false);  // the error for a non-dictionary
    }
    readGeneratorAxis(dict, context, origin_, direction_);
}

std::vector<Vector3> ShapedCharge::linerProfile() const {
    const Real zOuter = length_ - coneHeight_;
    const Real zInner = zOuter + linerThickness_ / std::sin(halfAngle_);
    const Real innerBase = radius_ - linerThickness_ / std::cos(halfAngle_);
    return {Vector3(0, zOuter, 0), Vector3(radius_, length_, 0), Vector3(innerBase, length_, 0), Vector3(0, zInner, 0)};
}

std::vector<Vector3> ShapedCharge::explosiveProfile() const {
    return {Vector3(0, 0, 0), Vector3(radius_, 0, 0), Vector3(radius_, length_, 0),
            Vector3(0, length_ - coneHeight_, 0)};
}

std::vector<Vector3> ShapedCharge::casingProfile() const {
    const Real outer = outerRadius();
    return {Vector3(radius_, 0, 0), Vector3(outer, 0, 0), Vector3(outer, length_, 0), Vector3(radius_, length_, 0)};
}

std::unique_ptr<Geometry> ShapedCharge::shape(const std::vector<Vector3>& profile) const {
    std::ostringstream text;
    text.precision(17);
    text << "type " << (context_.axisymmetric ? "polygon" : "revolution") << "; points (";
    for (const Vector3& p : profile) text << " (" << p[0] << " " << p[1] << " 0)";
    text << " );";
    std::unique_ptr<Geometry> local =
        Geometry::New(Dictionary::readString(text.str(), "shapedCharge " + dict_.path()), context_.dim);
    return std::make_unique<TransformedGeometry>(std::move(local),
                                                 generatorFrame(origin_, direction_, Vector3::Zero(), context_));
}

std::vector<GeneratedBody> ShapedCharge::bodies() const {
    std::vector<GeneratedBody> out;
    out.push_back(part(dict_, "liner", name_ + "Liner", copperOFHCDefaults(), true));
    out.back().shape = shape(linerProfile());
    out.push_back(part(dict_, "explosive", name_ + "Explosive", compositionBDefaults(), false));
    out.back().shape = shape(explosiveProfile());
    if (casingThickness_ > 0) {
        out.push_back(part(dict_, "casing", name_ + "Casing", steel4340Defaults(), false));
        out.back().shape = shape(casingProfile());
    }
    return out;  // lattice origin: the rear-face centre, the frame's origin
}

}  // namespace era

ERA_REGISTER(era::BodyGenerator::Registry, era::ShapedCharge, "shapedCharge")
