#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/gtc/matrix_transform.hpp>

#include "TestUtil.hpp"
#include "core/io/Dataset.hpp"
#include "core/slice/SliceImage.hpp"

using namespace ves;

namespace {

// An oblique, flipped grid: i along -x (flipped), j along +z, k along +y, rotated 20 degrees about
// world z and 10 about world x.
VolumeGrid obliqueGrid()
{
    VolumeGrid grid;
    grid.dims = {24, 20, 16};
    glm::dmat4 m(0.0);
    m[0] = glm::dvec4(-1.5, 0.0, 0.0, 0.0);
    m[1] = glm::dvec4(0.0, 0.0, 1.25, 0.0);
    m[2] = glm::dvec4(0.0, 2.0, 0.0, 0.0);
    m[3] = glm::dvec4(40.0, -15.0, 8.0, 1.0);
    grid.voxelToWorld = glm::rotate(glm::dmat4(1.0), glm::radians(20.0), glm::dvec3(0, 0, 1)) *
                        glm::rotate(glm::dmat4(1.0), glm::radians(10.0), glm::dvec3(1, 0, 0)) * m;
    return grid;
}

VolumeGrid unitGrid(glm::ivec3 dims)
{
    VolumeGrid grid;
    grid.dims = dims;
    return grid;
}

// A CT whose value at every voxel is `f` of the voxel's world position.
template <typename F> Volume worldVolume(const VolumeGrid& grid, F f)
{
    Volume v;
    v.grid = grid;
    v.values.resize(grid.voxelCount());
    for (int k = 0; k < grid.dims.z; ++k)
        for (int j = 0; j < grid.dims.y; ++j)
            for (int i = 0; i < grid.dims.x; ++i)
                v.values[v.index(i, j, k)] = static_cast<float>(f(grid.worldOf({i, j, k})));
    return v;
}

// A label map with segment indices `f(i, j, k)` (0..n) and label value 10 * segment.
template <typename F> LabelMap labelMap(const VolumeGrid& grid, int segmentCount, F f)
{
    LabelMap labels;
    labels.grid = grid;
    labels.segmentIndex.resize(grid.voxelCount());
    for (int k = 0; k < grid.dims.z; ++k)
        for (int j = 0; j < grid.dims.y; ++j)
            for (int i = 0; i < grid.dims.x; ++i)
                labels.segmentIndex[static_cast<std::size_t>(i) +
                                    static_cast<std::size_t>(grid.dims.x) *
                                        (static_cast<std::size_t>(j) + static_cast<std::size_t>(grid.dims.y) * k)] =
                    static_cast<std::uint16_t>(f(i, j, k));
    labels.labelValues.clear();
    for (int s = 0; s <= segmentCount; ++s)
        labels.labelValues.push_back(10 * s);
    labels.voxelCounts.assign(labels.labelValues.size(), 0);
    return labels;
}

Scene sceneWith(int segmentCount)
{
    Scene scene;
    scene.segmented = true;
    scene.segments.resize(static_cast<std::size_t>(segmentCount) + 1);
    for (int s = 0; s <= segmentCount; ++s)
        scene.segments[static_cast<std::size_t>(s)].labelValue = 10 * s;
    return scene;
}

glm::ivec3 pixelRgb(const SliceImage& image, int column, int row)
{
    const std::size_t p = 4 * (static_cast<std::size_t>(row) * image.width + column);
    return {image.rgba[p], image.rgba[p + 1], image.rgba[p + 2]};
}

glm::ivec3 expectedBlend(int grey, const glm::vec3& colour, float opacity)
{
    const glm::vec3 c = glm::mix(glm::vec3(grey / 255.0f), colour, opacity);
    return glm::ivec3(glm::round(glm::clamp(c, 0.0f, 1.0f) * 255.0f));
}

} // namespace

