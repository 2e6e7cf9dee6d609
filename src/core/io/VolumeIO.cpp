#include "core/io/VolumeIO.hpp"

#include <algorithm>
#include <clocale>
#include <cmath>
#include <fstream>
#include <string_view>

#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkMetaImageReader.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>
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

// Raw voxels of any supported file, with the grid our own header check computed.
struct RawRead {
    VolumeGrid grid;
    ScalarType type = ScalarType::Float32;
    double slope = 1.0, intercept = 0.0;
    vtkSmartPointer<vtkImageData> image; // null for DICOM
    std::vector<float> dicomValues;      // DICOM: rescaled values
};

RawRead readRaw(const fs::path& path, Diagnostics& diagnostics, const LoadLimits& limits)
{
    const CNumericLocale cLocale;
    RawRead raw;
    const VolumeFormat format = detectVolumeFormat(path);
    if (format == VolumeFormat::DicomSeries) {
        DicomVolume dicom = readDicomSeries(path, diagnostics, limits);
        raw.grid = dicom.grid;
        raw.type = dicom.sourceType;
        raw.dicomValues = std::move(dicom.values);
        return raw;
    }
    ValidatedHeader header;
    switch (format) {
    case VolumeFormat::Nifti: {
        header = validateNifti(path, limits);
        vtkNew<vtkNIFTIImageReader> reader;
        reader->SetFileName(path.string().c_str());
        raw.image = runReader(reader, path, header.grid.dims, diagnostics);
        if (reader->GetQFac() < 0.0) {
            // VTK reversed the slice order; keep our matrix in step with its voxel order.
            glm::dmat4 flip(1.0);
            flip[2][2] = -1.0;
            flip[3][2] = header.grid.dims.z - 1.0;
            header.grid.voxelToWorld = header.grid.voxelToWorld * flip;
        }
        break;
    }
    case VolumeFormat::MetaImage: {
        header = validateMetaImage(path, limits);
        vtkNew<vtkMetaImageReader> reader;
        reader->SetFileName(path.string().c_str());
        raw.image = runReader(reader, path, header.grid.dims, diagnostics);
        break;
    }
    case VolumeFormat::Nrrd: {
        header = validateNrrd(path, limits);
        vtkNew<vtkNrrdReader> reader;
        reader->SetFileName(path.string().c_str());
        raw.image = runReader(reader, path, header.grid.dims, diagnostics);
        break;
    }
    case VolumeFormat::VtkImage: {
        header = validateVti(path, limits);
        vtkNew<vtkXMLImageDataReader> reader;
        reader->SetFileName(path.string().c_str());
        raw.image = runReader(reader, path, header.grid.dims, diagnostics);
        break;
    }
    case VolumeFormat::DicomSeries:
        break;
    }
    raw.grid = header.grid;
    raw.type = header.type;
    raw.slope = header.slope;
    raw.intercept = header.intercept;
    return raw;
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
    if (endsWith(name, ".nii") || endsWith(name, ".nii.gz"))
        return VolumeFormat::Nifti;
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
    throw LoadError(
        path.string() +
        ": unknown volume format; open a .nii, .nii.gz, .mha, .mhd, .nrrd, .nhdr or .vti file, or a DICOM folder");
}

Volume loadVolume(const fs::path& path, Diagnostics& diagnostics, const LoadLimits& limits)
{
    RawRead raw = readRaw(path, diagnostics, limits);
    Volume volume;
    volume.grid = raw.grid;
    volume.sourceType = raw.type;
    if (raw.image)
        copyScalars(raw.image, volume.values);
    else
        volume.values = std::move(raw.dicomValues);
    raw.image = nullptr;
    if (raw.slope != 1.0 || raw.intercept != 0.0)
        for (float& v : volume.values)
            v = static_cast<float>(v * raw.slope + raw.intercept);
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
    RawRead raw = readRaw(path, diagnostics, limits);
    std::vector<std::int64_t> values;
    if (raw.image) {
        copyScalars(raw.image, values, path);
    } else {
        values.reserve(raw.dicomValues.size());
        for (const float v : raw.dicomValues)
            values.push_back(static_cast<std::int64_t>(std::lround(v)));
    }
    raw.image = nullptr;
    return makeLabelMap(raw.grid, raw.type, values, path.string());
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
