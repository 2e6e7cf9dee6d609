#include "core/io/VtkReading.hpp"

#include <algorithm>
#include <cmath>
#include <new>
#include <string>

#include <vtkAlgorithm.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkType.h>

namespace ves::detail {

namespace {

class EventCollector : public vtkCommand {
public:
    static EventCollector* New() { return new EventCollector; }
    void Execute(vtkObject*, unsigned long eventId, void* callData) override
    {
        const std::string message = callData ? static_cast<const char*>(callData) : "unknown problem";
        (eventId == vtkCommand::ErrorEvent ? errors : warnings).push_back(message);
    }
    std::vector<std::string> errors;
    std::vector<std::string> warnings;
};

std::string firstLine(std::string s)
{
    while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
        s.pop_back();
    const auto nl = s.rfind('\n');
    return nl == std::string::npos ? s : s.substr(nl + 1);
}

template <typename T, typename Out, typename Convert>
void copyTyped(vtkDataArray* array, std::vector<Out>& out, const Convert& convert)
{
    const auto* data = static_cast<const T*>(array->GetVoidPointer(0));
    const auto n = static_cast<std::size_t>(array->GetNumberOfTuples());
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        out[i] = convert(data[i]);
}

template <typename Out, typename Convert>
bool dispatch(vtkDataArray* array, std::vector<Out>& out, const Convert& convert)
{
    switch (array->GetDataType()) {
    case VTK_SIGNED_CHAR:
    case VTK_CHAR:
        copyTyped<signed char>(array, out, convert);
        return true;
    case VTK_UNSIGNED_CHAR:
        copyTyped<unsigned char>(array, out, convert);
        return true;
    case VTK_SHORT:
        copyTyped<short>(array, out, convert);
        return true;
    case VTK_UNSIGNED_SHORT:
        copyTyped<unsigned short>(array, out, convert);
        return true;
    case VTK_INT:
        copyTyped<int>(array, out, convert);
        return true;
    case VTK_UNSIGNED_INT:
        copyTyped<unsigned int>(array, out, convert);
        return true;
    case VTK_LONG:
        copyTyped<long>(array, out, convert);
        return true;
    case VTK_UNSIGNED_LONG:
        copyTyped<unsigned long>(array, out, convert);
        return true;
    case VTK_LONG_LONG:
        copyTyped<long long>(array, out, convert);
        return true;
    case VTK_UNSIGNED_LONG_LONG:
        copyTyped<unsigned long long>(array, out, convert);
        return true;
    case VTK_FLOAT:
        copyTyped<float>(array, out, convert);
        return true;
    case VTK_DOUBLE:
        copyTyped<double>(array, out, convert);
        return true;
    default:
        return false;
    }
}

vtkDataArray* scalarsOf(vtkImageData* image)
{
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    if (!scalars || scalars->GetNumberOfComponents() != 1)
        throw LoadError("the reader produced no single-component voxel array");
    return scalars;
}

} // namespace

vtkSmartPointer<vtkImageData> runReader(vtkAlgorithm* reader, const std::filesystem::path& path,
                                        const glm::ivec3& expectedDims, Diagnostics& diagnostics, bool cellData)
{
    vtkNew<EventCollector> collector;
    reader->AddObserver(vtkCommand::ErrorEvent, collector);
    reader->AddObserver(vtkCommand::WarningEvent, collector);
    const std::string where = path.string() + ": ";
    try {
        reader->Update();
    } catch (const std::bad_alloc&) {
        throw LoadError(where + "out of memory while reading the voxel data");
    } catch (const std::length_error&) {
        throw LoadError(where + "the reader failed on an impossible data size; the file is corrupt");
    } catch (const std::exception& e) {
        throw LoadError(where + "the reader failed: " + e.what());
    }
    for (const std::string& w : collector->warnings)
        diagnostics.warn(where + firstLine(w));
    if (!collector->errors.empty())
        throw LoadError(where + "the data could not be read (" + firstLine(collector->errors.front()) +
                        "); the file is truncated or corrupt");
    vtkSmartPointer<vtkImageData> image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
    if (!image)
        throw LoadError(where + "the reader produced no image");
    int dims[3];
    image->GetDimensions(dims);
    if (cellData) {
        // One voxel per cell: the image's points are the cells' corners.
        for (int a = 0; a < 3; ++a)
            dims[a] = std::max(dims[a] - 1, 1);
        vtkDataArray* cells = image->GetCellData()->GetScalars();
        if (!cells && image->GetCellData()->GetNumberOfArrays() > 0)
            cells = image->GetCellData()->GetArray(0);
        auto voxels = vtkSmartPointer<vtkImageData>::New();
        voxels->SetDimensions(dims);
        if (cells)
            voxels->GetPointData()->SetScalars(cells);
        image = voxels;
    }
    if (dims[0] != expectedDims.x || dims[1] != expectedDims.y || dims[2] != expectedDims.z)
        throw LoadError(where + "the reader produced " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                        std::to_string(dims[2]) + " voxels but the header promises " + std::to_string(expectedDims.x) +
                        "x" + std::to_string(expectedDims.y) + "x" + std::to_string(expectedDims.z));
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    const auto expected = static_cast<vtkIdType>(expectedDims.x) * expectedDims.y * expectedDims.z;
    if (!scalars || scalars->GetNumberOfTuples() != expected || scalars->GetNumberOfComponents() != 1)
        throw LoadError(where + "the reader produced an incomplete voxel array; the file is truncated or corrupt");
    return image;
}

void copyScalars(vtkImageData* image, std::vector<float>& out)
{
    if (!dispatch(scalarsOf(image), out, [](auto v) { return static_cast<float>(v); }))
        throw LoadError("unsupported voxel type");
}

void copyScalars(vtkImageData* image, std::vector<std::int64_t>& out, const std::filesystem::path& path)
{
    bool fractional = false;
    const auto convert = [&](auto v) -> std::int64_t {
        const double d = static_cast<double>(v);
        if (!std::isfinite(d) || d != std::floor(d) || std::abs(d) > 9.0e15) {
            fractional = true;
            return 0;
        }
        return static_cast<std::int64_t>(d);
    };
    if (!dispatch(scalarsOf(image), out, convert))
        throw LoadError(path.string() + ": unsupported voxel type for a label map");
    if (fractional)
        throw LoadError(path.string() + ": a label map must hold integer values, but this one holds fractional or "
                                        "non-finite values; is it a CT image or a probability map?");
}

} // namespace ves::detail