TEST(SliceImage, WindowPresetsMapKnownHuToKnownGrey)
{
    const std::map<std::string, CtWindow> presets{
        {"soft-tissue", kSoftTissueWindow}, {"lung", kLungWindow}, {"bone", kBoneWindow}};
    for (const auto& [name, window] : presets) {
        const std::optional<CtWindow> parsed = ctWindowFromString(name);
        ASSERT_TRUE(parsed) << name;
        EXPECT_EQ(parsed->widthHu, window.widthHu);
        EXPECT_EQ(parsed->levelHu, window.levelHu);
    }
    EXPECT_EQ(windowedGrey(40.0, kSoftTissueWindow), 128); // the level is mid-grey (127.5 rounded)
    EXPECT_EQ(windowedGrey(-160.0, kSoftTissueWindow), 0);
    EXPECT_EQ(windowedGrey(240.0, kSoftTissueWindow), 255);
    EXPECT_EQ(windowedGrey(-1000.0, kSoftTissueWindow), 0);
    EXPECT_EQ(windowedGrey(140.0, kSoftTissueWindow), 191); // 3/4 of the way up: 191.25
    EXPECT_EQ(windowedGrey(-600.0, kLungWindow), 128);
    EXPECT_EQ(windowedGrey(-1350.0, kLungWindow), 0);
    EXPECT_EQ(windowedGrey(150.0, kLungWindow), 255);
    EXPECT_EQ(windowedGrey(400.0, kBoneWindow), 128);
    EXPECT_EQ(windowedGrey(-500.0, kBoneWindow), 0);
    EXPECT_EQ(windowedGrey(1300.0, kBoneWindow), 255);
    const std::optional<CtWindow> custom = ctWindowFromString("350,-25.5");
    ASSERT_TRUE(custom);
    EXPECT_EQ(custom->widthHu, 350.0);
    EXPECT_EQ(custom->levelHu, -25.5);
    for (const char* bad : {"", "abc", "400", "400,", "0,40", "-5,3", "400,40,1", "400;40", "nan,1", "Lung"})
        EXPECT_FALSE(ctWindowFromString(bad)) << bad;
}

TEST(SliceImage, GreyValuesFollowTheWorldPositionOnAnObliqueGrid)
{
    // The CT value is linear in world position, so trilinear sampling reproduces it exactly
    // wherever the pixel centre lies between voxel centres; the window W2000/L0 is linear there.
    const VolumeGrid grid = obliqueGrid();
    const auto hu = [](const glm::dvec3& w) { return 8.0 * w.x - 5.0 * w.y + 11.0 * w.z - 200.0; };
    const Volume ct = worldVolume(grid, hu);
    const glm::dmat4 worldToVoxel = glm::inverse(grid.voxelToWorld);
    const CtWindow window{4000.0, 0.0};
    SliceStyle style;
    style.window = window;
    for (const SliceOrientation o : {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal}) {
        const SliceGeometry g = SliceGeometry::atCentre(grid, o, 0.7);
        const SliceImage image = renderSlice(g, ct, nullptr, Scene{}, style);
        ASSERT_EQ(image.width, g.widthPx());
        ASSERT_EQ(image.height, g.heightPx());
        ASSERT_EQ(image.rgba.size(), 4u * image.width * image.height);
        int checked = 0, black = 0;
        for (int row = 0; row < image.height; ++row)
            for (int column = 0; column < image.width; ++column) {
                const glm::dvec3 world = g.pixelCentreToWorldMm(column, row);
                const glm::dvec3 voxel(worldToVoxel * glm::dvec4(world, 1.0));
                const glm::ivec3 rgb = pixelRgb(image, column, row);
                if (glm::any(glm::lessThan(voxel, glm::dvec3(-0.5))) ||
                    glm::any(glm::greaterThanEqual(voxel, glm::dvec3(grid.dims) - 0.5))) {
                    EXPECT_EQ(rgb, glm::ivec3(0)) << "outside the volume must be black";
                    ++black;
                    continue;
                }
                if (glm::any(glm::lessThan(voxel, glm::dvec3(0.0))) ||
                    glm::any(glm::greaterThan(voxel, glm::dvec3(grid.dims) - 1.0)))
                    continue; // within half a voxel of the border: the border value extends
                const int expected = windowedGrey(hu(world), window);
                ASSERT_NEAR(rgb.x, expected, 1) << toString(o) << " pixel " << column << ", " << row;
                EXPECT_EQ(rgb.y, rgb.x);
                EXPECT_EQ(rgb.z, rgb.x);
                ++checked;
            }
        EXPECT_GT(checked, image.width * image.height / 8) << toString(o);
        EXPECT_GT(black, 0) << toString(o); // the oblique box leaves corners of the image empty
        const std::optional<double> sampled = sampleCtHu(ct, grid.worldOf({5.5, 7.25, 3.0}));
        ASSERT_TRUE(sampled);
        EXPECT_NEAR(*sampled, hu(grid.worldOf({5.5, 7.25, 3.0})), 1e-3);
        EXPECT_FALSE(sampleCtHu(ct, grid.worldOf({-0.6, 3.0, 3.0})));
    }
}

