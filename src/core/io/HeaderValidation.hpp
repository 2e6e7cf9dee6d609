#pragma once
// Our own header checks, run before any VTK reader sees a file (docs/RELIABILITY.md).
// Each returns the grid, type and layout the header promises, with checked 64-bit arithmetic,
// and throws LoadError for anything the VTK 9.1 readers would crash on or misread.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/io/VolumeIO.hpp"
#include "core/io/VoxelDecoding.hpp"

namespace ves::detail {

struct ValidatedHeader {
    VolumeGrid grid;
    ScalarType type = ScalarType::Float32;
    int bytesPerVoxel = 4;
    double slope = 1.0; // value = stored * slope + intercept
    double intercept = 0.0;
    std::vector<NiftiExtension> extensions;
    // Where the voxels are, for our own decoder (core/io/VoxelDecoding): NIfTI, NRRD and MetaImage.
    // VTI files leave it empty and go through VTK's reader.
    std::optional<VoxelLayout> layout;
    std::vector<std::string> warnings; // for the load's diagnostics, each naming the file
    bool vtiCellData = false;          // a VTI whose values are on cells: one voxel per cell
};

// Size of the voxel data in bytes, or throws when dims are not positive, the product overflows
// 64-bit arithmetic, or it exceeds the limit.
std::uint64_t checkedVoxelCount(const glm::ivec3& dims, const LoadLimits& limits, const std::string& where);
int bytesOf(ScalarType type);

// The header of a two-file NIfTI when `path` names its .img (or .img.gz), else `path`.
std::filesystem::path niftiHeaderFileOf(const std::filesystem::path& path);
ValidatedHeader validateNifti(const std::filesystem::path& path, const LoadLimits& limits);
ValidatedHeader validateMetaImage(const std::filesystem::path& path, const LoadLimits& limits);
ValidatedHeader validateNrrd(const std::filesystem::path& path, const LoadLimits& limits);
ValidatedHeader validateVti(const std::filesystem::path& path, const LoadLimits& limits);

// LPS (DICOM, ITK) to RAS (our world space): negate x and y.
glm::dmat4 lpsToRas(const glm::dmat4& voxelToLps);

} // namespace ves::detail
