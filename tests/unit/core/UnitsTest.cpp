// SPDX-License-Identifier: GPL-3.0-or-later
// Units: parseUnit, Dimensions arithmetic and descriptions.
#include "core/Units.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

using namespace era;

namespace {

TEST(Units, DimensionSets) {
    const Unit u7 = parseUnit("1 -3 0 0 0 0 0");
    EXPECT_EQ(u7.dims, Dimensions::density());
    EXPECT_DOUBLE_EQ(u7.factor, 1.0);
    const Unit u5 = parseUnit("0 1 -1 0 0");
    EXPECT_EQ(u5.dims, Dimensions::velocity());
    EXPECT_EQ(u5.text, "0 1 -1 0 0");
}

TEST(Units, DimensionlessSpellings) {
    for (const char* s : {"", "-", "0 0 0 0 0 0 0"}) {
        const Unit u = parseUnit(s);
        EXPECT_EQ(u.dims, Dimensions::none()) << s;
        EXPECT_DOUBLE_EQ(u.factor, 1.0) << s;
    }
}

TEST(Units, Expressions) {
    struct Case {
        const char* text;
        double factor;
        Dimensions dims;
    } cases[] = {
        {"m/s", 1, Dimensions::velocity()},
        {"mm^3/us^2", 1e-9 / 1e-12, Dimensions::make(0, 3, -2)},
        {"g/cm^3", 1e3, Dimensions::density()},
        {"kg/m^3", 1, Dimensions::density()},
        {"GPa", 1e9, Dimensions::pressure()},
        {"Mbar", 1e11, Dimensions::pressure()},
        {"J/kg/K", 1, Dimensions::specificHeat()},
        {"kJ/kg", 1e3, Dimensions::specificEnergy()},
        {"1/s", 1, Dimensions::rate()},
        {"m s^-1", 1, Dimensions::velocity()},
        {"kg*m/s^2", 1, Dimensions::make(1, 1, -2)},
        {"N", 1, Dimensions::make(1, 1, -2)},
        {"W", 1, Dimensions::make(1, 2, -3)},
        {"mm/us", 1e3, Dimensions::velocity()},
        {"ns", 1e-9, Dimensions::time()},
        {"km", 1e3, Dimensions::length()},
    };
    for (const auto& c : cases) {
        const Unit u = parseUnit(c.text);
        EXPECT_NEAR(u.factor, c.factor, 1e-12 * c.factor) << c.text;
        EXPECT_EQ(u.dims, c.dims) << c.text << " gave " << u.dims.toString();
    }
}

TEST(Units, ConvertsAValueToSI) {
    // 35 mm^3/us^2 = 3.5e4 m^3/s^2 (the example of the header)
    EXPECT_NEAR(35 * parseUnit("mm^3/us^2").factor, 3.5e4, 1e-9);  // mm^3 = 1e-9 m^3, us^2 = 1e-12 s^2
    EXPECT_NEAR(8.93 * parseUnit("g/cm^3").factor, 8930.0, 1e-9);
}

TEST(Units, Operators) {
    EXPECT_EQ(Dimensions::length() / Dimensions::time(), Dimensions::velocity());
    EXPECT_EQ(Dimensions::velocity() / Dimensions::time(), Dimensions::acceleration());
    EXPECT_EQ(Dimensions::mass() * Dimensions::length().pow(-3), Dimensions::density());
    EXPECT_NE(Dimensions::length(), Dimensions::time());
}

TEST(Units, ToString) {
    EXPECT_EQ(Dimensions::density().toString(), "[1 -3 0 0 0 0 0] (kg/m^3)");
    EXPECT_EQ(Dimensions::velocity().toString(), "[0 1 -1 0 0 0 0] (m/s)");
    EXPECT_EQ(Dimensions::rate().toString(), "[0 0 -1 0 0 0 0] (1/s)");
    EXPECT_EQ(Dimensions::none().toString(), "[0 0 0 0 0 0 0] (dimensionless)");
    EXPECT_EQ(Dimensions::make(1, 1, -2).toString(), "[1 1 -2 0 0 0 0] (kg*m/s^2)");
}

void expectBad(const std::string& text, const std::string& part) {
    try {
        parseUnit(text);
        FAIL() << "no error for [" << text << "]";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find(part), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("Known units"), std::string::npos) << e.message();
    }
}

TEST(Units, Errors) {
    expectBad("furlong", "Bad unit [furlong]: unknown unit 'furlong'");
    expectBad("mn/s", "unknown unit 'mn' (did you mean '");
    expectBad("1 2 3", "a dimension set needs 5 or 7 exponents [kg m s K mol A cd], found 3");
    expectBad("0 0.5 0 0 0", "exponent '0.5' is not an integer");
    expectBad("J/(kg*K)", "parentheses are not supported");
    expectBad("m/", "a unit is missing after the last '*' or '/'");
    expectBad("m^x", "the power after 'm^' must be an integer");
    expectBad("deg", "unknown unit 'deg'");  // angles are plain numbers (callers read degrees)
}

}  // namespace
