#include <cmath>

#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "core/model/Volume.hpp"

using namespace ves;

namespace {
VolumeGrid grid(glm::ivec3 dims, glm::dvec3 spacing = glm::dvec3(1.0))
{
    VolumeGrid g;
    g.dims = dims;
    g.voxelToWorld = glm::dmat4(1.0);
    for (int a = 0; a < 3; ++a)
        g.voxelToWorld[a][a] = spacing[a];
    return g;
}
} // namespace

TEST(Volume, LabelMapSparseAndNegativeValuesBecomeDenseIndices)
{
    const VolumeGrid g = grid({4, 1, 1});
    const LabelMap map = makeLabelMap(g, ScalarType::Int32, {0, 70000, -5, 70000}, "test");
    ASSERT_EQ(map.segmentCount(), 3u);
    EXPECT_EQ(map.labelValues[1], -5);
    EXPECT_EQ(map.labelValues[2], 70000);
    EXPECT_EQ(map.segmentIndex, (std::vector<std::uint16_t>{0, 2, 1, 2}));
    EXPECT_EQ(map.voxelCounts, (std::vector<std::size_t>{1, 1, 2}));
    EXPECT_EQ(map.segmentOfValue(70000), 2);
    EXPECT_EQ(map.segmentOfValue(3), -1);
}

TEST(Volume, LabelMapWithTheWrongVoxelCountIsRejected)
{
    EXPECT_THROW(makeLabelMap(grid({2, 2, 2}), ScalarType::UInt8, {0, 1}, "x"), LoadError);
}

TEST(Volume, LabelMapWithTooManyDistinctLabelsIsRejectedWithHint)
{
    std::vector<std::int64_t> values(70000);
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = static_cast<std::int64_t>(i);
    try {
        makeLabelMap(grid({70000, 1, 1}), ScalarType::Int32, values, "big.nii");
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("big.nii"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("65535"), std::string::npos);
    }
}

TEST(Volume, PermutedAndFlippedGridIsSamePhysicalGrid)
{
    VolumeGrid a = grid({3, 4, 5}, {1.0, 2.0, 3.0});
    // b walks z first, flipped x: b(i,j,k) covers a(x = 2 - k, y = j, z = i).
    VolumeGrid b;
    b.dims = {5, 4, 3};
    b.voxelToWorld =
        glm::dmat4(glm::dvec4(0, 0, 3, 0), glm::dvec4(0, 2, 0, 0), glm::dvec4(-1, 0, 0, 0), glm::dvec4(2, 0, 0, 1));
    EXPECT_FALSE(a.sameGridAs(b));
    EXPECT_TRUE(b.samePhysicalGridAs(a));
    std::vector<std::int64_t> raw(b.voxelCount());
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i)
                raw[static_cast<std::size_t>(i + 5 * (j + 4 * k))] = 1 + (2 - k) + 10 * j + 100 * i; // encodes a(x,y,z)
    const LabelMap lb = makeLabelMap(b, ScalarType::Int32, raw, "b");
    Diagnostics d;
    const LabelMap aligned = alignLabelMapToGrid(lb, a, "b", d);
    EXPECT_TRUE(d.warnings.empty()); // the same voxels: nothing to say
    for (int z = 0; z < 5; ++z)
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 3; ++x)
                EXPECT_EQ(aligned.labelValues[aligned.at(x, y, z)], 1 + x + 10 * y + 100 * z);
}

