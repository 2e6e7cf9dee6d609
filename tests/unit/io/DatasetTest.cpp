// Loading whole data sets the way the app and the CLI do: CT + labels + names from the various
// sources (class list, TotalSegmentator's NIfTI extension, a folder of masks).
#include <cstring>

#include "HostileFiles.hpp"
#include "TestUtil.hpp"
#include "core/io/Dataset.hpp"
#include "core/io/TotalSegmentator.hpp"

using namespace ves;
using namespace ves::test;

namespace {

LabelMap smallLabels(const VolumeGrid& grid, std::vector<std::int64_t> raw)
{
    return makeLabelMap(grid, ScalarType::UInt8, raw, "t");
}

VolumeGrid smallGrid()
{
    VolumeGrid g;
    g.dims = {4, 3, 2};
    g.voxelToWorld = glm::dmat4(1.0);
    g.voxelToWorld[0][0] = 1.5;
    return g;
}

// Inserts a NIfTI-1 header extension (ecode 0) after the 348-byte header of an uncompressed file.
void addExtension(const std::filesystem::path& path, const std::string& content)
{
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    float voxOffset = 0;
    std::memcpy(&voxOffset, bytes.data() + 108, 4);
    std::string block = content;
    block.resize((content.size() + 8 + 15) / 16 * 16 - 8, '\0');
    const std::int32_t esize = static_cast<std::int32_t>(block.size() + 8), ecode = 0;
    std::string ext(8, '\0');
    std::memcpy(ext.data(), &esize, 4);
    std::memcpy(ext.data() + 4, &ecode, 4);
    const std::string data = bytes.substr(static_cast<std::size_t>(voxOffset));
    std::string out = bytes.substr(0, 348);
    out += std::string("\1\0\0\0", 4) + ext + block;
    const float newOffset = static_cast<float>(out.size());
    std::memcpy(out.data() + 108, &newOffset, 4);
    out += data;
    writeText(path, out);
}

} // namespace

TEST(Dataset, TotalSegmentatorExtensionNamesTheLabels)
{
    TempDir dir;
    const VolumeGrid g = smallGrid();
    Volume ct = rampVolume(g.dims, g.voxelToWorld);
    writeVolume(ct, dir / "ct.nii");
    writeLabelMap(smallLabels(g, {0, 1, 1, 5, 0, 0, 5, 5, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}),
                  dir / "seg.nii");
    addExtension(dir / "seg.nii",
                 R"(<?xml version="1.0" encoding="UTF-8"?><CaretExtension><VolumeInformation><LabelTable>)"
                 R"(<Label Key="0" Red="0" Green="0" Blue="0" Alpha="0"><![CDATA[background]]></Label>)"
                 R"(<Label Key="1" Red="1" Green="0" Blue="0" Alpha="1"><![CDATA[spleen]]></Label>)"
                 R"(<Label Key="5" Red="0" Green="1" Blue="0" Alpha="1"><![CDATA[liver]]></Label>)"
                 R"(</LabelTable></VolumeInformation></CaretExtension>)");
    DatasetSpec spec;
    spec.ct = dir / "ct.nii";
    spec.labels = dir / "seg.nii";
    Diagnostics d;
    const Dataset data = loadDataset(spec, d);
    ASSERT_TRUE(data.labels);
    EXPECT_EQ(data.labels->segmentCount(), 3u);
    ASSERT_NE(data.anatomy.findLabel(5), nullptr);
    EXPECT_EQ(data.anatomy.findLabel(5)->defaultCaption(), "Liver");
    EXPECT_FALSE(data.anatomy.findLabel(5)->generated);
    EXPECT_EQ(data.anatomy.findLabel(1)->defaultCaption(), "Spleen");
}