TEST(SliceImage, RightAnteriorAndSuperiorLandAtTheirImageEdges)
{
    // Segment 1 is the patient's right half of the volume, 2 the anterior half, 3 the superior
    // half (each with the others' voxels in their own maps), on the oblique flipped grid.
    const VolumeGrid grid = obliqueGrid();
    const glm::dvec3 centre = grid.worldOf(0.5 * (glm::dvec3(grid.dims) - 1.0));
    for (int axis = 0; axis < 3; ++axis) {
        const LabelMap labels = labelMap(grid, 1, [&](int i, int j, int k) {
            return grid.worldOf(glm::dvec3(i, j, k))[axis] > centre[axis] ? 1 : 0;
        });
        for (const SliceOrientation o :
             {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal}) {
            if (normalWorldAxis(o) == axis)
                continue;
            const SliceGeometry g = SliceGeometry::atCentre(grid, o);
            const std::vector<std::uint16_t> segments = sampleSliceSegments(g, labels);
            // Mean image position of segment 1 and of the rest of the volume (segment 0 inside it).
            glm::dvec2 sum1(0.0), sum0(0.0);
            double n1 = 0, n0 = 0;
            for (int row = 0; row < g.heightPx(); ++row)
                for (int column = 0; column < g.widthPx(); ++column) {
                    const glm::dvec3 world = g.pixelCentreToWorldMm(column, row);
                    const glm::dvec3 voxel(glm::inverse(grid.voxelToWorld) * glm::dvec4(world, 1.0));
                    if (glm::any(glm::lessThan(voxel, glm::dvec3(-0.5))) ||
                        glm::any(glm::greaterThanEqual(voxel, glm::dvec3(grid.dims) - 0.5)))
                        continue;
                    const bool in = segments[static_cast<std::size_t>(row) * g.widthPx() + column] == 1;
                    (in ? sum1 : sum0) += glm::dvec2(column, row);
                    (in ? n1 : n0) += 1;
                }
            ASSERT_GT(n1, 0);
            ASSERT_GT(n0, 0);
            const glm::dvec2 mean1 = sum1 / n1, mean0 = sum0 / n0;
            const std::string what = toString(o) + ", world axis " + std::to_string(axis);
            if (axis == 0) { // patient's right: the left of axial and coronal images
                EXPECT_LT(mean1.x, mean0.x - 2.0) << what;
            }
            if (axis == 1 && o == SliceOrientation::Axial) { // anterior at the top
                EXPECT_LT(mean1.y, mean0.y - 2.0) << what;
            }
            if (axis == 1 && o == SliceOrientation::Sagittal) { // anterior on the left
                EXPECT_LT(mean1.x, mean0.x - 2.0) << what;
            }
            if (axis == 2) { // superior at the top
                EXPECT_LT(mean1.y, mean0.y - 2.0) << what;
            }
        }
    }
}

