// SPDX-License-Identifier: GPL-3.0-or-later
// Writing dictionaries in OpenFOAM layout, as `foamDictionary -expand` (v1912) prints them:
// keyword padded to column 16, tokens separated by one space, sub-dictionaries as
// keyword / { / entries indented by 4 / }, a blank line between top-level entries, and lists
// after a `List<T>` type word written the way OpenFOAM writes a List<T> (short lists of
// contiguous types on one line as `N(a b c)`, uniform ones as `N{a}`, others one item a line).
#include "Dictionary.hpp"

#include "EtcFiles.hpp"

#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace era {

namespace {

std::string formatNumber(const Token& t, int precision) {
    if (precision <= 0) return t.text;
    if (t.kind == Token::Kind::Integer && t.integer >= std::numeric_limits<std::int32_t>::min() &&
        t.integer <= std::numeric_limits<std::int32_t>::max())
        return std::to_string(t.integer);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, t.number);
    return buf;
}

std::string tokenText(const Token& t, int precision);

/// A unit as OpenFOAM prints it: it reads `[` as punctuation and the inside as ordinary tokens,
/// where a closing `]` right after a word belongs to that word: `[ m / s]`, `[ 1 -3 0 0 0 0 0 ]`.
std::string foamUnitText(const std::string& inside, int precision) {
    const std::vector<Token> toks = DictionaryLexer::tokenize(inside);
    std::string out = "[";
    for (const auto& t : toks) out += " " + tokenText(t, precision);
    if (!toks.empty() && toks.back().kind == Token::Kind::Word) return out + "]";
    return out + " ]";
}

std::string tokenText(const Token& t, int precision) {
    switch (t.kind) {
        case Token::Kind::Integer:
        case Token::Kind::Float: return formatNumber(t, precision);
        case Token::Kind::Dimensions: return precision > 0 ? foamUnitText(t.text, precision) : t.toString();
        default: return t.toString();
    }
}

// ---- List<T> compounds --------------------------------------------------------------------

struct CompoundType {
    const char* name;
    int components;    ///< 0 = one token per item; n = ( n numbers )
    bool contiguous;   ///< uniform lists collapse to N{v}; short lists go on one line
    bool oneLine;      ///< short lists on one line even though not contiguous (word)
};

const CompoundType* compoundType(const std::string& word) {
    static const CompoundType types[] = {
        {"List<bool>", 0, true, true},   {"List<label>", 0, true, true},
        {"List<scalar>", 0, true, true}, {"List<word>", 0, false, true},
        {"List<string>", 0, false, false}, {"List<vector>", 3, true, true},
        {"List<tensor>", 9, true, true}, {"List<symmTensor>", 6, true, true},
        {"List<sphericalTensor>", 1, true, true},
    };
    for (const auto& t : types)
        if (word == t.name) return &t;
    return nullptr;
}

/// Parse one item at tokens[i]; on success append its text to `items` and advance i.
bool compoundItem(const std::vector<Token>& toks, std::size_t& i, const CompoundType& type, int precision,
                  std::vector<std::string>& items, std::vector<std::vector<double>>& values) {
    if (i >= toks.size()) return false;
    if (type.components == 0) {
        const Token& t = toks[i];
        if (t.kind == Token::Kind::Punctuation || t.kind == Token::Kind::Dimensions) return false;
        items.push_back(tokenText(t, precision));
        values.push_back(t.isNumber() ? std::vector<double>{t.number} : std::vector<double>{});
        ++i;
        return true;
    }
    if (!toks[i].isPunctuation('(')) return false;
    std::size_t j = i + 1;
    std::string text = "(";
    std::vector<double> v;
    for (int c = 0; c < type.components; ++c, ++j) {
        if (j >= toks.size() || !toks[j].isNumber()) return false;
        text += (c ? " " : "") + tokenText(toks[j], precision);
        v.push_back(toks[j].number);
    }
    if (j >= toks.size() || !toks[j].isPunctuation(')')) return false;
    items.push_back(text + ")");
    values.push_back(std::move(v));
    i = j + 1;
    return true;
}

/// Text of the list following a List<T> word, starting at tokens[i]; advances i past it.
bool compoundText(const std::vector<Token>& toks, std::size_t& i, const CompoundType& type, int precision,
                  std::string& out) {
    std::size_t j = i;
    std::vector<std::string> items;
    std::vector<std::vector<double>> values;
    long long count = -1;
    if (j < toks.size() && toks[j].kind == Token::Kind::Integer) count = toks[j++].integer;
    if (j >= toks.size()) return false;
    if (count >= 0 && toks[j].isPunctuation('{')) {
        ++j;
        if (!compoundItem(toks, j, type, precision, items, values)) return false;
        if (j >= toks.size() || !toks[j].isPunctuation('}')) return false;
        ++j;
        const std::string item = items.front();
        items.assign(static_cast<std::size_t>(count), item);
        values.assign(static_cast<std::size_t>(count), values.front());
    } else {
        if (!toks[j].isPunctuation('(')) return false;
        ++j;
        while (j < toks.size() && !toks[j].isPunctuation(')'))
            if (!compoundItem(toks, j, type, precision, items, values)) return false;
        if (j >= toks.size()) return false;
        ++j;
        if (count >= 0 && static_cast<std::size_t>(count) != items.size()) return false;
    }
    const std::size_t n = items.size();
    bool uniform = type.contiguous && n > 1;
    for (std::size_t k = 1; uniform && k < n; ++k) uniform = values[k] == values[0] && !values[0].empty();
    if (uniform) {
        out = std::to_string(n) + "{" + items[0] + "}";
    } else if (n <= 10 && (type.contiguous || type.oneLine)) {
        out = std::to_string(n) + "(";
        for (std::size_t k = 0; k < n; ++k) out += (k ? " " : "") + items[k];
        out += ")";
    } else {
        out = "\n" + std::to_string(n) + "\n(\n";
        for (const auto& it : items) out += it + "\n";
        out += ")\n";
    }
    i = j;
    return true;
}

