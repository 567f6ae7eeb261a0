// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/VtkWriter.hpp"

#include "core/Error.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkLongArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cstdio>
#include <system_error>
#include <type_traits>

namespace era {

namespace fs = std::filesystem;

static_assert(std::is_same_v<ParticleStore<3>::Label, long>,
              "labels are handed to vtkLongArray without a copy; adapt VtkWriter if Label changes");

const std::vector<std::string>& vtkCompressionNames() {
    static const std::vector<std::string> names{"lz4", "zlib", "none"};
    return names;
}

fs::path vtkSetFile(const fs::path& vtkDir, const std::string& setName, long index) {
    char digits[32];
    std::snprintf(digits, sizeof digits, "%06ld", index);
    return vtkDir / setName / (setName + "_" + digits + ".vtp");
}

namespace {

/// Sets larger than this are copied into VTK's padded arrays by the OpenMP threads.
constexpr vtkIdType parallelCopy = 1 << 16;

/// Collects the messages of VTK errors raised by the writer (instead of VTK printing them).
void collectError(vtkObject*, unsigned long, void* clientData, void* callData) {
    auto* messages = static_cast<std::string*>(clientData);
    if (!messages->empty()) *messages += "; ";
    if (callData) *messages += static_cast<const char*>(callData);
    while (!messages->empty() && (messages->back() == '\n' || messages->back() == ' ')) messages->pop_back();
}

}  // namespace

template <int D>
void writeVtkSet(const fs::path& file, const ParticleStore<D>& store, const ParticleSet& set, double time,
                 const VtkWriteOptions& options) {
    if (!store.has("x") || store.info("x").type != FieldType::Vector)
        throw Error(str() << "cannot write \"" << file.string() << "\": the particles have no position field 'x'");
    if (set.begin < 0 || set.end < set.begin || set.end > store.size())
        throw Error(str() << "cannot write \"" << file.string() << "\": set '" << set.name << "' range ["
                          << set.begin << ", " << set.end << ") is outside the store of " << store.size()
                          << " particles");
    const vtkIdType n = static_cast<vtkIdType>(set.size());
    const std::size_t b = static_cast<std::size_t>(set.begin);

    // Points, padded to 3D.
    vtkNew<vtkDoubleArray> coordinates;
    coordinates->SetNumberOfComponents(3);
    coordinates->SetNumberOfTuples(n);
    {
        const auto& x = store.vector("x");
        double* p = coordinates->GetPointer(0);
#pragma omp parallel for schedule(static) if (n > parallelCopy)
        for (vtkIdType i = 0; i < n; ++i) {
            const auto& xi = x[b + static_cast<std::size_t>(i)];
            for (int k = 0; k < 3; ++k) p[3 * i + k] = k < D ? xi[k] : 0.0;
        }
    }
    vtkNew<vtkPoints> points;
    points->SetData(coordinates);

    // One vertex cell per particle: offsets 0..n, connectivity 0..n-1.
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfTuples(n + 1);
    connectivity->SetNumberOfTuples(n);
    {
        vtkIdType* o = offsets->GetPointer(0);
        vtkIdType* c = connectivity->GetPointer(0);
#pragma omp parallel for schedule(static) if (n > parallelCopy)
        for (vtkIdType i = 0; i < n; ++i) {
            o[i] = i;
            c[i] = i;
        }
        o[n] = n;
    }
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);

    vtkNew<vtkPolyData> polyData;
    polyData->SetPoints(points);
    polyData->SetVerts(verts);

