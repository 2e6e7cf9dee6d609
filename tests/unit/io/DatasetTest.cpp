// Loading whole data sets the way the app and the CLI do: CT + labels + names from the various
// sources (class list, TotalSegmentator's NIfTI extension, a folder of masks).
#include <cstring>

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
    other.dims = {4, 3, 3};
    writeLabelMap(smallLabels(other, std::vector<std::int64_t>(36, 1)), dir / "seg.nii");
    DatasetSpec spec;
    spec.ct = dir / "ct.nii";
    spec.labels = dir / "seg.nii";
    Diagnostics d;
    expectThrowsWith([&] { loadDataset(spec, d); }, {"seg.nii", "different grid"});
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
