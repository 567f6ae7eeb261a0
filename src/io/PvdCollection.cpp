// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/PvdCollection.hpp"

#include "core/Error.hpp"
#include "io/AtomicDirectory.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

namespace era {

namespace fs = std::filesystem;

namespace {


bool sameTime(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

std::string xmlEscape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string xmlUnescape(const std::string& s) {
    static const std::pair<const char*, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        bool replaced = false;
        if (s[i] == '&') {
            for (const auto& [name, c] : entities) {
                if (s.compare(i, std::char_traits<char>::length(name), name) == 0) {
                    out += c;
                    i += std::char_traits<char>::length(name);
                    replaced = true;
                    break;
                }
            }
        }
        if (!replaced) out += s[i++];
    }
    return out;
}

std::string formatTime(double t) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, t);  // shortest form that reads back exactly
    return std::string(buf, r.ptr);
}

/// Attributes of one XML start tag `<Name a="1" b='2' .../>` (the text between the name and '>').
std::map<std::string, std::string> parseAttributes(const std::string& tag) {
    std::map<std::string, std::string> out;
    std::size_t i = 0;
    auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (i < tag.size()) {
        while (i < tag.size() && (isSpace(tag[i]) || tag[i] == '/')) ++i;
        const std::size_t keyStart = i;
        while (i < tag.size() && !isSpace(tag[i]) && tag[i] != '=' && tag[i] != '/') ++i;
        std::string key = tag.substr(keyStart, i - keyStart);
        while (i < tag.size() && isSpace(tag[i])) ++i;
        if (i >= tag.size() || tag[i] != '=') {
            if (!key.empty()) out[key] = "";
            continue;
        }
        ++i;
        while (i < tag.size() && isSpace(tag[i])) ++i;
        if (i >= tag.size()) break;
        const char quote = tag[i];
        std::string value;
        if (quote == '"' || quote == '\'') {
            const std::size_t close = tag.find(quote, i + 1);
            if (close == std::string::npos) throw Error("unterminated attribute value");
            value = tag.substr(i + 1, close - i - 1);
            i = close + 1;
        } else {
            const std::size_t start = i;
            while (i < tag.size() && !isSpace(tag[i])) ++i;
            value = tag.substr(start, i - start);
        }
        out[key] = xmlUnescape(value);
    }
    return out;
}

int lineOf(const std::string& text, std::size_t pos) {
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

}  // namespace