    // Point data. Scalars and labels are shown to VTK without a copy (the store outlives Write()).
    vtkPointData* pointData = polyData->GetPointData();
    for (const FieldInfo& info : store.fields()) {
        if (!info.write || info.name == "x") continue;  // positions are the points
        switch (info.type) {
            case FieldType::Scalar: {
                vtkNew<vtkDoubleArray> a;
                a->SetName(info.name.c_str());
                auto& values = const_cast<std::vector<Real>&>(store.scalar(info.name));
                a->SetArray(values.data() + b, n, 1);
                pointData->AddArray(a);
                break;
            }
            case FieldType::Label: {
                vtkNew<vtkLongArray> a;
                a->SetName(info.name.c_str());
                auto& values = const_cast<std::vector<typename ParticleStore<D>::Label>&>(store.label(info.name));
                a->SetArray(values.data() + b, n, 1);
                pointData->AddArray(a);
                break;
            }
            case FieldType::Vector: {
                vtkNew<vtkDoubleArray> a;
                a->SetName(info.name.c_str());
                a->SetNumberOfComponents(3);
                a->SetNumberOfTuples(n);
                const auto& values = store.vector(info.name);
                double* p = a->GetPointer(0);
#pragma omp parallel for schedule(static) if (n > parallelCopy)
                for (vtkIdType i = 0; i < n; ++i) {
                    const auto& v = values[b + static_cast<std::size_t>(i)];
                    for (int k = 0; k < 3; ++k) p[3 * i + k] = k < D ? v[k] : 0.0;
                }
                pointData->AddArray(a);
                break;
            }
            case FieldType::Tensor: {
                vtkNew<vtkDoubleArray> a;
                a->SetName(info.name.c_str());
                a->SetNumberOfComponents(9);
                a->SetNumberOfTuples(n);
                const auto& values = store.tensor(info.name);
                double* p = a->GetPointer(0);
#pragma omp parallel for schedule(static) if (n > parallelCopy)
                for (vtkIdType i = 0; i < n; ++i) {
                    const auto& t = values[b + static_cast<std::size_t>(i)];
                    for (int r = 0; r < 3; ++r)
                        for (int c = 0; c < 3; ++c) p[9 * i + 3 * r + c] = (r < D && c < D) ? t(r, c) : 0.0;
                }
                pointData->AddArray(a);
                break;
            }
        }
    }

    vtkNew<vtkDoubleArray> timeValue;
    timeValue->SetName("TimeValue");
    timeValue->SetNumberOfTuples(1);
    timeValue->SetValue(0, time);
    polyData->GetFieldData()->AddArray(timeValue);

    // Write under a temporary name, then rename into place.
    std::error_code ec;
    if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
    if (ec)
        throw Error(str() << "cannot create directory \"" << file.parent_path().string() << "\" for \""
                          << file.string() << "\": " << ec.message());
    const fs::path temporary = file.parent_path() / ("." + file.filename().string() + ".writing");

    std::string vtkMessages;
    vtkNew<vtkCallbackCommand> onError;
    onError->SetCallback(collectError);
    onError->SetClientData(&vtkMessages);

    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->AddObserver(vtkCommand::ErrorEvent, onError);
    writer->SetFileName(temporary.c_str());
    writer->SetInputData(polyData);
    writer->SetByteOrderToLittleEndian();
    writer->SetHeaderTypeToUInt64();
    writer->SetIdTypeToInt64();
    if (options.ascii) {
        writer->SetDataModeToAscii();
        writer->SetCompressorTypeToNone();
    } else {
        writer->SetDataModeToAppended();
        writer->SetEncodeAppendedData(false);
        switch (options.compression) {
            case VtkCompression::lz4:
                writer->SetCompressorTypeToLZ4();
                writer->SetCompressionLevel(9);  // LZ4's default acceleration 1 (VTK maps level 9 to it)
                break;
            case VtkCompression::zlib:
                writer->SetCompressorTypeToZLib();
                writer->SetCompressionLevel(1);  // zlib's fastest
                break;
            case VtkCompression::none: writer->SetCompressorTypeToNone(); break;
        }
        // VTK compresses block by block, allocating and freeing a buffer for each; with its
        // default 32 KiB blocks glibc's heap trimming made 1e6 particles take ~7 s instead of ~1 s.
        writer->SetBlockSize(std::size_t(1) << 18);
    }
    if (!writer->Write() || !vtkMessages.empty()) {
        fs::remove(temporary, ec);
        throw Error(str() << "VTK could not write \"" << file.string() << "\""
                          << (vtkMessages.empty() ? std::string() : ": " + vtkMessages));
    }
    fs::rename(temporary, file, ec);
    if (ec) {
        const std::string why = ec.message();
        fs::remove(temporary, ec);
        throw Error(str() << "cannot rename \"" << temporary.string() << "\" to \"" << file.string() << "\": " << why);
    }
}

template void writeVtkSet<1>(const fs::path&, const ParticleStore<1>&, const ParticleSet&, double,
                             const VtkWriteOptions&);
template void writeVtkSet<2>(const fs::path&, const ParticleStore<2>&, const ParticleSet&, double,
                             const VtkWriteOptions&);
template void writeVtkSet<3>(const fs::path&, const ParticleStore<3>&, const ParticleSet&, double,
                             const VtkWriteOptions&);

}  // namespace era