TEST(SliceImage, OutlinePixelsAreExactlyTheLabelBoundary)
{
    // A 1 mm grid seen at 1 mm pixels: pixel (column, row) of the axial slice is voxel
    // (19 - column, 19 - row). Segment 1 is a box of 8 x 6 voxels, segment 2 touches it.
    const VolumeGrid grid = unitGrid({20, 20, 3});
    const Volume ct = worldVolume(grid, [](const glm::dvec3&) { return 40.0; }); // grey 128
    const LabelMap labels = labelMap(grid, 2, [](int i, int j, int) {
        if (i >= 5 && i <= 12 && j >= 4 && j <= 9)
            return 1;
        if (i >= 13 && i <= 15 && j >= 4 && j <= 9)
            return 2;
        return 0;
    });
    Scene scene = sceneWith(2);
    scene.segments[1].color = {1.0f, 0.0f, 0.0f};
    scene.segments[2].color = {0.0f, 0.0f, 1.0f};
    SliceStyle style;
    style.labels = SliceLabelMode::Outline;
    const SliceGeometry g = SliceGeometry::atCentre(grid, SliceOrientation::Axial);
    ASSERT_EQ(g.widthPx(), 20);
    ASSERT_EQ(g.heightPx(), 20);
    const SliceImage image = renderSlice(g, ct, &labels, scene, style);
    const std::vector<bool> outline = segmentOutlinePixels(image.width, image.height, image.segments);
    int outline1 = 0, outline2 = 0;
    for (int row = 0; row < 20; ++row)
        for (int column = 0; column < 20; ++column) {
            const int i = 19 - column, j = 19 - row;
            const int expected = labels.at(i, j, 1);
            ASSERT_EQ(image.segmentAt({column, row}), expected);
            // Boundary by definition: a 4-neighbour voxel (inside the slice) of another segment.
            bool boundary = false;
            for (const glm::ivec2 d : {glm::ivec2(1, 0), glm::ivec2(-1, 0), glm::ivec2(0, 1), glm::ivec2(0, -1)}) {
                const glm::ivec2 n(i + d.x, j + d.y);
                if (n.x >= 0 && n.y >= 0 && n.x < 20 && n.y < 20 && labels.at(n.x, n.y, 1) != expected)
                    boundary = true;
            }
            boundary = boundary && expected != 0;
            EXPECT_EQ(outline[static_cast<std::size_t>(row) * 20 + column], boundary) << column << ", " << row;
            const glm::ivec3 rgb = pixelRgb(image, column, row);
            if (boundary) {
                EXPECT_EQ(rgb, expected == 1 ? glm::ivec3(255, 0, 0) : glm::ivec3(0, 0, 255)) << column << ", " << row;
            } else {
                EXPECT_EQ(rgb, glm::ivec3(128)) << column << ", " << row;
            }
            outline1 += boundary && expected == 1;
            outline2 += boundary && expected == 2;
        }
    EXPECT_EQ(outline1, 2 * 8 + 2 * 6 - 4); // the perimeter of the 8 x 6 box
    EXPECT_EQ(outline2, 3 * 6 - 1 * 4);     // a 3 x 6 box: all but its 1 x 4 inside
}