TEST(Dataset, FolderOfMasksBecomesOneLabelMapWithNamesAndOverlapWarning)
{
    TempDir dir;
    const VolumeGrid g = smallGrid();
    writeVolume(rampVolume(g.dims, g.voxelToWorld), dir / "ct.nii.gz");
    std::filesystem::create_directories(dir / "segmentations");
    std::vector<std::int64_t> liver(24, 0), kidney(24, 0);
    liver[0] = liver[1] = liver[2] = 1;
    kidney[2] = kidney[3] = 1; // voxel 2 overlaps
    writeLabelMap(smallLabels(g, liver), dir / "segmentations" / "liver.nii.gz");
    writeLabelMap(smallLabels(g, kidney), dir / "segmentations" / "kidney_left.nii.gz");
    writeText(dir / "segmentations" / "notes.txt", "ignored");
    DatasetSpec spec;
    spec.ct = dir / "ct.nii.gz";
    spec.labels = dir / "segmentations";
    Diagnostics d;
    const Dataset data = loadDataset(spec, d);
    ASSERT_TRUE(data.labels);
    EXPECT_EQ(data.labels->segmentCount(), 3u);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("more than one mask"), std::string::npos);
    // Sorted names: kidney_left = 1, liver = 2; the later mask wins the overlap.
    EXPECT_EQ(data.anatomy.findLabel(1)->defaultCaption(), "Kidney (left)");
    EXPECT_EQ(data.anatomy.findLabel(2)->defaultCaption(), "Liver");
    EXPECT_EQ(data.labels->labelValues[data.labels->segmentIndex[2]], 2);
    EXPECT_EQ(data.labels->labelValues[data.labels->segmentIndex[3]], 1);
}

TEST(Dataset, LabelMapOnAnotherGridIsRejectedAndTheMessageNamesIt)
{
    TempDir dir;
    const VolumeGrid g = smallGrid();
    writeVolume(rampVolume(g.dims, g.voxelToWorld), dir / "ct.nii");
    VolumeGrid other = g;
    other.voxelToWorld[2][2] = 2.0;
    writeLabelMap(smallLabels(other, std::vector<std::int64_t>(24, 1)), dir / "seg.nii");
    DatasetSpec spec;
    spec.ct = dir / "ct.nii";
    spec.labels = dir / "seg.nii";
    Diagnostics d;
    expectThrowsWith([&] { loadDataset(spec, d); }, {"seg.nii", "different grid", "spacing 1.5x1x2 vs 1.5x1x1 mm"});
}

namespace {

// A 12 x 10 x 6 CT of 0.8 x 0.8 x 2.5 mm voxels, written as ct.nii, and its grid.
VolumeGrid writeCt(const TempDir& dir)
{
    glm::dmat4 m(1.0);
    m[0][0] = m[1][1] = 0.8;
    m[2][2] = 2.5;
    m[3] = glm::dvec4(-4.4, -3.6, 100.0, 1.0);
    const Volume ct = rampVolume({12, 10, 6}, m);
    writeVolume(ct, dir / "ct.nii");
    return ct.grid;
}

// Labels 1 (a block) and 2 (another) inside x 3..9, y 2..7, z 1..4 of the CT; 0 elsewhere.
std::vector<std::int64_t> blockLabels(const VolumeGrid& g)
{
    std::vector<std::int64_t> raw(g.voxelCount(), 0);
    for (int k = 1; k <= 4; ++k)
        for (int j = 2; j <= 7; ++j)
            for (int i = 3; i <= 9; ++i)
                raw[static_cast<std::size_t>(i + g.dims.x * (j + g.dims.y * k))] = i < 6 ? 1 : j > 5 ? 2 : 0;
    return raw;
}

// The voxels of `raw` (on `g`) in the box from `low`, `dims` voxels long.
std::vector<std::uint16_t> cropped(const VolumeGrid& g, const std::vector<std::int64_t>& raw, glm::ivec3 low,
                                   glm::ivec3 dims)
{
    std::vector<std::uint16_t> out;
    for (int k = low.z; k < low.z + dims.z; ++k)
        for (int j = low.y; j < low.y + dims.y; ++j)
            for (int i = low.x; i < low.x + dims.x; ++i)
                out.push_back(
                    static_cast<std::uint16_t>(raw[static_cast<std::size_t>(i + g.dims.x * (j + g.dims.y * k))]));
    return out;
}

std::string joined(const std::vector<std::string>& lines)
{
    std::string out;
    for (const std::string& l : lines)
        out += l + "\n";
    return out;
}

} // namespace