TEST(Volume, DifferentGridIsRejectedNamingBoth)
{
    const VolumeGrid a = grid({3, 4, 5});
    const VolumeGrid b = grid({3, 4, 5}, {1.0, 1.0, 2.0});
    const LabelMap lb = makeLabelMap(b, ScalarType::UInt8, std::vector<std::int64_t>(b.voxelCount(), 1), "seg.nii");
    Diagnostics d;
    try {
        alignLabelMapToGrid(lb, a, "seg.nii", d);
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("seg.nii"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("different grid"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("spacing 1x1x2 vs 1x1x1 mm"), std::string::npos) << e.what();
    }
}

namespace {

// A label map on `g` whose value encodes the world position of each voxel centre (in whole mm
// relative to `base`'s voxel indices), so that placing it can be checked voxel for voxel.
LabelMap positionLabels(const VolumeGrid& g, const VolumeGrid& base)
{
    std::vector<std::int64_t> raw(g.voxelCount());
    const glm::dmat4 toBase = glm::inverse(base.voxelToWorld) * g.voxelToWorld;
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i) {
                const glm::ivec3 b(glm::round(glm::dvec3(toBase * glm::dvec4(i, j, k, 1.0))));
                raw[static_cast<std::size_t>(i + g.dims.x * (j + g.dims.y * k))] =
                    1 + (b.x + 50) + 100 * (b.y + 50) + 10000 * (b.z + 50);
            }
    return makeLabelMap(g, ScalarType::Int32, raw, "t");
}

std::int64_t positionValue(int x, int y, int z)
{
    return 1 + (x + 50) + 100 * (y + 50) + 10000 * (z + 50);
}

} // namespace

TEST(Volume, GridsWithinAQuarterVoxelAreTheSameGrid)
{
    // A 512 x 512 CT of 0.8 mm voxels and a label map whose y axis leans 2e-4 towards x (an
    // exporter's rounding): the far corner is 0.08 mm off, under 0.25 x 0.8 = 0.2 mm.
    VolumeGrid ct = grid({512, 512, 4}, {0.8, 0.8, 2.5});
    ct.voxelToWorld[3] = glm::dvec4(-204.4, -180.2, 310.0, 1.0);
    VolumeGrid sheared = ct;
    sheared.voxelToWorld[1][0] = 2e-4 * 0.8;
    // A quarter of the smallest spacing: the sheared grid's planes of voxel centres are 0.8 mm
    // apart to 1e-8 relative (cos of the 2e-4 lean).
    EXPECT_NEAR(sameGridToleranceMm(ct, sheared), 0.2, 1e-7);
    const GridPlacement p = placeGrid(sheared, ct);
    EXPECT_TRUE(p.onLattice);
    EXPECT_TRUE(p.identity);
    const LabelMap labels =
        makeLabelMap(sheared, ScalarType::UInt8, std::vector<std::int64_t>(sheared.voxelCount(), 3), "t");
    Diagnostics d;
    const LabelMap aligned = alignLabelMapToGrid(labels, ct, "seg.nii", d);
    EXPECT_TRUE(d.warnings.empty());
    EXPECT_TRUE(aligned.grid.sameGridAs(ct, 0.0)); // the renderers see the CT's grid
    EXPECT_EQ(aligned.segmentIndex, labels.segmentIndex);

    // Ten times the lean (0.8 mm at the far corner) is refused, with the numbers that differ.
    sheared.voxelToWorld[1][0] = 2e-3 * 0.8;
    const GridPlacement far = placeGrid(sheared, ct);
    EXPECT_FALSE(far.onLattice);
    EXPECT_NE(far.difference.find("corner (511, 511, 3) is 0.8176 mm from the CT's voxel (511, 511, 3)"),
              std::string::npos)
        << far.difference;
    EXPECT_NE(far.difference.find("allowed: 0.2 mm"), std::string::npos) << far.difference;
    EXPECT_NE(far.difference.find("voxel axes turned by up to 0.1146 degrees"), std::string::npos) << far.difference;
}

