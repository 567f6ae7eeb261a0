// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Parser of the list that follows the FoamFile header of a field file (used by
///   ParticleFieldIO; case-workflow.md section 1.4), from text in memory. Ascii: an optional
///   `List<T>` prefix and count, then `( v v ... )` or the uniform `N{v}`; scalars and labels as
///   numbers, vectors and tensors as `(x y z)` / `(xx xy ... zz)`; C and C++ comments anywhere.
///   Numbers are read with std::from_chars, without allocation. Binary: only the ascii count and
///   '(' are parsed here (`openBinary`), the raw bytes go through FoamBinaryDecoder, and
///   `closeBinary` checks the ')' after them.
///
///   Values go to a ValueSink in runs of at most `foamRunLength` whole values. Components marked
///   as padding (the unused components of a D < 3 value) must be zero. Every error names the
///   file, the line and `what` ("field 'rho' of set 'plate'").
///
/// Usage
///   FoamListReader reader(text, bodyOffset, bodyLine, file, FieldType::Vector, padding, what);
///   reader.readAscii(set.size(), sink);

#include "core/Error.hpp"
#include "particles/ParticleStore.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace era {

/// Components of one value on disk: 1, 3 for vectors, 9 for tensors (always 3D on disk).
int foamComponents(FieldType type);
/// "x" .. "z" for vectors, "xx" .. "zz" for tensors (row-major index k).
std::string foamComponentName(FieldType type, int k);

/// Values per run handed to a sink (small enough to stay in cache, large enough to amortise).
constexpr std::size_t foamRunLength = 4096;

/// Receives parsed values in file order, in runs of whole values (`foamComponents` each).
class ValueSink {
public:
    virtual ~ValueSink() = default;
    /// `count` values (`count * components` doubles), the first being value number `first`.
    virtual void reals(std::size_t first, const double* v, std::size_t count) = 0;
    virtual void labels(std::size_t first, const std::int64_t* v, std::size_t count) = 0;
};

class FoamListReader {
public:
    /// `text` must outlive the reader; parsing starts at `offset`, which is on line `line`.
    /// `padding[k]` marks component k as one that must be zero.
    FoamListReader(std::string_view text, std::size_t offset, int line, std::string file, FieldType type,
                   std::vector<char> padding, std::string what);

    /// A whole ascii list of `expected` values (its count, if present, must agree).
    void readAscii(Index expected, ValueSink& sink);

    /// The count (checked against `expected`) and the '(' of a binary list. Returns the count;
    /// `offset()` is then the byte offset of the first raw byte. `bare` is set for OpenFOAM's
    /// empty binary list, a count of 0 with no parentheses.
    Index openBinary(Index expected, bool& bare);
    /// At the byte after the raw values: the closing ')' and nothing after it but comments.
    void closeBinary(Index count, std::size_t bytes);

    std::size_t offset() const { return static_cast<std::size_t>(p_ - begin_); }
    int line() const { return line_; }

    [[noreturn]] void fail(const std::string& message) const { failAt(message, line_); }
    [[noreturn]] void failAt(const std::string& message, int line) const;

private:
    void skipSpace();                            ///< whitespace and comments, counting lines
    std::string tokenAt(const char* from) const; ///< the token at `from`, for messages
    void expect(char c, const char* context);
    double readReal(Index item, int k);          ///< component k of value `item`
    std::int64_t readLabel();
    [[noreturn]] void outOfPlane(Index item, int k, double v) const;
    void readItem(Index item);                   ///< one value into the run buffers
    void flush(ValueSink& sink);                 ///< hand the buffered run to the sink
    void checkCount(Index count, Index expected, int line) const;
    Index readCount();                           ///< optional `List<T>` and count; -1 if absent
    void checkRest();                            ///< only comments may follow the list

    const char* begin_;
    const char* p_;
    const char* end_;
    int line_;
    std::string file_;
    FieldType type_;
    int ncomp_;
    std::vector<char> padding_;
    std::string what_;
    std::vector<double> reals_;
    std::vector<std::int64_t> labels_;
    std::size_t flushed_ = 0;
};

}  // namespace era
