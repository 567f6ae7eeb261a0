// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Description
///   Raw values of a binary FoamFile list, decoded according to the header's
///   `arch "LSB;label=32;scalar=64"` (case-workflow.md section 1.1): byte order LSB or MSB, labels
///   of 32 or 64 bits, scalars of 32 or 64 bits. Values become doubles / int64 and go to a
///   ValueSink in runs of `foamRunLength` values, so a caller can stream a file through a small
///   buffer. Used by ParticleFieldIO.
///
/// Usage
///   FoamBinaryDecoder decoder(FieldType::Vector, parseFoamArch(arch, where), sink);
///   decoder.decode(bytes, firstValue, count);

#include "io/FoamListReader.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace era {

/// The value with its bytes in reverse order (little- <-> big-endian).
template <class T>
T byteSwap(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    std::reverse(b, b + sizeof(T));
    std::memcpy(&v, b, sizeof(T));
    return v;
}

struct FoamArch {
    bool littleEndian = true;
    int labelBytes = 4;
    int scalarBytes = 8;
};

/// Parse `LSB;label=32;scalar=64` (any order, any subset); Error at `where` for anything else.
FoamArch parseFoamArch(const std::string& arch, const SourceLocation& where);

class FoamBinaryDecoder {
public:
    FoamBinaryDecoder(FieldType type, const FoamArch& arch, ValueSink& sink);

    std::size_t bytesPerValue() const { return ncomp_ * width_; }
    /// `count` whole values starting at value number `first`, raw bytes at `src` (any alignment).
    void decode(const char* src, std::size_t first, std::size_t count);

private:
    template <class T>
    T load(const char* src, std::size_t j) const;

    bool label_;
    std::size_t ncomp_;
    std::size_t width_;
    bool swap_;
    ValueSink& sink_;
    std::vector<double> reals_;
    std::vector<std::int64_t> labels_;
};

}  // namespace era