TEST(SliceImage, HiddenGhostedAndSelectedSegments)
{
    // Four boxes side by side along x, each 4 x 6 voxels: visible, ghosted, hidden, selected.
    const VolumeGrid grid = unitGrid({20, 10, 3});
    const Volume ct = worldVolume(grid, [](const glm::dvec3&) { return 40.0; });
    const LabelMap labels = labelMap(
        grid, 4, [](int i, int j, int) { return (j >= 2 && j <= 7 && i >= 2 && i < 18) ? 1 + (i - 2) / 4 : 0; });
    Scene scene = sceneWith(4);
    const glm::vec3 colour(0.2f, 0.9f, 0.4f);
    for (SegmentState& s : scene.segments)
        s.color = colour;
    scene.segments[2].visibility = SegmentVisibility::Ghosted;
    scene.segments[3].visibility = SegmentVisibility::Hidden;
    scene.selectedSegment = 4;
    const SliceGeometry g = SliceGeometry::atCentre(grid, SliceOrientation::Axial);
    // Column of voxel i is 19 - i, row of voxel j is 9 - j.
    const auto at = [](const SliceImage& image, int i, int j) { return pixelRgb(image, 19 - i, 9 - j); };
    const glm::ivec3 selection = glm::ivec3(glm::round(kSelectionColor * 255.0f));

    SliceStyle fill;
    const SliceImage filled = renderSlice(g, ct, &labels, scene, fill);
    EXPECT_EQ(at(filled, 0, 0), glm::ivec3(128));                                     // unlabelled
    EXPECT_EQ(at(filled, 3, 4), expectedBlend(128, colour, fill.fillOpacity));        // visible inside
    EXPECT_EQ(at(filled, 2, 4), expectedBlend(128, colour, fill.fillOpacity));        // visible edge
    EXPECT_EQ(at(filled, 7, 4), expectedBlend(128, colour, fill.ghostedFillOpacity)); // ghosted
    EXPECT_EQ(at(filled, 11, 4), glm::ivec3(128));                                    // hidden
    EXPECT_EQ(at(filled, 10, 2), glm::ivec3(128));                                    // hidden edge
    EXPECT_EQ(at(filled, 15, 4), expectedBlend(128, colour, fill.fillOpacity));       // selected inside
    EXPECT_EQ(at(filled, 14, 4), selection);                                          // selected edge
    EXPECT_EQ(at(filled, 15, 7), selection);
    EXPECT_NE(expectedBlend(128, colour, fill.fillOpacity), expectedBlend(128, colour, fill.ghostedFillOpacity));

    SliceStyle outline;
    outline.labels = SliceLabelMode::Outline;
    const SliceImage outlined = renderSlice(g, ct, &labels, scene, outline);
    EXPECT_EQ(at(outlined, 3, 4), glm::ivec3(128));
    EXPECT_EQ(at(outlined, 2, 4), expectedBlend(128, colour, 1.0f));
    EXPECT_EQ(at(outlined, 6, 4), expectedBlend(128, colour, outline.ghostedOutlineOpacity));
    EXPECT_EQ(at(outlined, 7, 4), glm::ivec3(128));
    EXPECT_EQ(at(outlined, 10, 4), glm::ivec3(128));
    EXPECT_EQ(at(outlined, 14, 4), selection);
    EXPECT_EQ(at(outlined, 15, 4), glm::ivec3(128));

    // A highlighted segment (a body system selected) is outlined like the selected one.
    scene.selectedSegment = -1;
    scene.highlightedSegments = {1};
    EXPECT_EQ(at(renderSlice(g, ct, &labels, scene, outline), 2, 4), selection);

    SliceStyle none;
    none.labels = SliceLabelMode::None;
    const SliceImage plain = renderSlice(g, ct, &labels, scene, none);
    for (std::size_t p = 0; p < plain.rgba.size(); p += 4)
        ASSERT_EQ(plain.rgba[p], 128);
    // The segments under the pixels are there whatever is drawn, hidden ones included.
    EXPECT_EQ(plain.segmentAt({19 - 11, 9 - 4}), 3);
}

TEST(SliceImage, BodyAndIdImageForTheLabelLayout)
{
    // CT values step along x from -1000 HU by 100 HU a voxel (voxel 5 at exactly -500: body), and
    // three labelled boxes in the air at x < 5: visible (1), ghosted (2), hidden (3).
    const VolumeGrid grid = unitGrid({12, 6, 3});
    const Volume ct = worldVolume(grid, [](const glm::dvec3& p) { return -1000.0 + 100.0 * p.x; });
    const LabelMap labels = labelMap(grid, 3, [](int i, int j, int) { return i == 1 && j >= 1 && j <= 3 ? j : 0; });
    Scene scene = sceneWith(3);
    scene.segments[2].visibility = SegmentVisibility::Ghosted;
    scene.segments[3].visibility = SegmentVisibility::Hidden;
    const SliceImage image = renderSlice(SliceGeometry::atCentre(grid, SliceOrientation::Axial), ct, &labels, scene);
    const IdImage id = sliceIdImage(image, scene);
    ASSERT_EQ(id.width, 12);
    ASSERT_EQ(id.height, 6);
    // Column of voxel i is 11 - i, row of voxel j is 5 - j (the slice's pixels are its voxels).
    const auto at = [&](const auto& v, int i, int j) { return v[static_cast<std::size_t>((5 - j) * 12 + (11 - i))]; };
    for (int i = 0; i < 12; ++i) {
        EXPECT_EQ(at(id.foreground, i, 0), i >= 5 ? 1 : 0) << i; // -500 HU and above
        EXPECT_EQ(at(id.segmentIds, i, 0), 0u);
    }
    // Labelled voxels are body whatever their CT value; a hidden one is unlabelled body.
    EXPECT_EQ(at(id.foreground, 1, 1), 1);
    EXPECT_EQ(at(id.segmentIds, 1, 1), 1u);
    EXPECT_EQ(at(id.segmentIds, 1, 2), 2u);
    EXPECT_EQ(at(id.foreground, 1, 3), 1);
    EXPECT_EQ(at(id.segmentIds, 1, 3), 0u);
    EXPECT_EQ(at(id.foreground, 1, 4), 0);
    // A slice image whose parts do not match its size is refused.
    SliceImage broken = image;
    broken.body.pop_back();
    EXPECT_THROW(sliceIdImage(broken, scene), std::invalid_argument);
}

