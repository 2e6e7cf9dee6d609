#pragma once
// 3D Slicer segmentations (.seg.nrrd): a NRRD label map whose key/value header lines
// ("Segment0_Name:=liver") name and colour each segment. The voxels load like any NRRD label map;
// this reads the segment table and turns it into an anatomy description.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/model/Anatomy.hpp"

namespace ves {

struct SlicerSegment {
    int number = 0;                 // N of the Segment<N>_ keys
    std::string id;                 // Segment<N>_ID, e.g. "Segment_1"
    std::string name;               // Segment<N>_Name
    std::optional<glm::vec3> color; // Segment<N>_Color, three numbers 0..1
    std::int64_t labelValue = 1;    // Segment<N>_LabelValue: the voxel value of the segment
    int layer = 0;                  // Segment<N>_Layer: index into the 4th (list) axis
};

struct SlicerSegmentation {
    std::vector<SlicerSegment> segments; // in Segment<N> order
};

// The key/value pairs ("key:=value") of a NRRD header (.nrrd or .nhdr), in file order. Reads the
// header only. Throws LoadError when the file cannot be read.
std::vector<std::pair<std::string, std::string>> readNrrdKeyValues(const std::filesystem::path& path);

// The segment table of a 3D Slicer segmentation, or nullopt for a NRRD without Segment<N>_ keys.
// Throws LoadError naming the file for a segmentation that cannot be used as one label map: several
// layers (a 4D NRRD: Slicer stores overlapping segments in separate layers), a segment without a
// name, a colour that is not three numbers 0..1, a label value that is not an integer > 0, or two
// segments with one label value.
std::optional<SlicerSegmentation> readSlicerSegmentation(const std::filesystem::path& path);

// A description with one label per segment (caption = name, colour, id = label value) under a
// root group named `title`.
Anatomy buildSlicerSegmentationAnatomy(const SlicerSegmentation& segmentation, const std::string& title);

} // namespace ves
