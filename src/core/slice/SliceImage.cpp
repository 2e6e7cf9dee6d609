#include "core/slice/SliceImage.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/ParallelFor.hpp"

namespace ves {

namespace {

// World mm to continuous voxel indices (voxel centres at integers), with the inverse computed once.
struct VoxelLocator {
    explicit VoxelLocator(const VolumeGrid& grid) : dims(grid.dims), worldToVoxel(glm::inverse(grid.voxelToWorld)) {}
    glm::dvec3 voxelOf(const glm::dvec3& worldMm) const { return glm::dvec3(worldToVoxel * glm::dvec4(worldMm, 1.0)); }
    // Inside the box of all voxels: within half a voxel of the outer centres.
    bool inside(const glm::dvec3& voxel) const
    {
        return glm::all(glm::greaterThanEqual(voxel, glm::dvec3(-0.5))) &&
               glm::all(glm::lessThan(voxel, glm::dvec3(dims) - 0.5));
    }
    glm::ivec3 dims;
    glm::dmat4 worldToVoxel;
};

std::optional<double> trilinear(const Volume& ct, const VoxelLocator& locator, const glm::dvec3& worldMm)
{
    const glm::dvec3 voxel = locator.voxelOf(worldMm);
    if (!locator.inside(voxel))
        return std::nullopt;
    const glm::dvec3 last = glm::dvec3(locator.dims) - 1.0;
    const glm::dvec3 v = glm::clamp(voxel, glm::dvec3(0.0), last);
    const glm::ivec3 i0 = glm::ivec3(glm::floor(v));
    const glm::ivec3 i1 = glm::min(i0 + 1, locator.dims - 1);
    const glm::dvec3 f = v - glm::dvec3(i0);
    const auto at = [&](int x, int y, int z) { return static_cast<double>(ct.at(x, y, z)); };
    const double c00 = at(i0.x, i0.y, i0.z) * (1 - f.x) + at(i1.x, i0.y, i0.z) * f.x;
    const double c10 = at(i0.x, i1.y, i0.z) * (1 - f.x) + at(i1.x, i1.y, i0.z) * f.x;
    const double c01 = at(i0.x, i0.y, i1.z) * (1 - f.x) + at(i1.x, i0.y, i1.z) * f.x;
    const double c11 = at(i0.x, i1.y, i1.z) * (1 - f.x) + at(i1.x, i1.y, i1.z) * f.x;
    const double c0 = c00 * (1 - f.y) + c10 * f.y;
    const double c1 = c01 * (1 - f.y) + c11 * f.y;
    return c0 * (1 - f.z) + c1 * f.z;
}

std::uint16_t nearest(const LabelMap& labels, const VoxelLocator& locator, const glm::dvec3& worldMm)
{
    const glm::dvec3 voxel = locator.voxelOf(worldMm);
    if (!locator.inside(voxel))
        return 0;
    const glm::ivec3 i = glm::clamp(glm::ivec3(glm::floor(voxel + 0.5)), glm::ivec3(0), locator.dims - 1);
    return labels.at(i.x, i.y, i.z);
}

std::uint8_t toByte(float linear)
{
    return static_cast<std::uint8_t>(std::lround(std::clamp(linear, 0.0f, 1.0f) * 255.0f));
}

} // namespace

std::string toString(SliceLabelMode mode)
{
    switch (mode) {
    case SliceLabelMode::Fill:
        return "fill";
    case SliceLabelMode::Outline:
        return "outline";
    case SliceLabelMode::None:
        return "none";
    }
    return "fill";
}

std::optional<SliceLabelMode> sliceLabelModeFromString(const std::string& name)
{
    for (const SliceLabelMode m : {SliceLabelMode::Fill, SliceLabelMode::Outline, SliceLabelMode::None})
        if (toString(m) == name)
            return m;
    return std::nullopt;
}

std::optional<double> sampleCtHu(const Volume& ct, const glm::dvec3& worldMm)
{
    return trilinear(ct, VoxelLocator(ct.grid), worldMm);
}

std::uint16_t sampleSegment(const LabelMap& labels, const glm::dvec3& worldMm)
{
    return nearest(labels, VoxelLocator(labels.grid), worldMm);
}

int SliceImage::segmentAt(const glm::ivec2& pixel) const
{
    if (pixel.x < 0 || pixel.y < 0 || pixel.x >= width || pixel.y >= height || segments.empty())
        return -1;
    return segments[static_cast<std::size_t>(pixel.y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(pixel.x)];
}

std::vector<std::int64_t> SliceImage::labelValueMap() const
{
    std::vector<std::int64_t> values(segments.size(), 0);
    for (std::size_t p = 0; p < segments.size(); ++p)
        values[p] = segments[p] < labelValues.size() ? labelValues[segments[p]] : 0;
    return values;
}

std::vector<std::uint16_t> sampleSliceSegments(const SliceGeometry& geometry, const LabelMap& labels)
{
    const int width = geometry.widthPx(), height = geometry.heightPx();
    std::vector<std::uint16_t> segments(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    const VoxelLocator locator(labels.grid);
    parallelFor(0, height, [&](int first, int last) {
        for (int row = first; row < last; ++row)
            for (int column = 0; column < width; ++column)
                segments[static_cast<std::size_t>(row) * width + column] =
                    nearest(labels, locator, geometry.pixelCentreToWorldMm(column, row));
    });
    return segments;
}

std::vector<bool> segmentOutlinePixels(int width, int height, const std::vector<std::uint16_t>& segments)
{
    std::vector<bool> outline(segments.size(), false);
    const auto at = [&](int x, int y) { return segments[static_cast<std::size_t>(y) * width + x]; };
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::uint16_t s = at(x, y);
            if (s == 0)
                continue;
            const bool boundary = (x > 0 && at(x - 1, y) != s) || (x + 1 < width && at(x + 1, y) != s) ||
                                  (y > 0 && at(x, y - 1) != s) || (y + 1 < height && at(x, y + 1) != s);
            outline[static_cast<std::size_t>(y) * width + x] = boundary;
        }
    return outline;
}

SliceImage renderSlice(const SliceGeometry& geometry, const Volume& ct, const LabelMap* labels, const Scene& scene,
                       const SliceStyle& style)
{
    SliceImage image;
    image.width = geometry.widthPx();
    image.height = geometry.heightPx();
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    image.rgba.assign(4 * pixels, 255);
    if (labels) {
        image.segments = sampleSliceSegments(geometry, *labels);
        image.labelValues = labels->labelValues;
    } else {
        image.segments.assign(pixels, 0);
        image.labelValues = {0};
    }
    const bool drawLabels = labels && style.labels != SliceLabelMode::None;
    const std::vector<bool> outline =
        drawLabels ? segmentOutlinePixels(image.width, image.height, image.segments) : std::vector<bool>();
    // Segments outlined in the selection colour: the selected one and the highlighted ones.
    std::vector<bool> marked(scene.segments.size(), false);
    if (scene.selectedSegment > 0 && static_cast<std::size_t>(scene.selectedSegment) < marked.size())
        marked[static_cast<std::size_t>(scene.selectedSegment)] = true;
    for (const int s : scene.highlightedSegments)
        if (s > 0 && static_cast<std::size_t>(s) < marked.size())
            marked[static_cast<std::size_t>(s)] = true;

    const VoxelLocator locator(ct.grid);
    parallelFor(0, image.height, [&](int first, int last) {
        for (int row = first; row < last; ++row)
            for (int column = 0; column < image.width; ++column) {
                const std::size_t p = static_cast<std::size_t>(row) * image.width + column;
                const std::optional<double> hu = trilinear(ct, locator, geometry.pixelCentreToWorldMm(column, row));
                const float grey = hu ? windowedGrey(*hu, style.window) / 255.0f : 0.0f;
                glm::vec3 colour(grey);
                const std::uint16_t s = image.segments[p];
                if (drawLabels && s > 0 && s < scene.segments.size() &&
                    scene.segments[s].visibility != SegmentVisibility::Hidden) {
                    const SegmentState& state = scene.segments[s];
                    const bool ghosted = state.visibility == SegmentVisibility::Ghosted;
                    if (outline[p] && marked[s])
                        colour = style.selectionColor;
                    else if (style.labels == SliceLabelMode::Fill)
                        colour = glm::mix(colour, state.color, ghosted ? style.ghostedFillOpacity : style.fillOpacity);
                    else if (outline[p])
                        colour = glm::mix(colour, state.color, ghosted ? style.ghostedOutlineOpacity : 1.0f);
                }
                image.rgba[4 * p + 0] = toByte(colour.r);
                image.rgba[4 * p + 1] = toByte(colour.g);
                image.rgba[4 * p + 2] = toByte(colour.b);
            }
    });
    return image;
}

} // namespace ves
