// SPDX-License-Identifier: GPL-3.0-or-later
// DictionaryLexer: OpenFOAM token rules (case-workflow.md 1.2; OpenFOAM ISstream.C).
#include "Dictionary.hpp"

#include <charconv>
#include <cctype>
#include <cstdlib>

namespace era {

namespace {
inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
inline bool isDigit(char c) { return c >= '0' && c <= '9'; }
inline bool isNumberChar(char c) { return isDigit(c) || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E'; }
/// Characters that end a word (besides an unbalanced ')').
inline bool endsWord(char c) {
    return isSpace(c) || c == '"' || c == '\'' || c == '/' || c == ';' || c == '{' || c == '}' || c == '$';
}
inline bool isPunctuationChar(char c) {
    switch (c) {
        case ';': case '(': case ')': case '{': case '}': case ':': case ',': case '=': case '+':
        case '*': case '/': case ']':
            return true;
        default:
            return false;
    }
}
}  // namespace

DictionaryLexer::DictionaryLexer(std::string_view text, std::string file, int firstLine, std::size_t offset)
    : text_(text), file_(std::move(file)), pos_(offset), line_(firstLine) {}

void DictionaryLexer::fail(const std::string& message, int line) const {
    throw Error(message, SourceLocation{file_, line, 0, {}});
}

void DictionaryLexer::skipSpaceAndComments() {
    const std::size_t n = text_.size();
    while (pos_ < n) {
        const char c = text_[pos_];
        if (isSpace(c)) {
            if (c == '\n') ++line_;
            ++pos_;
        } else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '/') {
            while (pos_ < n && text_[pos_] != '\n') ++pos_;
        } else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '*') {
            const int start = line_;
            pos_ += 2;
            while (true) {
                if (pos_ + 1 >= n) fail("Unterminated /* comment starting on line " + std::to_string(start), start);
                if (text_[pos_] == '*' && text_[pos_ + 1] == '/') {
                    pos_ += 2;
                    break;
                }
                if (text_[pos_] == '\n') ++line_;
                ++pos_;
            }
        } else {
            return;
        }
    }
}

void DictionaryLexer::readString(Token& t) {
    // Escapes as OpenFOAM reads them: \" -> ", backslash-newline -> newline, others kept.
    const std::size_t n = text_.size();
    const int start = line_;
    ++pos_;  // opening quote
    std::string& s = t.text;
    bool escaped = false;
    while (true) {
        if (pos_ >= n) fail("Unexpected EOF while reading string starting on line " + std::to_string(start), start);
        const char c = text_[pos_++];
        if (c == '"') {
            if (escaped) {
                s.back() = '"';
                escaped = false;
                continue;
            }
            break;
        }
        if (c == '\n') {
            if (!escaped) {
                fail("found '\\n' while reading string \"" + s.substr(0, 20) +
                         "...\" (a line break in a string must be escaped with '\\')",
                     line_);
            }
            ++line_;
            s.back() = '\n';
            escaped = false;
            continue;
        }
        s += c;
        escaped = (c == '\\') ? !escaped : false;
    }
    t.kind = Token::Kind::String;
}

void DictionaryLexer::readNumberOrMinus(Token& t) {
    const std::size_t n = text_.size();
    const std::size_t start = pos_;
    while (pos_ < n && isNumberChar(text_[pos_])) ++pos_;
    const std::string_view num = text_.substr(start, pos_ - start);
    if (num == "-") {
        t.kind = Token::Kind::Punctuation;
        t.punctuation = '-';
        t.text = "-";
        return;
    }
    t.text.assign(num);
    std::size_t i = (num[0] == '-') ? 1 : 0;
    bool integer = i < num.size();
    for (std::size_t k = i; k < num.size(); ++k) integer = integer && isDigit(num[k]);
    if (integer) {
        long long v = 0;
        const auto res = std::from_chars(num.data(), num.data() + num.size(), v);
        if (res.ec == std::errc() && res.ptr == num.data() + num.size()) {
            t.kind = Token::Kind::Integer;
            t.integer = v;
            t.number = static_cast<double>(v);
            return;
        }
    }
    char* end = nullptr;
    const double v = std::strtod(t.text.c_str(), &end);
    if (end != t.text.c_str() + t.text.size()) fail("Bad number '" + t.text + "'", line_);
    t.kind = Token::Kind::Float;
    t.number = v;
}

