// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/EraSandwich.hpp"

#include "caseSetup/Box.hpp"
#include "caseSetup/GeometryInput.hpp"
#include "caseSetup/ShapedCharge.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace era {

const char* const EraSandwich::layerKeys[3] = {"upperPlate", "explosive", "lowerPlate"};

namespace {

constexpr Real degree = std::numbers::pi / 180;

const char* const layerNames[3] = {"UpperPlate", "Explosive", "LowerPlate"};

PartDefaults layerDefaults(int k) { return k == 1 ? compositionBDefaults() : steel4340Defaults(); }

/// The shapedCharge generator `word` of `generators`, for the sandwich's `charge` entry.
const Dictionary& chargeDictionary(const Dictionary& dict, const Dictionary& generators, const std::string& word) {
    std::vector<std::string> charges;
    for (const std::string& key : generators.dictKeys())
        if (const Entry* type = generators.subDict(key).findLocalEntry("type");
            type && !type->tokens().empty() && type->tokens()[0].text == "shapedCharge")
            charges.push_back(key);
    if (std::find(charges.begin(), charges.end(), word) == charges.end())
        throw Error(str() << "'charge' must name a shapedCharge generator of 'generators', found '" << word
                          << "'; the shapedCharge generators are " << joinChoices(charges),
                    dict.where("charge"));
    return generators.subDict(word);
}

}  // namespace

EraSandwich::EraSandwich(const std::string& name, const Dictionary& dict, const GeneratorContext& context)
    : name_(name), dict_(dict), context_(context) {
    length_ = readPositiveLength(dict, "length");
    if (context.dim == 3)
        width_ = dict.found("width") ? readPositiveLength(dict, "width") : length_;
    else if (dict.found("width"))
        throw Error("'width' is the plates' size across the plane of the attack angle, in 3D cases only",
                    dict.where("width"));
    for (int k = 0; k < 3; ++k)
        thickness_[k] = readPositiveLength(
            *part(dict, layerKeys[k], name + layerNames[k], layerDefaults(k), true).properties, "thickness");

    attackAngle_ = dict.found("attackAngle") ? readInRange(dict, "attackAngle", 0, 90, true, " degrees") : 90;
    if (context.axisymmetric && attackAngle_ != 90)
        throw Error(str() << "An axisymmetric (r-z) case takes only normal attack, attackAngle 90 (the plates are "
                          << "discs about the axis), found " << attackAngle_ << "; use a 2D planar or a 3D case",
                    dict.where("attackAngle"));
    const Real phi = (90 - attackAngle_) * degree;

    // The jet axis and the point from which the stand-off is measured.
    Vector3 from = Vector3::Zero();
    Real chargeOuterRadius = -1;  // < 0: no charge
    Real defaultStandOff = 0;
    if (dict.found("charge")) {
        for (const char* key : {"origin", "direction"})
            if (dict.found(key))
                throw Error(str() << "Give either 'charge' (its axis) or '" << key << "', not both", dict.where(key));
        const std::string word = dict.get<std::string>("charge");
        const ShapedCharge charge(word, chargeDictionary(dict, *context.generators, word), context);
        from = charge.frontCentre();
        direction_ = charge.direction();
        chargeOuterRadius = charge.outerRadius();
        defaultStandOff = 2 * charge.radius();
    } else {
        readGeneratorAxis(dict, context, from, direction_);
    }
    standOff_ = dict.found("standOff") ? readNonNegativeLength(dict, "standOff") : defaultStandOff;
    if (chargeOuterRadius > 0) {
        // The outer face's near edge, within the charge's radius, must stay in front of its front face.
        const Real reach = std::min(chargeOuterRadius, length_ / 2 * std::cos(phi)) * std::tan(phi);
        if (standOff_ < reach * (1 - 1e-12))
            throw Error(str() << "The upper plate, turned by 90 - attackAngle = " << 90 - attackAngle_
                              << " degrees, reaches " << reach - standOff_
                              << " m behind the charge's front face: 'standOff' must be >= " << reach
                              << " m for this attack angle, found " << standOff_ << " m",
                        dict.where(dict.found("standOff") ? "standOff" : "attackAngle"));
    }

    Vector3 tiltAxis = Vector3::Zero();
    if (dict.found("tiltAxis")) {
        if (context.dim != 3)
            throw Error("'tiltAxis' is for 3D cases; in 2D the plates turn about (0 0 1)", dict.where("tiltAxis"));
        tiltAxis = dict.getVector("tiltAxis", Dimensions::none());
        if (!(tiltAxis.cross(direction_).norm() > 1e-6 * tiltAxis.norm()))
            throw Error(str() << "'tiltAxis' must not be parallel to the jet axis " << vectorString(direction_)
                              << ", found " << vectorString(tiltAxis),
                        dict.where("tiltAxis"));
    } else if (context.dim == 3) {
        tiltAxis = std::abs(direction_[2]) < 0.9 ? Vector3(0, 0, 1) : Vector3(1, 0, 0);
    }
    frame_ = generatorFrame(from + standOff_ * direction_, direction_, tiltAxis, context);
    if (phi != 0) {
        Eigen::Matrix3d turn = Eigen::AngleAxisd(phi, Vector3::UnitZ()).toRotationMatrix();
        turn.row(2) = Vector3::UnitZ();  // exactly about z: no round-off leaking out of the plane
        turn.col(2) = Vector3::UnitZ();
        frame_.R = frame_.R * turn;
    }
}

GeneratedBody EraSandwich::layer(int k) const {
    GeneratedBody g = part(dict_, layerKeys[k], name_ + layerNames[k], layerDefaults(k), true);
    const Real y0 = k == 0 ? 0 : k == 1 ? thickness_[0] : thickness_[0] + thickness_[1];
    const Real halfLength = length_ / 2;
    Vector3 min(context_.axisymmetric ? 0 : -halfLength, y0, -width_ / 2);
    Vector3 max(halfLength, y0 + thickness_[k], width_ / 2);
    g.shape = std::make_unique<TransformedGeometry>(std::make_unique<Box>(min, max, context_.dim), frame_);
    return g;  // lattice origin: the impact point, the frame's origin
}

std::vector<GeneratedBody> EraSandwich::bodies() const {
    std::vector<GeneratedBody> out;
    for (int k = 0; k < 3; ++k) out.push_back(layer(k));
    return out;
}

}  // namespace era

ERA_REGISTER(era::BodyGenerator::Registry, era::EraSandwich, "eraSandwich")
