#pragma once
// A cross-section rendered on the CPU: CT grey values under a window, the segments of the label
// map drawn over them in their scene colours and states, and the segment under every pixel (for
// picking and ID maps). The frame comes from SliceGeometry; the pixels are ready to show or save.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/labels/IdImage.hpp"
#include "core/model/CtWindow.hpp"
#include "core/model/Scene.hpp"
#include "core/model/Volume.hpp"
#include "core/slice/SliceGeometry.hpp"

namespace ves {

enum class SliceLabelMode { Fill, Outline, None };
std::string toString(SliceLabelMode mode); // "fill", "outline", "none"
std::optional<SliceLabelMode> sliceLabelModeFromString(const std::string& name);

// How segments are drawn: a fill blends the segment colour over the grey value with the opacity;
// an outline is opaque (the ghosted one blends with ghostedOutlineOpacity). The selected and the
// highlighted segments are outlined in `selectionColor` whatever the mode (except None).
struct SliceStyle {
    CtWindow window = kSoftTissueWindow;
    SliceLabelMode labels = SliceLabelMode::Fill;
    float fillOpacity = 0.4f;
    float ghostedFillOpacity = 0.12f;
    float ghostedOutlineOpacity = 0.35f;
    glm::vec3 selectionColor = kSelectionColor;
};

// The CT value at a world point (trilinear between voxel centres, the border voxels extended by
// half a voxel), or nullopt outside the volume's voxels.
std::optional<double> sampleCtHu(const Volume& ct, const glm::dvec3& worldMm);
// The dense segment index at a world point (nearest voxel), 0 outside the label map.
std::uint16_t sampleSegment(const LabelMap& labels, const glm::dvec3& worldMm);

// The least CT value of a slice pixel that counts as body rather than the air around it, HU (air
// is about -1000, lung about -850; fat -100).
inline constexpr double kBodyMinHu = -500.0;

struct SliceImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;        // 4 bytes a pixel, top row first; alpha always 255
    std::vector<std::uint16_t> segments;   // dense segment index a pixel (0: unlabelled or outside)
    std::vector<std::int64_t> labelValues; // segment -> label value in the file (copied from the map)
    // Non-zero where the pixel shows the body: inside the CT with a value of at least kBodyMinHu,
    // or on a segment of the label map (what labels are placed around, like the rendered
    // foreground of a 3D view).
    std::vector<std::uint8_t> body;

    // Dense segment index under pixel (column, row) whatever its state (hidden ones too, so that
    // callers decide what is pickable); -1 outside the image.
    int segmentAt(const glm::ivec2& pixel) const;
    // The label value of the file under every pixel, top row first (0: unlabelled or outside).
    std::vector<std::int64_t> labelValueMap() const;
};

// The dense segment index under the centre of every pixel, top row first.
std::vector<std::uint16_t> sampleSliceSegments(const SliceGeometry& geometry, const LabelMap& labels);
// Pixels whose segment is not 0 and differs from that of a 4-neighbour inside the image.
std::vector<bool> segmentOutlinePixels(int width, int height, const std::vector<std::uint16_t>& segments);

// Renders the slice: grey values of `ct` (black outside it), and, when `labels` is given (on any
// grid) and the style asks for them, the segments in the colours and states of `scene`
// (scene.segments indexed by the label map's dense segment index): hidden ones not drawn, ghosted
// ones faint, the selected one outlined in the selection colour.
SliceImage renderSlice(const SliceGeometry& geometry, const Volume& ct, const LabelMap* labels, const Scene& scene,
                       const SliceStyle& style = {});

// The slice as the label layout reads it (the same layout as the 3D view's labels): the body as
// foreground, each pixel's segment unless the scene hides it (its pixels are then unlabelled
// body). `image.segments` must be indices into scene.segments (others count as unlabelled).
IdImage sliceIdImage(const SliceImage& image, const Scene& scene);

} // namespace ves
