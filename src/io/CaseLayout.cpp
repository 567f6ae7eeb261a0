// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/CaseLayout.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace era {

namespace fs = std::filesystem;

namespace {


}  // namespace

CaseLayout::CaseLayout(const fs::path& caseDir, bool requireControlDict) {
    std::error_code ec;
    if (caseDir.empty() || !fs::is_directory(caseDir, ec))
        throw Error(str() << "cannot open case directory \"" << caseDir.string() << '"');
    root_ = fs::absolute(caseDir, ec).lexically_normal();
    if (ec) root_ = caseDir;
    // "case/" normalises to "case/" with an empty last component: drop it.
    if (root_.filename().empty() && root_.has_parent_path() && root_ != root_.root_path())
        root_ = root_.parent_path();
    if (requireControlDict && !fs::is_regular_file(root_ / "system" / "controlDict", ec))
        throw Error(str() << "cannot find system/controlDict in case directory \"" << root_.string() << '"',
                    SourceLocation::inFile((root_ / "system" / "controlDict").string()));
}

std::string CaseLayout::name() const { return root_.filename().string(); }

fs::path CaseLayout::system(const std::string& file) const {
    return file.empty() ? root_ / "system" : root_ / "system" / file;
}

fs::path CaseLayout::constant(const std::string& file) const {
    return file.empty() ? root_ / "constant" : root_ / "constant" / file;
}

bool CaseLayout::isTimeName(const std::string& name, double* value) {
    if (name.empty() || name.front() == '.') return false;
    const char* first = name.data();
    const char* last = name.data() + name.size();
    if (*first == '+') ++first;  // "+1" is a number to strtod; from_chars refuses the sign
    double v = 0;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || ptr != last || !std::isfinite(v)) return false;
    if (value) *value = v;
    return true;
}

std::vector<TimeDirectory> CaseLayout::times() const {
    std::vector<TimeDirectory> out;
    std::error_code ec;
    for (fs::directory_iterator it(root_, ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code typeEc;
        if (!it->is_directory(typeEc)) continue;
        const std::string n = it->path().filename().string();
        double v = 0;
        if (isTimeName(n, &v)) out.push_back(TimeDirectory{v, n});
    }
    if (ec) throw Error(str() << "cannot list case directory \"" << root_.string() << "\": " << ec.message());
    std::sort(out.begin(), out.end(), [](const TimeDirectory& a, const TimeDirectory& b) {
        return a.value != b.value ? a.value < b.value : a.name < b.name;
    });
    return out;
}

std::optional<TimeDirectory> CaseLayout::latestTime() const {
    auto all = times();
    if (all.empty()) return std::nullopt;
    return all.back();
}

std::optional<TimeDirectory> CaseLayout::findTime(double value) const {
    for (const TimeDirectory& t : times())
        if (std::abs(t.value - value) <= 1e-12 * std::max(std::abs(t.value), std::abs(value))) return t;
    return std::nullopt;
}

std::string CaseLayout::relative(const fs::path& p) const {
    std::error_code ec;
    const fs::path absolute = p.is_absolute() ? p : fs::absolute(p, ec);
    const fs::path rel = absolute.lexically_normal().lexically_relative(root_);
    if (rel.empty() || *rel.begin() == "..") return p.generic_string();
    if (rel == ".") return ".";
    return rel.generic_string();
}

}  // namespace era
