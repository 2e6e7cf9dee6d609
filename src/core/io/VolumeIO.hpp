#pragma once
// Reading CT volumes and label maps: NIfTI (.nii, .nii.gz), MetaImage (.mha, .mhd), NRRD (.nrrd,
// .nhdr), VTK image (.vti) and DICOM series (a folder). Every file is validated by our own header
// checks before a VTK reader sees it (docs/RELIABILITY.md, "The hostile-input catalogue"), reader errors are caught and
// the result is checked against the header. Failures throw LoadError naming the file and problem.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/model/Volume.hpp"

namespace ves {

enum class VolumeFormat { Nifti, MetaImage, Nrrd, VtkImage, DicomSeries };

struct LoadLimits {
    // Largest voxel count accepted; protects memory and the GPU budget (2^28 voxels = 1 GiB as float).
    std::uint64_t maxVoxels = std::uint64_t(1) << 28;
};

// A NIfTI header extension (ecode and raw content), e.g. TotalSegmentator's label table.
struct NiftiExtension {
    int code = 0;
    std::string content;
};

// Format from the path: a folder is a DICOM series, else by extension. Throws for unknown ones.
VolumeFormat detectVolumeFormat(const std::filesystem::path& path);

Volume loadVolume(const std::filesystem::path& path, Diagnostics& diagnostics, const LoadLimits& limits = {});
LabelMap loadLabelMap(const std::filesystem::path& path, Diagnostics& diagnostics, const LoadLimits& limits = {});
// Header extensions of a NIfTI-1 file (empty for files without any).
std::vector<NiftiExtension> readNiftiExtensions(const std::filesystem::path& path);

// Writers used by tests and tools (round trips): NIfTI-1 (.nii or .nii.gz by extension), MetaImage,
// NRRD and VTK image, through the VTK writers where VTK has one.
void writeVolume(const Volume& volume, const std::filesystem::path& path);
void writeLabelMap(const LabelMap& labels, const std::filesystem::path& path);

} // namespace ves
