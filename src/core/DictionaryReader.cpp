// SPDX-License-Identifier: GPL-3.0-or-later
// DictionaryReader: entries, sub-dictionaries, duplicate-key modes, directives and `$` macros
// (case-workflow.md 1.3-1.7). Expansion happens while reading, as in OpenFOAM; the behaviour was
// checked against `foamDictionary -expand` of OpenFOAM v1912 (see tests/unit/core/data/golden).
#include "Dictionary.hpp"

#include "EtcFiles.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace era {

namespace {

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "/" + key; }

bool readWholeFile(const fs::path& file, std::string& out) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return false;
    if (file.extension() == ".gz") {
        gzFile gz = gzopen(file.c_str(), "rb");
        if (!gz) return false;
        char buf[1 << 16];
        int n;
        while ((n = gzread(gz, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
        gzclose(gz);
        return n == 0;
    }
    std::ifstream is(file, std::ios::binary);
    if (!is) return false;
    std::ostringstream ss;
    ss << is.rdbuf();
    out = ss.str();
    return true;
}

/// A file (or string) being read: its lexer plus pushed-back tokens.
struct Source {
    std::string text;  // owned text for files; the lexer views it
    std::string file;
    fs::path dir;      // directory for relative #include
    bool isInclude = false;
    DictionaryLexer lex;
    std::vector<Token> pushed;
    int lastLine = 0;
    const std::string* context = nullptr;  // entry path being read, for lexer errors

    Source(std::string textIn, std::string fileIn, fs::path dirIn, bool include)
        : text(std::move(textIn)), file(std::move(fileIn)), dir(std::move(dirIn)), isInclude(include),
          lex(std::string_view(text), file) {}
    /// View variant: `view` must outlive the Source.
    Source(std::string_view view, std::string fileIn, fs::path dirIn)
        : file(std::move(fileIn)), dir(std::move(dirIn)), lex(view, file) {}
    Source(const Source&) = delete;
    Source& operator=(const Source&) = delete;

    bool next(Token& t) {
        if (!pushed.empty()) {
            t = std::move(pushed.back());
            pushed.pop_back();
        } else {
            try {
                if (!lex.next(t)) return false;
            } catch (const Error& e) {
                if (!context || !e.where().entryPath.empty()) throw;
                SourceLocation where = e.where();
                where.entryPath = *context;
                throw Error(e.message(), where);
            }
        }
        lastLine = t.line;
        return true;
    }
    void push(Token t) { pushed.push_back(std::move(t)); }
};

/// #ifeq equality as OpenFOAM v1912 has it: numbers of the same kind and value (an integer never
/// equals a float: `#ifeq 1.0 1` is false), words and strings by their text.
bool sameToken(const Token& a, const Token& b) {
    if (a.isNumber() && b.isNumber()) return a.kind == b.kind && a.number == b.number;
    const bool aText = a.kind == Token::Kind::Word || a.kind == Token::Kind::String;
    const bool bText = b.kind == Token::Kind::Word || b.kind == Token::Kind::String;
    if (aText && bText) return a.text == b.text;
    if (a.kind != b.kind) return false;
    if (a.kind == Token::Kind::Punctuation) return a.punctuation == b.punctuation;
    return a.text == b.text;
}

const std::vector<std::string>& directiveNames() {
    static const std::vector<std::string> names = {"#include", "#includeIfPresent", "#sinclude", "#includeEtc",
                                                   "#remove",  "#inputMode",        "#ifeq",     "#else",
                                                   "#endif"};
    return names;
}

/// Why a directive that runs code is refused; empty if it is not one of those.
std::string refusal(const std::string& name) {
    if (name == "calc" || name == "codeStream")
        return "#" + name +
               " is not supported by eraSPH: OpenFOAM compiles it as C++ code at read time (it needs a compiler "
               "and wmake, is slow, and refuses to run as root). Write the value itself, or refer to another "
               "entry with $var";
    if (name == "eval")
        return "#eval is not supported by eraSPH: it evaluates an expression at read time, and eraSPH "
               "dictionaries hold plain values. Write the value itself, or refer to another entry with $var";
    if (name == "includeFunc" || name == "includeFuncs")
        return "#" + name +
               " is not supported by eraSPH: it pulls an OpenFOAM function-object template from OpenFOAM's "
               "etc/caseDicts/postProcessing. Write the function object's dictionary in full, or "
               "#includeEtc one of eraSPH's etc/caseDicts files";
    return {};
}

}  // namespace

class DictionaryReader {
public:
    explicit DictionaryReader(const DictionaryReadOptions& options) : options_(options) {}

    Dictionary readTop(Source& src, const std::string& path) {
        src.context = &context_;
        context_ = path;
        Dictionary top(path, src.file);
        Token first;
        if (src.next(first)) {
            top.startLine_ = first.line;
            src.push(first);
        }
        readEntries(top, src, false, 0, {});
        top.endLine_ = std::max(top.startLine_, src.lastLine);
        return top;
    }

    Dictionary readHeaderOnly(Source& src, const std::string& name) {
        src.context = &context_;
        context_ = name;
        Token t;
        if (!src.next(t) || t.kind != Token::Kind::Word || t.text != "FoamFile")
            throw Error("problem while reading header: expected 'FoamFile { ... }' before the data, found " +
                            (src.lastLine ? t.describe() : std::string("end of file")),
                        SourceLocation{name, t.line, 0, name});
        Token brace;
        if (!src.next(brace) || !brace.isPunctuation('{'))
            throw Error("problem while reading header: expected '{' after FoamFile",
                        SourceLocation{name, t.line, 0, name});
        Dictionary header(join(name, "FoamFile"), name);
        header.startLine_ = t.line;
        readEntries(header, src, true, t.line, "FoamFile");
        return header;
    }

private:
    enum class Mode { merge, overwrite, protect, warn, error };
    struct Conditional {
        int line;
        std::string file;
    };

    const DictionaryReadOptions& options_;
    Mode mode_ = Mode::merge;
    int includeDepth_ = 0;
    std::vector<Conditional> conditionals_;
    std::string context_;  // entry path being read (named by lexer errors)

    SourceLocation at(const Source& src, int line, const std::string& entryPath) const {
        return SourceLocation{src.file, line, 0, entryPath};
    }

    // ---- Dictionaries ----------------------------------------------------------------------

    /// Entries until EOF (braced = false) or the closing '}' of a sub-dictionary.
    void readEntries(Dictionary& dict, Source& src, bool braced, int openLine, const std::string& key) {
        const std::size_t conditionalDepth = conditionals_.size();
        Token t;
        while (true) {
            context_ = dict.path_;
            if (!src.next(t)) {
                if (braced)
                    throw Error("Unexpected EOF while reading dictionary entry: the sub-dictionary '" + key +
                                    "' opened on line " + std::to_string(openLine) + " is not closed with '}'",
                                at(src, src.lex.line(), dict.path_));
                break;
            }
            if (t.isPunctuation('}')) {
                if (braced) {
                    dict.endLine_ = t.line;
                    break;
                }
                throw Error("Unexpected '}' while reading dictionary entry", at(src, t.line, dict.path_));
            }
            if (t.isPunctuation(';')) continue;  // empty statement, ignored as OpenFOAM does
            readEntry(dict, src, t, !braced);
        }
        if (conditionals_.size() > conditionalDepth) {
            const Conditional c = conditionals_.back();
            conditionals_.resize(conditionalDepth);
            throw Error("Missing #endif for the #ifeq on line " + std::to_string(c.line),
                        SourceLocation{c.file, c.line, 0, dict.path_});
        }
    }

    void readEntry(Dictionary& dict, Source& src, const Token& t, bool sourceTop) {
        switch (t.kind) {
            case Token::Kind::Directive: directive(dict, src, t); return;
            case Token::Kind::Variable: keywordVariable(dict, src, t); return;
            case Token::Kind::Word:
            case Token::Kind::String: break;
            default:
                throw Error("ill defined entry: expected a keyword, found " + t.describe(),
                            at(src, t.line, dict.path_));
        }
        const std::string key = t.text;
        const bool pattern = t.kind == Token::Kind::String;
        const std::string entryPath = join(dict.path_, key);
        context_ = entryPath;
        Token v;
        if (!src.next(v))
            throw Error("ill defined primitiveEntry starting at keyword '" + key + "' on line " +
                            std::to_string(t.line) + " and ending at line " + std::to_string(src.lex.line()) +
                            " (is the ';' at the end missing?)",
                        at(src, t.line, entryPath));
        if (v.isPunctuation('{')) {
            auto child = std::make_unique<Dictionary>(entryPath, src.file);
            child->parent_ = &dict;
            child->startLine_ = t.line;
            readEntries(*child, src, true, v.line, key);
            if (sourceTop && src.isInclude && key == "FoamFile") return;  // header of an included file
            insert(dict, Entry(key, std::move(child), pattern), src, t.line);
            return;
        }
        src.push(std::move(v));
        std::unique_ptr<Dictionary> copied;
        std::vector<Token> tokens = readPrimitive(dict, src, key, t.line, entryPath, copied);
        if (copied) {
            insert(dict, Entry(key, std::move(copied), pattern), src, t.line);
        } else {
            insert(dict, Entry(key, std::move(tokens), SourceLocation{src.file, t.line, 0, entryPath}, pattern), src,
                   t.line);
        }
    }

    /// Tokens up to the ';' at depth 0, with `$` variables expanded. A value that is only a `$var`
    /// naming a dictionary gives a copy of that dictionary in `copied`.
    std::vector<Token> readPrimitive(Dictionary& dict, Source& src, const std::string& key, int keyLine,
                                     const std::string& entryPath, std::unique_ptr<Dictionary>& copied) {
        std::vector<Token> tokens;
        int depth = 0;
        Token t;
        while (true) {
            if (!src.next(t))
                throw Error("ill defined primitiveEntry starting at keyword '" + key + "' on line " +
                                std::to_string(keyLine) + " and ending at line " + std::to_string(src.lex.line()) +
                                (depth > 0 ? " (" + std::to_string(depth) + " unclosed '(' or '{')"
                                           : std::string(" (is the ';' at the end missing?)")),
                            at(src, src.lex.line(), entryPath));
            if (t.kind == Token::Kind::Punctuation) {
                const char c = t.punctuation;
                if (c == ';' && depth == 0) break;
                if (c == '(' || c == '{') ++depth;
                if (c == ')' || c == '}') {
                    if (depth == 0)
                        throw Error("ill defined primitiveEntry starting at keyword '" + key + "' on line " +
                                        std::to_string(keyLine) + ": unexpected '" + std::string(1, c) +
                                        "' on line " + std::to_string(t.line) +
                                        (c == '}' ? " (too many closing '}': was a ';' forgotten?)" : ""),
                                    at(src, t.line, entryPath));
                    --depth;
                }
            } else if (t.kind == Token::Kind::Variable) {
                const Entry* e = resolve(dict, t.text);
                if (e && e->dict_) {
                    Token after;
                    const bool alone = tokens.empty() && src.next(after) && after.isPunctuation(';');
                    if (alone) {
                        copied = copyOf(*e->dict_);
                        markUsed(*e);
                        return {};
                    }
                    throw Error("'$" + t.text +
                                    "' names a dictionary, which can only be copied whole: write 'key $" + t.text +
                                    ";' or '$" + t.text + ";' inside a dictionary",
                                at(src, t.line, entryPath));
                }
                if (e) {
                    markUsed(*e);
                    tokens.insert(tokens.end(), e->tokens_.begin(), e->tokens_.end());
                } else {
                    std::vector<Token> env = environment(dict, src, t, entryPath);
                    tokens.insert(tokens.end(), env.begin(), env.end());
                }
                continue;
            } else if (t.kind == Token::Kind::Directive) {
                const std::string why = refusal(t.text);
                if (!why.empty()) throw Error(why, at(src, t.line, entryPath));
                throw Error("Directive #" + t.text + " is not allowed inside the value of entry '" + key + "'",
                            at(src, t.line, entryPath));
            }
            tokens.push_back(std::move(t));
        }
        return tokens;
    }

    // ---- Duplicate keys --------------------------------------------------------------------

    static void mergeInto(Dictionary& into, Dictionary& from) {
        for (auto& e : from.entries_) {
            Entry* old = into.findLocal(e.keyword_);
            if (old && old->dict_ && e.dict_) {
                mergeInto(*old->dict_, *e.dict_);
            } else if (old) {
                *old = std::move(e);
                into.adopt(*old);
            } else {
                into.entries_.push_back(std::move(e));
                into.adopt(into.entries_.back());
            }
        }
    }

    void insert(Dictionary& dict, Entry&& e, const Source& src, int line) {
        Entry* old = dict.findLocal(e.keyword_);
        if (!old) {
            dict.entries_.push_back(std::move(e));
            dict.adopt(dict.entries_.back());
            return;
        }
        switch (mode_) {
            case Mode::merge:
                if (old->dict_ && e.dict_) {
                    mergeInto(*old->dict_, *e.dict_);
                    return;
                }
                [[fallthrough]];
            case Mode::overwrite:
                *old = std::move(e);
                dict.adopt(*old);
                return;
            case Mode::protect: return;
            case Mode::warn:
                warning("Attempt to add entry " + e.keyword_ + " which already exists in dictionary \"" + dict.path_ +
                            "\" (#inputMode warn): the first one, from line " + std::to_string(old->where().line) +
                            ", is kept",
                        at(src, line, join(dict.path_, e.keyword_)));
                return;
            case Mode::error:
                throw Error("duplicate entry: " + e.keyword_ + " (first given on line " +
                                std::to_string(old->where().line) + "; #inputMode error forbids repeating it)",
                            at(src, line, join(dict.path_, e.keyword_)));
        }
    }

    // ---- Macros ----------------------------------------------------------------------------

    /// Macro lookup. As in OpenFOAM v1912, a `$name` in a value matches keywords literally
    /// (`"inl.*" 5; x $inlet;` is an undefined variable), while `$name;` in keyword position
    /// also matches patterns (`"(U|k)" {...} UFinal { $U; }` copies the pattern's dictionary).
    static const Entry* findNoMark(const Dictionary* d, const std::string& key, bool patterns) {
        if (const Entry* e = d->findLocal(key)) return e;
        if (!patterns) return nullptr;
        for (auto it = d->entries_.rbegin(); it != d->entries_.rend(); ++it) {
            if (!it->pattern_) continue;
            try {
                if (std::regex_match(key, std::regex(it->keyword_, std::regex::extended))) return &*it;
            } catch (const std::regex_error&) {
            }
        }
        return nullptr;
    }

    static const Entry* findRecursive(const Dictionary* d, const std::string& key, bool patterns) {
        for (; d; d = d->parent_)
            if (const Entry* e = findNoMark(d, key, patterns)) return e;
        return nullptr;
    }

    /// `a/b/c`, `../x`, `./x`: the first name in `d` itself (not its parents), as OpenFOAM does.
    static const Entry* findSlashPath(const Dictionary* d, const std::string& path, bool patterns) {
        std::size_t pos = 0;
        while (d && pos <= path.size()) {
            std::size_t slash = path.find('/', pos);
            if (slash == std::string::npos) slash = path.size();
            const std::string part = path.substr(pos, slash - pos);
            const bool last = slash >= path.size();
            pos = slash + 1;
            if (part.empty() || part == ".") {
                if (last) return nullptr;
                continue;
            }
            if (part == "..") {
                d = d->parent_;
                if (last) return nullptr;
                continue;
            }
            const Entry* e = findNoMark(d, part, patterns);
            if (!e || last) return e;
            d = e->dict_.get();
        }
        return nullptr;
    }

    /// Old `.` scoping: `fluid.rho`, `..x` (parent).
    static const Entry* findDotPath(const Dictionary* d, const std::string& name, bool patterns) {
        std::size_t pos = 0;
        bool recursive = true;
        if (name[0] == '.') {
            recursive = false;
            while (pos < name.size() && name[pos] == '.') ++pos;
            for (std::size_t up = 1; up < pos && d; ++up) d = d->parent_;
        }
        while (d && pos < name.size()) {
            std::size_t dot = name.find('.', pos);
            if (dot == std::string::npos) dot = name.size();
            const std::string part = name.substr(pos, dot - pos);
            const Entry* e = recursive ? findRecursive(d, part, patterns) : findNoMark(d, part, patterns);
            recursive = false;
            if (!e || dot >= name.size()) return e;
            d = e->dict_.get();
            pos = dot + 1;
        }
        return nullptr;
    }

    static const Entry* resolve(const Dictionary& scope, const std::string& name, bool patterns = false) {
        if (name.empty()) return nullptr;
        if (name[0] == ':') {
            const Dictionary* top = &scope;
            while (top->parent_) top = top->parent_;
            const std::string rest = name.substr(1);
            return rest.find('/') != std::string::npos ? findSlashPath(top, rest, patterns)
                                                       : findDotPath(top, rest, patterns);
        }
        if (name.find('/') != std::string::npos) return findSlashPath(&scope, name, patterns);
        if (const Entry* e = findRecursive(&scope, name, patterns)) return e;
        if (name.find('.') != std::string::npos) return findDotPath(&scope, name, patterns);
        return nullptr;
    }

    /// OpenFOAM's message, with a suggestion when a known name is close.
    Error undefinedVariable(const Dictionary& scope, const Source& src, const Token& var,
                            const std::string& entryPath) const {
        std::vector<std::string> known;
        for (const Dictionary* d = &scope; d; d = d->parent_)
            for (const auto& e : d->entries_) known.push_back(e.keyword_);
        const std::string near = closestMatch(var.text, known);
        return Error("Illegal dictionary entry or environment variable name \"" + var.text + "\"" +
                         (near.empty() ? std::string() : " (did you mean '" + near + "'?)") +
                         "\nKnown dictionary entries: " + joinChoices(scope.keys()),
                     at(src, var.line, entryPath));
    }

    std::vector<Token> environment(const Dictionary& scope, const Source& src, const Token& var,
                                   const std::string& entryPath) const {
        const char* value = options_.expandEnvironment ? std::getenv(var.text.c_str()) : nullptr;
        if (!value) throw undefinedVariable(scope, src, var, entryPath);
        std::vector<Token> tokens = DictionaryLexer::tokenize(value, src.file, var.line);
        for (auto& tk : tokens) tk.line = var.line;
        return tokens;
    }

    static void clearUsed(Dictionary& d) {
        for (auto& e : d.entries_) {
            e.used_ = false;
            if (e.dict_) clearUsed(*e.dict_);
        }
        d.queried_.clear();
    }

    static void markUsed(const Entry& e) {
        e.used_ = true;
        if (e.dict_) e.dict_->markAllUsed();
    }

    static std::unique_ptr<Dictionary> copyOf(const Dictionary& d) {
        auto c = std::make_unique<Dictionary>(d);
        clearUsed(*c);
        return c;
    }

    /// `$dict;` in keyword position: copy all entries of that dictionary here.
    void keywordVariable(Dictionary& dict, Source& src, const Token& t) {
        const Entry* e = resolve(dict, t.text, true);
        if (!e) throw undefinedVariable(dict, src, t, dict.path_);
        if (!e->dict_)
            throw Error("'$" + t.text + ";' inside a dictionary copies the entries of a dictionary, but '" + t.text +
                            "' is a primitive entry (write 'key $" + t.text + ";' to use its value)",
                        at(src, t.line, dict.path_));
        std::unique_ptr<Dictionary> copy = copyOf(*e->dict_);
        markUsed(*e);
        for (auto& ce : copy->entries_) insert(dict, std::move(ce), src, t.line);
        Token semi;
        if (src.next(semi) && !semi.isPunctuation(';')) src.push(std::move(semi));
    }

    /// `$name` and `${name}` in an include file name: dictionary entries, then environment.
    std::string expandName(const Dictionary& dict, const std::string& in) const {
        std::string out;
        std::size_t i = 0;
        if (in.rfind("~/", 0) == 0) {
            const char* home = std::getenv("HOME");
            out = home ? home : "";
            i = 1;
        }
        while (i < in.size()) {
            if (in[i] != '$') {
                out += in[i++];
                continue;
            }
            std::string name;
            if (i + 1 < in.size() && in[i + 1] == '{') {
                const std::size_t close = in.find('}', i + 2);
                if (close == std::string::npos) {
                    out += in.substr(i);
                    break;
                }
                name = in.substr(i + 2, close - i - 2);
                i = close + 1;
            } else {
                std::size_t j = i + 1;
                while (j < in.size() && (std::isalnum(static_cast<unsigned char>(in[j])) || in[j] == '_')) ++j;
                name = in.substr(i + 1, j - i - 1);
                i = j;
            }
            if (const Entry* e = resolve(dict, name); e && !e->dict_) {
                for (std::size_t k = 0; k < e->tokens_.size(); ++k)
                    out += (k ? " " : "") + (e->tokens_[k].kind == Token::Kind::String ? e->tokens_[k].text
                                                                                        : e->tokens_[k].toString());
            } else if (const char* v = options_.expandEnvironment ? std::getenv(name.c_str()) : nullptr) {
                out += v;
            }
        }
        return out;
    }

    // ---- Directives ------------------------------------------------------------------------

    std::string fileArgument(Source& src, const Token& directive, const Dictionary& dict) {
        Token f;
        if (!src.next(f) || (f.kind != Token::Kind::String && f.kind != Token::Kind::Word))
            throw Error("#" + directive.text + " expects a file name in quotes, e.g. #" + directive.text +
                            " \"file\"",
                        at(src, directive.line, dict.path_));
        return expandName(dict, f.text);
    }

    void includeFile(Dictionary& dict, const fs::path& file, const Source& from, int line) {
        if (++includeDepth_ > 64) {
            includeDepth_ = 0;
            throw Error("#include nesting deeper than 64 (does a file include itself?)", at(from, line, dict.path_));
        }
        std::string text;
        if (!readWholeFile(file, text))
            throw Error("Cannot read include file \"" + file.string() + "\"", at(from, line, dict.path_));
        Source inc(std::move(text), file.string(), file.parent_path(), true);
        inc.context = &context_;
        readEntries(dict, inc, false, 0, {});
        --includeDepth_;
    }

    void directive(Dictionary& dict, Source& src, const Token& t) {
        const std::string& name = t.text;
        if (const std::string why = refusal(name); !why.empty()) throw Error(why, at(src, t.line, dict.path_));

        if (name == "include" || name == "includeIfPresent" || name == "sinclude") {
            const std::string arg = fileArgument(src, t, dict);
            fs::path file(arg);
            if (file.is_relative()) file = src.dir / file;
            std::error_code ec;
            if (!fs::exists(file, ec)) {
                if (name != "include") return;
                throw Error("Cannot open include file \"" + file.string() + "\" while reading dictionary \"" +
                                dict.path_ + "\"",
                            at(src, t.line, dict.path_));
            }
            includeFile(dict, file, src, t.line);
        } else if (name == "includeEtc") {
            const std::string arg = fileArgument(src, t, dict);
            const std::vector<fs::path> dirs = options_.etcDirs.empty() ? etcSearchPath() : options_.etcDirs;
            const std::optional<fs::path> file = findEtcFile(arg, dirs);
            if (!file) {
                std::string searched;
                for (const auto& d : dirs) searched += (searched.empty() ? "" : ", ") + d.string();
                throw Error("Cannot open etc file \"" + arg + "\" while reading dictionary \"" + dict.path_ +
                                "\" (searched: " + (searched.empty() ? std::string("nothing") : searched) + ")",
                            at(src, t.line, dict.path_));
            }
            includeFile(dict, *file, src, t.line);
        } else if (name == "remove") {
            removeEntries(dict, src, t);
        } else if (name == "inputMode") {
            Token m;
            if (!src.next(m) || m.kind != Token::Kind::Word)
                throw Error("#inputMode expects one of merge overwrite protect warn error default",
                            at(src, t.line, dict.path_));
            if (m.text == "merge" || m.text == "default") mode_ = Mode::merge;
            else if (m.text == "overwrite") mode_ = Mode::overwrite;
            else if (m.text == "protect") mode_ = Mode::protect;
            else if (m.text == "warn") mode_ = Mode::warn;
            else if (m.text == "error") mode_ = Mode::error;
            else
                throw Error(m.text + " is not in enumeration: " +
                                joinChoices({"merge", "overwrite", "protect", "warn", "error", "default"}),
                            at(src, m.line, dict.path_));
        } else if (name == "ifeq") {
            const std::vector<Token> a = conditionArgument(dict, src, t);
            const std::vector<Token> b = conditionArgument(dict, src, t);
            bool equal = a.size() == b.size();
            for (std::size_t i = 0; equal && i < a.size(); ++i) equal = sameToken(a[i], b[i]);
            conditionals_.push_back({t.line, src.file});
            if (!equal) {
                // skip to #else (then read that branch) or #endif
                if (skipBranch(src, true, dict.path_) == "endif") conditionals_.pop_back();
            }
        } else if (name == "else") {
            if (conditionals_.empty()) throw Error("#else without #ifeq", at(src, t.line, dict.path_));
            skipBranch(src, false, dict.path_);
            conditionals_.pop_back();
        } else if (name == "endif") {
            if (conditionals_.empty()) throw Error("#endif without #ifeq", at(src, t.line, dict.path_));
            conditionals_.pop_back();
        } else {
            throw Error("Unknown directive #" + name + "\nValid directives: " + joinChoices(directiveNames()),
                        at(src, t.line, dict.path_));
        }
    }

    /// Skip tokens of a branch not taken; returns "else" or "endif" (the directive that ended it).
    std::string skipBranch(Source& src, bool allowElse, const std::string& path) {
        const Conditional open = conditionals_.back();
        int depth = 0;
        Token t;
        while (src.next(t)) {
            if (t.kind != Token::Kind::Directive) continue;
            if (t.text == "ifeq" || t.text == "if") {
                ++depth;
            } else if (t.text == "endif") {
                if (depth == 0) return "endif";
                --depth;
            } else if (t.text == "else" && depth == 0) {
                if (allowElse) return "else";
                throw Error("#else after #else in the #ifeq of line " + std::to_string(open.line),
                            at(src, t.line, path));
            }
        }
        throw Error("Missing #endif for the #ifeq on line " + std::to_string(open.line),
                    SourceLocation{open.file, open.line, 0, path});
    }

    std::vector<Token> conditionArgument(const Dictionary& dict, Source& src, const Token& directive) {
        Token a;
        if (!src.next(a) || a.kind == Token::Kind::Directive || a.kind == Token::Kind::Punctuation)
            throw Error("#ifeq expects two values to compare, e.g. #ifeq $type solid", at(src, directive.line, dict.path_));
        if (a.kind != Token::Kind::Variable) return {a};
        if (const Entry* e = resolve(dict, a.text)) {
            markUsed(*e);
            if (e->dict_)
                throw Error("#ifeq cannot compare the dictionary '" + a.text + "'", at(src, a.line, dict.path_));
            return e->tokens_;
        }
        return environment(dict, src, a, dict.path_);
    }

    void removeEntries(Dictionary& dict, Source& src, const Token& directive) {
        std::vector<Token> args;
        Token t;
        if (!src.next(t)) throw Error("#remove expects a keyword or a list (a b)", at(src, directive.line, dict.path_));
        if (t.isPunctuation('(')) {
            while (src.next(t) && !t.isPunctuation(')')) args.push_back(t);
            if (!t.isPunctuation(')')) throw Error("#remove: missing ')'", at(src, directive.line, dict.path_));
        } else {
            args.push_back(t);
        }
        for (const Token& a : args) {
            if (a.kind == Token::Kind::Word) {
                dict.remove(a.text);
            } else if (a.kind == Token::Kind::String) {
                std::regex re;
                try {
                    re = std::regex(a.text, std::regex::extended);
                } catch (const std::regex_error& err) {
                    throw Error("#remove: invalid regular expression \"" + a.text + "\": " + err.what(),
                                at(src, a.line, dict.path_));
                }
                auto& v = dict.entries_;
                v.erase(std::remove_if(v.begin(), v.end(),
                                       [&](const Entry& e) { return std::regex_match(e.keyword_, re); }),
                        v.end());
            } else {
                throw Error("#remove expects keywords, found " + a.describe(), at(src, a.line, dict.path_));
            }
        }
    }
};

// ---- Dictionary entry points -------------------------------------------------------------------

Dictionary Dictionary::readFile(const fs::path& file, const DictionaryReadOptions& options) {
    std::string text;
    fs::path actual = file;
    if (!readWholeFile(actual, text)) {
        actual = fs::path(file.string() + ".gz");
        if (!readWholeFile(actual, text)) throw Error("cannot find file \"" + file.string() + "\"", SourceLocation{file.string(), 0, 0, {}});
    }
    std::string path = file.string();
    if (!options.caseDir.empty()) {
        std::error_code ec;
        const fs::path rel = fs::weakly_canonical(file, ec).lexically_relative(fs::weakly_canonical(options.caseDir, ec));
        if (!rel.empty() && rel.native().rfind("..", 0) != 0) path = rel.generic_string();
    }
    Source src(std::move(text), actual.string(), actual.has_parent_path() ? actual.parent_path() : fs::path("."), false);
    DictionaryReader reader(options);
    return reader.readTop(src, path);
}

Dictionary Dictionary::readString(std::string_view text, const std::string& name, const DictionaryReadOptions& options) {
    fs::path dir;
    if (!name.empty() && name[0] != '<') dir = fs::path(name).parent_path();
    if (dir.empty()) dir = options.caseDir.empty() ? fs::path(".") : options.caseDir;
    Source src(text, name, dir);
    DictionaryReader reader(options);
    return reader.readTop(src, name);
}

Dictionary Dictionary::readHeader(std::string_view text, const std::string& name, std::size_t& bodyOffset,
                                  int& bodyLine) {
    Source src(text, name, fs::path(name).parent_path());
    DictionaryReadOptions options;
    DictionaryReader reader(options);
    Dictionary header = reader.readHeaderOnly(src, name);
    bodyOffset = src.lex.offset();
    bodyLine = src.lex.line();
    return header;
}

}  // namespace era