TEST(SliceImage, LabelValueMapHoldsTheFileValues)
{
    const VolumeGrid grid = unitGrid({6, 5, 2});
    const Volume ct = worldVolume(grid, [](const glm::dvec3& w) { return w.x; });
    LabelMap labels = labelMap(grid, 2, [](int i, int, int) { return i < 2 ? 1 : i < 4 ? 2 : 0; });
    labels.labelValues = {0, 7, 1234567890123};
    const SliceGeometry g = SliceGeometry::atCentre(grid, SliceOrientation::Axial);
    const SliceImage image = renderSlice(g, ct, &labels, Scene{}, SliceStyle{});
    const std::vector<std::int64_t> values = image.labelValueMap();
    ASSERT_EQ(values.size(), 30u);
    for (int row = 0; row < 5; ++row)
        for (int column = 0; column < 6; ++column) {
            const int i = 5 - column;
            const std::int64_t expected = i < 2 ? 7 : i < 4 ? 1234567890123 : 0;
            EXPECT_EQ(values[static_cast<std::size_t>(row) * 6 + column], expected);
        }
    EXPECT_EQ(image.segmentAt({-1, 0}), -1);
    EXPECT_EQ(image.segmentAt({6, 0}), -1);
    EXPECT_EQ(image.segmentAt({0, 5}), -1);
    EXPECT_EQ(image.segmentAt({5, 0}), 1);
    EXPECT_EQ(sampleSegment(labels, grid.worldOf({0.4, 2.0, 1.0})), 1);
    EXPECT_EQ(sampleSegment(labels, grid.worldOf({-0.6, 2.0, 1.0})), 0);
    // Without a label map every pixel is unlabelled.
    const SliceImage bare = renderSlice(g, ct, nullptr, Scene{}, SliceStyle{});
    EXPECT_EQ(bare.segmentAt({0, 0}), 0);
    EXPECT_EQ(bare.labelValueMap(), std::vector<std::int64_t>(30, 0));
}

namespace {

// The real CT, loaded once for the tests that need it; nullptr when the data is missing.
const Dataset* realCt()
{
    static const std::optional<Dataset> data = []() -> std::optional<Dataset> {
        const DatasetSpec spec = test::realCtSpec();
        if (!std::filesystem::exists(spec.ct) || !std::filesystem::exists(spec.labels))
            return std::nullopt;
        Diagnostics diagnostics;
        return loadDataset(spec, diagnostics);
    }();
    return data ? &*data : nullptr;
}

// Mean world position of the voxels of a label value.
glm::dvec3 centroidOf(const LabelMap& labels, std::int64_t value)
{
    const int segment = labels.segmentOfValue(value);
    glm::dvec3 sum(0.0);
    double count = 0;
    for (int k = 0; k < labels.grid.dims.z; ++k)
        for (int j = 0; j < labels.grid.dims.y; ++j)
            for (int i = 0; i < labels.grid.dims.x; ++i)
                if (labels.at(i, j, k) == segment) {
                    sum += labels.grid.worldOf({i, j, k});
                    count += 1;
                }
    return sum / std::max(count, 1.0);
}

// Mean pixel position of the pixels whose label value is in `values`, and how many there are.
std::pair<glm::dvec2, int> pixelCentroid(const SliceImage& image, const std::vector<std::int64_t>& values)
{
    const std::vector<std::int64_t> map = image.labelValueMap();
    glm::dvec2 sum(0.0);
    int count = 0;
    for (int row = 0; row < image.height; ++row)
        for (int column = 0; column < image.width; ++column)
            if (std::find(values.begin(), values.end(), map[static_cast<std::size_t>(row) * image.width + column]) !=
                values.end()) {
                sum += glm::dvec2(column, row);
                ++count;
            }
    return {count ? sum / double(count) : sum, count};
}

// TotalSegmentator's class ids (the real data's classes.tsv).
constexpr std::int64_t kSpleen = 1, kLiver = 5;
const std::vector<std::int64_t> kSpineVertebrae{18, 19, 20, 21, 22, 23, 24}; // L5 .. T11

} // namespace

