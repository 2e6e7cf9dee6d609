#pragma once
// Volumes on a voxel grid placed in patient space. World space is RAS (+x right, +y anterior,
// +z superior) in millimetres, the NIfTI convention; DICOM (LPS) is converted on load.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace ves {

struct Diagnostics;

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
    // Smallest distance between neighbouring planes of voxel centres (the smallest spacing on an
    // orthogonal grid; on a sheared one it can be shorter than every axis length).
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

// The axis-aligned world box (mm) around the outer corners of the grid's voxels (their centres
// half a voxel out), whatever the grid's orientation.
void voxelBoxMm(const VolumeGrid& grid, glm::dvec3& lowMm, glm::dvec3& highMm);

// Half the longest of the four diagonals of the parallelepiped spanned by `axes` (world mm): the
// radius of a sphere about its centre that holds it, also when the axes are sheared.
double halfLongestDiagonalMm(const glm::dmat3& axes);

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

// Two grids count as one when every corner of one lies within this fraction of the smallest voxel
// spacing (of either grid) from the same corner of the other: a quarter voxel, so a nearest-voxel
// lookup still finds the same voxel, while float rounding and tiny shears in exporters' affines
// (0.08 mm on a 0.8 mm grid) are forgiven.
inline constexpr double kSameGridVoxelFraction = 0.25;
// That tolerance in mm for the two grids.
double sameGridToleranceMm(const VolumeGrid& a, const VolumeGrid& b);

// Where the voxels of grid `from` fall in grid `to`: on its lattice (every voxel centre of `from`
// is a voxel centre of `to`, within sameGridToleranceMm), maybe in another axis order or direction,
// maybe a sub-box (a cropped segmentation) or a box reaching outside `to`.
struct GridPlacement {
    bool onLattice = false;
    std::array<int, 3> axisOf{0, 1, 2}; // axis of `to` along which each axis of `from` runs
    std::array<int, 3> step{1, 1, 1};   // +1 or -1: index direction of `to` along that axis
    glm::ivec3 offset{0};               // index in `to` of voxel (0, 0, 0) of `from`
    glm::ivec3 boxLow{0}, boxHigh{0};   // the box `from` covers, in `to`'s indices (inclusive)
    bool sameVoxels = false;            // the same box as `to` (maybe permuted or flipped)
    bool identity = false;              // the same voxels in the same order
    // When not on the lattice: the numbers that differ, e.g. "corner (511, 511, 399) is 3.2 mm
    // from the CT's; spacing 0.8x0.8x5 vs 0.8x0.8x2.5 mm", with enough digits to tell them apart.
    std::string difference;

    bool insideTarget(const glm::ivec3& toDims) const
    {
        return glm::all(glm::greaterThanEqual(boxLow, glm::ivec3(0))) && glm::all(glm::lessThan(boxHigh, toDims));
    }
};
// `toName` names grid `to` in `difference` ("CT", "first mask").
GridPlacement placeGrid(const VolumeGrid& from, const VolumeGrid& to, std::string_view toName = "CT");

// Puts `labels` onto `target`: as it is when the grids are the same (within the tolerance
// above), permuted or flipped when they are the same voxels in another order, placed into the
// target with background around it when it is a sub-box of the target's lattice, and cropped when
// it reaches outside the target. Placing and cropping add a warning to `diagnostics` (with the
// voxel offset and the labelled voxels lost). Throws LoadError naming `sourceName` and the numbers
// that differ when `labels` is not on the target's lattice or does not overlap it.
LabelMap alignLabelMapToGrid(const LabelMap& labels, const VolumeGrid& target, const std::string& sourceName,
                             Diagnostics& diagnostics);

} // namespace ves