PvdCollection::PvdCollection(const fs::path& file) : file_(file) {
    std::error_code ec;
    if (!fs::exists(file_, ec)) return;
    std::ifstream is(file_, std::ios::binary);
    if (!is) throw Error(str() << "cannot open VTK collection file \"" << file_.string() << '"');
    std::ostringstream ss;
    ss << is.rdbuf();
    const std::string text = ss.str();
    const std::string where = file_.string();

    const std::size_t root = text.find("<VTKFile");
    if (root == std::string::npos)
        throw Error(str() << "\"" << where << "\" is not a VTK Collection (.pvd) file: no <VTKFile> element",
                    SourceLocation::inFile(where));
    const std::size_t rootEnd = text.find('>', root);
    if (rootEnd == std::string::npos)
        throw Error(str() << "\"" << where << "\" is not a VTK Collection (.pvd) file: unterminated <VTKFile>",
                    SourceLocation::inFile(where, lineOf(text, root)));
    std::map<std::string, std::string> rootAttributes;
    try {
        rootAttributes = parseAttributes(text.substr(root + 8, rootEnd - root - 8));
    } catch (const Error& e) {
        throw Error(str() << "\"" << where << "\": " << e.message(), SourceLocation::inFile(where, lineOf(text, root)));
    }
    if (rootAttributes["type"] != "Collection")
        throw Error(str() << "\"" << where << "\" is not a VTK Collection (.pvd) file: VTKFile type is \""
                          << rootAttributes["type"] << "\", expected \"Collection\"",
                    SourceLocation::inFile(where, lineOf(text, root)));

    for (std::size_t pos = text.find("<DataSet", rootEnd); pos != std::string::npos;
         pos = text.find("<DataSet", pos + 1)) {
        const int line = lineOf(text, pos);
        const std::size_t end = text.find('>', pos);
        if (end == std::string::npos)
            throw Error(str() << "unterminated <DataSet> element in VTK collection \"" << where << '"',
                        SourceLocation::inFile(where, line));
        std::map<std::string, std::string> a;
        try {
            a = parseAttributes(text.substr(pos + 8, end - pos - 8));
        } catch (const Error& e) {
            throw Error(str() << e.message() << " in VTK collection \"" << where << '"', SourceLocation::inFile(where, line));
        }
        DataSet d;
        const std::string& ts = a["timestep"];
        const char* first = ts.data();
        if (!ts.empty() && *first == '+') ++first;
        const auto r = std::from_chars(first, ts.data() + ts.size(), d.time);
        if (ts.empty() || r.ec != std::errc() || r.ptr != ts.data() + ts.size())
            throw Error(str() << "<DataSet> without a valid timestep (\"" << ts << "\") in VTK collection \""
                              << where << '"',
                        SourceLocation::inFile(where, line));
        if (a.count("file") == 0 || a["file"].empty())
            throw Error(str() << "<DataSet> without a file attribute in VTK collection \"" << where << '"',
                        SourceLocation::inFile(where, line));
        d.file = a["file"];
        d.name = a["name"];
        if (d.name.empty()) d.name = a.count("part") ? "part" + a["part"] : "part0";
        d.part = partOf(d.name);
        dataSets_.push_back(std::move(d));
    }
}

int PvdCollection::partOf(const std::string& name) {
    const auto it = std::find(partNames_.begin(), partNames_.end(), name);
    if (it != partNames_.end()) return static_cast<int>(it - partNames_.begin());
    partNames_.push_back(name);
    return static_cast<int>(partNames_.size()) - 1;
}

void PvdCollection::truncateAfter(double t) {
    const double limit = t + 1e-12 * std::abs(t);
    const auto before = dataSets_.size();
    dataSets_.erase(std::remove_if(dataSets_.begin(), dataSets_.end(),
                                   [&](const DataSet& d) { return d.time > limit; }),
                    dataSets_.end());
    if (dataSets_.size() != before) write();
}

void PvdCollection::add(double time, const std::string& name, const fs::path& path) {
    std::string relative;
    if (path.is_absolute()) {
        std::error_code ec;
        const fs::path base = fs::absolute(file_, ec).lexically_normal().parent_path();
        const fs::path rel = path.lexically_normal().lexically_relative(base);
        relative = rel.empty() ? path.generic_string() : rel.generic_string();
    } else {
        relative = path.lexically_normal().generic_string();
    }
    DataSet d{time, partOf(name), name, relative};

    for (DataSet& existing : dataSets_) {
        if (existing.name == name && sameTime(existing.time, time)) {
            existing = d;
            write();
            return;
        }
    }
    // Keep the list ordered by time, then by part.
    const auto at = std::upper_bound(dataSets_.begin(), dataSets_.end(), d, [](const DataSet& a, const DataSet& b) {
        return a.time != b.time ? a.time < b.time : a.part < b.part;
    });
    dataSets_.insert(at, d);
    write();
}

void PvdCollection::write() const {
    std::string text =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <Collection>\n";
    for (const DataSet& d : dataSets_) {
        text += "    <DataSet timestep=\"" + formatTime(d.time) + "\" part=\"" + std::to_string(d.part) +
                "\" name=\"" + xmlEscape(d.name) + "\" file=\"" + xmlEscape(d.file) + "\"/>\n";
    }
    text += "  </Collection>\n</VTKFile>\n";
    AtomicDirectory::writeFile(file_, text);
}

}  // namespace era