void DictionaryLexer::readWordChars(std::string& out, bool variable) {
    const std::size_t n = text_.size();
    const std::size_t start = pos_;
    int depth = 0;
    while (pos_ < n) {
        const char c = text_[pos_];
        if (c == '/' && variable) {
            ++pos_;
            continue;
        }
        if (endsWord(c)) break;
        if (c == '(') {
            ++depth;
        } else if (c == ')') {
            if (depth == 0) break;
            --depth;
        }
        ++pos_;
    }
    out.assign(text_.substr(start, pos_ - start));
    if (depth > 0)
        fail("Missing " + std::to_string(depth) + " closing ')' in '" + out +
                 "' (parentheses inside a word must balance)",
             line_);
}

bool DictionaryLexer::next(Token& t) {
    skipSpaceAndComments();
    t = Token();
    t.line = line_;
    const std::size_t n = text_.size();
    if (pos_ >= n) return false;
    const char c = text_[pos_];

    if (c == '"') {
        readString(t);
    } else if (c == '$') {
        ++pos_;
        t.kind = Token::Kind::Variable;
        if (pos_ < n && text_[pos_] == '{') {
            const std::size_t close = text_.find('}', pos_);
            if (close == std::string_view::npos) fail("Missing '}' after '${'", line_);
            t.text.assign(text_.substr(pos_ + 1, close - pos_ - 1));
            pos_ = close + 1;
        } else {
            readWordChars(t.text, true);
        }
        if (t.text.empty()) fail("A '$' must be followed by a variable name", line_);
    } else if (c == '#') {
        ++pos_;
        if (pos_ < n && text_[pos_] == '{') {
            const std::size_t close = text_.find("#}", pos_ + 1);
            if (close == std::string_view::npos)
                fail("Unterminated #{ verbatim text starting on line " + std::to_string(t.line), t.line);
            t.kind = Token::Kind::Verbatim;
            t.text.assign(text_.substr(pos_ + 1, close - pos_ - 1));
            for (char ch : t.text)
                if (ch == '\n') ++line_;
            pos_ = close + 2;
        } else {
            const std::size_t start = pos_;
            while (pos_ < n && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) ++pos_;
            if (pos_ == start) fail("A '#' must be followed by a directive name, e.g. #include", line_);
            t.kind = Token::Kind::Directive;
            t.text.assign(text_.substr(start, pos_ - start));
        }
    } else if (c == '[') {
        const std::size_t close = text_.find(']', pos_);
        if (close == std::string_view::npos) fail("Missing ']' after '['", line_);
        std::string_view inside = text_.substr(pos_ + 1, close - pos_ - 1);
        for (char ch : inside)
            if (ch == '\n') ++line_;
        std::size_t b = 0, e = inside.size();
        while (b < e && isSpace(inside[b])) ++b;
        while (e > b && isSpace(inside[e - 1])) --e;
        t.kind = Token::Kind::Dimensions;
        t.text.assign(inside.substr(b, e - b));
        pos_ = close + 1;
    } else if (isDigit(c) || c == '-' || c == '.') {
        readNumberOrMinus(t);
    } else if (isPunctuationChar(c)) {
        t.kind = Token::Kind::Punctuation;
        t.punctuation = c;
        t.text = std::string(1, c);
        ++pos_;
    } else if (c == '\'') {
        fail("Invalid character ''' (strings are quoted with \")", line_);
    } else {
        t.kind = Token::Kind::Word;
        readWordChars(t.text, false);
    }
    return true;
}

std::vector<Token> DictionaryLexer::tokenize(std::string_view text, const std::string& file, int line) {
    DictionaryLexer lex(text, file, line);
    std::vector<Token> out;
    Token t;
    while (lex.next(t)) out.push_back(std::move(t));
    return out;
}

}  // namespace era
