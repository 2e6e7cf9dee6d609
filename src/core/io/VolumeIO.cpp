#include "core/io/VolumeIO.hpp"

#include <algorithm>
#include <clocale>
#include <cmath>
#include <fstream>
#include <limits>
#include <string_view>
#include <type_traits>

#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

#include "core/io/DicomSeries.hpp"
#include "core/io/HeaderValidation.hpp"
#include "core/io/VtkReading.hpp"
#include "core/util/Strings.hpp"

namespace ves {

namespace fs = std::filesystem;
using namespace detail;

namespace {

std::string lowerName(const fs::path& path)
{
    return toLowerAscii(path.filename().string());
}

// VTK 9.1 parses numbers with the C library; a comma-decimal locale silently breaks spacings.
struct CNumericLocale {
    CNumericLocale() { std::setlocale(LC_NUMERIC, "C"); }
};

// A value as float: beyond float's range it becomes an infinity (replaced later with a warning),
// not the undefined result of the conversion.
float toFloat(double v)
{
    constexpr double kMax = std::numeric_limits<float>::max();
    if (v > kMax)
        return std::numeric_limits<float>::infinity();
    if (v < -kMax)
        return -std::numeric_limits<float>::infinity();
    return static_cast<float>(v);
}

// The header check of a file our own decoder reads (its layout set), or of a VTI file.
ValidatedHeader validateHeader(const fs::path& path, VolumeFormat format, const LoadLimits& limits)
{
    switch (format) {
    case VolumeFormat::Nifti:
        return validateNifti(path, limits);
    case VolumeFormat::MetaImage:
        return validateMetaImage(path, limits);
    case VolumeFormat::Nrrd:
        return validateNrrd(path, limits);
    case VolumeFormat::VtkImage:
        return validateVti(path, limits);
    case VolumeFormat::DicomSeries:
        break;
    }
    throw LoadError(path.string() + ": not a single-file volume format");
}

// VTK's XML reader for a VTI file, checked against our header check.
vtkSmartPointer<vtkImageData> readVti(const fs::path& path, const ValidatedHeader& header, Diagnostics& diagnostics)
{
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.string().c_str());
    return runReader(reader, path, header.grid.dims, diagnostics, header.vtiCellData);
}

// Reads a CT of any format into `volume.values` (float, rescaled), in one pass for the formats we
// decode ourselves.
void readVolumeValues(const fs::path& path, Volume& volume, Diagnostics& diagnostics, const LoadLimits& limits)
{
    const VolumeFormat format = detectVolumeFormat(path);
    if (format == VolumeFormat::DicomSeries) {
        DicomVolume dicom = readDicomSeries(path, diagnostics, limits);
        volume.grid = dicom.grid;
        volume.sourceType = dicom.sourceType;
        volume.values = std::move(dicom.values);
        return;
    }
    const ValidatedHeader header = validateHeader(path, format, limits);
    for (const std::string& w : header.warnings)
        diagnostics.warn(w);
    volume.grid = header.grid;
    volume.sourceType = header.type;
    const std::size_t count = header.grid.voxelCount();
    const double slope = header.slope, intercept = header.intercept;
    const bool rescale = slope != 1.0 || intercept != 0.0;
    if (header.layout) {
        volume.values.resize(count);
        float* out = volume.values.data();
        decodeVoxels(*header.layout, header.type, count, path.string(),
                     [&](const auto* values, std::size_t n, std::size_t first) {
                         using T = std::remove_cv_t<std::remove_reference_t<decltype(*values)>>;
                         float* dst = out + first;
                         if (rescale)
                             for (std::size_t i = 0; i < n; ++i)
                                 dst[i] = toFloat(static_cast<double>(values[i]) * slope + intercept);
                         else if constexpr (std::is_same_v<T, double>)
                             for (std::size_t i = 0; i < n; ++i)
                                 dst[i] = toFloat(values[i]);
                         else
                             for (std::size_t i = 0; i < n; ++i)
                                 dst[i] = static_cast<float>(values[i]); // defined for every integer
                     });
        return;
    }
    vtkSmartPointer<vtkImageData> image = readVti(path, header, diagnostics);
    copyScalars(image, volume.values);
    image = nullptr;
    if (rescale)
        for (float& v : volume.values)
            v = static_cast<float>(v * slope + intercept);
}

// The integer label values of a label map file of element type T, as a dense label map; fails for
// fractional values.
template <typename T> LabelMap decodeLabels(const fs::path& path, const ValidatedHeader& header)
{
    std::vector<T> values(header.grid.voxelCount());
    bool fractional = false;
    decodeVoxels(*header.layout, header.type, values.size(), path.string(),
                 [&](const auto* v, std::size_t n, std::size_t first) {
                     for (std::size_t i = 0; i < n; ++i) {
                         const double d = static_cast<double>(v[i]) * header.slope + header.intercept;
                         if constexpr (std::is_integral_v<T> && sizeof(T) <= 4) {
                             if (header.slope == 1.0 && header.intercept == 0.0) {
                                 values[first + i] = static_cast<T>(v[i]);
                                 continue;
                             }
                         }
                         if (!std::isfinite(d) || d != std::floor(d) || std::abs(d) > 9.0e15) {
                             fractional = true;
                             values[first + i] = 0;
                         } else {
                             values[first + i] = static_cast<T>(d);
                         }
                     }
                 });
    if (fractional)
        throw LoadError(path.string() + ": a label map must hold integer values, but this one holds fractional or "
                                        "non-finite values; is it a CT image or a probability map?");
    return makeLabelMap(header.grid, header.type, values, path.string());
}

} // namespace

