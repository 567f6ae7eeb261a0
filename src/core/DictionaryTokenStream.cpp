// SPDX-License-Identifier: GPL-3.0-or-later
// Token and TokenStream: typed reading of the tokens of one primitive entry.
#include "Dictionary.hpp"

#include <charconv>
#include <cmath>

namespace era {

// ---- Token ---------------------------------------------------------------------------------

namespace {
/// A string as OpenFOAM writes it quoted: a backslash is added before '"' and before a newline
/// (the reader removed it); other backslashes are written as they were read.
std::string quote(const std::string& s) {
    std::string out = "\"";
    int backslash = 0;
    for (char c : s) {
        if (c == '\\') {
            ++backslash;
            continue;
        }
        if (c == '\n' || c == '"') ++backslash;
        out.append(static_cast<std::size_t>(backslash), '\\');
        backslash = 0;
        out += c;
    }
    // trailing backslashes would escape the closing quote: dropped, as OpenFOAM does
    return out + "\"";
}
}  // namespace

std::string Token::describe() const {
    switch (kind) {
        case Kind::Word: return "word '" + text + "'";
        case Kind::String: return "string " + quote(text);
        case Kind::Integer:
        case Kind::Float: return "number " + text;
        case Kind::Punctuation: return std::string("punctuation '") + punctuation + "'";
        case Kind::Dimensions: return "unit [" + text + "]";
        case Kind::Variable: return "variable $" + text;
        case Kind::Directive: return "directive #" + text;
        case Kind::Verbatim: return "verbatim text #{...#}";
    }
    return "token";
}

std::string Token::toString() const {
    switch (kind) {
        case Kind::Word:
        case Kind::Integer:
        case Kind::Float: return text;
        case Kind::String: return quote(text);
        case Kind::Punctuation: return std::string(1, punctuation);
        case Kind::Dimensions: return "[" + text + "]";
        case Kind::Variable: return "$" + text;
        case Kind::Directive: return "#" + text;
        case Kind::Verbatim: return "#{" + text + "#}";
    }
    return text;
}

Token Token::makeWord(std::string w, int line) {
    Token t;
    t.kind = Kind::Word;
    t.text = std::move(w);
    t.line = line;
    return t;
}

Token Token::makeString(std::string s, int line) {
    Token t;
    t.kind = Kind::String;
    t.text = std::move(s);
    t.line = line;
    return t;
}

Token Token::makeNumber(Real v, int line) {
    Token t;
    t.kind = Kind::Float;
    t.number = v;
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    t.text.assign(buf, res.ptr);
    t.line = line;
    return t;
}

Token Token::makeInteger(long long v, int line) {
    Token t;
    t.kind = Kind::Integer;
    t.integer = v;
    t.number = static_cast<double>(v);
    t.text = std::to_string(v);
    t.line = line;
    return t;
}

Token Token::makePunctuation(char c, int line) {
    Token t;
    t.kind = Kind::Punctuation;
    t.punctuation = c;
    t.text = std::string(1, c);
    t.line = line;
    return t;
}

// ---- TokenStream ---------------------------------------------------------------------------

TokenStream::TokenStream(std::vector<Token> tokens, SourceLocation where)
    : tokens_(std::move(tokens)), where_(std::move(where)) {}

const Token& TokenStream::peek() const {
    if (atEnd()) fail("Unexpected end of entry");
    return tokens_[pos_];
}

const Token& TokenStream::next() {
    if (atEnd()) fail("Unexpected end of entry");
    return tokens_[pos_++];
}

SourceLocation TokenStream::whereToken() const {
    SourceLocation at = where_;
    at.endLine = 0;
    if (!tokens_.empty()) {
        const Token& t = tokens_[pos_ < tokens_.size() ? pos_ : tokens_.size() - 1];
        if (t.line > 0) at.line = t.line;
    }
    return at;
}

void TokenStream::fail(const std::string& message) const { throw Error(message, whereToken()); }

namespace {
std::string found(const TokenStream& ts) {
    if (ts.atEnd()) return "found end of entry";
    const Token& t = ts.peek();
    return "found on line " + std::to_string(t.line) + ": " + t.describe();
}
}  // namespace

Real TokenStream::readScalar() {
    if (atEnd() || !peek().isNumber()) fail("Wrong token type - expected scalar value, " + found(*this));
    return next().number;
}

long long TokenStream::readInteger() {
    if (!atEnd() && peek().kind == Token::Kind::Float) {
        const double v = peek().number;
        if (std::floor(v) == v && std::abs(v) < 9.0e18) return static_cast<long long>(next().number);
    }
    if (atEnd() || peek().kind != Token::Kind::Integer) fail("Wrong token type - expected integer value, " + found(*this));
    return next().integer;
}

std::string TokenStream::readWord() {
    if (atEnd() || peek().kind != Token::Kind::Word) fail("Wrong token type - expected word, " + found(*this));
    return next().text;
}

std::string TokenStream::readString() {
    if (atEnd() || (peek().kind != Token::Kind::Word && peek().kind != Token::Kind::String))
        fail("Wrong token type - expected string or word, " + found(*this));
    return next().text;
}

bool TokenStream::readSwitch() {
    if (!atEnd() && peek().kind == Token::Kind::Integer && (peek().integer == 0 || peek().integer == 1))
        return next().integer == 1;
    if (!atEnd() && peek().kind == Token::Kind::Word) {
        static const char* onWords[] = {"on", "yes", "true", "y", "t", "any"};
        static const char* offWords[] = {"off", "no", "false", "n", "f", "none"};
        const std::string& w = peek().text;
        for (const char* s : onWords)
            if (w == s) return ++pos_, true;
        for (const char* s : offWords)
            if (w == s) return ++pos_, false;
        fail(w + " is not a switch: expected one of on|off yes|no true|false y|n t|f none|any");
    }
    fail("Wrong token type - expected switch (on|off yes|no true|false y|n t|f none|any), " + found(*this));
}

Vector3 TokenStream::readVector() {
    if (atEnd() || !peek().isPunctuation('('))
        fail("Wrong token type - expected a vector ( x y z ), " + found(*this));
    ++pos_;
    Vector3 v;
    for (int i = 0; i < 3; ++i) v[i] = readScalar();
    readPunctuation(')');
    return v;
}

void TokenStream::readPunctuation(char c) {
    if (atEnd() || !peek().isPunctuation(c))
        fail(std::string("Wrong token type - expected '") + c + "', " + found(*this));
    ++pos_;
}

std::optional<Unit> TokenStream::unitAt() {
    if (atEnd() || peek().kind != Token::Kind::Dimensions) return std::nullopt;
    const SourceLocation at = whereToken();
    try {
        Unit u = parseUnit(peek().text);
        ++pos_;
        return u;
    } catch (const Error& e) {
        throw Error(e.message(), at);
    }
}

std::optional<Unit> TokenStream::readUnitIfPresent() { return unitAt(); }

Real TokenStream::convert(Real value, const std::optional<Unit>& unit, const Dimensions& dims,
                          const SourceLocation& at) const {
    if (!unit) return value;
    if (unit->dims != dims) {
        const std::string key = where_.entryPath.substr(where_.entryPath.rfind('/') + 1);
        std::string msg = "Entry '" + key + "' is given in [" + unit->text + "] of dimensions " +
                          unit->dims.toString() + ", but ";
        if (dims == Dimensions::none())
            msg += "a dimensionless number is expected: write the value without a unit (or with a "
                   "dimensionless one)";
        else
            msg += "dimensions " + dims.toString() + " are expected: give the value in a unit of those dimensions";
        throw Error(msg, at);
    }
    return value * unit->factor;
}

Real TokenStream::readScalar(const Dimensions& dims) {
    const SourceLocation at = atEnd() ? where_ : whereToken();
    std::optional<Unit> unit = unitAt();
    const Real v = readScalar();
    if (!unit) unit = unitAt();
    return convert(v, unit, dims, at);
}

Vector3 TokenStream::readVector(const Dimensions& dims) {
    const SourceLocation at = atEnd() ? where_ : whereToken();
    std::optional<Unit> unit = unitAt();
    Vector3 v = readVector();
    if (!unit) unit = unitAt();
    for (int i = 0; i < 3; ++i) v[i] = convert(v[i], unit, dims, at);
    return v;
}

std::vector<Real> TokenStream::readScalarList() {
    std::vector<Real> out;
    readList([&] { out.push_back(readScalar()); });
    return out;
}

std::vector<std::string> TokenStream::readWordList() {
    std::vector<std::string> out;
    readList([&] { out.push_back(readString()); });
    return out;
}

std::vector<Vector3> TokenStream::readVectorList() {
    std::vector<Vector3> out;
    readList([&] { out.push_back(readVector()); });
    return out;
}

void TokenStream::skipItem() {
    int depth = 0;
    do {
        const Token& t = next();
        if (t.isPunctuation('(') || t.isPunctuation('{')) ++depth;
        else if (t.isPunctuation(')') || t.isPunctuation('}')) --depth;
    } while (depth > 0);
}

void TokenStream::checkEnd() const {
    if (atEnd()) return;
    const std::size_t excess = tokens_.size() - pos_;
    const Token& t = tokens_[pos_];
    const std::string key = where_.entryPath.substr(where_.entryPath.rfind('/') + 1);
    std::string msg = "Entry '" + key + "' has " + std::to_string(excess) + " excess token" +
                      (excess > 1 ? "s" : "") + ", starting on line " + std::to_string(t.line) + " with " +
                      t.describe();
    if (!tokens_.empty() && t.line > tokens_.front().line)
        msg += " (is a ';' missing at the end of line " + std::to_string(tokens_[pos_ - (pos_ ? 1 : 0)].line) +
               "? Without it the next line is read as part of this entry)";
    throw Error(msg, whereToken());
}

}  // namespace era