TEST(Volume, RefusalPrintsDigitsEnoughToTellTheGridsApart)
{
    VolumeGrid ct = grid({20, 20, 10}, {0.8, 0.8, 2.5});
    ct.voxelToWorld[3] = glm::dvec4(-1000.0, 20.0, 30.0, 1.0);
    VolumeGrid moved = ct;
    moved.voxelToWorld[3].x += 0.3; // over 0.2 mm, under half a voxel
    const GridPlacement p = placeGrid(moved, ct);
    ASSERT_FALSE(p.onLattice);
    EXPECT_NE(p.difference.find("origin (-999.7, 20, 30) vs (-1000, 20, 30) mm"), std::string::npos) << p.difference;
    EXPECT_NE(p.difference.find("its origin is (0.375, 0, 0) voxels off the CT's voxel centres"), std::string::npos)
        << p.difference;
    // Origins 1e-5 mm apart need 8 digits.
    moved.voxelToWorld[3].x = -1000.0 + 1e-5;
    moved.dims = {20, 20, 11};
    moved.voxelToWorld[2][2] = 5.0;
    const GridPlacement q = placeGrid(moved, ct);
    ASSERT_FALSE(q.onLattice);
    EXPECT_NE(q.difference.find("origin (-999.99999, 20, 30) vs (-1000, 20, 30) mm"), std::string::npos)
        << q.difference;
    EXPECT_NE(q.difference.find("spacing 0.8x0.8x5 vs 0.8x0.8x2.5 mm"), std::string::npos) << q.difference;
    EXPECT_NE(q.difference.find("dims 20x20x11 vs the CT's 20x20x10"), std::string::npos) << q.difference;
}

TEST(Volume, CroppedLabelMapIsPlacedIntoTheGrid)
{
    const VolumeGrid ct = grid({10, 8, 6}, {0.7, 0.9, 2.0});
    VolumeGrid box = ct;
    box.dims = {4, 3, 2};
    box.voxelToWorld[3] = ct.voxelToWorld * glm::dvec4(5, 2, 3, 1);
    Diagnostics d;
    const LabelMap placed = alignLabelMapToGrid(positionLabels(box, ct), ct, "seg.nrrd", d);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("covers 4x3x2 of the CT's 10x8x6 voxels"), std::string::npos) << d.warnings[0];
    EXPECT_NE(d.warnings[0].find("placed at voxel offset (5, 2, 3)"), std::string::npos) << d.warnings[0];
    EXPECT_EQ(placed.grid.dims, ct.dims);
    std::size_t labelled = 0;
    for (int z = 0; z < 6; ++z)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 10; ++x) {
                const bool inside = x >= 5 && x < 9 && y >= 2 && y < 5 && z >= 3 && z < 5;
                EXPECT_EQ(placed.labelValues[placed.at(x, y, z)], inside ? positionValue(x, y, z) : 0);
                labelled += inside;
            }
    EXPECT_EQ(placed.voxelCounts[0], ct.voxelCount() - labelled);
}

TEST(Volume, FlippedCroppedLabelMapIsPlacedIntoTheGrid)
{
    // The box walks x backwards and swaps y and z, as an LPS exporter of a sub-volume might.
    const VolumeGrid ct = grid({10, 8, 6}, {0.7, 0.9, 2.0});
    VolumeGrid box;
    box.dims = {3, 2, 4}; // x (reversed), z, y of the CT
    box.voxelToWorld = glm::dmat4(glm::dvec4(-0.7, 0, 0, 0), glm::dvec4(0, 0, 2.0, 0), glm::dvec4(0, 0.9, 0, 0),
                                  ct.voxelToWorld * glm::dvec4(7, 1, 2, 1));
    Diagnostics d;
    const LabelMap placed = alignLabelMapToGrid(positionLabels(box, ct), ct, "seg.nrrd", d);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("placed at voxel offset (5, 1, 2)"), std::string::npos) << d.warnings[0];
    for (int z = 0; z < 6; ++z)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 10; ++x) {
                const bool inside = x >= 5 && x <= 7 && y >= 1 && y <= 4 && z >= 2 && z <= 3;
                EXPECT_EQ(placed.labelValues[placed.at(x, y, z)], inside ? positionValue(x, y, z) : 0);
            }
}