VolumeFormat detectVolumeFormat(const fs::path& path)
{
    std::error_code ec;
    if (!fs::exists(path, ec))
        throw LoadError(path.string() + ": file or folder not found; check the path");
    if (fs::is_directory(path, ec))
        return VolumeFormat::DicomSeries;
    const std::string name = lowerName(path);
    if (endsWith(name, ".nii") || endsWith(name, ".nii.gz") || endsWith(name, ".hdr") || endsWith(name, ".hdr.gz") ||
        endsWith(name, ".img") || endsWith(name, ".img.gz"))
        return VolumeFormat::Nifti; // .hdr / .img: a two-file NIfTI pair
    if (endsWith(name, ".mha") || endsWith(name, ".mhd"))
        return VolumeFormat::MetaImage;
    if (endsWith(name, ".nrrd") || endsWith(name, ".nhdr"))
        return VolumeFormat::Nrrd;
    if (endsWith(name, ".vti"))
        return VolumeFormat::VtkImage;
    if (endsWith(name, ".dcm") || name == "dicomdir")
        return VolumeFormat::DicomSeries;
    // A DICOM file of any name: the "DICM" marker after the 128-byte preamble.
    {
        std::ifstream in(path, std::ios::binary);
        char magic[4] = {};
        in.seekg(128);
        if (in.read(magic, 4) && std::string_view(magic, 4) == "DICM")
            return VolumeFormat::DicomSeries;
    }
    throw LoadError(path.string() + ": unknown volume format; open a .nii, .nii.gz, .hdr/.img, .mha, .mhd, .nrrd, "
                                    ".nhdr or .vti file, or a DICOM folder");
}

Volume loadVolume(const fs::path& path, Diagnostics& diagnostics, const LoadLimits& limits)
{
    const CNumericLocale cLocale;
    Volume volume;
    readVolumeValues(path, volume, diagnostics, limits);
    std::size_t nonFinite = 0;
    float lowest = 0.0f;
    bool haveLowest = false;
    for (const float v : volume.values) {
        if (!std::isfinite(v))
            ++nonFinite;
        else if (!haveLowest || v < lowest) {
            lowest = v;
            haveLowest = true;
        }
    }
    if (nonFinite > 0 && !haveLowest)
        throw LoadError(path.string() + ": all " + std::to_string(nonFinite) +
                        " voxels are NaN or infinite; there is nothing to show (is this a broken export or a "
                        "probability map instead of a CT?)");
    if (nonFinite > 0) {
        for (float& v : volume.values)
            if (!std::isfinite(v))
                v = lowest;
        diagnostics.warn(path.string() + ": " + std::to_string(nonFinite) +
                         " voxels were NaN or infinite and were replaced by the lowest finite value (" +
                         std::to_string(lowest) + ")");
    }
    return volume;
}