TEST(SliceImage, RealCtLiverIsOnTheImageLeftSpleenOnTheRightSpinePosterior)
{
    const Dataset* data = realCt();
    if (!data || !data->labels)
        GTEST_SKIP() << "no real CT under " << test::realDataDir();
    const LabelMap& labels = *data->labels;
    const Scene scene = makeInitialScene(*data);
    const glm::dvec3 liver = centroidOf(labels, kLiver), spleen = centroidOf(labels, kSpleen);

    const SliceGeometry axialLiver = SliceGeometry(data->ct.grid, SliceOrientation::Axial, liver.z);
    const SliceImage axial = renderSlice(axialLiver, data->ct, &labels, scene);
    const auto [liverAxial, liverAxialCount] = pixelCentroid(axial, {kLiver});
    ASSERT_GT(liverAxialCount, 100);
    EXPECT_LT(liverAxial.x, 0.45 * axial.width) << "the liver (patient's right) belongs on the image's left";
    const auto [spineAxial, spineAxialCount] = pixelCentroid(axial, kSpineVertebrae);
    if (spineAxialCount > 20) {
        EXPECT_GT(spineAxial.y, liverAxial.y) << "the spine lies posterior to the liver: lower in the image";
        EXPECT_NEAR(spineAxial.x, 0.5 * axial.width, 0.2 * axial.width) << "the spine is near the midline";
    }

    const SliceImage axialSpleen =
        renderSlice(SliceGeometry(data->ct.grid, SliceOrientation::Axial, spleen.z), data->ct, &labels, scene);
    const auto [spleenAxial, spleenAxialCount] = pixelCentroid(axialSpleen, {kSpleen});
    ASSERT_GT(spleenAxialCount, 100);
    EXPECT_GT(spleenAxial.x, 0.55 * axialSpleen.width) << "the spleen (patient's left) belongs on the image's right";
    const auto [spineLow, spineLowCount] = pixelCentroid(axialSpleen, kSpineVertebrae);
    const auto [bodyLow, bodyLowCount] = pixelCentroid(axialSpleen, {kSpleen, kLiver, 2, 3, 6, 7, 8});
    if (spineLowCount > 20 && bodyLowCount > 20) {
        EXPECT_GT(spineLow.y, bodyLow.y) << "the spine lies posterior to the organs";
    }

    const SliceImage coronal =
        renderSlice(SliceGeometry(data->ct.grid, SliceOrientation::Coronal, liver.y), data->ct, &labels, scene);
    const auto [liverCoronal, liverCoronalCount] = pixelCentroid(coronal, {kLiver});
    ASSERT_GT(liverCoronalCount, 100);
    EXPECT_LT(liverCoronal.x, 0.45 * coronal.width);
    const SliceImage coronalSpleen =
        renderSlice(SliceGeometry(data->ct.grid, SliceOrientation::Coronal, spleen.y), data->ct, &labels, scene);
    const auto [spleenCoronal, spleenCoronalCount] = pixelCentroid(coronalSpleen, {kSpleen});
    ASSERT_GT(spleenCoronalCount, 100);
    EXPECT_GT(spleenCoronal.x, 0.55 * coronalSpleen.width);

    // Sagittal through the spine: the vertebrae are posterior (right), the aorta anterior to them.
    const glm::dvec3 l3 = centroidOf(labels, 20);
    const SliceImage sagittal =
        renderSlice(SliceGeometry(data->ct.grid, SliceOrientation::Sagittal, l3.x), data->ct, &labels, scene);
    const auto [spineSagittal, spineSagittalCount] = pixelCentroid(sagittal, kSpineVertebrae);
    ASSERT_GT(spineSagittalCount, 100);
    const auto [l5, l5Count] = pixelCentroid(sagittal, {18});
    const auto [l1, l1Count] = pixelCentroid(sagittal, {22});
    if (l5Count > 20 && l1Count > 20) {
        EXPECT_LT(l1.y, l5.y) << "L1 is superior to L5: higher in the image";
    }
}
