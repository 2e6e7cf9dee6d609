#pragma once
// Where a structure shows best in each slice orientation: the slice through its largest section,
// and a point of it to put the crosshair on. Used to ask quiz questions on slices (a slice that
// shows the structure large) and to take a student to a structure in the slice views.
#include <array>
#include <cstddef>
#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "core/model/Volume.hpp"
#include "core/slice/SliceGeometry.hpp"

namespace ves {

struct SliceSection {
    SliceOrientation orientation = SliceOrientation::Axial;
    // Label-map voxels of the structure in the section (0: the structure has none).
    std::size_t voxels = 0;
    // World point (RAS mm): of the section's voxels, the centre of the one nearest to the
    // section's centroid, so that a slice through it in any orientation cuts the structure.
    glm::dvec3 pointMm{0.0};
};

// Per requested segment (dense index; 0, absent and out-of-range ones are skipped), its largest
// section in the axial, coronal and sagittal orientation (in kSliceOrientations order). A section is
// a plane of the label map's voxels across the voxel axis that runs most nearly along the
// orientation's world normal (on an oblique grid, the plane nearest to a world-axis slice); of
// equal sections the lowest plane wins. Three passes over the label map; memory grows with the
// requested segments times the planes of the three axes.
std::map<int, std::array<SliceSection, 3>> largestSections(const LabelMap& labels, const std::vector<int>& segments);

} // namespace ves