LabelMap loadLabelMap(const fs::path& path, Diagnostics& diagnostics, const LoadLimits& limits)
{
    const CNumericLocale cLocale;
    const VolumeFormat format = detectVolumeFormat(path);
    if (format == VolumeFormat::DicomSeries) {
        DicomVolume dicom = readDicomSeries(path, diagnostics, limits);
        std::vector<std::int64_t> values;
        values.reserve(dicom.values.size());
        for (const float v : dicom.values)
            values.push_back(static_cast<std::int64_t>(std::lround(v)));
        return makeLabelMap(dicom.grid, dicom.sourceType, values, path.string());
    }
    const ValidatedHeader header = validateHeader(path, format, limits);
    for (const std::string& w : header.warnings)
        diagnostics.warn(w);
    if (!header.layout) {
        std::vector<std::int64_t> values;
        vtkSmartPointer<vtkImageData> image = readVti(path, header, diagnostics);
        copyScalars(image, values, path);
        image = nullptr;
        return makeLabelMap(header.grid, header.type, values, path.string());
    }
    // Decoded into the file's own integer type (an 8-bit label map takes one byte per voxel here).
    if (header.slope != 1.0 || header.intercept != 0.0)
        return decodeLabels<std::int64_t>(path, header);
    switch (header.type) {
    case ScalarType::Int8:
        return decodeLabels<std::int8_t>(path, header);
    case ScalarType::UInt8:
        return decodeLabels<std::uint8_t>(path, header);
    case ScalarType::Int16:
        return decodeLabels<std::int16_t>(path, header);
    case ScalarType::UInt16:
        return decodeLabels<std::uint16_t>(path, header);
    case ScalarType::Int32:
        return decodeLabels<std::int32_t>(path, header);
    case ScalarType::UInt32:
        return decodeLabels<std::uint32_t>(path, header);
    default:
        return decodeLabels<std::int64_t>(path, header);
    }
}

std::vector<NiftiExtension> readNiftiExtensions(const fs::path& path)
{
    return validateNifti(path, LoadLimits{std::numeric_limits<std::uint64_t>::max()}).extensions;
}

namespace {

template <typename T>
vtkSmartPointer<vtkImageData> toImage(const VolumeGrid& grid, const std::vector<T>& values, int vtkType)
{
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(grid.dims.x, grid.dims.y, grid.dims.z);
    image->AllocateScalars(vtkType, 1);
    std::copy(values.begin(), values.end(), static_cast<T*>(image->GetScalarPointer()));
    return image;
}

void writeImage(vtkImageData* image, const VolumeGrid& grid, const fs::path& path)
{
    const CNumericLocale cLocale;
    const std::string name = lowerName(path);
    const glm::dvec3 spacing = grid.spacingMm();
    if (endsWith(name, ".nii") || endsWith(name, ".nii.gz")) {
        image->SetSpacing(spacing.x, spacing.y, spacing.z);
        vtkNew<vtkMatrix4x4> m;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c)
                m->SetElement(r, c, grid.voxelToWorld[c][r] / (c < 3 ? spacing[c] : 1.0));
        vtkNew<vtkNIFTIImageWriter> writer;
        writer->SetInputData(image);
        writer->SetSFormMatrix(m);
        // The qform is a rotation: written only for a proper orthogonal grid (a sheared one, from a
        // gantry-tilted DICOM series, has only its sform).
        const glm::dmat3 axes(grid.voxelToWorld);
        const bool orthogonal = std::abs(glm::dot(axes[0], axes[1])) < 1e-6 * spacing.x * spacing.y &&
                                std::abs(glm::dot(axes[0], axes[2])) < 1e-6 * spacing.x * spacing.z &&
                                std::abs(glm::dot(axes[1], axes[2])) < 1e-6 * spacing.y * spacing.z;
        if (orthogonal && glm::determinant(axes) > 0)
            writer->SetQFormMatrix(m);
        writer->SetFileName(path.string().c_str());
        writer->Write();
        if (writer->GetErrorCode() != 0)
            throw LoadError(path.string() + ": could not write the NIfTI file");
        return;
    }
    if (endsWith(name, ".vti")) {
        image->SetSpacing(spacing.x, spacing.y, spacing.z);
        const glm::dvec3 origin(grid.voxelToWorld[3]);
        image->SetOrigin(origin.x, origin.y, origin.z);
        double direction[9];
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                direction[3 * r + c] = grid.voxelToWorld[c][r] / spacing[c];
        image->SetDirectionMatrix(direction);
        vtkNew<vtkXMLImageDataWriter> writer;
        writer->SetInputData(image);
        writer->SetFileName(path.string().c_str());
        if (writer->Write() != 1)
            throw LoadError(path.string() + ": could not write the VTK image file");
        return;
    }
    throw LoadError(path.string() + ": writing is supported for .nii, .nii.gz and .vti");
}

} // namespace

void writeVolume(const Volume& volume, const fs::path& path)
{
    writeImage(toImage(volume.grid, volume.values, VTK_FLOAT), volume.grid, path);
}

void writeLabelMap(const LabelMap& labels, const fs::path& path)
{
    std::vector<std::uint16_t> values(labels.segmentIndex.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = static_cast<std::uint16_t>(labels.labelValues[labels.segmentIndex[i]]);
    writeImage(toImage(labels.grid, values, VTK_UNSIGNED_SHORT), labels.grid, path);
}

} // namespace ves
