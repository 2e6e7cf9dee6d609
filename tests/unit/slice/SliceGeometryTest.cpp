#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/slice/SliceGeometry.hpp"

using namespace ves;

namespace {

// An axis-aligned grid: spacing (sx, sy, sz) mm, voxel (0, 0, 0) at `origin`.
VolumeGrid alignedGrid(glm::ivec3 dims, glm::dvec3 spacing, glm::dvec3 origin = glm::dvec3(0.0))
{
    VolumeGrid grid;
    grid.dims = dims;
    grid.voxelToWorld = glm::translate(glm::dmat4(1.0), origin) * glm::scale(glm::dmat4(1.0), spacing);
    return grid;
}

// An oblique grid: index axes permuted (i runs along world y, j along -x, k along z), the x
// spacing flipped, rotated 25 degrees about world z and sheared in z (gantry-like tilt).
VolumeGrid obliqueGrid()
{
    VolumeGrid grid;
    grid.dims = {14, 11, 9};
    glm::dmat4 m(0.0);
    m[0] = glm::dvec4(0.0, 0.9, 0.0, 0.0);  // i: along +y
    m[1] = glm::dvec4(-1.2, 0.0, 0.0, 0.0); // j: along -x
    m[2] = glm::dvec4(0.0, 0.3, 2.0, 0.0);  // k: along +z, tilted toward +y
    m[3] = glm::dvec4(10.0, -20.0, 30.0, 1.0);
    grid.voxelToWorld = glm::rotate(glm::dmat4(1.0), glm::radians(25.0), glm::dvec3(0, 0, 1)) * m;
    return grid;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance)
{
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

} // namespace

TEST(SliceGeometry, OrientationsFollowTheRadiologicalConvention)
{
    const VolumeGrid grid = alignedGrid({10, 8, 6}, {1.0, 2.0, 3.0});
    const SliceGeometry axial = SliceGeometry::atCentre(grid, SliceOrientation::Axial);
    // Patient's right (+x) on the image's left, anterior (+y) at the top.
    expectNear(axial.columnDirection(), {-1, 0, 0}, 0);
    expectNear(axial.rowDirection(), {0, -1, 0}, 0);
    expectNear(axial.normal(), {0, 0, 1}, 0);
    const SliceGeometry coronal = SliceGeometry::atCentre(grid, SliceOrientation::Coronal);
    expectNear(coronal.columnDirection(), {-1, 0, 0}, 0);
    expectNear(coronal.rowDirection(), {0, 0, -1}, 0);
    expectNear(coronal.normal(), {0, 1, 0}, 0);
    const SliceGeometry sagittal = SliceGeometry::atCentre(grid, SliceOrientation::Sagittal);
    expectNear(sagittal.columnDirection(), {0, -1, 0}, 0);
    expectNear(sagittal.rowDirection(), {0, 0, -1}, 0);
    expectNear(sagittal.normal(), {1, 0, 0}, 0);

    const auto letters = [](const SliceGeometry& g) {
        const SliceEdgeLetters l = g.edgeLetters();
        return std::string{l.left, l.right, l.top, l.bottom};
    };
    EXPECT_EQ(letters(axial), "RLAP");
    EXPECT_EQ(letters(coronal), "RLSI");
    EXPECT_EQ(letters(sagittal), "APSI");
    EXPECT_EQ(normalWorldAxis(SliceOrientation::Axial), 2);
    EXPECT_EQ(normalWorldAxis(SliceOrientation::Coronal), 1);
    EXPECT_EQ(normalWorldAxis(SliceOrientation::Sagittal), 0);
}

TEST(SliceGeometry, NamesRoundTrip)
{
    for (const SliceOrientation o : {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal})
        EXPECT_EQ(sliceOrientationFromString(toString(o)), o);
    EXPECT_FALSE(sliceOrientationFromString("transverse"));
    EXPECT_FALSE(sliceOrientationFromString("Axial"));
}

TEST(SliceGeometry, NaturalSizeCoversTheVoxelBoxAtTheInPlaneSpacing)
{
    const VolumeGrid grid = alignedGrid({10, 8, 6}, {1.0, 2.0, 3.0}, {5.0, -7.0, 100.0});
    const SliceGeometry axial = SliceGeometry::atCentre(grid, SliceOrientation::Axial);
    EXPECT_DOUBLE_EQ(axial.pixelSizeMm(), 1.0); // the finer of x (1 mm) and y (2 mm)
    EXPECT_EQ(axial.widthPx(), 10);
    EXPECT_EQ(axial.heightPx(), 16);
    // Pixel corner (0, 0) is the box corner at the patient's right (+x) and anterior (+y).
    expectNear(axial.pixelToWorldMm({0, 0}), {5.0 + 9.5, -7.0 + 15.0, axial.positionMm()}, 1e-9);
    expectNear(axial.pixelToWorldMm({10, 16}), {5.0 - 0.5, -7.0 - 1.0, axial.positionMm()}, 1e-9);
    const SliceGeometry sagittal = SliceGeometry::atCentre(grid, SliceOrientation::Sagittal);
    EXPECT_DOUBLE_EQ(sagittal.pixelSizeMm(), 2.0); // the finer of y (2 mm) and z (3 mm)
    EXPECT_EQ(sagittal.widthPx(), 8);
    EXPECT_EQ(sagittal.heightPx(), 9);
    const SliceGeometry fine(grid, SliceOrientation::Coronal, 0.0, 0.25);
    EXPECT_EQ(fine.widthPx(), 40);
    EXPECT_EQ(fine.heightPx(), 72);
}

TEST(SliceGeometry, StepsOneVoxelAlongTheNormalAndClamps)
{
    const VolumeGrid grid = alignedGrid({10, 8, 6}, {1.0, 2.0, 3.0}, {0.0, 0.0, 100.0});
    const SliceGeometry axial = SliceGeometry::atCentre(grid, SliceOrientation::Axial);
    EXPECT_DOUBLE_EQ(axial.stepMm(), 3.0);
    EXPECT_EQ(axial.sliceCount(), 6);
    EXPECT_DOUBLE_EQ(axial.firstPositionMm(), 100.0);
    EXPECT_DOUBLE_EQ(axial.lastPositionMm(), 115.0);
    EXPECT_DOUBLE_EQ(axial.positionMm(), 107.5);
    EXPECT_DOUBLE_EQ(axial.atPositionMm(-1e9).positionMm(), 100.0);
    EXPECT_DOUBLE_EQ(axial.atPositionMm(1e9).positionMm(), 115.0);
    EXPECT_DOUBLE_EQ(axial.atPositionMm(std::nan("")).positionMm(), 107.5);
    const SliceGeometry first = axial.atPositionMm(100.0);
    EXPECT_EQ(first.sliceIndex(), 0);
    EXPECT_DOUBLE_EQ(first.steppedBy(2).positionMm(), 106.0);
    EXPECT_EQ(first.steppedBy(2).sliceIndex(), 2);
    EXPECT_DOUBLE_EQ(first.steppedBy(100).positionMm(), 115.0);
    EXPECT_DOUBLE_EQ(first.steppedBy(-1).positionMm(), 100.0);
    EXPECT_DOUBLE_EQ(axial.positionOfSliceMm(5), 115.0);
    EXPECT_DOUBLE_EQ(axial.positionOfSliceMm(99), 115.0);
    // Out of range positions given to the constructor are clamped too.
    EXPECT_DOUBLE_EQ(SliceGeometry(grid, SliceOrientation::Axial, 0.0).positionMm(), 100.0);
    const SliceGeometry coronal = SliceGeometry::atCentre(grid, SliceOrientation::Coronal);
    EXPECT_DOUBLE_EQ(coronal.stepMm(), 2.0);
    EXPECT_EQ(coronal.sliceCount(), 8);
}

TEST(SliceGeometry, StepOnATiltedGridIsTheSliceDistanceAlongTheAxis)
{
    VolumeGrid grid = alignedGrid({4, 4, 5}, {0.8, 0.8, 2.5});
    grid.voxelToWorld[2] = glm::dvec4(0.0, 0.6, 2.5, 0.0); // gantry tilt: slices shifted in y
    EXPECT_DOUBLE_EQ(spacingAlongWorldAxisMm(grid, 2), 2.5);
    EXPECT_DOUBLE_EQ(spacingAlongWorldAxisMm(grid, 0), 0.8);
    EXPECT_EQ(SliceGeometry::atCentre(grid, SliceOrientation::Axial).sliceCount(), 5);
}

TEST(SliceGeometry, PixelWorldPixelRoundTripsOnAnObliqueGrid)
{
    const VolumeGrid grid = obliqueGrid();
    for (const SliceOrientation o : {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal}) {
        const SliceGeometry g = SliceGeometry::atCentre(grid, o).fittedTo(97, 61);
        EXPECT_EQ(g.widthPx(), 97);
        EXPECT_EQ(g.heightPx(), 61);
        for (const glm::dvec2 pixel : {glm::dvec2(0, 0), glm::dvec2(96.5, 60.5), glm::dvec2(13.25, 40.75)}) {
            const glm::dvec3 world = g.pixelToWorldMm(pixel);
            EXPECT_NEAR(g.distanceFromPlaneMm(world), 0.0, 1e-9);
            const glm::dvec2 back = g.worldToPixel(world);
            EXPECT_NEAR(back.x, pixel.x, 1e-9) << toString(o);
            EXPECT_NEAR(back.y, pixel.y, 1e-9) << toString(o);
        }
        // World -> pixel -> world returns the point projected onto the plane.
        const glm::dvec3 p(3.0, -4.0, 41.0);
        const glm::dvec3 projected = g.pixelToWorldMm(g.worldToPixel(p));
        expectNear(projected + g.distanceFromPlaneMm(p) * g.normal(), p, 1e-9);
        expectNear(g.pixelCentreToWorldMm(3, 4), g.pixelToWorldMm({3.5, 4.5}), 1e-12);
    }
}

TEST(SliceGeometry, ObliqueGridCornersLandAtTheirPatientEdges)
{
    // The voxel centre farthest to the patient's right / anterior / superior must be the one
    // nearest the image edge that carries that letter.
    const VolumeGrid grid = obliqueGrid();
    std::vector<glm::dvec3> corners;
    for (int c = 0; c < 8; ++c)
        corners.push_back(grid.worldOf(
            glm::dvec3((c & 1) ? grid.dims.x - 1 : 0, (c & 2) ? grid.dims.y - 1 : 0, (c & 4) ? grid.dims.z - 1 : 0)));
    const auto extreme = [&](int axis) {
        std::size_t best = 0;
        for (std::size_t c = 1; c < corners.size(); ++c)
            if (corners[c][axis] > corners[best][axis])
                best = c;
        return best;
    };
    const std::size_t right = extreme(0), anterior = extreme(1), superior = extreme(2);
    for (const SliceOrientation o : {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal}) {
        const SliceGeometry g = SliceGeometry::atCentre(grid, o);
        const auto pixelOf = [&](std::size_t c) { return g.worldToPixel(corners[c]); };
        for (std::size_t c = 0; c < corners.size(); ++c) {
            if (o != SliceOrientation::Sagittal) { // right on the left
                EXPECT_LE(pixelOf(right).x, pixelOf(c).x + 1e-9) << toString(o);
            }
            if (o == SliceOrientation::Axial) { // anterior at the top
                EXPECT_LE(pixelOf(anterior).y, pixelOf(c).y + 1e-9);
            }
            if (o == SliceOrientation::Sagittal) { // anterior on the left
                EXPECT_LE(pixelOf(anterior).x, pixelOf(c).x + 1e-9);
            }
            if (o != SliceOrientation::Axial) { // superior at the top
                EXPECT_LE(pixelOf(superior).y, pixelOf(c).y + 1e-9) << toString(o);
            }
        }
        // Every voxel lies inside the image at its natural size.
        for (const glm::dvec3& corner : corners) {
            const glm::dvec2 p = g.worldToPixel(corner);
            EXPECT_GE(p.x, 0.0);
            EXPECT_GE(p.y, 0.0);
            EXPECT_LE(p.x, g.widthPx());
            EXPECT_LE(p.y, g.heightPx());
        }
    }
}

TEST(SliceGeometry, FittedImageHoldsTheWholeBoxCentred)
{
    const VolumeGrid grid = alignedGrid({10, 8, 6}, {1.0, 2.0, 3.0});
    const SliceGeometry axial = SliceGeometry::atCentre(grid, SliceOrientation::Axial); // box 10 x 16 mm
    const SliceGeometry wide = axial.fittedTo(200, 100);
    EXPECT_DOUBLE_EQ(wide.pixelSizeMm(), 0.16); // 16 mm over 100 rows
    const glm::dvec3 centre = wide.pixelToWorldMm({100, 50});
    EXPECT_NEAR(centre.x, 4.5, 1e-9);
    EXPECT_NEAR(centre.y, 7.0, 1e-9);
    EXPECT_NEAR(wide.worldToPixel({9.5, 15.0, 0.0}).y, 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(wide.positionMm(), axial.positionMm());
    EXPECT_THROW((void)axial.fittedTo(0, 10), std::invalid_argument);
}

TEST(SliceGeometry, ViewedZoomsAboutTheCentreAndPansInMillimetres)
{
    const VolumeGrid grid = alignedGrid({10, 8, 6}, {1.0, 2.0, 3.0});
    const SliceGeometry axial = SliceGeometry::atCentre(grid, SliceOrientation::Axial); // box 10 x 16 mm
    // Fitted: 0.16 mm a pixel, the box centre (4.5, 7.0) at the image centre (100, 50).
    const SliceGeometry twice = axial.viewed(200, 100, 2.0, glm::dvec2(0.0));
    EXPECT_DOUBLE_EQ(twice.pixelSizeMm(), 0.08);
    expectNear(twice.pixelToWorldMm({100, 50}), {4.5, 7.0, axial.positionMm()}, 1e-9);
    // Panning 3 mm along the columns (world -x in axial) and 1 mm along the rows (world -y)
    // moves the image centre there: the box centre shows 3 mm left of and 1 mm above it.
    const SliceGeometry panned = axial.viewed(200, 100, 2.0, {3.0, 1.0});
    expectNear(panned.pixelToWorldMm({100, 50}), {4.5 - 3.0, 7.0 - 1.0, axial.positionMm()}, 1e-9);
    EXPECT_NEAR(panned.worldToPixel({4.5, 7.0, 0.0}).x, 100.0 - 3.0 / 0.08, 1e-9);
    EXPECT_NEAR(panned.worldToPixel({4.5, 7.0, 0.0}).y, 50.0 - 1.0 / 0.08, 1e-9);
    // Zoom 1 without a pan is fittedTo.
    const SliceGeometry same = axial.viewed(200, 100, 1.0, glm::dvec2(0.0));
    EXPECT_DOUBLE_EQ(same.pixelSizeMm(), axial.fittedTo(200, 100).pixelSizeMm());
    EXPECT_THROW((void)axial.viewed(200, 100, 0.0, glm::dvec2(0.0)), std::invalid_argument);
    EXPECT_THROW((void)axial.viewed(200, 100, 1.0, {std::nan(""), 0.0}), std::invalid_argument);
}

TEST(SliceGeometry, BoxCornersOutlineTheVolumeOnThePlane)
{
    // Voxels 0..9 x 0..7 x 0..5 at 1 x 2 x 3 mm: the box of all voxels runs from -0.5 to 9.5 in x,
    // -1 to 15 in y and -1.5 to 16.5 in z.
    const VolumeGrid grid = alignedGrid({10, 8, 6}, {1.0, 2.0, 3.0});
    const SliceGeometry coronal(grid, SliceOrientation::Coronal, 5.0);
    const std::array<glm::dvec3, 4> c = coronal.boxCornersMm();
    // Coronal: image left is the patient's right (+x), top is superior (+z); the plane is y = 5.
    expectNear(c[0], {9.5, 5.0, 16.5}, 1e-9);
    expectNear(c[1], {-0.5, 5.0, 16.5}, 1e-9);
    expectNear(c[2], {-0.5, 5.0, -1.5}, 1e-9);
    expectNear(c[3], {9.5, 5.0, -1.5}, 1e-9);
    // The natural image's corners are the box's.
    expectNear(coronal.pixelToWorldMm({0.0, 0.0}), c[0], 1e-9);
    expectNear(coronal.pixelToWorldMm({double(coronal.widthPx()), double(coronal.heightPx())}), c[2], 1e-9);
}

TEST(SliceGeometry, RefusesAnEmptyGridAndABadPixelSize)
{
    EXPECT_THROW(SliceGeometry(alignedGrid({0, 4, 4}, glm::dvec3(1.0)), SliceOrientation::Axial, 0.0),
                 std::invalid_argument);
    EXPECT_THROW(SliceGeometry(alignedGrid({4, 4, 4}, glm::dvec3(1.0)), SliceOrientation::Axial, 0.0, -1.0),
                 std::invalid_argument);
}
