// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/ParticleFieldIO.hpp"

#include "core/Error.hpp"
#include "io/FoamBinaryDecoder.hpp"
#include "io/FoamListReader.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <system_error>

namespace era {

namespace fs = std::filesystem;

namespace {


// ---------------------------------------------------------------------------------------------
// Field types on disk
// ---------------------------------------------------------------------------------------------

std::string className(FieldType type) {
    switch (type) {
        case FieldType::Scalar: return "scalarField";
        case FieldType::Vector: return "vectorField";
        case FieldType::Tensor: return "tensorField";
        case FieldType::Label: return "labelField";
    }
    return "unknown";
}

FieldType fieldTypeFromName(const std::string& name) {
    if (name == "scalar") return FieldType::Scalar;
    if (name == "vector") return FieldType::Vector;
    if (name == "tensor") return FieldType::Tensor;
    return FieldType::Label;
}

/// Which on-disk components of a D-dimensional value are padding (must be zero).
std::vector<char> paddingMask(FieldType type, int D) {
    std::vector<char> mask(static_cast<std::size_t>(foamComponents(type)), 0);
    if (type == FieldType::Vector)
        for (int k = D; k < 3; ++k) mask[static_cast<std::size_t>(k)] = 1;
    if (type == FieldType::Tensor)
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) mask[static_cast<std::size_t>(3 * r + c)] = (r >= D || c >= D);
    return mask;
}

std::string dimensionsText(const Dimensions& d) {
    std::string s;
    for (std::size_t k = 0; k < d.exponents.size(); ++k) {
        if (k) s += ' ';
        s += std::to_string(d.exponents[k]);
    }
    return s;
}

/// The time name for the header `location`: the given one, else the directory name (without the
/// `.<name>.writing` decoration of an AtomicDirectory).
std::string locationOf(const fs::path& timeDir, const std::string& given) {
    if (!given.empty()) return given;
    fs::path t = timeDir.lexically_normal();
    if (t.filename().empty()) t = t.parent_path();
    std::string name = t.filename().string();
    const std::string suffix = ".writing";
    if (name.size() > suffix.size() + 1 && name.front() == '.' &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        name = name.substr(1, name.size() - suffix.size() - 1);
    return name;
}

/// Append `v` as little-endian raw bytes.
template <class T>
void appendRaw(std::string& out, T v) {
    if constexpr (std::endian::native == std::endian::big) v = byteSwap(v);
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.append(b, sizeof(T));
}

void appendNumber(std::string& out, double v, int precision) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
    out.append(buf, r.ptr);
}

void appendInteger(std::string& out, long long v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

// ---------------------------------------------------------------------------------------------
// Writing one field file
// ---------------------------------------------------------------------------------------------

/// A file written through a temporary name (`.<name>.writing`) in runs of about a megabyte, then
/// renamed into place by `commit()`; the destructor removes an uncommitted temporary. `commit()`
/// also starts the write-back of the file (sync_file_range, SYNC_FILE_RANGE_WRITE: it does not
/// wait), so that the fsync of AtomicDirectory::commit finds the data already on its way to disk.
class StreamedFile {
public:
    explicit StreamedFile(const fs::path& file)
        : file_(file), temporary_(file.parent_path() / ("." + file.filename().string() + ".writing")) {
        std::error_code ec;
        if (file.has_parent_path() && !fs::is_directory(file.parent_path(), ec))
            fs::create_directories(file.parent_path(), ec);
        fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd_ < 0)
            throw Error(str() << "cannot open \"" << temporary_.string() << "\" for writing: " << std::strerror(errno));
        buffer.reserve(flushSize + (1 << 16));
    }
    ~StreamedFile() {
        if (fd_ >= 0) ::close(fd_);
        if (committed_) return;
        std::error_code ec;
        fs::remove(temporary_, ec);
    }
    StreamedFile(const StreamedFile&) = delete;
    StreamedFile& operator=(const StreamedFile&) = delete;

    std::string buffer;  ///< append here, then call `maybeFlush()`

    void maybeFlush() {
        if (buffer.size() >= flushSize) flush();
    }
    void commit() {
        flush();
        ::sync_file_range(fd_, 0, 0, SYNC_FILE_RANGE_WRITE);  // a hint: its failure changes nothing
        const int closed = ::close(fd_);
        fd_ = -1;
        if (closed != 0)
            throw Error(str() << "cannot write \"" << temporary_.string() << "\": " << std::strerror(errno));
        std::error_code ec;
        fs::rename(temporary_, file_, ec);
        if (ec)
            throw Error(str() << "cannot rename \"" << temporary_.string() << "\" to \"" << file_.string()
                              << "\": " << ec.message());
        committed_ = true;
    }

private:
    static constexpr std::size_t flushSize = 1 << 20;
    void flush() {
        const char* p = buffer.data();
        std::size_t left = buffer.size();
        while (left > 0) {
            const ssize_t wrote = ::write(fd_, p, left);
            if (wrote < 0 && errno == EINTR) continue;
            if (wrote <= 0)
                throw Error(str() << "cannot write \"" << temporary_.string() << "\": "
                                  << (wrote < 0 ? std::strerror(errno) : "no space written (disk full?)"));
            p += wrote;
            left -= static_cast<std::size_t>(wrote);
        }
        buffer.clear();
    }
    fs::path file_;
    fs::path temporary_;
    int fd_ = -1;
    bool committed_ = false;
};

/// Values appended in runs of this many particles (a run of tensors is 576 KiB).
constexpr Index binaryRun = 8192;

/// Body of a real-valued list: `get(i, k)` returns component k (0 <= k < ncomp) of value i.
template <class Get>
void writeRealBody(StreamedFile& f, Index n, int ncomp, bool binary, int precision, Get&& get) {
    std::string& out = f.buffer;
    out += '\n';
    appendInteger(out, n);
    if (binary) {
        out += "\n(";
        for (Index first = 0; first < n; first += binaryRun) {
            const Index last = std::min(n, first + binaryRun);
            const std::size_t at = out.size();
            out.resize(at + static_cast<std::size_t>((last - first) * ncomp) * sizeof(double));
            char* p = out.data() + at;
            for (Index i = first; i < last; ++i)
                for (int k = 0; k < ncomp; ++k, p += sizeof(double)) {
                    double v = get(i, k);
                    if constexpr (std::endian::native == std::endian::big) v = byteSwap(v);
                    std::memcpy(p, &v, sizeof(double));
                }
            f.maybeFlush();
        }
        out += ')';
        return;
    }
    out += "\n(\n";
    for (Index i = 0; i < n; ++i) {
        if (ncomp == 1) {
            appendNumber(out, get(i, 0), precision);
        } else {
            out += '(';
            for (int k = 0; k < ncomp; ++k) {
                if (k) out += ' ';
                appendNumber(out, get(i, k), precision);
            }
            out += ')';
        }
        out += '\n';
        f.maybeFlush();
    }
    out += ")\n";
}

/// Write one field file of one set (header, list, footer as OpenFOAM lays them out).
template <int D>
void writeFieldFile(const fs::path& file, const ParticleStore<D>& store, const FieldInfo& info,
                    const ParticleSet& set, const FieldWriteOptions& options, const std::string& location) {
    const bool binary = options.format == WriteFormat::binary;
    StreamedFile f(file);
    std::string& out = f.buffer;
    {
        std::ostringstream head;
        writeFoamFileHeader(head, FoamFileHeader{className(info.type), location, info.name, binary});
        out += head.str();
    }

    const Index n = set.size();
    const std::size_t b = static_cast<std::size_t>(set.begin);
    switch (info.type) {
        case FieldType::Scalar: {
            const auto& a = store.scalar(info.name);
            writeRealBody(f, n, 1, binary, options.precision,
                          [&](Index i, int) { return a[b + static_cast<std::size_t>(i)]; });
            break;
        }
        case FieldType::Vector: {
            const auto& a = store.vector(info.name);
            writeRealBody(f, n, 3, binary, options.precision, [&](Index i, int k) {
                return k < D ? a[b + static_cast<std::size_t>(i)][k] : 0.0;
            });
            break;
        }
        case FieldType::Tensor: {
            const auto& a = store.tensor(info.name);
            writeRealBody(f, n, 9, binary, options.precision, [&](Index i, int k) {
                const int r = k / 3, c = k % 3;  // row-major on disk
                return (r < D && c < D) ? a[b + static_cast<std::size_t>(i)](r, c) : 0.0;
            });
            break;
        }
        case FieldType::Label: {
            const auto& a = store.label(info.name);
            out += '\n';
            appendInteger(out, n);
            out += binary ? "\n(" : "\n(\n";
            for (Index i = 0; i < n; ++i) {
                const auto v = a[b + static_cast<std::size_t>(i)];
                if (binary) {
                    if (v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max())
                        throw Error(str() << "label field '" << info.name << "' of set '" << set.name << "': value "
                                          << v << " of particle " << i
                                          << " does not fit in the 32-bit labels of binary files (write ascii)",
                                    SourceLocation::inFile(file.string()));
                    appendRaw<std::int32_t>(out, static_cast<std::int32_t>(v));
                } else {
                    appendInteger(out, v);
                    out += '\n';
                }
                f.maybeFlush();
            }
            out += binary ? ")" : ")\n";
            break;
        }
    }
    // OpenFOAM ends a field file with two blank lines and the closing rule.
    std::ostringstream foot;
    writeFoamFileFooter(foot);
    const std::string footer = foot.str();
    out += "\n\n";
    out.append(footer, std::min(footer.find_first_not_of('\n'), footer.size()));
    f.commit();
}

// ---------------------------------------------------------------------------------------------
// Reading one field file
// ---------------------------------------------------------------------------------------------

/// Read `file` into `text` (reusing its capacity).
void readWholeFile(const fs::path& file, std::string& text) {
    text.clear();
    if (file.extension() == ".gz") {
        gzFile gz = gzopen(file.c_str(), "rb");
        if (!gz) throw Error(str() << "cannot open field file \"" << file.string() << '"', SourceLocation::inFile(file.string()));
        char buf[1 << 16];
        int got = 0;
        while ((got = gzread(gz, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(got));
        const bool failed = got < 0;
        gzclose(gz);
        if (failed)
            throw Error(str() << "cannot decompress field file \"" << file.string() << '"', SourceLocation::inFile(file.string()));
        return;
    }
    std::ifstream is(file, std::ios::binary);
    if (!is) throw Error(str() << "cannot open field file \"" << file.string() << '"', SourceLocation::inFile(file.string()));
    is.seekg(0, std::ios::end);
    const auto size = is.tellg();
    is.seekg(0, std::ios::beg);
    text.resize(static_cast<std::size_t>(size));
    is.read(text.data(), size);
    if (!is) throw Error(str() << "cannot read field file \"" << file.string() << '"', SourceLocation::inFile(file.string()));
}

/// Puts values into the set's range of a store field, checking that padding components are zero.
template <int D>
class StoreSink final : public ValueSink {
public:
    StoreSink(ParticleStore<D>& store, const FieldInfo& info, const ParticleSet& set, const FoamListReader& reader)
        : store_(store), info_(info), begin_(static_cast<std::size_t>(set.begin)), reader_(reader),
          padding_(paddingMask(info.type, D)) {}

    int line = 0;  ///< for out-of-plane errors found here (binary lists: the line of the '(')

    void reals(std::size_t first, const double* v, std::size_t count) override {
        const std::size_t b = begin_ + first;
        switch (info_.type) {
            case FieldType::Scalar: std::copy(v, v + count, store_.scalar(info_.name).begin() + std::ptrdiff_t(b)); break;
            case FieldType::Vector: {
                auto& a = store_.vector(info_.name);
                for (std::size_t i = 0; i < count; ++i) {
                    for (int k = 0; k < D; ++k) a[b + i][k] = v[3 * i + std::size_t(k)];
                    for (int k = D; k < 3; ++k)
                        if (v[3 * i + std::size_t(k)] != 0) outOfPlane(first + i, k, v[3 * i + std::size_t(k)]);
                }
                break;
            }
            case FieldType::Tensor: {
                auto& a = store_.tensor(info_.name);
                for (std::size_t i = 0; i < count; ++i) {
                    const double* t = v + 9 * i;
                    for (int k = 0; k < 9; ++k) {
                        if (padding_[std::size_t(k)]) {
                            if (t[k] != 0) outOfPlane(first + i, k, t[k]);
                        } else {
                            a[b + i](k / 3, k % 3) = t[k];
                        }
                    }
                }
                break;
            }
            case FieldType::Label: break;
        }
    }

    void labels(std::size_t first, const std::int64_t* v, std::size_t count) override {
        auto& a = store_.label(info_.name);
        std::copy(v, v + count, a.begin() + std::ptrdiff_t(begin_ + first));
    }

private:
    [[noreturn]] void outOfPlane(std::size_t item, int k, double v) const {
        reader_.failAt(str() << "particle " << item << " has a non-zero " << foamComponentName(info_.type, k)
                             << " component (" << v
                             << "): the particle is out of plane; the case has fewer than 3 dimensions and unused "
                                "components must be zero",
                       line);
    }

    ParticleStore<D>& store_;
    const FieldInfo& info_;
    std::size_t begin_;
    const FoamListReader& reader_;
    std::vector<char> padding_;
};

/// Bytes read first: the header and the list's opening (a header is far shorter).
constexpr std::size_t headChunk = 1 << 16;

/// Read one field file of one set into the store's array (range of the set). A binary body is
/// streamed from the file in runs (no file-sized buffer); ascii and gzip files are read whole.
/// `text` and `raw` are scratch buffers reused from file to file.
template <int D>
void readFieldFile(const fs::path& file, ParticleStore<D>& store, const FieldInfo& info, const ParticleSet& set,
                   std::string& text, std::vector<char>& raw) {
    const std::string name = file.string();
    const bool gz = file.extension() == ".gz";
    std::ifstream is;
    std::size_t fileSize = 0;
    bool whole = true;
    if (gz) {
        readWholeFile(file, text);
    } else {
        is.open(file, std::ios::binary);
        if (!is) throw Error(str() << "cannot open field file \"" << name << '"', SourceLocation::inFile(name));
        is.seekg(0, std::ios::end);
        fileSize = static_cast<std::size_t>(is.tellg());
        is.seekg(0, std::ios::beg);
        const std::size_t first = std::min(fileSize, headChunk);
        text.resize(first);
        is.read(text.data(), static_cast<std::streamsize>(first));
        if (!is) throw Error(str() << "cannot read field file \"" << name << '"', SourceLocation::inFile(name));
        whole = first == fileSize;
    }

    std::size_t offset = 0;
    int line = 1;
    Dictionary header;
    try {
        header = Dictionary::readHeader(text, name, offset, line);
    } catch (const Error&) {
        if (whole) throw;
        readWholeFile(file, text);  // an unusually long header: read it all and try again
        whole = true;
        header = Dictionary::readHeader(text, name, offset, line);
    }

    const std::string expectedClass = className(info.type);
    if (!header.found("class"))
        throw Error(str() << "no class in the FoamFile header of field '" << info.name << "' (expected "
                          << expectedClass << ")",
                    header.where());
    const std::string cls = header.get<std::string>("class");
    if (cls != expectedClass)
        throw Error(str() << "unexpected class name " << cls << " expected " << expectedClass
                          << " while reading field '" << info.name << "' of set '" << set.name << "'",
                    header.where("class"));
    const bool binary = header.getWordOrDefault("format", {"ascii", "binary"}, "ascii") == "binary";
    const std::string what = "field '" + info.name + "' of set '" + set.name + "'";

    if (!binary) {
        if (!whole) readWholeFile(file, text);
        FoamListReader reader(text, offset, line, name, info.type, paddingMask(info.type, D), what);
        StoreSink<D> sink(store, info, set, reader);
        reader.readAscii(set.size(), sink);
        return;
    }

    FoamArch arch;
    if (header.found("arch")) arch = parseFoamArch(header.get<std::string>("arch"), header.where("arch"));
    std::optional<FoamListReader> reader;
    bool bare = false;
    Index count = 0;
    try {
        reader.emplace(text, offset, line, name, info.type, paddingMask(info.type, D), what);
        count = reader->openBinary(set.size(), bare);
    } catch (const Error&) {
        if (whole) throw;
        readWholeFile(file, text);  // the count was beyond the first chunk (long comments?)
        whole = true;
        reader.emplace(text, offset, line, name, info.type, paddingMask(info.type, D), what);
        count = reader->openBinary(set.size(), bare);
    }
    if (bare) return;
    const FoamListReader& opening = *reader;
    StoreSink<D> sink(store, info, set, opening);
    sink.line = opening.line();
    FoamBinaryDecoder decoder(info.type, arch, sink);
    const std::size_t n = static_cast<std::size_t>(count);
    const std::size_t bytes = n * decoder.bytesPerValue();
    const std::size_t dataStart = opening.offset();
    const std::size_t total = whole ? text.size() : fileSize;
    if (total - dataStart < bytes + 1)
        opening.fail(str() << "truncated file: the binary list of " << count << " values needs " << bytes
                           << " bytes after '(' and a closing ')', the file has " << (total - dataStart));

    std::string tail;
    if (whole) {
        decoder.decode(text.data() + dataStart, 0, n);
        tail.assign(text, dataStart + bytes);
    } else {
        is.seekg(static_cast<std::streamoff>(dataStart), std::ios::beg);
        const std::size_t perRun = foamRunLength * decoder.bytesPerValue();
        raw.resize(perRun);
        for (std::size_t done = 0; done < n;) {
            const std::size_t m = std::min(foamRunLength, n - done);
            is.read(raw.data(), static_cast<std::streamsize>(m * decoder.bytesPerValue()));
            if (!is) opening.fail(str() << "cannot read the binary values of \"" << name << '"');
            decoder.decode(raw.data(), done, m);
            done += m;
        }
        tail.resize(fileSize - dataStart - bytes);
        is.read(tail.data(), static_cast<std::streamsize>(tail.size()));
        if (!is) opening.fail(str() << "cannot read the end of \"" << name << '"');
    }
    FoamListReader closing(tail, 0, opening.line(), name, info.type, paddingMask(info.type, D), what);
    closing.closeBinary(count, bytes);
}

/// `file`, or `file.gz` if only that exists; empty if neither.
fs::path findFieldFile(const fs::path& file) {
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) return file;
    fs::path gz = file;
    gz += ".gz";
    if (fs::is_regular_file(gz, ec)) return gz;
    return {};
}

struct SetsFile {
    ParticleSetsInfo info;
    Dictionary dict;
    fs::path file;
};

SetsFile readSetsFile(const fs::path& timeDir) {
    SetsFile out;
    out.file = timeDir / "particles" / "particleSets";
    std::error_code ec;
    if (!fs::is_regular_file(out.file, ec))
        throw Error(str() << "cannot find \"" << out.file.string() << "\": \"" << timeDir.string()
                          << "\" holds no particles",
                    SourceLocation::inFile(out.file.string()));
    out.dict = Dictionary::readFile(out.file);
    const Dictionary& d = out.dict;
    ParticleSetsInfo& info = out.info;

    info.dimension = d.get<int>("dimension");
    if (info.dimension < 1 || info.dimension > 3)
        throw Error(str() << "dimension " << info.dimension << " is not 1, 2 or 3", d.where("dimension"));
    if (d.found("geometry")) {
        info.geometry = d.getWord("geometry", {"axisymmetric", "planar"});
        if (info.geometry == "axisymmetric" && info.dimension != 2)
            throw Error(str() << "axisymmetric geometry needs dimension 2, not " << info.dimension,
                        d.where("geometry"));
    }

    const Dictionary& sets = d.subDict("sets");
    Index begin = 0;
    for (const std::string& key : sets.keys()) {
        if (!sets.isDict(key))
            throw Error(str() << "set '" << key << "' must be a dictionary { material <word>; size <count>; }",
                        sets.where(key));
        const Dictionary& s = sets.subDict(key);
        ParticleSet set;
        set.name = key;
        set.material = s.found("material") ? s.get<std::string>("material") : std::string();
        const long long size = s.get<long long>("size");
        if (size < 0) throw Error(str() << "negative size " << size << " of set '" << key << "'", s.where("size"));
        set.begin = begin;
        set.end = begin + size;
        begin = set.end;
        info.sets.push_back(set);
    }

    if (const Dictionary* fields = d.findDict("fields")) {
        for (const std::string& key : fields->keys()) {
            if (!fields->isDict(key))
                throw Error(str() << "field '" << key << "' must be a dictionary { type <word>; dimensions [..]; }",
                            fields->where(key));
            const Dictionary& f = fields->subDict(key);
            FieldInfo fi;
            fi.name = key;
            fi.type = fieldTypeFromName(f.getWord("type", {"label", "scalar", "tensor", "vector"}));
            if (f.found("dimensions")) {
                TokenStream ts = f.stream("dimensions");
                const std::optional<Unit> unit = ts.readUnitIfPresent();
                if (!unit) ts.fail("expected dimensions in brackets, e.g. [1 -3 0 0 0 0 0]");
                ts.checkEnd();
                if (unit->factor != 1)
                    throw Error(str() << "dimensions of field '" << key << "' must be an SI dimension set, not ["
                                      << unit->text << "]",
                                f.where("dimensions"));
                fi.dims = unit->dims;
            }
            info.fields.push_back(fi);
        }
    }
    return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

ParticleSetsInfo readParticleSetsInfo(const fs::path& timeDir) { return readSetsFile(timeDir).info; }

template <int D>
void writeParticleFields(const fs::path& timeDir, const ParticleStore<D>& store, const FieldWriteOptions& options,
                         const std::string& geometry) {
    if (!geometry.empty() && geometry != "planar" && geometry != "axisymmetric")
        throw Error(str() << "unknown geometry '" << geometry << "'; valid choices are "
                          << joinChoices({"axisymmetric", "planar"}));
    if (geometry == "axisymmetric" && D != 2)
        throw Error(str() << "axisymmetric geometry needs a 2-dimensional case, not " << D);
    if (options.precision < 1 || options.precision > 17)
        throw Error(str() << "write precision " << options.precision << " is outside 1..17");

    const fs::path particles = timeDir / "particles";
    const std::string location = locationOf(timeDir, options.location);
    std::error_code ec;
    fs::create_directories(particles, ec);
    if (ec) throw Error(str() << "cannot create directory \"" << particles.string() << "\": " << ec.message());

    std::vector<const FieldInfo*> written;
    for (const FieldInfo& info : store.fields())
        if (info.write) written.push_back(&info);

    // One file a set and field, written by as many threads as OpenMP has, the largest first; the
    // error of the first failing file in set and field order is the one reported.
    struct File {
        const ParticleSet* set;
        const FieldInfo* info;
        Index bytes;
    };
    std::vector<File> files;
    for (const ParticleSet& set : store.sets()) {
        fs::create_directories(particles / set.name, ec);
        if (ec)
            throw Error(str() << "cannot create directory \"" << (particles / set.name).string() << "\": " << ec.message());
        for (const FieldInfo* info : written) files.push_back({&set, info, set.size() * foamComponents(info->type)});
    }
    std::vector<std::size_t> order(files.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return files[a].bytes > files[b].bytes; });
    std::vector<std::exception_ptr> failures(files.size());
    const auto count = static_cast<std::ptrdiff_t>(files.size());
#pragma omp parallel for schedule(dynamic, 1) if (count > 1)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
        const File& file = files[order[static_cast<std::size_t>(k)]];
        try {
            writeFieldFile(particles / file.set->name / file.info->name, store, *file.info, *file.set, options,
                           location + "/particles/" + file.set->name);
        } catch (...) {
            failures[order[static_cast<std::size_t>(k)]] = std::current_exception();
        }
    }
    for (const std::exception_ptr& failure : failures)
        if (failure) std::rethrow_exception(failure);

    Dictionary dict;
    dict.set("dimension", D);
    if (!geometry.empty()) dict.set("geometry", geometry);
    Dictionary& sets = dict.addDict("sets");
    for (const ParticleSet& set : store.sets()) {
        Dictionary& s = sets.addDict(set.name);
        if (set.material.empty())
            s.setString("material", "");
        else
            s.set("material", set.material);
        s.set("size", static_cast<long long>(set.size()));
    }
    Dictionary& fields = dict.addDict("fields");
    for (const FieldInfo* info : written) {
        Dictionary& f = fields.addDict(info->name);
        f.set("type", fieldTypeName(info->type));
        Token dims;
        dims.kind = Token::Kind::Dimensions;
        dims.text = dimensionsText(info->dims);
        f.set("dimensions", std::vector<Token>{dims});
    }
    writeDictionaryFile(particles / "particleSets", dict,
                        FoamFileHeader{"dictionary", location + "/particles", "particleSets", false});
}

template <int D>
void readParticleFields(const fs::path& timeDir, ParticleStore<D>& store, const std::vector<std::string>& optional) {
    if (store.size() != 0 || !store.sets().empty())
        throw Error(str() << "cannot read particles from \"" << timeDir.string() << "\" into a store that already holds "
                          << store.size() << " particles in " << store.sets().size() << " sets");
    const SetsFile sets = readSetsFile(timeDir);
    const ParticleSetsInfo& info = sets.info;
    if (info.dimension != D)
        throw Error(str() << "the particles in \"" << timeDir.string() << "\" are " << info.dimension
                          << "-dimensional but this case is " << D << "-dimensional",
                    sets.dict.where("dimension"));

    // Register what is on disk (or check it against what is registered).
    std::vector<std::string> onDisk;
    for (const FieldInfo& f : info.fields) {
        onDisk.push_back(f.name);
        if (store.has(f.name)) {
            const FieldInfo& registered = store.info(f.name);
            const SourceLocation where = sets.dict.subDict("fields").where(f.name);
            if (registered.type != f.type)
                throw Error(str() << "field '" << f.name << "' is a " << fieldTypeName(f.type) << " field in \""
                                  << sets.file.string() << "\" but the solver uses it as a "
                                  << fieldTypeName(registered.type) << " field",
                            where);
            if (registered.dims != f.dims)
                throw Error(str() << "field '" << f.name << "' has dimensions " << f.dims.toString() << " in \""
                                  << sets.file.string() << "\" but the solver uses " << registered.dims.toString(),
                            where);
            continue;
        }
        switch (f.type) {
            case FieldType::Scalar: store.addScalarField(f.name, f.dims); break;
            case FieldType::Vector: store.addVectorField(f.name, f.dims); break;
            case FieldType::Tensor: store.addTensorField(f.name, f.dims); break;
            case FieldType::Label: store.addLabelField(f.name); break;
        }
    }

    for (const ParticleSet& set : info.sets) store.addSet(set.name, set.material, set.size());

    const std::vector<FieldInfo> fields = store.fields();  // copy: reading does not add fields
    std::string text;
    std::vector<char> raw;
    for (const FieldInfo& f : fields) {
        // A missing file is allowed for an `optional` field, and for a field the solver never writes
        // (write == false) unless particleSets says it is there.
        const bool listed = std::find(onDisk.begin(), onDisk.end(), f.name) != onDisk.end();
        const bool mayBeMissing =
            std::find(optional.begin(), optional.end(), f.name) != optional.end() || (!f.write && !listed);
        for (const ParticleSet& set : store.sets()) {
            const fs::path file = timeDir / "particles" / set.name / f.name;
            const fs::path found = findFieldFile(file);
            if (found.empty()) {
                if (mayBeMissing) continue;
                throw Error(str() << "cannot find field file \"" << file.string() << "\" (field '" << f.name
                                  << "' of set '" << set.name << "')",
                            SourceLocation::inFile(file.string()));
            }
            readFieldFile(found, store, f, set, text, raw);
        }
    }
}

template void writeParticleFields<1>(const fs::path&, const ParticleStore<1>&, const FieldWriteOptions&,
                                     const std::string&);
template void writeParticleFields<2>(const fs::path&, const ParticleStore<2>&, const FieldWriteOptions&,
                                     const std::string&);
template void writeParticleFields<3>(const fs::path&, const ParticleStore<3>&, const FieldWriteOptions&,
                                     const std::string&);
template void readParticleFields<1>(const fs::path&, ParticleStore<1>&, const std::vector<std::string>&);
template void readParticleFields<2>(const fs::path&, ParticleStore<2>&, const std::vector<std::string>&);
template void readParticleFields<3>(const fs::path&, ParticleStore<3>&, const std::vector<std::string>&);

}  // namespace era