std::string tokensText(const std::vector<Token>& toks, int precision) {
    std::string out;
    std::size_t i = 0;
    while (i < toks.size()) {
        if (i) out += ' ';
        const Token& t = toks[i];
        out += tokenText(t, precision);
        ++i;
        if (t.kind == Token::Kind::Word) {
            if (const CompoundType* type = compoundType(t.text)) {
                std::size_t j = i;
                std::string list;
                if (compoundText(toks, j, *type, precision, list)) {
                    out += ' ' + list;
                    i = j;
                }
            }
        }
    }
    return out;
}

std::string quotedKeyword(const std::string& k) {
    std::string out = "\"";
    for (char c : k) {
        if (c == '"') out += '\\';
        out += c;
    }
    return out + "\"";
}

}  // namespace

void Dictionary::write(std::ostream& os, int indent) const { write(os, DictionaryWriteOptions{}, indent); }

void Dictionary::write(std::ostream& os, const DictionaryWriteOptions& options, int indent) const {
    const std::string ind(static_cast<std::size_t>(indent), ' ');
    const bool topLevel = (indent == 0 && parent_ == nullptr);
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        const Entry& e = entries_[i];
        const std::string kw = e.pattern_ ? quotedKeyword(e.keyword_) : e.keyword_;
        if (e.dict_) {
            os << ind << kw << '\n' << ind << "{\n";
            e.dict_->write(os, options, indent + 4);
            os << ind << "}\n";
        } else {
            os << ind << kw;
            const int pad = std::max<int>(1, 16 - static_cast<int>(kw.size()));
            os << std::string(static_cast<std::size_t>(pad), ' ');
            os << tokensText(e.tokens_, options.precision) << ";\n";
        }
        if (topLevel && i + 1 < entries_.size()) os << '\n';
    }
}

std::string Dictionary::toString(const DictionaryWriteOptions& options) const {
    std::ostringstream os;
    write(os, options);
    return os.str();
}

void writeFoamFileHeader(std::ostream& os, const FoamFileHeader& h) {
    std::string version = "Version:  " + eraVersion();
    version.resize(77, ' ');
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
       << "| eraSPH: smoothed particle hydrodynamics for impact and explosive problems   |\n"
       << "| " << version << "|\n"
       << "\\*---------------------------------------------------------------------------*/\n"
       << "FoamFile\n{\n"
       << "    version     2.0;\n"
       << "    format      " << (h.binary ? "binary" : "ascii") << ";\n"
       << "    class       " << h.className << ";\n";
    if (h.binary) os << "    arch        \"LSB;label=32;scalar=64\";\n";
    if (!h.location.empty()) os << "    location    \"" << h.location << "\";\n";
    if (!h.object.empty()) os << "    object      " << h.object << ";\n";
    os << "}\n"
       << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
}

void writeFoamFileFooter(std::ostream& os) {
    os << "\n\n// ************************************************************************* //\n";
}

void writeDictionaryFile(const fs::path& file, const Dictionary& dict, const FoamFileHeader& header) {
    std::ostringstream body;
    writeFoamFileHeader(body, header);
    // The header is written above; a FoamFile entry held by the dictionary is not repeated.
    Dictionary copy;
    const Dictionary* out = &dict;
    if (dict.findLocalEntry("FoamFile")) {
        copy = dict;
        copy.remove("FoamFile");
        out = &copy;
    }
    out->write(body);
    writeFoamFileFooter(body);

    std::error_code ec;
    if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
    const fs::path tmp = file.parent_path() / ("." + file.filename().string() + ".tmp" + std::to_string(::getpid()));
    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        if (!os) throw Error("Cannot open \"" + tmp.string() + "\" for writing", SourceLocation{file.string(), 0, 0, {}});
        const std::string s = body.str();
        os.write(s.data(), static_cast<std::streamsize>(s.size()));
        os.close();
        if (!os) throw Error("Cannot write \"" + tmp.string() + "\" (disk full?)", SourceLocation{file.string(), 0, 0, {}});
    }
    fs::rename(tmp, file, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error("Cannot rename \"" + tmp.string() + "\" to \"" + file.string() + "\"", SourceLocation{file.string(), 0, 0, {}});
    }
}

}  // namespace era
