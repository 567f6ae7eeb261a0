// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Physical dimensions and units of dictionary values. Values are held in SI inside the code.
///   A dictionary may give a unit in brackets, before or after the value (`35 [mm^3/us^2]`,
///   `[0 1 -1 0 0 0 0] 500`):
///     - an OpenFOAM dimension set `[kg m s K mol A cd]` (5 or 7 integer exponents; SI, factor 1), or
///     - a unit expression: named units with integer powers joined by `*`, `/` or spaces, where
///       `/` divides by the next factor only: `[m/s]`, `[kg/m^3]`, `[g/cm^3]`, `[GPa]`,
///       `[mm^3/us^2]`, `[1/s]`, `[m s^-1]`. Parentheses are not supported: write `[J/kg/K]` for
///       J/(kg K).
///   Named units: m cm mm um km, s ms us ns, kg g mg, K, mol, A, cd; derived N Pa kPa MPa GPa bar
///   kbar Mbar J kJ MJ W; dimensionless `[-]` or `[]`.
///   Angles have no unit here on purpose: `deg`/`rad` are not accepted (a silent factor would hide
///   which one a model expects). Callers read angles as plain numbers, in degrees, and say so.
///
/// Usage
///   Unit u = parseUnit("mm^3/us^2");      // u.factor = 1e3, u.dims = length^3 time^-2
///   Real k = 35 * u.factor;               // 3.5e4 m^3/s^2
///   Normally through Dictionary::getScalar(key, Dimensions::velocity()) etc.

#include "Types.hpp"

#include <array>
#include <string>

namespace era {

/// Exponents of [mass length time temperature moles current luminous-intensity].
struct Dimensions {
    std::array<int, 7> exponents{0, 0, 0, 0, 0, 0, 0};

    bool operator==(const Dimensions& o) const { return exponents == o.exponents; }
    bool operator!=(const Dimensions& o) const { return !(*this == o); }
    Dimensions operator*(const Dimensions& o) const;
    Dimensions operator/(const Dimensions& o) const;
    Dimensions pow(int n) const;

    /// "[1 -3 0 0 0 0 0] (kg/m^3)" style description for messages.
    std::string toString() const;

    static Dimensions make(int mass, int length, int time, int temperature = 0) {
        Dimensions d;
        d.exponents = {mass, length, time, temperature, 0, 0, 0};
        return d;
    }
    static Dimensions none() { return {}; }
    static Dimensions length() { return make(0, 1, 0); }
    static Dimensions time() { return make(0, 0, 1); }
    static Dimensions mass() { return make(1, 0, 0); }
    static Dimensions temperature() { return make(0, 0, 0, 1); }
    static Dimensions velocity() { return make(0, 1, -1); }
    static Dimensions acceleration() { return make(0, 1, -2); }
    static Dimensions density() { return make(1, -3, 0); }
    static Dimensions pressure() { return make(1, -1, -2); }
    static Dimensions specificEnergy() { return make(0, 2, -2); }   ///< J/kg
    static Dimensions specificHeat() { return make(0, 2, -2, -1); } ///< J/(kg K)
    static Dimensions rate() { return make(0, 0, -1); }              ///< 1/s
};

/// A unit: value_in_SI = value_in_unit * factor.
struct Unit {
    Real factor = 1;
    Dimensions dims;
    std::string text;  ///< as written
};

/// Parse the inside of a bracket: a dimension set ("1 -3 0 0 0 0 0", 5 or 7 integers) or a unit
/// expression ("kg/m^3"). Throws Error (without location; the caller adds it) naming the bad part
/// and listing the known unit names.
Unit parseUnit(const std::string& text);

}  // namespace era