TEST(Volume, LabelMapReachingOutsideIsCroppedWithTheLossCounted)
{
    const VolumeGrid ct = grid({10, 8, 6});
    VolumeGrid box = ct;
    box.dims = {4, 8, 6};
    box.voxelToWorld[3] = ct.voxelToWorld * glm::dvec4(8, 0, 0, 1); // x 8..11: 2 columns outside
    Diagnostics d;
    const LabelMap placed = alignLabelMapToGrid(positionLabels(box, ct), ct, "seg.nii", d);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("reaches outside the CT"), std::string::npos) << d.warnings[0];
    EXPECT_NE(d.warnings[0].find("(8, 0, 0) to (11, 7, 5)"), std::string::npos) << d.warnings[0];
    EXPECT_NE(d.warnings[0].find("96 labelled voxels outside the CT were dropped"), std::string::npos) << d.warnings[0];
    EXPECT_NE(d.warnings[0].find("96 structures lay wholly outside"), std::string::npos) << d.warnings[0];
    // Every label value left occurs in the map: those outside are gone from the list.
    EXPECT_EQ(placed.segmentCount(), 1u + 2 * 8 * 6);
    for (std::size_t s = 1; s < placed.segmentCount(); ++s)
        EXPECT_EQ(placed.voxelCounts[s], 1u);
    EXPECT_EQ(placed.labelValues[placed.at(9, 7, 5)], positionValue(9, 7, 5));
    EXPECT_EQ(placed.labelValues[placed.at(7, 7, 5)], 0);

    // A box wholly outside is refused.
    box.voxelToWorld[3] = ct.voxelToWorld * glm::dvec4(20, 0, 0, 1);
    EXPECT_THROW(alignLabelMapToGrid(positionLabels(box, ct), ct, "seg.nii", d), LoadError);
}

TEST(Volume, LabelMapOffTheLatticeIsRefused)
{
    const VolumeGrid ct = grid({10, 8, 6});
    VolumeGrid box = ct;
    box.dims = {4, 3, 2};
    box.voxelToWorld[3] = ct.voxelToWorld * glm::dvec4(2.5, 1, 1, 1); // half a voxel off
    EXPECT_FALSE(placeGrid(box, ct).onLattice);
    box.voxelToWorld[3] = ct.voxelToWorld * glm::dvec4(2, 1, 1, 1);
    box.voxelToWorld[0][0] = 2.0; // every other column
    EXPECT_FALSE(placeGrid(box, ct).onLattice);
    box.voxelToWorld[0][0] = 1.0;
    const double c = std::cos(glm::radians(10.0)), s = std::sin(glm::radians(10.0));
    box.voxelToWorld[0] = glm::dvec4(c, s, 0, 0);
    box.voxelToWorld[1] = glm::dvec4(-s, c, 0, 0);
    const GridPlacement turned = placeGrid(box, ct);
    EXPECT_FALSE(turned.onLattice);
    EXPECT_NE(turned.difference.find("voxel axes turned by up to 10 degrees"), std::string::npos) << turned.difference;
}

TEST(Volume, VoxelBoxReachesHalfAVoxelPastTheCentresOnAnyGrid)
{
    // 2 x 3 x 4 voxels of 1 x 2 x 3 mm, x flipped, at (10, 20, 30): centres x 10, 9; y 20..24;
    // z 30..39. By hand, the box: x 8.5..10.5, y 19..25, z 28.5..40.5.
    VolumeGrid grid;
    grid.dims = {2, 3, 4};
    grid.voxelToWorld =
        glm::dmat4(glm::dvec4(-1, 0, 0, 0), glm::dvec4(0, 2, 0, 0), glm::dvec4(0, 0, 3, 0), glm::dvec4(10, 20, 30, 1));
    glm::dvec3 lo, hi;
    voxelBoxMm(grid, lo, hi);
    EXPECT_EQ(lo, glm::dvec3(8.5, 19.0, 28.5));
    EXPECT_EQ(hi, glm::dvec3(10.5, 25.0, 40.5));
    // Axes swapped (voxel i along world y, j along world x): the box swaps with them.
    grid.voxelToWorld =
        glm::dmat4(glm::dvec4(0, 1, 0, 0), glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(0, 0, 0, 1));
    voxelBoxMm(grid, lo, hi);
    EXPECT_EQ(lo, glm::dvec3(-0.5, -0.5, -0.5));
    EXPECT_EQ(hi, glm::dvec3(2.5, 1.5, 3.5));
}
