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

// `path` is a folder (every file in it, not recursive) or one file of the series (its folder is
// read). Several series in the folder: the one with the most slices is read, with a warning.
DicomVolume readDicomSeries(const std::filesystem::path& path, Diagnostics& diagnostics, const LoadLimits& limits);

} // namespace ves::detail
