// SPDX-License-Identifier: GPL-3.0-or-later
#include "Units.hpp"

#include "Error.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace era {

namespace {

struct NamedUnit {
    const char* name;
    Real factor;
    Dimensions dims;
};

const std::vector<NamedUnit>& namedUnits() {
    using D = Dimensions;
    static const std::vector<NamedUnit> units = {
        {"m", 1, D::length()},        {"cm", 1e-2, D::length()},    {"mm", 1e-3, D::length()},
        {"um", 1e-6, D::length()},    {"km", 1e3, D::length()},     {"s", 1, D::time()},
        {"ms", 1e-3, D::time()},      {"us", 1e-6, D::time()},      {"ns", 1e-9, D::time()},
        {"kg", 1, D::mass()},         {"g", 1e-3, D::mass()},       {"mg", 1e-6, D::mass()},
        {"K", 1, D::temperature()},   {"mol", 1, [] { D d; d.exponents[4] = 1; return d; }()},
        {"A", 1, [] { D d; d.exponents[5] = 1; return d; }()},
        {"cd", 1, [] { D d; d.exponents[6] = 1; return d; }()},
        {"N", 1, D::make(1, 1, -2)},  {"Pa", 1, D::pressure()},     {"kPa", 1e3, D::pressure()},
        {"MPa", 1e6, D::pressure()},  {"GPa", 1e9, D::pressure()},  {"bar", 1e5, D::pressure()},
        {"kbar", 1e8, D::pressure()}, {"Mbar", 1e11, D::pressure()}, {"J", 1, D::make(1, 2, -2)},
        {"kJ", 1e3, D::make(1, 2, -2)}, {"MJ", 1e6, D::make(1, 2, -2)}, {"W", 1, D::make(1, 2, -3)},
    };
    return units;
}

std::vector<std::string> unitNames() {
    std::vector<std::string> names;
    for (const auto& u : namedUnits()) names.push_back(u.name);
    return names;
}

bool parseInt(const std::string& s, int& out) {
    if (s.empty()) return false;
    std::size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
    if (i == s.size()) return false;
    for (std::size_t k = i; k < s.size(); ++k)
        if (!std::isdigit(static_cast<unsigned char>(s[k]))) return false;
    out = std::atoi(s.c_str());
    return true;
}

bool looksNumeric(const std::string& s) {
    if (s.empty() || s == "-" || s == "+") return false;
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return end && *end == '\0';
}

[[noreturn]] void badUnit(const std::string& text, const std::string& why) {
    throw Error("Bad unit [" + text + "]: " + why + ".\nKnown units (combine with * / ^, e.g. [kg/m^3], [mm^3/us^2]) are " +
                joinChoices(unitNames()) + ", or a dimension set [kg m s K mol A cd] of 5 or 7 integers");
}

}  // namespace

Dimensions Dimensions::operator*(const Dimensions& o) const {
    Dimensions d;
    for (int i = 0; i < 7; ++i) d.exponents[i] = exponents[i] + o.exponents[i];
    return d;
}

Dimensions Dimensions::operator/(const Dimensions& o) const {
    Dimensions d;
    for (int i = 0; i < 7; ++i) d.exponents[i] = exponents[i] - o.exponents[i];
    return d;
}

Dimensions Dimensions::pow(int n) const {
    Dimensions d;
    for (int i = 0; i < 7; ++i) d.exponents[i] = exponents[i] * n;
    return d;
}

std::string Dimensions::toString() const {
    static const char* base[7] = {"kg", "m", "s", "K", "mol", "A", "cd"};
    std::string set = "[";
    for (int i = 0; i < 7; ++i) set += (i ? " " : "") + std::to_string(exponents[i]);
    set += "]";
    std::string num, den;
    for (int i = 0; i < 7; ++i) {
        const int e = exponents[i];
        if (e == 0) continue;
        std::string f = base[i];
        if (std::abs(e) != 1) f += "^" + std::to_string(std::abs(e));
        if (e > 0)
            num += (num.empty() ? "" : "*") + f;
        else
            den += "/" + f;
    }
    if (num.empty() && den.empty()) return set + " (dimensionless)";
    if (num.empty()) num = "1";
    return set + " (" + num + den + ")";
}

Unit parseUnit(const std::string& text) {
    Unit unit;
    unit.text = text;

    // Split on whitespace first: a dimension set is 5 or 7 numbers.
    std::vector<std::string> words;
    {
        std::istringstream is(text);
        std::string w;
        while (is >> w) words.push_back(w);
    }
    if (words.empty() || (words.size() == 1 && words[0] == "-")) return unit;  // dimensionless

    {
        bool allNumbers = true;
        for (const auto& w : words) allNumbers = allNumbers && looksNumeric(w);
        if (allNumbers) {
            if (words.size() != 5 && words.size() != 7)
                badUnit(text, "a dimension set needs 5 or 7 exponents [kg m s K mol A cd], found " +
                                  std::to_string(words.size()));
            for (std::size_t i = 0; i < words.size(); ++i) {
                int e = 0;
                if (!parseInt(words[i], e))
                    badUnit(text, "exponent '" + words[i] + "' is not an integer (fractional exponents are not supported)");
                unit.dims.exponents[i] = e;
            }
            return unit;
        }
    }

    // Unit expression: factors joined by '*', '/' or spaces; '/' divides by the next factor only.
    std::size_t i = 0;
    const std::size_t n = text.size();
    bool divide = false;
    bool expectFactor = true;
    while (i < n) {
        const char c = text[i];
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
            continue;
        }
        if (c == '*' || c == '/') {
            if (expectFactor) badUnit(text, std::string("'") + c + "' without a unit before it");
            divide = (c == '/');
            expectFactor = true;
            ++i;
            continue;
        }
        if (c == '(' || c == ')') badUnit(text, "parentheses are not supported, write e.g. [J/kg/K] for J/(kg K)");
        std::size_t j = i;
        while (j < n && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
        std::string name = text.substr(i, j - i);
        if (name.empty()) badUnit(text, std::string("unexpected character '") + c + "'");
        int power = 1;
        if (j < n && text[j] == '^') {
            std::size_t k = j + 1;
            if (k < n && (text[k] == '-' || text[k] == '+')) ++k;
            while (k < n && std::isdigit(static_cast<unsigned char>(text[k]))) ++k;
            if (!parseInt(text.substr(j + 1, k - j - 1), power))
                badUnit(text, "the power after '" + name + "^' must be an integer");
            j = k;
        }
        Real factor = 1;
        Dimensions dims;
        if (name == "1") {
            // "1/s"
        } else {
            const NamedUnit* found = nullptr;
            for (const auto& u : namedUnits())
                if (name == u.name) found = &u;
            if (!found) {
                std::string why = "unknown unit '" + name + "'";
                const std::string near = closestMatch(name, unitNames());
                if (!near.empty()) why += " (did you mean '" + near + "'?)";
                badUnit(text, why);
            }
            factor = found->factor;
            dims = found->dims;
        }
        if (divide) power = -power;
        unit.factor *= std::pow(factor, power);
        unit.dims = unit.dims * dims.pow(power);
        divide = false;
        expectFactor = false;
        i = j;
    }
    if (expectFactor) badUnit(text, "a unit is missing after the last '*' or '/'");
    return unit;
}

}  // namespace era