TEST(Dataset, LabelMapWithATinyShearOpensOnTheCtGrid)
{
    // The y axis leans 2e-4 towards x: 2e-4 * 10 * 0.8 mm at the far corner, far under a quarter
    // voxel (0.2 mm). As NIfTI (sform) and as NRRD (space directions).
    TempDir dir;
    const VolumeGrid ct = writeCt(dir);
    VolumeGrid sheared = ct;
    sheared.voxelToWorld[1][0] = 2e-4 * 0.8;
    const std::vector<std::int64_t> raw = blockLabels(ct);
    writeLabelMap(smallLabels(sheared, raw), dir / "seg.nii");
    hostile::writeNrrdLabels(dir / "seg.nrrd", sheared.dims, sheared.voxelToWorld,
                             cropped(ct, raw, {0, 0, 0}, ct.dims));
    for (const char* name : {"seg.nii", "seg.nrrd"}) {
        SCOPED_TRACE(name);
        DatasetSpec spec;
        spec.ct = dir / "ct.nii";
        spec.labels = dir / name;
        Diagnostics d;
        const Dataset data = loadDataset(spec, d);
        EXPECT_TRUE(d.warnings.empty()) << joined(d.warnings);
        ASSERT_TRUE(data.labels);
        EXPECT_TRUE(data.labels->grid.sameGridAs(data.ct.grid, 0.0));
        EXPECT_EQ(data.labels->segmentIndex, smallLabels(ct, raw).segmentIndex);
    }
}

TEST(Dataset, CroppedLabelMapIsPlacedIntoTheCtGridAndEqualsTheUncropped)
{
    // 3D Slicer saves a segmentation cropped to the segments' box: same spacing and axes, the
    // origin on a CT voxel, fewer voxels.
    TempDir dir;
    const VolumeGrid ct = writeCt(dir);
    const std::vector<std::int64_t> raw = blockLabels(ct);
    writeLabelMap(smallLabels(ct, raw), dir / "full.nii");
    VolumeGrid box = ct;
    // (NRRD needs 10 voxels along x: VtkReading.)
    box.dims = {10, 6, 4};
    box.voxelToWorld[3] = ct.voxelToWorld * glm::dvec4(2, 2, 1, 1);
    hostile::writeNrrdLabels(dir / "box.nrrd", box.dims, box.voxelToWorld, cropped(ct, raw, {2, 2, 1}, box.dims));
    std::vector<std::int64_t> boxRaw;
    for (const std::uint16_t v : cropped(ct, raw, {2, 2, 1}, box.dims))
        boxRaw.push_back(v);
    writeLabelMap(smallLabels(box, boxRaw), dir / "box.nii.gz");

    DatasetSpec spec;
    spec.ct = dir / "ct.nii";
    spec.labels = dir / "full.nii";
    Diagnostics fullDiagnostics;
    const Dataset full = loadDataset(spec, fullDiagnostics);
    EXPECT_TRUE(fullDiagnostics.warnings.empty());
    for (const char* name : {"box.nrrd", "box.nii.gz"}) {
        SCOPED_TRACE(name);
        spec.labels = dir / name;
        Diagnostics d;
        const Dataset data = loadDataset(spec, d);
        ASSERT_TRUE(data.labels);
        EXPECT_EQ(data.labels->grid.dims, ct.dims);
        EXPECT_EQ(data.labels->segmentIndex, full.labels->segmentIndex); // voxel for voxel
        EXPECT_EQ(data.labels->labelValues, full.labels->labelValues);
        EXPECT_EQ(data.labels->voxelCounts, full.labels->voxelCounts);
        ASSERT_EQ(d.warnings.size(), 1u) << joined(d.warnings);
        EXPECT_NE(d.warnings[0].find(name), std::string::npos);
        EXPECT_NE(d.warnings[0].find("covers 10x6x4 of the CT's 12x10x6 voxels"), std::string::npos) << d.warnings[0];
        EXPECT_NE(d.warnings[0].find("placed at voxel offset (2, 2, 1)"), std::string::npos) << d.warnings[0];
    }
}

