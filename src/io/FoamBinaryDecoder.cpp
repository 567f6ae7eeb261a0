// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/FoamBinaryDecoder.hpp"

#include <algorithm>
#include <bit>

namespace era {


FoamArch parseFoamArch(const std::string& arch, const SourceLocation& where) {
    FoamArch a;
    std::size_t start = 0;
    while (start <= arch.size()) {
        std::size_t end = arch.find(';', start);
        if (end == std::string::npos) end = arch.size();
        std::string item = arch.substr(start, end - start);
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        if (item == "LSB") {
            a.littleEndian = true;
        } else if (item == "MSB") {
            a.littleEndian = false;
        } else if (item == "label=32" || item == "label=64") {
            a.labelBytes = item == "label=32" ? 4 : 8;
        } else if (item == "scalar=32" || item == "scalar=64") {
            a.scalarBytes = item == "scalar=32" ? 4 : 8;
        } else if (!item.empty()) {
            throw Error(str() << "unsupported arch \"" << arch << "\" ('" << item
                              << "'): eraSPH reads LSB or MSB, label=32|64, scalar=32|64",
                        where);
        }
        start = end + 1;
    }
    return a;
}

FoamBinaryDecoder::FoamBinaryDecoder(FieldType type, const FoamArch& arch, ValueSink& sink)
    : label_(type == FieldType::Label), ncomp_(static_cast<std::size_t>(foamComponents(type))),
      width_(static_cast<std::size_t>(label_ ? arch.labelBytes : arch.scalarBytes)),
      swap_(arch.littleEndian != (std::endian::native == std::endian::little)), sink_(sink) {}

template <class T>
T FoamBinaryDecoder::load(const char* src, std::size_t j) const {
    T v;
    std::memcpy(&v, src + j * sizeof(T), sizeof(T));
    return swap_ ? byteSwap(v) : v;
}

void FoamBinaryDecoder::decode(const char* src, std::size_t first, std::size_t count) {
    while (count > 0) {
        const std::size_t n = std::min(count, foamRunLength);
        const std::size_t scalars = n * ncomp_;
        if (label_) {
            labels_.resize(scalars);
            for (std::size_t j = 0; j < scalars; ++j)
                labels_[j] = width_ == 4 ? load<std::int32_t>(src, j) : load<std::int64_t>(src, j);
            sink_.labels(first, labels_.data(), n);
        } else {
            reals_.resize(scalars);
            if (width_ == 8 && !swap_)
                std::memcpy(reals_.data(), src, scalars * 8);
            else
                for (std::size_t j = 0; j < scalars; ++j)
                    reals_[j] = width_ == 4 ? double(load<float>(src, j)) : load<double>(src, j);
            sink_.reals(first, reals_.data(), n);
        }
        src += scalars * width_;
        first += n;
        count -= n;
    }
}

}  // namespace era
