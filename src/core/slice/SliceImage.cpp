#include "core/slice/SliceImage.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

// Trilinear CT value at continuous voxel coordinates inside the box of all voxels (the border
// voxels extended by half a voxel).
double trilinearAtVoxel(const Volume& ct, const glm::ivec3& dims, const glm::dvec3& voxel)
{
    const glm::dvec3 last = glm::dvec3(dims) - 1.0;
    const glm::dvec3 v = glm::clamp(voxel, glm::dvec3(0.0), last);
    const glm::ivec3 i0 = glm::ivec3(glm::floor(v));
    const glm::dvec3 f = v - glm::dvec3(i0);
    // The eight neighbours from one base index; at the last voxel of an axis its neighbour is itself.
    const std::size_t rowStride = static_cast<std::size_t>(dims.x);
    const std::size_t sliceStride = rowStride * static_cast<std::size_t>(dims.y);
    const float* p = ct.values.data() + static_cast<std::size_t>(i0.x) + rowStride * static_cast<std::size_t>(i0.y) +
                     sliceStride * static_cast<std::size_t>(i0.z);
    const std::size_t dx = i0.x + 1 < dims.x ? 1 : 0;
    const std::size_t dy = i0.y + 1 < dims.y ? rowStride : 0;
    const std::size_t dz = i0.z + 1 < dims.z ? sliceStride : 0;
    const auto at = [p](std::size_t offset) { return static_cast<double>(p[offset]); };
    const double c00 = at(0) * (1 - f.x) + at(dx) * f.x;
    const double c10 = at(dy) * (1 - f.x) + at(dy + dx) * f.x;
    const double c01 = at(dz) * (1 - f.x) + at(dz + dx) * f.x;
    const double c11 = at(dz + dy) * (1 - f.x) + at(dz + dy + dx) * f.x;
    const double c0 = c00 * (1 - f.y) + c10 * f.y;
    const double c1 = c01 * (1 - f.y) + c11 * f.y;
    return c0 * (1 - f.z) + c1 * f.z;
}

std::optional<double> trilinear(const Volume& ct, const VoxelLocator& locator, const glm::dvec3& worldMm)
{
    const glm::dvec3 voxel = locator.voxelOf(worldMm);
    if (!locator.inside(voxel))
        return std::nullopt;
    return trilinearAtVoxel(ct, locator.dims, voxel);
}

// The segment of the voxel nearest to continuous voxel coordinates inside the box of all voxels.
std::uint16_t nearestAtVoxel(const LabelMap& labels, const glm::ivec3& dims, const glm::dvec3& voxel)
{
    const glm::ivec3 i = glm::clamp(glm::ivec3(glm::floor(voxel + 0.5)), glm::ivec3(0), dims - 1);
    return labels.at(i.x, i.y, i.z);
}

// Voxel coordinates of the pixel centres of one image row, for stepping along it: the centre of
// column c lies at first + c * perColumn (the map from the image to the voxels is affine).
struct RowVoxels {
    glm::dvec3 first, perColumn;
    glm::dvec3 at(int column) const { return first + static_cast<double>(column) * perColumn; }
};

RowVoxels rowVoxels(const SliceGeometry& geometry, const VoxelLocator& locator, int row)
{
    return {locator.voxelOf(geometry.pixelCentreToWorldMm(0, row)),
            glm::dmat3(locator.worldToVoxel) * (geometry.pixelSizeMm() * geometry.columnDirection())};
}

std::uint16_t nearest(const LabelMap& labels, const VoxelLocator& locator, const glm::dvec3& worldMm)
{
    const glm::dvec3 voxel = locator.voxelOf(worldMm);
    return locator.inside(voxel) ? nearestAtVoxel(labels, locator.dims, voxel) : std::uint16_t(0);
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
        for (int row = first; row < last; ++row) {
            const RowVoxels voxels = rowVoxels(geometry, locator, row);
            std::uint16_t* out = segments.data() + static_cast<std::size_t>(row) * width;
            for (int column = 0; column < width; ++column) {
                const glm::dvec3 voxel = voxels.at(column);
                out[column] = locator.inside(voxel) ? nearestAtVoxel(labels, locator.dims, voxel) : std::uint16_t(0);
            }
        }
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

IdImage sliceIdImage(const SliceImage& image, const Scene& scene)
{
    IdImage out;
    out.width = image.width;
    out.height = image.height;
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (image.segments.size() != pixels || image.body.size() != pixels)
        throw std::invalid_argument("sliceIdImage: the slice image's segments or body do not match its size");
    out.segmentIds.resize(pixels);
    out.foreground = image.body;
    for (std::size_t p = 0; p < pixels; ++p) {
        const std::uint16_t s = image.segments[p];
        const bool shown = s < scene.segments.size() && scene.segments[s].visibility != SegmentVisibility::Hidden;
        out.segmentIds[p] = shown ? s : 0;
    }
    return out;
}

SliceImage renderSlice(const SliceGeometry& geometry, const Volume& ct, const LabelMap* labels, const Scene& scene,
                       const SliceStyle& style)
{
    SliceImage image;
    image.width = geometry.widthPx();
    image.height = geometry.heightPx();
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    image.rgba.assign(4 * pixels, 255);
    image.body.assign(pixels, 0);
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
        for (int row = first; row < last; ++row) {
            const RowVoxels voxels = rowVoxels(geometry, locator, row);
            for (int column = 0; column < image.width; ++column) {
                const std::size_t p = static_cast<std::size_t>(row) * image.width + column;
                const glm::dvec3 voxel = voxels.at(column);
                const bool inside = locator.inside(voxel);
                const double hu = inside ? trilinearAtVoxel(ct, locator.dims, voxel) : -1000.0;
                const std::uint8_t grey = inside ? windowedGrey(hu, style.window) : 0;
                std::uint8_t* out = image.rgba.data() + 4 * p;
                const std::uint16_t s = image.segments[p];
                image.body[p] = (inside && hu >= kBodyMinHu) || s != 0 ? 1 : 0;
                if (!drawLabels || s == 0 || s >= scene.segments.size() ||
                    scene.segments[s].visibility == SegmentVisibility::Hidden) {
                    out[0] = out[1] = out[2] = grey; // most pixels: the grey value alone
                    continue;
                }
                glm::vec3 colour(grey / 255.0f);
                const SegmentState& state = scene.segments[s];
                const bool ghosted = state.visibility == SegmentVisibility::Ghosted;
                if (outline[p] && marked[s])
                    colour = style.selectionColor;
                else if (style.labels == SliceLabelMode::Fill)
                    colour = glm::mix(colour, state.color, ghosted ? style.ghostedFillOpacity : style.fillOpacity);
                else if (outline[p])
                    colour = glm::mix(colour, state.color, ghosted ? style.ghostedOutlineOpacity : 1.0f);
                out[0] = toByte(colour.r);
                out[1] = toByte(colour.g);
                out[2] = toByte(colour.b);
            }
        }
    });
    return image;
}

} // namespace ves
