#pragma once
// DICOM series through GDCM (docs/RELIABILITY.md): files grouped by series, slices sorted
// by Image Position (Patient) along the slice normal, spacing from those positions, rescale
// slope/intercept applied, any transfer syntax GDCM decodes.
#include <filesystem>
#include <vector>

#include "core/io/VolumeIO.hpp"

namespace ves::detail {

struct DicomVolume {
    VolumeGrid grid;
    ScalarType sourceType = ScalarType::Int16;
    std::vector<float> values;
};

// `path` is a folder, one file of a series, or a DICOMDIR. A folder: every file in it (not
// recursive); when it holds a DICOMDIR or no slice, also the files in its subfolders (a disc's
// layout), a few levels deep. Several series: the one with the most slices is read, with a warning.
// A file: the series of that file, from the files of its folder; the others are left out with a
// warning. A DICOMDIR: as its folder. Slices without Image Position (Patient) are stacked by
// Instance Number with a warning; a gantry-tilted series keeps its shear (a sheared voxelToWorld).
DicomVolume readDicomSeries(const std::filesystem::path& path, Diagnostics& diagnostics, const LoadLimits& limits);

} // namespace ves::detail
