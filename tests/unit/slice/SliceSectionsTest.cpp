// largestSections: the plane of largest section per orientation and its point, against counts and
// centroids worked out by hand on small label maps (axis-aligned and with permuted voxel axes).
#include <gtest/gtest.h>

#include "core/slice/SliceSections.hpp"

using namespace ves;

namespace {

// 12 x 10 x 8 voxels; voxel (i, j, k) at world ((10, 20, 30) + (i, 2j, 3k)) unless `permuted`, where
// voxel i runs along world z, j along world x and k along world y (same spacings 1, 2, 3 mm).
LabelMap labelMap(bool permuted = false)
{
    LabelMap labels;
    labels.grid.dims = {12, 10, 8};
    glm::dmat4 m(0.0);
    if (permuted) {
        m[0] = glm::dvec4(0.0, 0.0, 1.0, 0.0);
        m[1] = glm::dvec4(2.0, 0.0, 0.0, 0.0);
        m[2] = glm::dvec4(0.0, 3.0, 0.0, 0.0);
    } else {
        m[0] = glm::dvec4(1.0, 0.0, 0.0, 0.0);
        m[1] = glm::dvec4(0.0, 2.0, 0.0, 0.0);
        m[2] = glm::dvec4(0.0, 0.0, 3.0, 0.0);
    }
    m[3] = glm::dvec4(10.0, 20.0, 30.0, 1.0);
    labels.grid.voxelToWorld = m;
    labels.labelValues = {0, 5, 6, 7};
    labels.voxelCounts = {0, 0, 0, 0};
    labels.segmentIndex.assign(labels.grid.voxelCount(), 0);
    return labels;
}

void set(LabelMap& labels, int i, int j, int k, std::uint16_t segment)
{
    labels.segmentIndex[static_cast<std::size_t>(i + 12 * (j + 10 * k))] = segment;
    ++labels.voxelCounts[segment];
}

// Segment 1: the box i 2..5, j 1..3, k 0..4, and the row i 6..9 at j = 1, k = 2. By hand:
//   planes of k: 12 voxels each, k = 2 has 16;  planes of j: j = 1 has 24, j = 2 and 3 have 20;
//   planes of i: 15 for i = 2..5 (the lowest, i = 2, wins), 1 for i = 6..9.
void addShape(LabelMap& labels)
{
    for (int k = 0; k <= 4; ++k)
        for (int j = 1; j <= 3; ++j)
            for (int i = 2; i <= 5; ++i)
                set(labels, i, j, k, 1);
    for (int i = 6; i <= 9; ++i)
        set(labels, i, 1, 2, 1);
}

} // namespace

TEST(SliceSections, LargestPlanesAndTheirPointsOnAnAxisAlignedGrid)
{
    LabelMap labels = labelMap();
    addShape(labels);
    set(labels, 11, 9, 7, 2); // a single voxel
    const auto sections = largestSections(labels, {1, 2});
    ASSERT_EQ(sections.size(), 2u);
    const std::array<SliceSection, 3>& shape = sections.at(1);
    EXPECT_EQ(shape[0].orientation, SliceOrientation::Axial);
    EXPECT_EQ(shape[1].orientation, SliceOrientation::Coronal);
    EXPECT_EQ(shape[2].orientation, SliceOrientation::Sagittal);
    // Axial (world z = voxel k): plane k = 2, 16 voxels; centroid voxel (4.5, 1.75), world
    // (14.5, 23.5); (4, 2) and (5, 2) are both 0.5 mm^2 from it and (4, 2) comes first in the scan.
    EXPECT_EQ(shape[0].voxels, 16u);
    EXPECT_EQ(shape[0].pointMm, glm::dvec3(14.0, 24.0, 36.0));
    // Coronal (world y = voxel j): plane j = 1, 24 voxels; centroid (100 / 24, 2) in (i, k): (4, 1, 2).
    EXPECT_EQ(shape[1].voxels, 24u);
    EXPECT_EQ(shape[1].pointMm, glm::dvec3(14.0, 22.0, 36.0));
    // Sagittal (world x = voxel i): plane i = 2, 15 voxels; centroid (j, k) = (2, 2).
    EXPECT_EQ(shape[2].voxels, 15u);
    EXPECT_EQ(shape[2].pointMm, glm::dvec3(12.0, 24.0, 36.0));
    for (const SliceSection& s : sections.at(2)) {
        EXPECT_EQ(s.voxels, 1u);
        EXPECT_EQ(s.pointMm, glm::dvec3(21.0, 38.0, 51.0));
    }
}

TEST(SliceSections, PermutedVoxelAxesFollowTheWorldNormals)
{
    // The same voxels on a grid whose i runs along world z, j along x and k along y: axial
    // sections are planes of i (15), coronal planes of k (16), sagittal planes of j (24).
    LabelMap labels = labelMap(true);
    addShape(labels);
    const auto sections = largestSections(labels, {1});
    const std::array<SliceSection, 3>& shape = sections.at(1);
    EXPECT_EQ(shape[0].voxels, 15u);
    EXPECT_EQ(shape[1].voxels, 16u);
    EXPECT_EQ(shape[2].voxels, 24u);
    // The axial point lies on plane i = 2 (world z = 32), the coronal one on k = 2 (world y = 26).
    EXPECT_EQ(shape[0].pointMm.z, 32.0);
    EXPECT_EQ(shape[1].pointMm.y, 26.0);
    EXPECT_EQ(shape[2].pointMm.x, 12.0); // plane j = 1
}

TEST(SliceSections, UnusableRequestsAreSkipped)
{
    LabelMap labels = labelMap();
    addShape(labels);
    // Background, a segment without voxels (3), out of range, negative, a duplicate, nothing.
    const auto sections = largestSections(labels, {0, 3, 4, 70000, -1, 1, 1});
    ASSERT_EQ(sections.size(), 1u);
    EXPECT_TRUE(sections.count(1));
    EXPECT_TRUE(largestSections(labels, {}).empty());
    LabelMap empty;
    EXPECT_TRUE(largestSections(empty, {1}).empty());
}
