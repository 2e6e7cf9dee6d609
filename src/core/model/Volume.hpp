#pragma once
// Volumes on a voxel grid placed in patient space. World space is RAS (+x right, +y anterior,
// +z superior) in millimetres, the NIfTI convention; DICOM (LPS) is converted on load.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace ves {

enum class ScalarType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };
std::string toString(ScalarType type);

// A voxel grid: dims and the affine map from voxel indices (i, j, k; voxel centres at integer
// indices) to world millimetres.
struct VolumeGrid {
    glm::ivec3 dims{0};
    glm::dmat4 voxelToWorld{1.0};

    std::size_t voxelCount() const;
    // Length in mm of one step along each voxel axis.
    glm::dvec3 spacingMm() const;
    double minSpacingMm() const;
    // World position of voxel (i, j, k).
    glm::dvec3 worldOf(const glm::dvec3& voxel) const;
    // True when both grids cover the same voxel centres in the same order (tolerance in mm).
    bool sameGridAs(const VolumeGrid& other, double toleranceMm = 1e-3) const;
    // True when the grids cover the same physical voxel centres, maybe in another axis order or
    // direction (a permutation and flip of the index axes).
    bool samePhysicalGridAs(const VolumeGrid& other, double toleranceMm = 1e-3) const;
    std::string describe() const;
};

// A CT (or any scalar) volume. Values in Hounsfield units for CT, x fastest, then y, then z.
struct Volume {
    VolumeGrid grid;
    ScalarType sourceType = ScalarType::Float32;
    std::vector<float> values;

    std::size_t index(int i, int j, int k) const
    {
        return static_cast<std::size_t>(i) +
               static_cast<std::size_t>(grid.dims.x) *
                   (static_cast<std::size_t>(j) + static_cast<std::size_t>(grid.dims.y) * static_cast<std::size_t>(k));
    }
    float at(int i, int j, int k) const { return values[index(i, j, k)]; }
    // Smallest and largest value (0, 0 for an empty volume).
    std::pair<float, float> valueRange() const;
};

// A label map remapped to dense segment indices: index 0 is background (label value 0),
// indices 1..n correspond to labelValues[1..n] in increasing order of value.
struct LabelMap {
    VolumeGrid grid;
    ScalarType sourceType = ScalarType::UInt8;
    std::vector<std::uint16_t> segmentIndex;
    std::vector<std::int64_t> labelValues{0}; // labelValues[segment] = value in the file
    std::vector<std::size_t> voxelCounts{0};  // voxels per segment

    std::size_t segmentCount() const { return labelValues.size(); } // includes background
    std::uint16_t at(int i, int j, int k) const
    {
        return segmentIndex[static_cast<std::size_t>(i) +
                            static_cast<std::size_t>(grid.dims.x) *
                                (static_cast<std::size_t>(j) +
                                 static_cast<std::size_t>(grid.dims.y) * static_cast<std::size_t>(k))];
    }
    // Segment index of a label value, or -1 when the value does not occur.
    int segmentOfValue(std::int64_t value) const;
};

// Builds a dense label map from raw label values (any integer range; T one of the integer types
// up to 64 bits). Throws LoadError when there are more than 65535 distinct non-zero values.
template <typename T>
LabelMap makeLabelMap(const VolumeGrid& grid, ScalarType sourceType, const std::vector<T>& rawValues,
                      const std::string& sourceName);
LabelMap makeLabelMap(const VolumeGrid& grid, ScalarType sourceType, const std::vector<std::int64_t>& rawValues,
                      const std::string& sourceName);

// Resamples `labels` onto `target` when both describe the same physical grid in another axis
// order or direction. Throws LoadError naming `sourceName` when the grids differ physically.
LabelMap alignLabelMapToGrid(const LabelMap& labels, const VolumeGrid& target, const std::string& sourceName);

} // namespace ves
