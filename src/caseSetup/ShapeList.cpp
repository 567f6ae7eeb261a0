// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseSetup/ShapeList.hpp"

#include <string>

namespace era {

namespace {

const char* const usage = "shapes { a { type ..; } b { type ..; } } or shapes ( { type ..; } { type ..; } );";

/// Text of tokens [begin, end) with each token on its original line (tokens from a macro
/// expansion, whose line is earlier, just follow on the current line).
std::string textOnLines(const std::vector<Token>& tokens, std::size_t begin, std::size_t end, int& firstLine) {
    std::string text;
    int line = firstLine = begin < end ? tokens[begin].line : 1;
    for (std::size_t k = begin; k < end; ++k) {
        const Token& t = tokens[k];
        while (line < t.line) {
            text += '\n';
            ++line;
        }
        text += t.toString();
        text += ' ';
    }
    return text;
}

/// The `( {..} {..} )` form: one dictionary per brace group, adopted under `holder` as "0", "1"...
void readListForm(const Entry& entry, Dictionary& holder) {
    const std::vector<Token>& tokens = entry.tokens();
    const SourceLocation where = entry.where();
    auto fail = [&](const std::string& message, int line) {
        SourceLocation at = where;
        if (line > 0) at.line = line;
        throw Error(message + "\nExpected " + usage, at);
    };
    std::size_t pos = 0;
    long long announced = -1;
    if (pos < tokens.size() && tokens[pos].kind == Token::Kind::Integer) announced = tokens[pos++].integer;
    if (pos >= tokens.size() || !tokens[pos].isPunctuation('('))
        fail("'shapes' must be a list of shape dictionaries or a sub-dictionary of named shapes",
             pos < tokens.size() ? tokens[pos].line : 0);
    ++pos;
    long long count = 0;
    while (true) {
        if (pos >= tokens.size()) fail("Missing ')' at the end of the list 'shapes'", 0);
        const Token& t = tokens[pos];
        if (t.isPunctuation(')')) break;
        if (!t.isPunctuation('{')) fail("Expected a shape dictionary '{ type ..; }' in 'shapes', found " + t.describe(), t.line);
        const std::size_t open = pos;
        int depth = 0;
        for (; pos < tokens.size(); ++pos) {
            if (tokens[pos].isPunctuation('{')) ++depth;
            if (tokens[pos].isPunctuation('}') && --depth == 0) break;
        }
        if (pos >= tokens.size()) fail("Missing '}' in the list 'shapes'", t.line);
        int firstLine = 0;
        const std::string text = textOnLines(tokens, open + 1, pos, firstLine);
        // Pad so that the text's line numbers are the file's.
        const std::string padded = std::string(static_cast<std::size_t>(std::max(firstLine - 1, 0)), '\n') + text;
        holder.set(std::to_string(count), Dictionary::readString(padded, where.file));
        ++count;
        ++pos;
    }
    if (++pos != tokens.size()) fail("Unexpected " + tokens[pos].describe() + " after the list 'shapes'", tokens[pos].line);
    if (announced >= 0 && announced != count)
        fail("The list 'shapes' announces " + std::to_string(announced) + " shapes but holds " + std::to_string(count), 0);
}

}  // namespace

std::vector<std::unique_ptr<Geometry>> readShapeList(const Dictionary& dict, int dim, const std::string& type,
                                                     std::size_t minCount) {
    if (!dict.found("shapes"))
        throw Error(str() << "Geometry '" << type << "' needs its 'shapes': " << usage, dict.where());
    std::vector<std::unique_ptr<Geometry>> list;
    if (dict.isDict("shapes")) {
        const Dictionary& shapes = dict.subDict("shapes");
        for (const std::string& key : shapes.keys()) {
            if (!shapes.isDict(key))
                throw Error(str() << "Entry '" << key << "' of 'shapes' is not a shape dictionary { type ..; }",
                            shapes.where(key));
            list.push_back(Geometry::New(shapes.subDict(key), dim));
        }
    } else {
        const Entry& entry = dict.entry("shapes");
        Dictionary holder(entry.where().entryPath, entry.where().file);
        readListForm(entry, holder);
        for (const std::string& key : holder.keys()) list.push_back(Geometry::New(holder.subDict(key), dim));
        holder.reportUnused();
    }
    if (list.size() < minCount)
        throw Error(str() << "A " << type << " needs at least " << minCount << " shape" << (minCount > 1 ? "s" : "")
                          << ", found " << list.size(),
                    dict.where("shapes"));
    return list;
}

}  // namespace era