TEST(Dataset, LabelMapReachingBeyondTheCtIsCroppedWithAWarning)
{
    TempDir dir;
    const VolumeGrid ct = writeCt(dir);
    // A box on the CT's lattice from CT slice 2 up, 8 slices tall: box slices 0..7 are CT slices
    // 2..9, of which 6..9 lie outside. Box slices 0..5 hold the CT's labels of slices 0..5.
    const std::vector<std::int64_t> raw = blockLabels(ct);
    VolumeGrid box = ct;
    box.dims = {12, 10, 8};
    box.voxelToWorld[3] = ct.voxelToWorld * glm::dvec4(0, 0, 2, 1);
    std::vector<std::int64_t> boxRaw(box.voxelCount(), 0);
    std::copy(raw.begin(), raw.end(), boxRaw.begin());
    writeLabelMap(smallLabels(box, boxRaw), dir / "seg.nii");
    DatasetSpec spec;
    spec.ct = dir / "ct.nii";
    spec.labels = dir / "seg.nii";
    Diagnostics d;
    const Dataset data = loadDataset(spec, d);
    ASSERT_TRUE(data.labels);
    ASSERT_EQ(d.warnings.size(), 1u) << joined(d.warnings);
    EXPECT_NE(d.warnings[0].find("reaches outside the CT"), std::string::npos) << d.warnings[0];
    EXPECT_NE(d.warnings[0].find("(0, 0, 2) to (11, 9, 9)"), std::string::npos) << d.warnings[0];
    // Box slices 4 and 5 fall on CT slices 6 and 7, outside.
    std::size_t lost = 0;
    for (std::size_t i = 4 * 120; i < 6 * 120; ++i)
        lost += boxRaw[i] != 0;
    EXPECT_NE(d.warnings[0].find(std::to_string(lost) + " labelled voxels outside the CT were dropped"),
              std::string::npos)
        << d.warnings[0];
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 10; ++j)
            for (int i = 0; i < 12; ++i) {
                const std::int64_t expected = k < 2 ? 0 : raw[static_cast<std::size_t>(i + 12 * (j + 10 * (k - 2)))];
                EXPECT_EQ(data.labels->labelValues[data.labels->at(i, j, k)], expected);
            }
}

TEST(Dataset, MaskFolderLeavesOutTheMaskOnAnotherGridAndNamesIt)
{
    TempDir dir;
    const VolumeGrid ct = writeCt(dir);
    std::filesystem::create_directories(dir / "masks");
    VolumeGrid coarse = ct;
    coarse.voxelToWorld[2][2] = 5.0; // 5 mm slices for a 2.5 mm CT
    std::vector<std::int64_t> liver(ct.voxelCount(), 0), spleen(ct.voxelCount(), 0), stomach(ct.voxelCount(), 0);
    liver[5] = spleen[6] = stomach[7] = 1;
    writeLabelMap(smallLabels(ct, liver), dir / "masks" / "liver.nii.gz");
    writeLabelMap(smallLabels(coarse, spleen), dir / "masks" / "spleen.nii.gz");
    writeLabelMap(smallLabels(ct, stomach), dir / "masks" / "stomach.nii.gz");
    DatasetSpec spec;
    spec.ct = dir / "ct.nii";
    spec.labels = dir / "masks";
    Diagnostics d;
    const Dataset data = loadDataset(spec, d);
    ASSERT_TRUE(data.labels);
    ASSERT_EQ(d.warnings.size(), 1u) << joined(d.warnings);
    EXPECT_NE(d.warnings[0].find("1 of 3 masks were left out, not on the CT's grid: spleen.nii.gz"), std::string::npos)
        << d.warnings[0];
    EXPECT_NE(d.warnings[0].find("spacing 0.8x0.8x5 vs 0.8x0.8x2.5 mm"), std::string::npos) << d.warnings[0];
    // liver = 1, stomach = 3 (ids follow the sorted names); no spleen anywhere.
    EXPECT_EQ(data.labels->labelValues, (std::vector<std::int64_t>{0, 1, 3}));
    EXPECT_EQ(data.labels->labelValues[data.labels->segmentIndex[5]], 1);
    EXPECT_EQ(data.labels->segmentIndex[6], 0);
    EXPECT_EQ(data.labels->labelValues[data.labels->segmentIndex[7]], 3);
    EXPECT_EQ(data.anatomy.findLabel(1)->defaultCaption(), "Liver");
    EXPECT_EQ(data.anatomy.findLabel(3)->defaultCaption(), "Stomach");
    EXPECT_EQ(data.anatomy.findLabel(2), nullptr);

    // All of them off the grid: refused, naming one and what differs.
    writeLabelMap(smallLabels(coarse, liver), dir / "masks" / "liver.nii.gz");
    writeLabelMap(smallLabels(coarse, stomach), dir / "masks" / "stomach.nii.gz");
    expectThrowsWith([&] { loadDataset(spec, d); },
                     {"masks", "none of the 3 masks is on the CT's grid", "liver.nii.gz", "spacing 0.8x0.8x5"});
}

