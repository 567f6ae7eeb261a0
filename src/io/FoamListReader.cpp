// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/FoamListReader.hpp"

#include <charconv>
#include <cstdlib>
#include <system_error>

namespace era {

namespace {

bool isDelimiter(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '(' || c == ')' || c == '{' || c == '}' ||
           c == ';' || c == '/' || c == '\f' || c == '\v';
}

}  // namespace

int foamComponents(FieldType type) {
    switch (type) {
        case FieldType::Vector: return 3;
        case FieldType::Tensor: return 9;
        default: return 1;
    }
}

std::string foamComponentName(FieldType type, int k) {
    static const char* xyz[] = {"x", "y", "z"};
    if (type == FieldType::Vector) return xyz[k];
    if (type == FieldType::Tensor) return std::string(xyz[k / 3]) + xyz[k % 3];
    return "0";
}

FoamListReader::FoamListReader(std::string_view text, std::size_t offset, int line, std::string file, FieldType type,
                               std::vector<char> padding, std::string what)
    : begin_(text.data()), p_(text.data() + offset), end_(text.data() + text.size()), line_(line),
      file_(std::move(file)), type_(type), ncomp_(foamComponents(type)), padding_(std::move(padding)),
      what_(std::move(what)) {}

void FoamListReader::failAt(const std::string& message, int line) const {
    SourceLocation where;
    where.file = file_;
    where.line = line;
    throw Error(message + " in " + what_, where);
}

void FoamListReader::skipSpace() {
    while (p_ < end_) {
        const char c = *p_;
        if (c == '\n') {
            ++line_;
            ++p_;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++p_;
        } else if (c == '/' && p_ + 1 < end_ && p_[1] == '/') {
            while (p_ < end_ && *p_ != '\n') ++p_;
        } else if (c == '/' && p_ + 1 < end_ && p_[1] == '*') {
            p_ += 2;
            while (p_ < end_ && !(*p_ == '*' && p_ + 1 < end_ && p_[1] == '/')) {
                if (*p_ == '\n') ++line_;
                ++p_;
            }
            p_ = p_ < end_ ? p_ + 2 : end_;
        } else {
            break;
        }
    }
}

std::string FoamListReader::tokenAt(const char* from) const {
    if (from >= end_) return "end of file";
    if (*from == '(' || *from == ')' || *from == '{' || *from == '}' || *from == ';')
        return std::string("punctuation '") + *from + "'";
    const char* e = from;
    while (e < end_ && !isDelimiter(*e) && e - from < 40) ++e;
    std::string token(from, e);
    bool binary = false;
    for (char& c : token)
        if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?', binary = true;
    return "'" + token + "'" + (binary ? " (binary data: does the header say 'format binary;'?)" : "");
}

void FoamListReader::expect(char c, const char* context) {
    skipSpace();
    if (p_ >= end_) fail(str() << "truncated file: unexpected end of file, expected '" << c << "' " << context);
    if (*p_ != c) fail(str() << "expected '" << c << "' " << context << ", found " << tokenAt(p_));
    ++p_;
}

double FoamListReader::readReal(Index item, int k) {
    skipSpace();
    if (p_ >= end_) fail(str() << "truncated file: unexpected end of file while reading value " << item);
    const char* start = p_;
    if (*p_ == '+') ++p_;
    double v = 0;
    const auto r = std::from_chars(p_, end_, v);
    if (r.ec == std::errc::result_out_of_range) {
        // from_chars refuses what underflows or overflows; strtod rounds it (to 0 or inf).
        char* e = nullptr;
        v = std::strtod(p_, &e);
        if (e != r.ptr) fail(str() << "expected a number, found " << tokenAt(start));
    } else if (r.ec != std::errc()) {
        fail(str() << "expected a number, found " << tokenAt(start));
    }
    if (r.ptr < end_ && !isDelimiter(*r.ptr)) fail(str() << "expected a number, found " << tokenAt(start));
    p_ = r.ptr;
    if (padding_[static_cast<std::size_t>(k)] && v != 0) outOfPlane(item, k, v);
    return v;
}

std::int64_t FoamListReader::readLabel() {
    skipSpace();
    if (p_ >= end_) fail("truncated file: unexpected end of file while reading a label");
    const char* start = p_;
    if (*p_ == '+') ++p_;
    std::int64_t v = 0;
    const auto r = std::from_chars(p_, end_, v);
    if (r.ec != std::errc() || (r.ptr < end_ && !isDelimiter(*r.ptr)))
        fail(str() << "expected an integer label, found " << tokenAt(start));
    p_ = r.ptr;
    return v;
}

void FoamListReader::outOfPlane(Index item, int k, double v) const {
    fail(str() << "particle " << item << " has a non-zero " << foamComponentName(type_, k) << " component (" << v
               << "): the particle is out of plane; the case has fewer than 3 dimensions and unused "
                  "components must be zero");
}

void FoamListReader::readItem(Index item) {
    if (type_ == FieldType::Label) {
        labels_.push_back(readLabel());
    } else if (ncomp_ == 1) {
        reals_.push_back(readReal(item, 0));
    } else {
        expect('(', "at the start of a value");
        for (int k = 0; k < ncomp_; ++k) reals_.push_back(readReal(item, k));
        expect(')', "at the end of a value");
    }
}

void FoamListReader::flush(ValueSink& sink) {
    const std::size_t n = type_ == FieldType::Label ? labels_.size() : reals_.size() / ncomp_;
    if (n == 0) return;
    if (type_ == FieldType::Label)
        sink.labels(flushed_, labels_.data(), n);
    else
        sink.reals(flushed_, reals_.data(), n);
    flushed_ += n;
    labels_.clear();
    reals_.clear();
}

void FoamListReader::checkCount(Index count, Index expected, int line) const {
    if (count != expected)
        failAt(str() << "wrong number of values: the list has " << count << " values but the set has "
                     << expected << " particles",
               line);
}

Index FoamListReader::readCount() {
    skipSpace();
    if (p_ >= end_) fail("truncated file: no list after the header");
    if (*p_ == 'L' && std::string_view(p_, static_cast<std::size_t>(end_ - p_)).starts_with("List<")) {
        while (p_ < end_ && *p_ != '>') ++p_;  // `List<scalar>` prefix
        if (p_ < end_) ++p_;
        skipSpace();
    }
    if (p_ < end_ && *p_ >= '0' && *p_ <= '9') {
        long long n = 0;
        const auto r = std::from_chars(p_, end_, n);
        if (r.ec != std::errc() || (r.ptr < end_ && !isDelimiter(*r.ptr)))
            fail(str() << "expected the number of values, found " << tokenAt(p_));
        p_ = r.ptr;
        return n;
    }
    return -1;
}

void FoamListReader::checkRest() {
    skipSpace();
    if (p_ < end_) fail(str() << "unexpected " << tokenAt(p_) << " after the end of the list");
}

void FoamListReader::readAscii(Index expected, ValueSink& sink) {
    const Index count = readCount();
    const int countLine = line_;
    if (count >= 0) checkCount(count, expected, countLine);
    reals_.reserve(foamRunLength * static_cast<std::size_t>(ncomp_));
    labels_.reserve(foamRunLength);

    skipSpace();
    if (p_ >= end_) fail("truncated file: unexpected end of file, expected '(' to open the list");
    if (*p_ == '{') {
        if (count < 0) fail("a uniform list N{value} needs its count N");
        ++p_;
        readItem(0);
        expect('}', "closing the uniform list");
        const std::vector<double> one = reals_;
        const std::vector<std::int64_t> oneLabel = labels_;
        reals_.clear();
        labels_.clear();
        for (Index i = 0; i < count; ++i) {
            reals_.insert(reals_.end(), one.begin(), one.end());
            labels_.insert(labels_.end(), oneLabel.begin(), oneLabel.end());
            if ((i + 1) % static_cast<Index>(foamRunLength) == 0) flush(sink);
        }
        flush(sink);
        checkRest();
        return;
    }
    if (*p_ != '(') fail(str() << "expected '(' to open the list, found " << tokenAt(p_));
    ++p_;
    Index items = 0;
    while (true) {
        skipSpace();
        if (p_ >= end_)
            fail(str() << "truncated file: unexpected end of file after " << items << " of "
                       << (count >= 0 ? count : expected) << " values");
        if (*p_ == ')') {
            if (count >= 0 && items != count)
                fail(str() << "the list ends after " << items << " values but its count is " << count);
            ++p_;
            break;
        }
        if (items == (count >= 0 ? count : expected)) {
            if (count >= 0) fail(str() << "expected ')' after " << count << " values, found " << tokenAt(p_));
            fail(str() << "wrong number of values: the list has more values than the " << expected
                       << " particles of the set");
        }
        readItem(items);
        ++items;
        if (static_cast<std::size_t>(items) % foamRunLength == 0) flush(sink);
    }
    flush(sink);
    if (count < 0) checkCount(items, expected, line_);
    checkRest();
}

Index FoamListReader::openBinary(Index expected, bool& bare) {
    bare = false;
    const Index count = readCount();
    const int countLine = line_;
    if (count < 0) fail(str() << "expected the number of values before the binary list, found " << tokenAt(p_));
    checkCount(count, expected, countLine);
    skipSpace();
    if (p_ >= end_ && count == 0) {
        bare = true;  // OpenFOAM writes a bare `0` for an empty binary list
        return 0;
    }
    if (p_ >= end_) fail(str() << "truncated file: unexpected end of file, expected '(' and " << count << " binary values");
    if (*p_ != '(') fail(str() << "expected '(' to open the binary list, found " << tokenAt(p_));
    ++p_;
    return count;
}

void FoamListReader::closeBinary(Index count, std::size_t bytes) {
    if (p_ >= end_ || *p_ != ')')
        fail(str() << "expected ')' after the " << bytes << " bytes of " << count
                   << " binary values, found " << (p_ >= end_ ? std::string("end of file") : std::string("another byte"))
                   << " (wrong count or arch?)");
    ++p_;
    checkRest();
}

}  // namespace era
