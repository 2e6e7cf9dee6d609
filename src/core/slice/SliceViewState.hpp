#pragma once
// What the window's slice views show, shared by the window, its session files and the tests: the
// layout of the views, the point the three slices pass through (the crosshair), the CT window and
// how the label map is drawn. Plain data, no Qt; the views derive their SliceGeometry from it.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/model/Volume.hpp"
#include "core/slice/SliceGeometry.hpp"
#include "core/slice/SliceImage.hpp"

namespace ves {

// Only3d: the 3D view alone (the default); FourUp: the 3D view and the axial, coronal and sagittal
// slices in a 2 x 2 grid; OneSlice: one slice (SliceViewState::largeSlice) filling the view area.
enum class ViewLayout { Only3d, FourUp, OneSlice };
std::string toString(ViewLayout layout); // "3d", "four-up", "one-slice"
std::optional<ViewLayout> viewLayoutFromString(const std::string& name);

inline constexpr std::array<SliceOrientation, 3> kSliceOrientations{SliceOrientation::Axial, SliceOrientation::Coronal,
                                                                    SliceOrientation::Sagittal};

// Colour of an orientation's frame, crosshair line and plane outline in 3D, linear RGB (the 3D
// Slicer convention: axial red, coronal green, sagittal yellow).
glm::vec3 sliceColor(SliceOrientation orientation);

struct SliceViewState {
    ViewLayout layout = ViewLayout::Only3d;
    SliceOrientation largeSlice = SliceOrientation::Axial; // the slice of the OneSlice layout
    // World point (RAS mm) the three slices pass through; none: the centre of the volume.
    std::optional<glm::dvec3> crosshairMm;
    CtWindow window = kSoftTissueWindow;
    SliceLabelMode labels = SliceLabelMode::Fill;
    bool planesIn3d = true; // the 3D view outlines the three slice planes (in layouts with slices)
    // Per view (kSliceOrientations order): labels with leader lines around the body, laid out as
    // in the 3D view (core/labels); off by default, since the slices show the label map already.
    std::array<bool, 3> leaderLabels{false, false, false};
};

// Whether the view of `orientation` shows labels with leader lines.
inline bool leaderLabelsShown(const SliceViewState& state, SliceOrientation orientation)
{
    return state.leaderLabels[static_cast<std::size_t>(orientation)];
}

// The point the slices of `grid` pass through: each coordinate of the crosshair moved to the
// nearest slice position of the orientation whose normal is that axis (so it lies on a voxel
// centre along every normal and inside the volume's range); the centre slices without one.
glm::dvec3 crosshairPointMm(const SliceViewState& state, const VolumeGrid& grid);
// The slice of `orientation` through crosshairPointMm, at the natural size.
SliceGeometry sliceThroughCrosshair(const SliceViewState& state, const VolumeGrid& grid, SliceOrientation orientation);
// Moves the slice of `orientation` by `slices` steps (one voxel each, clamped to the volume),
// leaving the other two where they are.
void stepSlice(SliceViewState& state, const VolumeGrid& grid, SliceOrientation orientation, int slices);

// A point inside the structures `segments` (dense indices) to put the crosshair on: of their
// voxels, the one nearest to their centroid (so that the slices through it cut them, whatever
// their shape); nullopt when none has a voxel.
std::optional<glm::dvec3> segmentsCentreVoxelMm(const LabelMap& labels, const std::vector<std::size_t>& segments);

// The window after a right-button drag of (dxPx, dyPx) pixels, as radiology viewers do it: right
// widens, left narrows, down raises the level (darker), up lowers it; the rate grows with the
// width so that a lung window and a brain window both move by a fair amount per pixel. The width
// stays within kMinWindowWidthHu..kMaxWindowWidthHu and the level within +-kMaxWindowLevelHu.
inline constexpr double kMinWindowWidthHu = 1.0, kMaxWindowWidthHu = 10000.0, kMaxWindowLevelHu = 5000.0;
CtWindow draggedWindow(const CtWindow& start, double dxPx, double dyPx);

} // namespace ves