TEST(Dataset, MaskFolderOfCroppedMasksSaysSoOnce)
{
    TempDir dir;
    const VolumeGrid ct = writeCt(dir);
    std::filesystem::create_directories(dir / "masks");
    VolumeGrid box = ct;
    box.dims = {2, 2, 2};
    for (int m = 0; m < 4; ++m) {
        box.voxelToWorld[3] = ct.voxelToWorld * glm::dvec4(2 * m, 1, 1, 1);
        writeLabelMap(smallLabels(box, std::vector<std::int64_t>(8, 1)),
                      dir / "masks" / ("part_" + std::to_string(m) + ".nii.gz"));
    }
    DatasetSpec spec;
    spec.ct = dir / "ct.nii";
    spec.labels = dir / "masks";
    Diagnostics d;
    const Dataset data = loadDataset(spec, d);
    ASSERT_TRUE(data.labels);
    EXPECT_EQ(data.labels->segmentCount(), 5u);
    ASSERT_EQ(d.warnings.size(), 1u) << joined(d.warnings);
    EXPECT_NE(d.warnings[0].find("part_0.nii.gz"), std::string::npos) << d.warnings[0];
    EXPECT_NE(d.warnings[0].find("and 3 more masks were placed likewise"), std::string::npos) << d.warnings[0];
    EXPECT_EQ(data.labels->labelValues[data.labels->at(6, 2, 2)], 4);
}

TEST(Dataset, RealCtWithClassListGetsGroupedReadableNames)
{
    const auto dir = realDataDir();
    if (!std::filesystem::exists(dir / "ct.nii.gz"))
        GTEST_SKIP() << "real data not found at " << dir << " (the real data set is optional)";
    Diagnostics d;
    const Dataset data = loadDataset(ves::test::realCtSpec(), d);
    ASSERT_TRUE(data.labels);
    EXPECT_EQ(data.labels->segmentCount(), 59u);
    std::size_t present = 0, generated = 0;
    data.anatomy.forEachLabel([&](const AnatomyLabel& l) {
        present += !l.empty;
        generated += l.generated;
    });
    EXPECT_EQ(present, 58u);
    EXPECT_EQ(generated, 0u);
    const Scene scene = makeInitialScene(data);
    EXPECT_EQ(scene.segments.size(), 59u);
    EXPECT_GT(scene.camera.positionMm().y, scene.camera.targetMm.y); // anterior view
}

TEST(Dataset, PhantomIsTheDefaultDataSet)
{
    DatasetSpec spec;
    spec.phantom = true;
    spec.phantomVoxelMm = 8.0;
    Diagnostics d;
    const Dataset data = loadDataset(spec, d);
    EXPECT_TRUE(data.labels);
    EXPECT_GE(data.anatomy.labelCount(), 25u);
    EXPECT_TRUE(d.warnings.empty());
}
