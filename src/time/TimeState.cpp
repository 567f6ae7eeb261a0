// SPDX-License-Identifier: GPL-3.0-or-later
#include "time/Time.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <cstdio>

namespace era {

namespace fs = std::filesystem;

namespace {

/// A number token written with 17 significant digits: doubles survive the round trip exactly.
Token fullPrecision(double v) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    Token t;
    t.kind = Token::Kind::Float;
    t.text = buffer;
    t.number = v;
    return t;
}

}  // namespace

TimeState readTimeState(const fs::path& timeDir) {
    const fs::path file = timeDir / "uniform" / "time";
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
        throw Error("cannot find the time state file \"" + file.string() + "\"", SourceLocation{file.string(), 0, 0, {}});
    const Dictionary dict = Dictionary::readFile(file);
    TimeState s;
    s.value = dict.getScalar("value", Dimensions::time());
    s.name = dict.getOrDefault<std::string>("name", timeDir.filename().string());
    s.index = dict.get<long long>("index");
    s.deltaT = dict.getScalar("deltaT", Dimensions::time());
    s.deltaT0 = dict.getScalarOrDefault("deltaT0", Dimensions::time(), s.deltaT);
    if (!std::isfinite(s.value)) throw Error("value must be finite", dict.where("value"));
    if (s.index < 0) throw Error(str() << "index must be >= 0, not " << s.index, dict.where("index"));
    if (!(s.deltaT > 0) || !std::isfinite(s.deltaT))
        throw Error(str() << "deltaT must be a positive time, not " << s.deltaT, dict.where("deltaT"));
    if (!(s.deltaT0 > 0) || !std::isfinite(s.deltaT0))
        throw Error(str() << "deltaT0 must be a positive time, not " << s.deltaT0, dict.where("deltaT0"));
    return s;
}

void writeTimeState(const fs::path& timeDir, const TimeState& state) {
    const std::string name = state.name.empty() ? timeDir.filename().string() : state.name;
    fs::create_directories(timeDir / "uniform");
    Dictionary dict(name + "/uniform/time", (timeDir / "uniform" / "time").string());
    dict.set("value", std::vector<Token>{fullPrecision(state.value)});
    dict.setString("name", name);
    dict.set("index", static_cast<long long>(state.index));
    dict.set("deltaT", std::vector<Token>{fullPrecision(state.deltaT)});
    dict.set("deltaT0", std::vector<Token>{fullPrecision(state.deltaT0)});
    FoamFileHeader header;
    header.className = "dictionary";
    header.location = name + "/uniform";
    header.object = "time";
    writeDictionaryFile(timeDir / "uniform" / "time", dict, header);
}

}  // namespace era
