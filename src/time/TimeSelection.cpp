// SPDX-License-Identifier: GPL-3.0-or-later
#include "time/Time.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace era {

namespace {

/// One item of a -time string: [lo, hi], or a single value (lo == hi, single), or none.
struct TimeRange {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool single = false;
    bool none = false;
    std::string text;
};

bool parseNumber(const std::string& s, double& v) {
    if (s.empty()) return false;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (*first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    return ec == std::errc() && ptr == last && std::isfinite(v);
}

TimeRange parseItem(const std::string& item, const std::string& ranges) {
    auto fail = [&]() -> TimeRange {
        throw Error("bad time range '" + item + "' in -time '" + ranges +
                    "': expected a time (0.1), a range (0.2:0.4, :0.3, 0.5:) or none");
    };
    TimeRange r;
    r.text = item;
    if (item == "none") {
        r.none = true;
        return r;
    }
    const auto colon = item.find(':');
    if (colon == std::string::npos) {
        if (!parseNumber(item, r.lo)) return fail();
        r.hi = r.lo;
        r.single = true;
        return r;
    }
    if (item.find(':', colon + 1) != std::string::npos || item.size() == 1) return fail();
    const std::string a = item.substr(0, colon), b = item.substr(colon + 1);
    if (!a.empty() && !parseNumber(a, r.lo)) return fail();
    if (!b.empty() && !parseNumber(b, r.hi)) return fail();
    if (r.lo > r.hi) return fail();
    return r;
}

std::vector<TimeRange> parseRanges(const std::string& ranges) {
    std::vector<TimeRange> out;
    std::string item;
    auto flush = [&] {
        if (!item.empty()) out.push_back(parseItem(item, ranges));
        item.clear();
    };
    for (const char c : ranges) {
        if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r')
            flush();
        else
            item += c;
    }
    flush();
    return out;
}

bool inRange(double t, const TimeRange& r) {
    if (r.none) return false;
    if (r.single) return sameTime(t, r.lo);
    return (t >= r.lo || sameTime(t, r.lo)) && (t <= r.hi || sameTime(t, r.hi));
}

}  // namespace

std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& times, const std::string& ranges,
                                       bool latestTime, bool noZero) {
    const std::vector<TimeRange> items = parseRanges(ranges);
    const bool all = ranges.find_first_not_of(" \t\n\r,") == std::string::npos && !latestTime;

    std::vector<bool> selected(times.size(), all);
    for (const TimeRange& r : items) {
        bool matched = false;
        for (std::size_t i = 0; i < times.size(); ++i)
            if (inRange(times[i].value, r)) selected[i] = matched = true;
        if (r.single && !matched)
            warning("time " + r.text + " of -time '" + ranges + "' matches no time directory");
    }
    if (latestTime && !times.empty()) {
        const auto latest = std::max_element(times.begin(), times.end(), [](const auto& a, const auto& b) {
            return a.value < b.value;
        });
        selected[static_cast<std::size_t>(latest - times.begin())] = true;
    }

    std::vector<TimeDirectory> out;
    for (std::size_t i = 0; i < times.size(); ++i)
        if (selected[i] && !(noZero && times[i].value == 0)) out.push_back(times[i]);
    return out;
}

}  // namespace era
