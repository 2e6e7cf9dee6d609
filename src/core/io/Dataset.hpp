#pragma once
// A data set as the user opens it: CT, optional label map, anatomy description, optional TF.
// One entry point for the app, the CLI and the tests.
#include <filesystem>
#include <optional>
#include <string>

#include "core/io/VolumeIO.hpp"
#include "core/model/Anatomy.hpp"
#include "core/model/TransferFunction.hpp"

namespace ves {

struct DatasetSpec {
    bool phantom = false;
    double phantomVoxelMm = 2.0;
    std::filesystem::path ct;      // file or DICOM folder
    std::filesystem::path labels;  // label map file, or a folder of one-structure masks
    std::filesystem::path anatomy; // anatomy description XML
    std::filesystem::path classes; // TotalSegmentator class list (id and name per line)
    std::filesystem::path tf;      // TF JSON for an unsegmented CT
};

struct Dataset {
    std::string name;
    Volume ct;
    std::optional<LabelMap> labels;
    Anatomy anatomy;
    std::optional<TransferFunction> tf;
};

// Loads everything the spec names. Throws LoadError for any problem; nothing is returned
// half-loaded.
Dataset loadDataset(const DatasetSpec& spec, Diagnostics& diagnostics, const LoadLimits& limits = {});

// A folder of one-structure masks (liver.nii.gz, kidney_left.nii.gz, ...) as one label map with
// TotalSegmentator class names; ids follow the file names in sorted order.
LabelMap combineMaskFolder(const std::filesystem::path& folder, const VolumeGrid* targetGrid,
                           std::vector<struct SegmentClass>& classesOut, Diagnostics& diagnostics,
                           const LoadLimits& limits = {});

} // namespace ves

#include "core/model/Scene.hpp"
namespace ves {
// World-space bounding sphere of a grid's box (voxel edges included).
void boundingSphere(const VolumeGrid& grid, glm::dvec3& centreMm, double& radiusMm);
// The scene a freshly opened data set starts with: description colours, anterior view.
Scene makeInitialScene(const Dataset& data);
} // namespace ves
